// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/evaluation_worker.h"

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
            out->analyses.reserve(job.logs.size());
            for (const core::RecordedRun *log : job.logs)
                out->analyses.push_back(core::analyzeLog(*log, cond));
        }
    }
    emit finished(out);
}

} // namespace brakelab::ui
