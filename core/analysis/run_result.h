// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The shared types of the evaluation: what goes in (TestConditions, StationSetup) and what comes
// out (checks, verdicts, deviations, BrakeRunResult, LogAnalysis). The composer that makes them
// is core/analysis/brake_analysis.h; the validity checks are one table, core/analysis/run_checks.h.

#include "core/analysis/limits.h"
#include "core/analysis/note.h"
#include "core/analysis/run_trigger.h"
#include "core/analysis/uncertainty.h"
#include "core/model/instruments.h"
#include "core/model/recorded_run.h"
#include "core/result.h"

#include <QString>

#include <optional>
#include <vector>

namespace brakelab::core {

/// How evaluation channels are prepared before the clause 7 formulas.
enum class FilterMode {
    Iso15037, ///< zero-phase low-pass of ISO 15037-2 4.3.5 on position, speed and heading
    None,     ///< the recorded values exactly as the receiver printed them
};

/// The status of a check or a verdict. The conditional ones are verdicts under the guarded
/// decision rule whose coverage interval contains the limit (ILAC-G8:09/2019 4.2.2). Deviation:
/// the requirement was replaced by something else the operator chose (check "pedal_event" of a
/// run started by a trigger, run_trigger.h); never a pass. NotRecorded: what the check needs was
/// not recorded (no instrument register, a preparation item not answered): listed as the
/// deviation "not_recorded", never a pass, but the run stays valid (nothing fails that could
/// not be known).
enum class CheckStatus { Pass, Fail, NotEvaluable, ConditionalPass, ConditionalFail, Deviation,
                         NotRecorded };

/// One validity check of a run (test conditions of GB/T 44415 clauses 5 and 6, ISO 15037-2 6.2).
struct CheckResult {
    QString id;       ///< stable key: "data_rate", "rtk_fixed", ...
    QString clause;   ///< where the requirement comes from, e.g. "GB/T 44415-2024 5.4.1.3"
    CheckStatus status = CheckStatus::NotEvaluable;
    double measured = kNaN;
    double limit = kNaN;
    QString unit;     ///< unit of measured/limit as stored (SI): "Hz", "m/s^2", "deg/s", ...
    QString detail;   ///< English explanation when failed or not evaluable: noteText(reason)
    Note reason;      ///< the same explanation as a code, for translation
};

/// The instruments and the preparation of a test (ISO/IEC 17025 6.4, 7.5; GB/T 44415-2024 5.4,
/// clause 6, 5.2.1, 5.2.3): what the checks instrument_calibration, instrument_accuracy,
/// gnss_signals, pedal_device and preparation judge (core/analysis/station_checks.h).
struct StationSetup {
    /// The station's register (`--instruments`, the archive's); none: the instruments are not
    /// recorded.
    std::optional<InstrumentRegister> instruments;
    QString receiverSerial; ///< `--receiver-serial`: when the log names no serial of the register
    QString pedalSerial;    ///< `--pedal-serial`: when the register has more than one pedal device
    /// The day the certificates are judged on: the form's test date; invalid: the log's first
    /// epoch's UTC date (absolute-time logs), else not known.
    QDate testDate;
    PreparationRecord preparation; ///< the answers of the form or META.json "preparation"
};

/// Test conditions of GB/T 44415 Table A.1 that enter the evaluation, SI. NaN means "not given":
/// the preset's value is used where one applies, otherwise the dependent figure is reported as not
/// evaluable.
struct TestConditions {
    double nominalSpeedMps = kNaN; ///< v'_0 of formula (8) (3.5); default: preset initial speed
    double laneWidthM = kNaN;      ///< W_x of formula (10); default: preset lane width
    double vehicleLengthM = kNaN;  ///< L of formula (10)
    double vehicleWidthM = kNaN;   ///< W of formula (10)
    double mfddSpecMps2 = kNaN;    ///< prescribed MFDD for t_r (7.4); default: preset MFDD limit
    FilterMode filter = FilterMode::Iso15037;
    const LimitPreset *preset = nullptr; ///< GB 7258 limits to judge against, or none
    /// Main antenna position from the vehicle centre (GB/T 44415 6.2.3 puts it at the centre),
    /// m: forward and to the left. Non-zero: the positions of the evaluation are the centre's.
    double antennaForwardM = 0.0;
    double antennaLeftM = 0.0;
    /// The environment and site checks of the inspection form (GB/T 44415 5.1, 5.2.2 transverse
    /// slope; Session::conditions() fills them from the form). Absent: the evaluation has no
    /// environment data and lists that as a deviation (ISO 15037-2 5.1).
    std::optional<std::vector<CheckResult>> environment;
    /// Measurement uncertainty and decision rule (docs/uncertainty.md); none by default here,
    /// `brakelab-cli` and the desktop application evaluate GUM.
    UncertaintyOptions uncertainty = UncertaintyOptions::none();
    /// What starts the runs: the pedal event of 5.4.2.4 by default; a channel or the deceleration
    /// crossing a threshold (`--trigger`, the form) makes every run a deviation.
    RunTrigger trigger;
    /// The instruments and preparation of the test (checks of station_checks.h).
    StationSetup station;
};

/// One GB 7258 verdict.
struct VerdictResult {
    QString id; ///< "braking" (distance or MFDD), "distance", "mfdd", "lane", "coordination_time"
    CheckStatus status = CheckStatus::NotEvaluable;
    double measured = kNaN;
    double limit = kNaN;
    QString unit;
    QString detail; ///< the clause, and noteText(reason) where there is one
    Note reason;
    DecisionRule rule = DecisionRule::Simple; ///< how the status was decided (ILAC-G8)
    double conformanceProbability = kNaN;     ///< probability that the vehicle conforms
};

/// Where the t_r threshold (75 % of an MFDD) came from (7.4).
enum class CoordinationReference { Prescribed, Measured, None };

/// A deviation from the standard (ISO 15037-2 5.1: "any deviation from this standard shall be
/// listed in the test report"): a stable code, the explanation as a note for translation, and its
/// English text.
struct Deviation {
    QString code;    ///< "check_failed", "check_not_evaluable", "filter_none", ... (docs/cli.md)
    QString checkId; ///< the check concerned, for the check and environment codes
    Note note;       ///< the explanation, for translation (CheckFailed: [0] measured, [1] limit)
    QString unit;    ///< unit of the CheckFailed values, as CheckResult::unit
    QString detail;  ///< English: noteText(note), prefixed by the check id where there is one
};

/// The evaluation channels of one run, for plots and reports: the epochs from 1.5 s (or more)
/// before the pedal to a little after the stop, as the formulas saw them.
struct RunSeries {
    std::vector<double> timeS;     ///< GPS time
    std::vector<double> speedMps;  ///< processed (filtered or raw) speed
    std::vector<double> rawSpeedMps;
    std::vector<double> decelMps2; ///< -dv/dt of the filtered speed (positive when braking)
    std::vector<double> eastM, northM; ///< processed horizontal position
};

/// Everything GB/T 44415 clause 7 asks of one braking run, SI. A figure that cannot be computed is
/// NaN and its reason is in `notes` (`noteCodes`); checks and verdicts say the rest.
struct BrakeRunResult {
    int index = 0;               ///< 0-based run number in the log
    double pedalTimeS = kNaN;    ///< t_a0
    RunTrigger trigger;          ///< what gave t_a0 (the pedal event unless a trigger was chosen)
    FilterMode filter = FilterMode::Iso15037;
    // Epoch indices into RecordedRun::epochs (-1 when absent).
    int epochA = -1;  ///< a: first epoch with t >= t_a0 (7.1)
    int epochB = -1;  ///< b: last epoch before v first falls below 0.8 v_a0 (7.3)
    int epochE = -1;  ///< e: last epoch before v first falls below 0.1 v_a0 (7.3)
    int epochE0 = -1; ///< e0: first epoch at or after a with v < 0.5 km/h (7.2.2)
    int firstEpoch = -1, lastEpoch = -1; ///< span of epochs belonging to this run

    double vA0Mps = kNaN;                              ///< formula (1)
    double eastA0M = kNaN, northA0M = kNaN, upA0M = kNaN; ///< formulas (2)-(4)
    double brakingDistanceM = kNaN;                    ///< S, formula (5)
    double vBMps = kNaN, vEMps = kNaN, sBM = kNaN, sEM = kNaN;
    double mfddMps2 = kNaN;                            ///< formula (6)
    double coordinationTimeS = kNaN;                   ///< t_r, 7.4
    double coordinationThresholdMps2 = kNaN;           ///< 75 % of the reference MFDD
    CoordinationReference coordinationReference = CoordinationReference::None;
    double nominalSpeedMps = kNaN;                     ///< v'_0 used
    double correctedDistanceM = kNaN;                  ///< S_norm, formulas (7), (8)
    double headingA0Deg = kNaN, headingStopDeg = kNaN;
    double yawDeg = kNaN;                              ///< delta psi, formula (9)
    HeadingSource headingSource = HeadingSource::None;
    double baselineEastM = kNaN, baselineNorthM = kNaN;  ///< a point of the baseline (7.7.1)
    double baselineDirEast = kNaN, baselineDirNorth = kNaN; ///< unit direction of travel
    double stopEastM = kNaN, stopNorthM = kNaN;        ///< position at e0
    double stopOffsetSignedM = kNaN; ///< stop position from the baseline, + left of travel
    double stopOffsetM = kNaN;       ///< d of formula (10), |stopOffsetSignedM|
    double lateralDeviationM = kNaN; ///< Table A.1: largest |distance| of the path from the baseline
    double laneWidthM = kNaN, vehicleLengthM = kNaN, vehicleWidthM = kNaN; ///< as used
    double laneDepartureM = kNaN;    ///< delta d, formula (10); > 0 leaves the virtual lane
    double distanceCorrectionM = kNaN; ///< delta S of formula (8): S_norm - S
    double roadSlope = kNaN;         ///< steepest |grade| over 50 m of the track (5.2.2), ratio
    double roadSlopeSigned = kNaN;   ///< that window's grade, + uphill along the travel
    double roadSlopeTrackM = kNaN;   ///< horizontal length of the track judged
    double antennaForwardM = 0.0, antennaLeftM = 0.0; ///< lever arm used (6.2.3)

    std::vector<CheckResult> checks;
    /// The test conditions of the form (TestConditions::environment) this run was made under:
    /// one out of range makes the run invalid (GB/T 44415-2024 5.1, 5.2.2; docs R13), one not
    /// given is only a deviation. Empty when the evaluation had no environment data.
    std::vector<CheckResult> environment;
    std::vector<VerdictResult> verdicts;
    QStringList notes;             ///< why figures are missing, which fallbacks were taken (English)
    std::vector<Note> noteCodes;   ///< the same notes as codes, in the same order: notes[i] is
                                   ///< noteText(noteCodes[i])
    std::vector<Deviation> deviations; ///< deviations from the standard (ISO 15037-2 5.1)
    RunUncertainty uncertainty;        ///< of every figure (method None: not evaluated)
    bool valid = false;            ///< all checks pass and no environment check fails
    CheckStatus overall = CheckStatus::NotEvaluable; ///< valid and every verdict passes
    RunSeries series;
};

/// A run the receiver link was cut in before its stop (RecordedRun::linkCuts): its last epoch is
/// where the cable went, not where the vehicle stopped, so it is not evaluated — as the live
/// recorder ends it (LiveNotice::RunInterrupted).
struct InterruptedRun {
    int index = 0;            ///< 0-based run number in the log (the runs after it keep theirs)
    double pedalTimeS = kNaN; ///< t_a0
    double timeS = kNaN;      ///< GNSS time of the last epoch before the cut
    qint64 journalOffset = -1; ///< the cut in the journal
    QString detail;           ///< English sentence, as the live recorder's notice
};

/// The log-level outcome: one result per accepted pedal event (or crossing of the trigger).
struct LogAnalysis {
    std::vector<BrakeRunResult> runs;     ///< the evaluated runs (index: their number)
    std::vector<InterruptedRun> interrupted; ///< runs cut by a lost receiver link, not evaluated
    std::vector<Warning> warnings; ///< ignored pedal events, skipped epochs, ...
    double nominalRateHz = kNaN;
    /// The instruments the log was measured with (TestConditions::station resolved for this
    /// log's receiver); registerGiven false: no register.
    RunInstruments instruments;
    /// The uncertainty budget's maximum errors came from the receiver's (and pedal device's)
    /// certificate, not from the defaults of Table 1 (docs/uncertainty.md).
    bool budgetFromCertificate = false;
};

} // namespace brakelab::core
