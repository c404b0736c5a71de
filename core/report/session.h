// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The data of one inspection session, GUI-free (the desktop application's model, and what the
// record painter and a future `brakelab-cli session` read): the logs with their raw bytes or a
// hash-checked reference, the GB/T 44415 Table A.1 form, the evaluation settings, and the
// results the core computed from them. Saved as the `.brakelab` JSON file (docs/session-file.md).

#include "core/analysis/brake_analysis.h"
#include "core/analysis/limits.h"
#include "core/analysis/station_checks.h" // firstEpochUtc
#include "core/report/annex_data.h"
#include "core/formats/log_reader.h"
#include "core/model/recorded_run.h"
#include "core/result.h"

#include <QByteArray>
#include <QDateTime>
#include <QJsonObject>
#include <QString>

#include <optional>
#include <vector>

namespace brakelab::core {

/// GB/T 44415-2024 Table A.1 (vehicle information and test conditions) plus the relative humidity
/// of 5.1.3 and the limit preset the run is judged against. SI; NaN = not given.
struct InspectionForm {
    QString plate;        ///< 号牌号码
    QString vin;          ///< 车辆识别代号
    QString makeModel;    ///< 厂牌型号
    QString transmission; ///< 变速器类型: "", "manual", "automatic", "other" (6.3.3)
    double vehicleLengthM = kNaN; ///< L of formula (10); Table A.1 prints mm
    double vehicleWidthM = kNaN;  ///< W of formula (10)
    QString testSite;     ///< 试验地点
    QDateTime testTime;   ///< 日期 (local time of the station); invalid = not given
    double ambientTempC = kNaN;   ///< 环境温度, 5.1.1: 0 to 40 °C
    double windSpeedMps = kNaN;   ///< 风速, 5.1.2: <= 3 m/s
    double humidityPct = kNaN;    ///< 5.1.3: <= 95 %
    double nominalSpeedMps = kNaN; ///< 名义制动初速度 v'_0; NaN = the preset's initial speed
    double laneWidthM = kNaN;      ///< 车道规定宽度 W_x; NaN = the preset's lane width
    QString presetId;              ///< GB 7258 row (LimitTable id); empty = no verdicts
    QString brakeSystem;           ///< "hydraulic", "air", "articulated"; empty = the preset's
    QString operatorName;          ///< 检验员
    /// Transverse slope of the test road from the site survey, ratio (5.2.2: <= 2.0 %); one
    /// antenna measures only the longitudinal grade.
    double transverseSlope = kNaN;
    /// Main antenna position from the vehicle centre, m (6.2.3 puts it at the centre).
    double antennaForwardM = 0.0;
    double antennaLeftM = 0.0;
    /// ISO 15037-2 Annex A/B heavy-vehicle report data (optional).
    AnnexData heavyVehicle;
    /// What starts the runs: the pedal event of 5.4.2.4 (default), or a logged channel or the
    /// deceleration crossing a threshold (`--trigger`; every such run is a deviation).
    RunTrigger trigger;
    /// The preparation of GB/T 44415-2024 clause 6 and the site of 5.2.1 / 5.2.3, as answered
    /// (META.json and the session file's "preparation"; core/model/instruments.h).
    PreparationRecord preparation;

    /// Field by field; two NaN ("not given") values compare equal.
    bool operator==(const InspectionForm &other) const;
};

/// How the logs are read and processed; saved with the session so that reopening it repeats the
/// evaluation exactly.
struct EvaluationSettings {
    FilterMode filter = FilterMode::Iso15037;
    std::optional<GeodeticOrigin> base; ///< user ENU origin (base station), as `--base`
    double mfddSpecMps2 = kNaN;         ///< prescribed MFDD for t_r (7.4); NaN = the preset's
    /// Measurement uncertainty and decision rule (docs/uncertainty.md), saved as
    /// settings.uncertainty: the method, the model (absent in the file: 1), the receiver's
    /// certificate values (the budget), whether the budget was given, the rule and the Monte Carlo
    /// trials (0 = adaptive). The seed, the progress callback and the log's noise are not part of
    /// the settings. `budgetGiven`: the budget was given (`--budget FILE`) and replaces the
    /// certificates' maximum errors even where it equals Table 1 (written when true); a budget
    /// that differs from Table 1 counts as given without it (the desktop application's
    /// Preferences, sessions written before the key).
    UncertaintyOptions uncertainty;
};
/// The environmental conditions of GB/T 44415-2024 5.1 and the site's transverse slope (5.2.2) as
/// checks of the form values: ids "ambient_temperature" (0-40 °C, 5.1.1), "wind_speed"
/// (<= 3 m/s, 5.1.2), "humidity" (<= 95 %, 5.1.3) and "transverse_slope" (<= 2.0 %, ratio). A value not given is NotEvaluable. For ambient_temperature, `limit` is the
/// violated bound (0 or 40), or 40 when it passes.
std::vector<CheckResult> environmentChecks(const InspectionForm &form);

/// One log of the session and what the core made of it.
struct SessionSource {
    QString path;          ///< where it was read from (absolute)
    QByteArray sha256Hex;  ///< SHA-256 of the raw bytes, lowercase hex
    qint64 sizeBytes = 0;
    QByteArray rawData;    ///< the raw bytes, kept only when the session embeds them
    formats::LogFormat format = formats::LogFormat::Auto; ///< as requested when reading
    RecordedRun log;
    LogAnalysis analysis;  ///< of the last evaluate()
    QString analysisError; ///< non-empty: analyzeLog failed for this log (no runs)
};

/// A run of the session: which source, which run of its analysis.
struct RunRef {
    int source = -1;
    int run = -1;
    bool operator==(const RunRef &) const = default;
};

/// One session: several logs (e.g. several runs of one vehicle, from several files), one form.
class Session
{
public:
    InspectionForm form;
    EvaluationSettings settings;
    /// The receiver profile the logs are read with (`--receiver-profile`, the station's imported
    /// profiles); not saved with the session: the station's Preferences give it again.
    std::shared_ptr<const formats::ReceiverProfile> receiverProfile;
    /// The station's instrument register (`--instruments`, the archive's, Preferences >
    /// Instruments) and the serials that choose from it; not saved with the session: the record
    /// keeps the instruments it was issued with.
    std::optional<InstrumentRegister> instruments;
    QString receiverSerial, pedalSerial;

    const std::vector<SessionSource> &sources() const { return m_sources; }
    /// Appends a decoded log (its analysis is recomputed by evaluate()).
    void addSource(SessionSource source);
    void removeSource(int index);
    void clear();

    /// The preset of the form with its brake-system override applied (t_r limit of that system),
    /// or nullptr when the form names none. Valid until the next call of evaluate().
    const LimitPreset *preset() const { return m_preset ? &*m_preset : nullptr; }
    /// The test conditions the form and settings give (preset pointer into this session).
    TestConditions conditions() const;
    formats::ReadOptions readOptions(formats::LogFormat format) const;

    /// Re-analyses every source with conditions(). Cheap against decoding: no bytes are read,
    /// but a one-hour 100 Hz log takes about 0.2 s (docs/benchmarks.md).
    void evaluate();
    /// Re-analyses one source only.
    void evaluateSource(int index);
    /// Takes the preset from the form again (evaluate() does it too): after a form edit whose
    /// analysis is made elsewhere, preset() and conditions() follow the form at once.
    void updatePreset();
    /// Stores the analysis of source `index` made elsewhere with conditions() (the desktop
    /// application evaluates on a worker thread), exactly as evaluateSource() stores its own.
    void setAnalysis(int index, Result<LogAnalysis> analysis);
    /// Appends runs evaluated elsewhere, in order, to the analysis of source `index`: the desktop
    /// application adds a long log with its first run and the rest as they are evaluated in the
    /// background (docs/gui.md, "Opening a large log"), each run as analyzeLog gives it.
    void appendRuns(int index, std::vector<BrakeRunResult> runs);
    /// The SHA-256 of source `index`'s bytes, when it was computed after the source was added.
    void setSha256(int index, QByteArray sha256Hex);

    /// Every run of every source, in order.
    std::vector<RunRef> runs() const;
    const BrakeRunResult *run(RunRef ref) const;

    /// The `.brakelab` JSON (docs/session-file.md). Sources up to embedLimitBytes are embedded
    /// (zlib + base64) when their raw bytes are kept; the others are referenced by path (absolute
    /// and relative to sessionDir) and SHA-256. The results are written for readers and for the
    /// reopen check.
    QJsonObject toJson(const QString &sessionDir, qint64 embedLimitBytes) const;

private:
    std::vector<SessionSource> m_sources;
    std::optional<LimitPreset> m_preset;
};

/// A source as a session file describes it: where its bytes are and how to check them.
struct SessionSourceRef {
    QString path;          ///< absolute path as saved
    QString relativePath;  ///< relative to the session file's folder
    QByteArray sha256Hex;
    qint64 sizeBytes = -1;
    QByteArray embeddedData; ///< decoded raw bytes when the file embeds them, else empty
    bool embedded = false;
    formats::LogFormat format = formats::LogFormat::Auto;
    QJsonObject savedResults; ///< analysisToJson at save time (for the reopen check)
};

/// A parsed `.brakelab` file, before its sources are decoded.
struct SessionFileContent {
    InspectionForm form;
    EvaluationSettings settings;
    std::vector<SessionSourceRef> sources;
};

/// Parses the JSON of a session file. Error (Format) naming the first bad key.
Result<SessionFileContent> parseSessionJson(const QByteArray &json);

/// SHA-256 of bytes, lowercase hex.
QByteArray sha256Hex(QByteArrayView bytes);

/// Where a referenced source should be read: the relative path next to the session file when it
/// exists, else the absolute path.
QString resolveSourcePath(const SessionSourceRef &ref, const QString &sessionDir);

/// The results as saved (analysisToJson) and as recomputed agree exactly.
bool sameResults(const QJsonObject &saved, const LogAnalysis &recomputed);

inline constexpr int kSessionFileVersion = 1;

} // namespace brakelab::core
