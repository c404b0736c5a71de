// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The checks of a test's instruments and preparation (ISO/IEC 17025 6.4; GB/T 44415-2024
// 5.4.1.1, 5.4.1.5 Table 1, 5.4.2.1-5.4.2.3, clause 6, 5.2.1, 5.2.3), judged once per log from
// the station's register, the recording's receiver identity and the form's answers. They are
// independent of the run's figures; analyzeLog adds them to every run's checks.

#include "core/analysis/run_result.h"

namespace brakelab::core {

/// The instruments of a log: `setup`'s register resolved for the receiver the log names, judged
/// on `setup.testDate` or, when that is not given, on `logDate`.
RunInstruments runInstruments(const StationSetup &setup, const ReceiverIdentity &recorded,
                              const QDate &logDate);

/// The checks "instrument_calibration", "instrument_accuracy", "gnss_signals", "pedal_device"
/// and "preparation", in that order. Without a register the instrument checks are NotRecorded;
/// an unanswered preparation item makes "preparation" NotRecorded, one answered "no" Fail.
std::vector<CheckResult> stationChecks(const RunInstruments &instruments,
                                       const ReceiverIdentity &recorded,
                                       const PreparationRecord &preparation);

/// The five checks one by one (the entries of the table of core/analysis/run_checks.h).
CheckResult instrumentCalibrationCheck(const RunInstruments &instruments);
CheckResult instrumentAccuracyCheck(const RunInstruments &instruments);
CheckResult gnssSignalsCheck(const RunInstruments &instruments, const ReceiverIdentity &recorded);
CheckResult pedalDeviceCheck(const RunInstruments &instruments);
CheckResult preparationCheck(const PreparationRecord &preparation);

/// The ids of stationChecks(), in their order.
inline const QStringList &stationCheckIds()
{
    static const QStringList ids = {QStringLiteral("instrument_calibration"),
                                    QStringLiteral("instrument_accuracy"),
                                    QStringLiteral("gnss_signals"), QStringLiteral("pedal_device"),
                                    QStringLiteral("preparation")};
    return ids;
}
/// GPS time of a log's first epoch as a UTC date-time (absolute-time logs only): the form's
/// default test date and the day certificates are judged on without one; invalid for a log of
/// GPS seconds of day (no date) or without epochs.
QDateTime firstEpochUtc(const RecordedRun &log);

/// The certificate's maximum errors replace the budget's (GB/T 44415-2024 5.4.1.5; ISO/IEC 17025
/// 6.4, docs/uncertainty.md): the receiver's stated speed, position, heading and time MPEs and
/// the pedal device's delay (the upper end of the switch delay, 5.4.2.3). Those the certificate
/// does not state keep the budget's. Returns whether any was replaced.
bool budgetFromCertificate(const RunInstruments &instruments, UncertaintyBudget &budget);

} // namespace brakelab::core
