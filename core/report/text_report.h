// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/analysis/brake_analysis.h"

#include <QString>

namespace brakelab::core {

/// The readable table `brakelab-cli analyze` prints: per run every clause 7 figure with its unit
/// and clause, the checks, the verdicts and the notes. Units as GB/T 44415 prints them.
QString analysisToText(const RecordedRun &log, const LogAnalysis &analysis,
                       const TestConditions &conditions);

/// The receiver as the record and the text report name it: "vendor model, serial number S,
/// firmware F" ("vendor model，序列号 S，固件 F" in Chinese); only what the log gives, empty
/// when it gives nothing of these.
QString receiverSummary(const ReceiverIdentity &receiver, bool zh);
/// The constellations and frequencies used, "GPS, BDS; L1, B1I"; empty when the log names none.
QString receiverSignalsSummary(const ReceiverIdentity &receiver);

/// An absolute GPS time (s since the GPS epoch) as printed: UTC "2026-01-06 07:33:05.016", GPS
/// week and seconds of the week.
struct GpsTimeParts {
    QString utc;
    qint64 week = 0;
    double towS = 0;
};
GpsTimeParts gpsTimeParts(double timeS);

/// "2026-01-06 07:33:05.016 UTC (GPS week 2400, 200003.016 s)" for an absolute GPS time, or
/// "… s of the GPS day" when the log carried no date.
QString formatGpsTime(double timeS, bool absolute);

/// The UTC time of day of a GPS time, "11:28:30.970 UTC" (absolute: s since the GPS epoch;
/// otherwise GPS seconds of the day, less the leap seconds in force since 2017); "—" for NaN.
/// How a pedal time is shown where a check's value stands (pedal_event).
QString formatUtcTimeOfDay(double timeS, bool absolute);

} // namespace brakelab::core
