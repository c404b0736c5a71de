// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/result.h"

#include <QString>

namespace brakelab::archive {

/// What went wrong with the archive, as a code the UI maps to translated text (STYLE 4) and a
/// one-line English detail for the CLI and logs.
enum class ArchiveErrorCode {
    NotFound,       ///< no test (version) with that id
    Conflict,       ///< the version was replaced or voided: amend or void the current one
    InvalidInput,   ///< a caller passed something the archive cannot keep (no logs, bad meta)
    DiskFull,       ///< no space left where the archive lives; nothing was saved
    ReadOnly,       ///< the archive's folder or database cannot be written
    Busy,           ///< another program held the archive locked longer than the retries waited
    Corrupt,        ///< the database is damaged (SQLite integrity)
    NotAnArchive,   ///< the file is no BrakeLab archive (or not a database at all)
    NewerSchema,    ///< made by a newer BrakeLab: this version cannot read it safely
    StoreMismatch,  ///< a file's bytes do not match their SHA-256 (changed on disk)
    PermissionDenied, ///< the archive server refuses this to the login (its role, docs/archive.md)
    PasswordNeeded, ///< the archive server wants a password that libpq did not find
    Duplicate,      ///< the same logs with the same form are archived already (ArchiveError::id)
    Io,             ///< any other error of the database or the file system
};

struct ArchiveError {
    ArchiveErrorCode code = ArchiveErrorCode::Io;
    QString detail; ///< English, one line, names the file or id concerned
    qint64 id = 0;  ///< Duplicate: the test (its current version) that holds them
    /// What the detail says, for the ui to word in its language (core/message.h).
    core::MessageCode message = core::MessageCode::None;
    QStringList args = {}; ///< the message's names and numbers

    /// An error whose detail is the English text of `message` with `args`.
    static ArchiveError coded(
        ArchiveErrorCode code, core::MessageCode message, QStringList args = {})
    {
        ArchiveError e { code, core::messageText(message, args), 0, message, std::move(args) };
        return e;
    }

    QString toString() const { return detail; }
};

template<typename T>
using ArchiveResult = core::Result<T, ArchiveError>;

/// Stable key of a code ("disk_full", …), for JSON output and logs.
QString archiveErrorKey(ArchiveErrorCode code);

} // namespace brakelab::archive
