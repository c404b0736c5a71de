// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/message.h"

namespace brakelab::core {

namespace {

QString arg(const QStringList &args, int i)
{
    return i < args.size() ? args.at(i) : QString();
}

/// "a or b", "a, b or c".
QString orList(const QStringList &values)
{
    if (values.size() < 2)
        return values.join(QString());
    return values.mid(0, values.size() - 1).join(QStringLiteral(", ")) + QStringLiteral(" or ")
        + values.last();
}

/// The technical tail of an archive message: " (what: the database's words)".
QString technical(const QStringList &a, int i)
{
    return QStringLiteral(" (%1: %2)").arg(arg(a, i), arg(a, i + 1));
}

QString summaryText(const StreamSummary &s)
{
    QStringList parts;
    for (const auto &[name, n] : s.frames)
        parts << QStringLiteral("%1 %2").arg(n).arg(name);
    QString t = QStringLiteral("%1 bytes: ").arg(s.bytes);
    t += parts.isEmpty() ? QStringLiteral("no receiver messages") : parts.join(QStringLiteral(", "));
    t += QStringLiteral("; %1 rejected, %2 bytes unrecognised").arg(s.rejected).arg(s.unrecognisedBytes);
    if (s.unsupportedFrames > 0)
        t += QStringLiteral(", %1 frames of an undecoded protocol").arg(s.unsupportedFrames);
    if (s.ignoredFrames > 0)
        t += QStringLiteral(", %1 frames of other protocols ignored (format %2)")
                 .arg(s.ignoredFrames)
                 .arg(s.format);
    return t;
}

} // namespace

QStringList StreamSummary::toArgs() const
{
    QStringList a{QString::number(bytes),
                  QString::number(rejected),
                  QString::number(unrecognisedBytes),
                  QString::number(unsupportedFrames),
                  QString::number(ignoredFrames),
                  format};
    for (const auto &[name, n] : frames)
        a << name << QString::number(n);
    return a;
}

StreamSummary StreamSummary::fromArgs(const QStringList &args, int first)
{
    StreamSummary s;
    s.bytes = arg(args, first).toLongLong();
    s.rejected = arg(args, first + 1).toLongLong();
    s.unrecognisedBytes = arg(args, first + 2).toLongLong();
    s.unsupportedFrames = arg(args, first + 3).toLongLong();
    s.ignoredFrames = arg(args, first + 4).toLongLong();
    s.format = arg(args, first + 5);
    for (int i = first + 6; i + 1 < args.size(); i += 2)
        s.frames.append({args.at(i), args.at(i + 1).toLongLong()});
    return s;
}

QString messageText(MessageCode code, const QStringList &a)
{
    switch (code) {
    case MessageCode::None:
        break;
    case MessageCode::FileNotOpened:
    case MessageCode::FileNotFound:
    case MessageCode::FileNotReadable:
        return QStringLiteral("cannot open %1: %2").arg(arg(a, 0), arg(a, 1));
    case MessageCode::FileNotRead:
        return QStringLiteral("cannot read %1: %2").arg(arg(a, 0), arg(a, 1));
    case MessageCode::FileEmpty:
        return QStringLiteral("%1 is empty").arg(arg(a, 0));
    case MessageCode::CsvVersion:
        return QStringLiteral("unsupported run CSV version '%1' (this BrakeLab reads version 1)")
            .arg(arg(a, 0));
    case MessageCode::CsvPedalLine:
        return QStringLiteral("pedal event line without a valid time: '%1'").arg(arg(a, 0));
    case MessageCode::CsvOriginLine:
        return QStringLiteral("origin line needs LAT,LON,HEIGHT: '%1'").arg(arg(a, 0));
    case MessageCode::CsvNoMagic:
        return QStringLiteral("not a BrakeLab run CSV: the first line must be '# brakelab-run 1'");
    case MessageCode::CsvMissingColumn:
        return QStringLiteral("the header lacks the column '%1'").arg(arg(a, 0));
    case MessageCode::CsvTimeBackwards:
        return QStringLiteral("time goes backwards: %1 s after %2 s (line %3)")
            .arg(arg(a, 0), arg(a, 1), arg(a, 2));
    case MessageCode::CsvNoHeader:
        return QStringLiteral("the run CSV has no column header line");
    case MessageCode::CsvEmpty:
        return QStringLiteral("not a BrakeLab run CSV (empty file)");
    case MessageCode::CsvNoDataRow:
        return QStringLiteral("the run CSV holds no valid data row");
    case MessageCode::StreamNotALog:
        return QStringLiteral("not a receiver log BrakeLab understands (%1)")
            .arg(summaryText(StreamSummary::fromArgs(a, 0)));
    case MessageCode::StreamNoPosition:
        return QStringLiteral("no epoch with a position or speed (%1 epochs; %2)")
            .arg(arg(a, 0), summaryText(StreamSummary::fromArgs(a, 1)));
    case MessageCode::VboNoDataSection:
        return QStringLiteral("not a VBO file: no [data] section in %1 lines").arg(arg(a, 0));
    case MessageCode::VboNoDataRow:
        return QStringLiteral("VBO file has no readable data row (%1 rows rejected)").arg(arg(a, 0));
    case MessageCode::TooFewTimedEpochs:
        return QStringLiteral("the log holds fewer than two epochs with a time");
    case MessageCode::TooFewUsableEpochs:
        return QStringLiteral("the log holds fewer than two epochs with time, position and speed");
    case MessageCode::NoPedalEvent:
        return QStringLiteral("the log holds no brake-pedal event: connect the pedal switch to the "
                              "receiver's event input (GB/T 44415-2024 5.4.2.4). To evaluate this "
                              "log anyway, start the runs with --trigger CHANNEL>VALUE (%1) or "
                              "--trigger decel>VALUE (the deceleration in m/s^2); such runs are "
                              "listed as a deviation")
            .arg(a.isEmpty() ? QStringLiteral("the log has no further channel")
                             : QStringLiteral("channels in the log: ") + a.join(QStringLiteral(", ")));
    case MessageCode::JournalFolderNotCreated:
        return QStringLiteral("cannot create folder %1").arg(arg(a, 0));
    case MessageCode::JournalNotClosed:
        return QStringLiteral("%1 holds a journal that was not closed cleanly; recover it "
                              "(brakelab-cli record --recover %1) or record into another folder")
            .arg(arg(a, 0));
    case MessageCode::JournalExists:
        return QStringLiteral("%1 already holds a recording; record into another folder")
            .arg(arg(a, 0));
    case MessageCode::JournalFileNotCreated:
        return QStringLiteral("cannot create %1: %2").arg(arg(a, 0), arg(a, 1));
    case MessageCode::JournalNotMarked:
        return QStringLiteral("cannot write %1").arg(arg(a, 0));
    case MessageCode::JournalWriteFailed:
        return QStringLiteral("journal write failed: %1").arg(arg(a, 0));
    case MessageCode::SessionNotJson:
        return QStringLiteral("not JSON: %1").arg(arg(a, 0));
    case MessageCode::SessionNoObject:
        return QStringLiteral("not a BrakeLab session (no JSON object)");
    case MessageCode::SessionFormatKey:
        return QStringLiteral("not a BrakeLab session (format key)");
    case MessageCode::SessionVersion:
        return QStringLiteral("session file version %1 is not supported").arg(arg(a, 0));
    case MessageCode::KeyNotDateTime:
        return QStringLiteral("%1 is not an ISO 8601 date-time").arg(arg(a, 0));
    case MessageCode::KeyNotNumberOrNull:
        return QStringLiteral("%1 must be a number or null").arg(arg(a, 0));
    case MessageCode::KeyNotNumber:
        return QStringLiteral("%1 must be a number").arg(arg(a, 0));
    case MessageCode::KeyNotWholeNumber:
        return QStringLiteral("%1 must be a whole number >= 0").arg(arg(a, 0));
    case MessageCode::KeyNotTrials:
        return QStringLiteral("%1 must be 0 (adaptive) or a whole number from %2 to %3")
            .arg(arg(a, 0), arg(a, 1), arg(a, 2));
    case MessageCode::KeyNotBool:
        return QStringLiteral("%1 must be true or false").arg(arg(a, 0));
    case MessageCode::KeyNotText:
        return QStringLiteral("%1 must be text").arg(arg(a, 0));
    case MessageCode::KeyNotObject:
        return QStringLiteral("%1 must be an object").arg(arg(a, 0));
    case MessageCode::KeyNotObjectOrNull:
        return QStringLiteral("%1 must be an object or null").arg(arg(a, 0));
    case MessageCode::KeyNotArray:
        return QStringLiteral("%1 must be an array").arg(arg(a, 0));
    case MessageCode::KeyNotOneOf:
        return QStringLiteral("%1 must be %2").arg(arg(a, 0), orList(a.mid(1)));
    case MessageCode::KeyUnknown:
        return QStringLiteral("%1: unknown key '%2'").arg(arg(a, 0), arg(a, 1));
    case MessageCode::KeyTooManyAxles:
        return QStringLiteral("%1: at most %2 axles").arg(arg(a, 0), arg(a, 1));
    case MessageCode::KeyBaseIncomplete:
        return QStringLiteral("%1 needs lat_deg, lon_deg, height_m").arg(arg(a, 0));
    case MessageCode::KeyBadBudget:
        return QStringLiteral("%1: %2").arg(arg(a, 0), arg(a, 1));
    case MessageCode::SourceFormatUnknown:
        return QStringLiteral("sources[%1].format is unknown").arg(arg(a, 0));
    case MessageCode::SourceEncodingUnknown:
        return QStringLiteral("sources[%1].data.encoding is unknown").arg(arg(a, 0));
    case MessageCode::SourceDataCorrupt:
        return QStringLiteral("sources[%1].data is corrupt").arg(arg(a, 0));
    case MessageCode::SourceNoSha:
        return QStringLiteral("sources[%1].sha256 is missing").arg(arg(a, 0));
    case MessageCode::SourceShaMismatch:
        return QStringLiteral("sources[%1]: the embedded data do not match their SHA-256")
            .arg(arg(a, 0));
    case MessageCode::SourceNoData:
        return QStringLiteral("sources[%1] has neither data nor a path").arg(arg(a, 0));
    case MessageCode::ArchiveInitNeedsServer:
        return QStringLiteral("archive init is for an archive server "
                              "(postgresql://USER@HOST[:PORT]/DBNAME); a folder archive is "
                              "created by its first save");
    case MessageCode::ArchiveNoRolesInFolder:
        return QStringLiteral("roles are held by an archive server; a folder archive has none");
    case MessageCode::ArchiveUnknownRole:
        return QStringLiteral("unknown role '%1': operator, supervisor or auditor").arg(arg(a, 0));
    case MessageCode::ArchiveNoLogin:
        return QStringLiteral("the server %1 has no login '%2': its administrator creates "
                              "it first (createuser %2)")
            .arg(arg(a, 0), arg(a, 1));
    case MessageCode::ArchiveRoleNeeded:
        return QStringLiteral("the archive server %1 does not let the login %2 %3: that needs the "
                              "role %4 (%5)")
            .arg(arg(a, 0), arg(a, 1), arg(a, 2), arg(a, 3), arg(a, 4));
    case MessageCode::ArchiveIsAFile:
        return QStringLiteral("%1 is a file; an archive is a folder holding %2")
            .arg(arg(a, 0), arg(a, 1));
    case MessageCode::ArchiveFolderNotCreated:
        return QStringLiteral("cannot create the archive folder %1").arg(arg(a, 0));
    case MessageCode::ArchiveFolderReadOnly:
        return QStringLiteral("the archive folder %1 is read-only: tests cannot be saved there")
            .arg(arg(a, 0));
    case MessageCode::ArchiveNone:
        return QStringLiteral("no archive in %1").arg(arg(a, 0));
    case MessageCode::ArchiveNoSchemaVersion:
        return QStringLiteral("%1 has no valid schema version").arg(arg(a, 0));
    case MessageCode::ArchiveNotArchiveOrDamaged:
        return QStringLiteral("%1 is not a BrakeLab archive or is damaged (%2)")
            .arg(arg(a, 0), arg(a, 1));
    case MessageCode::ArchiveNewerSchema:
        return QStringLiteral("the archive %1 was made by a newer BrakeLab (schema version "
                              "%2; this BrakeLab %4 knows up to %3)")
            .arg(arg(a, 0), arg(a, 1), arg(a, 2), arg(a, 3));
    case MessageCode::ArchiveServerNotCreated:
        return QStringLiteral("the database %1 holds no BrakeLab archive yet: its administrator "
                              "creates it with 'brakelab-cli archive init --db %1'")
            .arg(arg(a, 0));
    case MessageCode::ArchiveServerOldSchema:
        return QStringLiteral("the archive %1 has schema version %2: its administrator upgrades "
                              "it to %3 with 'brakelab-cli archive init --db %1'")
            .arg(arg(a, 0), arg(a, 1), arg(a, 2));
    case MessageCode::ArchiveFolderHoldsNone:
        return QStringLiteral("%1 holds no archive").arg(arg(a, 0));
    case MessageCode::ArchiveNeedsUpgrade:
        return QStringLiteral("the archive %1 has schema version %2 and must be upgraded to %3, "
                              "which needs write access")
            .arg(arg(a, 0), arg(a, 1), arg(a, 2));
    case MessageCode::ArchiveForeignDatabase:
        return QStringLiteral("%1 is a database but not a BrakeLab archive").arg(arg(a, 0));
    case MessageCode::ArchiveFileRole:
        return QStringLiteral("file %1 has an unknown role '%2'").arg(arg(a, 0), arg(a, 1));
    case MessageCode::ArchiveNotFileName:
        return QStringLiteral("'%1' is not a file name").arg(arg(a, 0));
    case MessageCode::ArchiveFileNoSha:
        return QStringLiteral("file %1 has no SHA-256").arg(arg(a, 0));
    case MessageCode::ArchiveNoLog:
        return QStringLiteral("a test needs at least one log");
    case MessageCode::ArchiveLogsResults:
        return QStringLiteral("%1 logs but %2 results").arg(arg(a, 0), arg(a, 1));
    case MessageCode::ArchiveFileNotRead:
        return QStringLiteral("cannot read %1: %2").arg(arg(a, 0), arg(a, 1));
    case MessageCode::ArchiveFileSize:
        return QStringLiteral("file %1: %2 bytes given, %3 declared")
            .arg(arg(a, 0), arg(a, 1), arg(a, 2));
    case MessageCode::ArchiveFileChanged:
        return QStringLiteral("file %1 changed since it was read: its SHA-256 differs")
            .arg(arg(a, 0));
    case MessageCode::ArchiveNoRecord:
        return QStringLiteral("test %1 holds no printed record").arg(arg(a, 0));
    case MessageCode::ArchiveOpenReadOnly:
        return QStringLiteral("the archive %1 is open read-only").arg(arg(a, 0));
    case MessageCode::ArchiveNoTest:
        return QStringLiteral("the archive has no test %1").arg(arg(a, 0));
    case MessageCode::ArchiveReplacedAmend:
        return QStringLiteral("test %1 was replaced by %2: amend %2").arg(arg(a, 0), arg(a, 1));
    case MessageCode::ArchiveVoidNotAmended:
        return QStringLiteral("test %1 is void and cannot be amended").arg(arg(a, 0));
    case MessageCode::ArchiveVoidNeedsReason:
        return QStringLiteral("a test is voided with a reason");
    case MessageCode::ArchiveReplacedVoid:
        return QStringLiteral("test %1 was replaced by %2: void %2").arg(arg(a, 0), arg(a, 1));
    case MessageCode::ArchiveVoidedOn:
        return QStringLiteral("test %1 was voided on %2 by %3")
            .arg(arg(a, 0), arg(a, 1), arg(a, 2));
    case MessageCode::ArchiveContentNotJson:
        return QStringLiteral("test %1: its content is not JSON (%2)").arg(arg(a, 0), arg(a, 1));
    case MessageCode::ArchiveMissingFile:
        return QStringLiteral("the archive %1 does not hold the file %2 (%3)")
            .arg(arg(a, 0), arg(a, 1), arg(a, 2));
    case MessageCode::ArchiveFileMismatch:
        return QStringLiteral("the file %1 in the archive %2 does not match its SHA-256")
            .arg(arg(a, 0), arg(a, 1));
    case MessageCode::ArchiveNotCreated:
        return QStringLiteral("cannot create %1").arg(arg(a, 0));
    case MessageCode::ArchiveFileNotWritten:
        return QStringLiteral("cannot write %1: %2").arg(arg(a, 0), arg(a, 1));
    case MessageCode::ArchiveSyncDirection:
        return QStringLiteral("sync uploads a folder archive (--from) to an archive server "
                              "(--db postgresql://USER@HOST[:PORT]/DBNAME)");
    case MessageCode::ArchiveSyncReadOnly:
        return QStringLiteral("the archive %1 is read-only: its tests cannot be marked as synced")
            .arg(arg(a, 0));
    case MessageCode::ArchiveServerOtherContent:
        return QStringLiteral("the server holds test %1 with other content").arg(arg(a, 0));
    case MessageCode::ArchiveSyncNoPrevious:
        return QStringLiteral("the version it replaces is not on the server");
    case MessageCode::ArchiveSyncNoVoided:
        return QStringLiteral("the test it voids is not on the server");
    case MessageCode::ArchiveStoreDiskFull:
        return QStringLiteral("the disk of the archive is full; nothing was saved (%1)")
            .arg(arg(a, 1));
    case MessageCode::ArchiveStoreReadOnly:
        return QStringLiteral("the archive's store cannot be written (read-only); nothing was "
                              "saved (%1)")
            .arg(arg(a, 1));
    case MessageCode::ArchiveCannotWriteInto:
        return QStringLiteral("cannot write into %1: %2").arg(arg(a, 0), arg(a, 1));
    case MessageCode::ArchiveCannotMakeReadOnly:
        return QStringLiteral("cannot make %1 read-only: %2").arg(arg(a, 0), arg(a, 1));
    case MessageCode::ArchiveCannotStore:
        if (arg(a, 1).isEmpty())
            return QStringLiteral("cannot store %1").arg(arg(a, 0));
        return QStringLiteral("cannot store %1: %2").arg(arg(a, 0), arg(a, 1));
    case MessageCode::ArchiveNotSha:
        return QStringLiteral("'%1' is not a SHA-256").arg(arg(a, 0));
    case MessageCode::ArchiveStoreFolderNotCreated:
        return QStringLiteral("cannot create the store folder %1").arg(arg(a, 0));
    case MessageCode::ArchiveStoreChanged:
        return QStringLiteral("%1 changed since it was read: its SHA-256 is no longer %2")
            .arg(arg(a, 0).isEmpty() ? QStringLiteral("the data") : arg(a, 0), arg(a, 1));
    case MessageCode::ArchiveStoreMissing:
        return QStringLiteral("the store has no file %1 (missing)").arg(arg(a, 0));
    case MessageCode::ArchiveStoreMismatch:
        return QStringLiteral("%1 does not match its SHA-256 (changed)").arg(arg(a, 0));
    case MessageCode::ArchiveDriverMissing:
        return QStringLiteral("the Qt database driver %1 is not installed (Debian: %2)")
            .arg(arg(a, 0), arg(a, 1));
    case MessageCode::ArchiveServerPassword:
        return QStringLiteral("the archive server %1 did not accept the login without its "
                              "password (put it in ~/.pgpass or PGPASSWORD)%2")
            .arg(arg(a, 0), technical(a, 1));
    case MessageCode::ArchiveServerRefuses:
        return QStringLiteral("the archive server %1 refuses this: %2").arg(arg(a, 0), arg(a, 1));
    case MessageCode::ArchiveServerBusy:
        return QStringLiteral("the archive server %1 stayed busy with other saves; nothing was "
                              "saved%2")
            .arg(arg(a, 0), technical(a, 1));
    case MessageCode::ArchiveServerFull:
        return QStringLiteral("the disk of the archive server %1 is full; nothing was saved%2")
            .arg(arg(a, 0), technical(a, 1));
    case MessageCode::ArchiveServerReadOnly:
        return QStringLiteral("the archive on %1 is open read-only; nothing was saved%2")
            .arg(arg(a, 0), technical(a, 1));
    case MessageCode::ArchiveServerDamaged:
        return QStringLiteral("the archive server %1 reports damaged data%2")
            .arg(arg(a, 0), technical(a, 1));
    case MessageCode::ArchiveServerNoArchive:
        return QStringLiteral("%1 holds no BrakeLab archive%2").arg(arg(a, 0), technical(a, 1));
    case MessageCode::ArchiveServerUnreachable:
        return QStringLiteral("cannot reach the archive server %1%2")
            .arg(arg(a, 0), technical(a, 1));
    case MessageCode::ArchiveServerError:
        return QStringLiteral("the archive server %1: %2: %3").arg(arg(a, 0), arg(a, 1), arg(a, 2));
    case MessageCode::ArchiveDiskFull:
        return QStringLiteral("the disk of the archive %1 is full; nothing was saved%2")
            .arg(arg(a, 0), technical(a, 1));
    case MessageCode::ArchiveReadOnly:
        return QStringLiteral("the archive %1 cannot be written (read-only); nothing was saved%2")
            .arg(arg(a, 0), technical(a, 1));
    case MessageCode::ArchiveLocked:
        return QStringLiteral("the archive %1 stayed locked by another program; nothing was "
                              "saved%2")
            .arg(arg(a, 0), technical(a, 1));
    case MessageCode::ArchiveDamaged:
        return QStringLiteral("the archive database %1 is damaged%2")
            .arg(arg(a, 0), technical(a, 1));
    case MessageCode::ArchiveNotBrakeLab:
        return QStringLiteral("%1 is not a BrakeLab archive%2").arg(arg(a, 0), technical(a, 1));
    case MessageCode::ArchiveDatabaseError:
        return QStringLiteral("%1: %2").arg(arg(a, 1), arg(a, 2));
    case MessageCode::ArchiveNoStatement:
        return QStringLiteral("statement not defined for %1").arg(arg(a, 0));
    case MessageCode::ArchiveDatabaseReadOnly:
        return QStringLiteral("%1 is open read-only").arg(arg(a, 0));
    case MessageCode::ArchiveBadAddress:
        return QStringLiteral("'%1' is not an archive server address (%2); the form is "
                              "postgresql://USER@HOST[:PORT]/DBNAME")
            .arg(arg(a, 0), arg(a, 1));
    case MessageCode::ArchiveAddressPassword:
        return QStringLiteral("the archive server address must not hold the password: put it in "
                              "~/.pgpass (or PGPASSWORD), or let the desktop application ask for "
                              "it");
    case MessageCode::ArchiveTlsRequired:
        return QStringLiteral("%1: the connection must be encrypted and the server verified "
                              "(a server on another machine is reached no other way): add ?sslmode=verify-full&sslrootcert=FILE "
                              "(the station's CA certificate) to the address%2 (docs/archive.md, "
                              "\"The connection to the server\")")
            .arg(arg(a, 0),
                 arg(a, 2).isEmpty() ? QString()
                                     : QStringLiteral("; sslmode=%1 does not verify %2")
                                           .arg(arg(a, 2), arg(a, 1)));
    case MessageCode::ArchiveAddressParameter:
        return QStringLiteral("the server address parameter '%1' is not taken (%2)")
            .arg(arg(a, 0), arg(a, 1));
    case MessageCode::ArchiveTlsFileMissing:
        return QStringLiteral("%1: cannot read %2").arg(arg(a, 0), arg(a, 1));
    case MessageCode::ArchiveTlsKeyAccess:
        return QStringLiteral("the client key %1 can be read or changed by other users: make it "
                              "readable by its owner only (chmod 600 %1)")
            .arg(arg(a, 0));
    case MessageCode::ArchiveTlsNotOffered:
        return QStringLiteral("the archive server %1 offers no encrypted connection%2")
            .arg(arg(a, 0), technical(a, 1));
    case MessageCode::ArchiveTlsUntrusted:
        return QStringLiteral("the archive server %1 is refused: its certificate is not signed by "
                              "the station's CA %2%3")
            .arg(arg(a, 0), arg(a, 1), technical(a, 2));
    case MessageCode::ArchiveTlsWrongHost:
        return QStringLiteral("the archive server %1 is refused: its certificate is not for the "
                              "host name %2%3")
            .arg(arg(a, 0), arg(a, 1), technical(a, 2));
    case MessageCode::ArchiveTlsExpired:
        return QStringLiteral("the archive server %1 is refused: its certificate has expired or is "
                              "not valid yet%2")
            .arg(arg(a, 0), technical(a, 1));
    case MessageCode::ArchiveTlsClientRefused:
        return QStringLiteral("the archive server %1 refuses the client certificate of %2%3")
            .arg(arg(a, 0), arg(a, 1), technical(a, 2));
    case MessageCode::ArchiveTlsClientNeeded:
        return QStringLiteral("the archive server %1 asks %2 for a client certificate "
                              "(sslcert and sslkey)%3")
            .arg(arg(a, 0), arg(a, 1), technical(a, 2));
    case MessageCode::StationKeyNoSodium:
        return QStringLiteral("libsodium could not be initialised");
    case MessageCode::StationKeyExists:
        return QStringLiteral("%1 exists already: a station key is never overwritten")
            .arg(arg(a, 0));
    case MessageCode::StationKeyPubNotWritten:
        return QStringLiteral("cannot write %1.pub").arg(arg(a, 0));
    case MessageCode::StationKeyNone:
        return QStringLiteral("no station key %1").arg(arg(a, 0));
    case MessageCode::StationKeyOtherOwner:
        return QStringLiteral("the station key %1 belongs to another user: it is used only by its "
                              "owner")
            .arg(arg(a, 0));
    case MessageCode::StationKeyOthersAccess:
        return QStringLiteral("the station key %1 can be read or changed by other users: make it "
                              "readable by its owner only (chmod 600 %1)")
            .arg(arg(a, 0));
    case MessageCode::StationKeyNotAKey:
        return QStringLiteral("%1 is not a BrakeLab station key (make one with brakelab-cli "
                              "keygen -o FILE)")
            .arg(arg(a, 0));
    case MessageCode::StationKeyDamaged:
        return QStringLiteral("the station key %1 is damaged: its parts do not match (restore "
                              "it from its backup)")
            .arg(arg(a, 0));
    case MessageCode::StationKeyPassphraseNeeded:
        return QStringLiteral("the station key %1 is protected by a passphrase: enter it when "
                              "asked, or set BRAKELAB_KEY_PASSPHRASE")
            .arg(arg(a, 0));
    case MessageCode::StationKeyWrongPassphrase:
        return QStringLiteral("wrong passphrase for the station key %1").arg(arg(a, 0));
    case MessageCode::StationKeyUnprotected:
        return QStringLiteral("the station key %1 is stored without a passphrase: protect it with "
                              "brakelab-cli keygen --protect %1")
            .arg(arg(a, 0));
    case MessageCode::StationKeyPassphraseMismatch:
        return QStringLiteral("the two passphrases differ");
    case MessageCode::StationKeyPassphraseTooShort:
        return QStringLiteral("the passphrase must have at least %1 characters").arg(arg(a, 0));
    case MessageCode::StationKeyAlreadyProtected:
        return QStringLiteral("the station key %1 is protected already (change its passphrase "
                              "with brakelab-cli keygen --change-passphrase %1)")
            .arg(arg(a, 0));
    case MessageCode::EpochsWithoutSpeed: {
        const QString f = arg(a, 3);
        const QString source = f == QLatin1String("novatel") ? QStringLiteral(" (NovAtel BESTVEL)")
            : f == QLatin1String("nmea")                     ? QStringLiteral(" (NMEA RMC or VTG)")
            : f == QLatin1String("ubx")                      ? QStringLiteral(" (UBX NAV-PVT)")
                                                             : QString();
        return QStringLiteral("no speed: of %1 epochs with a time, %2 have a position but only %3 "
                              "a speed over ground%4; a braking run needs the receiver's Doppler "
                              "speed at every epoch. BrakeLab can still convert the positions to "
                              "a run CSV (brakelab-cli convert)")
            .arg(arg(a, 0), arg(a, 1), arg(a, 2), source);
    }
    case MessageCode::EpochsWithoutPosition:
        return QStringLiteral("no position: of %1 epochs with a time, only %2 have a position "
                              "(%3 have a speed); a braking run needs both at every epoch")
            .arg(arg(a, 0), arg(a, 1), arg(a, 2));
    case MessageCode::NmeaWithoutGga:
        return QStringLiteral("no GGA sentence: %2 of %1 epochs have RMC's time, position and "
                              "speed, but the fix quality (RTK fixed) and the height come from "
                              "GGA, which the log does not hold; record GGA with RMC. BrakeLab can "
                              "still convert the horizontal track to a run CSV (brakelab-cli "
                              "convert)")
            .arg(arg(a, 0), arg(a, 1));
    case MessageCode::ProfileUnfitField:
        return QStringLiteral("receiver profile: %1 field %2 should hold the %3 but holds '%4'")
            .arg(arg(a, 0), arg(a, 1), arg(a, 2), arg(a, 3));
    case MessageCode::ProfileNoSentence:
        return QStringLiteral("receiver profile '%1': the log holds no %2 sentence")
            .arg(arg(a, 0), arg(a, 1));
    case MessageCode::KeyNotDate:
        return QStringLiteral("%1 is not a date YYYY-MM-DD").arg(arg(a, 0));
    case MessageCode::KeyMissing:
        return QStringLiteral("%1: the key '%2' is missing").arg(arg(a, 0), arg(a, 1));
    case MessageCode::KeyTooLong:
        return QStringLiteral("%1 is longer than %2 characters").arg(arg(a, 0), arg(a, 1));
    case MessageCode::RegisterNotJson:
        return QStringLiteral("not an instrument register: %1").arg(arg(a, 0));
    case MessageCode::RegisterNoList:
        return QStringLiteral("not an instrument register: no object with an \"instruments\" "
                              "list");
    case MessageCode::RegisterTooMany:
        return QStringLiteral("the instrument register holds more than %1 instruments")
            .arg(arg(a, 0));
    case MessageCode::RegisterDuplicateSerial:
        return QStringLiteral("two instruments in service have the serial number %1")
            .arg(arg(a, 0));
    case MessageCode::FileTooLarge:
        return QStringLiteral("%1 is %3 bytes: the most taken is %2 bytes")
            .arg(arg(a, 0), arg(a, 1), arg(a, 2));
    case MessageCode::NotUtf8:
        return QStringLiteral("%1 is not UTF-8 text without NUL characters (at byte %2)")
            .arg(arg(a, 0), arg(a, 1));
    case MessageCode::FieldTooLong:
        return QStringLiteral("%1 has %3 characters: the most taken is %2")
            .arg(arg(a, 0), arg(a, 1), arg(a, 2));
    case MessageCode::EpochsWithoutHeight:
        return QStringLiteral("no height: %2 of %1 epochs have a time, a horizontal position and "
                              "a speed, but none has a height. BrakeLab can still convert the "
                              "horizontal track to a run CSV (brakelab-cli convert)")
            .arg(arg(a, 0), arg(a, 1));
    case MessageCode::VbbNotVbb:
        return QStringLiteral("not a VBOX .vbb file (no \"VBB\" at its start)");
    case MessageCode::VbbVersion:
        return QStringLiteral("VBB format version %1 is not known (1 and 2 are)").arg(arg(a, 0));
    case MessageCode::VbbRecordTooLong:
        return QStringLiteral("VBB record %1 holds a length beyond %2 bytes").arg(arg(a, 0), arg(a, 1));
    case MessageCode::VbbUnknownGroup:
        return QStringLiteral("VBB sample of channel group %1, which no channel group record defines").arg(arg(a, 0));
    case MessageCode::VbbValueTypeSize:
        return QStringLiteral("VBB dictionary item \"%1\" has value type %2, whose size is not known").arg(arg(a, 0), arg(a, 1));
    case MessageCode::VbbDumpType:
        return QStringLiteral("VBB binary dump of value type %1 (13 expected)").arg(arg(a, 0));
    case MessageCode::VbbRecordType:
        return QStringLiteral("VBB record type %1 is not known").arg(arg(a, 0));
    case MessageCode::VbbGroupChannel:
        return QStringLiteral("VBB channel group %1 names channel %2, which no channel definition defines").arg(arg(a, 0), arg(a, 1));
    case MessageCode::VbbChannelType:
        return QStringLiteral("VBB channel \"%1\" has value type %2, which a sample cannot hold").arg(arg(a, 0), arg(a, 1));
    case MessageCode::VbbGroupEmpty:
        return QStringLiteral("VBB channel group %1 has no channels").arg(arg(a, 0));
    case MessageCode::VbbEndsInHeader:
        return QStringLiteral("VBB file ends inside its header (%1 bytes)").arg(arg(a, 0));
    case MessageCode::VbbEndsInRecord:
        return QStringLiteral("VBB file ends inside a record (type %1, %2 bytes of it)").arg(arg(a, 0), arg(a, 1));
    case MessageCode::VbbNoSample:
        return QStringLiteral("VBB file holds no sample with time, latitude and longitude (%1 samples of other channel groups, %2 rejected)").arg(arg(a, 0), arg(a, 1));
    case MessageCode::WarnProtocolNotDecoded:
        return QStringLiteral("%1 messages are not decoded by this build; they are skipped").arg(arg(a, 0));
    case MessageCode::WarnFrameRejected:
        return QStringLiteral("%1 frame rejected: %2 (%3 bytes)").arg(arg(a, 0), arg(a, 1), arg(a, 2));
    case MessageCode::WarnBytesSkipped:
        return QStringLiteral("%1 unrecognised bytes skipped").arg(arg(a, 0));
    case MessageCode::WarnFramesIgnored:
        return QStringLiteral("%1 %2 frames ignored: format is %3").arg(arg(a, 0), arg(a, 1), arg(a, 2));
    case MessageCode::WarnFurtherWarnings:
        return QStringLiteral("%1 further warnings not listed").arg(arg(a, 0));
    case MessageCode::RejectTooShort:
        return QStringLiteral("%1 message rejected: %2 block of %3 bytes, at least %4 expected").arg(arg(a, 0), arg(a, 1), arg(a, 2), arg(a, 3));
    case MessageCode::RejectWrongLength:
        return QStringLiteral("%1 message rejected: %2 payload of %3 bytes, expected %4").arg(arg(a, 0), arg(a, 1), arg(a, 2), arg(a, 3));
    case MessageCode::RejectSbfEventOffset:
        return QStringLiteral("%1 message rejected: ExtEvent offset %2 s is implausible").arg(arg(a, 0), arg(a, 1));
    case MessageCode::RejectBlockLength:
        return QStringLiteral("%1 message rejected: length field %2 does not match the block of %3 bytes").arg(arg(a, 0), arg(a, 1), arg(a, 2));
    case MessageCode::RejectFrameLength:
        return QStringLiteral("%1 message rejected: length field %2 does not match the frame of %3 bytes").arg(arg(a, 0), arg(a, 1), arg(a, 2));
    case MessageCode::RejectTimeStamp:
        return QStringLiteral("%1 message rejected: time stamp week %2, %3 ms is implausible").arg(arg(a, 0), arg(a, 1), arg(a, 2));
    case MessageCode::RejectNovatelBody:
        return QStringLiteral("%1 message rejected: %2 (id %3): body of %4 bytes does not parse").arg(arg(a, 0), arg(a, 1), arg(a, 2), arg(a, 3));
    case MessageCode::RejectNovatelMarkTime:
        return QStringLiteral("%1 message rejected: MARK%2TIME at week %3, %4 s (offset %5 s) is implausible").arg(arg(a, 0), arg(a, 1), arg(a, 2), arg(a, 3), arg(a, 4));
    case MessageCode::RejectMalformedHeader:
        return QStringLiteral("%1 message rejected: malformed log header").arg(arg(a, 0));
    case MessageCode::RejectBadCrc:
        return QStringLiteral("%1 message rejected: bad CRC").arg(arg(a, 0));
    case MessageCode::RejectTruncatedHeader:
        return QStringLiteral("%1 message rejected: malformed or truncated log header").arg(arg(a, 0));
    case MessageCode::RejectUbxItow:
        return QStringLiteral("%1 message rejected: %2 iTOW %3 ms is beyond one week").arg(arg(a, 0), arg(a, 1), arg(a, 2));
    case MessageCode::RejectUbxRelposned:
        return QStringLiteral("%1 message rejected: NAV-RELPOSNED version %2 with %3 payload bytes (expected version 0 with 40 or version 1 with 64)").arg(arg(a, 0), arg(a, 1), arg(a, 2));
    case MessageCode::RejectUbxTm2Edge:
        return QStringLiteral("%1 message rejected: TIM-TM2 rising edge at week %2, %3 ms + %4 ns is implausible").arg(arg(a, 0), arg(a, 1), arg(a, 2), arg(a, 3));
    case MessageCode::RejectUbxTm2TimeBase:
        return QStringLiteral("%1 message rejected: TIM-TM2 with reserved time base 3").arg(arg(a, 0));
    case MessageCode::RejectFrameTooShort:
        return QStringLiteral("%1 message rejected: frame of %2 bytes is too short").arg(arg(a, 0), arg(a, 1));
    case MessageCode::WarnSbfNoClockBias:
        return QStringLiteral("SBF ExtEvent without a receiver clock bias (no PVT in the last 10 minutes): event taken in receiver time");
    case MessageCode::WarnUbxEdgesMissed:
        return QStringLiteral("UBX TIM-TM2 EXTINT%1: edge count jumped from %2 to %3, %4 rising edge(s) missed").arg(arg(a, 0), arg(a, 1), arg(a, 2), arg(a, 3));
    case MessageCode::WarnUbxTm2Utc:
        return QStringLiteral("UBX TIM-TM2 in UTC before the stream gave GPS-UTC: %1 s assumed").arg(arg(a, 0));
    case MessageCode::WarnUbxTm2ReceiverTime:
        return QStringLiteral("UBX TIM-TM2 time base is receiver time, taken as GPS time");
    case MessageCode::WarnUbxNoDate:
        return QStringLiteral("UBX stream without a GPS week or UTC date: times are GPS seconds of day");
    case MessageCode::WarnNovatelMarkFromPos:
        return QStringLiteral("NovAtel mark input %1: no MARK%1TIME in the stream, events taken from the MARK%1POS header times").arg(arg(a, 0));
    case MessageCode::WarnNovatelMarkClock:
        return QStringLiteral("NovAtel MARK%1TIME with clock status %2 (not VALID): event time may be off by the clock offset").arg(arg(a, 0), arg(a, 1));
    case MessageCode::WarnNovatelMarkTimePos:
        return QStringLiteral("NovAtel MARK%1TIME and MARK%1POS differ by %2 ms").arg(arg(a, 0), arg(a, 1));
    case MessageCode::WarnNovatelMarkPosTime:
        return QStringLiteral("NovAtel MARK%1POS and MARK%1TIME differ by %2 ms").arg(arg(a, 0), arg(a, 1));
    case MessageCode::WarnNovatelUnknownTime:
        return QStringLiteral("%1 logs with time status UNKNOWN skipped").arg(arg(a, 0));
    case MessageCode::WarnNmeaDateJump:
        return QStringLiteral("NMEA date %1 disagrees with the date of the earlier sentences; kept the first date").arg(arg(a, 0));
    case MessageCode::WarnNmeaNoDate:
        return QStringLiteral("NMEA stream has no date (no valid RMC/ZDA): times are GPS seconds of day");
    case MessageCode::WarnNmeaNoSeparation:
        return QStringLiteral("NMEA altitude without geoid separation: ellipsoidal height unknown, up left empty");
    case MessageCode::WarnNmeaNoChecksum:
        return QStringLiteral("NMEA sentences without checksum accepted");
    case MessageCode::WarnStationMoved:
        return QStringLiteral("RTCM3 %1: base station position changed; the first one is the ENU origin").arg(arg(a, 0));
    case MessageCode::WarnCsvRowInvalid:
        return QStringLiteral("row skipped: empty or invalid %1").arg(arg(a, 0));
    case MessageCode::WarnCsvRowDuplicate:
        return QStringLiteral("row skipped: duplicate time %1 s (also on line %2)").arg(arg(a, 0), arg(a, 1));
    case MessageCode::WarnRowsSkipped:
        return QStringLiteral("%1 rows skipped in all").arg(arg(a, 0));
    case MessageCode::WarnVboxNoEventTime:
        return QStringLiteral("%1 brake trigger without an event time: pedal event taken at the sample time").arg(arg(a, 0));
    case MessageCode::WarnVboxEventTimeUnfit:
        return QStringLiteral("%1 brake trigger event time %2 s does not fit (0 < t <= %3 s): pedal event taken at the sample time").arg(arg(a, 0), arg(a, 1), arg(a, 2));
    case MessageCode::WarnVboHeaderDate:
        return QStringLiteral("VBO header date is invalid");
    case MessageCode::WarnVboColumns:
        return QStringLiteral("VBO [column names] lack time/lat/long");
    case MessageCode::WarnVboRowRejected:
        return QStringLiteral("VBO row rejected: %1 of %2 columns, time/lat/long unreadable").arg(arg(a, 0), arg(a, 1));
    case MessageCode::WarnFileNoDate:
        return QStringLiteral("%1 file has no date: times are GPS seconds of day").arg(arg(a, 0));
    case MessageCode::WarnVbbSampleRange:
        return QStringLiteral("VBB sample rejected: time/latitude/longitude out of range");
    case MessageCode::WarnPedalNoTime:
        return QStringLiteral("pedal event without a valid time ignored");
    case MessageCode::WarnPedalInsideRun:
        return QStringLiteral("pedal event at %1 s ignored: it falls inside the run started at %2 s").arg(arg(a, 0), arg(a, 1));
    case MessageCode::WarnEpochsSkipped:
        return QStringLiteral("%1 epochs without time, position or speed, or out of time order, were not evaluated").arg(arg(a, 0));
    case MessageCode::TriggerSyntax:
        return QStringLiteral("trigger \"%1\" is not pedal, CHANNEL>VALUE or decel>VALUE (e.g. "
                              "Brake_Pressure_Front>2, decel>3)")
            .arg(arg(a, 0));
    case MessageCode::TriggerThreshold:
        return QStringLiteral("trigger \"%1\": the threshold \"%2\" is not a number (for "
                              "decel: a deceleration in m/s^2 greater than 0)")
            .arg(arg(a, 0), arg(a, 1));
    case MessageCode::TriggerChannelUnknown:
        return QStringLiteral("trigger channel \"%1\" is not in the log (%2)")
            .arg(arg(a, 0),
                 a.size() > 1 ? QStringLiteral("channels in the log: ")
                                    + a.mid(1).join(QStringLiteral(", "))
                              : QStringLiteral("the log has no further channel"));
    case MessageCode::TriggerNoCrossing:
        return QStringLiteral("trigger %1 found no run: the value never rises above the threshold "
                              "after being at or below it%2")
            .arg(arg(a, 0), arg(a, 1).isEmpty() ? QString()
                                                 : QStringLiteral(" (highest %1)").arg(arg(a, 1)));
    }
    return QString();
}

} // namespace brakelab::core
