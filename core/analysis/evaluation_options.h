// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The text keys of the evaluation options, one parser and one writer each, as the command line
// (`--filter`, `--uncertainty`, `--decision`, `--antenna-position`), the desktop application's
// Preferences and the session file (docs/session-file.md) spell them. Every reader of an option
// goes through these, so that a key means the same thing wherever it is written (docs/cli.md,
// "How to add an evaluation option"). The trigger's text is core/analysis/run_trigger.h
// (parseTrigger, triggerText).

#include "core/analysis/run_result.h"

#include <QString>
#include <QStringView>

#include <optional>

namespace brakelab::core {

/// "iso15037" (the zero-phase low-pass of ISO 15037-2 4.3.5), "none".
QString filterModeKey(FilterMode m);
/// The mode of filterModeKey()'s key; nullopt for any other text (also the empty one).
std::optional<FilterMode> parseFilterMode(QStringView key);

/// "gum", "mc", "none" (docs/uncertainty.md).
QString uncertaintyMethodKey(UncertaintyMethod m);
/// The method of uncertaintyMethodKey()'s key; nullopt for any other text.
std::optional<UncertaintyMethod> parseUncertaintyMethod(QStringView key);

/// "simple", "guarded" (ILAC-G8:09/2019 4.2).
QString decisionRuleKey(DecisionRule r);
/// The rule of decisionRuleKey()'s key; nullopt for any other text.
std::optional<DecisionRule> parseDecisionRule(QStringView key);

/// The main antenna's position from the vehicle centre, m: forward and to the left
/// (GB/T 44415-2024 6.2.3 puts it at the centre: 0, 0).
struct AntennaPosition {
    double forwardM = 0.0;
    double leftM = 0.0;
};
/// The largest lever arm taken: a position farther from the centre is a typing error, not a
/// vehicle (the inspection form's fields have the same range).
inline constexpr double kMaxAntennaForwardM = 50.0;
inline constexpr double kMaxAntennaLeftM = 10.0;
/// "X,Y" in metres (spaces around either number allowed), |X| <= 50 m, |Y| <= 10 m; nullopt
/// when it is not two finite numbers within those bounds.
std::optional<AntennaPosition> parseAntennaPosition(QStringView text);

/// Monte Carlo trials (JJF 1059.2 / GUM-S1) an operator may ask for: 0 is the adaptive procedure
/// (GUM-S1 7.9), else a fixed number from 100 (fewer give no 95 % coverage interval: its ends
/// are the 2.5 % and 97.5 % order statistics) to 100 000 000 (some minutes a run). The command
/// line, the Preferences, the stored preferences and the session file all take these bounds.
inline constexpr qint64 kMinMonteCarloTrials = 100;
inline constexpr qint64 kMaxMonteCarloTrials = 100'000'000;
/// 0, or a number within [kMinMonteCarloTrials, kMaxMonteCarloTrials].
constexpr bool validMonteCarloTrials(qint64 n)
{
    return n == 0 || (n >= kMinMonteCarloTrials && n <= kMaxMonteCarloTrials);
}

} // namespace brakelab::core
