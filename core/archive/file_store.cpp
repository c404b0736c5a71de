// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/archive/file_store.h"

#include "core/archive/db.h"

#include <QDir>
#include <QFile>

namespace brakelab::archive {

namespace {

    using core::MessageCode;

    ArchiveError err(ArchiveErrorCode code, MessageCode message, QStringList args = {})
    {
        return ArchiveError::coded(code, message, std::move(args));
    }

} // namespace

// ---- A folder archive: the content-addressed store ------------------------------------------

FolderFileStore::FolderFileStore(QString folder)
    : m_store(std::move(folder))
{
}

std::optional<ArchiveError> FolderFileStore::keep(const NewTest &test)
{
    for (const NewFile &f : test.files) {
        if (!f.bytes.isEmpty() || f.path.isEmpty()) {
            if (f.bytes.size() != f.sizeBytes)
                return err(ArchiveErrorCode::InvalidInput, MessageCode::ArchiveFileSize,
                    { f.name, QString::number(f.bytes.size()), QString::number(f.sizeBytes) });
            if (auto e = m_store.put(f.bytes, f.sha256Hex))
                return e;
        } else if (auto e = m_store.putFile(f.path, f.sha256Hex)) {
            return e;
        }
    }
    return std::nullopt;
}

std::optional<ArchiveError> FolderFileStore::keepBytes(const QByteArray &sha256Hex, qint64,
                                                       const QByteArray &bytes)
{
    return m_store.put(bytes, sha256Hex);
}

ArchiveResult<QByteArray> FolderFileStore::bytes(const StoredFile &file) const
{
    return m_store.get(file.sha256Hex);
}

QString FolderFileStore::shownAs(const QByteArray &sha256Hex) const
{
    return QStringLiteral("store file %1").arg(QDir::toNativeSeparators(m_store.pathOf(sha256Hex)));
}

FileStore::State FolderFileStore::check(const QByteArray &sha256Hex, qint64 sizeBytes,
                                        const Row &) const
{
    return m_store.check(sha256Hex, sizeBytes);
}

// ---- The server: the files in the database --------------------------------------------------

TableFileStore::TableFileStore(Db &db, QString archive)
    : m_db(db)
    , m_archive(std::move(archive))
{
}

std::optional<ArchiveError> TableFileStore::keep(const NewTest &test)
{
    for (const NewFile &f : test.files) {
        QByteArray bytes = f.bytes;
        if (bytes.isEmpty() && !f.path.isEmpty()) {
            QFile in(f.path);
            if (!in.open(QIODevice::ReadOnly))
                return err(ArchiveErrorCode::Io, MessageCode::ArchiveFileNotRead,
                    { QDir::toNativeSeparators(f.path), in.errorString() });
            bytes = in.readAll();
        }
        if (bytes.size() != f.sizeBytes)
            return err(ArchiveErrorCode::InvalidInput, MessageCode::ArchiveFileSize,
                { f.name, QString::number(bytes.size()), QString::number(f.sizeBytes) });
        if (sha256Hex(bytes) != f.sha256Hex)
            return err(
                ArchiveErrorCode::StoreMismatch, MessageCode::ArchiveFileChanged, { f.name });
        if (auto e = keepBytes(f.sha256Hex, f.sizeBytes, bytes))
            return e;
    }
    return std::nullopt;
}

std::optional<ArchiveError> TableFileStore::keepBytes(const QByteArray &sha256Hex,
                                                      qint64 sizeBytes, const QByteArray &bytes)
{
    return m_db.exec(Stmt::StorePut, { QString::fromLatin1(sha256Hex), sizeBytes, bytes });
}

ArchiveResult<QByteArray> TableFileStore::bytes(const StoredFile &file) const
{
    ArchiveResult<std::vector<Row>> rows
        = m_db.rows(Stmt::StoreGet, { QString::fromLatin1(file.sha256Hex) });
    if (!rows)
        return rows.error();
    if (rows->empty())
        return err(ArchiveErrorCode::NotFound, MessageCode::ArchiveMissingFile,
            { m_archive, file.name, QString::fromLatin1(file.sha256Hex) });
    const QByteArray bytes = rows->front().front().toByteArray();
    if (sha256Hex(bytes) != file.sha256Hex)
        return err(ArchiveErrorCode::StoreMismatch, MessageCode::ArchiveFileMismatch,
            { file.name, m_archive });
    return bytes;
}

QString TableFileStore::shownAs(const QByteArray &sha256Hex) const
{
    return QStringLiteral("stored file %1").arg(QString::fromLatin1(sha256Hex));
}

FileStore::State TableFileStore::check(const QByteArray &sha256Hex, qint64 sizeBytes,
                                       const Row &listed) const
{
    // The bytes are in the database; the database hashes them.
    if (listed.value(5).isNull())
        return State::Missing;
    if (listed.value(5).toLongLong() != sizeBytes
        || listed.value(6).toString().toLatin1() != sha256Hex)
        return State::Changed;
    return State::Ok;
}

} // namespace brakelab::archive
