// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/archive/archive_messages.h"

#include "ui/labels.h"
#include "ui/language.h"

namespace brakelab::ui {

QString ArchiveMessages::errorText(const archive::ArchiveError &e)
{
    using archive::ArchiveErrorCode;
    using core::MessageCode;
    // The connection to the station server (docs/archive.md, "The connection to the server"):
    // no category sentence fits (it is neither the test nor the login); the code's own words say
    // which check failed, then in English the core's line with libpq's words.
    switch (e.message) {
    case MessageCode::ArchiveTlsRequired:
    case MessageCode::ArchiveAddressParameter:
    case MessageCode::ArchiveTlsFileMissing:
    case MessageCode::ArchiveTlsKeyAccess:
    case MessageCode::ArchiveTlsNotOffered:
    case MessageCode::ArchiveTlsUntrusted:
    case MessageCode::ArchiveTlsWrongHost:
    case MessageCode::ArchiveTlsExpired:
    case MessageCode::ArchiveTlsClientRefused:
    case MessageCode::ArchiveTlsClientNeeded: {
        const QString words = Labels::message(e.message, e.args);
        return Language::current() == QLatin1String("en")
            ? words + QStringLiteral("\n\n") + e.detail
            : words;
    }
    default:
        break;
    }
    QString text;
    switch (e.code) {
    case ArchiveErrorCode::NotFound:
        text = tr("This test is not in the archive.");
        break;
    case ArchiveErrorCode::Conflict:
        text = tr("This test was replaced by a newer version or voided. Amend or void its "
                  "current version.");
        break;
    case ArchiveErrorCode::InvalidInput:
        text = tr("This test cannot be archived.");
        break;
    case ArchiveErrorCode::DiskFull:
        text = tr("The disk that holds the archive is full. Nothing was saved and the archive "
                  "is unchanged. Free some space and save again.");
        break;
    case ArchiveErrorCode::ReadOnly:
        text = tr("The archive cannot be written: its folder is read-only. Nothing was saved. "
                  "Choose another archive folder in Preferences, or ask for write access.");
        break;
    case ArchiveErrorCode::Busy:
        text = tr("Another program kept the archive locked. Nothing was saved; try again in a "
                  "moment.");
        break;
    case ArchiveErrorCode::Corrupt:
        text = tr("The archive database is damaged. Check it with 'brakelab-cli archive verify' "
                  "and restore it from a backup.");
        break;
    case ArchiveErrorCode::NotAnArchive:
        text = e.message == MessageCode::ArchiveServerNoArchive
            ? tr("The station server's database holds no BrakeLab archive, or the server has no "
                 "database of that name. Check the address in Preferences, or ask the station's "
                 "administrator to create the archive there.")
            : tr("The archive folder holds a file that is not a BrakeLab archive. Choose "
                 "another archive folder in Preferences.");
        break;
    case ArchiveErrorCode::NewerSchema:
        text = tr("The archive was made by a newer version of BrakeLab. Update BrakeLab to use "
                  "it.");
        break;
    case ArchiveErrorCode::StoreMismatch:
        text = tr("A file changed on the disk after it was read: its SHA-256 no longer matches. "
                  "It was not archived; open the log again.");
        break;
    case ArchiveErrorCode::PermissionDenied:
        text = tr("The archive server does not allow this to your login. Saving needs the role "
                  "of an operator, amending and voiding that of a supervisor; ask the station's "
                  "administrator.");
        break;
    case ArchiveErrorCode::PasswordNeeded:
        text = tr("The archive server needs the password of your login.");
        break;
    case ArchiveErrorCode::Duplicate:
        // The detail repeats it in English: the translated line is enough.
        return tr("These logs with this form are already archived as test %1. Nothing was "
                  "saved. A corrected test is saved as an amendment of test %1.")
            .arg(e.id);
    case ArchiveErrorCode::Io:
        text = tr("The archive could not be read or written.");
        break;
    }
    // The technical line (the file, the id): in an English interface the core's own, with the
    // database's words; in another language the words of its code, without the database's
    // (English) ones, or nothing where the error carries no code. brakelab-cli prints the core's
    // line in any case.
    const QString detail = detailText(e);
    if (detail.isEmpty())
        return text;
    return text + QStringLiteral("\n\n") + detail;
}

QString ArchiveMessages::detailText(const archive::ArchiveError &e)
{
    if (Language::current() == QLatin1String("en"))
        return e.detail;
    if (e.message != core::MessageCode::None)
        return Labels::message(e.message, e.args);
    return QString();
}

QString ArchiveMessages::refusalText(const archive::SyncRefusal &r)
{
    if (r.earlierRefused)
        return tr("Test %1 (version %2) was not uploaded: an earlier version of it was not.")
            .arg(r.localId)
            .arg(r.version);
    // The error's own sentence where its technical line is not shown (Duplicate, no code).
    QString why = detailText(r.error);
    if (why.isEmpty())
        why = errorText(r.error);
    if (r.version == 0)
        return tr("The void mark %1 was not uploaded: %2").arg(r.localId).arg(why);
    return tr("Test %1 (version %2) was not uploaded: %3").arg(r.localId).arg(r.version).arg(why);
}

} // namespace brakelab::ui
