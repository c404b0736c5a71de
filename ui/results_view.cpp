// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/results_view.h"

#include "ui/labels.h"

#include <QEvent>
#include <QHeaderView>
#include <QLabel>
#include <QStyledItemDelegate>
#include <QTreeWidget>
#include <QTreeWidgetItemIterator>
#include <QVBoxLayout>

#include <algorithm>
#include <climits>
#include <cmath>

namespace brakelab::ui {

namespace {

enum Col { ColItem, ColValue, ColLimit, ColVerdict, ColClause, ColCount };
constexpr int KeyRole = Qt::UserRole + 1;

QColor statusColor(core::CheckStatus s)
{
    switch (s) {
    case core::CheckStatus::Pass:
        return QColor(0x1e, 0x7d, 0x32);
    case core::CheckStatus::Fail:
        return QColor(0xc6, 0x28, 0x28);
    case core::CheckStatus::ConditionalPass:
        return QColor(0x8a, 0x6d, 0x00); // amber: inside the limit, not by the guard band
    case core::CheckStatus::ConditionalFail:
        return QColor(0xb3, 0x4d, 0x00);
    case core::CheckStatus::Deviation:
        return QColor(0x8a, 0x4b, 0x9e); // violet: replaced by the operator's choice, not failed
    case core::CheckStatus::NotRecorded:
        return QColor(0x1f, 0x5f, 0x9e); // blue: the station has not recorded it, not failed
    case core::CheckStatus::NotEvaluable:
        break;
    }
    return QColor(0x80, 0x80, 0x80);
}

const core::VerdictResult *verdict(const core::BrakeRunResult &r, const QString &id)
{
    for (const core::VerdictResult &v : r.verdicts)
        if (v.id == id)
            return &v;
    return nullptr;
}

/// Row heights for wrapped text: QTreeView asks its delegate for a size without a width, so a
/// long item name would get one line's height and be cut. This gives the delegate the width the
/// cell has (its column, less the tree's indentation in the first; spanned rows the whole view).
class WrappingDelegate : public QStyledItemDelegate
{
public:
    explicit WrappingDelegate(QTreeView *tree) : QStyledItemDelegate(tree), m_tree(tree) {}

    QSize sizeHint(const QStyleOptionViewItem &option, const QModelIndex &index) const override
    {
        // Columns sized to their contents are measured unwrapped (else they would never grow).
        const bool spanned = m_tree->isFirstColumnSpanned(index.row(), index.parent());
        if (!spanned
            && m_tree->header()->sectionResizeMode(index.column()) != QHeaderView::Stretch)
            return QStyledItemDelegate::sizeHint(option, index);
        QStyleOptionViewItem opt = option;
        int depth = 0;
        for (QModelIndex p = index.parent(); p.isValid(); p = p.parent())
            ++depth;
        const int indent = m_tree->indentation() * (depth + (m_tree->rootIsDecorated() ? 1 : 0));
        int width = spanned ? m_tree->viewport()->width()
                            : m_tree->header()->sectionSize(index.column());
        if (index.column() == 0 || spanned)
            width -= indent;
        opt.rect = QRect(0, 0, std::max(width, 1), 1);
        return QStyledItemDelegate::sizeHint(opt, index);
    }

private:
    QTreeView *m_tree;
};

/// Why verdict `id` of a valid run could not be judged, naming the figure and what it lacks.
QString notEvaluableReason(const core::BrakeRunResult &r, const QString &id)
{
    if (id == QLatin1String("lane")) {
        // Formula (10) needs d, the yaw angle, the vehicle's L and W and the lane width W_x.
        if (!std::isfinite(r.vehicleLengthM) || !std::isfinite(r.vehicleWidthM))
            return ResultsView::tr("lane departure Δd not evaluable: enter the vehicle's length "
                                   "and width in the inspection data");
        if (!std::isfinite(r.laneWidthM))
            return ResultsView::tr("lane departure Δd not evaluable: enter the lane width in "
                                   "the inspection data");
        if (!std::isfinite(r.stopOffsetM))
            return ResultsView::tr("lane departure Δd not evaluable: no stop offset from the "
                                   "baseline (GB/T 44415-2024 7.7.1)");
        if (!std::isfinite(r.yawDeg))
            return ResultsView::tr("lane departure Δd not evaluable: no yaw angle (GB/T "
                                   "44415-2024 7.6)");
        return ResultsView::tr("lane departure Δd not evaluable");
    }
    if (id == QLatin1String("coordination_time"))
        return ResultsView::tr("brake coordination time t_r not evaluable");
    return ResultsView::tr("%1 not evaluable").arg(Labels::verdictName(id));
}

} // namespace

ResultsView::ResultsView(QWidget *parent) : QWidget(parent)
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    m_banner = new QLabel(this);
    m_banner->setWordWrap(true);
    m_banner->setTextFormat(Qt::PlainText);
    m_banner->setMargin(6);
    QFont f = m_banner->font();
    f.setPointSizeF(f.pointSizeF() * 1.15);
    f.setBold(true);
    m_banner->setFont(f);
    m_banner->setAutoFillBackground(true);
    layout->addWidget(m_banner);
    m_tree = new QTreeWidget(this);
    m_tree->setColumnCount(ColCount);
    m_tree->setRootIsDecorated(true);
    m_tree->setAlternatingRowColors(true);
    // Limits, verdicts and clauses as wide as their texts, items and values share the rest and wrap: nothing is cut
    // or needs a horizontal scroll on a laptop screen (docs/gui.md, "Small screens").
    m_tree->setWordWrap(true);
    m_tree->setTextElideMode(Qt::ElideNone);
    m_tree->header()->setStretchLastSection(false);
    m_tree->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_tree->header()->setSectionResizeMode(ColItem, QHeaderView::Stretch);
    m_tree->header()->setSectionResizeMode(ColValue, QHeaderView::Stretch);
    m_tree->setUniformRowHeights(false); // wrapped rows are taller
    m_tree->setItemDelegate(new WrappingDelegate(m_tree));
    connect(m_tree->header(), &QHeaderView::sectionResized, m_tree,
            [this] { m_tree->doItemsLayout(); });
    layout->addWidget(m_tree);
    rebuild();
}

void ResultsView::setUnits(const Units &units)
{
    m_units = units;
    rebuild();
}

void ResultsView::clear()
{
    m_hasRun = false;
    rebuild();
}

void ResultsView::setRun(const core::RecordedRun &log, const core::BrakeRunResult &run,
                         const core::LimitPreset *preset, const QString &presetName, int number)
{
    m_run = run;
    m_number = number > 0 ? number : run.index + 1;
    m_run.series = core::RunSeries(); // the view needs no samples
    m_format = log.format;
    m_originSource = log.originSource;
    m_receiver = log.receiver;
    m_rejected = log.rejectedMessages;
    m_warnings = log.warnings;
    m_absoluteTime = log.absoluteTime;
    m_preset = preset ? std::optional<core::LimitPreset>(*preset) : std::nullopt;
    m_presetName = presetName;
    m_hasRun = true;
    rebuild();
}

void ResultsView::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        rebuild();
    QWidget::changeEvent(event);
}

void ResultsView::rebuild()
{
    m_tree->clear();
    m_tree->setHeaderLabels({tr("Item"), tr("Value"), tr("Limit"), tr("Verdict"),
                             tr("Clause")});
    QPalette pal = m_banner->palette();
    if (!m_hasRun) {
        m_banner->setText(tr("Open a log (File > Open) or drop it here."));
        pal.setColor(QPalette::Window, palette().color(QPalette::Window));
        pal.setColor(QPalette::WindowText, palette().color(QPalette::WindowText));
        m_banner->setPalette(pal);
        return;
    }
    const core::BrakeRunResult &r = m_run;
    const Units &u = m_units;

    // ---- Banner: valid? passes? what went wrong? -------------------------------------------
    // It says the failure with its value ("RTK fixed solution 0.0 % (required 100.0 %)"), not
    // the requirement: a run is invalid for the checks and the test conditions that fail.
    QStringList why;
    int notPassed = 0, notRecorded = 0;
    for (const core::CheckResult &c : r.checks)
        if (c.status == core::CheckStatus::NotRecorded) {
            ++notRecorded; // a deviation, not why the run is invalid
        } else if (c.status != core::CheckStatus::Pass) {
            why << Labels::checkFailure(c, u, m_absoluteTime);
            ++notPassed;
        }
    for (const core::CheckResult &c : r.environment)
        if (c.status == core::CheckStatus::Fail)
            why << Labels::checkFailure(c, u, m_absoluteTime);
    QString text;
    QColor back;
    if (!r.valid) {
        text = tr("Run %1: INVALID — %2").arg(m_number).arg(why.join(QStringLiteral("; ")));
        back = QColor(0xff, 0xe0, 0xa0);
    } else if (r.overall == core::CheckStatus::Pass) {
        text = tr("Run %1: PASS — valid run, every GB 7258 limit met").arg(m_number);
        back = QColor(0xc8, 0xee, 0xcf);
    } else if (r.overall == core::CheckStatus::Fail) {
        QStringList failed;
        for (const core::VerdictResult &v : r.verdicts)
            if (v.status == core::CheckStatus::Fail && v.id != QLatin1String("distance")
                && v.id != QLatin1String("mfdd"))
                failed << Labels::verdictFailure(r, v, u);
        text = tr("Run %1: FAIL — %2").arg(m_number).arg(failed.join(QStringLiteral("; ")));
        back = QColor(0xff, 0xc9, 0xc9);
    } else if (r.overall == core::CheckStatus::ConditionalPass
               || r.overall == core::CheckStatus::ConditionalFail) {
        // The guard band (ILAC-G8 4.2.2): a limit lies inside the interval ± U.
        QStringList near;
        for (const core::VerdictResult &v : r.verdicts)
            if ((v.status == core::CheckStatus::ConditionalPass
                 || v.status == core::CheckStatus::ConditionalFail)
                && v.id != QLatin1String("braking"))
                near << Labels::verdictName(v.id);
        text = r.overall == core::CheckStatus::ConditionalPass
            ? tr("Run %1: CONDITIONAL PASS — within the limit, but the uncertainty interval "
                 "reaches beyond it: %2")
                  .arg(m_number)
                  .arg(near.join(QStringLiteral(", ")))
            : tr("Run %1: CONDITIONAL FAIL — beyond the limit, but the uncertainty interval "
                 "reaches inside it: %2")
                  .arg(m_number)
                  .arg(near.join(QStringLiteral(", ")));
        back = r.overall == core::CheckStatus::ConditionalPass ? QColor(0xf3, 0xe9, 0xb5)
                                                               : QColor(0xf6, 0xd5, 0xb0);
    } else {
        // What could not be evaluated and why, in the operator's terms: the figure (Δd, t_r),
        // not the requirement it would be judged against.
        QStringList missing;
        for (const core::VerdictResult &v : r.verdicts)
            if (v.status == core::CheckStatus::NotEvaluable && v.id != QLatin1String("distance")
                && v.id != QLatin1String("mfdd"))
                missing << notEvaluableReason(r, v.id);
        text = m_preset ? tr("Run %1: valid, not judged — %2")
                              .arg(m_number)
                              .arg(missing.join(QStringLiteral("; ")))
                        : tr("Run %1: valid, not judged — choose a GB 7258 preset")
                              .arg(m_number);
        back = QColor(0xe4, 0xe4, 0xe4);
    }
    m_banner->setText(text);
    pal.setColor(QPalette::Window, back);
    pal.setColor(QPalette::WindowText, Qt::black);
    m_banner->setPalette(pal);

    auto section = [&](const QString &title) {
        auto *it = new QTreeWidgetItem(m_tree, {title});
        QFont f = it->font(0);
        f.setBold(true);
        it->setFont(0, f);
        it->setFirstColumnSpanned(true);
        it->setExpanded(true);
        return it;
    };
    auto row = [&](QTreeWidgetItem *parent, const QString &key, const QString &name,
                   const QString &value, const QString &limit = {},
                   std::optional<core::CheckStatus> status = std::nullopt,
                   const QString &clause = {}, const QString &tip = {}) {
        auto *it = new QTreeWidgetItem(parent, {name, value, limit,
                                                status ? Labels::status(*status) : QString(),
                                                clause});
        it->setData(ColItem, KeyRole, key);
        it->setTextAlignment(ColValue, Qt::AlignRight | Qt::AlignVCenter);
        it->setTextAlignment(ColLimit, Qt::AlignRight | Qt::AlignVCenter);
        if (status) {
            it->setForeground(ColVerdict, statusColor(*status));
            QFont f = it->font(ColVerdict);
            f.setBold(true);
            it->setFont(ColVerdict, f);
        }
        if (!tip.isEmpty())
            for (int c = 0; c < ColCount; ++c)
                it->setToolTip(c, tip);
        return it;
    };
    auto limitOf = [&](const QString &id) -> QString {
        const core::VerdictResult *v = verdict(r, id);
        return v ? Labels::verdictLimit(*v, u) : QString();
    };
    auto statusOf = [&](const QString &id) -> std::optional<core::CheckStatus> {
        const core::VerdictResult *v = verdict(r, id);
        return v ? std::optional<core::CheckStatus>(v->status) : std::nullopt;
    };
    const QString gbt = QStringLiteral("GB/T 44415 ");
    const QString gb = QStringLiteral("GB 7258 7.10.2");
    // ---- Measurement uncertainty (docs/uncertainty.md) ----------------------------------------
    // A figure reads "15.64 ± 0.05 m": U (k = 2) at the value's last digit, rounded up (GUM
    // 7.2.6); its row opens onto the budget: u, the interval, each input's contribution.
    const core::RunUncertainty &un = r.uncertainty;
    auto figU = [&](core::UncertainFigure f) -> const core::FigureUncertainty * {
        if (un.method == core::UncertaintyMethod::None)
            return nullptr;
        const core::FigureUncertainty &fu = un.figures[std::size_t(f)];
        return std::isfinite(fu.U) ? &fu : nullptr;
    };
    auto withU = [&](core::UncertainFigure f, double valueSi, double scale, int decimals,
                     const QString &suffix) -> QString {
        if (!std::isfinite(valueSi))
            return Units::missing();
        QString shown = u.formatNumber(valueSi * scale, decimals);
        if (const core::FigureUncertainty *fu = figU(f)) {
            const double p = std::pow(10.0, decimals);
            shown += QStringLiteral(" ± ") + u.formatNumber(std::ceil(fu->U * scale * p - 1e-6) / p, decimals);
        }
        return shown + suffix;
    };
    auto twoDigits = [&](double x) {
        return x > 0 && std::isfinite(x) ? std::clamp(1 - int(std::floor(std::log10(x))), 0, 6) : 3;
    };
    auto budgetRows = [&](QTreeWidgetItem *item, core::UncertainFigure f, double scale,
                          const QString &suffix) {
        const core::FigureUncertainty *fu = figU(f);
        if (!item || !fu)
            return;
        const int d = twoDigits(fu->u * scale);
        auto child = [&](const QString &key, const QString &name, const QString &value) {
            auto *c = new QTreeWidgetItem(item, {name, value});
            c->setData(ColItem, KeyRole, key);
            c->setTextAlignment(ColValue, Qt::AlignRight | Qt::AlignVCenter);
            return c;
        };
        const QString figKey = item->data(ColItem, KeyRole).toString();
        child(figKey + QStringLiteral(":u"), tr("Standard uncertainty u"),
              u.formatNumber(fu->u * scale, d) + suffix);
        child(figKey + QStringLiteral(":interval"),
              // Monte Carlo of the whole evaluation; or, in the GUM, the folded figures' interval
              // from their distribution (sampled, or in closed form from uncertainty model 3:
              // docs/uncertainty.md U8), not ±k·u.
              un.method == core::UncertaintyMethod::MonteCarlo
                  ? tr("Coverage interval, about 95 % (Monte Carlo)")
                  : fu->monteCarlo ? tr("Coverage interval, about 95 % (from its distribution)")
                                   : tr("Coverage interval, about 95 % (k = 2)"),
              u.formatNumber(fu->low * scale, d) + QStringLiteral(" … ")
                  + u.formatNumber(fu->high * scale, d) + suffix);
        const double var = fu->u * fu->u;
        for (const core::BudgetContribution &b : fu->budget) {
            if (!(b.u > 0))
                continue;
            child(figKey + QStringLiteral(":") + b.input, Labels::uncertaintyInput(b.input),
                  tr("%1 (%2 %)")
                      .arg(u.formatNumber(b.u * scale, d) + suffix)
                      .arg(u.formatNumber(var > 0 ? 100.0 * b.u * b.u / var : 0.0, 0)));
        }
        item->setExpanded(false);
    };
    const double vScale = u.speed(1.0);
    const QString vSuffix = u' ' + u.speedSymbol();
    const QString mSuffix = QStringLiteral(" m");
    const QString aSuffix = QStringLiteral(" m/s²");

    // ---- Clause 7 figures --------------------------------------------------------------------
    QTreeWidgetItem *fig = section(tr("Results (GB/T 44415-2024 clause 7)"));
    using UF = core::UncertainFigure;
    budgetRows(row(fig, QStringLiteral("v_a0"), tr("Initial braking speed v_a0"),
                   withU(UF::InitialSpeed, r.vA0Mps, vScale, 2, vSuffix), {}, std::nullopt,
                   gbt + QStringLiteral("7.1")),
               UF::InitialSpeed, vScale, vSuffix);
    budgetRows(row(fig, QStringLiteral("braking_distance"), tr("Braking distance S"),
                   withU(UF::BrakingDistance, r.brakingDistanceM, 1.0, 2, mSuffix), {},
                   std::nullopt, gbt + QStringLiteral("7.2")),
               UF::BrakingDistance, 1.0, mSuffix);
    QTreeWidgetItem *mfddRow = row(fig, QStringLiteral("mfdd"), tr("Mean fully developed deceleration MFDD"),
        withU(UF::Mfdd, r.mfddMps2, 1.0, 2, aSuffix), limitOf(QStringLiteral("mfdd")),
        statusOf(QStringLiteral("mfdd")), gbt + QStringLiteral("7.3"),
        tr("v_b = %1, v_e = %2, S_b = %3, S_e = %4")
            .arg(u.formatSpeed(r.vBMps), u.formatSpeed(r.vEMps), u.formatDistance(r.sBM),
                 u.formatDistance(r.sEM)));
    budgetRows(mfddRow, UF::Mfdd, 1.0, aSuffix);
    QTreeWidgetItem *trRow = row(fig, QStringLiteral("coordination_time"), tr("Brake coordination time t_r"),
        withU(UF::CoordinationTime, r.coordinationTimeS, 1.0, 3, QStringLiteral(" s")),
        limitOf(QStringLiteral("coordination_time")),
        statusOf(QStringLiteral("coordination_time")), gbt + QStringLiteral("7.4"),
        tr("threshold %1 (%2)")
            .arg(u.formatDecel(r.coordinationThresholdMps2),
                 Labels::coordinationReference(r.coordinationReference)));
    budgetRows(trRow, UF::CoordinationTime, 1.0, QStringLiteral(" s"));
    // v_a0 too far from v'_0: S_norm and ΔS are not evaluable, and the row says why (R14).
    QString nominalWhy;
    for (const core::Note &n : r.noteCodes)
        if (n.code == core::NoteCode::NominalSpeedOutOfRange)
            nominalWhy = Labels::note(n, u, m_absoluteTime);
    budgetRows(row(fig, QStringLiteral("corrected_distance"),
                   tr("Corrected braking distance S_norm (at %1)").arg(u.formatSpeed(r.nominalSpeedMps)),
                   nominalWhy.isEmpty()
                       ? withU(UF::CorrectedDistance, r.correctedDistanceM, 1.0, 2, mSuffix)
                       : tr("not evaluable"),
                   limitOf(QStringLiteral("distance")),
                   statusOf(QStringLiteral("distance")), gbt + QStringLiteral("7.5"), nominalWhy),
               UF::CorrectedDistance, 1.0, mSuffix);
    // Short enough for one line of the item column at 1366 × 768 (docs/gui.md).
    row(fig, QStringLiteral("distance_correction"), tr("Correction ΔS = S_norm − S"),
        nominalWhy.isEmpty() ? u.formatDistance(r.distanceCorrectionM) : tr("not evaluable"), {},
        std::nullopt, gbt + QStringLiteral("7.5 (8)"),
        nominalWhy.isEmpty()
            ? tr("Distance correction from v_a0 = %1 to v'0 = %2")
                  .arg(u.formatSpeed(r.vA0Mps), u.formatSpeed(r.nominalSpeedMps))
            : nominalWhy);
    budgetRows(row(fig, QStringLiteral("yaw"), tr("Yaw angle Δψ"),
                   withU(UF::Yaw, r.yawDeg, 1.0, 2, QStringLiteral("°")), {}, std::nullopt,
                   gbt + QStringLiteral("7.6"),
                   tr("ψ_a0 = %1, ψ_d = %2").arg(u.formatAngle(r.headingA0Deg),
                                                u.formatAngle(r.headingStopDeg))),
               UF::Yaw, 1.0, QStringLiteral("°"));
    budgetRows(row(fig, QStringLiteral("stop_offset"), tr("Stop offset from the baseline d"),
                   withU(UF::StopOffset, r.stopOffsetM, 1.0, 3, mSuffix), {}, std::nullopt,
                   gbt + QStringLiteral("7.7.1"),
                   tr("signed (+ left of travel): %1").arg(u.formatDistance(r.stopOffsetSignedM, 3))),
               UF::StopOffset, 1.0, mSuffix);
    budgetRows(row(fig, QStringLiteral("lateral_deviation"), tr("Lateral path deviation"),
                   withU(UF::LateralDeviation, r.lateralDeviationM, 1.0, 3, mSuffix), {},
                   std::nullopt, QStringLiteral("GB/T 44415 A.1")),
               UF::LateralDeviation, 1.0, mSuffix);
    QString laneValue = withU(UF::LaneDeparture, r.laneDepartureM, 1.0, Labels::laneDecimals(), mSuffix);
    if (std::isfinite(r.laneDepartureM))
        laneValue += r.laneDepartureM > 0 ? tr(" (leaves the lane)") : tr(" (inside)");
    budgetRows(row(fig, QStringLiteral("lane_departure"), tr("Lane departure Δd"), laneValue,
        limitOf(QStringLiteral("lane")), statusOf(QStringLiteral("lane")),
        gbt + QStringLiteral("7.7.2"),
        tr("W_x = %1, L = %2, W = %3")
            .arg(u.formatDistance(r.laneWidthM), u.formatDistance(r.vehicleLengthM),
                 u.formatDistance(r.vehicleWidthM))),
               UF::LaneDeparture, 1.0, mSuffix);

    // ---- GB 7258 verdict ---------------------------------------------------------------------
    QTreeWidgetItem *ver = section(m_preset ? tr("Verdict, GB 7258-2017: %1").arg(m_presetName)
                                            : tr("Verdict, GB 7258-2017: no preset chosen"));
    for (const core::VerdictResult &v : r.verdicts) {
        if (v.id == QLatin1String("distance") || v.id == QLatin1String("mfdd"))
            continue; // shown with their figures above; "braking" combines them
        QString value, limit;
        if (v.id == QLatin1String("braking")) {
            const core::VerdictResult *d = verdict(r, QStringLiteral("distance"));
            const core::VerdictResult *m = verdict(r, QStringLiteral("mfdd"));
            value = tr("S_norm %1, MFDD %2")
                        .arg(d ? u.formatDistance(d->measured) : Units::missing(),
                             m ? u.formatDecel(m->measured) : Units::missing());
            limit = tr("S_norm %1 or MFDD %2")
                        .arg(d ? Labels::verdictLimit(*d, u) : Units::missing(),
                             m ? Labels::verdictLimit(*m, u) : Units::missing());
        } else {
            value = v.id == QLatin1String("lane") ? u.formatDistance(v.measured, Labels::laneDecimals())
                                                  : u.formatWithUnit(v.measured, v.unit);
            limit = Labels::verdictLimit(v, u);
        }
        QTreeWidgetItem *vr = row(ver, QStringLiteral("verdict:") + v.id, Labels::verdictName(v.id),
                                  value, limit, v.status, gb, Labels::note(v.reason, u, m_absoluteTime));
        if (std::isfinite(v.conformanceProbability) && r.valid) { // an invalid run: not judged
            auto *p = new QTreeWidgetItem(vr, {tr("Probability that the vehicle conforms"),
                                               u.formatNumber(100.0 * v.conformanceProbability, 1)
                                                   + QStringLiteral(" %")});
            p->setData(ColItem, KeyRole, QStringLiteral("probability:") + v.id);
            p->setTextAlignment(ColValue, Qt::AlignRight | Qt::AlignVCenter);
            vr->setExpanded(true);
        }
    }
    row(ver, QStringLiteral("overall"), tr("Overall"), Labels::runStatus(r), {},
        r.valid ? std::optional<core::CheckStatus>(r.overall)
                : std::optional<core::CheckStatus>(core::CheckStatus::NotEvaluable));
    if (!r.verdicts.empty())
        row(ver, QStringLiteral("decision_rule"), tr("Decision rule"),
            Labels::decisionRule(r.verdicts.front().rule), {}, std::nullopt,
            QStringLiteral("ILAC-G8:09/2019"),
            tr("Simple acceptance compares the measured value with the limit. With the guard "
               "band a verdict is pass or fail only when the whole interval ± U lies on one side "
               "of the limit; otherwise it is a conditional pass or conditional fail."));
    {
        QString method = Labels::uncertaintyMethod(un.method);
        if (un.method == core::UncertaintyMethod::MonteCarlo)
            method += tr(", %n trials", nullptr, int(std::min<qint64>(un.trials, INT_MAX)));
        row(ver, QStringLiteral("uncertainty_method"), tr("Measurement uncertainty"), method, {},
            std::nullopt, un.method == core::UncertaintyMethod::MonteCarlo
                              ? QStringLiteral("JJF 1059.2-2012")
                              : QStringLiteral("JJF 1059.1-2012"),
            tr("U = k·u with k = 2 (about 95 %). Open a figure's row for its budget."));
    }

    // An invalid run is not judged: its verdicts (with their figures and in this section) say so
    // instead of a pass or fail that no measurement under the test conditions made.
    if (!r.valid)
        for (QTreeWidgetItemIterator it(m_tree); *it; ++it) {
            const QString key = (*it)->data(ColItem, KeyRole).toString();
            QString id = key.startsWith(QLatin1String("verdict:")) ? key.mid(8)
                : key == QLatin1String("corrected_distance")      ? QStringLiteral("distance")
                : key == QLatin1String("lane_departure")          ? QStringLiteral("lane")
                : key == QLatin1String("mfdd") || key == QLatin1String("coordination_time")
                ? key
                : QString();
            if (key == QLatin1String("overall") && !r.verdicts.empty()) {
                (*it)->setText(ColVerdict, Labels::verdictStatus(r, r.verdicts.front()));
                continue;
            }
            const core::VerdictResult *v = id.isEmpty() ? nullptr : verdict(r, id);
            if (!v)
                continue;
            (*it)->setText(ColVerdict, Labels::verdictStatus(r, *v));
            (*it)->setForeground(ColVerdict, statusColor(Labels::shownVerdictStatus(r, *v)));
        }

    // ---- Validity checks ---------------------------------------------------------------------
    QTreeWidgetItem *chk = section(
        notPassed > 0     ? tr("Validity checks: %1 not passed").arg(notPassed)
        : notRecorded > 0 ? tr("Validity checks: all recorded ones passed, %1 not recorded")
                                .arg(notRecorded)
                          : tr("Validity checks: all passed"));
    auto slopeText = [&](double ratio) {
        return std::isfinite(ratio) ? u.formatNumber(ratio * 100.0, 2) + QStringLiteral(" %")
                                    : Units::missing();
    };
    auto checkRows = [&](QTreeWidgetItem *parent, const std::vector<core::CheckResult> &list,
                         const QString &keyPrefix) {
        for (const core::CheckResult &c : list)
            row(parent, keyPrefix + c.id, Labels::checkName(c.id),
                Labels::checkValue(c, u, m_absoluteTime), Labels::checkLimit(c, u), c.status,
                c.clause, Labels::note(c.reason, u, m_absoluteTime));
    };
    checkRows(chk, r.checks, QStringLiteral("check:"));
    // ---- Test conditions of the form (GB/T 44415-2024 5.1, 5.2.2): one out of range makes the
    // run invalid (docs/clause7-readings.md R13); one not given is a deviation.
    if (!r.environment.empty()) {
        const auto failed = std::count_if(r.environment.begin(), r.environment.end(),
                                          [](const core::CheckResult &c) {
                                              return c.status == core::CheckStatus::Fail;
                                          });
        QTreeWidgetItem *env = section(failed == 0
                                           ? tr("Test conditions (GB/T 44415-2024 5.1, 5.2.2): "
                                                "none out of range")
                                           : tr("Test conditions (GB/T 44415-2024 5.1, 5.2.2): "
                                                "%1 out of range").arg(failed));
        checkRows(env, r.environment, QStringLiteral("environment:"));
    }

    // ---- Processing --------------------------------------------------------------------------
    QTreeWidgetItem *proc = section(tr("Processing"));
    row(proc, QStringLiteral("filter"), tr("Filtering"), Labels::filterMode(r.filter), {},
        std::nullopt, QStringLiteral("ISO 15037-2 4.3.5"));
    row(proc, QStringLiteral("heading_source"), tr("Heading source"),
        Labels::headingSource(r.headingSource));
    row(proc, QStringLiteral("antenna"), tr("Main antenna from the vehicle centre"),
        tr("%1 ahead, %2 left").arg(u.formatDistance(r.antennaForwardM),
                                    u.formatDistance(r.antennaLeftM)),
        {}, std::nullopt, gbt + QStringLiteral("6.2.3"));
    {
        QString grade = slopeText(r.roadSlopeSigned);
        if (std::isfinite(r.roadSlopeSigned) && r.roadSlopeSigned != 0.0)
            grade += r.roadSlopeSigned > 0 ? tr(" uphill") : tr(" downhill");
        row(proc, QStringLiteral("road_slope"), tr("Steepest longitudinal grade (50 m)"), grade,
            QStringLiteral("≤ 1.00 %"), std::nullopt, gbt + QStringLiteral("5.2.2"),
            tr("over %1 of track").arg(u.formatDistance(r.roadSlopeTrackM, 1)));
    }
    row(proc, QStringLiteral("tr_reference"), tr("t_r threshold"),
        Labels::coordinationReference(r.coordinationReference) + QStringLiteral(": ")
            + u.formatDecel(r.coordinationThresholdMps2),
        {}, std::nullopt, gbt + QStringLiteral("7.4"));
    row(proc, QStringLiteral("decoder"), tr("Log format"), m_format);
    {
        // What the log says of its receiver (the names as the receiver gives them).
        QString rx = QStringList{m_receiver.vendor, m_receiver.model}.join(QLatin1Char(' ')).trimmed();
        QStringList more;
        if (!m_receiver.serial.isEmpty())
            more << tr("serial number %1").arg(m_receiver.serial);
        if (!m_receiver.firmware.isEmpty())
            more << tr("firmware %1").arg(m_receiver.firmware);
        if (!more.isEmpty())
            rx = rx.isEmpty() ? more.join(tr(", ")) : rx + tr(", ") + more.join(tr(", "));
        row(proc, QStringLiteral("receiver"), tr("Receiver"),
            rx.isEmpty() ? tr("Not stated in the log") : rx, {}, std::nullopt,
            QStringLiteral("GB/T 44415 5.4.1.1"));
        QStringList used;
        if (!m_receiver.constellations.isEmpty())
            used << m_receiver.constellations.join(QStringLiteral(", "));
        if (!m_receiver.frequencies.isEmpty())
            used << m_receiver.frequencies.join(QStringLiteral(", "));
        row(proc, QStringLiteral("receiver_signals"), tr("Constellations and frequencies used"),
            used.isEmpty() ? tr("Not stated in the log") : used.join(QStringLiteral("; ")));
    }
    QString origin;
    switch (m_originSource) {
    case core::OriginSource::FirstEpoch:
        origin = tr("First epoch");
        break;
    case core::OriginSource::BaseStationMessage:
        origin = tr("Base station message");
        break;
    case core::OriginSource::UserSetting:
        origin = tr("Base station from the settings");
        break;
    case core::OriginSource::File:
        origin = tr("From the file");
        break;
    case core::OriginSource::Unknown:
        origin = tr("Unknown");
        break;
    }
    row(proc, QStringLiteral("origin"), tr("ENU origin"), origin, {}, std::nullopt,
        QStringLiteral("GB/T 44415 5.4.1.5"));
    row(proc, QStringLiteral("rejected"), tr("Rejected messages"), QString::number(m_rejected));

    // ---- Notes -------------------------------------------------------------------------------
    // Why each check did not pass (also the check's tooltip), then the core's notes; a reason
    // that is also a note (the pedal event outside the data) is listed once.
    QStringList lines;
    for (const core::CheckResult &c : r.checks) {
        if (c.status == core::CheckStatus::Pass || c.reason.isEmpty())
            continue;
        const bool alsoNote = std::any_of(r.noteCodes.begin(), r.noteCodes.end(),
                                          [&](const core::Note &n) {
                                              return n.code == c.reason.code;
                                          });
        if (!alsoNote)
            lines << tr("%1: %2").arg(Labels::checkName(c.id),
                                      Labels::note(c.reason, u, m_absoluteTime));
    }
    for (const core::Note &n : r.noteCodes)
        lines << Labels::note(n, u, m_absoluteTime);
    if (!lines.isEmpty()) {
        QTreeWidgetItem *notes = section(tr("Notes from the evaluation"));
        for (int i = 0; i < lines.size(); ++i) {
            auto *it = new QTreeWidgetItem(notes, {lines.at(i)});
            it->setData(ColItem, KeyRole, QStringLiteral("note:%1").arg(i));
            it->setFirstColumnSpanned(true);
        }
    }
    // ---- Deviations from the standard (ISO 15037-2 5.1) -------------------------------------
    if (!r.deviations.empty()) {
        QTreeWidgetItem *dev = section(tr("Deviations from the standard (ISO 15037-2 5.1): %1")
                                           .arg(r.deviations.size()));
        for (std::size_t i = 0; i < r.deviations.size(); ++i) {
            auto *it = new QTreeWidgetItem(
                dev, {Labels::deviation(r.deviations[i], u, m_absoluteTime)});
            it->setData(ColItem, KeyRole, QStringLiteral("deviation:%1").arg(i));
            it->setFirstColumnSpanned(true);
        }
    }
    // ---- What reading the log found (rejected messages, gaps, the time base) -----------------
    if (!m_warnings.empty()) {
        QTreeWidgetItem *dec = section(tr("Messages from reading the log: %1").arg(m_warnings.size()));
        dec->setData(ColItem, KeyRole, QStringLiteral("decoding"));
        constexpr std::size_t kShown = 100; // the decoder stores at most 200 and counts the rest
        for (std::size_t i = 0; i < std::min(m_warnings.size(), kShown); ++i) {
            auto *it = new QTreeWidgetItem(dec, {Labels::warningDetail(m_warnings[i])});
            it->setData(ColItem, KeyRole, QStringLiteral("decoding:%1").arg(i));
            it->setFirstColumnSpanned(true);
        }
        if (m_warnings.size() > kShown) {
            auto *it = new QTreeWidgetItem(
                dec, {tr("… and %1 more (brakelab-cli analyze lists them all)")
                          .arg(m_warnings.size() - kShown)});
            it->setFirstColumnSpanned(true);
        }
        dec->setExpanded(m_warnings.size() <= 5);
    }
}

QTreeWidgetItem *ResultsView::find(const QString &key) const
{
    for (int i = 0; i < m_tree->topLevelItemCount(); ++i) {
        QTreeWidgetItem *top = m_tree->topLevelItem(i);
        for (int j = 0; j < top->childCount(); ++j)
            if (top->child(j)->data(ColItem, KeyRole).toString() == key)
                return top->child(j);
    }
    return nullptr;
}

QString ResultsView::valueText(const QString &key) const
{
    const QTreeWidgetItem *it = find(key);
    return it ? it->text(ColValue) : QString();
}

QString ResultsView::limitText(const QString &key) const
{
    const QTreeWidgetItem *it = find(key);
    return it ? it->text(ColLimit) : QString();
}

QString ResultsView::verdictText(const QString &key) const
{
    const QTreeWidgetItem *it = find(key);
    return it ? it->text(ColVerdict) : QString();
}

QString ResultsView::detailText(const QString &key) const
{
    const QTreeWidgetItem *it = find(key);
    return it ? it->toolTip(ColItem) : QString();
}

QStringList ResultsView::noteTexts() const
{
    QStringList out;
    for (int i = 0; const QTreeWidgetItem *it = find(QStringLiteral("note:%1").arg(i)); ++i)
        out << it->text(ColItem);
    return out;
}

QStringList ResultsView::deviationTexts() const
{
    QStringList out;
    for (int i = 0; const QTreeWidgetItem *it = find(QStringLiteral("deviation:%1").arg(i)); ++i)
        out << it->text(ColItem);
    return out;
}

QStringList ResultsView::decodingTexts() const
{
    QStringList out;
    for (int i = 0; const QTreeWidgetItem *it = find(QStringLiteral("decoding:%1").arg(i)); ++i)
        out << it->text(ColItem);
    return out;
}

QString ResultsView::bannerText() const
{
    return m_banner->text();
}

} // namespace brakelab::ui
