// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/live/journal.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QJsonDocument>

#include <algorithm>
#include <cerrno>
#include <cmath>

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

namespace brakelab::live {

using core::Error;
using core::ErrorCode;
using core::MessageCode;
using core::Result;

namespace {

    QString hostTime()
    {
        return QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs);
    }

    void fsyncFile(QFile &f)
    {
        if (f.isOpen())
            ::fsync(f.handle());
    }

    void fsyncDir(const QString &dir)
    {
        // The directory entry of a new file must reach the disk too (rename/create durability).
        const int fd = ::open(QFile::encodeName(dir).constData(), O_RDONLY | O_DIRECTORY);
        if (fd >= 0) {
            ::fsync(fd);
            ::close(fd);
        }
    }

    bool appendLine(const QString &path, const QJsonObject &o)
    {
        QFile f(path);
        if (!f.open(QIODevice::WriteOnly | QIODevice::Append))
            return false;
        f.write(QJsonDocument(o).toJson(QJsonDocument::Compact) + '\n');
        f.flush();
        ::fsync(f.handle());
        return true;
    }

} // namespace

Journal::~Journal()
{
    // A destroyed, still-open journal is an unclean end by design: the marker stays and the next
    // start offers recovery. Only close() ends a journal cleanly.
    if (m_raw.isOpen())
        sync();
}

QString Journal::rawPath() const
{
    return QDir(m_dir).filePath(rawName());
}

Result<bool> Journal::open(const QString &dir, const QJsonObject &meta)
{
    if (!QDir().mkpath(dir))
        return Error::coded(ErrorCode::Io, MessageCode::JournalFolderNotCreated, { dir });
    const QDir d(dir);
    if (QFileInfo::exists(d.filePath(openMarkerName())))
        return Error::coded(ErrorCode::Io, MessageCode::JournalNotClosed, { dir });
    if (QFileInfo::exists(d.filePath(rawName())))
        return Error::coded(ErrorCode::Io, MessageCode::JournalExists, { dir });
    m_dir = d.absolutePath();
    QJsonObject marker = meta;
    marker[QLatin1String("pid")] = double(QCoreApplication::applicationPid());
    marker[QLatin1String("started")] = hostTime();
    {
        QFile f(d.filePath(openMarkerName()));
        if (!f.open(QIODevice::WriteOnly | QIODevice::NewOnly))
            return Error::coded(ErrorCode::Io, MessageCode::JournalFileNotCreated,
                                { f.fileName(), f.errorString() });
        f.write(QJsonDocument(marker).toJson(QJsonDocument::Compact) + '\n');
        f.flush();
        ::fsync(f.handle());
    }
    // Unbuffered: every append() is one write(2), so the kernel has the bytes at once and a
    // killed program loses nothing it received.
    m_raw.setFileName(d.filePath(rawName()));
    if (!m_raw.open(QIODevice::WriteOnly | QIODevice::NewOnly | QIODevice::Unbuffered)) {
        m_error = m_raw.errorString();
        QFile::remove(d.filePath(openMarkerName()));
        return Error::coded(ErrorCode::Io, MessageCode::JournalFileNotCreated,
                            { m_raw.fileName(), m_error });
    }
    m_index.setFileName(d.filePath(indexName()));
    if (!m_index.open(QIODevice::WriteOnly | QIODevice::Append | QIODevice::Unbuffered)) {
        m_error = m_index.errorString();
        m_raw.close();
        return Error::coded(ErrorCode::Io, MessageCode::JournalFileNotCreated,
                            { m_index.fileName(), m_error });
    }
    m_size = 0;
    mark(QStringLiteral("open"), meta);
    sync();
    fsyncDir(m_dir);
    return true;
}

bool Journal::append(QByteArrayView bytes)
{
    if (!m_raw.isOpen() || bytes.isEmpty())
        return m_raw.isOpen();
    qint64 done = 0;
    while (done < bytes.size()) {
        const qint64 n = m_raw.write(bytes.data() + done, bytes.size() - done);
        if (n <= 0) {
            m_error = m_raw.errorString();
            return false;
        }
        done += n;
    }
    m_size += done;
    return true;
}

void Journal::sync()
{
    fsyncFile(m_raw);
    fsyncFile(m_index);
}

void Journal::mark(const QString &event, const QJsonObject &fields)
{
    if (!m_index.isOpen())
        return;
    QJsonObject o = fields;
    o[QLatin1String("event")] = event;
    o[QLatin1String("offset")] = double(m_size);
    o[QLatin1String("host_time")] = hostTime();
    m_index.write(QJsonDocument(o).toJson(QJsonDocument::Compact) + '\n');
}

void Journal::close()
{
    if (!m_raw.isOpen())
        return;
    mark(QStringLiteral("close"));
    sync();
    m_raw.close();
    m_index.close();
    QFile::remove(QDir(m_dir).filePath(openMarkerName()));
    fsyncDir(m_dir);
}

std::optional<UnclosedJournal> findUnclosedJournal(const QString &dir)
{
    const QDir d(dir);
    QFile marker(d.filePath(Journal::openMarkerName()));
    if (!marker.exists())
        return std::nullopt;
    UnclosedJournal u;
    u.dir = d.absolutePath();
    u.rawBytes = QFileInfo(d.filePath(Journal::rawName())).size();
    if (marker.open(QIODevice::ReadOnly))
        u.meta = QJsonDocument::fromJson(marker.readAll()).object();
    u.pid = qint64(u.meta.value(QLatin1String("pid")).toDouble(-1));
    u.processAlive = u.pid > 0 && u.pid != QCoreApplication::applicationPid()
        && (::kill(pid_t(u.pid), 0) == 0 || errno == EPERM);
    return u;
}

Result<bool> markJournalRecovered(const QString &dir, const QJsonObject &fields)
{
    const QDir d(dir);
    QJsonObject o = fields;
    o[QLatin1String("event")] = QStringLiteral("recovered");
    o[QLatin1String("offset")] = double(QFileInfo(d.filePath(Journal::rawName())).size());
    o[QLatin1String("host_time")] = hostTime();
    if (!appendLine(d.filePath(Journal::indexName()), o))
        return Error::coded(ErrorCode::Io, MessageCode::JournalNotMarked,
                            { d.filePath(Journal::indexName()) });
    QFile::remove(d.filePath(Journal::openMarkerName()));
    fsyncDir(d.absolutePath());
    return true;
}

void readJournalCuts(core::RecordedRun &run, const QString &rawPath)
{
    run.linkCuts.clear();
    const QFileInfo raw(rawPath);
    if (raw.fileName() != Journal::rawName())
        return;
    QFile idx(raw.dir().filePath(Journal::indexName()));
    if (!idx.open(QIODevice::ReadOnly))
        return;
    while (!idx.atEnd()) {
        const QJsonObject o = QJsonDocument::fromJson(idx.readLine()).object();
        if (o.value(QLatin1String("event")).toString() != QLatin1String("disconnect"))
            continue;
        core::LinkCut cut;
        cut.offset = qint64(o.value(QLatin1String("offset")).toDouble(-1));
        if (cut.offset < 0)
            continue;
        // The last epoch received before the cut: the one the live recorder ended the run at.
        for (const core::GnssEpoch &e : run.epochs)
            if (e.sourceOffset >= 0 && e.sourceOffset < cut.offset && std::isfinite(e.timeS)
                && !(e.timeS <= cut.timeS))
                cut.timeS = e.timeS;
        run.linkCuts.push_back(cut);
    }
    std::sort(run.linkCuts.begin(), run.linkCuts.end(),
        [](const core::LinkCut &a, const core::LinkCut &b) { return a.offset < b.offset; });
}

bool syncFile(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadWrite))
        return false;
    return ::fsync(f.handle()) == 0;
}

} // namespace brakelab::live
