// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The validity checks of a braking run as one table: the test conditions of GB/T 44415-2024
// clauses 5 and 6 and ISO 15037-2 6.2 measured on the run, and the instruments and preparation
// of the test (ISO/IEC 17025 6.4; core/analysis/station_checks.h). A new check is one entry
// here; the ui names it in Labels::checkName and docs/cli.md lists it.

#include "core/analysis/clause7.h"
#include "core/analysis/run_result.h"

#include <vector>

namespace brakelab::core {

/// What a check reads: the processed channels, the run's span and figures, the pedal time and
/// the test's conditions, and the log's instruments and receiver.
struct CheckInputs {
    const Channels &c;
    clause7::RunSpan span;
    const clause7::RunFigures &f;
    double tA0 = kNaN;
    double nominalDt = kNaN;    ///< the log's nominal epoch interval, s
    std::size_t runEnd = 0;     ///< the last epoch of the run (e0, or the span's last)
    const clause7::SlopeStep &slope; ///< the steepest grade of the track (5.2.2), computed once
    const TestConditions &cond;
    const RunInstruments &instruments; ///< LogAnalysis::instruments
    const ReceiverIdentity &receiver;  ///< what the log says of its receiver
};

/// One check: its stable id (the JSON's), the clause it implements, the unit of its measured
/// value and limit as stored (SI), the limit where it is a constant (NaN where the run gives
/// it), its English name, and the function that judges it.
struct CheckSpec {
    const char *id;
    const char *clause;
    const char *unit;
    double limit;
    const char *label;
    /// Judged only when the pedal event lies inside the data (window.inside): the others (the
    /// pedal event itself, the instruments, the preparation) are judged for every run.
    bool needsPedalWindow;
    CheckResult (*judge)(const CheckSpec &spec, const CheckInputs &in);
};

/// Every check, in the order the results list them.
const std::vector<CheckSpec> &runCheckTable();
const CheckSpec *runCheckSpec(const QString &id);

/// The checks of one run, in table order: all of them when the pedal event lies inside the
/// data, else those that do not need the window.
std::vector<CheckResult> judgeRunChecks(const CheckInputs &in);

/// How a check's measured value meets its limit, as the reports print the limit: most limits are
/// maxima ("≤ 0.30 m/s²"); the data rate, the time before the pedal, the frequency bands and the
/// days of validity left are minima ("≥"); the speed at the stop lies below its limit ("<",
/// 7.2.2); the RTK share is all epochs (no sign: 100 % cannot be exceeded). The temperature's
/// limit is the end of its range it is judged against (5.1.1): its lower end is a minimum.
enum class LimitComparison { AtMost, AtLeast, Below, Exactly };
LimitComparison limitComparison(const CheckResult &check);
/// The sign of limitComparison(): "≤ ", "≥ ", "< " or nothing.
QString limitComparisonSign(const CheckResult &check);

/// The requirement of a check of the instruments and the preparation in words (English), as the
/// limit column prints it: their stored limits are codes (days left ≥ 0, the largest ratio of a
/// certificate's maximum error to Table 1's ≤ 1, items answered "no" = 0) that mean nothing to a
/// reader on their own. Empty for every other check (its limit is a number).
QString stationCheckRequirement(const QString &id);

} // namespace brakelab::core
