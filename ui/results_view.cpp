// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/results_view.h"

#include "ui/labels.h"

#include <QEvent>
#include <QFontMetrics>
#include <QHeaderView>
#include <QLabel>
#include <QStyle>
#include <QStyledItemDelegate>
#include <QTreeWidget>
#include <QTreeWidgetItemIterator>
#include <QVBoxLayout>

#include <algorithm>
#include <climits>
#include <cmath>
#include <optional>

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
            && m_tree->header()->sectionResizeMode(index.column()) == QHeaderView::ResizeToContents)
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

/// Why a run is invalid: the failures of its checks and of its test conditions, with their
/// values ("RTK fixed solution 0.0 % (required 100.0 %)"). A check not recorded is a deviation,
/// not a reason.
QStringList invalidReasons(const core::BrakeRunResult &r, const Units &u, bool absoluteTime)
{
    QStringList why;
    for (const core::CheckResult &c : r.checks)
        if (c.status != core::CheckStatus::NotRecorded && c.status != core::CheckStatus::Pass)
            why << Labels::checkFailure(c, u, absoluteTime);
    for (const core::CheckResult &c : r.environment)
        if (c.status == core::CheckStatus::Fail)
            why << Labels::checkFailure(c, u, absoluteTime);
    return why;
}

/// The verdicts of status `s` that the banner names: "braking" stands for its S_norm and MFDD.
std::vector<const core::VerdictResult *> shownVerdicts(const core::BrakeRunResult &r,
                                                       core::CheckStatus s)
{
    std::vector<const core::VerdictResult *> out;
    for (const core::VerdictResult &v : r.verdicts)
        if (v.status == s && v.id != QLatin1String("distance") && v.id != QLatin1String("mfdd"))
            out.push_back(&v);
    return out;
}

/// The guard band (ILAC-G8 4.2.2): the verdicts whose limit lies inside the interval ± U.
QStringList nearLimit(const core::BrakeRunResult &r)
{
    QStringList near;
    for (const core::VerdictResult &v : r.verdicts)
        if ((v.status == core::CheckStatus::ConditionalPass
             || v.status == core::CheckStatus::ConditionalFail)
            && v.id != QLatin1String("braking"))
            near << Labels::verdictName(v.id);
    return near;
}

/// A bold section heading spanning the row, open.
QTreeWidgetItem *addSection(QTreeWidget *tree, const QString &title)
{
    auto *it = new QTreeWidgetItem(tree, {title});
    QFont f = it->font(0);
    f.setBold(true);
    it->setFont(0, f);
    it->setFirstColumnSpanned(true);
    it->setExpanded(true);
    return it;
}

/// One row: item, value and limit right-aligned, the verdict in its colour, the clause; `tip` on
/// every cell.
QTreeWidgetItem *addRow(QTreeWidgetItem *parent, const QString &key, const QString &name,
                        const QString &value, const QString &limit = {},
                        std::optional<core::CheckStatus> status = std::nullopt,
                        const QString &clause = {}, const QString &tip = {})
{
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
}

/// A line spanning the row (notes, deviations, messages of the decoder).
QTreeWidgetItem *addLine(QTreeWidgetItem *parent, const QString &text, const QString &key = {})
{
    auto *it = new QTreeWidgetItem(parent, {text});
    if (!key.isEmpty())
        it->setData(ColItem, KeyRole, key);
    it->setFirstColumnSpanned(true);
    return it;
}

/// The rows of a list of checks (validity checks, test conditions), keyed `keyPrefix` + id.
void addCheckRows(QTreeWidgetItem *parent, const std::vector<core::CheckResult> &list,
                  const QString &keyPrefix, const Units &u, bool absoluteTime)
{
    for (const core::CheckResult &c : list)
        addRow(parent, keyPrefix + c.id, Labels::checkName(c.id),
               Labels::checkValue(c, u, absoluteTime), Labels::checkLimit(c, u), c.status,
               c.clause, Labels::note(c.reason, u, absoluteTime));
}

QString verdictLimitOf(const core::BrakeRunResult &r, const QString &id, const Units &u)
{
    const core::VerdictResult *v = verdict(r, id);
    return v ? Labels::verdictLimit(*v, u) : QString();
}

std::optional<core::CheckStatus> verdictStatusOf(const core::BrakeRunResult &r, const QString &id)
{
    const core::VerdictResult *v = verdict(r, id);
    return v ? std::optional<core::CheckStatus>(v->status) : std::nullopt;
}

/// Decimals that show `x` with two significant digits (3 when it is not a positive number).
int twoDigits(double x)
{
    return x > 0 && std::isfinite(x) ? std::clamp(1 - int(std::floor(std::log10(x))), 0, 6) : 3;
}

/// The measurement uncertainty of the figures (docs/uncertainty.md): a figure reads
/// "15.64 ± 0.05 m", U (k = 2) at the value's last digit, rounded up (GUM 7.2.6); its row opens
/// onto the budget: u, the interval, each input's contribution.
class FigureUncertainties
{
public:
    FigureUncertainties(const core::RunUncertainty &un, const Units &u) : m_un(un), m_u(u) {}

    /// The figure's uncertainty, or null when it was not evaluated.
    const core::FigureUncertainty *of(core::UncertainFigure f) const
    {
        if (m_un.method == core::UncertaintyMethod::None)
            return nullptr;
        const core::FigureUncertainty &fu = m_un.figures[std::size_t(f)];
        return std::isfinite(fu.U) ? &fu : nullptr;
    }

    /// "15.64 ± 0.05 m" (the value alone when its uncertainty was not evaluated).
    QString withU(core::UncertainFigure f, double valueSi, double scale, int decimals,
                  const QString &suffix) const
    {
        if (!std::isfinite(valueSi))
            return Units::missing();
        QString shown = m_u.formatNumber(valueSi * scale, decimals);
        if (const core::FigureUncertainty *fu = of(f)) {
            const double p = std::pow(10.0, decimals);
            shown += QStringLiteral(" ± ") + m_u.formatNumber(std::ceil(fu->U * scale * p - 1e-6) / p, decimals);
        }
        return shown + suffix;
    }

    /// The budget under a figure's row (closed): u, the coverage interval, each input's share.
    void addBudgetRows(QTreeWidgetItem *item, core::UncertainFigure f, double scale,
                       const QString &suffix) const
    {
        const core::FigureUncertainty *fu = of(f);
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
        child(figKey + QStringLiteral(":u"), ResultsView::tr("Standard uncertainty u"),
              m_u.formatNumber(fu->u * scale, d) + suffix);
        child(figKey + QStringLiteral(":interval"), intervalName(*fu),
              m_u.formatNumber(fu->low * scale, d) + QStringLiteral(" … ")
                  + m_u.formatNumber(fu->high * scale, d) + suffix);
        const double var = fu->u * fu->u;
        for (const core::BudgetContribution &b : fu->budget) {
            if (!(b.u > 0))
                continue;
            child(figKey + QStringLiteral(":") + b.input, Labels::uncertaintyInput(b.input),
                  ResultsView::tr("%1 (%2 %)")
                      .arg(m_u.formatNumber(b.u * scale, d) + suffix)
                      .arg(m_u.formatNumber(var > 0 ? 100.0 * b.u * b.u / var : 0.0, 0)));
        }
        item->setExpanded(false);
    }

private:
    /// Monte Carlo of the whole evaluation; or, in the GUM, the folded figures' interval from
    /// their distribution (sampled, or in closed form from uncertainty model 3:
    /// docs/uncertainty.md U8), not ±k·u.
    QString intervalName(const core::FigureUncertainty &fu) const
    {
        return m_un.method == core::UncertaintyMethod::MonteCarlo
            ? ResultsView::tr("Coverage interval, about 95 % (Monte Carlo)")
            : fu.monteCarlo ? ResultsView::tr("Coverage interval, about 95 % (from its distribution)")
                            : ResultsView::tr("Coverage interval, about 95 % (k = 2)");
    }

    const core::RunUncertainty &m_un;
    const Units &m_u;
};

/// Where the ENU origin came from (GB/T 44415 5.4.1.5).
QString originText(core::OriginSource source)
{
    switch (source) {
    case core::OriginSource::FirstEpoch:
        return ResultsView::tr("First epoch");
    case core::OriginSource::BaseStationMessage:
        return ResultsView::tr("Base station message");
    case core::OriginSource::UserSetting:
        return ResultsView::tr("Base station from the settings");
    case core::OriginSource::File:
        return ResultsView::tr("From the file");
    case core::OriginSource::Unknown:
        return ResultsView::tr("Unknown");
    }
    return QString();
}

const QString kGbt = QStringLiteral("GB/T 44415 ");
const QString kGb7258 = QStringLiteral("GB 7258 7.10.2");
const QString kMetres = QStringLiteral(" m");
const QString kMps2 = QStringLiteral(" m/s²");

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
    m_tree->viewport()->installEventFilter(this);
    layout->addWidget(m_tree);
    rebuild();
}

bool ResultsView::eventFilter(QObject *watched, QEvent *event)
{
    if (watched == m_tree->viewport() && event->type() == QEvent::Resize)
        fitNarrowColumns();
    return QWidget::eventFilter(watched, event);
}

void ResultsView::fitNarrowColumns()
{
    // A narrow view (a window snapped to half a screen): the limits' and clauses' columns as
    // wide as their texts (a verdict's "S_norm ≤ 19.00 m or MFDD ≥ 6.20 m/s²") would leave the
    // items and the values a few pixels, cutting their words. They then share at most half of
    // what the verdicts leave, in proportion to their texts, and wrap as the items do
    // (docs/gui.md, "Small screens").
    if (m_fitting)
        return;
    m_fitting = true;
    QHeaderView *h = m_tree->header();
    // The texts' own widths (a column's size hint would be the wrapped one once it wraps).
    const int pad = 2 * m_tree->style()->pixelMetric(QStyle::PM_FocusFrameHMargin, nullptr, m_tree) + 8;
    int natural[2] = {h->sectionSizeHint(ColLimit), h->sectionSizeHint(ColClause)};
    for (QTreeWidgetItemIterator it(m_tree); *it; ++it)
        for (int k = 0; k < 2; ++k) {
            const int col = k == 0 ? ColLimit : ColClause;
            if (const QString t = (*it)->text(col); !t.isEmpty())
                natural[k] = std::max(natural[k],
                                      QFontMetrics((*it)->font(col)).horizontalAdvance(t) + pad);
        }
    const int share = (m_tree->viewport()->width() - h->sectionSize(ColVerdict)) / 2;
    const bool wrap = natural[0] + natural[1] > share && share > 0;
    for (int k = 0; k < 2; ++k) {
        const int col = k == 0 ? ColLimit : ColClause;
        if (!wrap) {
            if (h->sectionResizeMode(col) != QHeaderView::ResizeToContents)
                h->setSectionResizeMode(col, QHeaderView::ResizeToContents);
            continue;
        }
        const int width = std::max(h->sectionSizeHint(col),
                                   int(qint64(share) * natural[k] / (natural[0] + natural[1])));
        if (h->sectionResizeMode(col) != QHeaderView::Interactive)
            h->setSectionResizeMode(col, QHeaderView::Interactive);
        if (std::abs(h->sectionSize(col) - width) > 2)
            h->resizeSection(col, width);
    }
    m_fitting = false;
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
    if (!m_hasRun) {
        QPalette pal = m_banner->palette();
        m_banner->setText(tr("Open a log (File > Open) or drop it here."));
        pal.setColor(QPalette::Window, palette().color(QPalette::Window));
        pal.setColor(QPalette::WindowText, palette().color(QPalette::WindowText));
        m_banner->setPalette(pal);
        return;
    }
    showBanner();
    addFigures();
    addVerdicts();
    markUnjudgedVerdicts();
    addValidityChecks();
    addTestConditions();
    addProcessing();
    addNotes();
    addDeviations();
    addDecodingMessages();
    fitNarrowColumns();
}

// ---- Banner: valid? passes? what went wrong? -----------------------------------------------
// It says the failure with its value, not the requirement: a run is invalid for the checks and
// the test conditions that fail.
void ResultsView::showBanner()
{
    const core::BrakeRunResult &r = m_run;
    const Units &u = m_units;
    QString text;
    QColor back;
    if (!r.valid) {
        text = tr("Run %1: INVALID — %2")
                   .arg(m_number)
                   .arg(invalidReasons(r, u, m_absoluteTime).join(QStringLiteral("; ")));
        back = QColor(0xff, 0xe0, 0xa0);
    } else if (r.overall == core::CheckStatus::Pass) {
        text = tr("Run %1: PASS — valid run, every GB 7258 limit met").arg(m_number);
        back = QColor(0xc8, 0xee, 0xcf);
    } else if (r.overall == core::CheckStatus::Fail) {
        QStringList failed;
        for (const core::VerdictResult *v : shownVerdicts(r, core::CheckStatus::Fail))
            failed << Labels::verdictFailure(r, *v, u);
        text = tr("Run %1: FAIL — %2").arg(m_number).arg(failed.join(QStringLiteral("; ")));
        back = QColor(0xff, 0xc9, 0xc9);
    } else if (r.overall == core::CheckStatus::ConditionalPass
               || r.overall == core::CheckStatus::ConditionalFail) {
        const QStringList near = nearLimit(r);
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
        for (const core::VerdictResult *v : shownVerdicts(r, core::CheckStatus::NotEvaluable))
            missing << notEvaluableReason(r, v->id);
        text = m_preset ? tr("Run %1: valid, not judged — %2")
                              .arg(m_number)
                              .arg(missing.join(QStringLiteral("; ")))
                        : tr("Run %1: valid, not judged — choose a GB 7258 preset")
                              .arg(m_number);
        back = QColor(0xe4, 0xe4, 0xe4);
    }
    m_banner->setText(text);
    QPalette pal = m_banner->palette();
    pal.setColor(QPalette::Window, back);
    pal.setColor(QPalette::WindowText, Qt::black);
    m_banner->setPalette(pal);
}

// ---- Clause 7 figures ----------------------------------------------------------------------

void ResultsView::addFigures()
{
    QTreeWidgetItem *fig = addSection(m_tree, tr("Results (GB/T 44415-2024 clause 7)"));
    addBrakingFigures(fig);
    addCorrectedDistance(fig);
    addPathFigures(fig);
}

/// v_a0, S, MFDD and t_r (GB/T 44415-2024 7.1 to 7.4), each with its budget.
void ResultsView::addBrakingFigures(QTreeWidgetItem *fig)
{
    using UF = core::UncertainFigure;
    const core::BrakeRunResult &r = m_run;
    const Units &u = m_units;
    const FigureUncertainties un(r.uncertainty, u);
    const double vScale = u.speed(1.0);
    const QString vSuffix = u' ' + u.speedSymbol();
    un.addBudgetRows(addRow(fig, QStringLiteral("v_a0"), tr("Initial braking speed v_a0"),
                            un.withU(UF::InitialSpeed, r.vA0Mps, vScale, 2, vSuffix), {},
                            std::nullopt, kGbt + QStringLiteral("7.1")),
                     UF::InitialSpeed, vScale, vSuffix);
    un.addBudgetRows(addRow(fig, QStringLiteral("braking_distance"), tr("Braking distance S"),
                            un.withU(UF::BrakingDistance, r.brakingDistanceM, 1.0, 2, kMetres),
                            {}, std::nullopt, kGbt + QStringLiteral("7.2")),
                     UF::BrakingDistance, 1.0, kMetres);
    QTreeWidgetItem *mfddRow = addRow(fig, QStringLiteral("mfdd"),
        tr("Mean fully developed deceleration MFDD"),
        un.withU(UF::Mfdd, r.mfddMps2, 1.0, 2, kMps2), verdictLimitOf(r, QStringLiteral("mfdd"), u),
        verdictStatusOf(r, QStringLiteral("mfdd")), kGbt + QStringLiteral("7.3"),
        tr("v_b = %1, v_e = %2, S_b = %3, S_e = %4")
            .arg(u.formatSpeed(r.vBMps), u.formatSpeed(r.vEMps), u.formatDistance(r.sBM),
                 u.formatDistance(r.sEM)));
    un.addBudgetRows(mfddRow, UF::Mfdd, 1.0, kMps2);
    QTreeWidgetItem *trRow = addRow(fig, QStringLiteral("coordination_time"),
        tr("Brake coordination time t_r"),
        un.withU(UF::CoordinationTime, r.coordinationTimeS, 1.0, 3, QStringLiteral(" s")),
        verdictLimitOf(r, QStringLiteral("coordination_time"), u),
        verdictStatusOf(r, QStringLiteral("coordination_time")), kGbt + QStringLiteral("7.4"),
        tr("threshold %1 (%2)")
            .arg(u.formatDecel(r.coordinationThresholdMps2),
                 Labels::coordinationReference(r.coordinationReference)));
    un.addBudgetRows(trRow, UF::CoordinationTime, 1.0, QStringLiteral(" s"));
}

/// S_norm and ΔS (GB/T 44415-2024 7.5).
void ResultsView::addCorrectedDistance(QTreeWidgetItem *fig)
{
    using UF = core::UncertainFigure;
    const core::BrakeRunResult &r = m_run;
    const Units &u = m_units;
    const FigureUncertainties un(r.uncertainty, u);
    // v_a0 too far from v'_0: S_norm and ΔS are not evaluable, and the row says why (R14).
    QString nominalWhy;
    for (const core::Note &n : r.noteCodes)
        if (n.code == core::NoteCode::NominalSpeedOutOfRange)
            nominalWhy = Labels::note(n, u, m_absoluteTime);
    un.addBudgetRows(addRow(fig, QStringLiteral("corrected_distance"),
                            tr("Corrected braking distance S_norm (at %1)")
                                .arg(u.formatSpeed(r.nominalSpeedMps)),
                            nominalWhy.isEmpty()
                                ? un.withU(UF::CorrectedDistance, r.correctedDistanceM, 1.0, 2,
                                           kMetres)
                                : tr("not evaluable"),
                            verdictLimitOf(r, QStringLiteral("distance"), u),
                            verdictStatusOf(r, QStringLiteral("distance")),
                            kGbt + QStringLiteral("7.5"), nominalWhy),
                     UF::CorrectedDistance, 1.0, kMetres);
    // Short enough for one line of the item column at 1366 × 768 (docs/gui.md).
    addRow(fig, QStringLiteral("distance_correction"), tr("Correction ΔS = S_norm − S"),
           nominalWhy.isEmpty() ? u.formatDistance(r.distanceCorrectionM) : tr("not evaluable"),
           {}, std::nullopt, kGbt + QStringLiteral("7.5 (8)"),
           nominalWhy.isEmpty()
               ? tr("Distance correction from v_a0 = %1 to v'0 = %2")
                     .arg(u.formatSpeed(r.vA0Mps), u.formatSpeed(r.nominalSpeedMps))
               : nominalWhy);
}

/// Δψ, d, the lateral path deviation and Δd (GB/T 44415-2024 7.6, 7.7, A.1).
void ResultsView::addPathFigures(QTreeWidgetItem *fig)
{
    using UF = core::UncertainFigure;
    const core::BrakeRunResult &r = m_run;
    const Units &u = m_units;
    const FigureUncertainties un(r.uncertainty, u);
    un.addBudgetRows(addRow(fig, QStringLiteral("yaw"), tr("Yaw angle Δψ"),
                            un.withU(UF::Yaw, r.yawDeg, 1.0, 2, QStringLiteral("°")), {},
                            std::nullopt, kGbt + QStringLiteral("7.6"),
                            tr("ψ_a0 = %1, ψ_d = %2").arg(u.formatAngle(r.headingA0Deg),
                                                         u.formatAngle(r.headingStopDeg))),
                     UF::Yaw, 1.0, QStringLiteral("°"));
    un.addBudgetRows(addRow(fig, QStringLiteral("stop_offset"),
                            tr("Stop offset from the baseline d"),
                            un.withU(UF::StopOffset, r.stopOffsetM, 1.0, 3, kMetres), {},
                            std::nullopt, kGbt + QStringLiteral("7.7.1"),
                            tr("signed (+ left of travel): %1")
                                .arg(u.formatDistance(r.stopOffsetSignedM, 3))),
                     UF::StopOffset, 1.0, kMetres);
    un.addBudgetRows(addRow(fig, QStringLiteral("lateral_deviation"), tr("Lateral path deviation"),
                            un.withU(UF::LateralDeviation, r.lateralDeviationM, 1.0, 3, kMetres),
                            {}, std::nullopt, QStringLiteral("GB/T 44415 A.1")),
                     UF::LateralDeviation, 1.0, kMetres);
    QString laneValue = un.withU(UF::LaneDeparture, r.laneDepartureM, 1.0,
                                 Labels::laneDecimals(), kMetres);
    if (std::isfinite(r.laneDepartureM))
        laneValue += r.laneDepartureM > 0 ? tr(" (leaves the lane)") : tr(" (inside)");
    un.addBudgetRows(addRow(fig, QStringLiteral("lane_departure"), tr("Lane departure Δd"),
                            laneValue, verdictLimitOf(r, QStringLiteral("lane"), u),
                            verdictStatusOf(r, QStringLiteral("lane")),
                            kGbt + QStringLiteral("7.7.2"),
                            tr("W_x = %1, L = %2, W = %3")
                                .arg(u.formatDistance(r.laneWidthM),
                                     u.formatDistance(r.vehicleLengthM),
                                     u.formatDistance(r.vehicleWidthM))),
                     UF::LaneDeparture, 1.0, kMetres);
}

// ---- GB 7258 verdict -----------------------------------------------------------------------

void ResultsView::addVerdicts()
{
    const core::BrakeRunResult &r = m_run;
    const Units &u = m_units;
    QTreeWidgetItem *ver = addSection(m_tree,
        m_preset ? tr("Verdict, GB 7258-2017: %1").arg(m_presetName)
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
        QTreeWidgetItem *vr = addRow(ver, QStringLiteral("verdict:") + v.id,
                                     Labels::verdictName(v.id), value, limit, v.status, kGb7258,
                                     Labels::note(v.reason, u, m_absoluteTime));
        if (std::isfinite(v.conformanceProbability) && r.valid) { // an invalid run: not judged
            auto *p = new QTreeWidgetItem(vr, {tr("Probability that the vehicle conforms"),
                                               u.formatNumber(100.0 * v.conformanceProbability, 1)
                                                   + QStringLiteral(" %")});
            p->setData(ColItem, KeyRole, QStringLiteral("probability:") + v.id);
            p->setTextAlignment(ColValue, Qt::AlignRight | Qt::AlignVCenter);
            vr->setExpanded(true);
        }
    }
    addJudgementRows(ver);
}

/// The overall verdict, the decision rule (ILAC-G8:09/2019) and the uncertainty's method.
void ResultsView::addJudgementRows(QTreeWidgetItem *ver)
{
    const core::BrakeRunResult &r = m_run;
    const core::RunUncertainty &un = r.uncertainty;
    addRow(ver, QStringLiteral("overall"), tr("Overall"), Labels::runStatus(r), {},
           r.valid ? std::optional<core::CheckStatus>(r.overall)
                   : std::optional<core::CheckStatus>(core::CheckStatus::NotEvaluable));
    if (!r.verdicts.empty())
        addRow(ver, QStringLiteral("decision_rule"), tr("Decision rule"),
               Labels::decisionRule(r.verdicts.front().rule), {}, std::nullopt,
               QStringLiteral("ILAC-G8:09/2019"),
               tr("Simple acceptance compares the measured value with the limit. With the guard "
                  "band a verdict is pass or fail only when the whole interval ± U lies on one side "
                  "of the limit; otherwise it is a conditional pass or conditional fail."));
    QString method = Labels::uncertaintyMethod(un.method);
    if (un.method == core::UncertaintyMethod::MonteCarlo)
        method += tr(", %n trials", nullptr, int(std::min<qint64>(un.trials, INT_MAX)));
    addRow(ver, QStringLiteral("uncertainty_method"), tr("Measurement uncertainty"), method, {},
           std::nullopt, un.method == core::UncertaintyMethod::MonteCarlo
                             ? QStringLiteral("JJF 1059.2-2012")
                             : QStringLiteral("JJF 1059.1-2012"),
           tr("U = k·u with k = 2 (about 95 %). Open a figure's row for its budget."));
}

// An invalid run is not judged: its verdicts (with their figures and in the verdict section) say
// so instead of a pass or fail that no measurement under the test conditions made.
void ResultsView::markUnjudgedVerdicts()
{
    const core::BrakeRunResult &r = m_run;
    if (r.valid)
        return;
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
}

// ---- Validity checks -----------------------------------------------------------------------

void ResultsView::addValidityChecks()
{
    const core::BrakeRunResult &r = m_run;
    int notPassed = 0, notRecorded = 0;
    for (const core::CheckResult &c : r.checks)
        if (c.status == core::CheckStatus::NotRecorded)
            ++notRecorded; // a deviation, not why the run is invalid
        else if (c.status != core::CheckStatus::Pass)
            ++notPassed;
    QTreeWidgetItem *chk = addSection(m_tree,
        notPassed > 0     ? tr("Validity checks: %1 not passed").arg(notPassed)
        : notRecorded > 0 ? tr("Validity checks: all recorded ones passed, %1 not recorded")
                                .arg(notRecorded)
                          : tr("Validity checks: all passed"));
    addCheckRows(chk, r.checks, QStringLiteral("check:"), m_units, m_absoluteTime);
}

// ---- Test conditions of the form (GB/T 44415-2024 5.1, 5.2.2): one out of range makes the run
// invalid (docs/clause7-readings.md R13); one not given is a deviation.
void ResultsView::addTestConditions()
{
    const std::vector<core::CheckResult> &environment = m_run.environment;
    if (environment.empty())
        return;
    const auto failed = std::count_if(environment.begin(), environment.end(),
                                      [](const core::CheckResult &c) {
                                          return c.status == core::CheckStatus::Fail;
                                      });
    QTreeWidgetItem *env = addSection(m_tree,
        failed == 0 ? tr("Test conditions (GB/T 44415-2024 5.1, 5.2.2): none out of range")
                    : tr("Test conditions (GB/T 44415-2024 5.1, 5.2.2): %1 out of range")
                          .arg(failed));
    addCheckRows(env, environment, QStringLiteral("environment:"), m_units, m_absoluteTime);
}

// ---- Processing ----------------------------------------------------------------------------

void ResultsView::addProcessing()
{
    const core::BrakeRunResult &r = m_run;
    const Units &u = m_units;
    QTreeWidgetItem *proc = addSection(m_tree, tr("Processing"));
    addRow(proc, QStringLiteral("filter"), tr("Filtering"), Labels::filterMode(r.filter), {},
           std::nullopt, QStringLiteral("ISO 15037-2 4.3.5"));
    addRow(proc, QStringLiteral("heading_source"), tr("Heading source"),
           Labels::headingSource(r.headingSource));
    addRow(proc, QStringLiteral("antenna"), tr("Main antenna from the vehicle centre"),
           tr("%1 ahead, %2 left").arg(u.formatDistance(r.antennaForwardM),
                                       u.formatDistance(r.antennaLeftM)),
           {}, std::nullopt, kGbt + QStringLiteral("6.2.3"));
    QString grade = std::isfinite(r.roadSlopeSigned)
        ? u.formatNumber(r.roadSlopeSigned * 100.0, 2) + QStringLiteral(" %")
        : Units::missing();
    if (std::isfinite(r.roadSlopeSigned) && r.roadSlopeSigned != 0.0)
        grade += r.roadSlopeSigned > 0 ? tr(" uphill") : tr(" downhill");
    addRow(proc, QStringLiteral("road_slope"), tr("Steepest longitudinal grade (50 m)"), grade,
           QStringLiteral("≤ 1.00 %"), std::nullopt, kGbt + QStringLiteral("5.2.2"),
           tr("over %1 of track").arg(u.formatDistance(r.roadSlopeTrackM, 1)));
    addRow(proc, QStringLiteral("tr_reference"), tr("t_r threshold"),
           Labels::coordinationReference(r.coordinationReference) + QStringLiteral(": ")
               + u.formatDecel(r.coordinationThresholdMps2),
           {}, std::nullopt, kGbt + QStringLiteral("7.4"));
    addRow(proc, QStringLiteral("decoder"), tr("Log format"), m_format);
    addReceiverRows(proc);
    addRow(proc, QStringLiteral("origin"), tr("ENU origin"), originText(m_originSource), {},
           std::nullopt, QStringLiteral("GB/T 44415 5.4.1.5"));
    addRow(proc, QStringLiteral("rejected"), tr("Rejected messages"), QString::number(m_rejected));
}

/// What the log says of its receiver, with the names as the receiver gives them (GB/T 44415
/// 5.4.1.1), and the constellations and frequencies it used.
void ResultsView::addReceiverRows(QTreeWidgetItem *proc)
{
    QString rx = QStringList{m_receiver.vendor, m_receiver.model}.join(QLatin1Char(' ')).trimmed();
    QStringList more;
    if (!m_receiver.serial.isEmpty())
        more << tr("serial number %1").arg(m_receiver.serial);
    if (!m_receiver.firmware.isEmpty())
        more << tr("firmware %1").arg(m_receiver.firmware);
    if (!more.isEmpty())
        rx = rx.isEmpty() ? more.join(tr(", ")) : rx + tr(", ") + more.join(tr(", "));
    addRow(proc, QStringLiteral("receiver"), tr("Receiver"),
           rx.isEmpty() ? tr("Not stated in the log") : rx, {}, std::nullopt,
           QStringLiteral("GB/T 44415 5.4.1.1"));
    QStringList used;
    if (!m_receiver.constellations.isEmpty())
        used << m_receiver.constellations.join(QStringLiteral(", "));
    if (!m_receiver.frequencies.isEmpty())
        used << m_receiver.frequencies.join(QStringLiteral(", "));
    addRow(proc, QStringLiteral("receiver_signals"), tr("Constellations and frequencies used"),
           used.isEmpty() ? tr("Not stated in the log") : used.join(QStringLiteral("; ")));
}

// ---- Notes ---------------------------------------------------------------------------------
// Why each check did not pass (also the check's tooltip), then the core's notes; a reason that is
// also a note (the pedal event outside the data) is listed once.
void ResultsView::addNotes()
{
    const core::BrakeRunResult &r = m_run;
    const Units &u = m_units;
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
    if (lines.isEmpty())
        return;
    QTreeWidgetItem *notes = addSection(m_tree, tr("Notes from the evaluation"));
    for (int i = 0; i < lines.size(); ++i)
        addLine(notes, lines.at(i), QStringLiteral("note:%1").arg(i));
}

// ---- Deviations from the standard (ISO 15037-2 5.1) ----------------------------------------

void ResultsView::addDeviations()
{
    const std::vector<core::Deviation> &deviations = m_run.deviations;
    if (deviations.empty())
        return;
    QTreeWidgetItem *dev = addSection(m_tree,
        tr("Deviations from the standard (ISO 15037-2 5.1): %1").arg(deviations.size()));
    for (std::size_t i = 0; i < deviations.size(); ++i)
        addLine(dev, Labels::deviation(deviations[i], m_units, m_absoluteTime),
                QStringLiteral("deviation:%1").arg(i));
}

// ---- What reading the log found (rejected messages, gaps, the time base) -------------------

void ResultsView::addDecodingMessages()
{
    if (m_warnings.empty())
        return;
    QTreeWidgetItem *dec = addSection(m_tree,
        tr("Messages from reading the log: %1").arg(m_warnings.size()));
    dec->setData(ColItem, KeyRole, QStringLiteral("decoding"));
    constexpr std::size_t kShown = 100; // the decoder stores at most 200 and counts the rest
    for (std::size_t i = 0; i < std::min(m_warnings.size(), kShown); ++i)
        addLine(dec, Labels::warningDetail(m_warnings[i]), QStringLiteral("decoding:%1").arg(i));
    if (m_warnings.size() > kShown)
        addLine(dec, tr("… and %1 more (brakelab-cli analyze lists them all)")
                         .arg(m_warnings.size() - kShown));
    dec->setExpanded(m_warnings.size() <= 5);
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
