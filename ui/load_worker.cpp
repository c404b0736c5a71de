// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/load_worker.h"

#include "core/live/journal.h"
#include "core/memory_advice.h"
#include "core/parallel.h"

#include <QCryptographicHash>
#include <QFileInfo>
#include <QThread>

#include <cstring>
#include <utility>

#if defined(Q_OS_LINUX)
#include <sys/resource.h>
#endif

namespace brakelab::ui {

using namespace brakelab::core;

namespace {

/// The calling thread (and the threads it starts from now on) gives way to the window's thread
/// and to a log being decoded. Linux: the nice value is the thread's own (NPTL), inherited by the
/// threads it creates, and an unprivileged thread may raise it; 10 leaves such a thread about a
/// tenth of a core that a normal thread wants. Elsewhere: Qt's low priority.
void giveWay()
{
#if defined(Q_OS_LINUX)
    (void)setpriority(PRIO_PROCESS, 0, 10);
#else
    QThread::currentThread()->setPriority(QThread::LowPriority);
#endif
}

} // namespace

// ---- LogBytes, LogHash ---------------------------------------------------------------------------

LogBytes::~LogBytes()
{
    if (mapped && file)
        file->unmap(const_cast<uchar *>(mapped));
}

QByteArrayView LogBytes::view() const
{
    return mapped ? QByteArrayView(reinterpret_cast<const char *>(mapped), size)
                  : QByteArrayView(data);
}

LogHash::LogHash(std::shared_ptr<const LogBytes> bytes) : m_bytes(std::move(bytes))
{
    m_thread = std::thread([this] { run(); });
}

LogHash::~LogHash()
{
    cancel();
    if (m_thread.joinable())
        m_thread.join();
}

void LogHash::run()
{
    giveWay();
    QCryptographicHash hash(QCryptographicHash::Sha256);
    const QByteArrayView all = m_bytes->view();
    constexpr qsizetype kStep = qsizetype(1) << 20;
    bool cancelled = false;
    for (qsizetype at = 0; at < all.size(); at += kStep) {
        if (m_cancel.load()) {
            cancelled = true;
            break;
        }
        hash.addData(all.sliced(at, std::min(kStep, all.size() - at)));
    }
    const QByteArray hex = cancelled ? QByteArray() : hash.result().toHex();
    m_bytes.reset(); // unmapped (or freed) unless a load still decodes them
    {
        const std::lock_guard<std::mutex> lock(m_mutex);
        m_hex = hex;
        m_done = true;
    }
    m_doneChanged.notify_all();
}

QByteArray LogHash::wait()
{
    std::unique_lock<std::mutex> lock(m_mutex);
    m_doneChanged.wait(lock, [this] { return m_done; });
    return m_hex;
}

// ---- LoadWorker ----------------------------------------------------------------------------------

LoadWorker::LoadWorker(QObject *parent) : QObject(parent)
{
    qRegisterMetaType<brakelab::ui::LoadRequest>();
    qRegisterMetaType<std::shared_ptr<brakelab::ui::LoadOutcome>>();
}

bool LoadRequest::sameReading(const LoadRequest &o) const
{
    const auto sameBase = [](const std::optional<core::GeodeticOrigin> &a,
                             const std::optional<core::GeodeticOrigin> &b) {
        if (!a || !b)
            return a.has_value() == b.has_value();
        // Bit for bit: both come from the same settings, or the log is decoded again.
        return std::memcmp(&*a, &*b, sizeof(core::GeodeticOrigin)) == 0;
    };
    return path == o.path && data == o.data && expectedSha256 == o.expectedSha256
        && format == o.format && keepRawUpToBytes == o.keepRawUpToBytes
        && options.format == o.options.format
        && options.acceptNmeaWithoutChecksum == o.options.acceptNmeaWithoutChecksum
        && options.receiverProfile == o.options.receiverProfile && sameBase(options.base, o.options.base);
}

void LoadWorker::decodeAhead(const LoadRequest &req)
{
    m_cancel.store(false);
    m_ahead.reset(); // its memory first
    Decoded d = decode(req);
    m_ahead = Ahead{req, std::move(d)};
}

LoadWorker::Decoded LoadWorker::decode(const LoadRequest &req)
{
    ++m_decodes;
    Decoded d;
    auto fail = [&](Error e) {
        d.status = LoadOutcome::Status::Failed;
        d.error = std::move(e);
        return std::move(d);
    };
    auto cancelled = [&] {
        d.status = LoadOutcome::Status::Cancelled;
        return std::move(d);
    };

    // ---- Reading (0-30 %) ---------------------------------------------------------------
    // A file the session would embed is read (its bytes are kept); a larger one is mapped.
    auto bytes = std::make_shared<LogBytes>();
    if (!req.data.isEmpty()) {
        bytes->data = req.data;
        bytes->size = bytes->data.size();
    } else {
        auto file = std::make_unique<QFile>(req.path);
        if (!file->open(QIODevice::ReadOnly))
            return fail(formats::openError(req.path, file->errorString()));
        const qint64 size = file->size();
        if (size == 0)
            return fail(Error::coded(ErrorCode::NoData, MessageCode::FileEmpty, {req.path}));
        bytes->size = size;
        if (size > req.keepRawUpToBytes) {
            if (uchar *mapped = file->map(0, size)) {
                advisePopulateRead(mapped, std::size_t(size));
                bytes->mapped = mapped;
                bytes->file = std::move(file);
            }
        }
        if (!bytes->mapped) {
            bytes->data.reserve(size);
            while (!file->atEnd()) {
                if (m_cancel.load())
                    return cancelled();
                const QByteArray chunk = file->read(kChunkBytes);
                if (chunk.isEmpty() && file->error() != QFileDevice::NoError)
                    return fail(Error::coded(ErrorCode::Io, MessageCode::FileNotRead,
                                             {req.path, file->errorString()}));
                bytes->data.append(chunk);
                emit progress(req.ticket, int(30 * bytes->data.size() / std::max<qint64>(size, 1)),
                              0);
            }
            bytes->size = bytes->data.size();
        }
    }
    d.bytes = bytes;
    // The SHA-256 is computed beside: at once for a session's log, which must be checked first;
    // otherwise once the first run is evaluated (load()), so that it takes no core from the
    // decode and the evaluation the operator waits for.
    if (!req.expectedSha256.isEmpty()) {
        d.hash = std::make_shared<LogHash>(bytes);
        // A session's log must be the one it was saved with before anything of it is shown.
        const QByteArray sha = d.hash->wait();
        if (sha != req.expectedSha256) {
            d.status = LoadOutcome::Status::HashMismatch;
            d.error = {ErrorCode::Io, -1, -1,
                       QStringLiteral("%1: SHA-256 %2 differs from the session's %3")
                           .arg(req.path, QString::fromLatin1(sha),
                                QString::fromLatin1(req.expectedSha256))};
            return d;
        }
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
    Result<RecordedRun> run = formats::readLogData(bytes->view(), req.path, options);
    if (!run && run.error().code == ErrorCode::Cancelled)
        return cancelled();
    if (!run)
        return fail(run.error());
    if (m_cancel.load())
        return cancelled();
    // A live journal (a recording folder's journal.raw): its cuts of the receiver link end the
    // runs they cut, as they did live.
    live::readJournalCuts(*run, req.path);
    d.run = std::move(run).value();
    d.status = LoadOutcome::Status::Ok;
    return d;
}

void LoadWorker::load(const LoadRequest &req)
{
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

    // ---- Read and decode (0-85 %): done ahead, or now ----------------------------------------
    std::optional<Ahead> ahead = std::exchange(m_ahead, std::nullopt);
    const bool taken = ahead && ahead->request.ticket == req.ticket && ahead->request.sameReading(req);
    // A Cancel pressed while it decoded ahead has cancelled it: that stays. An ahead for another
    // log, or another reading of it, is dropped before this one is read (its memory first).
    Decoded d = taken ? std::move(ahead->decoded) : Decoded{};
    ahead.reset();
    if (!taken) {
        m_cancel.store(false);
        d = decode(req);
    }
    switch (d.status) {
    case LoadOutcome::Status::Ok: break;
    case LoadOutcome::Status::Cancelled: return cancelled();
    case LoadOutcome::Status::Failed: return fail(std::move(d.error));
    case LoadOutcome::Status::HashMismatch:
        out->status = LoadOutcome::Status::HashMismatch;
        out->error = std::move(d.error);
        emit finished(out);
        return;
    }
    if (m_cancel.load())
        return cancelled();
    std::shared_ptr<LogBytes> bytes = std::move(d.bytes);
    std::shared_ptr<LogHash> hash = std::move(d.hash);
    std::optional<RecordedRun> run = std::move(d.run);

    // ---- Evaluating the first run (85-100 %) ---------------------------------------------
    emit progress(req.ticket, 90, 2);
    TestConditions cond = req.conditions;
    cond.preset = req.preset ? &*req.preset : nullptr;
    Result<LogEvaluation> prepared = LogEvaluation::prepare(*run, cond);
    if (!prepared) {
        out->analysisFailed = true;
        return fail(prepared.error());
    }
    auto pending = std::make_shared<PendingEvaluation>();
    pending->ticket = req.ticket;
    LogEvaluation &ev = *prepared;
    const std::size_t count = ev.runCount();
    if (count > 0) {
        std::function<bool(double)> mcProgress;
        if (cond.uncertainty.method == UncertaintyMethod::MonteCarlo)
            mcProgress = [&](double f) {
                emit progress(req.ticket, 90 + int(10 * f), 2);
                return !m_cancel.load();
            };
        if (!ev.finishRun(0, mcProgress) || m_cancel.load())
            return cancelled();
    }
    if (!hash)
        hash = std::make_shared<LogHash>(bytes);
    pending->hash = hash;
    // The log-level findings and the first run go to the window now; the other runs follow.
    LogAnalysis &all = ev.analysis();
    LogAnalysis first;
    first.interrupted = std::move(all.interrupted);
    first.warnings = std::move(all.warnings);
    first.nominalRateHz = all.nominalRateHz;
    first.instruments = std::move(all.instruments);
    first.budgetFromCertificate = all.budgetFromCertificate;
    first.runs.reserve(count); // the rest are appended in place
    if (count > 0)
        first.runs.push_back(std::move(all.runs[0]));
    pending->next = first.runs.size();
    pending->evaluation = std::move(ev);

    SessionSource &s = out->source;
    s.path = req.data.isEmpty() ? QFileInfo(req.path).absoluteFilePath() : req.path;
    s.sizeBytes = bytes->size;
    s.format = req.format;
    if (!bytes->mapped && bytes->size <= req.keepRawUpToBytes)
        s.rawData = bytes->data;
    s.log = std::move(run).value();
    s.analysis = std::move(first);
    bytes.reset(); // the hash keeps them while it needs them
    out->pending = std::move(pending);
    out->runCount = int(count);
    out->status = LoadOutcome::Status::Ok;
    emit progress(req.ticket, 100, 2);
    emit finished(out);
}

// ---- BackgroundEvaluator -------------------------------------------------------------------------

BackgroundEvaluator::BackgroundEvaluator(QObject *parent) : QObject(parent)
{
    qRegisterMetaType<std::shared_ptr<brakelab::ui::PendingEvaluation>>();
    qRegisterMetaType<std::shared_ptr<std::vector<brakelab::core::BrakeRunResult>>>();
}

void BackgroundEvaluator::evaluate(const std::shared_ptr<PendingEvaluation> &pending)
{
    giveWay(); // this thread and the evaluation's threads it starts
    PendingEvaluation &p = *pending;
    LogEvaluation &ev = *p.evaluation;
    const std::size_t total = ev.runCount();
    const bool monteCarlo = ev.conditions().uncertainty.method == UncertaintyMethod::MonteCarlo;
    std::size_t batch = kFirstBatch;
    bool cancelled = false;
    while (p.next < total && p.runsWanted.load() && !cancelled) {
        if (p.cancel.load()) {
            cancelled = true;
            break;
        }
        // Monte Carlo takes seconds per run and all cores within it: one run per batch.
        const std::size_t from = p.next;
        const std::size_t to = std::min(total, from + (monteCarlo ? 1 : batch));
        if (monteCarlo) {
            cancelled = !ev.finishRun(from, [&p](double) { return !p.cancel.load(); });
        } else {
            parallelItems(to - from, [&](std::size_t k) {
                if (!p.cancel.load())
                    ev.finishRun(from + k);
            });
            cancelled = p.cancel.load();
        }
        if (cancelled)
            break;
        auto runs = std::make_shared<std::vector<BrakeRunResult>>();
        runs->reserve(to - from);
        for (std::size_t i = from; i < to; ++i)
            runs->push_back(std::move(ev.analysis().runs[i]));
        p.next = to;
        emit runsEvaluated(p.ticket, std::move(runs), int(to), int(total));
        batch = std::min(batch * 2, kMaxBatch);
    }
    if (p.cancel.load())
        cancelled = true;
    if (cancelled)
        p.hash->cancel();
    const QByteArray sha = p.hash->wait();
    p.evaluation.reset(); // the channels of the whole log: freed here, not on the window's thread
    emit finished(p.ticket, cancelled ? QByteArray() : sha, cancelled || sha.isEmpty());
}

} // namespace brakelab::ui
