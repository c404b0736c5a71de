// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The SQL of the archive, kept as data (STYLE 11): the schema as a list of migrations and every
// statement the archive runs, by id, for one database backend. The archive code never writes SQL
// text of its own; a second backend (a server database) is a second Dialect with the same ids.
// docs/archive.md describes the schema.

#include <QString>
#include <QStringList>

#include <array>
#include <vector>

namespace brakelab::archive {

/// Every statement the archive runs. Placeholders are positional (`?`), values are always bound.
enum class Stmt {
    // Opening
    HasMetaTable,      ///< one row, one column: > 0 when archive_meta exists
    CountObjects,      ///< tables, indexes, … of any kind in the database
    MetaGet,           ///< key -> value
    MetaPut,           ///< key, value (insert; the keys are written once, except the version)
    MetaSetVersion,    ///< value
    // Saving
    NextVersionId,     ///< the id the next version gets
    NextVoidId,
    LastChainEntry,    ///< seq, hash of the newest chain entry (no row: empty chain)
    InsertVersion,     ///< id, uuid, test_id, test_uuid, version, previous_id, created_utc,
                       ///< test_date, plate, vin, make_model, operator, site, station, verdict,
                       ///< runs, content, sha256
    InsertVersionFile, ///< version_id, position, role, name, sha256, size_bytes
    InsertVoid,        ///< id, uuid, version_id, created_utc, operator, reason, content, sha256
    InsertChain,       ///< seq, kind, ref_id, entry_sha256, prev_hash, hash
    // Reading
    VersionById,       ///< id -> id, uuid, test_id, test_uuid, version, previous_id, created_utc,
                       ///< content, sha256, saved_by, the content's compressed parts (NULL: none)
    VersionSuccessor,  ///< id -> id of the version that replaced it
    VoidOfVersion,     ///< version id -> id, created_utc, operator, reason
    VersionFiles,      ///< version id -> position, role, name, sha256, size_bytes
    TestHistory,       ///< test id -> id, version, created_utc, sha256 (oldest first)
    StoreFileKnown,    ///< sha256 -> count of references
    /// plate, vin, make_model, operator, site, station, plate again, sha256 -> ids of the
    /// versions with these form columns that hold the file (ascending)
    VersionsWithFile,
    // Verifying (each query in the snapshot of one read transaction)
    IntegrityCheck,    ///< rows of text: "ok" or the problems
    ChainPage,         ///< after seq, limit -> seq, kind, ref_id, entry_sha256, prev_hash, hash,
                       ///< the referenced row's sha256 (NULL: no such row)
    ChainHighWater,    ///< the largest chain seq ever issued (deleted newest rows show here)
    /// after id, limit -> per version: id, the content as bytes, sha256, the 13 index columns
    /// uuid, test_uuid, version, created_utc, test_date, plate, vin, make_model, operator, site,
    /// station, verdict, runs, then test_id, previous_id; the JSON array of the content's uuid,
    /// test_uuid, version, created_utc, meta, summary, files, previous; the previous row's id
    /// (NULL: missing), version, test_id, test_uuid, uuid, sha256; and the file rows (position,
    /// role, name, sha256, size_bytes joined by U+001F, rows by U+001E); the content's compressed
    /// parts (NULL: none).
    VersionVerifyPage,
    VoidContentPage,   ///< after id, limit -> id, content as bytes, sha256, version_id
    OrphanFileRows,    ///< version ids of file rows without their version
    VoidMismatches,    ///< void id, version id, the voided version's id (NULL: missing)
    UnchainedVersions, ///< ids of versions no chain entry names
    UnchainedVoids,
    DistinctStoreFiles, ///< sha256, max and min size_bytes, one referencing version id, name
    GuardTriggers,     ///< names of the triggers that keep the tables append-only
    CountVersions,
    SearchCount,       ///< search-index query, cap -> matches, counted up to the cap
    /// Schema 6 (docs/archive.md, "Search"): a text of one or two characters
    GramCount,         ///< gram, gram (the same twice for one), cap -> versions, up to the cap
    InsertVersionGrams, ///< version id: its characters and character pairs into version_grams
    InsertVersionParts, ///< version id, the compressed parts of its content (a folder archive)
    // Sync (a laptop's folder archive uploaded to the server)
    SyncVersionPage,   ///< after id, limit -> id, uuid, test_uuid, version, created_utc,
                       ///< test_date, plate, vin, make_model, operator, site, station, verdict,
                       ///< runs, content, sha256, the content's compressed parts (NULL: none)
    SyncVoidPage,      ///< after id, limit -> id, uuid, created_utc, operator, reason, content,
                       ///< sha256, the voided version's uuid
    VersionByUuid,     ///< uuid -> id, test_id, sha256
    VoidByUuid,        ///< uuid -> id, sha256
    SyncedMarks,       ///< server -> uuid of every version and void mark uploaded to it
    InsertSynced,      ///< uuid, kind, server, server_id, synced_utc
    // Signatures of the station key (schema 4)
    InsertSignature,   ///< kind, ref_id, public_key (hex), signature (hex), signed_utc
    SignatureOf,       ///< kind, ref_id -> public_key, signature, signed_utc
    SignaturePage,     ///< after (kind order, ref_id), limit -> kind, ref_id, public_key,
                       ///< signature, signed_utc, the row's content as bytes (NULL: no row),
                       ///< a version's compressed parts (NULL: none)
    // The instrument register (schema 5; docs/archive.md, "The instrument register")
    NextInstrumentId,  ///< the id the next instrument version gets (never one issued before)
    InstrumentLatest,  ///< serial -> id, version, content, hash of its newest version
    /// id, serial, version, role, retired, created_utc, login, content, sha256, prev_hash, hash,
    /// public_key, signature
    InsertInstrumentVersion,
    /// -> id, serial, version, created_utc, login, content, sha256, hash, public_key, signature,
    /// saved_by (the server's login; '' in a folder), oldest first
    InstrumentRows,
    InstrumentHistory, ///< serial -> the columns of InstrumentRows, by version
    /// -> id, serial, version, role, retired, created_utc, login, content as bytes, sha256,
    /// prev_hash, hash, public_key, signature; by serial, then version
    InstrumentVerifyRows,
    InstrumentHighWater, ///< the largest instrument version id ever issued
    CountInstrumentVersions,
    // The server (PostgreSQL) only; empty in a dialect without them.
    SessionUser,       ///< the login of this connection
    StorePut,          ///< sha256, size_bytes, bytes (a file already there is left as it is)
    StoreGet,          ///< sha256 -> bytes
    LoginRoles,        ///< login -> the archive's group roles it is in (one per row)
    LoginKnown,        ///< login -> one row when the server has a login or role of that name
    /// group role, login -> the text of the statement that puts the login into the role (the
    /// names quoted by the server: no text of the caller enters SQL). Empty: a dialect without
    /// roles (`archive grant` answers that a folder archive has none).
    GrantRole,
    RevokeRole,        ///< group role, login -> the text that takes the login out of the role
    ForbiddenGrants,   ///< grantee, table, privilege of every UPDATE, DELETE or TRUNCATE right
    Count_
};

/// The list query, put together from fixed fragments (no user text ever enters the SQL): `select`
/// + " WHERE " + the fragments of the filters given, joined with " AND ", + `order`. Each
/// fragment binds the values its comment names.
struct ListSql {
    QString select;       ///< the current version of every test, with its void mark
    QString current;      ///< always: the version was not replaced
    QString platePrefix;  ///< normalised plate prefix: low, high (a range on an index)
    QString vinSubstring; ///< upper-case VIN text (a scan, newest first)
    QString vinSearch;    ///< search-index query on the VIN column (3 characters or more)
    QString textSearch;   ///< search-index query over every column (3 characters or more)
    QString textLike;     ///< upper-case text, the same as a plate key (a scan, newest first)
    QString textLikeOne;  ///< the same when both are one text
    QString gramOne;      ///< a text of one or two characters (the gram table): the text
    QString gramTwo;      ///< the same: the text, the plate key
    QString sameVehicle;  ///< normalised plate, normalised VIN, excluded test id
    QString dateFrom;     ///< YYYY-MM-DD
    QString dateTo;       ///< YYYY-MM-DD of the day after
    QString verdict;      ///< pass, fail, invalid, not_judged
    QString order;        ///< newest first, then LIMIT ?
};

/// One backend's SQL.
struct Dialect {
    QString driver;            ///< Qt Sql driver name ("QSQLITE", "QPSQL")
    /// A database server (PostgreSQL): the schema is created by `archive init` only, the server
    /// enforces the roles and names the login that saves, and its errors are its own words. (Where
    /// the files are kept is the archive's FileStore, core/archive/file_store.h.)
    bool server = false;
    /// A new version's large parts are kept compressed in version_parts (a folder archive; the
    /// server compresses large values itself).
    bool partsTable = false;
    QString connectOptions;    ///< QSqlDatabase::setConnectOptions for read-write use
    QString readOnlyOption;    ///< appended for read-only use
    /// Read-only, when the database cannot be opened in place (a WAL database on a read-only
    /// file system has no -shm file): the name (%1: percent-encoded path) and option that open
    /// it as an unchanging file. Empty: no such fallback.
    QString readOnlyFallbackName;
    QString readOnlyFallbackOption;
    QStringList onOpen;        ///< run on every connection before any query
    QStringList onCreate;      ///< run once on a new, empty database, before the schema
    /// Run when opened for writing (a busy database skips it: another program has it open).
    QStringList onOpenWrite;
    QString beginWrite;        ///< starts a write transaction that takes the write lock at once
    /// Run after beginWrite: the lock that serialises the appends to the chain (the server).
    QStringList writeLock;
    QString beginRead;
    QString commit;
    QString rollback;
    /// migrations[i] takes the schema from version i to i + 1 (migrations[0] creates it).
    std::vector<QStringList> migrations;
    std::array<QString, std::size_t(Stmt::Count_)> sql;
    ListSql list;
    /// The triggers migrations create to refuse UPDATE and DELETE; verify reports a missing one.
    QStringList guardTriggers;
    /// The server: run by `archive init` after the migrations, every time (idempotent): the
    /// group roles and their rights.
    QStringList serverRoles;
    /// Native error codes (QSqlError::nativeErrorCode) by meaning.
    QStringList busyCodes, fullCodes, readOnlyCodes, corruptCodes, notADatabaseCodes,
        cantOpenCodes, ioCodes, permissionCodes, passwordCodes;
    /// What the driver says, without a code, when a connection is refused because the database
    /// named by the address does not exist on the server (libpq's connection errors carry no
    /// SQLSTATE): regular expressions on the message in one line.
    QStringList notADatabaseTexts;

    int schemaVersion() const { return int(migrations.size()); }
    const QString &text(Stmt s) const { return sql[std::size_t(s)]; }
};

/// The statements whose SQL is the same in both backends (portable SQL, `?` placeholders); each
/// dialect sets them first and then its own.
void setPortableStatements(Dialect &d);

/// SQLite 3 (Qt's QSQLITE driver, Debian libqt6sql6-sqlite): WAL journal, FULL synchronous.
const Dialect &sqliteDialect();

/// PostgreSQL 15 (Qt's QPSQL driver, Debian libqt6sql6-psql): the same tables, the files in
/// a bytea table, the roles brakelab_operator, brakelab_supervisor and brakelab_auditor.
const Dialect &postgresDialect();

/// The schema version this BrakeLab writes.
inline int currentSchemaVersion()
{
    return sqliteDialect().schemaVersion();
}

} // namespace brakelab::archive
