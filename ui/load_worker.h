// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/analysis/brake_analysis.h"
#include "core/analysis/log_evaluation.h"
#include "core/formats/log_reader.h"
#include "core/report/session.h"

#include <QFile>
#include <QObject>
#include <QString>

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace brakelab::ui {

/// One log to read: a file, or bytes a session file embedded.
struct LoadRequest {
    int ticket = 0;
    QString path;              ///< file to read; with `data`, only the name shown and stored
    QByteArray data;           ///< embedded raw bytes (read instead of the file) when non-empty
    QByteArray expectedSha256; ///< lowercase hex; non-empty: the bytes must match it
    core::formats::LogFormat format = core::formats::LogFormat::Auto;
    core::formats::ReadOptions options;
    core::TestConditions conditions;          ///< preset pointer is replaced by `preset`
    std::optional<core::LimitPreset> preset;  ///< copied: the worker must not share the GUI's
    qint64 keepRawUpToBytes = 0;              ///< raw bytes kept in the source up to this size

    /// The same bytes read the same way (file, embedded bytes and their hash, format, reading
    /// options, what is kept): a log decoded for one serves the other. The conditions may
    /// differ: they are applied after the decode.
    bool sameReading(const LoadRequest &other) const;
};

/// The bytes of a log being loaded: read (a file up to the size a session embeds, or bytes a
/// session embedded) or mapped (a larger file: no copy, nothing to fault in page by page).
/// Kept while they are hashed.
class LogBytes
{
public:
    LogBytes() = default;
    LogBytes(const LogBytes &) = delete;
    LogBytes &operator=(const LogBytes &) = delete;
    ~LogBytes();

    QByteArrayView view() const;
    QByteArray data; ///< read or embedded bytes (empty when mapped)
    std::unique_ptr<QFile> file; ///< the mapped file
    const uchar *mapped = nullptr;
    qint64 size = 0;
};

/// The SHA-256 of a log's bytes, computed on a thread of its own at low priority while the log
/// is decoded and its runs evaluated (docs/gui.md, "Opening a large log"): at about 200 MB/s it
/// would otherwise take half a second of a one-hour log before its first run shows. The
/// bytes are released when it is done.
class LogHash
{
public:
    explicit LogHash(std::shared_ptr<const LogBytes> bytes);
    LogHash(const LogHash &) = delete;
    LogHash &operator=(const LogHash &) = delete;
    /// Cancels a hash in progress and joins its thread.
    ~LogHash();

    /// Blocks until the hash is done (any thread); lowercase hex, empty when it was cancelled.
    QByteArray wait();
    /// Thread-safe: the hash stops at its next MB.
    void cancel() { m_cancel.store(true); }

private:
    void run();

    std::shared_ptr<const LogBytes> m_bytes;
    std::atomic_bool m_cancel{false};
    std::mutex m_mutex;
    std::condition_variable m_doneChanged;
    bool m_done = false;
    QByteArray m_hex;
    std::thread m_thread;
};

/// A log whose first run is in the window and whose other runs are still to be evaluated (and
/// its bytes hashed): BackgroundEvaluator takes it from here. Shared by the GUI thread (the
/// flags) and the background thread (the evaluation).
struct PendingEvaluation {
    int ticket = 0;
    std::optional<core::LogEvaluation> evaluation; ///< runs [0, next) are delivered
    std::size_t next = 0;
    std::shared_ptr<LogHash> hash;
    /// Stop everything (quit, Cancel, the log removed): nothing more is delivered.
    std::atomic_bool cancel{false};
    /// False: the runs are no longer wanted (a re-evaluation or settleEvaluation() brought them
    /// all); only the hash is finished.
    std::atomic_bool runsWanted{true};
};

/// What a load produced.
struct LoadOutcome {
    enum class Status { Ok, Failed, Cancelled, HashMismatch };
    int ticket = 0;
    Status status = Status::Failed;
    /// Ok: decoded; its analysis holds the evaluated runs (the first, or none when the log has no
    /// run), `pending` the rest and the hash.
    core::SessionSource source;
    std::shared_ptr<PendingEvaluation> pending; ///< Ok: what BackgroundEvaluator finishes
    int runCount = 0;           ///< Ok: the log's runs, evaluated or not
    core::Error error;          ///< Failed: from the core (the UI maps the code to text)
    bool analysisFailed = false; ///< Failed at analyzeLog, not at decoding
};

/// Reads logs and evaluates their first run off the GUI thread (STYLE 6): a QObject moved to a
/// QThread; load() runs there and reports progress per chunk of bytes read and decoded.
/// cancel() may be called from any thread. The bytes are hashed beside (LogHash), decoded by the
/// core (formats::readLogData, whose ReadOptions::progress gives progress and cancel inside a
/// large file) and prepared by core::LogEvaluation, which evaluates the first run; the others
/// and the hash are BackgroundEvaluator's (docs/gui.md, "Opening a large log"). Nothing here
/// interprets a byte.
class LoadWorker : public QObject
{
    Q_OBJECT

public:
    explicit LoadWorker(QObject *parent = nullptr);

    /// Thread-safe: the running load stops at its next chunk and reports Cancelled.
    void cancel() { m_cancel.store(true); }

    /// Logs read and decoded so far, ahead or not (tests: a log decoded ahead is not decoded
    /// again). Thread-safe.
    int decodes() const { return m_decodes.load(); }

    /// Chunk size for reading (progress granularity; decoding reports every
    /// formats::kProgressChunkBytes).
    static constexpr qint64 kChunkBytes = 1 << 20;

public slots:
    /// Runs the whole load synchronously in the worker's thread. A log decoded ahead for the
    /// same ticket and reading (decodeAhead()) is taken over, not read again.
    void load(const brakelab::ui::LoadRequest &request);
    /// Reads and decodes a log now, before its load() is asked for, and keeps it for that load
    /// (the one with the same ticket and LoadRequest::sameReading(); any other load drops it).
    /// The window starts the log named on the command line so before it builds its widgets,
    /// which takes one core 60-80 ms that the decode uses (docs/gui.md, "Opening a large log").
    /// Progress is reported under the request's ticket, as by load().
    void decodeAhead(const brakelab::ui::LoadRequest &request);

signals:
    /// percent 0..100 of the current file; stage: 0 reading (0-30), 1 decoding (30-85),
    /// 2 evaluating (90-100).
    void progress(int ticket, int percent, int stage);
    void finished(std::shared_ptr<brakelab::ui::LoadOutcome> outcome);

private:
    /// The first half of a load: the bytes read or mapped, checked against a session's hash,
    /// decoded.
    struct Decoded {
        LoadOutcome::Status status = LoadOutcome::Status::Failed; ///< Ok: `run` holds the log
        core::Error error;                   ///< Failed, HashMismatch
        std::shared_ptr<LogBytes> bytes;
        std::shared_ptr<LogHash> hash;       ///< started: a session's log (checked)
        std::optional<core::RecordedRun> run;
    };
    Decoded decode(const LoadRequest &request);

    struct Ahead {
        LoadRequest request;
        Decoded decoded;
    };
    std::optional<Ahead> m_ahead;
    std::atomic_bool m_cancel{false};
    std::atomic_int m_decodes{0};
};

/// Evaluates the runs of a log after its first one, and finishes its hash, in a thread of low
/// priority (the window's thread and a log being decoded go first): a QObject moved to a
/// QThread, like LoadWorker. The runs are handed out one by one to all cores (GUM; Monte Carlo
/// uses all cores within a run) in index order — the first run is the one the window shows, the
/// operator reads on down the list — and delivered in batches of growing size, each a queued
/// signal, so that the run list fills as they come.
class BackgroundEvaluator : public QObject
{
    Q_OBJECT

public:
    explicit BackgroundEvaluator(QObject *parent = nullptr);

    /// The first batch; the batches then double up to kMaxBatch.
    static constexpr std::size_t kFirstBatch = 4;
    static constexpr std::size_t kMaxBatch = 64;

public slots:
    void evaluate(const std::shared_ptr<brakelab::ui::PendingEvaluation> &pending);

signals:
    /// Runs [done - runs.size(), done) of the log, as analyzeLog gives them.
    void runsEvaluated(int ticket, std::shared_ptr<std::vector<brakelab::core::BrakeRunResult>> runs,
                       int done, int total);
    /// Every run delivered (or no longer wanted) and the hash done; `cancelled`: stopped by
    /// PendingEvaluation::cancel or a cancelled Monte Carlo evaluation, nothing more comes.
    void finished(int ticket, QByteArray sha256Hex, bool cancelled);
};

} // namespace brakelab::ui

Q_DECLARE_METATYPE(brakelab::ui::LoadRequest)
Q_DECLARE_METATYPE(std::shared_ptr<brakelab::ui::LoadOutcome>)
Q_DECLARE_METATYPE(std::shared_ptr<brakelab::ui::PendingEvaluation>)
Q_DECLARE_METATYPE(std::shared_ptr<std::vector<brakelab::core::BrakeRunResult>>)
