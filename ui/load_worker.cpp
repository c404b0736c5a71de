// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/load_worker.h"

#include "core/live/journal.h"

#include <QCryptographicHash>
#include <QFile>
#include <QFileInfo>

namespace brakelab::ui {

using namespace brakelab::core;

LoadWorker::LoadWorker(QObject *parent) : QObject(parent)
{
    qRegisterMetaType<brakelab::ui::LoadRequest>();
    qRegisterMetaType<std::shared_ptr<brakelab::ui::LoadOutcome>>();
}

void LoadWorker::load(const LoadRequest &req)
{
    m_cancel.store(false);
    auto out = std::make_shared<LoadOutcome>();
    out->ticket = req.ticket;
    auto fail = [&](Error e) {
        out->status = LoadOutcome::Status::Failed;
        out->error = std::move(e);
        emit finished(out);
    };
    auto cancelled = [&] {
        out->status = LoadOutcome::Status::Cancelled;
        emit finished(out);
    };

    // ---- Reading (0-30 %) ---------------------------------------------------------------
    QByteArray bytes;
    QCryptographicHash hash(QCryptographicHash::Sha256);
    if (!req.data.isEmpty()) {
        bytes = req.data;
        hash.addData(bytes);
    } else {
        QFile file(req.path);
        if (!file.open(QIODevice::ReadOnly))
            return fail(formats::openError(req.path, file.errorString()));
        const qint64 size = file.size();
        if (size == 0)
            return fail(Error::coded(ErrorCode::NoData, MessageCode::FileEmpty, {req.path}));
        bytes.reserve(size);
        while (!file.atEnd()) {
            if (m_cancel.load())
                return cancelled();
            const QByteArray chunk = file.read(kChunkBytes);
            if (chunk.isEmpty() && file.error() != QFileDevice::NoError)
                return fail(Error::coded(ErrorCode::Io, MessageCode::FileNotRead,
                                         {req.path, file.errorString()}));
            hash.addData(chunk);
            bytes.append(chunk);
            emit progress(req.ticket, int(30 * bytes.size() / std::max<qint64>(size, 1)), 0);
        }
    }
    const QByteArray sha = hash.result().toHex();
    if (!req.expectedSha256.isEmpty() && sha != req.expectedSha256) {
        out->status = LoadOutcome::Status::HashMismatch;
        out->error = {ErrorCode::Io, -1, -1,
                      QStringLiteral("%1: SHA-256 %2 differs from the session's %3")
                          .arg(req.path, QString::fromLatin1(sha),
                               QString::fromLatin1(req.expectedSha256))};
        emit finished(out);
        return;
    }

    // ---- Decoding (30-85 %) -------------------------------------------------------------
    // The core decodes (formats::readLogData, on all cores for a large stream log) and calls
    // back per slice on this thread: progress, and the chance to cancel inside a large file.
    emit progress(req.ticket, 30, 1);
    formats::ReadOptions options = req.options;
    options.progress = [&](qint64 done, qint64 total) {
        emit progress(req.ticket, 30 + int(55 * done / std::max<qint64>(total, 1)), 1);
        return !m_cancel.load();
    };
    Result<RecordedRun> run = formats::readLogData(bytes, req.path, options);
    if (!run && run.error().code == ErrorCode::Cancelled)
        return cancelled();
    if (!run)
        return fail(run.error());
    if (m_cancel.load())
        return cancelled();
    // A live journal (a recording folder's journal.raw): its cuts of the receiver link end the
    // runs they cut, as they did live.
    live::readJournalCuts(*run, req.path);

    // ---- Evaluating (90-100 %) ----------------------------------------------------------
    emit progress(req.ticket, 90, 2);
    TestConditions cond = req.conditions;
    cond.preset = req.preset ? &*req.preset : nullptr;
    if (cond.uncertainty.method == UncertaintyMethod::MonteCarlo)
        cond.uncertainty.progress = [&](double f) {
            emit progress(req.ticket, 90 + int(10 * f), 2);
            return !m_cancel.load();
        };
    Result<LogAnalysis> analysis = analyzeLog(*run, cond);
    if (!analysis && analysis.error().code == ErrorCode::Cancelled)
        return cancelled();
    if (!analysis) {
        out->analysisFailed = true;
        return fail(analysis.error());
    }
    SessionSource &s = out->source;
    s.path = req.data.isEmpty() ? QFileInfo(req.path).absoluteFilePath() : req.path;
    s.sha256Hex = sha;
    s.sizeBytes = bytes.size();
    s.format = req.format;
    if (bytes.size() <= req.keepRawUpToBytes)
        s.rawData = bytes;
    s.log = std::move(run).value();
    s.analysis = std::move(analysis).value();
    out->status = LoadOutcome::Status::Ok;
    emit progress(req.ticket, 100, 2);
    emit finished(out);
}

} // namespace brakelab::ui
