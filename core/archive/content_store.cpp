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

#ifdef Q_OS_UNIX
    /// `what` failed on `path` (a message whose args are the path and the system's words).
    ArchiveError fromErrno(int err, core::MessageCode what, const QString &path)
    {
        const QStringList args { path, QString::fromLocal8Bit(std::strerror(err)) };
        const QString text = core::messageText(what, args);
        if (err == ENOSPC || err == EDQUOT || err == EFBIG)
            return ArchiveError::coded(ArchiveErrorCode::DiskFull,
                core::MessageCode::ArchiveStoreDiskFull, { path, text });
        if (err == EROFS || err == EACCES || err == EPERM)
            return ArchiveError::coded(ArchiveErrorCode::ReadOnly,
                core::MessageCode::ArchiveStoreReadOnly, { path, text });
        return ArchiveError::coded(ArchiveErrorCode::Io, what, args);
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

    /// The modes of the store's folders and files from the archive folder's (docs/archive.md,
    /// "Rights of a folder archive"): read by whoever may read the archive. In a new archive
    /// (0700) the folders are 0700 and the files 0400; an archive a station opened to its group
    /// (0750) keeps it readable there (0750, 0440).
    struct StoreModes {
        mode_t folder = 0700;
        mode_t file = 0400;
    };
    StoreModes storeModes(const QString &archiveFolder)
    {
        StoreModes m;
        struct stat st {};
        if (::stat(QFile::encodeName(archiveFolder).constData(), &st) == 0) {
            m.folder = (st.st_mode & 0777) | 0700;
            m.file = 0400 | (st.st_mode & 0040) | (st.st_mode & 0004);
        }
        return m;
    }

    /// `path` and the folders above it that are missing, each with `mode`.
    bool makeFolders(const QString &path, mode_t mode)
    {
        if (QFileInfo(path).isDir())
            return true;
        const QString parent = QFileInfo(path).absolutePath();
        if (parent == path || !makeFolders(parent, mode))
            return false;
        return ::mkdir(QFile::encodeName(path).constData(), mode) == 0 || errno == EEXIST;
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

bool isSha256Hex(QByteArrayView s)
{
    if (s.size() != 64)
        return false;
    for (char c : s)
        if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f')))
            return false;
    return true;
}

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
        return ArchiveError::coded(ArchiveErrorCode::InvalidInput, core::MessageCode::ArchiveNotSha,
            { QString::fromLatin1(sha) });
    const QString target = pathOf(sha);
    const QString shown = QDir::toNativeSeparators(target);
    if (QFileInfo::exists(target))
        return std::nullopt; // stored before (content-addressed: the same bytes); never rewritten
    const QString tmpFolder = m_folder + QStringLiteral("/tmp");
    const QString targetFolder = QFileInfo(target).absolutePath();
#ifdef Q_OS_UNIX
    const StoreModes modes = storeModes(QFileInfo(m_folder).absolutePath());
    const bool folders = makeFolders(tmpFolder, modes.folder)
        && makeFolders(targetFolder, modes.folder);
#else
    const bool folders = QDir().mkpath(tmpFolder) && QDir().mkpath(targetFolder);
#endif
    if (!folders) {
        const QFileInfo fi(m_folder);
        return ArchiveError::coded(
            fi.exists() && !fi.isWritable() ? ArchiveErrorCode::ReadOnly : ArchiveErrorCode::Io,
            core::MessageCode::ArchiveStoreFolderNotCreated,
            { QDir::toNativeSeparators(m_folder) });
    }
    QFile source;
    if (path) {
        source.setFileName(*path);
        if (!source.open(QIODevice::ReadOnly))
            return ArchiveError::coded(ArchiveErrorCode::Io, core::MessageCode::ArchiveFileNotRead,
                { QDir::toNativeSeparators(*path), source.errorString() });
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
        return fromErrno(
            errno, core::MessageCode::ArchiveCannotWriteInto, QDir::toNativeSeparators(tmpFolder));
    auto fail = [&](int err, core::MessageCode what) {
        ::close(fd);
        ::unlink(tmpName.constData());
        return fromErrno(err, what, shown);
    };
    if (bytes) {
        hash.addData(*bytes);
        if (!writeAll(fd, bytes->constData(), bytes->size()))
            return fail(errno, core::MessageCode::ArchiveFileNotWritten);
    } else {
        QByteArray chunk;
        while (!source.atEnd()) {
            chunk = source.read(kChunk);
            if (chunk.isEmpty() && source.error() != QFileDevice::NoError) {
                ::close(fd);
                ::unlink(tmpName.constData());
                return ArchiveError::coded(ArchiveErrorCode::Io,
                    core::MessageCode::ArchiveFileNotRead,
                    { QDir::toNativeSeparators(*path), source.errorString() });
            }
            hash.addData(chunk);
            if (!writeAll(fd, chunk.constData(), chunk.size()))
                return fail(errno, core::MessageCode::ArchiveFileNotWritten);
        }
    }
    if (hash.result().toHex() != sha) {
        ::close(fd);
        ::unlink(tmpName.constData());
        return ArchiveError::coded(ArchiveErrorCode::StoreMismatch,
            core::MessageCode::ArchiveStoreChanged,
            { path ? QDir::toNativeSeparators(*path) : QString(), QString::fromLatin1(sha) });
    }
    // On the disk before anything refers to it; read-only from the start.
    if (::fsync(fd) != 0)
        return fail(errno, core::MessageCode::ArchiveFileNotWritten);
    if (::fchmod(fd, modes.file) != 0)
        return fail(errno, core::MessageCode::ArchiveCannotMakeReadOnly);
    if (::close(fd) != 0) {
        const int err = errno;
        ::unlink(tmpName.constData());
        return fromErrno(err, core::MessageCode::ArchiveFileNotWritten, shown);
    }
    // link() never replaces an existing name: a file in the store is never rewritten. EEXIST:
    // another process stored the same bytes meanwhile.
    const int linked = ::link(tmpName.constData(), QFile::encodeName(target).constData());
    const int linkErr = errno;
    ::unlink(tmpName.constData());
    if (linked != 0 && linkErr != EEXIST)
        return fromErrno(linkErr, core::MessageCode::ArchiveCannotStore, shown);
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
        return ArchiveError::coded(ArchiveErrorCode::NotFound,
            core::MessageCode::ArchiveStoreMissing, { QDir::toNativeSeparators(path) });
    if (!f.open(QIODevice::ReadOnly))
        return ArchiveError::coded(ArchiveErrorCode::Io, core::MessageCode::ArchiveFileNotRead,
            { QDir::toNativeSeparators(path), f.errorString() });
    QByteArray bytes = f.readAll();
    if (QCryptographicHash::hash(bytes, QCryptographicHash::Sha256).toHex() != sha)
        return ArchiveError::coded(ArchiveErrorCode::StoreMismatch,
            core::MessageCode::ArchiveStoreMismatch, { QDir::toNativeSeparators(path) });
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
