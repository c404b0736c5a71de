// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The archive's content-addressed store: every raw log and every printed record kept once, under
// its SHA-256, read-only, never rewritten (docs/archive.md). A folder beside the SQLite database:
// store/ab/cd/abcd…(64 hex digits). Files are written to store/tmp first, flushed to the disk,
// made read-only and linked to their name, so a file under its name is always whole; a process
// killed while copying leaves at most a file in store/tmp, which no test references.

#include "core/archive/archive_error.h"

#include <QByteArray>
#include <QString>

#include <optional>

namespace brakelab::archive {

/// True when `s` is a SHA-256 as the archive writes it: 64 lowercase hex digits (the name of a
/// stored file, the hash of a row).
bool isSha256Hex(QByteArrayView s);

class ContentStore
{
public:
    explicit ContentStore(QString folder);

    QString folder() const { return m_folder; }
    /// Where a file with this SHA-256 (lowercase hex) lives.
    QString pathOf(const QByteArray &sha256Hex) const;

    /// Keeps `bytes`, whose SHA-256 must be `sha256Hex`. A file already stored under it is left
    /// as it is (same content: nothing to write; it is never replaced).
    std::optional<ArchiveError> put(const QByteArray &bytes, const QByteArray &sha256Hex);
    /// Copies the file at `path`, hashing it as it is read: its SHA-256 must be `sha256Hex`
    /// (StoreMismatch when the file changed since it was hashed).
    std::optional<ArchiveError> putFile(const QString &path, const QByteArray &sha256Hex);

    /// The stored bytes, checked against their SHA-256 (StoreMismatch, NotFound).
    ArchiveResult<QByteArray> get(const QByteArray &sha256Hex) const;

    enum class State { Ok, Missing, Changed, Unreadable };
    /// Hashes the stored file (verify). `size` < 0: not compared.
    State check(const QByteArray &sha256Hex, qint64 size) const;

private:
    std::optional<ArchiveError> store(const QByteArray &sha256Hex, const QByteArray *bytes,
                                      const QString *path);

    QString m_folder;
};

} // namespace brakelab::archive
