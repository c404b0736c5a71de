// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Paints a core::InspectionRecord (GB/T 44415-2024 Annex A Table A.1 and what follows it) onto
// any paged device, QPdfWriter or QPrinter, with a millimetre layout on A4 portrait (STYLE 7).
// The charts are painted by the screen's own SpeedChart/TrajectoryChart::render(). One renderer
// for the PDF file, the printer and the print preview (docs/report.md).

#include "core/report/inspection_record.h"

#include <QColor>
#include <QRectF>
#include <QString>
#include <QStringList>

#include <utility>
#include <vector>

class QFont;
class QPagedPaintDevice;
class QPainter;

namespace brakelab::ui {

class RecordPainter
{
public:
    /// The record must outlive the painter (it points into its session for the charts).
    explicit RecordPainter(const core::InspectionRecord &record);

    /// Pages: three per run (Table A.1 with verdicts and signatures; checks, processing and
    /// deviations; the charts), the ISO 15037-2 Annex A and B pages when their data are filled
    /// in, and a last one (summary of the runs, traceability).
    int pageCount() const;

    /// A4 portrait with 15 mm margins on a QPdfWriter or QPrinter.
    static void setupPage(QPagedPaintDevice &device);

    /// Paints pages fromPage..toPage (1-based, inclusive; 0 = all) with a painter already active
    /// on `device`; calls device.newPage() between pages. Switches the application language to
    /// the record's for the duration when it differs (check and verdict names are translated).
    void paint(
        QPainter &painter, QPagedPaintDevice &device, int fromPage = 0, int toPage = 0) const;

    /// Writes the record as a PDF with the canonical record embedded in its XMP metadata (the
    /// fonts are embedded as subsets by Qt). False with a one-line reason on failure.
    bool writePdf(const QString &path, QString *error = nullptr) const;

    /// Without charts only their frames and titles are painted: `verify` compares the visible
    /// text outside the charts (chart tick labels depend on the application's font metrics).
    void setChartsEnabled(bool enabled) { m_charts = enabled; }

    /// "表 A.1 检验记录 …" / "Inspection record …": the document title.
    QString title() const;

    /// The font families the record uses, CJK first: WenQuanYi Micro Hei (Debian
    /// fonts-wqy-microhei), Noto Sans CJK SC (fonts-noto-cjk), Source Han Sans SC, then any
    /// installed family that supports Simplified Chinese. Empty when none is installed (Chinese
    /// would print as boxes; writePdf still works).
    static QStringList cjkFamilies();

private:
    struct Ctx;
    enum class PageKind { RunTable, RunDetails, RunCharts, RunUncertainty, AnnexA, AnnexB,
                          Instruments, Summary };
    struct PageSpec {
        PageKind kind;
        int index; ///< run index, or page of the annex
    };
    std::vector<PageSpec> pages() const;
    void paintRunCharts(Ctx &c, const core::RecordRun &run) const;
    /// The columns of a bordered table, scaled to the page, with their shaded title row.
    struct Columns;

    /// A run's second page, top to bottom: the validity checks, the processing, the core's notes
    /// and the deviations from the standard. Each part paints from `y` and returns the y below.
    void paintRunDetails(Ctx &c, const core::RecordRun &run) const;
    double paintRunChecks(Ctx &c, const core::RecordRun &run, double y) const;
    std::vector<core::CheckResult> runPageChecks(const core::RecordRun &run) const;
    QString checkName(const QString &id) const;
    QString checkValueText(
        const core::RecordRun &run, const core::CheckResult &ch, double v) const;
    double paintProcessing(Ctx &c, const core::RecordRun &run, double y) const;
    QStringList processingLines(const core::RecordRun &run) const;
    QString filterText(core::FilterMode filter) const;
    QString antennaAndRoadText(const core::BrakeRunResult &r) const;
    QString rawLogText(const core::RecordRun &run) const;
    double paintRunNotes(Ctx &c, const core::RecordRun &run, double y) const;
    void paintRunDeviations(Ctx &c, const core::RecordRun &run, double y) const;
    void paintDeviationList(Ctx &c, const core::RecordRun &run,
        const std::vector<core::Deviation> &deviations, double y) const;

    /// A run's first page, top to bottom: the run's line, an amended test's notice, Table A.1
    /// (vehicle, test conditions, results), the notes under it, the GB 7258 verdicts, the
    /// conclusion and the signatures. Each part paints from `y` and returns the y below it.
    struct TableA1;
    void paintRunTable(Ctx &c, const core::RecordRun &run) const;
    double paintRunLine(Ctx &c, const core::RecordRun &run, double y) const;
    double paintAmendmentNotice(Ctx &c, double y) const;
    void paintVehicleRows(TableA1 &t) const;
    void paintConditionRows(TableA1 &t, const core::RecordRun &run) const;
    void paintResultRows(TableA1 &t, const core::RecordRun &run) const;
    void paintLaneDepartureRow(TableA1 &t, const core::RecordRun &run) const;
    double paintTableNotes(Ctx &c, const core::RecordRun &run, double y) const;
    double paintVerdicts(Ctx &c, const core::RecordRun &run, double y) const;
    /// The limit and measured value of a verdict's row, as the record prints them.
    std::pair<QString, QString> verdictLimitAndMeasured(const core::VerdictResult &v,
                                                        const core::LimitPreset &p) const;
    double paintDecisionRuleLine(Ctx &c, const core::RecordRun &run, double y) const;
    void paintConclusion(Ctx &c, const core::RecordRun &run, double y) const;
    void paintSignatures(Ctx &c, double y) const;
    /// The date and time of the test as the form gives it, in the record's language.
    QString testDateText() const;

    /// A run's uncertainty page: the method, the budget, the decision rule.
    struct BudgetTable;
    void paintRunUncertainty(Ctx &c, const core::RecordRun &run) const;
    double paintUncertaintyMethod(Ctx &c, const core::RecordRun &run, double y) const;
    QString noiseText(const core::NoiseModel &n) const;
    double paintUncertaintyBudget(Ctx &c, const core::RecordRun &run, double y) const;
    double paintBudgetInputRows(Ctx &c, const BudgetTable &t, const core::RunUncertainty &un,
                                double y) const;
    double paintBudgetSummaryRows(Ctx &c, const BudgetTable &t, const core::RunUncertainty &un,
                                  double y) const;
    void paintUncertainDecisionRule(Ctx &c, const core::RecordRun &run, double y) const;
    void paintConformanceRows(Ctx &c, const core::BrakeRunResult &r, double y) const;

    /// The last page, top to bottom: the summary of the runs, the raw logs by SHA-256, the
    /// record's identity and the software, and how to verify the record.
    struct SummaryGrid;
    void paintSummary(Ctx &c) const;
    double paintRunSummary(Ctx &c, double y) const;
    double paintSummaryHeader(Ctx &c, const SummaryGrid &g, double y) const;
    double paintSummaryRunRows(Ctx &c, const SummaryGrid &g, double y) const;
    double paintSummaryStatistics(Ctx &c, const SummaryGrid &g, double y) const;
    double paintSourceHashes(Ctx &c, double y) const;
    double paintRecordIdentity(Ctx &c, double y) const;
    void paintVerifyHint(Ctx &c, double y) const;

    /// Layout 3: the instruments with their certificates, the checks of the instruments and the
    /// preparation, and the preparation answers (ISO/IEC 17025 6.4, 7.5).
    void paintInstruments(Ctx &c) const;
    double paintInstrumentRegister(Ctx &c, double y) const;
    double paintInstrumentRows(Ctx &c, double y) const;
    /// "RTK receiver", "Pedal switch", … in the record's language.
    QString instrumentRoleText(core::InstrumentRole role) const;
    std::pair<QString, QColor> calibrationStatusText(const core::Instrument &ins) const;
    double paintInstrumentSelection(Ctx &c, double y) const;
    double paintStationChecks(Ctx &c, double y) const;
    std::vector<int> firstRunOfEachSource() const;
    double paintStationCheckRow(Ctx &c, const Columns &cols, const core::RecordRun &run,
        const core::CheckResult &ch, bool nameLog, double y) const;
    void paintPreparation(Ctx &c, double y) const;
    std::pair<QString, QColor> preparationAnswerText(core::PreparationAnswer a) const;
    void paintAnnex(Ctx &c, bool testConditions, int pageOfAnnex) const;
    /// Pages of ISO 15037-2 Annex A (general data) or B (test conditions): 0 when not filled.
    int annexPages(bool testConditions) const;
    void paintFrame(Ctx &c, int page, const QString &subtitle) const;
    /// A void test's reprint: "作废：记录 N … 作废原因：…" in a band at the top of the page
    /// (returns its height in mm, 0 when not void), and 作废 / VOID across the page.
    double paintVoidNotice(Ctx &c) const;
    void paintVoidStamp(Ctx &c) const;
    QString voidNotice() const;
    /// A GNSS time in the record's language.
    QString gpsTime(double timeS, bool absoluteTime) const;
    /// The decoder of a run's raw log ("NMEA", "CSV, recognised automatically").
    QString logFormatText(const core::RecordRun &run) const;
    QString tx(const char *en, const char *zh) const;

    const core::InspectionRecord &m_record;
    bool m_zh = false;
    bool m_charts = true;
};

} // namespace brakelab::ui
