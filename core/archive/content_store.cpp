// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/archive/content_store.h"

#include <QCoreApplication>
#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QRandomGenerator>

#ifdef Q_OS_UNIX
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#endif

namespace brakelab::archive {

namespace {

    constexpr qint64 kChunk = 1 << 20;

    bool isSha256Hex(const QByteArray &s)
    {
        if (s.size() != 64)
            return false;
        for (char c : s)
            if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f')))
                return false;
        return true;
    }

#ifdef Q_OS_UNIX
    ArchiveError fromErrno(int err, const QString &what)
    {
        const QString text = what + QStringLiteral(": ") + QString::fromLocal8Bit(std::strerror(err));
        if (err == ENOSPC || err == EDQUOT || err == EFBIG)
            return { ArchiveErrorCode::DiskFull,
                QStringLiteral("the disk of the archive is full; nothing was saved (%1)").arg(text) };
        if (err == EROFS || err == EACCES || err == EPERM)
            return { ArchiveErrorCode::ReadOnly,
                QStringLiteral("the archive's store cannot be written (read-only); nothing was "
                               "saved (%1)")
                    .arg(text) };
        return { ArchiveErrorCode::Io, text };
    }

    bool writeAll(int fd, const char *data, qint64 size)
    {
        while (size > 0) {
            const ssize_t n = ::write(fd, data, std::size_t(size));
            if (n < 0) {
                if (errno == EINTR)
                    continue;
                return false;
            }
            data += n;
            size -= n;
        }
        return true;
    }

    void syncFolder(const QString &folder)
    {
        const int fd = ::open(QFile::encodeName(folder).constData(), O_RDONLY | O_DIRECTORY);
        if (fd >= 0) {
            ::fsync(fd);
            ::close(fd);
        }
    }
#endif

} // namespace

ContentStore::ContentStore(QString folder)
    : m_folder(std::move(folder))
{
}

QString ContentStore::pathOf(const QByteArray &sha) const
{
    const QString hex = QString::fromLatin1(sha);
    return m_folder + u'/' + hex.left(2) + u'/' + hex.mid(2, 2) + u'/' + hex;
}

std::optional<ArchiveError> ContentStore::put(const QByteArray &bytes, const QByteArray &sha)
{
    return store(sha, &bytes, nullptr);
}

std::optional<ArchiveError> ContentStore::putFile(const QString &path, const QByteArray &sha)
{
    return store(sha, nullptr, &path);
}

std::optional<ArchiveError> ContentStore::store(const QByteArray &sha, const QByteArray *bytes,
                                                const QString *path)
{
    if (!isSha256Hex(sha))
        return ArchiveError { ArchiveErrorCode::InvalidInput,
            QStringLiteral("'%1' is not a SHA-256").arg(QString::fromLatin1(sha)) };
    const QString target = pathOf(sha);
    const QString shown = QDir::toNativeSeparators(target);
    if (QFileInfo::exists(target))
        return std::nullopt; // stored before (content-addressed: the same bytes); never rewritten
    const QString tmpFolder = m_folder + QStringLiteral("/tmp");
    const QString targetFolder = QFileInfo(target).absolutePath();
    if (!QDir().mkpath(tmpFolder) || !QDir().mkpath(targetFolder)) {
        const QString what = QStringLiteral("cannot create the store folder %1")
                                 .arg(QDir::toNativeSeparators(m_folder));
        const QFileInfo fi(m_folder);
        return ArchiveError { fi.exists() && !fi.isWritable() ? ArchiveErrorCode::ReadOnly
                                                              : ArchiveErrorCode::Io,
            what };
    }
    QFile source;
    if (path) {
        source.setFileName(*path);
        if (!source.open(QIODevice::ReadOnly))
            return ArchiveError { ArchiveErrorCode::Io, QStringLiteral("cannot read %1: %2")
                                                            .arg(QDir::toNativeSeparators(*path),
                                                                 source.errorString()) };
    }
    const QString tmp = tmpFolder + QStringLiteral("/%1.%2.%3")
                                        .arg(QString::fromLatin1(sha.left(16)))
                                        .arg(QCoreApplication::applicationPid())
                                        .arg(QRandomGenerator::global()->generate64(), 0, 16);
    QCryptographicHash hash(QCryptographicHash::Sha256);
#ifdef Q_OS_UNIX
    const QByteArray tmpName = QFile::encodeName(tmp);
    const int fd = ::open(tmpName.constData(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
    if (fd < 0)
        return fromErrno(errno, QStringLiteral("cannot write into %1")
                                    .arg(QDir::toNativeSeparators(tmpFolder)));
    auto fail = [&](int err, const QString &what) {
        ::close(fd);
        ::unlink(tmpName.constData());
        return fromErrno(err, what);
    };
    if (bytes) {
        hash.addData(*bytes);
        if (!writeAll(fd, bytes->constData(), bytes->size()))
            return fail(errno, QStringLiteral("cannot write %1").arg(shown));
    } else {
        QByteArray chunk;
        while (!source.atEnd()) {
            chunk = source.read(kChunk);
            if (chunk.isEmpty() && source.error() != QFileDevice::NoError) {
                ::close(fd);
                ::unlink(tmpName.constData());
                return ArchiveError { ArchiveErrorCode::Io,
                    QStringLiteral("cannot read %1: %2")
                        .arg(QDir::toNativeSeparators(*path), source.errorString()) };
            }
            hash.addData(chunk);
            if (!writeAll(fd, chunk.constData(), chunk.size()))
                return fail(errno, QStringLiteral("cannot write %1").arg(shown));
        }
    }
    if (hash.result().toHex() != sha) {
        ::close(fd);
        ::unlink(tmpName.constData());
        return ArchiveError { ArchiveErrorCode::StoreMismatch,
            QStringLiteral("%1 changed since it was read: its SHA-256 is no longer %2")
                .arg(path ? QDir::toNativeSeparators(*path) : QStringLiteral("the data"),
                     QString::fromLatin1(sha)) };
    }
    // On the disk before anything refers to it; read-only from the start.
    if (::fsync(fd) != 0)
        return fail(errno, QStringLiteral("cannot write %1").arg(shown));
    if (::fchmod(fd, 0444) != 0)
        return fail(errno, QStringLiteral("cannot make %1 read-only").arg(shown));
    if (::close(fd) != 0) {
        const int err = errno;
        ::unlink(tmpName.constData());
        return fromErrno(err, QStringLiteral("cannot write %1").arg(shown));
    }
    // link() never replaces an existing name: a file in the store is never rewritten. EEXIST:
    // another process stored the same bytes meanwhile.
    const int linked = ::link(tmpName.constData(), QFile::encodeName(target).constData());
    const int linkErr = errno;
    ::unlink(tmpName.constData());
    if (linked != 0 && linkErr != EEXIST)
        return fromErrno(linkErr, QStringLiteral("cannot store %1").arg(shown));
    syncFolder(targetFolder);
    return std::nullopt;
#else
    QFile out(tmp);
    if (!out.open(QIODevice::WriteOnly | QIODevice::NewOnly))
        return ArchiveError { ArchiveErrorCode::Io,
            QStringLiteral("cannot write %1: %2").arg(shown, out.errorString()) };
    auto failQt = [&](const QString &why) {
        out.close();
        out.remove();
        return ArchiveError { ArchiveErrorCode::Io, why };
    };
    if (bytes) {
        hash.addData(*bytes);
        if (out.write(*bytes) != bytes->size())
            return failQt(QStringLiteral("cannot write %1: %2").arg(shown, out.errorString()));
    } else {
        while (!source.atEnd()) {
            const QByteArray chunk = source.read(kChunk);
            hash.addData(chunk);
            if (out.write(chunk) != chunk.size())
                return failQt(QStringLiteral("cannot write %1: %2").arg(shown, out.errorString()));
        }
    }
    if (hash.result().toHex() != sha)
        return failQt(QStringLiteral("the data changed since they were read"));
    out.flush();
    out.close();
    out.setPermissions(QFileDevice::ReadOwner | QFileDevice::ReadGroup | QFileDevice::ReadOther);
    if (!QFile::rename(tmp, target) && !QFileInfo::exists(target)) {
        QFile::remove(tmp);
        return ArchiveError { ArchiveErrorCode::Io, QStringLiteral("cannot store %1").arg(shown) };
    }
    QFile::remove(tmp);
    return std::nullopt;
#endif
}

ArchiveResult<QByteArray> ContentStore::get(const QByteArray &sha) const
{
    const QString path = pathOf(sha);
    QFile f(path);
    if (!f.exists())
        return ArchiveError { ArchiveErrorCode::NotFound,
            QStringLiteral("the store has no file %1 (missing)").arg(QDir::toNativeSeparators(path)) };
    if (!f.open(QIODevice::ReadOnly))
        return ArchiveError { ArchiveErrorCode::Io, QStringLiteral("cannot read %1: %2")
                                                        .arg(QDir::toNativeSeparators(path),
                                                             f.errorString()) };
    QByteArray bytes = f.readAll();
    if (QCryptographicHash::hash(bytes, QCryptographicHash::Sha256).toHex() != sha)
        return ArchiveError { ArchiveErrorCode::StoreMismatch,
            QStringLiteral("%1 does not match its SHA-256 (changed)")
                .arg(QDir::toNativeSeparators(path)) };
    return bytes;
}

ContentStore::State ContentStore::check(const QByteArray &sha, qint64 size) const
{
    QFile f(pathOf(sha));
    if (!f.exists())
        return State::Missing;
    if (!f.open(QIODevice::ReadOnly))
        return State::Unreadable;
    if (size >= 0 && f.size() != size)
        return State::Changed;
    QCryptographicHash hash(QCryptographicHash::Sha256);
    if (!hash.addData(&f))
        return State::Unreadable;
    return hash.result().toHex() == sha ? State::Ok : State::Changed;
}

} // namespace brakelab::archive
