// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// What the evaluation says about a run in words (a note, or why a check failed or was not
// evaluable), as a stable code with its numbers. The core renders the English text (JSON, text
// report, CSV); the ui translates the code and formats the numbers in the display units
// (STYLE 4: core returns codes, the ui maps them to tr() text).

#include "core/model/gnss_epoch.h"

#include <QString>
#include <QStringList>

#include <array>

namespace brakelab::core {

/// The kinds of note and check explanation. Values are SI (s, m/s, m/s^2, Hz, deg/s, ratio) and
/// listed per code; unused values are NaN. The numbering is not stored anywhere (JSON and
/// session files carry the English text); append new codes and update kNoteCodeCount.
enum class NoteCode {
    None,
    // The pedal event cannot start a run (check "pedal_event", and a note).
    PedalAfterLastEpoch,   ///< [0] t_a0 GPS s, [1] time of the last epoch GPS s
    PedalBeforeFirstEpoch, ///< [0] t_a0 GPS s, [1] time of the first usable epoch GPS s
    PedalInGap,            ///< [0] t_a0 GPS s
    // Notes: why a figure is missing, which fallback was taken.
    NoStop,                       ///< [0] stop speed threshold m/s (7.2.2)
    MfddNotEvaluable,             ///< speed never below 0.1 v_a0 (7.3)
    PrescribedMfddNotReached,     ///< [0] prescribed MFDD m/s^2 (7.4)
    CoordinationTimeNotEvaluable, ///< (7.4)
    NoNominalSpeed,               ///< corrected distance not evaluable (7.5)
    HeadingFromCourseOverGround,  ///< [0] lowest speed m/s at which COG is taken (7.6)
    NoHeading,                    ///< yaw angle not evaluable (7.6)
    NoBaseline,                   ///< fewer than two epochs before the pedal (7.7.1)
    LaneInputsMissing,            ///< W_x, L or W not given (7.7.2)
    // Why a validity check failed or could not be evaluated.
    DataRateBelowMinimum,   ///< [0] rate Hz, [1] minimum Hz (5.4.1.3)
    NotRtkFixed,            ///< [0] epochs not RTK fixed, [1] epochs of the run (6.2.6)
    RecordingGap,           ///< [0] largest interval s (6.3.5)
    PrePedalTooShort,       ///< [0] s recorded before the pedal, [1] s required (6.3.4)
    AccelerationBeforePedal, ///< [0] limit m/s^2 (6.3.2)
    YawRateBeforePedal,     ///< [0] limit deg/s (6.3.2)
    NoHeadingBeforePedal,   ///< yaw rate not evaluable (6.3.2)
    SpeedNotSteady,         ///< [0] limit ratio (ISO 15037-2 6.2.2)
    NoDataBeforePedal,      ///< the steadiness checks are not evaluable (6.3.2)
    NotStopped,             ///< check "stopped" (7.2.2)
    ValueNotGiven,          ///< an environment value of the form is empty (5.1)
    DistanceOrMfddSuffices, ///< verdict "braking": GB 7258 7.10.2 asks one of the two
    // Test conditions of GB/T 44415 5.2.2 and ISO 15037-2 6.2.2.
    RoadSlopeTooSteep,      ///< [0] limit ratio, [1] track length m when shorter than 50 m
    RoadSlopeShortTrack,    ///< [0] track length m judged, [1] window length m (50)
    RoadSlopeNotEvaluable,  ///< the vehicle hardly moved: no track to judge
    YawRateNotSteady,       ///< [0] limit deg/s (standard deviation, ISO 15037-2 6.2.2)
    SpeedHalvesDiffer,      ///< [0] limit ratio (ISO 15037-2 6.2.2)
    SteadyWindowShort,      ///< a steadiness check passed on [0] s before the pedal, not [1] s (6.3.4)
    // Deviations from the standard (ISO 15037-2 5.1), beside failed checks.
    DeviationFilterNone,        ///< evaluated without the ISO 15037-2 filter
    DeviationHeadingCog,        ///< heading from course over ground, not a dual antenna
    DeviationAntennaOffCentre,  ///< [0] forward m, [1] left m of the vehicle centre (6.2.3)
    DeviationLeverArmNoHeading, ///< lever arm given, but a stretch had no heading
    DeviationLimitUncertain,    ///< the GB 7258 row is not confirmed
    DeviationNominalSpeedFar,   ///< [0] v_a0 m/s, [1] v'_0 m/s: |v_a0 - v'_0| > 5 % v'_0 (6.3.4)
    DeviationEnvironmentNotRecorded, ///< no environment data at all (5.1, 5.2.2)
    CheckFailed, ///< a check without a reason of its own failed: [0] measured, [1] limit
    // The nominal speed v'_0 and the run's v_a0 (7.5, 6.3.4; docs/clause7-readings.md R14).
    NominalSpeedOutOfRange, ///< [0] v_a0 m/s, [1] v'_0 m/s: S_norm not evaluable
    /// No prescribed MFDD (no preset, no --mfdd-spec): t_r refers to 75 % of the measured MFDD
    /// [0] m/s^2 (7.4), not to the limit an inspection prescribes.
    NoPrescribedMfdd,
    /// verdict "distance" not judged: [0] v'_0 m/s of S_norm, [1] the preset's initial speed m/s,
    /// at which GB 7258's distance limit holds; also the deviation "nominal_speed_not_preset"
    DistanceLimitAtOtherSpeed,
    /// Check "pedal_event" (status deviation) and deviation "trigger": the run was started by a
    /// logged channel rising above [0] (in the channel's unit), not by the pedal switch (5.4.2.4)
    TriggerChannel,
    /// The same for the filtered deceleration rising above [0] m/s^2
    TriggerDeceleration,
    // The instruments and the preparation of the test (core/analysis/station_checks.h); the
    // serials, quantities and item ids are in Note::names.
    InstrumentsNotRecorded,    ///< no instrument register (ISO/IEC 17025 6.4)
    ReceiverNotResolved,       ///< [0] receivers in service: the log and --receiver-serial name none
    TestDateNotKnown,          ///< no test date: the certificates cannot be judged
    InstrumentNotInRegister,   ///< names: serials of the log or the options the register lacks
    CertificateExpired,        ///< [0] days past validity (of the first), names: serials
    NoCertificate,             ///< names: serials without certificate number or validity
    CertificateExpiresSoon,    ///< [0] days of validity left, names: serial (a notice, a pass)
    MpeNotStated,              ///< the receiver's certificate states no maximum error (Table 1)
    MpeAboveTable1,            ///< [0] largest ratio certified/allowed, names: quantities above
    SignalsNotRecorded,        ///< neither the recording nor the register names the signals
    NoBeidou,                  ///< names: the constellations used (5.4.1.1)
    SingleFrequency,           ///< [0] bands of the best-tracked constellation, names: bands
    PedalDeviceNotRecorded,    ///< no pedal device in the register, or none of its values given
    PedalDeviceOutOfLimit,     ///< [0] largest ratio value/limit, names: quantities above
    PreparationAnsweredNo,     ///< names: item ids answered "no"
    PreparationUnanswered,     ///< names: item ids not answered
};

/// Number of NoteCode values (None included), for code that walks all of them.
inline constexpr int kNoteCodeCount = int(NoteCode::PreparationUnanswered) + 1;

/// One note or check explanation: code and values (see NoteCode for their meaning).
struct Note {
    NoteCode code = NoteCode::None;
    std::array<double, 2> values{kNaN, kNaN};
    /// What the note names beside its numbers (a serial, a certificate, preparation item ids),
    /// listed per code; not translated.
    QStringList names = {};

    bool isEmpty() const { return code == NoteCode::None; }
};

/// The English text of a note, as the JSON "notes"/"detail" and the text report print it; empty
/// for NoteCode::None.
QString noteText(const Note &note);

} // namespace brakelab::core
