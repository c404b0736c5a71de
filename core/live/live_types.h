// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/analysis/brake_analysis.h"
#include "core/formats/decoder.h"
#include "core/formats/log_reader.h"
#include "core/model/recorded_run.h"

#include <QMetaType>
#include <QString>

#include <chrono>
#include <vector>

/// Values that cross the worker-thread boundary of the live recorder (docs/live-recording.md).
/// All are plain copyable structs, passed by queued signals.
namespace brakelab::live {

using core::GnssEpoch;

/// Monotonic host clock in ms (steady_clock = CLOCK_MONOTONIC, as QElapsedTimer): only for
/// "time since last epoch" and latency figures, never for data.
inline qint64 monotonicMs()
{
    return std::chrono::duration_cast<std::chrono::milliseconds>(
        std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

/// State of the link to the receiver.
enum class ConnectionState : quint8 {
    Closed, ///< not started, or stopped
    Opening, ///< first open attempt in progress / waiting for the device to appear
    Connected, ///< port open, bytes may flow
    Reconnecting, ///< the port went away (cable, sleep); retrying to open the same device
    Failed, ///< cannot be opened and retrying will not help (permission, bad settings)
};

/// Where the run detector is (docs/live-recording.md, "Automatic runs").
enum class RunPhase : quint8 {
    Idle, ///< no run in progress
    Braking, ///< a pedal event armed a run; waiting for standstill
    Standstill, ///< speed < 0.5 km/h since standstillSinceS; the run ends after the hold
};

/// Bits of LiveStatus::warnings: conditions the live panel shows as warnings.
namespace warning {
    inline constexpr quint32 kLowRate = 1u << 0; ///< update rate < 20 Hz (GB/T 44415 5.4.1.3)
    inline constexpr quint32 kNotRtkFixed = 1u << 1; ///< last epoch not RTK fixed (6.2.6)
    inline constexpr quint32 kNoPedalInput = 1u << 2; ///< no pedal event seen in this session
    inline constexpr quint32 kNoEpochs = 1u << 3; ///< bytes arrive but nothing decodes
    inline constexpr quint32 kStale = 1u << 4; ///< no epoch for more than 1 s
    inline constexpr quint32 kDisconnected = 1u << 5; ///< port closed / reconnecting
    inline constexpr quint32 kNoData = 1u << 6; ///< port open, but no byte for noDataMs
    /// Epochs decode, but their time is not after the last epoch's (a replayed log, another
    /// receiver, a clock reset): they are not used. Instead of kNoEpochs, which would send the
    /// operator to the baud rate.
    inline constexpr quint32 kTimeWentBack = 1u << 7;
} // namespace warning

/// Why the receiver's port cannot be used (docs/live-recording.md, "Ports and their problems").
/// Each has its own message in the GUI (translated) and the CLI.
enum class PortProblem : quint8 {
    None,
    PermissionDenied, ///< this user may not open the device: join its group (dialout)
    Busy, ///< another program holds the port
    NotFound, ///< no such device (not plugged in, another name, wrong serial number)
    Unplugged, ///< it went away while recording; the recorder waits for it to come back
    NoData, ///< the port is open but nothing arrives: no receiver on it, or it sends nothing
    Undecodable, ///< bytes arrive but nothing decodes (baud rate, output messages)
    Other, ///< anything else the system said (systemText)
};

/// A port problem with what its message names.
struct PortDiagnosis {
    PortProblem problem = PortProblem::None;
    QString device; ///< "/dev/ttyUSB0"
    QString serialNumber; ///< the wanted receiver's USB serial number, if the port is chosen by it
    QString group; ///< PermissionDenied: the device's group ("dialout")
    bool groupPendingLogin = false; ///< the user is in that group, but not yet in this login
    qint64 holderPid = -1; ///< Busy: the program holding the port, when it can be seen
    QString holderName; ///< its name ("gpsd")
    qint64 sinceMs = -1; ///< Unplugged/NoData: host ms (QDateTime::currentMSecsSinceEpoch) since
    QString systemText; ///< the system's own words (QSerialPort::errorString)
};

/// What the live panel shows. Snapshot emitted a few times a second and on every change of
/// connection state.
struct LiveStatus {
    ConnectionState connection = ConnectionState::Closed;
    QString portName;
    qint32 baudRate = 0;
    QString detail; ///< English text: last error, "waiting for /dev/ttyUSB0", ...
    /// The error that stopped or spoils the recording (the journal's), with its code for the
    /// GUI's words; MessageCode::None when there is none or the port's problem explains it.
    core::Error fault;
    QString format; ///< decoder's format name ("nmea", "ubx", "novatel", ...), "" = not yet

    qint64 bytesReceived = 0; ///< = journal length
    qint64 epochsDecoded = 0; ///< epochs accepted (time-ordered, de-duplicated)
    qint64 epochsOutOfOrder = 0; ///< epochs dropped live because their time did not advance
    /// The time of the latest epoch dropped so since the last accepted one (NaN: none), and
    /// whether it counts from the GPS epoch (else GPS seconds of day), for kTimeWentBack's text.
    double droppedEpochTimeS = core::kNaN;
    bool droppedEpochAbsolute = false;
    qint64 eventsSeen = 0; ///< pedal events accepted
    qint64 runsCompleted = 0;
    qint64 noticesRaised = 0;
    qint64 reconnects = 0; ///< gaps marked in the journal

    bool hasEpoch = false;
    GnssEpoch last; ///< last epoch: fix, satellites, speed, heading + source, age
    double updateRateHz = core::kNaN; ///< epochs per GNSS second over the last 2 s of GNSS time
    /// monotonicMs() when the last epoch was
    /// decoded: only for "time since last epoch"; every analysis uses GNSS time.
    qint64 lastEpochMonotonicMs = -1;

    RunPhase phase = RunPhase::Idle;
    double armedPedalTimeS = core::kNaN; ///< pedal time of the run in progress
    double standstillSinceS = core::kNaN;

    quint32 warnings = 0; ///< warning::k* bits
    PortDiagnosis port; ///< the problem of the port now (None while all is well)

    /// Host seconds since the last epoch was decoded, NaN if none yet.
    double secondsSinceLastEpoch() const;
};

/// A completed, evaluated run.
struct LiveRun {
    int index = 0; ///< 0-based run number in the session (= BrakeRunResult::index)
    core::BrakeRunResult result; ///< epoch indices count from the start of the session
    /// The run's epochs (from the previous stop, at most preRollS before the pedal, to the end of
    /// the standstill hold) and its pedal event, ENU about the session origin. Epoch i of this
    /// slice is epoch firstSessionEpoch + i of the session.
    core::RecordedRun run;
    qint64 firstSessionEpoch = 0;
    qint64 journalOffsetEnd = 0; ///< journal length when the run ended
    QString csvPath; ///< DIR/run-NNN.csv ("" without an output folder)
    QString jsonPath; ///< DIR/run-NNN.json
    /// Host time from decoding the epoch that ended the run to the evaluated result (ms), and to
    /// the files written and fsynced.
    double evaluationMs = core::kNaN;
    double writtenMs = core::kNaN;
};

/// Flagged events that are not evaluated runs.
struct LiveNotice {
    enum class Kind : quint8 {
        StopWithoutPedal, ///< hard stop (> 20 km/h, > 3 m/s^2) not armed by a pedal event
        LeftRtkFixed, ///< the fix left RTK fixed
        RunNotEvaluable, ///< an armed run whose analysis failed (detail says why)
        Gap, ///< the port was lost and reopened
        /// The link was lost while a run was in progress: the run ends there, not evaluated (its
        /// data would judge the vehicle for the cable: "did not stop", no gap before the cut).
        RunInterrupted,
    };
    Kind kind = Kind::StopWithoutPedal;
    double timeS = core::kNaN; ///< GNSS time (stop time, epoch time)
    double speedKmh = core::kNaN; ///< StopWithoutPedal: highest speed before the stop
    double decelMps2 = core::kNaN; ///< StopWithoutPedal: mean decel from 20 km/h to the stop
    bool pedalInputEverSeen = false;
    qint64 journalOffset = -1;
    int runIndex = -1; ///< RunInterrupted, RunNotEvaluable: 0-based run number in the session
    double pedalTimeS = core::kNaN; ///< RunInterrupted: the pedal event of the run
    bool absoluteTime = false; ///< the times are GPS time of week + week (not seconds of day)
    QString detail; ///< English sentence for logs and the CLI
    int run = 0; ///< RunNotEvaluable: the run's number in the session (1-based)
    /// RunNotEvaluable: why the analysis failed (MessageCode::None and no detail: no run found)
    core::Error error;
};

/// Settings of the live pipeline (decode, status, run detection, evaluation).
struct LiveConfig {
    core::TestConditions conditions; ///< as for analyzeLog; preset pointer must outlive us
    core::formats::LogFormat format = core::formats::LogFormat::Auto;
    core::formats::DecoderOptions decoderOptions;
    /// Standstill (< 0.5 km/h, GB/T 44415 7.2.2) held this long ends the run. The analysis uses
    /// up to 1 s after e0 for the standstill heading; 0.5 s more keeps the zero-phase filter's
    /// edge out of that window, so the live result equals `analyze` on the journal.
    double standstillHoldS = 1.5;
    double preRollS = 60.0; ///< at most this much history before the pedal goes into a run
    double maxRunS = 60.0; ///< a run that does not stop within this is evaluated (not stopped)
    double speedWindowS = 60.0; ///< live speed series kept for display
    /// A decoder keeps every epoch it decoded; after this many (and between runs) it is replaced
    /// by a fresh one that re-reads the bytes of the undelivered epochs (flat memory).
    qint64 decoderRotateEpochs = 20000;
};

} // namespace brakelab::live

Q_DECLARE_METATYPE(brakelab::live::LiveStatus)
Q_DECLARE_METATYPE(brakelab::live::LiveRun)
Q_DECLARE_METATYPE(brakelab::live::LiveNotice)
Q_DECLARE_METATYPE(brakelab::core::GnssEpoch)
