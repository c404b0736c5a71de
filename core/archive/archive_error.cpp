// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/archive/archive_error.h"

namespace brakelab::archive {

QString archiveErrorKey(ArchiveErrorCode code)
{
    switch (code) {
    case ArchiveErrorCode::NotFound:
        return QStringLiteral("not_found");
    case ArchiveErrorCode::Conflict:
        return QStringLiteral("conflict");
    case ArchiveErrorCode::InvalidInput:
        return QStringLiteral("invalid_input");
    case ArchiveErrorCode::DiskFull:
        return QStringLiteral("disk_full");
    case ArchiveErrorCode::ReadOnly:
        return QStringLiteral("read_only");
    case ArchiveErrorCode::Busy:
        return QStringLiteral("busy");
    case ArchiveErrorCode::Corrupt:
        return QStringLiteral("corrupt");
    case ArchiveErrorCode::NotAnArchive:
        return QStringLiteral("not_an_archive");
    case ArchiveErrorCode::NewerSchema:
        return QStringLiteral("newer_schema");
    case ArchiveErrorCode::StoreMismatch:
        return QStringLiteral("store_mismatch");
    case ArchiveErrorCode::PermissionDenied:
        return QStringLiteral("permission_denied");
    case ArchiveErrorCode::PasswordNeeded:
        return QStringLiteral("password_needed");
    case ArchiveErrorCode::Duplicate:
        return QStringLiteral("duplicate");
    case ArchiveErrorCode::Io:
        break;
    }
    return QStringLiteral("io");
}

} // namespace brakelab::archive
