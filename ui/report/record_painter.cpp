// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/report/record_painter.h"

#include "core/analysis/run_checks.h"
#include "core/analysis/station_checks.h"
#include "core/report/text_report.h"
#include "ui/fonts.h"
#include "ui/labels.h"
#include "ui/language.h"
#include "ui/plots/speed_chart.h"
#include "ui/plots/trajectory_chart.h"
#include "ui/units.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QFontDatabase>
#include <QFontMetricsF>
#include <QImage>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPainterPath>
#include <QPdfWriter>

#include <cmath>

namespace brakelab::ui {

using core::RecordFigure;

namespace {

    constexpr double kMarginMm = 15.0;
    const QColor kRule(0x30, 0x30, 0x30);
    const QColor kShade(0xe8, 0xec, 0xf0);
    const QColor kFail(0xc0, 0x20, 0x20);
    const QColor kPass(0x1a, 0x7a, 0x2e);

    /// Chart pixels per inch: the charts lay out as on a 96 dpi screen and are scaled to the page.
    constexpr double kChartDpi = 120.0;

    /// Height of a row of the tables of checks, instruments and preparation, mm.
    constexpr double kCheckRowMm = 5.2;

} // namespace

/// The painter state of one page: device units per millimetre and the content size in mm.
struct RecordPainter::Ctx {
    QPainter *p = nullptr;
    QPaintDevice *device = nullptr;
    double k = 1.0; ///< device units per mm
    double w = 180.0, h = 267.0;
    QStringList families;
    int page = 0, pages = 0;

    QRectF r(double x, double y, double width, double height) const
    {
        return QRectF(x * k, y * k, width * k, height * k);
    }
    QFont font(double pt, bool bold = false, bool mono = false) const
    {
        QFont f;
        QStringList fam = families;
        if (mono)
            fam.prepend(QStringLiteral("DejaVu Sans Mono"));
        if (!fam.isEmpty())
            f.setFamilies(fam);
        if (mono)
            f.setStyleHint(QFont::Monospace);
        f.setPointSizeF(pt);
        f.setBold(bold);
        return f;
    }
    void text(double x, double y, double width, double height, const QString &s, const QFont &f,
        int flags = Qt::AlignLeft | Qt::AlignVCenter, const QColor &color = Qt::black) const
    {
        p->setFont(f);
        p->setPen(color);
        p->drawText(r(x, y, width, height), flags | Qt::TextWordWrap, s);
    }
    /// Height in mm that `s` needs when wrapped to `width` mm.
    double textHeight(double width, const QString &s, const QFont &f) const
    {
        const QFontMetricsF fm(f, device);
        return fm.boundingRect(r(0, 0, width, 1000), Qt::TextWordWrap | Qt::AlignLeft, s).height()
            / k;
    }
    void line(double x1, double y1, double x2, double y2, double widthMm = 0.25,
        const QColor &color = kRule) const
    {
        p->setPen(QPen(color, widthMm * k));
        p->drawLine(QPointF(x1 * k, y1 * k), QPointF(x2 * k, y2 * k));
    }
    void box(double x, double y, double width, double height, const QColor &fill = QColor(),
        double penMm = 0.25) const
    {
        p->setPen(QPen(kRule, penMm * k));
        p->setBrush(fill.isValid() ? QBrush(fill) : QBrush(Qt::NoBrush));
        p->drawRect(r(x, y, width, height));
        p->setBrush(Qt::NoBrush);
    }
    /// A bordered cell with padded text.
    void cell(double x, double y, double width, double height, const QString &s, const QFont &f,
        int align = Qt::AlignLeft | Qt::AlignVCenter, const QColor &fill = QColor(),
        const QColor &color = Qt::black) const
    {
        box(x, y, width, height, fill);
        text(x + 1.5, y, width - 3.0, height, s, f, align, color);
    }
    /// A paragraph of `s` wrapped to the content's width at `y`; returns the y below it.
    double paragraph(double y, const QString &s, const QFont &f) const
    {
        const double height = textHeight(w, s, f) + 1.2;
        text(0, y, w, height, s, f, Qt::AlignLeft | Qt::AlignTop);
        return y + height;
    }
    /// Section title with a rule under it; returns the y below it.
    double section(double y, const QString &title) const
    {
        text(0, y, w, 6, title, font(10.5, true));
        line(0, y + 6.2, w, y + 6.2, 0.35);
        return y + 8.0;
    }
};

RecordPainter::RecordPainter(const core::InspectionRecord &record)
    : m_record(record)
    , m_zh(record.language == QLatin1String("zh_CN"))
{
}

QString RecordPainter::tx(const char *en, const char *zh) const
{
    return m_zh ? QString::fromUtf8(zh) : QString::fromUtf8(en);
}

namespace {
    /// One printed line of the ISO 15037-2 Annex A/B pages.
    struct AnnexRow {
        enum Kind { Section, Value, AxleHeader, AxleValue } kind;
        const core::AnnexSection *section = nullptr;
        const core::AnnexField *field = nullptr;
    };
    constexpr double kAnnexRowMm = 5.4;
    constexpr int kAnnexRowsPerPage = 44;
    constexpr int kAnnexAxlesPerTable = 6;

    /// The filled rows of one annex (A: general data, B: test conditions); empty when nothing
    /// of it is filled in (then no page is printed).
    std::vector<AnnexRow> annexRows(const core::AnnexData &d, bool testConditions)
    {
        std::vector<AnnexRow> rows;
        for (const core::AnnexSection &s : core::annexSections()) {
            if (s.testConditions != testConditions)
                continue;
            std::vector<AnnexRow> part;
            for (const core::AnnexField &f : s.fields) {
                const QLatin1String key(f.key);
                bool filled = false;
                if (s.perAxle) {
                    for (const QJsonValue &axle : d.axles)
                        filled = filled || !core::annexValueText(axle.toObject().value(key), f, false).isEmpty();
                } else {
                    filled = !core::annexValueText(d.values.value(key), f, false).isEmpty();
                }
                if (filled)
                    part.push_back({s.perAxle ? AnnexRow::AxleValue : AnnexRow::Value, &s, &f});
            }
            if (part.empty())
                continue;
            rows.push_back({AnnexRow::Section, &s, nullptr});
            if (s.perAxle)
                rows.push_back({AnnexRow::AxleHeader, &s, nullptr});
            rows.insert(rows.end(), part.begin(), part.end());
        }
        return rows;
    }

    int pagesFor(std::size_t rows)
    {
        return rows == 0 ? 0 : int((rows + kAnnexRowsPerPage - 1) / kAnnexRowsPerPage);
    }
} // namespace

int RecordPainter::annexPages(bool testConditions) const
{
    // Per-axle tables of more than kAnnexAxlesPerTable axles print in several column blocks.
    const std::vector<AnnexRow> rows = annexRows(m_record.form.heavyVehicle, testConditions);
    const int blocks = std::max<int>(1, int((m_record.form.heavyVehicle.axles.size()
                                                 + kAnnexAxlesPerTable - 1)
                                             / kAnnexAxlesPerTable));
    std::size_t count = 0;
    for (const AnnexRow &r : rows)
        count += (r.kind == AnnexRow::AxleHeader || r.kind == AnnexRow::AxleValue) ? blocks : 1;
    return pagesFor(count);
}

std::vector<RecordPainter::PageSpec> RecordPainter::pages() const
{
    std::vector<PageSpec> out;
    for (int i = 0; i < int(m_record.runs.size()); ++i)
    {
        for (PageKind k : {PageKind::RunTable, PageKind::RunDetails, PageKind::RunCharts})
            out.push_back({k, i});
        // The uncertainty budget and the decision rule, when the uncertainty was evaluated.
        if (m_record.runs[std::size_t(i)].result->uncertainty.method != core::UncertaintyMethod::None)
            out.push_back({PageKind::RunUncertainty, i});
    }
    for (int i = 0; i < annexPages(false); ++i)
        out.push_back({PageKind::AnnexA, i});
    for (int i = 0; i < annexPages(true); ++i)
        out.push_back({PageKind::AnnexB, i});
    if (m_record.layout >= 3 && !m_record.legacyLayout)
        out.push_back({PageKind::Instruments, 0});
    out.push_back({PageKind::Summary, 0});
    return out;
}

int RecordPainter::pageCount() const
{
    return int(pages().size());
}

QString RecordPainter::title() const
{
    QString t
        = tx("Inspection record, GB/T 44415-2024 Table A.1", "表 A.1 检验记录 (GB/T 44415-2024)");
    if (!m_record.form.plate.isEmpty())
        t += QStringLiteral(" — ") + m_record.form.plate;
    return t;
}

QStringList RecordPainter::cjkFamilies()
{
    return Fonts::cjkFamilies();
}

void RecordPainter::setupPage(QPagedPaintDevice &device)
{
    device.setPageLayout(QPageLayout(QPageSize(QPageSize::A4), QPageLayout::Portrait,
        QMarginsF(kMarginMm, kMarginMm, kMarginMm, kMarginMm), QPageLayout::Millimeter));
}

// ---- Formatting
// ----------------------------------------------------------------------------------

namespace {

    QString dash()
    {
        return Units::missing();
    }

    /// A limit of a validity check with its comparison ("≥ 20 Hz", "≤ 0.50 m/s²",
    /// core::limitComparison); an instrument or preparation check's is its requirement in words
    /// (layout 4). A record of layout 3 or before is painted as it was printed: every limit a
    /// minimum or a maximum, the station checks' as their stored codes.
    QString limitWithComparison(const core::CheckResult &ch, const QString &limit, int layout)
    {
        if (layout >= 4) {
            const QString required = Labels::stationCheckRequirement(ch.id);
            if (!required.isEmpty())
                return required;
        }
        if (limit.isEmpty() || limit == dash())
            return limit;
        if (layout >= 4)
            return core::limitComparisonSign(ch) + limit;
        const bool atLeast = ch.id == QLatin1String("data_rate")
            || ch.id == QLatin1String("pre_pedal_duration")
            || ch.id == QLatin1String("rtk_fixed")
            || ch.id == QLatin1String("instrument_calibration")
            || ch.id == QLatin1String("gnss_signals")
            || (ch.id == QLatin1String("ambient_temperature") && ch.status == core::CheckStatus::Fail
                && ch.measured < ch.limit);
        return (atLeast ? QStringLiteral("≥ ") : QStringLiteral("≤ ")) + limit;
    }

    /// A check's clause without the standard's year: "GB/T 44415 5.4.2.4".
    QString shortClause(QString clause)
    {
        return clause.replace(QStringLiteral("GB/T 44415-2024 "), QStringLiteral("GB/T 44415 "));
    }

    QString orDash(const QString &s)
    {
        return s.isEmpty() ? dash() : s;
    }

    QString withUnit(const QString &value, const QString &unit)
    {
        return value.isEmpty() ? dash() : value + u' ' + unit;
    }

    QString unitSymbol(const char *unit)
    {
        const QString u = QString::fromLatin1(unit);
        if (u == QLatin1String("m/s^2"))
            return QStringLiteral("m/s²");
        if (u == QLatin1String("deg"))
            return QStringLiteral("°");
        return u;
    }

    QString figureText(const core::RecordRun &run, RecordFigure f)
    {
        const auto &spec = core::recordFigureSpec(f);
        QString v = run.printed[std::size_t(f)];
        if (v.isEmpty())
            return dash();
        // With its expanded uncertainty (k = 2) when evaluated: "16.34 ± 0.05 m".
        if (!run.printedU[std::size_t(f)].isEmpty())
            v += QStringLiteral(" ± ") + run.printedU[std::size_t(f)];
        return f == RecordFigure::Yaw ? v + QStringLiteral("°") : v + u' ' + unitSymbol(spec.unit);
    }

    /// A measured or limit value of a verdict at the record's precision for its unit.
    QString verdictValue(double v, const QString &unit)
    {
        if (!std::isfinite(v))
            return dash();
        if (unit == QLatin1String("m"))
            return core::canonicalNumber(v, 2) + QStringLiteral(" m");
        if (unit == QLatin1String("m/s^2"))
            return core::canonicalNumber(v, 2) + QStringLiteral(" m/s²");
        if (unit == QLatin1String("s"))
            return core::canonicalNumber(v, 2) + QStringLiteral(" s");
        return Units().formatWithUnit(v, unit);
    }

    /// A verdict's measured value with the U of its figure: "16.34 ± 0.05 m", the value and U at
    /// the record's two decimals, then the unit.
    QString measuredWithU(const core::VerdictResult &v, const core::RunUncertainty &un)
    {
        core::UncertainFigure uf = core::UncertainFigure::CorrectedDistance;
        if (v.id == QLatin1String("mfdd"))
            uf = core::UncertainFigure::Mfdd;
        else if (v.id == QLatin1String("lane"))
            uf = core::UncertainFigure::LaneDeparture;
        else if (v.id == QLatin1String("coordination_time"))
            uf = core::UncertainFigure::CoordinationTime;
        QString measured = verdictValue(v.measured, v.unit);
        const double U = un.figures[std::size_t(uf)].U;
        if (std::isfinite(U) && std::isfinite(v.measured)) {
            const QString unit = measured.section(u' ', 1);
            measured = core::canonicalNumber(v.measured, 2) + QStringLiteral(" ± ")
                + core::canonicalUncertainty(U, 2) + (unit.isEmpty() ? QString() : u' ' + unit);
        }
        return measured;
    }

    QColor statusColor(core::CheckStatus s)
    {
        switch (s) {
        case core::CheckStatus::Fail: return kFail;
        case core::CheckStatus::Pass: return kPass;
        case core::CheckStatus::ConditionalPass: return QColor(0x8a, 0x6d, 0x00);
        case core::CheckStatus::ConditionalFail: return QColor(0xb3, 0x4d, 0x00);
        case core::CheckStatus::Deviation: return QColor(0x8a, 0x4b, 0x9e);
        case core::CheckStatus::NotRecorded: return QColor(0x1f, 0x5f, 0x9e);
        case core::CheckStatus::NotEvaluable: break;
        }
        return QColor(0x55, 0x55, 0x55);
    }

} // namespace

// ---- Frame
// ---------------------------------------------------------------------------------------

void RecordPainter::paintFrame(Ctx &c, int page, const QString &subtitle) const
{
    const QString station
        = m_record.meta.stationName.isEmpty() ? dash() : m_record.meta.stationName;
    c.text(0, 0, c.w * 0.7, 6, tx("Inspection body: ", "检验机构：") + station, c.font(9.5, true));
    c.text(c.w * 0.6, 0, c.w * 0.4, 6, QStringLiteral("GB/T 44415-2024"), c.font(9),
        Qt::AlignRight | Qt::AlignVCenter);
    c.line(0, 6.5, c.w, 6.5, 0.5);
    c.text(0, 8, c.w, 7, subtitle, c.font(13, true), Qt::AlignHCenter | Qt::AlignVCenter);

    // Footer: record id and version on every page ties the sheets together.
    const double fy = c.h - 5.0;
    c.line(0, fy - 0.8, c.w, fy - 0.8, 0.25);
    c.text(0, fy, c.w * 0.6, 5,
        m_record.softwareVersion + tx("  ·  record ", "  ·  记录编号 ") + m_record.recordId()
            + QStringLiteral("  ·  ")
            + m_record.created.toUTC().toString(QStringLiteral("yyyy-MM-dd HH:mm:ss"))
            + QStringLiteral(" UTC"),
        c.font(7));
    c.text(c.w * 0.6, fy, c.w * 0.4, 5,
        m_zh ? QStringLiteral("第 %1 页 共 %2 页").arg(page).arg(c.pages)
             : QStringLiteral("Page %1 of %2").arg(page).arg(c.pages),
        c.font(8), Qt::AlignRight | Qt::AlignVCenter);
}

QString RecordPainter::gpsTime(double timeS, bool absoluteTime) const
{
    if (m_record.legacyLayout)
        return core::formatGpsTime(timeS, absoluteTime);
    if (!std::isfinite(timeS))
        return dash();
    if (!absoluteTime)
        return tx("%1 s of the GPS day", "GPS 日内第 %1 s").arg(timeS, 0, 'f', 3);
    const core::GpsTimeParts t = core::gpsTimeParts(timeS);
    return tx("%1 UTC (GPS week %2, %3 s)", "%1 UTC（GPS 周 %2，周内秒 %3 s）")
        .arg(t.utc)
        .arg(t.week)
        .arg(t.towS, 0, 'f', 3);
}

QString RecordPainter::logFormatText(const core::RecordRun &run) const
{
    const core::RecordSource &src = m_record.sources[std::size_t(run.ref.source)];
    if (m_record.legacyLayout)
        return core::formats::logFormatName(src.format);
    const QString decoded = run.log && !run.log->format.isEmpty()
        ? run.log->format.toUpper()
        : core::formats::logFormatName(src.format).toUpper();
    return src.format == core::formats::LogFormat::Auto
        ? tx("%1, recognised automatically", "%1，自动识别").arg(decoded)
        : decoded;
}

QString RecordPainter::voidNotice() const
{
    const core::RecordVoid &v = *m_record.voided;
    auto utc = [](const QDateTime &t) {
        return t.toUTC().toString(QStringLiteral("yyyy-MM-dd HH:mm")) + QStringLiteral(" UTC");
    };
    const QString by = v.by.isEmpty() ? dash() : v.by;
    return m_zh ? QStringLiteral("作废：记录 %1（%2 出具）已于 %3 由 %4 作废。作废原因：%5")
                      .arg(v.recordNumber, utc(v.recordIssued), utc(v.voided), by, v.reason)
                : QStringLiteral("VOID: record %1 (issued %2) was voided on %3 by %4. Reason: %5")
                      .arg(v.recordNumber, utc(v.recordIssued), utc(v.voided), by, v.reason);
}

double RecordPainter::paintVoidNotice(Ctx &c) const
{
    if (!m_record.voided)
        return 0.0;
    // A band of its own above the page (no other text on its lines: verify reads it whole).
    const QString notice = voidNotice();
    const QFont nf = c.font(8.5, true);
    const double nh = c.textHeight(c.w - 6.0, notice, nf) + 2.0;
    c.p->save();
    c.p->setPen(QPen(kFail, 0.5 * c.k));
    c.p->setBrush(QColor(0xfb, 0xe4, 0xe4));
    c.p->drawRect(c.r(0, 0, c.w, nh));
    c.p->restore();
    c.text(3.0, 0, c.w - 6.0, nh, notice, nf, Qt::AlignLeft | Qt::AlignVCenter, kFail);
    return nh + 1.5;
}

void RecordPainter::paintVoidStamp(Ctx &c) const
{
    if (!m_record.voided)
        return;
    // Large, red, half transparent, diagonal across the page.
    QPainter &p = *c.p;
    p.save();
    QColor red = kFail;
    red.setAlpha(70);
    p.translate(c.r(0, 0, c.w, c.h).center());
    p.rotate(-35.0);
    // As outlines, not text: the words of the page stay in their order for pdftotext (verify
    // compares them); the notice band says it in words.
    QPainterPath stamp;
    QFont big = c.font(12, true);
    big.setPixelSize(int((m_zh ? 170 : 150) / 72.0 * 25.4 * c.k)); // the device's units
    stamp.addText(0, 0, big, tx("VOID", "作废"));
    const QRectF box = stamp.boundingRect();
    p.translate(-box.center());
    p.setPen(Qt::NoPen);
    p.setBrush(red);
    p.drawPath(stamp);
    p.restore();
}

// ---- Page 1 of a run: Table A.1, GB 7258 verdicts, signatures
// -------------------------------------

/// Table A.1's grid: label | value | label | value, as the standard lays it out; `y` is the top of
/// the next row.
struct RecordPainter::TableA1 {
    Ctx &c;
    double y;
    const double u; ///< column widths are designed for 180 mm
    const double cw[4];
    const double x1, x2, x3;
    const double rowH = 9.0;
    const QFont label, value;

    TableA1(Ctx &ctx, double top, bool zh)
        : c(ctx)
        , y(top)
        , u(ctx.w / 180.0)
        , cw{ 50.0 * u, 40.0 * u, 50.0 * u, 40.0 * u }
        , x1(cw[0])
        , x2(cw[0] + cw[1])
        , x3(x2 + cw[2])
        , label(ctx.font(zh ? 9.5 : 8.5))
        , value(ctx.font(9.5))
    {
    }
    /// A shaded row naming a group of rows.
    void header(const QString &t)
    {
        c.cell(0, y, c.w, 7.5, t, c.font(10, true), Qt::AlignLeft | Qt::AlignVCenter, kShade);
        y += 7.5;
    }
    /// A label with its value across the three other columns.
    void wide(const QString &l, const QString &v)
    {
        c.cell(0, y, cw[0], rowH, l, label);
        c.cell(x1, y, c.w - x1, rowH, v, value);
        y += rowH;
    }
    void pair(const QString &l1, const QString &v1, const QString &l2, const QString &v2)
    {
        c.cell(0, y, cw[0], rowH, l1, label);
        c.cell(x1, y, cw[1], rowH, v1, value);
        c.cell(x2, y, cw[2], rowH, l2, label);
        c.cell(x3, y, cw[3], rowH, v2, value);
        y += rowH;
    }
};

void RecordPainter::paintRunTable(Ctx &c, const core::RecordRun &run) const
{
    paintFrame(c, c.page,
        m_zh ? QStringLiteral("表 A.1 检验记录") : QStringLiteral("Table A.1 Inspection record"));
    double y = paintRunLine(c, run, 16.0);
    y = paintAmendmentNotice(c, y);
    TableA1 table(c, y, m_zh);
    paintVehicleRows(table);
    paintConditionRows(table, run);
    paintResultRows(table, run);
    c.box(0, y, c.w, table.y - y, QColor(), 0.5); // outer frame
    y = paintTableNotes(c, run, table.y + 1.5);
    y = paintVerdicts(c, run, y);
    paintConclusion(c, run, y);
    paintSignatures(c, y);
}

double RecordPainter::paintRunLine(Ctx &c, const core::RecordRun &run, double y) const
{
    const int n = int(m_record.runs.size());
    const core::RecordSource &src = m_record.sources[std::size_t(run.ref.source)];
    const QString pedal = gpsTime(run.pedalTimeS, run.absoluteTime);
    // A run started by a trigger instead of the pedal switch (5.4.2.4) says so on its page.
    const core::RunTrigger trigger = run.result ? run.result->trigger : core::RunTrigger{};
    const QString runLine = !trigger.isPedalEvent()
        ? (m_zh ? QStringLiteral("第 %1 次试验 (共 %2 次) · 原始数据 %3 第 %4 次制动 · 触发 %5")
                : QStringLiteral("Run %1 of %2 · raw log %3, braking %4 · trigger %5"))
              .arg(run.number)
              .arg(n)
              .arg(src.name)
              .arg(run.ref.run + 1)
              .arg(pedal)
        : m_zh
        ? QStringLiteral("第 %1 次试验 (共 %2 次) · 原始数据 %3 第 %4 次制动 · 制动踏板促动 %5")
              .arg(run.number)
              .arg(n)
              .arg(src.name)
              .arg(run.ref.run + 1)
              .arg(pedal)
        : QStringLiteral("Run %1 of %2 · raw log %3, braking %4 · pedal %5")
              .arg(run.number)
              .arg(n)
              .arg(src.name)
              .arg(run.ref.run + 1)
              .arg(pedal);
    if (m_record.layout >= 2 && !m_record.legacyLayout) {
        // A long file name wraps the line: it takes the height it needs below the title (a
        // record of layout 1 drew it in 5 mm centred on its middle, the first line of two
        // over the title).
        const double h = std::max(5.0, c.textHeight(c.w, runLine, c.font(8)) + 0.5);
        c.text(0, y, c.w, h, runLine, c.font(8), Qt::AlignHCenter | Qt::AlignVCenter);
        return y + h + 2.0;
    }
    c.text(0, y, c.w, 5, runLine, c.font(8), Qt::AlignHCenter | Qt::AlignVCenter);
    return y + 7.0;
}

// The record of an amended test says on its first page which record it replaces and why
// (ISO/IEC 17025 7.8.8).
double RecordPainter::paintAmendmentNotice(Ctx &c, double y) const
{
    if (!m_record.amendment || c.page != 1)
        return y;
    const core::RecordAmendment &a = *m_record.amendment;
    const QString date = a.replacesIssued.toUTC().toString(QStringLiteral("yyyy-MM-dd HH:mm"))
        + QStringLiteral(" UTC");
    const QString line = m_zh
        ? QStringLiteral("更正：本记录替代 %2 出具的记录 %1，更正原因：%3").arg(a.replacesNumber, date, a.reason)
        : QStringLiteral("Amended: replaces record %1 of %2, reason: %3").arg(a.replacesNumber, date, a.reason);
    const QFont af = c.font(8.5, true);
    const double ah = std::max(6.0, c.textHeight(c.w - 4.0, line, af) + 1.5);
    c.box(0, y - 1.0, c.w, ah, QColor(0xfd, 0xf1, 0xd8), 0.3);
    c.text(2.0, y - 1.0, c.w - 4.0, ah, line, af, Qt::AlignLeft | Qt::AlignVCenter,
        QColor(0x7a, 0x4a, 0x00));
    return y + ah + 1.0;
}

void RecordPainter::paintVehicleRows(TableA1 &t) const
{
    const core::InspectionForm &f = m_record.form;
    t.header(tx("Vehicle information", "车辆信息"));
    QStringList ids;
    if (!f.plate.isEmpty())
        ids << f.plate;
    if (!f.vin.isEmpty())
        ids << f.vin;
    t.wide(tx("Plate number / vehicle identification number (VIN)", "号牌号码/车辆识别代号 (VIN)"),
        ids.isEmpty() ? dash() : ids.join(QStringLiteral(" / ")));
    t.pair(tx("Make and model", "厂牌型号"), orDash(f.makeModel), tx("Transmission", "变速器类型"),
        f.transmission.isEmpty() ? dash() : Labels::transmission(f.transmission));
    const auto mm = [](double m) {
        return std::isfinite(m)
            ? core::canonicalNumber(m * 1000.0, core::RecordConditionPrecision::kVehicleSizeMm)
            : QStringLiteral("—");
    };
    t.wide(tx("Vehicle dimensions", "车辆尺寸"),
        m_zh ? QStringLiteral("长: %1 mm    宽: %2 mm")
                   .arg(mm(f.vehicleLengthM), mm(f.vehicleWidthM))
             : QStringLiteral("Length: %1 mm    Width: %2 mm")
                   .arg(mm(f.vehicleLengthM), mm(f.vehicleWidthM)));
}

QString RecordPainter::testDateText() const
{
    const QDateTime t = m_record.form.testTime;
    if (!t.isValid())
        return dash();
    return m_zh ? QStringLiteral("%1年%2月%3日%4时%5分")
                      .arg(t.date().year())
                      .arg(t.date().month(), 2, 10, QLatin1Char('0'))
                      .arg(t.date().day(), 2, 10, QLatin1Char('0'))
                      .arg(t.time().hour(), 2, 10, QLatin1Char('0'))
                      .arg(t.time().minute(), 2, 10, QLatin1Char('0'))
                : t.toString(QStringLiteral("yyyy-MM-dd HH:mm"));
}

void RecordPainter::paintConditionRows(TableA1 &t, const core::RecordRun &run) const
{
    const core::InspectionForm &f = m_record.form;
    Ctx &c = t.c;
    t.header(tx("Test conditions", "测试条件"));
    t.wide(tx("Test site", "试验地点"), orDash(f.testSite));
    t.wide(tx("Date and time", "日期"), testDateText());
    if (m_record.layout >= 2 && !m_record.legacyLayout) {
        // The instrument as the raw log names it (GB/T 44415 5.4.1.1; the record's layout 2).
        const QString rx = run.log ? core::receiverSummary(run.log->receiver, m_zh) : QString();
        const QString v = rx.isEmpty() ? tx("not stated in the raw log", "原始数据中未注明") : rx;
        const double h = std::max(t.rowH, c.textHeight(c.w - t.x1 - 3.0, v, t.value) + 1.5);
        c.cell(0, t.y, t.cw[0], h, tx("Test instrument (GNSS receiver)", "检测仪器（GNSS 接收机）"),
            t.label);
        c.cell(t.x1, t.y, c.w - t.x1, h, v, t.value);
        t.y += h;
    }
    using P = core::RecordConditionPrecision;
    t.pair(tx("Ambient temperature", "环境温度"),
        withUnit(core::canonicalNumber(f.ambientTempC, P::kTemperatureC), QStringLiteral("°C")),
        tx("Wind speed", "风速"),
        withUnit(core::canonicalNumber(f.windSpeedMps, P::kWindMps), QStringLiteral("m/s")));
    t.pair(tx("Nominal initial braking speed", "名义制动初速度"),
        withUnit(core::canonicalNumber(run.nominalSpeedKmh, P::kSpeedKmh), QStringLiteral("km/h")),
        tx("Prescribed lane width", "车道规定宽度"),
        withUnit(core::canonicalNumber(run.laneWidthM, P::kLaneWidthM), QStringLiteral("m")));
    // A run started by a trigger instead of the pedal switch (5.4.2.4) says what started it.
    const core::RunTrigger trigger = run.result ? run.result->trigger : core::RunTrigger{};
    if (!trigger.isPedalEvent()) {
        const QString threshold = QString::number(trigger.threshold, 'g', 6);
        const QString what = trigger.source == core::TriggerSource::Channel
            ? tx("channel %1 rising above %2", "通道 %1 上升超过 %2").arg(trigger.channel, threshold)
            : tx("deceleration rising above %1 m/s²", "减速度上升超过 %1 m/s²").arg(threshold);
        t.wide(tx("Start of braking t_a0", "制动起始时刻 t_a0"),
            what
                + tx(" — not the brake pedal switch (GB/T 44415-2024 5.4.2.4): a deviation",
                    " — 非制动踏板开关触发 (GB/T 44415-2024 5.4.2.4)，属偏离"));
    }
}

void RecordPainter::paintResultRows(TableA1 &t, const core::RecordRun &run) const
{
    t.header(tx("Test results", "检验结果"));
    t.pair(tx("Initial braking speed", "制动初速度"), figureText(run, RecordFigure::InitialSpeed),
        tx("Braking distance", "制动距离"), figureText(run, RecordFigure::BrakingDistance));
    t.pair(tx("Brake coordination time", "制动协调时间"),
        figureText(run, RecordFigure::CoordinationTime),
        tx("Mean fully developed deceleration", "充分发出的平均减速度"),
        figureText(run, RecordFigure::Mfdd));
    t.pair(tx("Yaw angle", "横摆角"), figureText(run, RecordFigure::Yaw),
        tx("Lateral path deviation", "侧向路径偏离"),
        figureText(run, RecordFigure::LateralDeviation));
    paintLaneDepartureRow(t, run);
}

// 车身出线量 with the 出线 box, ticked when Δd > 0 (7.7.2, note), beside the nominal braking
// distance.
void RecordPainter::paintLaneDepartureRow(TableA1 &t, const core::RecordRun &run) const
{
    Ctx &c = t.c;
    const double y = t.y, x1 = t.x1, rowH = t.rowH;
    c.cell(0, y, t.cw[0], rowH, tx("Body lane departure", "车身出线量"), t.label);
    c.box(x1, y, t.cw[1], rowH);
    // The value with its U ("-0.15 ± 0.04 m") takes the room before the box.
    const QString lane = figureText(run, RecordFigure::LaneDeparture);
    const double vw = run.printedU[std::size_t(RecordFigure::LaneDeparture)].isEmpty() ? 18.0 : 24.0;
    c.text(x1 + 1.5, y, vw, rowH, lane, vw > 18.0 ? c.font(8.5) : t.value);
    const double bx = x1 + vw + 1.5, by = y + (rowH - 3.6) / 2, bs = 3.6;
    c.box(bx, by, bs, bs, QColor(), 0.3);
    if (run.laneDeparted) {
        c.p->setPen(QPen(Qt::black, 0.45 * c.k, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        const QPointF pts[3] = { QPointF((bx + 0.7) * c.k, (by + 1.9) * c.k),
            QPointF((bx + 1.5) * c.k, (by + 2.9) * c.k),
            QPointF((bx + 3.0) * c.k, (by + 0.6) * c.k) };
        c.p->drawPolyline(pts, 3);
    }
    c.text(bx + bs + 1.0, y, t.cw[1] - (bx - x1) - bs - 1.2, rowH, tx("Out of lane", "出线"),
        c.font(m_zh ? 9.5 : 7.0));
    c.cell(t.x2, y, t.cw[2], rowH, tx("Nominal braking distance", "名义制动距离"), t.label);
    c.cell(t.x3, y, t.cw[3], rowH, figureText(run, RecordFigure::CorrectedDistance), t.value);
    t.y += rowH;
}

/// Under the table: why the nominal braking distance is empty when v_a0 lay too far from v'_0
/// (7.5, R14), then what the table's figures are.
double RecordPainter::paintTableNotes(Ctx &c, const core::RecordRun &run, double y) const
{
    if (run.result)
        for (const core::Note &n : run.result->noteCodes)
            if (n.code == core::NoteCode::NominalSpeedOutOfRange) {
                const QString why = Labels::note(n, Units(), run.absoluteTime);
                const QFont wf = c.font(8);
                const double h = c.textHeight(c.w, why, wf);
                c.text(0, y, c.w, h, why, wf, Qt::AlignLeft | Qt::AlignTop);
                y += h + 1.0;
            }
    c.text(0, y, c.w, 8,
        tx("Nominal braking distance = braking distance corrected to the nominal initial speed "
           "S_norm (7.5). Lateral path deviation = largest distance of the path from the "
           "braking baseline (7.7.1). Body lane departure Δd by formula (10); Δd > 0: the "
           "body leaves the virtual lane.",
            "名义制动距离为修正到名义制动初速度的制动距离 S_norm (7.5)；侧向路径偏离为制动过程中"
            "车辆轨迹相对制动行驶基线的最大距离 (7.7.1)；车身出线量 Δd 按公式 (10) 计算，Δd 大于 0 "
            "表示车身偏出虚拟车道。"),
        c.font(7), Qt::AlignLeft | Qt::AlignTop, QColor(0x44, 0x44, 0x44));
    return y + 10.0;
}

// GB 7258-2017 limits and verdicts: the preset, then a row per verdict and the decision rule.
double RecordPainter::paintVerdicts(Ctx &c, const core::RecordRun &run, double y) const
{
    y = c.section(y, tx("GB 7258-2017 limits and verdicts", "GB 7258-2017 限值与判定"));
    if (!m_record.preset) {
        c.text(0, y, c.w, 6, tx("No limit preset chosen: not judged.", "未选择限值：不作判定。"),
            c.font(9));
        return y + 8;
    }
    const core::LimitPreset &p = *m_record.preset;
    c.text(0, y, c.w, 5.5,
        tx("Preset: ", "限值：") + Labels::preset(p) + QStringLiteral(" · ")
            + Labels::brakeSystem(p.brakeSystem),
        c.font(9));
    y += 6.5;
    const double u = c.w / 180.0; // column widths are designed for 180 mm
    const double vw[4] = { 70.0 * u, 40.0 * u, 40.0 * u, 30.0 * u };
    const double vx[4] = { 0, vw[0], vw[0] + vw[1], vw[0] + vw[1] + vw[2] };
    const QFont hf = c.font(8.5, true), bf = c.font(9);
    const QString hdr[4] = { tx("Item", "项目"), tx("Limit", "限值"), tx("Measured", "实测值"),
        tx("Verdict", "判定") };
    for (int i = 0; i < 4; ++i)
        c.cell(vx[i], y, vw[i], 6, hdr[i], hf, Qt::AlignLeft | Qt::AlignVCenter, kShade);
    y += 6;
    for (const core::VerdictResult &v : run.result->verdicts) {
        const auto [limit, measured] = verdictLimitAndMeasured(v, p);
        c.cell(vx[0], y, vw[0], 6, Labels::verdictName(v.id), bf);
        c.cell(vx[1], y, vw[1], 6, limit, c.font(limit.size() > 22 ? 7 : 9));
        c.cell(vx[2], y, vw[2], 6, measured, bf);
        c.cell(vx[3], y, vw[3], 6, Labels::verdictStatus(*run.result, v), c.font(9, true),
            Qt::AlignLeft | Qt::AlignVCenter, QColor(),
            statusColor(Labels::shownVerdictStatus(*run.result, v)));
        y += 6;
    }
    if (!run.result->verdicts.empty())
        y = paintDecisionRuleLine(c, run, y);
    return y + 2;
}

std::pair<QString, QString> RecordPainter::verdictLimitAndMeasured(
    const core::VerdictResult &v, const core::LimitPreset &p) const
{
    if (v.id == QLatin1String("braking"))
        return { QStringLiteral("S ≤ %1 m %2 MFDD ≥ %3 m/s²")
                     .arg(core::canonicalNumber(p.maxDistanceM, 1), tx("or", "或"),
                         core::canonicalNumber(p.minMfddMps2, 1)),
            QString() };
    const QString measured = verdictValue(v.measured, v.unit);
    if (v.id == QLatin1String("mfdd"))
        return { QStringLiteral("≥ ") + verdictValue(v.limit, v.unit), measured };
    if (v.id == QLatin1String("lane"))
        return { QStringLiteral("Δd ≤ 0 m"), measured };
    if (v.id == QLatin1String("distance") && std::isfinite(p.initialSpeedMps)
        && !m_record.legacyLayout) {
        // The limit holds at the preset's initial speed; S_norm at another nominal speed is not
        // judged (the deviation on the run's second page says both).
        const QString at = core::canonicalNumber(p.initialSpeedMps * 3.6, 0);
        return { QStringLiteral("≤ ") + verdictValue(v.limit, v.unit)
                     + tx(" at %1 km/h", "（%1 km/h 时）").arg(at),
            measured };
    }
    return { QStringLiteral("≤ ") + verdictValue(v.limit, v.unit), measured };
}

// ILAC-G8:09/2019: which rule made the verdicts, and how likely the vehicle conforms.
double RecordPainter::paintDecisionRuleLine(Ctx &c, const core::RecordRun &run, double y) const
{
    QStringList probs;
    for (const core::VerdictResult &v : run.result->verdicts)
        if (run.result->valid && std::isfinite(v.conformanceProbability) // not judged: none
            && v.id != QLatin1String("distance")
            && v.id != QLatin1String("mfdd"))
            probs << QStringLiteral("%1 %2 %").arg(Labels::verdictName(v.id),
                                                 core::canonicalNumber(100.0 * v.conformanceProbability, 1));
    QString ruleLine = tx("Decision rule: ", "判定规则：")
        + Labels::decisionRule(run.result->verdicts.front().rule);
    if (!probs.isEmpty())
        ruleLine += tx(" · probability of conformance: ", " · 符合概率：")
            + probs.join(tx(", ", "，"));
    const QFont rf = c.font(7.5);
    const double rh = c.textHeight(c.w, ruleLine, rf) + 1.0;
    c.text(0, y + 0.5, c.w, rh, ruleLine, rf, Qt::AlignLeft | Qt::AlignTop,
        QColor(0x33, 0x33, 0x33));
    return y + rh;
}

void RecordPainter::paintConclusion(Ctx &c, const core::RecordRun &run, double y) const
{
    const core::CheckStatus overall
        = run.result->valid ? run.result->overall : core::CheckStatus::Fail;
    c.box(0, y, c.w, 10, kShade, 0.4);
    c.text(3, y, c.w - 6, 10,
        tx("Conclusion: ", "检验结论：") + Labels::runStatus(*run.result)
            + (run.result->valid ? QString()
                                 : tx("  (the test conditions were not met, see page %1)",
                                     "  (不满足试验条件，见第 %1 页)")
                                       .arg(c.page + 1)),
        c.font(11, true), Qt::AlignLeft | Qt::AlignVCenter, statusColor(overall));
}

// The signatures under the conclusion (its box 10 mm high at `y`), and a sealed record's seal.
void RecordPainter::paintSignatures(Ctx &c, double y) const
{
    // A sealed record prints the seal under the signatures: the rows close up to make room.
    const bool sealed = m_record.seal.has_value();
    // The gaps close up when the page is shorter (a void test's notice) or fuller (the
    // amendment's line): the signatures stay above the footer.
    double g1 = sealed ? 12 : 16, g2 = sealed ? 11 : 13, gs = 8;
    {
        const double need = 10 + g1 + 5 + g2 + 7 + (sealed ? gs + 4.5 : 0);
        const double room = (c.h - 6.5) - y;
        const double slack = (g1 - 6) + (g2 - 8) + (sealed ? gs - 5 : 0);
        if (need > room && slack > 0) {
            const double f = std::min(1.0, (need - room) / slack);
            g1 -= (g1 - 6) * f;
            g2 -= (g2 - 8) * f;
            gs -= (gs - 5) * f;
        }
    }
    y += g1;

    const QFont sf = c.font(9.5);
    auto sign = [&](double x, const QString &role, const QString &name) {
        c.text(x, y, 25, 7, role, sf);
        c.text(x + 27, y, 58, 5.3, name, c.font(9), Qt::AlignLeft | Qt::AlignBottom,
            QColor(0x33, 0x33, 0x33));
        c.line(x + 25, y + 5.5, x + 85, y + 5.5, 0.25);
    };
    y += 5;
    sign(0, tx("Operator:", "检验员："), m_record.form.operatorName);
    sign(95, tx("Reviewer:", "审核员："), m_record.meta.reviewer);
    y += g2;
    sign(0, tx("Signature:", "签字："), QString());
    sign(95, tx("Date:", "日期："), QString());
    // The station's electronic seal: the key's fingerprint, which brakelab-cli verify names.
    if (sealed) {
        y += gs;
        c.text(0, y, c.w, 4.5,
            tx("Electronic seal of the station (Ed25519): %1 — check with brakelab-cli verify",
               "本站电子印章（Ed25519）：%1 — 可用 brakelab-cli verify 核验")
                .arg(m_record.seal->fingerprint()),
            c.font(8), Qt::AlignLeft | Qt::AlignVCenter, QColor(0x33, 0x33, 0x33));
    }
}

// ---- Page 4 of a run: measurement uncertainty and decision rule ---------------------------------
// The budget of every figure (JJF 1059.1: each input's contribution to u), u, U and the coverage
// interval, the receiver's certificate values and noise the evaluation used, and each verdict
// with its rule and probability of conformance (docs/uncertainty.md).

/// The budget table's columns (the figures) and its grid.
struct RecordPainter::BudgetTable {
    struct Column {
        core::UncertainFigure f;
        QString name;
        QString unit;
        int dec; ///< decimals of a contribution, u and the interval
    };
    std::vector<Column> cols;
    double first; ///< width of the inputs' column
    double cwid;  ///< width of a figure's column
    double rh = 5.2;
};

void RecordPainter::paintRunUncertainty(Ctx &c, const core::RecordRun &run) const
{
    paintFrame(c, c.page,
        tx("Run %1: measurement uncertainty and decision rule", "第 %1 次试验：测量不确定度与判定规则")
            .arg(run.number));
    double y = paintUncertaintyMethod(c, run, 16.0);
    y = paintUncertaintyBudget(c, run, y);
    paintUncertainDecisionRule(c, run, y);
}

/// The method, the certificates' maximum permissible errors and the receiver noise.
double RecordPainter::paintUncertaintyMethod(Ctx &c, const core::RecordRun &run, double y) const
{
    const core::RunUncertainty &un = run.result->uncertainty;
    const QFont df = c.font(8.5);
    y = c.section(y, tx("Method", "评定方法"));
    QString method = Labels::uncertaintyMethod(un.method);
    if (un.method == core::UncertaintyMethod::MonteCarlo)
        method += tx(", %1 trials", "，%1 次抽样").arg(un.trials)
            + (un.converged ? QString() : tx(" (the adaptive procedure did not reach its tolerance)",
                                             "（自适应程序未达到数值容差）"));
    y = c.paragraph(y, tx("Method of evaluation: ", "评定方法：") + method
            + tx("; expanded uncertainty U = k·u with k = 2 (coverage probability about 95 %).",
                 "；扩展不确定度 U = k·u，k = 2（包含概率约 95 %）。"),
        df);
    const core::UncertaintyBudget &b = run.budget;
    if (!run.budgetCertificates.isEmpty())
        y = c.paragraph(y, tx("Maximum permissible errors from the calibration certificates ",
                "最大允许误差取自校准证书 ")
                + run.budgetCertificates.join(tx(", ", "、"))
                + tx(" (in place of the defaults of Table 1).", "（代替表 1 的默认值）。"),
            df);
    y = c.paragraph(y, tx("Receiver certificate (maximum permissible errors, GB/T 44415-2024 Table 1): speed ±%1 km/h, "
            "position ±%2 mm, heading ±%3°, time ±%4 µs; pedal switch delay %5 to %6 ms (5.4.2.3).",
            "接收机校准证书（最大允许误差，GB/T 44415-2024 表 1）：速度 ±%1 km/h，位置 ±%2 mm，"
            "航向 ±%3°，时间 ±%4 µs；制动踏板开关延迟 %5～%6 ms（5.4.2.3）。")
             .arg(core::canonicalNumber(b.speedMpeMps * 3.6, 2), core::canonicalNumber(b.positionMpeM * 1000, 1),
                  core::canonicalNumber(b.headingMpeDeg, 2), core::canonicalNumber(b.timeMpeS * 1e6, 2),
                  core::canonicalNumber(b.pedalDelayMinS * 1000, 1), core::canonicalNumber(b.pedalDelayMaxS * 1000, 1)),
        df);
    y = c.paragraph(y, noiseText(un.noise), df);
    return y + 2;
}

QString RecordPainter::noiseText(const core::NoiseModel &n) const
{
    QString noise = tx("Receiver noise (1σ per epoch) %1: position %2 mm, height %3 mm, speed %4 km/h, heading %5°",
                       "接收机噪声（每历元 1σ）%1：位置 %2 mm，高程 %3 mm，速度 %4 km/h，航向 %5°")
                        .arg(n.fromData ? tx("estimated from this run's data", "由本次试验数据估计")
                                        : tx("as given", "按给定值"),
                             core::canonicalNumber(n.positionM * 1000, 1), core::canonicalNumber(n.upM * 1000, 1),
                             core::canonicalNumber(n.speedMps * 3.6, 3), core::canonicalNumber(n.headingDeg, 3));
    if (!n.fromData)
        return noise + tx(".", "。");
    return noise
        + (n.standstillUsed
                ? tx("; drift over seconds from the standstill after the stop: position %1 mm/√s.",
                     "；由停车后静止段估计的秒级漂移：位置 %1 mm/√s。")
                      .arg(core::canonicalNumber(std::sqrt(std::max(0.0, n.positionDriftM2PerS)) * 1000, 1))
                : tx("; no standstill recorded after the stop: the drift could not be estimated.",
                     "；停车后未记录静止段，无法估计漂移。"));
}

// The budget: inputs as rows, figures as columns, each cell the input's contribution to u; then
// u, U and the interval of each figure.
double RecordPainter::paintUncertaintyBudget(Ctx &c, const core::RecordRun &run, double y) const
{
    const core::RunUncertainty &un = run.result->uncertainty;
    y = c.section(y, tx("Uncertainty budget (contribution of each input to u)", "不确定度分量（各输入量对 u 的贡献）"));
    BudgetTable t;
    t.cols = {
        { core::UncertainFigure::InitialSpeed, QStringLiteral("v_a0"), QStringLiteral("km/h"), 2 },
        { core::UncertainFigure::BrakingDistance, QStringLiteral("S"), QStringLiteral("m"), 3 },
        { core::UncertainFigure::Mfdd, QStringLiteral("MFDD"), QStringLiteral("m/s²"), 3 },
        { core::UncertainFigure::CoordinationTime, QStringLiteral("t_r"), QStringLiteral("s"), 4 },
        { core::UncertainFigure::CorrectedDistance, QStringLiteral("S_norm"), QStringLiteral("m"), 3 },
        { core::UncertainFigure::Yaw, QStringLiteral("Δψ"), QStringLiteral("°"), 3 },
        { core::UncertainFigure::StopOffset, QStringLiteral("d"), QStringLiteral("m"), 3 },
        { core::UncertainFigure::LateralDeviation, tx("lat. dev.", "侧向偏离"), QStringLiteral("m"), 3 },
        { core::UncertainFigure::LaneDeparture, QStringLiteral("Δd"), QStringLiteral("m"), 3 },
    };
    t.first = 46.0 * c.w / 180.0;
    t.cwid = (c.w - t.first) / int(t.cols.size());
    const QFont hf = c.font(7.5, true);
    c.cell(0, y, t.first, 2 * t.rh, tx("Input", "输入量"), hf, Qt::AlignLeft | Qt::AlignVCenter, kShade);
    for (int i = 0; i < int(t.cols.size()); ++i)
        c.cell(t.first + i * t.cwid, y, t.cwid, 2 * t.rh, t.cols[i].name + u'\n' + t.cols[i].unit,
            hf, Qt::AlignCenter, kShade);
    y += 2 * t.rh;
    y = paintBudgetInputRows(c, t, un, y);
    y = paintBudgetSummaryRows(c, t, un, y);
    y += 1.5;
    y = c.paragraph(y, tx("Contributions and u in the figure's unit. Noise: the receiver's random errors; MPE: the "
            "certificate's maximum permissible errors taken as rectangular; processing: the ISO "
            "15037-2 filter's own effect on a noise-free run; discretisation: the epochs at which the "
            "formulas read the data. The interval is the Monte Carlo one where the figure is not "
            "linear in its inputs (near d = 0 and Δd = 0).",
            "各分量与 u 的单位同该测量值。噪声：接收机随机误差；MPE：校准证书的最大允许误差，按矩形分布；"
            "数据处理：ISO 15037-2 滤波在无噪声数据上的影响；离散化：公式读取数据的历元位置。"
            "测量值与输入量关系非线性时（d 与 Δd 接近 0），包含区间由蒙特卡洛法求得。"),
        c.font(7));
    return y + 3;
}

/// A row per input that contributes to any figure (JJF 1059.1), in the core's order.
double RecordPainter::paintBudgetInputRows(
    Ctx &c, const BudgetTable &t, const core::RunUncertainty &un, double y) const
{
    const QFont bf = c.font(7.5), nf = c.font(m_zh ? 7.5 : 7);
    auto contribution = [&](const core::FigureUncertainty &fu, const QString &input) {
        for (const core::BudgetContribution &bc : fu.budget)
            if (bc.input == input)
                return bc.u;
        return 0.0;
    };
    for (const QString &input : core::uncertaintyInputNames()) {
        bool any = false;
        for (const BudgetTable::Column &col : t.cols)
            any = any || contribution(un.figures[std::size_t(col.f)], input) > 0;
        if (!any)
            continue;
        c.cell(0, y, t.first, t.rh, Labels::uncertaintyInput(input), nf);
        for (int i = 0; i < int(t.cols.size()); ++i) {
            const core::FigureUncertainty &fu = un.figures[std::size_t(t.cols[i].f)];
            const double s = core::uncertainFigureScale(t.cols[i].f);
            const double v = contribution(fu, input) * s;
            c.cell(t.first + i * t.cwid, y, t.cwid, t.rh,
                std::isfinite(fu.u) && v > 0 ? core::canonicalNumber(v, t.cols[i].dec) : dash(),
                bf, Qt::AlignRight | Qt::AlignVCenter);
        }
        y += t.rh;
    }
    return y;
}

/// The combined standard uncertainty u, U (k = 2) and the coverage interval's ends, shaded.
double RecordPainter::paintBudgetSummaryRows(
    Ctx &c, const BudgetTable &t, const core::RunUncertainty &un, double y) const
{
    auto summaryRow = [&](const QString &label, auto value) {
        c.cell(0, y, t.first, t.rh, label, c.font(m_zh ? 7.5 : 7, true), Qt::AlignLeft | Qt::AlignVCenter, kShade);
        for (int i = 0; i < int(t.cols.size()); ++i) {
            const core::FigureUncertainty &fu = un.figures[std::size_t(t.cols[i].f)];
            const double s = core::uncertainFigureScale(t.cols[i].f);
            c.cell(t.first + i * t.cwid, y, t.cwid, t.rh,
                std::isfinite(fu.u) ? value(fu, s, t.cols[i].dec) : dash(), c.font(7.5, true),
                Qt::AlignRight | Qt::AlignVCenter, kShade);
        }
        y += t.rh;
    };
    summaryRow(tx("Combined standard uncertainty u", "合成标准不确定度 u"),
        [](const core::FigureUncertainty &fu, double s, int d) { return core::canonicalNumber(fu.u * s, d); });
    summaryRow(tx("Expanded uncertainty U (k = 2)", "扩展不确定度 U（k = 2）"),
        [](const core::FigureUncertainty &fu, double s, int d) { return core::canonicalUncertainty(fu.U * s, d); });
    summaryRow(tx("Interval, low end", "包含区间下限"),
        [](const core::FigureUncertainty &fu, double s, int d) { return core::canonicalNumber(fu.low * s, d); });
    summaryRow(tx("Interval, high end", "包含区间上限"),
        [](const core::FigureUncertainty &fu, double s, int d) { return core::canonicalNumber(fu.high * s, d); });
    return y;
}

// Decision rule and probability of conformance per verdict (ILAC-G8:09/2019, CNAS-GL015).
void RecordPainter::paintUncertainDecisionRule(Ctx &c, const core::RecordRun &run, double y) const
{
    const core::BrakeRunResult &r = *run.result;
    const QFont df = c.font(8.5);
    y = c.section(y, tx("Decision rule (ILAC-G8:09/2019, CNAS-GL015)", "判定规则（ILAC-G8:09/2019，CNAS-GL015）"));
    if (r.verdicts.empty()) {
        c.paragraph(y, tx("No limit preset chosen: not judged.", "未选择限值：不作判定。"), df);
        return;
    }
    const core::DecisionRule rule = r.verdicts.front().rule;
    QString ruleName = Labels::decisionRule(rule);
    if (!ruleName.isEmpty())
        ruleName[0] = ruleName[0].toUpper();
    y = c.paragraph(y, ruleName + tx(". ", "。")
            + (rule == core::DecisionRule::Guarded
                   ? tx("A verdict is pass or fail only when the whole interval ± U lies on one side of "
                        "the limit; otherwise it is a conditional pass or conditional fail.",
                        "仅当整个区间 ± U 位于限值一侧时判定为合格或不合格；否则为有条件合格或有条件不合格。")
                   : tx("The measured value is compared with the limit; the risk of a wrong "
                        "decision is shared and shown as the probability of conformance.",
                        "以测量值与限值比较；误判风险由双方分担，以符合概率表示。")),
        df);
    paintConformanceRows(c, r, y + 1);
}

/// Each verdict with its limit, its measured value ± U, its probability of conformance and its
/// status.
void RecordPainter::paintConformanceRows(Ctx &c, const core::BrakeRunResult &r, double y) const
{
    const double vw[5] = { 50.0 * c.w / 180.0, 40.0 * c.w / 180.0, 36.0 * c.w / 180.0,
                           24.0 * c.w / 180.0, 30.0 * c.w / 180.0 };
    double vx[5] = { 0 };
    for (int i = 1; i < 5; ++i)
        vx[i] = vx[i - 1] + vw[i - 1];
    const QString hdr[5] = { tx("Item", "项目"), tx("Limit", "限值"), tx("Measured ± U", "实测值 ± U"),
                             tx("Probability of conformance", "符合概率"), tx("Verdict", "判定") };
    for (int i = 0; i < 5; ++i)
        c.cell(vx[i], y, vw[i], 9, hdr[i], c.font(7.5, true), Qt::AlignLeft | Qt::AlignVCenter, kShade);
    y += 9;
    for (const core::VerdictResult &v : r.verdicts) {
        QString limit, measured;
        if (v.id != QLatin1String("braking")) {
            const bool lower = v.id == QLatin1String("mfdd");
            limit = (lower ? QStringLiteral("≥ ") : QStringLiteral("≤ ")) + verdictValue(v.limit, v.unit);
            measured = measuredWithU(v, r.uncertainty);
        }
        c.cell(vx[0], y, vw[0], 6, Labels::verdictName(v.id), c.font(8));
        c.cell(vx[1], y, vw[1], 6, limit, c.font(8));
        c.cell(vx[2], y, vw[2], 6, measured, c.font(8));
        c.cell(vx[3], y, vw[3], 6,
            std::isfinite(v.conformanceProbability) ? core::canonicalNumber(100.0 * v.conformanceProbability, 1) + QStringLiteral(" %")
                                                    : dash(),
            c.font(8), Qt::AlignRight | Qt::AlignVCenter);
        c.cell(vx[4], y, vw[4], 6, Labels::verdictStatus(r, v), c.font(8, true), Qt::AlignLeft | Qt::AlignVCenter,
            QColor(), statusColor(Labels::shownVerdictStatus(r, v)));
        y += 6;
    }
}

// ---- Page 2 of a run: checks, processing, notes, charts
// --------------------------------------------

/// The columns of a bordered table: widths in mm as designed for a 180 mm wide page, scaled to
/// the page's content width, and their left edges.
struct RecordPainter::Columns {
    std::vector<double> w; ///< widths, mm
    std::vector<double> x; ///< left edges, mm

    Columns(const Ctx &c, std::initializer_list<double> designMm)
    {
        const double u = c.w / 180.0;
        for (double d : designMm) {
            x.push_back(x.empty() ? 0.0 : x.back() + w.back());
            w.push_back(d * u);
        }
    }
    /// The shaded row of the column titles, `h` mm high; returns the y below it.
    double header(const Ctx &c, double y, double h, const QStringList &titles,
        const QFont &f) const
    {
        for (int i = 0; i < int(titles.size()); ++i)
            c.cell(x[std::size_t(i)], y, w[std::size_t(i)], h, titles[i], f,
                Qt::AlignLeft | Qt::AlignVCenter, kShade);
        return y + h;
    }
};

/// A run's second page, top to bottom: the validity checks, the processing, the core's notes and
/// the deviations from the standard. Each part paints from `y` and returns the y below it.
void RecordPainter::paintRunDetails(Ctx &c, const core::RecordRun &run) const
{
    paintFrame(c, c.page,
        m_zh ? QStringLiteral("第 %1 次试验：有效性检查、数据处理与偏离").arg(run.number)
             : QStringLiteral("Run %1: validity checks, processing and deviations").arg(run.number));
    double y = paintRunChecks(c, run, 17.0);
    y = paintProcessing(c, run, y);
    y = paintRunNotes(c, run, y);
    paintRunDeviations(c, run, y);
}

/// The validity checks of clauses 5 and 6 and of the environment: a row each with its clause,
/// measured value, limit and result.
double RecordPainter::paintRunChecks(Ctx &c, const core::RecordRun &run, double y) const
{
    y = c.section(y,
        tx("Validity checks (GB/T 44415-2024 clauses 5 and 6)",
            "有效性检查 (GB/T 44415-2024 第 5 章、第 6 章)"));
    const Columns cols(c, { 62.0, 36.0, 28.0, 28.0, 26.0 });
    const double rowH = kCheckRowMm;
    const QFont bf = c.font(8);
    y = cols.header(c, y, rowH,
        { tx("Check", "检查项目"), tx("Requirement", "依据"), tx("Measured", "实测值"),
            tx("Limit", "限值"), tx("Result", "结果") },
        c.font(8, true));
    for (const core::CheckResult &ch : runPageChecks(run)) {
        const QString limit = checkValueText(run, ch, ch.limit);
        c.cell(cols.x[0], y, cols.w[0], rowH, checkName(ch.id), bf);
        c.cell(cols.x[1], y, cols.w[1], rowH, shortClause(ch.clause), c.font(7));
        c.cell(cols.x[2], y, cols.w[2], rowH, checkValueText(run, ch, ch.measured), bf);
        c.cell(cols.x[3], y, cols.w[3], rowH,
            m_record.legacyLayout ? limit : limitWithComparison(ch, limit, m_record.layout), bf);
        c.cell(cols.x[4], y, cols.w[4], rowH, Labels::status(ch.status), c.font(8, true),
            Qt::AlignLeft | Qt::AlignVCenter, QColor(), statusColor(ch.status));
        y += rowH;
    }
    return y + 3;
}

/// The checks a run's page lists: the run's own and the environment's. Layout 3: the instrument
/// and preparation checks are the test's, printed once on the page "Instruments and
/// preparation". A record of an earlier layout was printed before these checks existed: without
/// them.
std::vector<core::CheckResult> RecordPainter::runPageChecks(const core::RecordRun &run) const
{
    std::vector<core::CheckResult> checks;
    for (const core::CheckResult &ch : run.result->checks)
        if (!core::stationCheckIds().contains(ch.id))
            checks.push_back(ch);
    checks.insert(checks.end(), m_record.environment.begin(), m_record.environment.end());
    return checks;
}

/// A check's name as the record's layout prints it: before layout 4, pre_pedal_duration was
/// named for the driving 6.3.4 asks, not for the recording it measures.
QString RecordPainter::checkName(const QString &id) const
{
    if (m_record.layout < 4 && id == QLatin1String("pre_pedal_duration"))
        return tx("Straight steady driving before the pedal", "踏板促动前直线稳定行驶时间");
    return Labels::checkName(id);
}

/// A check's measured value or limit as the run's page prints it. The pedal check's is the pedal
/// time: its UTC time of day (page 1 prints the date); wind is m/s as in Table A.1, not the
/// display speed unit.
QString RecordPainter::checkValueText(
    const core::RecordRun &run, const core::CheckResult &ch, double v) const
{
    if (ch.id == QLatin1String("pedal_event"))
        return !m_record.legacyLayout && std::isfinite(v)
            ? core::formatUtcTimeOfDay(v, run.absoluteTime)
            : QString();
    if (ch.id == QLatin1String("wind_speed"))
        return std::isfinite(v) ? core::canonicalNumber(v, 1) + QStringLiteral(" m/s") : dash();
    return Units().formatWithUnit(v, ch.unit);
}

/// The processing: a paragraph per line of processingLines().
double RecordPainter::paintProcessing(Ctx &c, const core::RecordRun &run, double y) const
{
    y = c.section(y, tx("Processing", "数据处理"));
    const QFont pf = c.font(8);
    for (const QString &line : processingLines(run)) {
        const double h = c.textHeight(c.w, line, pf);
        c.text(0, y, c.w, h, line, pf, Qt::AlignLeft | Qt::AlignTop);
        y += h + 0.8;
    }
    return y;
}

/// The filter; the antenna, the road's grade and the distance correction; the heading and t_r's
/// threshold; the raw log and the ENU origin; (layout 2) the signals the receiver used.
QStringList RecordPainter::processingLines(const core::RecordRun &run) const
{
    const core::BrakeRunResult &r = *run.result;
    QStringList proc { tx("Filter: ", "滤波：") + filterText(r.filter), antennaAndRoadText(r),
        tx("Heading: ", "方位角来源：") + Labels::headingSource(r.headingSource)
            + tx(" · t_r threshold: ", " · t_r 阈值：")
            + Labels::coordinationReference(r.coordinationReference) + QStringLiteral(" = ")
            + verdictValue(r.coordinationThresholdMps2, QStringLiteral("m/s^2")),
        rawLogText(run) };
    if (m_record.layout >= 2 && !m_record.legacyLayout && run.log) {
        const QString used = core::receiverSignalsSummary(run.log->receiver);
        if (!used.isEmpty())
            proc.append(tx("Constellations and frequencies used (from the raw log): ",
                           "使用的卫星系统与频点（取自原始数据）：")
                        + used);
    }
    return proc;
}

/// The filter of the run's evaluation (ISO 15037-2 4.3.5, or none).
QString RecordPainter::filterText(core::FilterMode filter) const
{
    return filter == core::FilterMode::Iso15037
        ? tx("ISO 15037-2 4.3.5 zero-phase low-pass (Butterworth order 4, 5 Hz, forward and "
             "backward; vertical 1 Hz); v_a0 and ψ_a0 from the line through the recorded 1.5 s "
             "before the pedal",
            "ISO 15037-2 4.3.5 零相位低通滤波 (4 阶 Butterworth，5 Hz，正反向；高程 1 Hz)；"
            "v_a0 与 ψ_a0 取制动踏板促动前 1.5 s 记录值的拟合直线")
        : tx("None: formulas (1) to (10) applied to the values as recorded (the deceleration for "
             "t_r is filtered)",
            "无滤波：公式 (1)～(10) 直接采用接收机记录值 (t_r 所用减速度经滤波)");
}

/// The main antenna from the vehicle centre (6.2.3), the steepest grade over 50 m (5.2.2) and
/// the distance correction ΔS (7.5).
QString RecordPainter::antennaAndRoadText(const core::BrakeRunResult &r) const
{
    const QString grade = std::isfinite(r.roadSlope)
        ? core::canonicalNumber(r.roadSlope * 100.0, 2) + QStringLiteral(" %")
        : dash();
    return tx("Main antenna from the vehicle centre (6.2.3): ", "主天线相对车辆中心位置 (6.2.3)：")
        + (m_zh ? QStringLiteral("前 %1 m，左 %2 m") : QStringLiteral("%1 m ahead, %2 m left"))
              .arg(core::canonicalNumber(r.antennaForwardM, 2),
                  core::canonicalNumber(r.antennaLeftM, 2))
        + tx(" · steepest longitudinal grade over 50 m (5.2.2): ",
            " · 任意 50 m 最大纵向坡度 (5.2.2)：")
        + grade
        + (m_zh ? QStringLiteral("（评定轨迹 %1 m）") : QStringLiteral(" (over %1 m of track)"))
              .arg(core::canonicalNumber(r.roadSlopeTrackM, 1))
        + tx(" · distance correction ΔS (7.5): ", " · 制动距离修正量 ΔS (7.5)：")
        + verdictValue(r.distanceCorrectionM, QStringLiteral("m"));
}

/// The raw log with its decoder, and the origin of the ENU frame (the user's base or the log).
QString RecordPainter::rawLogText(const core::RecordRun &run) const
{
    return tx("Raw log: ", "原始数据：") + m_record.sources[std::size_t(run.ref.source)].name
        + QStringLiteral(" (") + logFormatText(run) + QStringLiteral(") · ")
        + (m_record.settings.base ? tx("ENU origin: user base ", "坐标原点：用户基站 ")
                    + QStringLiteral("%1, %2, %3 m")
                          .arg(m_record.settings.base->latDeg, 0, 'f', 8)
                          .arg(m_record.settings.base->lonDeg, 0, 'f', 8)
                          .arg(m_record.settings.base->heightM, 0, 'f', 3)
                                  : tx("ENU origin from the log", "坐标原点取自原始数据"));
}

/// The core's notes in the record's language (paint() installs it), five at most; why a check
/// failed is in the deviations below.
double RecordPainter::paintRunNotes(Ctx &c, const core::RecordRun &run, double y) const
{
    const Units units;
    QStringList notes;
    for (const core::Note &n : run.result->noteCodes)
        notes << Labels::note(n, units, run.absoluteTime);
    if (notes.isEmpty())
        return y;
    y += 1;
    const QFont nf = c.font(7.5);
    const int shown = std::min<int>(int(notes.size()), 5);
    for (int i = 0; i < shown; ++i) {
        QString line = QStringLiteral("• ") + notes.at(i);
        if (i == shown - 1 && notes.size() > shown)
            line += tx(" (and %1 more notes)", " (另有 %1 条说明)").arg(notes.size() - shown);
        const double h = c.textHeight(c.w, line, nf);
        c.text(0, y, c.w, h, line, nf, Qt::AlignLeft | Qt::AlignTop, QColor(0x44, 0x44, 0x44));
        y += h + 0.5;
    }
    return y;
}

/// ISO 15037-2 5.1: "any deviation from this standard shall be listed in the test report". Those
/// of the instruments and the preparation are listed on their own page (layout 3): here only
/// their count.
void RecordPainter::paintRunDeviations(Ctx &c, const core::RecordRun &run, double y) const
{
    const bool stationPage = m_record.layout >= 3 && !m_record.legacyLayout;
    std::vector<core::Deviation> deviations;
    int stationDeviations = 0;
    for (const core::Deviation &d : run.result->deviations) {
        if (core::stationCheckIds().contains(d.checkId))
            stationDeviations += stationPage ? 1 : 0;
        else
            deviations.push_back(d);
    }
    const int deviationCount = int(deviations.size()) + stationDeviations;
    y += 2;
    y = c.section(y,
        m_zh ? QStringLiteral("与标准的偏离 (ISO 15037-2 5.1)：%1 项").arg(deviationCount)
             : QStringLiteral("Deviations from the standard (ISO 15037-2 5.1): %1")
                   .arg(deviationCount));
    const QFont df = c.font(7.5);
    if (deviationCount == 0) {
        c.text(0, y, c.w, 4.5, tx("None.", "无。"), df);
        y += 5.0;
    }
    if (stationDeviations > 0) {
        const QString line = m_zh
            ? QStringLiteral("检验仪器与准备：%1 项，列于“检验仪器与准备”页。").arg(stationDeviations)
            : QStringLiteral("Instruments and preparation: %1, listed on the page "
                             "\u201cInstruments and preparation\u201d.")
                  .arg(stationDeviations);
        const double h = c.textHeight(c.w, line, df);
        c.text(0, y, c.w, h, line, df, Qt::AlignLeft | Qt::AlignTop);
        y += h + 0.5;
    }
    paintDeviationList(c, run, deviations, y);
}

/// The run's own deviations, numbered, eight at most.
void RecordPainter::paintDeviationList(Ctx &c, const core::RecordRun &run,
    const std::vector<core::Deviation> &deviations, double y) const
{
    const Units units;
    const QFont df = c.font(7.5);
    const int shown = std::min<int>(int(deviations.size()), 8);
    for (int i = 0; i < shown; ++i) {
        QString line = QStringLiteral("%1. ").arg(i + 1)
            + Labels::deviation(deviations[std::size_t(i)], units, run.absoluteTime);
        if (i == shown - 1 && int(deviations.size()) > shown)
            line += tx(" (and %1 more)", " (另有 %1 项)").arg(int(deviations.size()) - shown);
        const double h = c.textHeight(c.w, line, df);
        c.text(0, y, c.w, h, line, df, Qt::AlignLeft | Qt::AlignTop);
        y += h + 0.5;
    }
}

// ---- Page 3 of a run: the charts
// -------------------------------------------------------------------------------

void RecordPainter::paintRunCharts(Ctx &c, const core::RecordRun &run) const
{
    const core::BrakeRunResult &r = *run.result;
    paintFrame(c, c.page,
        m_zh ? QStringLiteral("第 %1 次试验：速度、减速度与行驶轨迹").arg(run.number)
             : QStringLiteral("Run %1: speed, deceleration and trajectory").arg(run.number));
    double y = 17.0;
    // The charts: the screen's own renderers, laid out at 96 dpi and scaled to the page.
    const double bottom = c.h - 8.0;
    // The trajectory has equal axis scales: it gets the larger share to show the lane.
    const double avail = bottom - y - 2 * 8.0;
    const double speedH = std::max(50.0, avail * 0.47);
    const double trajectoryH = std::max(60.0, avail - speedH);
    auto drawChart = [&](const QString &titleText, auto &chart, double chartH) {
        y = c.section(y, titleText);
        const QRectF target = c.r(0, y, c.w, chartH - 1.0);
        const double scale = c.device->logicalDpiX() / kChartDpi;
        const QRectF logical(0, 0, target.width() / scale, target.height() / scale);
        if (!m_charts) {
            c.box(0, y, c.w, chartH - 1.0, QColor(), 0.2);
            y += chartH;
            return;
        }
        {
            // First pass on an image: QtCharts lays the legend out through posted layout
            // requests, which must be delivered before the real pass.
            QImage scratch(logical.size().toSize(), QImage::Format_ARGB32_Premultiplied);
            QPainter ip(&scratch);
            chart.render(ip, logical);
            ip.end();
            QCoreApplication::sendPostedEvents();
        }
        c.p->save();
        c.p->setClipRect(target);
        c.p->translate(target.topLeft());
        c.p->scale(scale, scale);
        chart.render(*c.p, logical);
        c.p->restore();
        c.box(0, y, c.w, chartH - 1.0, QColor(), 0.2);
        y += chartH;
    };
    if (run.log) {
        SpeedChart speed;
        speed.setRun(*run.log, r);
        drawChart(tx("Speed and deceleration (GB/T 44415-2024 7.1 to 7.4)",
                      "速度与减速度 (GB/T 44415-2024 7.1～7.4)"),
            speed, speedH);
        TrajectoryChart trajectory;
        trajectory.setRun(*run.log, r);
        drawChart(tx("Trajectory and virtual lane (7.7)", "行驶轨迹与虚拟车道 (7.7)"), trajectory,
            trajectoryH);
    }
}

// ---- Optional pages: ISO 15037-2 Annex A (general data) and Annex B (test conditions)
// ---------------------------------------------------------------------------------------

void RecordPainter::paintAnnex(Ctx &c, bool testConditions, int pageOfAnnex) const
{
    const core::AnnexData &d = m_record.form.heavyVehicle;
    paintFrame(c, c.page,
        testConditions ? tx("ISO 15037-2 Annex B: test conditions", "ISO 15037-2 附录 B：试验条件")
                       : tx("ISO 15037-2 Annex A: general data of the vehicle",
                           "ISO 15037-2 附录 A：试验报告——一般数据"));
    // Expand the rows: per-axle rows once per block of axles.
    const std::vector<AnnexRow> rows = annexRows(d, testConditions);
    const int axles = int(d.axles.size());
    const int blocks = std::max(1, (axles + kAnnexAxlesPerTable - 1) / kAnnexAxlesPerTable);
    struct Line {
        AnnexRow row;
        int block;
    };
    std::vector<Line> lines;
    for (int b = 0, i = 0; i < int(rows.size()); ++i) {
        const AnnexRow &r = rows[std::size_t(i)];
        if (r.kind == AnnexRow::AxleHeader) {
            // The header and the values of the section, block by block.
            int j = i + 1;
            while (j < int(rows.size()) && rows[std::size_t(j)].kind == AnnexRow::AxleValue)
                ++j;
            for (b = 0; b < blocks; ++b)
                for (int k = i; k < j; ++k)
                    lines.push_back({rows[std::size_t(k)], b});
            i = j - 1;
        } else {
            lines.push_back({r, 0});
        }
    }
    const std::size_t first = std::size_t(pageOfAnnex) * kAnnexRowsPerPage;
    const std::size_t last = std::min(lines.size(), first + kAnnexRowsPerPage);
    double y = 17.0;
    const QFont hf = c.font(8, true), bf = c.font(8);
    const double labelW = 70.0;
    for (std::size_t i = first; i < last; ++i) {
        const Line &l = lines[i];
        const core::AnnexSection &s = *l.row.section;
        const QString title = QString::fromUtf8(m_zh ? s.titleZh : s.titleEn);
        switch (l.row.kind) {
        case AnnexRow::Section:
            c.text(0, y, c.w, kAnnexRowMm, title, c.font(9.5, true));
            c.line(0, y + kAnnexRowMm, c.w, y + kAnnexRowMm, 0.3);
            break;
        case AnnexRow::Value: {
            const core::AnnexField &f = *l.row.field;
            QString label = QString::fromUtf8(m_zh ? f.labelZh : f.labelEn);
            if (*f.unit)
                label += QStringLiteral(" (%1)").arg(QString::fromUtf8(f.unit));
            c.cell(0, y, labelW, kAnnexRowMm, label, bf);
            c.cell(labelW, y, c.w - labelW, kAnnexRowMm,
                core::annexValueText(d.values.value(QLatin1String(f.key)), f, m_zh), bf);
            break;
        }
        case AnnexRow::AxleHeader:
        case AnnexRow::AxleValue: {
            const int from = l.block * kAnnexAxlesPerTable;
            const int count = std::min(kAnnexAxlesPerTable, axles - from);
            const double colW = (c.w - labelW) / kAnnexAxlesPerTable;
            if (l.row.kind == AnnexRow::AxleHeader) {
                c.cell(0, y, labelW, kAnnexRowMm, title, hf, Qt::AlignLeft | Qt::AlignVCenter,
                    kShade);
                for (int k = 0; k < count; ++k)
                    c.cell(labelW + k * colW, y, colW, kAnnexRowMm,
                        m_zh ? QStringLiteral("轴 %1").arg(from + k + 1)
                             : QStringLiteral("Axle %1").arg(from + k + 1),
                        hf, Qt::AlignCenter, kShade);
            } else {
                const core::AnnexField &f = *l.row.field;
                QString label = QString::fromUtf8(m_zh ? f.labelZh : f.labelEn);
                if (*f.unit)
                    label += QStringLiteral(" (%1)").arg(QString::fromUtf8(f.unit));
                c.cell(0, y, labelW, kAnnexRowMm, label, bf);
                for (int k = 0; k < count; ++k)
                    c.cell(labelW + k * colW, y, colW, kAnnexRowMm,
                        core::annexValueText(
                            d.axles.at(from + k).toObject().value(QLatin1String(f.key)), f, m_zh),
                        bf, Qt::AlignCenter);
            }
            break;
        }
        }
        y += kAnnexRowMm;
    }
}

// ---- Instruments and preparation (layout 3)
// ----------------------------------------------------------------------------

/// Layout 3, top to bottom: the instruments of the register with their certificates, the checks
/// of the instruments and the preparation, and the preparation answers. Each part paints from
/// `y` and returns the y below it.
void RecordPainter::paintInstruments(Ctx &c) const
{
    // ISO/IEC 17025 6.4 and 7.5: which instruments, which certificates, which preparation.
    paintFrame(c, c.page, tx("Instruments and preparation", "检验仪器与准备"));
    double y = paintInstrumentRegister(c, 17.0);
    y = paintStationChecks(c, y);
    paintPreparation(c, y);
}

/// The instruments of the test (ISO/IEC 17025 6.4; GB/T 44415-2024 5.4), or why none are listed.
double RecordPainter::paintInstrumentRegister(Ctx &c, double y) const
{
    const QFont bf = c.font(7.5);
    y = c.section(y, m_zh ? QStringLiteral("检验仪器 (ISO/IEC 17025 6.4；GB/T 44415-2024 5.4)")
                          : QStringLiteral("Instruments (ISO/IEC 17025 6.4; GB/T 44415-2024 5.4)"));
    if (!m_record.instruments) {
        const QString line = tx("No instrument register was given: the instruments, their "
                                "calibration and their maximum errors are not recorded (listed "
                                "below as not recorded).",
                                "未提供仪器登记：检验仪器、校准及最大允许误差未记录（下列检查为“未记录”）。");
        const double h = c.textHeight(c.w, line, bf);
        c.text(0, y, c.w, h, line, bf, Qt::AlignLeft | Qt::AlignTop);
        return y + h + 2.0;
    }
    if (m_record.instruments->empty()) {
        const QString line = tx("The register names no instrument of this test.",
                                "仪器登记中没有本次检验所用的仪器。");
        c.text(0, y, c.w, 5, line, bf);
        return y + 7.0;
    }
    y = paintInstrumentRows(c, y);
    y = paintInstrumentSelection(c, y + 1.0);
    return y + 1.5;
}

/// A row per instrument: what it is, make and model, serial number, certificate, laboratory,
/// validity and its status on the test date.
double RecordPainter::paintInstrumentRows(Ctx &c, double y) const
{
    const QFont bf = c.font(7.5);
    const double rowH = kCheckRowMm;
    const Columns cols(c, { 24.0, 34.0, 24.0, 28.0, 28.0, 20.0, 22.0 });
    y = cols.header(c, y, rowH + 1.5,
        { tx("Instrument", "仪器"), tx("Make and model", "厂牌型号"),
            tx("Serial number", "出厂编号"), tx("Certificate", "校准证书编号"),
            tx("Laboratory", "校准机构"), tx("Valid until", "有效期至"),
            tx("On the test date", "检验日状态") },
        c.font(7.5, true));
    for (const core::Instrument &ins : *m_record.instruments) {
        const QString model = QStringList{ ins.vendor, ins.model }.join(u' ').trimmed();
        const auto [status, colour] = calibrationStatusText(ins);
        const QString cells[7] = { instrumentRoleText(ins.role), model.isEmpty() ? dash() : model,
            ins.serial, ins.certificate.isEmpty() ? dash() : ins.certificate,
            ins.laboratory.isEmpty() ? dash() : ins.laboratory,
            ins.validUntil.isValid() ? ins.validUntil.toString(Qt::ISODate) : dash(), status };
        double h = rowH;
        for (int i = 0; i < 7; ++i)
            h = std::max(h, c.textHeight(cols.w[std::size_t(i)] - 3.0, cells[i], bf) + 1.2);
        for (int i = 0; i < 6; ++i)
            c.cell(cols.x[std::size_t(i)], y, cols.w[std::size_t(i)], h, cells[i], bf);
        c.cell(cols.x[6], y, cols.w[6], h, cells[6], c.font(7.5, true),
            Qt::AlignLeft | Qt::AlignVCenter, QColor(), colour);
        y += h;
    }
    return y;
}

QString RecordPainter::instrumentRoleText(core::InstrumentRole role) const
{
    switch (role) {
    case core::InstrumentRole::Receiver: return tx("RTK receiver", "RTK 接收机");
    case core::InstrumentRole::PedalSwitch: return tx("Pedal switch", "踏板触发开关");
    case core::InstrumentRole::ForceMeter: return tx("Pedal force meter", "踏板作用力计");
    case core::InstrumentRole::BaseStation: return tx("Base station", "基准站");
    }
    return QString();
}

/// The instrument's calibration on the test date (ISO/IEC 17025 6.4.13) and its colour.
std::pair<QString, QColor> RecordPainter::calibrationStatusText(const core::Instrument &ins) const
{
    const QDate testDate = m_record.instrumentsDate;
    if (!testDate.isValid())
        return { tx("test date unknown", "检验日期未知"), QColor(0x55, 0x55, 0x55) };
    switch (core::calibrationStatus(ins, testDate)) {
    case core::CalibrationStatus::Valid: return { tx("valid", "有效"), kPass };
    case core::CalibrationStatus::ExpiresSoon:
        return { tx("valid, expires soon", "有效，即将到期"), QColor(0x8a, 0x6d, 0x00) };
    case core::CalibrationStatus::Expired: return { tx("expired", "已过期"), kFail };
    case core::CalibrationStatus::NoCertificate: return { tx("no certificate", "无校准证书"), kFail };
    }
    return { QString(), kPass };
}

/// The date the certificates were judged on and the instruments chosen by serial number.
double RecordPainter::paintInstrumentSelection(Ctx &c, double y) const
{
    const QDate testDate = m_record.instrumentsDate;
    QStringList selection;
    if (testDate.isValid())
        selection << tx("Certificates judged on ", "证书有效性判定日期：") + testDate.toString(Qt::ISODate);
    if (!m_record.receiverSerial.isEmpty())
        selection << tx("receiver chosen by serial ", "指定接收机编号 ") + m_record.receiverSerial;
    if (!m_record.pedalSerial.isEmpty())
        selection << tx("pedal device chosen by serial ", "指定踏板装置编号 ") + m_record.pedalSerial;
    if (selection.isEmpty())
        return y;
    c.text(0, y, c.w, 4.5, selection.join(tx(" · ", "；")), c.font(7));
    return y + 5.0;
}

/// The checks of the instruments and the preparation, of every raw log's first run (they are the
/// test's, the same for each of its runs), then why those that did not pass did not.
double RecordPainter::paintStationChecks(Ctx &c, double y) const
{
    y = c.section(y, tx("Checks of the instruments and the preparation",
                        "检验仪器与准备的检查"));
    // Layout 4: the limit column holds the requirements in words.
    const Columns cols = m_record.layout >= 4 ? Columns(c, { 54.0, 34.0, 18.0, 42.0, 32.0 })
                                              : Columns(c, { 58.0, 34.0, 28.0, 28.0, 32.0 });
    y = cols.header(c, y, kCheckRowMm,
        { tx("Check", "检查项目"), tx("Requirement", "依据"), tx("Measured", "实测值"),
            tx("Limit", "限值"), tx("Result", "结果") },
        c.font(7.5, true));
    const Units units;
    const std::vector<int> firstRuns = firstRunOfEachSource();
    QStringList reasons;
    for (int k : firstRuns) {
        const core::RecordRun &run = m_record.runs[std::size_t(k)];
        for (const core::CheckResult &ch : run.result->checks) {
            if (!core::stationCheckIds().contains(ch.id))
                continue;
            y = paintStationCheckRow(c, cols, run, ch, firstRuns.size() > 1, y);
            if (!ch.reason.isEmpty())
                reasons << checkName(ch.id) + tx(": ", "：")
                        + Labels::note(ch.reason, units, run.absoluteTime);
        }
    }
    y += 1.0;
    const QFont sf = c.font(7);
    for (const QString &line : reasons) {
        const QString text = QStringLiteral("• ") + line;
        const double h = c.textHeight(c.w, text, sf);
        c.text(0, y, c.w, h, text, sf, Qt::AlignLeft | Qt::AlignTop, QColor(0x44, 0x44, 0x44));
        y += h + 0.4;
    }
    return y + 2.0;
}

/// The index of each raw log's first run, in the order of the runs.
std::vector<int> RecordPainter::firstRunOfEachSource() const
{
    std::vector<int> firstRuns;
    for (std::size_t i = 0; i < m_record.runs.size(); ++i) {
        const int src = m_record.runs[i].ref.source;
        bool seen = false;
        for (int k : firstRuns)
            seen = seen || m_record.runs[std::size_t(k)].ref.source == src;
        if (!seen)
            firstRuns.push_back(int(i));
    }
    return firstRuns;
}

/// A check of the instruments or the preparation; `nameLog`: prefixed by its raw log when the
/// record has several.
double RecordPainter::paintStationCheckRow(Ctx &c, const Columns &cols, const core::RecordRun &run,
    const core::CheckResult &ch, bool nameLog, double y) const
{
    const Units units;
    const QFont bf = c.font(7.5);
    QString name = checkName(ch.id);
    if (nameLog)
        name = (m_zh ? QStringLiteral("原始数据 %1：") : QStringLiteral("Log %1: "))
                   .arg(run.ref.source + 1) + name;
    const QString clause = shortClause(ch.clause);
    const QString limit
        = limitWithComparison(ch, units.formatWithUnit(ch.limit, ch.unit), m_record.layout);
    const double clauseH = c.textHeight(cols.w[1] - 3.0, clause, c.font(7)) + 1.2;
    const double h = m_record.layout >= 4
        ? std::max({ kCheckRowMm, clauseH, c.textHeight(cols.w[3] - 3.0, limit, bf) + 1.2 })
        : std::max(kCheckRowMm, clauseH);
    // Layout 3 printed an unanswered preparation as "0 items": the count answered no.
    const double measured = m_record.layout < 4 && ch.id == QLatin1String("preparation")
            && ch.status == core::CheckStatus::NotRecorded
        ? 0.0
        : ch.measured;
    c.cell(cols.x[0], y, cols.w[0], h, name, bf);
    c.cell(cols.x[1], y, cols.w[1], h, clause, c.font(7));
    c.cell(cols.x[2], y, cols.w[2], h, units.formatWithUnit(measured, ch.unit), bf);
    c.cell(cols.x[3], y, cols.w[3], h, limit, bf);
    c.cell(cols.x[4], y, cols.w[4], h, Labels::status(ch.status), c.font(7.5, true),
        Qt::AlignLeft | Qt::AlignVCenter, QColor(), statusColor(ch.status));
    return y + h;
}

/// The preparation of clause 6 and the site of 5.2.1 / 5.2.3, as answered: a row per item with
/// its clause, answer and note.
void RecordPainter::paintPreparation(Ctx &c, double y) const
{
    y = c.section(y, tx("Preparation (GB/T 44415-2024 5.2.1, 5.2.3, clause 6)",
                        "检验准备 (GB/T 44415-2024 5.2.1、5.2.3、第 6 章)"));
    const Columns cols(c, { 20.0, 104.0, 20.0, 36.0 });
    const double rowH = kCheckRowMm;
    y = cols.header(c, y, rowH,
        { tx("Clause", "条款"), tx("Item", "项目"), tx("Answer", "结果"), tx("Note", "备注") },
        c.font(7.5, true));
    const QFont sf = c.font(7);
    const core::PreparationRecord &prep = m_record.form.preparation;
    for (const core::PreparationItem &item : core::preparationItems()) {
        const QString id = QString::fromLatin1(item.id);
        const auto [answer, colour] = preparationAnswerText(prep.answer(id));
        const auto n = prep.notes.find(id);
        const QString note = n == prep.notes.end() ? QString() : n->second;
        const QString text = m_zh ? QString::fromUtf8(item.zh) : QString::fromUtf8(item.en);
        const double h = std::max({ rowH, c.textHeight(cols.w[1] - 3.0, text, sf) + 1.2,
            c.textHeight(cols.w[3] - 3.0, note, sf) + 1.2 });
        c.cell(cols.x[0], y, cols.w[0], h, QString::fromLatin1(item.clause), sf);
        c.cell(cols.x[1], y, cols.w[1], h, text, sf);
        c.cell(cols.x[2], y, cols.w[2], h, answer, c.font(7.5, true),
            Qt::AlignLeft | Qt::AlignVCenter, QColor(), colour);
        c.cell(cols.x[3], y, cols.w[3], h, note, sf);
        y += h;
    }
}

/// A preparation item's answer and its colour.
std::pair<QString, QColor> RecordPainter::preparationAnswerText(core::PreparationAnswer a) const
{
    switch (a) {
    case core::PreparationAnswer::Yes: return { tx("yes", "是"), kPass };
    case core::PreparationAnswer::No: return { tx("no", "否"), kFail };
    case core::PreparationAnswer::NotApplicable: return { tx("not applicable", "不适用"), Qt::black };
    case core::PreparationAnswer::Unanswered:
        return { tx("not recorded", "未记录"), QColor(0x1f, 0x5f, 0x9e) };
    }
    return { QString(), Qt::black };
}


// ---- Last page: summary of the runs, traceability
// ---------------------------------------------------

/// The summary table's grid: the run's number, a column per figure of Table A.1, the result.
struct RecordPainter::SummaryGrid {
    double first = 14.0, last = 22.0; ///< widths of the number's and the result's columns, mm
    double fw;                        ///< width of a figure's column, mm
    double headH = 14.0, rowH = 5.5;

    explicit SummaryGrid(const Ctx &c)
        : fw((c.w - first - last) / core::kRecordFigureCount)
    {
    }
};

/// The last page, top to bottom: the summary of the runs, the raw logs by SHA-256, the record's
/// identity and the software, and how to verify the record. Each part paints from `y` and
/// returns the y below it.
void RecordPainter::paintSummary(Ctx &c) const
{
    paintFrame(c, c.page, tx("Summary and traceability", "汇总与可追溯性"));
    double y = paintRunSummary(c, 17.0);
    // Traceability: the raw logs and the results by SHA-256, the software that made them.
    y = paintSourceHashes(c, y);
    y = paintRecordIdentity(c, y);
    paintVerifyHint(c, y);
}

/// The figures of every run with its result, then their mean, standard deviation and count.
double RecordPainter::paintRunSummary(Ctx &c, double y) const
{
    const int n = int(m_record.runs.size());
    y = c.section(y,
        m_zh ? QStringLiteral("试验汇总 (%1 次试验)").arg(n)
             : QStringLiteral("Summary of the runs (%1)").arg(n));
    const SummaryGrid g(c);
    y = paintSummaryHeader(c, g, y);
    y = paintSummaryRunRows(c, g, y);
    y = paintSummaryStatistics(c, g, y);
    y += 1.5;
    c.text(0, y, c.w, 8,
        tx("Mean and sample standard deviation (n − 1) over the valid runs, from the unrounded "
           "figures. *: Δd > 0, the body left the virtual lane.",
            "平均值与样本标准差 (n − 1) 按有效试验的未修约值计算。*：Δd 大于 "
            "0，车身偏出虚拟车道。"),
        c.font(7), Qt::AlignLeft | Qt::AlignTop, QColor(0x44, 0x44, 0x44));
    return y + 11;
}

/// The column titles: each figure with its unit.
double RecordPainter::paintSummaryHeader(Ctx &c, const SummaryGrid &g, double y) const
{
    const char *names[core::kRecordFigureCount][2] = {
        { "Initial braking speed", "制动初速度" },
        { "Braking distance", "制动距离" },
        { "Coordination time", "制动协调时间" },
        { "MFDD", "充分发出的平均减速度" },
        { "Yaw angle", "横摆角" },
        { "Lateral path deviation", "侧向路径偏离" },
        { "Body lane departure", "车身出线量" },
        { "Nominal braking distance", "名义制动距离" },
    };
    const QFont hf = c.font(7, true);
    c.cell(0, y, g.first, g.headH, tx("Run", "序号"), hf, Qt::AlignCenter, kShade);
    for (int i = 0; i < core::kRecordFigureCount; ++i) {
        const auto &spec = core::recordFigureSpecs()[std::size_t(i)];
        c.cell(g.first + i * g.fw, y, g.fw, g.headH,
            tx(names[i][0], names[i][1]) + QStringLiteral("\n") + unitSymbol(spec.unit), hf,
            Qt::AlignCenter, kShade);
    }
    c.cell(c.w - g.last, y, g.last, g.headH, tx("Result", "结论"), hf, Qt::AlignCenter, kShade);
    return y + g.headH;
}

/// A row per run: its figures as printed, "*" by a lane departure, and its result.
double RecordPainter::paintSummaryRunRows(Ctx &c, const SummaryGrid &g, double y) const
{
    const QFont bf = c.font(8);
    for (const core::RecordRun &run : m_record.runs) {
        c.cell(0, y, g.first, g.rowH, QString::number(run.number), bf, Qt::AlignCenter);
        for (int i = 0; i < core::kRecordFigureCount; ++i) {
            QString v = run.printed[std::size_t(i)];
            if (i == int(RecordFigure::LaneDeparture) && run.laneDeparted)
                v += QStringLiteral(" *");
            c.cell(g.first + i * g.fw, y, g.fw, g.rowH, v.isEmpty() ? dash() : v, bf,
                Qt::AlignRight | Qt::AlignVCenter);
        }
        const core::CheckStatus st
            = run.result->valid ? run.result->overall : core::CheckStatus::Fail;
        c.cell(c.w - g.last, y, g.last, g.rowH, Labels::runStatus(*run.result), c.font(8, true),
            Qt::AlignLeft | Qt::AlignVCenter, QColor(), statusColor(st));
        y += g.rowH;
    }
    return y;
}

/// The statistics over the valid runs, shaded: mean, standard deviation, number of valid runs.
double RecordPainter::paintSummaryStatistics(Ctx &c, const SummaryGrid &g, double y) const
{
    const QFont bf = c.font(8);
    auto statRow = [&](const QString &label, auto value) {
        c.cell(0, y, g.first, g.rowH, QString(), bf, Qt::AlignCenter, kShade);
        for (int i = 0; i < core::kRecordFigureCount; ++i) {
            const auto &spec = core::recordFigureSpecs()[std::size_t(i)];
            const QString v = value(m_record.summary[std::size_t(i)], spec.decimals);
            c.cell(g.first + i * g.fw, y, g.fw, g.rowH, v.isEmpty() ? dash() : v, bf,
                Qt::AlignRight | Qt::AlignVCenter, kShade);
        }
        c.cell(c.w - g.last, y, g.last, g.rowH, label, c.font(7.5, true),
            Qt::AlignLeft | Qt::AlignVCenter, kShade);
        y += g.rowH;
    };
    statRow(tx("Mean", "平均值"),
        [](const core::RecordStatistic &s, int d) { return core::canonicalNumber(s.mean, d); });
    statRow(tx("Std. dev.", "标准差"),
        [](const core::RecordStatistic &s, int d) { return core::canonicalNumber(s.stddev, d); });
    statRow(tx("Valid runs", "有效次数"),
        [](const core::RecordStatistic &s, int) { return QString::number(s.count); });
    return y;
}

/// The traceability's table of the raw logs: number, name, size and SHA-256 of each.
double RecordPainter::paintSourceHashes(Ctx &c, double y) const
{
    y = c.section(y, tx("Traceability", "可追溯性"));
    const QFont bf = c.font(8), mono = c.font(7.5, false, true);
    const double nw = 10.0, namew = c.w - 10.0 - 18.0 - 114.0, sizew = 18.0;
    const double hashw = c.w - nw - namew - sizew;
    const QString th[4] = { tx("No.", "序号"), tx("Raw log", "原始数据文件"), tx("Bytes", "字节数"),
        QStringLiteral("SHA-256") };
    const double tw[4] = { nw, namew, sizew, hashw };
    double x = 0;
    for (int i = 0; i < 4; ++i) {
        c.cell(x, y, tw[i], 6, th[i], c.font(7.5, true), Qt::AlignLeft | Qt::AlignVCenter, kShade);
        x += tw[i];
    }
    y += 6;
    for (std::size_t i = 0; i < m_record.sources.size(); ++i) {
        const core::RecordSource &s = m_record.sources[i];
        const double h = std::max(6.0, c.textHeight(namew - 3.0, s.name, bf) + 1.5);
        c.cell(0, y, nw, h, QString::number(i + 1), bf);
        c.cell(nw, y, namew, h, s.name, bf);
        c.cell(nw + namew, y, sizew, h, QString::number(s.sizeBytes), bf,
            Qt::AlignRight | Qt::AlignVCenter);
        c.cell(nw + namew + sizew, y, hashw, h, QString::fromLatin1(s.sha256Hex), mono);
        y += h;
    }
    return y + 3;
}

/// The record's number, the results' SHA-256, the software, the creation time, the processing
/// and the uncertainty method with the decision rule.
double RecordPainter::paintRecordIdentity(Ctx &c, double y) const
{
    const QFont mono = c.font(7.5, false, true);
    const double lw = 42.0;
    auto kv = [&](const QString &k, const QString &v, const QFont &vf) {
        // A value longer than a line wraps and the row grows with it (a fixed row clipped it).
        const double h = m_record.legacyLayout ? 5.5 : std::max(5.5, c.textHeight(c.w - lw, v, vf) + 0.6);
        c.text(0, y, lw, 5.5, k, c.font(8.5, true));
        c.text(lw, y, c.w - lw, h, v, vf, h > 5.5 ? Qt::AlignLeft | Qt::AlignTop : Qt::AlignLeft | Qt::AlignVCenter);
        y += m_record.legacyLayout ? 5.8 : h + 0.3;
    };
    if (!m_record.legacyLayout)
        kv(tx("Record number:", "记录编号："), m_record.recordId(), mono);
    kv(tx("Results SHA-256:", "检验结果 SHA-256："), QString::fromLatin1(m_record.resultsSha256),
        mono);
    kv(tx("Software:", "软件版本："), m_record.softwareVersion, c.font(8.5));
    kv(tx("Created:", "生成时间："),
        m_record.created.toUTC().toString(QStringLiteral("yyyy-MM-dd HH:mm:ss"))
            + QStringLiteral(" UTC"),
        c.font(8.5));
    kv(tx("Processing:", "数据处理："), Labels::filterMode(m_record.settings.filter), c.font(8.5));
    kv(tx("Uncertainty:", "不确定度："),
        Labels::uncertaintyMethod(m_record.settings.uncertainty.method)
            + tx(" · decision rule: ", " · 判定规则：")
            + Labels::decisionRule(m_record.settings.uncertainty.rule),
        c.font(8.5));
    return y + 2;
}

/// What the PDF embeds and the command that confirms the record against the raw logs.
void RecordPainter::paintVerifyHint(Ctx &c, double y) const
{
    const QString how = tx(
        "This PDF embeds the canonical record (the figures as printed, the SHA-256 of each raw log "
        "and of the results, the form and the settings) in its XMP metadata. To confirm that the "
        "record matches the raw logs and has not been edited, run:",
        "本 PDF 的 XMP 元数据中嵌入了规范化检验记录 "
        "(按打印精度的检验结果、各原始数据文件与检验结果的 "
        "SHA-256、表单与处理设置)。如需确认本记录与原始数据一致且未被修改，请运行：");
    const double hh = c.textHeight(c.w, how, c.font(8));
    c.text(0, y, c.w, hh, how, c.font(8), Qt::AlignLeft | Qt::AlignTop);
    y += hh + 1.5;
    c.box(0, y, c.w, 7, kShade, 0.2);
    c.text(2, y, c.w - 4, 7,
        tx("brakelab-cli verify REPORT.pdf RAW-LOG…",
            "brakelab-cli verify 本报告.pdf 原始数据文件…"),
        c.font(8.5, false, true));
}

// ---- Driver
// --------------------------------------------------------------------------------------------

void RecordPainter::paint(
    QPainter &painter, QPagedPaintDevice &device, int fromPage, int toPage) const
{
    // Check and verdict names come from the translator: print in the record's language.
    const QString previous = Language::current();
    const bool switchLanguage = previous != m_record.language;
    if (switchLanguage)
        Language::set(m_record.language);

    Ctx c;
    c.p = &painter;
    c.device = &device;
    c.k = device.logicalDpiX() / 25.4;
    c.w = device.width() / c.k;
    c.h = device.height() * (device.logicalDpiX() / double(device.logicalDpiY())) / c.k;
    c.families = cjkFamilies();
    const std::vector<PageSpec> layout = pages();
    c.pages = int(layout.size());
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setRenderHint(QPainter::TextAntialiasing);
    const int from = fromPage > 0 ? fromPage : 1;
    const int to = toPage > 0 ? std::min(toPage, c.pages) : c.pages;
    bool firstPainted = true;
    for (int page = from; page <= to; ++page) {
        if (!firstPainted)
            device.newPage();
        firstPainted = false;
        c.page = page;
        painter.save();
        // A void test's reprint: the notice in a band above the page, the page below it.
        const double fullH = c.h;
        if (const double band = paintVoidNotice(c); band > 0) {
            painter.translate(0, band * c.k);
            c.h = fullH - band;
        }
        const PageSpec spec = layout[std::size_t(page - 1)];
        switch (spec.kind) {
        case PageKind::RunTable:
            paintRunTable(c, m_record.runs[std::size_t(spec.index)]);
            break;
        case PageKind::RunDetails:
            paintRunDetails(c, m_record.runs[std::size_t(spec.index)]);
            break;
        case PageKind::RunCharts:
            paintRunCharts(c, m_record.runs[std::size_t(spec.index)]);
            break;
        case PageKind::RunUncertainty:
            paintRunUncertainty(c, m_record.runs[std::size_t(spec.index)]);
            break;
        case PageKind::AnnexA:
            paintAnnex(c, false, spec.index);
            break;
        case PageKind::AnnexB:
            paintAnnex(c, true, spec.index);
            break;
        case PageKind::Instruments:
            paintInstruments(c);
            break;
        case PageKind::Summary:
            paintSummary(c);
            break;
        }
        painter.restore();
        c.h = fullH;
        paintVoidStamp(c);
    }
    if (switchLanguage && !previous.isEmpty())
        Language::set(previous);
}

bool RecordPainter::writePdf(const QString &path, QString *error) const
{
    QPdfWriter writer(path);
    writer.setResolution(1200);
    writer.setTitle(title());
    writer.setCreator(m_record.softwareVersion);
    writer.setDocumentXmpMetadata(core::recordXmp(m_record, title()));
    setupPage(writer);
    QPainter painter;
    if (!painter.begin(&writer)) {
        if (error)
            *error = QStringLiteral("cannot write %1").arg(path);
        return false;
    }
    paint(painter, writer);
    if (!painter.end()) {
        if (error)
            *error = QStringLiteral("cannot write %1").arg(path);
        return false;
    }
    if (!QFileInfo(path).isFile() || QFileInfo(path).size() == 0) {
        if (error)
            *error = QStringLiteral("cannot write %1").arg(path);
        return false;
    }
    return true;
}

} // namespace brakelab::ui
