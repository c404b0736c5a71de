// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Where an archive keeps the files of its tests, the raw logs and the printed records, each once
// under its SHA-256 (docs/archive.md, "How to add a backend"). One FileStore per backend, chosen
// when the archive opens: a folder archive keeps them in its content-addressed store beside the
// database (FolderFileStore), the archive on the station's server in the database's store_files
// table (TableFileStore). Everything else the archive does with a file goes through this
// interface, so that a new backend is its Dialect and its FileStore.

#include "core/archive/archive_error.h"
#include "core/archive/archive_types.h"
#include "core/archive/content_store.h"

#include <QByteArray>
#include <QString>
#include <QVariantList>

#include <optional>

namespace brakelab::archive {

class Db;
using Row = QVariantList;

class FileStore
{
public:
    using State = ContentStore::State;
    /// When a save keeps its files.
    enum class When {
        /// Before the save's transaction: a process killed before the commit leaves files that
        /// no test references (harmless; the next save of the same bytes finds them there).
        BeforeTransaction,
        /// In the save's transaction: the files and the test are committed together.
        InTransaction,
    };

    virtual ~FileStore() = default;

    virtual When keepsFiles() const = 0;
    /// Keeps the files of a new test, each checked against its size and SHA-256 (from its bytes
    /// or, when it has none, from its path). Called at the time keepsFiles() says.
    virtual std::optional<ArchiveError> keep(const NewTest &test) = 0;
    /// Keeps the bytes of one file of a test uploaded by `archive sync`, in the upload's
    /// transaction (already hashed by the archive it comes from).
    virtual std::optional<ArchiveError> keepBytes(const QByteArray &sha256Hex, qint64 sizeBytes,
                                                  const QByteArray &bytes) = 0;
    /// A stored file's bytes, checked against their SHA-256.
    virtual ArchiveResult<QByteArray> bytes(const StoredFile &file) const = 0;
    /// How verify names a stored file, e.g. "store file /…/store/ab/cd/abcd…".
    virtual QString shownAs(const QByteArray &sha256Hex) const = 0;
    /// Verify: the stored file against its SHA-256 and `sizeBytes`. `listed` is the file's row of
    /// Stmt::DistinctStoreFiles (a store in the database reads there what the dialect adds).
    virtual State check(const QByteArray &sha256Hex, qint64 sizeBytes, const Row &listed) const = 0;
};

/// A folder archive's files: the content-addressed store `store/` beside the database
/// (core/archive/content_store.h), written before the save's transaction.
class FolderFileStore final : public FileStore
{
public:
    explicit FolderFileStore(QString folder);

    const ContentStore &contentStore() const { return m_store; }

    When keepsFiles() const override { return When::BeforeTransaction; }
    std::optional<ArchiveError> keep(const NewTest &test) override;
    std::optional<ArchiveError> keepBytes(const QByteArray &sha256Hex, qint64 sizeBytes,
                                          const QByteArray &bytes) override;
    ArchiveResult<QByteArray> bytes(const StoredFile &file) const override;
    QString shownAs(const QByteArray &sha256Hex) const override;
    State check(const QByteArray &sha256Hex, qint64 sizeBytes, const Row &listed) const override;

private:
    ContentStore m_store;
};

/// The files in the database, in the table of the dialect's Stmt::StorePut and Stmt::StoreGet
/// (store_files on the station's PostgreSQL server), written in the save's transaction. Its
/// Stmt::DistinctStoreFiles adds, at 5 and 6, the stored size and the SHA-256 the database
/// computes of the bytes (NULL: not stored).
class TableFileStore final : public FileStore
{
public:
    /// `db` outlives the store; `archive` names the archive in messages (its address).
    TableFileStore(Db &db, QString archive);

    When keepsFiles() const override { return When::InTransaction; }
    std::optional<ArchiveError> keep(const NewTest &test) override;
    std::optional<ArchiveError> keepBytes(const QByteArray &sha256Hex, qint64 sizeBytes,
                                          const QByteArray &bytes) override;
    ArchiveResult<QByteArray> bytes(const StoredFile &file) const override;
    QString shownAs(const QByteArray &sha256Hex) const override;
    State check(const QByteArray &sha256Hex, qint64 sizeBytes, const Row &listed) const override;

private:
    Db &m_db;
    QString m_archive;
};

} // namespace brakelab::archive
