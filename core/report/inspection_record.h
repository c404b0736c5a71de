// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The inspection record of GB/T 44415-2024 clause 8 / Annex A Table A.1, GUI-free (STYLE 7): the
// figures of every run at the precision they are printed, the limits and verdicts, the checks,
// the form, and the traceability data (SHA-256 of every raw log and of the results, software
// version). ui/report/RecordPainter paints it; `brakelab-cli verify` rebuilds it from the raw logs
// and compares (docs/report.md). The canonical JSON (toJson) is what the PDF embeds.

#include "core/analysis/brake_analysis.h"
#include "core/analysis/limits.h"
#include "core/report/session.h"
#include "core/result.h"

#include <QByteArray>
#include <QDateTime>
#include <QJsonObject>
#include <QString>

#include <array>
#include <optional>
#include <vector>

namespace brakelab::core {

/// The current record layout (InspectionRecord::layout): 2 prints the receiver the raw log
/// names (vendor, model, serial number, firmware) in Table A.1's test conditions; 3 adds the
/// page "Instruments and preparation" (ISO/IEC 17025 6.4, 7.5; GB/T 44415-2024 5.4, clause 6)
/// and the checks of core/analysis/station_checks.h to the results; 4 prints the instruments' and
/// the preparation's limits as their requirement in words, one comparison per check
/// (core::limitComparison) and names pre_pedal_duration "Gap-free recording before the pedal".
inline constexpr int kRecordLayout = 4;

/// The Table A.1 results (检验结果) of one run, in the order the record prints them.
enum class RecordFigure {
    InitialSpeed, ///< 制动初速度 v_a0, km/h
    BrakingDistance, ///< 制动距离 S, m
    CoordinationTime, ///< 制动协调时间 t_r, s
    Mfdd, ///< 充分发出的平均减速度 MFDD, m/s^2
    Yaw, ///< 横摆角 Δψ, degrees
    LateralDeviation, ///< 侧向路径偏离 (BrakeRunResult::lateralDeviationM), m
    LaneDeparture, ///< 车身出线量 Δd (formula (10)), m
    CorrectedDistance, ///< 名义制动距离 = S_norm (7.5), m
};
inline constexpr int kRecordFigureCount = 8;

/// How a figure is printed: canonical key, unit as printed, decimals. The precision is the
/// record's (docs/report.md): km/h 0.1, m 0.01, s 0.01, m/s^2 0.01, degrees 0.1. `verify`
/// compares at exactly this precision.
struct RecordFigureSpec {
    RecordFigure figure;
    const char *key; ///< "v_a0_kmh", ... (the keys of `analyze --json`)
    const char *unit; ///< "km/h", "m", "s", "m/s^2", "deg"
    int decimals;
};
const std::array<RecordFigureSpec, kRecordFigureCount> &recordFigureSpecs();
const RecordFigureSpec &recordFigureSpec(RecordFigure f);
/// The uncertainty figure of a record figure (the same key).
UncertainFigure uncertainFigureOf(RecordFigure f);
/// U of a run's figure in the record figure's printed unit (NaN when not evaluated).
double recordFigureU(const BrakeRunResult &r, RecordFigure f);
/// A value rounded up to `decimals` (GUM 7.2.6: an uncertainty is never printed smaller).
QString canonicalUncertainty(double U, int decimals);

/// Precision of the test conditions printed in Table A.1.
struct RecordConditionPrecision {
    static constexpr int kSpeedKmh = 1; ///< 名义制动初速度
    static constexpr int kLaneWidthM = 2; ///< 车道规定宽度
    static constexpr int kVehicleSizeMm = 0; ///< 车辆尺寸
    static constexpr int kTemperatureC = 1; ///< 环境温度
    static constexpr int kWindMps = 1; ///< 风速
};

/// The figure of a run in its printed unit (full precision; NaN when not evaluable).
double recordFigureValue(const BrakeRunResult &run, RecordFigure f);

/// The canonical decimal text of a value at `decimals` ("13.46", "-0.12"); empty for NaN. What
/// the record prints and embeds, independent of the locale (and never "-0.00").
QString canonicalNumber(double value, int decimals);

/// Station data that Table A.1 does not hold (printed in the header and the signature block).
struct RecordMetadata {
    QString stationName; ///< 检验机构
    QString reviewer; ///< 审核员 (the operator 检验员 is InspectionForm::operatorName)
    bool operator==(const RecordMetadata &) const = default;
};

/// One raw log of the record.
struct RecordSource {
    QString name; ///< file name (no folder)
    QByteArray sha256Hex; ///< of the raw bytes, lowercase hex
    qint64 sizeBytes = 0;
    formats::LogFormat format = formats::LogFormat::Auto; ///< as read
};

/// One run of the record: what Table A.1 prints for it, plus the verdicts and checks.
struct RecordRun {
    int number = 0; ///< 1-based over the record
    RunRef ref; ///< source and run index in the session
    double pedalTimeS = kNaN;
    bool absoluteTime = false;
    std::array<double, kRecordFigureCount> values {}; ///< printed unit, full precision
    std::array<QString, kRecordFigureCount> printed; ///< canonicalNumber at the spec's decimals
    /// The expanded uncertainty U (k = 2) of each figure at the spec's decimals, rounded up
    /// (GUM 7.2.6); empty when not evaluated (docs/uncertainty.md).
    std::array<QString, kRecordFigureCount> printedU;
    bool laneDeparted = false; ///< Δd > 0: the 出线 box is ticked
    double nominalSpeedKmh = kNaN; ///< v'_0 used (form or preset)
    double laneWidthM = kNaN; ///< W_x used
    /// The uncertainty budget the run was evaluated with: the settings', or the certificate's
    /// maximum errors in its place (LogAnalysis::budgetFromCertificate), and then the
    /// certificates that gave them, with the instrument's serial ("JZ-2026-0301 (12411)"), for the budget page.
    UncertaintyBudget budget;
    QStringList budgetCertificates;
    /// Points to the session's data: valid while the session is unchanged (charts, notes).
    const BrakeRunResult *result = nullptr;
    const RecordedRun *log = nullptr;
};

/// Mean and sample standard deviation (n - 1) of one figure over the valid runs.
struct RecordStatistic {
    int count = 0;
    double mean = kNaN;
    double stddev = kNaN; ///< NaN for fewer than 2 values
};

/// The station's seal on a record (docs/report.md, "The station's seal"): an Ed25519 signature
/// over InspectionRecord::signedBytes() by the station key (core/archive/station_key.h, which
/// makes and checks it), with the public key it verifies under. The record prints the key's
/// fingerprint; `verify` checks the signature and names the fingerprint.
struct RecordSeal {
    QByteArray publicKey; ///< 32 bytes
    QByteArray signature; ///< 64 bytes
    QString fingerprint() const; ///< publicKeyFingerprint(publicKey)
};

/// "SHA256:" and the first 16 bytes of the SHA-256 of an Ed25519 public key, hex pairs joined by
/// ':' (what the record prints and verify reports; the station key's fingerprint).
QString publicKeyFingerprint(const QByteArray &publicKey);

/// What the record of an amended test replaces (ISO/IEC 17025 7.8.8): printed on its first page.
struct RecordAmendment {
    QString replacesNumber; ///< the record number of the record it replaces
    QDateTime replacesIssued; ///< when that record was issued (UTC)
    QString reason;
    bool operator==(const RecordAmendment &) const = default;
};

/// The void mark of a test, printed across every page of its reprint (ISO/IEC 17025 7.5).
struct RecordVoid {
    QString recordNumber; ///< the number of the record the void applies to (as issued)
    QDateTime recordIssued; ///< when that record was issued (UTC)
    QDateTime voided; ///< when the test was voided (UTC)
    QString by; ///< who voided it
    QString reason;
    bool operator==(const RecordVoid &) const = default;
};

/// Everything the printed record holds.
struct InspectionRecord {
    InspectionForm form;
    EvaluationSettings settings;
    std::optional<LimitPreset> preset; ///< with the form's brake-system override
    RecordMetadata meta;
    QString language; ///< "zh_CN" or "en": the language it was printed in
    QString softwareVersion; ///< "BrakeLab 0.1.0"
    QDateTime created; ///< UTC, whole seconds
    std::vector<RecordSource> sources;
    std::vector<RecordRun> runs;
    std::vector<CheckResult> environment; ///< environmentChecks(form)
    /// The instruments the runs were measured with (layout 3): those of every source's
    /// LogAnalysis::instruments, once each, in the order receiver, pedal device, base station;
    /// none (std::nullopt) when the session had no register. What verify evaluates again with.
    std::optional<std::vector<Instrument>> instruments;
    QString receiverSerial, pedalSerial; ///< the session's choice (`--receiver-serial`, ...)
    /// The day the certificates were judged on (the first source's RunInstruments::testDate).
    QDate instrumentsDate;
    std::array<RecordStatistic, kRecordFigureCount> summary; ///< over the valid runs
    /// SHA-256 (lowercase hex) of the compact JSON of resultsJson(): the printed figures and
    /// verdicts of every run and the summary. Changes whenever a printed result changes.
    QByteArray resultsSha256;

    /// The printed results as canonical JSON (what resultsSha256 hashes; docs/report.md).
    QJsonObject resultsJson() const;
    /// The station's seal, when a station key signed the record.
    std::optional<RecordSeal> seal;
    /// Set on the record of an amended test: the record it replaces.
    std::optional<RecordAmendment> amendment;
    /// Set on the reprint of a voided test.
    std::optional<RecordVoid> voided;
    /// The number read back from an embedded record (verify prints it as it was); empty: the
    /// number is computed from the content (recordNumber()).
    QString fixedNumber;
    /// A record made before record numbers, read back by verify: painted with the wording and
    /// layout of then (the pedal time and decoder in English, check limits without their
    /// comparison, no record number row on the last page), so that its visible text compares.
    bool legacyLayout = false;
    /// The record's layout (docs/report.md, "Record layouts"): 1 before the receiver row of
    /// Table A.1, 2 with it. A new record has kRecordLayout; verify repaints an embedded record
    /// with the layout it was printed in, so that records issued before still compare.
    int layout = kRecordLayout;

    /// The whole record as embedded in the PDF: form, metadata, settings, sources with hashes,
    /// results, results hash, version, language, creation time, the amendment and void mark
    /// when there are, the record number, and the seal when there is one.
    QJsonObject toJson() const;
    /// What the seal signs: the compact JSON of toJson() without the seal (every key of the
    /// record, the creation time included, so that the seal also dates it).
    QByteArray signedBytes() const;
    /// The record number printed on every page (记录编号; docs/report.md, "The record
    /// number"): the first 16 hex digits of the SHA-256 of the compact JSON of toJson() without
    /// "record_number" and "seal", so that it covers the form, the station, the language, the
    /// issue time, the results, the amendment and the void mark: every issued record has its
    /// own. fixedNumber when set.
    QString recordId() const;
    /// The number computed from the content (what recordId() is without fixedNumber).
    QString contentNumber() const;
};

/// Builds the record of every run of the session. `created` is rounded to whole seconds (UTC).
/// `layout` is the record's (verify builds an embedded record again with the layout it was
/// printed in: the results of a layout below 3 hold no station checks).
InspectionRecord buildInspectionRecord(const Session &session, const RecordMetadata &meta,
    const QString &language, const QDateTime &created, int layout = kRecordLayout);

/// What `verify` reads back from a report: the canonical record's inputs and printed results.
struct EmbeddedRecord {
    int layout = 1; ///< "layout" as embedded; 1 when absent (records before the receiver row)
    InspectionForm form;
    EvaluationSettings settings;
    RecordMetadata meta;
    QString language;
    QString softwareVersion;
    QDateTime created;
    std::vector<RecordSource> sources;
    QJsonObject results;
    QByteArray resultsSha256;
    std::optional<RecordSeal> seal;
    std::optional<RecordAmendment> amendment;
    std::optional<RecordVoid> voided;
    /// Layout 3: the instruments of the record ("instruments"; nullopt: no register) and the
    /// serials chosen, as a register to evaluate the raw logs again with.
    std::optional<InstrumentRegister> instruments;
    QString receiverSerial, pedalSerial;
    /// "record_number" as embedded; empty in a record made before record numbers (its printed
    /// number is the first 16 hex digits of results_sha256).
    QString number;
    /// The number the content gives (recordNumberOf): `number` must be it.
    QString contentNumber;
    /// The number the record prints.
    QString printedNumber() const
    {
        return number.isEmpty() ? QString::fromLatin1(resultsSha256.left(16)) : number;
    }
    /// The compact JSON of the embedded record without its seal: what a seal must verify over.
    QByteArray signedBytes;
};

/// The record number of a canonical record object: the first 16 hex digits of the SHA-256 of
/// its compact JSON without "record_number" and "seal".
QString recordNumberOf(QJsonObject record);

/// Parses InspectionRecord::toJson() output. Error (Format) naming the bad key.
Result<EmbeddedRecord> parseRecordJson(const QByteArray &json);

/// The first difference between two resultsJson() objects as one English line ("run 2
/// braking_distance_m: 13.46 in the report, 13.47 from the raw logs"), or empty when equal.
QString firstResultsDifference(const QJsonObject &reported, const QJsonObject &recomputed);

/// META.json of `brakelab-cli report --meta`: the form keys of the session file
/// (docs/session-file.md: plate, vin, make_model, transmission, vehicle_length_m, ...,
/// nominal_speed_kmh, lane_width_m, preset, brake_system, operator) plus "station" and
/// "reviewer". Unknown keys are an error (a misspelt key would silently print an empty field).
Result<std::pair<InspectionForm, RecordMetadata>> parseRecordMeta(const QByteArray &json);

/// The XMP metadata packet the PDF carries (QPdfWriter::setDocumentXmpMetadata): dc:title, the
/// producer, and the canonical record (toJson, compact, base64) in <brakelab:record>.
QByteArray recordXmp(const InspectionRecord &record, const QString &title);
/// The canonical record JSON found in a PDF's bytes (the XMP stream is written uncompressed), or
/// an empty array when there is none (or more than one, which is itself a sign of tampering).
QByteArray extractRecordJson(QByteArrayView pdf);

/// The results as CSV, one line per run: source, SHA-256, run, pedal time, every Table A.1
/// figure as printed, Δd > 0, valid, overall and each verdict. UTF-8, comma-separated.
QByteArray recordResultsCsv(const InspectionRecord &record);
/// The results as JSON: {"record": toJson(), "analysis": [ {"source", "sha256",
/// analysisToJson…} per log ]} (full precision in "analysis").
QJsonObject recordResultsJson(const InspectionRecord &record, const Session &session);

} // namespace brakelab::core
