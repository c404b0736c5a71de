// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/evaluation_worker.h"

#include <QElapsedTimer>

namespace brakelab::ui {

EvaluationWorker::EvaluationWorker(QObject *parent) : QObject(parent)
{
    qRegisterMetaType<brakelab::ui::EvaluationJob>();
    qRegisterMetaType<std::shared_ptr<brakelab::ui::EvaluationOutcome>>();
}

EvaluationWorker::SourcesChange::SourcesChange(EvaluationWorker &worker)
    : m_lock(worker.m_logsMutex)
{
    ++worker.m_logsGeneration;
}

void EvaluationWorker::evaluate(const EvaluationJob &job)
{
    auto out = std::make_shared<EvaluationOutcome>();
    out->serial = job.serial;
    {
        const std::lock_guard<std::mutex> lock(m_logsMutex);
        if (job.logsGeneration != m_logsGeneration.load()) {
            // The window changed its list of logs after the request: the pointers are stale.
            out->skipped = true;
        } else {
            core::TestConditions cond = job.conditions;
            cond.preset = job.preset ? &*job.preset : nullptr;
            m_cancel.store(false);
            if (cond.uncertainty.method == core::UncertaintyMethod::MonteCarlo) {
                // Monte Carlo takes seconds per run (docs/benchmarks.md): progress over all the
                // logs' runs, and a cancel that falls back to the GUM.
                QElapsedTimer since;
                since.start();
                const double logs = double(std::max<std::size_t>(1, job.logs.size()));
                std::size_t current = 0;
                cond.uncertainty.progress = [&](double f) {
                    if (since.elapsed() >= 100) {
                        since.restart();
                        emit monteCarloProgress(int(1000.0 * (double(current) + f) / logs));
                    }
                    return !m_cancel.load();
                };
                out->analyses.reserve(job.logs.size());
                for (; current < job.logs.size(); ++current) {
                    out->analyses.push_back(core::analyzeLog(*job.logs[current], cond));
                    if (m_cancel.load())
                        break;
                }
                if (m_cancel.load()) {
                    out->monteCarloCancelled = true;
                    out->analyses.clear();
                    cond.uncertainty.method = core::UncertaintyMethod::Gum;
                    cond.uncertainty.progress = nullptr;
                }
            }
            if (out->analyses.empty())
                for (const core::RecordedRun *log : job.logs)
                    out->analyses.push_back(core::analyzeLog(*log, cond));
        }
    }
    emit finished(out);
}

} // namespace brakelab::ui
