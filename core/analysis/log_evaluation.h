// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// analyzeLog in steps (GB/T 44415-2024 clause 7; the uncertainty of docs/uncertainty.md): for a
// caller that shows the runs of a long log one by one as they are evaluated (the desktop
// application, docs/gui.md "Opening a large log"). analyzeLog itself is prepare() followed by
// finishRun() of every run, so the results are the same to the last bit.

#include "core/analysis/run_result.h"
#include "core/model/recorded_run.h"
#include "core/result.h"

#include <cstddef>
#include <functional>
#include <memory>

namespace brakelab::core {

/// A log being evaluated. prepare() does everything analyzeLog does before the uncertainty: the
/// channels, the runs' segmentation and clause 7 figures, their checks and verdicts, the log's
/// warnings and instruments, and the receiver noise of the whole log (docs/uncertainty.md U3),
/// which every run's uncertainty uses. finishRun(i) then adds run i's uncertainty and applies
/// the decision rule to its verdicts (ILAC-G8); after that analysis().runs[i] is analyzeLog's.
///
/// Self-contained: it keeps copies of what it needs (the conditions, their preset, the selected
/// and processed channels), so the RecordedRun may go (be moved into a session) once prepare()
/// returned. Movable, not copyable.
class LogEvaluation
{
public:
    /// analyzeLog's errors (nothing to evaluate at all) come from here.
    static Result<LogEvaluation> prepare(const RecordedRun &log, const TestConditions &conditions);

    LogEvaluation(LogEvaluation &&) noexcept;
    LogEvaluation &operator=(LogEvaluation &&) noexcept;
    ~LogEvaluation();

    std::size_t runCount() const;
    /// The analysis: every run's clause 7 figures after prepare(); the uncertainty and the decision
    /// rule of the runs finished. The caller may move runs out of it once they are finished.
    LogAnalysis &analysis();
    const LogAnalysis &analysis() const;
    /// The conditions the log is evaluated with (their preset is this object's copy).
    const TestConditions &conditions() const;

    /// The uncertainty of run i and the decision rule of its verdicts. Thread-safe for distinct
    /// i (GUM runs are independent; Monte Carlo uses all cores within the run). `progress`
    /// replaces the conditions' UncertaintyOptions::progress for this run (Monte Carlo: [0, 1] of
    /// this run; false cancels). Returns false when the run's Monte Carlo evaluation was
    /// cancelled: the run is then unfinished.
    bool finishRun(std::size_t i, const std::function<bool(double)> &progress = {});

private:
    struct State;
    explicit LogEvaluation(std::unique_ptr<State> state);
    std::unique_ptr<State> m_state;
};

} // namespace brakelab::core
