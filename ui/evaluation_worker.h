// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/analysis/brake_analysis.h"

#include <QObject>

#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

namespace brakelab::ui {

/// One re-evaluation of the session: the conditions of the form at the time of the request and
/// the logs to evaluate with them.
struct EvaluationJob {
    quint64 serial = 0;              ///< the window's count of evaluation inputs at the request
    quint64 logsGeneration = 0;      ///< EvaluationWorker::logsGeneration() at the request
    core::TestConditions conditions; ///< preset pointer is replaced by `preset`
    std::optional<core::LimitPreset> preset; ///< copied: the worker must not share the GUI's
    std::vector<const core::RecordedRun *> logs; ///< the session's own (see EvaluationWorker)
};

/// What a job produced.
struct EvaluationOutcome {
    quint64 serial = 0;
    bool skipped = false; ///< the logs changed before the job started: nothing was computed
    std::vector<core::Result<core::LogAnalysis>> analyses; ///< one per log, in order
    /// The Monte Carlo evaluation was cancelled: the analyses carry the GUM's uncertainty.
    bool monteCarloCancelled = false;
};

/// Re-evaluates the session's logs off the GUI thread after a form edit (STYLE 6): a QObject
/// moved to a QThread, like LoadWorker; every figure is core::analyzeLog's. The logs are not
/// copied (a one-hour log holds 400 000 epochs): a job reads them where the session keeps them.
/// The window therefore changes the list of logs only while it holds a SourcesChange, which
/// waits for a running job and makes every job requested before it skip.
class EvaluationWorker : public QObject
{
    Q_OBJECT

public:
    explicit EvaluationWorker(QObject *parent = nullptr);

    /// Held (GUI thread) around every change of the session's list of logs.
    class SourcesChange
    {
    public:
        explicit SourcesChange(EvaluationWorker &worker);

    private:
        std::lock_guard<std::mutex> m_lock;
    };

    /// Changes with every SourcesChange; a job carries the value of its request.
    quint64 logsGeneration() const { return m_logsGeneration.load(); }

    /// Stops a running Monte Carlo evaluation (any thread): the job finishes with the GUM.
    void cancelMonteCarlo() { m_cancel.store(true); }

public slots:
    /// Runs the job in the worker's thread and emits finished().
    void evaluate(const brakelab::ui::EvaluationJob &job);

signals:
    void finished(std::shared_ptr<brakelab::ui::EvaluationOutcome> outcome);
    /// Progress of a Monte Carlo evaluation, per mille (at most every 100 ms).
    void monteCarloProgress(int permille);

private:
    std::mutex m_logsMutex; ///< held by a running job and by a SourcesChange
    std::atomic<quint64> m_logsGeneration{0};
    std::atomic<bool> m_cancel{false};
};

} // namespace brakelab::ui

Q_DECLARE_METATYPE(brakelab::ui::EvaluationJob)
Q_DECLARE_METATYPE(std::shared_ptr<brakelab::ui::EvaluationOutcome>)
