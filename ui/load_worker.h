// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/analysis/brake_analysis.h"
#include "core/formats/log_reader.h"
#include "core/report/session.h"

#include <QObject>
#include <QString>

#include <atomic>
#include <memory>
#include <optional>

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
};

/// What a load produced.
struct LoadOutcome {
    enum class Status { Ok, Failed, Cancelled, HashMismatch };
    int ticket = 0;
    Status status = Status::Failed;
    core::SessionSource source; ///< Ok: decoded and analysed
    core::Error error;          ///< Failed: from the core (the UI maps the code to text)
    bool analysisFailed = false; ///< Failed at analyzeLog, not at decoding
};

/// Reads and evaluates logs off the GUI thread (STYLE 6): a QObject moved to a QThread; load()
/// runs there and reports progress per chunk of bytes read (hashed as they are read) and decoded.
/// cancel() may be called from any thread. The bytes are decoded by the core
/// (formats::readLogData, whose ReadOptions::progress gives progress and cancel inside a large
/// file) and analysed by core::analyzeLog. Nothing here interprets a byte.
class LoadWorker : public QObject
{
    Q_OBJECT

public:
    explicit LoadWorker(QObject *parent = nullptr);

    /// Thread-safe: the running load stops at its next chunk and reports Cancelled.
    void cancel() { m_cancel.store(true); }

    /// Chunk size for reading (progress granularity; decoding reports every
    /// formats::kProgressChunkBytes).
    static constexpr qint64 kChunkBytes = 1 << 20;

public slots:
    /// Runs the whole load synchronously in the worker's thread.
    void load(const brakelab::ui::LoadRequest &request);

signals:
    /// percent 0..100 of the current file; stage: 0 reading (0-30), 1 decoding (30-85),
    /// 2 evaluating (90-100).
    void progress(int ticket, int percent, int stage);
    void finished(std::shared_ptr<brakelab::ui::LoadOutcome> outcome);

private:
    std::atomic_bool m_cancel{false};
};

} // namespace brakelab::ui

Q_DECLARE_METATYPE(brakelab::ui::LoadRequest)
Q_DECLARE_METATYPE(std::shared_ptr<brakelab::ui::LoadOutcome>)
