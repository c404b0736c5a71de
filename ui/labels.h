// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Translated names for the core's stable keys (STYLE 4: core returns codes, the ui maps them to
// tr() text). Chinese terms as GB/T 44415-2024 prints them.

#include "core/analysis/brake_analysis.h"
#include "core/analysis/limits.h"
#include "core/analysis/note.h"
#include "core/result.h"
#include "ui/units.h"

#include <QCoreApplication>
#include <QString>

namespace brakelab::ui {

class Labels
{
    Q_DECLARE_TR_FUNCTIONS(brakelab::ui::Labels)

public:
    static QString checkName(const QString &id);   ///< validity / environment check ids
    static QString verdictName(const QString &id); ///< "braking", "distance", ...
    static QString status(core::CheckStatus s);
    /// A check's measured value and its limit with the comparison ("≥ 20.0 Hz"), as the results
    /// view lists them; the banner quotes the same texts.
    static QString checkValue(const core::CheckResult &c, const Units &units, bool absoluteTime);
    static QString checkLimit(const core::CheckResult &c, const Units &units);
    /// The requirement of an instrument or preparation check in words, in the language shown
    /// (core::stationCheckRequirement translated); empty for any other check.
    static QString stationCheckRequirement(const QString &id);
    /// What went wrong, for a check that did not pass: "RTK fixed solution 0.0 % (required
    /// 100.0 %)", "Did not stop (lowest speed 46.70 km/h)", "Wind speed 6.5 m/s (limit ≤ 3.0 m/s)".
    static QString checkFailure(const core::CheckResult &c, const Units &units, bool absoluteTime);
    /// A GB 7258 verdict's limit with its comparison, and what went wrong for a failed one
    /// ("Leaves the lane by 0.140 m").
    static QString verdictLimit(const core::VerdictResult &v, const Units &units);
    /// Decimals of Δd wherever it is shown: the record's (core::recordFigureSpec), so the run
    /// list, the results view and the record agree.
    static int laneDecimals();
    static QString verdictFailure(const core::BrakeRunResult &r, const core::VerdictResult &v,
                                  const Units &units);
    /// A GB 7258 verdict as shown beside its run: "Not judged" for an invalid run (its figures
    /// are no measurement of the vehicle under the test conditions), else status(v.status).
    static QString verdictStatus(const core::BrakeRunResult &r, const core::VerdictResult &v);
    /// The status a verdict is shown with: NotEvaluable for an invalid run, else v.status.
    static core::CheckStatus shownVerdictStatus(const core::BrakeRunResult &r,
                                                const core::VerdictResult &v);
    /// Pass / Fail / Invalid / Not judged for a whole run.
    static QString runStatus(const core::BrakeRunResult &r);
    static QString errorText(core::ErrorCode code);
    /// What an error says in the interface's language with its place in the file ("Line 12: …",
    /// "Byte offset 4096: …"): message() of its code, or the core's English detail where the error
    /// carries no code.
    static QString errorDetail(const core::Error &e);
    /// A decoder's or the evaluation's warning with its line or byte offset, in the language of
    /// the interface (an uncoded warning keeps the core's English).
    static QString warningDetail(const core::Warning &w);
    /// The words of a core message (core/message.h) with its arguments; empty for None.
    static QString message(core::MessageCode code, const QStringList &args);
    static QString transmission(const QString &key); ///< "manual", "automatic", "other"
    static QString brakeSystem(const QString &key);  ///< "hydraulic", "air", "articulated"
    static QString load(const QString &key);         ///< "unladen", "laden", "any"
    /// "Passenger car, unladen (50 km/h)" in the current language.
    static QString preset(const core::LimitPreset &p);
    static QString filterMode(core::FilterMode m);
    /// Measurement uncertainty (docs/uncertainty.md): an input of the budget ("pedal_delay", ...),
    /// the method, the decision rule.
    static QString uncertaintyInput(const QString &key);
    static QString uncertaintyMethod(core::UncertaintyMethod m);
    static QString decisionRule(core::DecisionRule r);
    static QString headingSource(core::HeadingSource s);
    static QString coordinationReference(core::CoordinationReference r);
    /// A note of the evaluation or the reason of a check (core::noteText is its English for the
    /// JSON and text report), physical values in the display units of `units`; GPS times as
    /// gpsTime(). Empty for NoteCode::None.
    static QString note(const core::Note &n, const Units &units, bool absoluteTime);
    /// A deviation from the standard (ISO 15037-2 5.1), in words.
    static QString deviation(const core::Deviation &d, const Units &units, bool absoluteTime);
    /// A GPS time: UTC date and time with GPS week and time of week when the log carries an
    /// absolute time, otherwise the UTC time of day (clockTime()).
    static QString gpsTime(double timeS, bool absoluteTime);
    /// A GPS time as an operator reads a clock: "2026-01-06 07:33:05.0 UTC" when the log carries
    /// a date, "12:34:38.5 UTC" (UTC time of day) for GPS seconds of day; `decimals` digits of
    /// the second.
    static QString clockTime(double timeS, bool absoluteTime, int decimals = 1);
};

} // namespace brakelab::ui
