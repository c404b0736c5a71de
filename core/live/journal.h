// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/model/recorded_run.h"
#include "core/result.h"

#include <QByteArrayView>
#include <QFile>
#include <QJsonObject>
#include <QString>

#include <optional>

/// The raw journal of a recording folder (docs/live-recording.md, "Journal"):
///   DIR/journal.raw   every received byte, byte-identical, in arrival order
///   DIR/journal.idx   JSON lines {"event", "offset", "host_time", ...}: open, connect,
///                     disconnect, gap, run, close, recovered (metadata never enters the raw file)
///   DIR/journal.open  present while the journal is being written; left behind by a crash
namespace brakelab::live {

class Journal
{
public:
    static QString rawName() { return QStringLiteral("journal.raw"); }
    static QString indexName() { return QStringLiteral("journal.idx"); }
    static QString openMarkerName() { return QStringLiteral("journal.open"); }

    Journal() = default;
    ~Journal();
    Journal(const Journal &) = delete;
    Journal &operator=(const Journal &) = delete;

    /// Creates DIR (if needed) and a new journal in it. Io error when DIR already holds a
    /// journal (use another folder, or recover it first) or cannot be written. `meta` goes into
    /// the "open" index line and the open marker (port, baud, program).
    core::Result<bool> open(const QString &dir, const QJsonObject &meta = {});
    bool isOpen() const { return m_raw.isOpen(); }
    QString dir() const { return m_dir; }
    QString rawPath() const;

    /// Appends bytes with one write(2): the bytes are in the kernel, safe from a crash of the
    /// program, when this returns (unbuffered file). False on a write error (disk full).
    bool append(QByteArrayView bytes);
    qint64 size() const { return m_size; }
    /// fsync of the raw file and the index: safe from power loss too.
    void sync();
    /// One index line {"event": event, "offset": size(), "host_time": ISO UTC ms, ...fields}.
    void mark(const QString &event, const QJsonObject &fields = {});
    /// "close" line, fsync, remove the open marker.
    void close();
    QString lastError() const { return m_error; }

private:
    QString m_dir;
    QFile m_raw;
    QFile m_index;
    qint64 m_size = 0;
    QString m_error;
};

/// What a folder's open marker says about a journal that was not closed cleanly.
struct UnclosedJournal {
    QString dir;
    qint64 rawBytes = 0;
    qint64 pid = -1; ///< recorder process that wrote it
    bool processAlive = false; ///< that pid still runs (then it is not a crash: do not touch)
    QJsonObject meta; ///< the marker's content
};

/// The unclosed journal in DIR, if the open marker is there.
std::optional<UnclosedJournal> findUnclosedJournal(const QString &dir);

/// Marks a journal recovered: "recovered" index line, marker removed. The raw file is never
/// changed. Call after the journal was evaluated (readLogFile + analyzeLog, or `record
/// --recover`).
core::Result<bool> markJournalRecovered(const QString &dir, const QJsonObject &fields = {});

/// The cuts of the receiver link a journal's index records ("disconnect" lines) into
/// run.linkCuts, each with the time of the last epoch of `run` before it; `rawPath` is the
/// journal.raw that `run` was decoded from. Nothing when the file is not a journal (no
/// journal.idx beside a journal.raw). analyzeLog then ends a run cut before its stop as
/// interrupted, as the live recorder does.
void readJournalCuts(core::RecordedRun &run, const QString &rawPath);

/// fsync of a file by path (run files after writing).
bool syncFile(const QString &path);

} // namespace brakelab::live
