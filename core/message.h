// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// What an Error says, as a stable code with its names and numbers (STYLE 4: core returns codes,
// the ui maps them to tr() text). The core renders the English text once (messageText), which
// Error::detail carries for the CLI, logs and JSON; the desktop application words the same code
// and arguments in the language of its interface (ui/labels.cpp, Labels::message).

#include <QString>
#include <QStringList>

namespace brakelab::core {

/// The messages of loading, decoding and evaluating a log. The arguments are listed per code
/// (args[0], args[1], ...); numbers are plain decimal text. The numbering is not stored anywhere
/// (files and JSON carry the English text); append new codes at the end.
enum class MessageCode {
    None, ///< no code: `detail` alone says what happened
    // Reading the file.
    FileNotOpened, ///< [0] path, [1] the system's words
    FileNotFound, ///< [0] path, [1] the system's words: there is no such file
    FileNotReadable, ///< [0] path, [1] the system's words: this user may not read it
    FileNotRead, ///< [0] path, [1] the system's words
    FileEmpty, ///< [0] path
    // BrakeLab run CSV (csv_run.h).
    CsvVersion, ///< [0] the version the file names
    CsvPedalLine, ///< [0] the line as written
    CsvOriginLine, ///< [0] the line as written
    CsvNoMagic, ///< the first line is not "# brakelab-run 1"
    CsvMissingColumn, ///< [0] column name
    CsvTimeBackwards, ///< [0] time s, [1] earlier time s, [2] line of the earlier time
    CsvNoHeader, ///< magic line, but no column header line
    CsvEmpty, ///< nothing but blank lines
    CsvNoDataRow, ///< a header, but no valid data row
    // Receiver streams (stream_decoder.h): a summary of what the bytes held follows the
    // code's own arguments, see StreamSummary below.
    StreamNotALog, ///< [0..] summary
    StreamNoPosition, ///< [0] epochs, [1..] summary
    // VBOX files (vbo_decoder.h).
    VboNoDataSection, ///< [0] lines read
    VboNoDataRow, ///< [0] rows rejected
    // Evaluation (brake_analysis.h).
    TooFewTimedEpochs, ///< fewer than two epochs with a time
    TooFewUsableEpochs, ///< fewer than two epochs with time, position and speed
    NoPedalEvent, ///< no brake-pedal event in the log (GB/T 44415-2024 5.4.2.4); [0..] the channels
                  ///< the log has (a trigger can start its runs instead, run_trigger.h)
    // The live recorder's journal (core/live/journal.h).
    JournalFolderNotCreated, ///< [0] folder
    JournalNotClosed, ///< [0] folder: it holds a journal that was not closed cleanly
    JournalExists, ///< [0] folder: it holds a recording already
    JournalFileNotCreated, ///< [0] file, [1] the system's words
    JournalNotMarked, ///< [0] index file that could not be written
    JournalWriteFailed, ///< [0] the system's words: the received bytes could not be written
    // A session file (core/report/session.h) and the form and settings of an archived test
    // (core/archive/archive_types.h). A key is named as written in the file ("form.wind_speed_ms",
    // "heavy_vehicle.axles[1].brake_force_n"); sources are counted from 0 as in the file.
    SessionNotJson, ///< [0] the JSON parser's words (the error carries the byte offset)
    SessionNoObject, ///< the file holds JSON, but no object
    SessionFormatKey, ///< its "format" is not "brakelab-session"
    SessionVersion, ///< [0] the file's version, [1] the newest version this build reads
    KeyNotDateTime, ///< [0] key: not an ISO 8601 date-time
    KeyNotNumberOrNull, ///< [0] key
    KeyNotNumber, ///< [0] key
    KeyNotWholeNumber, ///< [0] key: not a whole number >= 0
    KeyNotTrials, ///< [0] key, [1] least, [2] most: not 0 (adaptive) or a number of trials within
    KeyNotBool, ///< [0] key
    KeyNotText, ///< [0] key
    KeyNotObject, ///< [0] key
    KeyNotObjectOrNull, ///< [0] key
    KeyNotArray, ///< [0] key
    KeyNotOneOf, ///< [0] key, [1..] the values it may take
    KeyUnknown, ///< [0] the object, [1] the key it does not know
    KeyTooManyAxles, ///< [0] key, [1] the most axles
    KeyBaseIncomplete, ///< [0] key: needs lat_deg, lon_deg, height_m
    KeyBadBudget, ///< [0] key, [1] what the budget's reader said (English)
    SourceFormatUnknown, ///< [0] source index
    SourceEncodingUnknown, ///< [0] source index
    SourceDataCorrupt, ///< [0] source index
    SourceNoSha, ///< [0] source index
    SourceShaMismatch, ///< [0] source index
    SourceNoData, ///< [0] source index
    // The archive (core/archive, archive_error.h). "Technical" args: [i] what was being done,
    // [i+1] the database's own words (both English; the interface leaves them out).
    ArchiveInitNeedsServer, ///< archive init names no server
    ArchiveNoRolesInFolder, ///< roles asked of a folder archive
    ArchiveUnknownRole, ///< [0] role
    ArchiveNoLogin, ///< [0] server, [1] login
    ArchiveRoleNeeded, ///< [0] server, [1] login, [2] action, [3] role, [4] server's words
    ArchiveIsAFile, ///< [0] path, [1] database file name
    ArchiveFolderNotCreated, ///< [0] folder
    ArchiveFolderReadOnly, ///< [0] folder
    ArchiveNone, ///< [0] folder: no archive in it
    ArchiveNoSchemaVersion, ///< [0] database file
    ArchiveNotArchiveOrDamaged, ///< [0] database file, [1] the detail found (English)
    ArchiveNewerSchema, ///< [0] archive, [1] its schema, [2] this build's, [3] version
    ArchiveServerNotCreated, ///< [0] server
    ArchiveServerOldSchema, ///< [0] server, [1] its schema, [2] this build's
    ArchiveFolderHoldsNone, ///< [0] folder (opened read-only)
    ArchiveNeedsUpgrade, ///< [0] folder, [1] its schema, [2] this build's
    ArchiveForeignDatabase, ///< [0] database file
    ArchiveFileRole, ///< [0] file name, [1] role
    ArchiveNotFileName, ///< [0] name
    ArchiveFileNoSha, ///< [0] file name
    ArchiveNoLog, ///< a test without a log
    ArchiveLogsResults, ///< [0] logs, [1] results
    ArchiveFileNotRead, ///< [0] path, [1] the system's words
    ArchiveFileSize, ///< [0] file name, [1] bytes given, [2] bytes declared
    ArchiveFileChanged, ///< [0] file name
    ArchiveNoRecord, ///< [0] test id
    ArchiveOpenReadOnly, ///< [0] archive
    ArchiveNoTest, ///< [0] test id
    ArchiveReplacedAmend, ///< [0] test id, [1] the id that replaced it
    ArchiveVoidNotAmended, ///< [0] test id
    ArchiveVoidNeedsReason, ///< a void without a reason
    ArchiveReplacedVoid, ///< [0] test id, [1] the id that replaced it
    ArchiveVoidedOn, ///< [0] test id, [1] when, [2] by whom
    ArchiveContentNotJson, ///< [0] test id, [1] the JSON parser's words
    ArchiveMissingFile, ///< [0] archive, [1] file name, [2] SHA-256
    ArchiveFileMismatch, ///< [0] file name, [1] archive
    ArchiveNotCreated, ///< [0] folder
    ArchiveFileNotWritten, ///< [0] path, [1] the system's words
    ArchiveSyncDirection, ///< sync given the wrong kinds of archive
    ArchiveSyncReadOnly, ///< [0] folder
    ArchiveServerOtherContent, ///< [0] test id on the server
    ArchiveSyncNoPrevious, ///< the version an amendment replaces is not on the server
    ArchiveSyncNoVoided, ///< the test a void voids is not on the server
    ArchiveStoreDiskFull, ///< [0] path, [1] what failed (English)
    ArchiveStoreReadOnly, ///< [0] path, [1] what failed (English)
    ArchiveCannotWriteInto, ///< [0] folder, [1] the system's words
    ArchiveCannotMakeReadOnly, ///< [0] path, [1] the system's words
    ArchiveCannotStore, ///< [0] path, [1] the system's words (may be empty)
    ArchiveNotSha, ///< [0] the text given
    ArchiveStoreFolderNotCreated, ///< [0] folder
    ArchiveStoreChanged, ///< [0] path (empty: bytes in memory), [1] SHA-256
    ArchiveStoreMissing, ///< [0] path
    ArchiveStoreMismatch, ///< [0] path
    ArchiveDriverMissing, ///< [0] Qt driver, [1] Debian package
    ArchiveServerPassword, ///< [0] server, [1..2] technical
    ArchiveServerRefuses, ///< [0] server, [1] the server's words
    ArchiveServerBusy, ///< [0] server, [1..2] technical
    ArchiveServerFull, ///< [0] server, [1..2] technical
    ArchiveServerReadOnly, ///< [0] server, [1..2] technical
    ArchiveServerDamaged, ///< [0] server, [1..2] technical
    ArchiveServerNoArchive, ///< [0] server, [1..2] technical
    ArchiveServerUnreachable, ///< [0] server, [1..2] technical
    ArchiveServerError, ///< [0] server, [1..2] technical
    ArchiveDiskFull, ///< [0] folder, [1..2] technical
    ArchiveReadOnly, ///< [0] folder, [1..2] technical
    ArchiveLocked, ///< [0] folder, [1..2] technical
    ArchiveDamaged, ///< [0] database file, [1..2] technical
    ArchiveNotBrakeLab, ///< [0] database file, [1..2] technical
    ArchiveDatabaseError, ///< [0] database file, [1..2] technical
    ArchiveNoStatement, ///< [0] Qt driver
    ArchiveDatabaseReadOnly, ///< [0] database file
    ArchiveBadAddress, ///< [0] address, [1] why (English)
    ArchiveAddressPassword, ///< a server address holding a password
    // TLS to the station server (docs/archive.md, "The connection to the server"). [0] is the
    // server as shown (no password); [n..n+1] where named are the technical tail (what, words).
    ArchiveTlsRequired, ///< [0] server, [1] host, [2] the sslmode the address asks for ("" none)
    ArchiveAddressParameter, ///< [0] the parameter after '?' not taken, [1] why (English)
    ArchiveTlsFileMissing, ///< [0] parameter (sslrootcert, sslcert, sslkey), [1] path
    ArchiveTlsKeyAccess, ///< [0] the client key file, readable or writable by others
    ArchiveTlsNotOffered, ///< [0] server, [1..2] technical: the server offers no TLS
    ArchiveTlsUntrusted, ///< [0] server, [1] CA file, [2..3] technical: not signed by that CA
    ArchiveTlsWrongHost, ///< [0] server, [1] host name, [2..3] technical: certificate for another
    ArchiveTlsExpired, ///< [0] server, [1..2] technical: certificate expired or not yet valid
    ArchiveTlsClientRefused, ///< [0] server, [1] login, [2..3] technical: client certificate refused
    ArchiveTlsClientNeeded, ///< [0] server, [1] login, [2..3] technical: a certificate is required
    StationKeyNoSodium, ///< libsodium could not be initialised
    StationKeyExists, ///< [0] path
    StationKeyPubNotWritten, ///< [0] path of the key (".pub" follows)
    StationKeyNone, ///< [0] path
    StationKeyOtherOwner, ///< [0] path
    StationKeyOthersAccess, ///< [0] path
    StationKeyNotAKey, ///< [0] path
    StationKeyDamaged, ///< [0] path
    // The station key's passphrase (docs/archive.md, "The station key at rest").
    StationKeyPassphraseNeeded, ///< [0] path: protected, and no passphrase given
    StationKeyWrongPassphrase, ///< [0] path
    StationKeyUnprotected, ///< [0] path: stored without a passphrase (a notice)
    StationKeyPassphraseMismatch, ///< the two entries of a new passphrase differ
    StationKeyPassphraseTooShort, ///< [0] the fewest characters
    StationKeyAlreadyProtected, ///< [0] path
    // Evaluation: what a log without two usable epochs lacks (analyzeLog; instead of
    // TooFewUsableEpochs where the missing quantity is known). [0] epochs with a time.
    EpochsWithoutSpeed,    ///< [1] with a position, [2] with a speed, [3] format name
    EpochsWithoutPosition, ///< [1] with a position, [2] with a speed
    NmeaWithoutGga,        ///< [1] with a horizontal position and a speed (RMC), none with a height
    EpochsWithoutHeight,   ///< [1] with a horizontal position and a speed, none with a height
    // VBOX .vbb files (vbb_decoder.h): why decoding stopped, at the error's byte offset.
    VbbNotVbb,        ///< no "VBB" at the start
    VbbVersion,       ///< [0] the format version the file names
    VbbRecordTooLong, ///< [0] record type, [1] the longest record read
    VbbUnknownGroup,  ///< [0] channel group of a sample that no record defines
    VbbValueTypeSize, ///< [0] dictionary item, [1] value type of unknown size
    VbbDumpType,      ///< [0] value type of a binary dump
    VbbRecordType,    ///< [0] record type not known
    VbbGroupChannel,  ///< [0] channel group, [1] channel no definition defines
    VbbChannelType,   ///< [0] channel, [1] value type a sample cannot hold
    VbbGroupEmpty,    ///< [0] channel group without channels
    VbbEndsInHeader,  ///< [0] bytes of the header there are
    VbbEndsInRecord,  ///< [0] record type, [1] bytes of it there are
    VbbNoSample,      ///< [0] samples of other channel groups, [1] samples rejected
    // Warnings of decoding and evaluating a log (Warning::message). The Reject* codes are a
    // message that a decoder rejected: [0] is always the protocol ("UBX", "SBF", ...).
    WarnProtocolNotDecoded, ///< [0] protocol
    WarnFrameRejected, ///< [0] protocol, [1] reason ("bad checksum", "no checksum", "truncated", "too long", "malformed"), [2] bytes
    WarnBytesSkipped, ///< [0] bytes
    WarnFramesIgnored, ///< [0] frames, [1] protocol, [2] the format read
    WarnFurtherWarnings, ///< [0] warnings
    RejectTooShort, ///< [0] protocol, [1] block, [2] bytes, [3] bytes at least
    RejectWrongLength, ///< [0] protocol, [1] message, [2] bytes, [3] bytes expected
    RejectSbfEventOffset, ///< [0] protocol, [1] offset s
    RejectBlockLength, ///< [0] protocol, [1] length field, [2] bytes of the block
    RejectFrameLength, ///< [0] protocol, [1] length field, [2] bytes of the frame
    RejectTimeStamp, ///< [0] protocol, [1] week, [2] ms of week
    RejectNovatelBody, ///< [0] protocol, [1] log, [2] message id, [3] bytes
    RejectNovatelMarkTime, ///< [0] protocol, [1] input, [2] week, [3] seconds, [4] offset s
    RejectMalformedHeader, ///< [0] protocol
    RejectBadCrc, ///< [0] protocol
    RejectTruncatedHeader, ///< [0] protocol
    RejectUbxItow, ///< [0] protocol, [1] message, [2] iTOW ms
    RejectUbxRelposned, ///< [0] protocol, [1] version, [2] payload bytes
    RejectUbxTm2Edge, ///< [0] protocol, [1] week, [2] ms, [3] ns
    RejectUbxTm2TimeBase, ///< [0] protocol
    RejectFrameTooShort, ///< [0] protocol, [1] bytes
    WarnSbfNoClockBias,
    WarnUbxEdgesMissed, ///< [0] input, [1] count before, [2] count, [3] edges missed
    WarnUbxTm2Utc, ///< [0] leap seconds assumed
    WarnUbxTm2ReceiverTime,
    WarnUbxNoDate,
    WarnNovatelMarkFromPos, ///< [0] input
    WarnNovatelMarkClock, ///< [0] input, [1] clock status
    WarnNovatelMarkTimePos, ///< [0] input, [1] ms
    WarnNovatelMarkPosTime, ///< [0] input, [1] ms
    WarnNovatelUnknownTime, ///< [0] protocol
    WarnNmeaDateJump, ///< [0] date yyyy-mm-dd
    WarnNmeaNoDate,
    WarnNmeaNoSeparation,
    WarnNmeaNoChecksum,
    WarnStationMoved, ///< [0] RTCM message number
    WarnCsvRowInvalid, ///< [0] column
    WarnCsvRowDuplicate, ///< [0] time s, [1] line of the same time
    WarnRowsSkipped, ///< [0] rows
    WarnVboxNoEventTime, ///< [0] format ("VBO", "VBB")
    WarnVboxEventTimeUnfit, ///< [0] format, [1] event time s, [2] longest s
    WarnVboHeaderDate,
    WarnVboColumns,
    WarnVboRowRejected, ///< [0] columns read, [1] columns named
    WarnFileNoDate, ///< [0] format ("VBO", "VBB")
    WarnVbbSampleRange,
    WarnPedalNoTime,
    WarnPedalInsideRun, ///< [0] event time s, [1] the run's pedal time s
    WarnEpochsSkipped, ///< [0] epochs
    // The trigger of the runs (core/analysis/run_trigger.h).
    TriggerSyntax,         ///< [0] the text: not pedal, CHANNEL>VALUE or decel>VALUE
    TriggerThreshold,      ///< [0] the text, [1] its threshold, not a number (decel: not > 0)
    TriggerChannelUnknown, ///< [0] the channel named, [1..] the channels the log has
    TriggerNoCrossing,     ///< [0] the trigger's text, [1] the highest value found (or "")
    // A receiver profile (core/formats/receiver_profile.h) that does not fit the log; the
    // error carries the line and byte offset.
    ProfileUnfitField, ///< [0] sentence tag, [1] field number, [2] what it should hold, [3] text
    ProfileNoSentence, ///< [0] profile name, [1] its tags
    // The instrument register and the preparation answers (core/model/instruments.h).
    KeyNotDate, ///< [0] key: not a date YYYY-MM-DD
    KeyMissing, ///< [0] the object, [1] the key it must have
    KeyTooLong, ///< [0] key, [1] the most characters
    RegisterNotJson, ///< [0] the JSON parser's words (the error carries the byte offset)
    RegisterNoList, ///< the file holds no object with an "instruments" list
    RegisterTooMany, ///< [0] the most instruments
    RegisterDuplicateSerial, ///< [0] serial held by two instruments in service
    // Limits of what is read (docs/archive.md, "Limits").
    FileTooLarge, ///< [0] file, [1] the most bytes, [2] its bytes
    NotUtf8, ///< [0] file, [1] byte offset of the first sequence that is not UTF-8
    FieldTooLong, ///< [0] field, [1] the most characters, [2] its characters
};

/// Number of MessageCode values (None included), for code that walks all of them.
inline constexpr int kMessageCodeCount = int(MessageCode::FieldTooLong) + 1;

/// The layout of a stream decoder's summary inside an Error's args (from `first` on):
/// [first] bytes, [first+1] messages rejected, [first+2] bytes unrecognised, [first+3] frames of
/// a protocol this build does not decode, [first+4] frames of other protocols ignored,
/// [first+5] the format those were ignored for, then pairs of protocol name and frames.
struct StreamSummary {
    qint64 bytes = 0;
    qint64 rejected = 0;
    qint64 unrecognisedBytes = 0;
    qint64 unsupportedFrames = 0;
    qint64 ignoredFrames = 0;
    QString format;
    QList<QPair<QString, qint64>> frames; ///< protocol name ("NMEA", "UBX", ...), frames

    QStringList toArgs() const;
    static StreamSummary fromArgs(const QStringList &args, int first);
};

/// A number as QString::arg(double) writes it (shortest 'g'), for a message's arguments, so that
/// the English text stays what it was when the number was formatted in place.
inline QString argNumber(double v) { return QStringLiteral("%1").arg(v); }

/// The English text of a message, as Error::detail carries it; empty for MessageCode::None.
QString messageText(MessageCode code, const QStringList &args);

} // namespace brakelab::core
