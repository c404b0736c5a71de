// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The station archive (docs/archive.md): every vehicle test kept with its raw logs, its printed
// record and its results, found again, and proven unchanged.
//
// One archive is a folder: the database `archive.sqlite` (SQLite through Qt Sql, WAL journal)
// and the content-addressed store `store/` beside it. A saved version is immutable: an amendment
// is a new version linked to the one it replaces, a void is a mark with reason, operator and
// time; nothing is deleted. Every version and every void is an entry of an append-only hash
// chain, which verify() walks.
//
// The same archive lives on the station's PostgreSQL server when opened with an address
// postgresql://USER@HOST[:PORT]/DBNAME (core/archive/server_address.h): the same tables, chain
// and verify over Qt Sql, the files in the database, the rights held by the server (docs/
// archive.md, "The archive on the station's server").
//
// Each backend is its SQL (core/archive/sql_dialect.h) and the place of its files (core/archive/
// file_store.h), both chosen when the archive opens; the archive itself writes no SQL and knows
// no place of a file (docs/archive.md, "How to add a backend").
//
// An Archive object and its database connection belong to the thread that opened it; another
// thread opens its own (the desktop application's workers do).

#include "core/archive/archive_error.h"
#include "core/archive/archive_types.h"
#include "core/archive/content_store.h"
#include "core/archive/sql_dialect.h"
#include "core/archive/station_key.h"

#include <QSet>
#include <QString>
#include <QVariantList>

#include <functional>
#include <memory>
#include <vector>

namespace brakelab::archive {

/// The system login ($USER, $LOGNAME, $USERNAME, then the password database); empty when none is
/// known. Who saves into a folder archive, and the operator a form starts with.
QString systemLogin();

class Db;
class FileStore;
using Row = QVariantList;

class Archive
{
public:
    enum class Access { ReadWrite, ReadOnly };

    /// Opens the archive in `folder`; read-write creates the folder and an empty archive when
    /// missing. The schema version is checked before any other query: an older schema is
    /// upgraded (one transaction), a newer one refused (NewerSchema). A path to the database
    /// file itself is taken as its folder.
    /// A server address opens the archive on the server, which must have been created by
    /// initServer (`password` empty: libpq's ~/.pgpass or PGPASSWORD).
    static ArchiveResult<std::unique_ptr<Archive>> open(const QString &folder,
                                                        Access access = Access::ReadWrite,
                                                        const QString &password = {});
    /// Read-write when the archive can be written, else read-only (list, show, export and
    /// verify on a read-only medium). The archive must exist.
    static ArchiveResult<std::unique_ptr<Archive>> openExisting(const QString &folder,
                                                                const QString &password = {});

    /// `brakelab-cli archive init`: creates (or upgrades) the archive on the server and the
    /// group roles brakelab_operator, brakelab_supervisor and brakelab_auditor with their
    /// rights; run again, it only puts the rights back. The login needs CREATEROLE (or is a
    /// superuser) and the right to create tables in the database.
    static ArchiveResult<std::unique_ptr<Archive>> initServer(const QString &address,
                                                              const QString &password = {});
    /// The archive's roles, as `archive grant --role` names them.
    static QStringList serverRoles();
    /// Puts the existing server login `login` into the group role of `role` ("operator",
    /// "supervisor", "auditor") and out of the other two. Server only.
    std::optional<ArchiveError> grant(const QString &login, const QString &role);
    /// The archive's roles `login` is in (server), e.g. {"operator"}.
    ArchiveResult<QStringList> rolesOf(const QString &login);

    /// `archive sync`: uploads to `server` every version and void mark of this (folder)
    /// archive that the server does not hold, oldest first, each in one server transaction, with
    /// its content byte-identical (the original save time, operator and SHA-256 kept) and its
    /// files; marks each one here as synced. Run again, or after an interrupted run, it uploads
    /// nothing twice: the server is asked for each version's uuid. `step` sees every item.
    ArchiveResult<SyncReport> uploadTo(Archive &server,
                                       const std::function<void(const SyncStep &)> &step = {});

    /// Signs every version and void mark saved from now on with the station key (docs/
    /// archive.md, "Signed tests"); none: unsigned.
    void setSigningKey(std::optional<StationKey> key) { m_key = std::move(key); }
    const std::optional<StationKey> &signingKey() const { return m_key; }
    /// Refuses every save, amendment, void and change of the register with `why` from now on
    /// (none: saves as usual), while everything is read as usual: the station key configured
    /// but not usable (its passphrase not entered), so that nothing is saved unsigned.
    void refuseSaves(std::optional<ArchiveError> why) { m_savesRefused = std::move(why); }
    /// Why a save would be refused now (opened read-only, or refuseSaves()); none: it would not.
    std::optional<ArchiveError> writeRefusal() const;

    bool isServer() const;
    /// Who saves: the server login (session_user) on a server, the system login otherwise.
    QString login() const { return m_login; }
    ~Archive();

    static QString databaseFileName() { return QStringLiteral("archive.sqlite"); }
    QString folder() const { return m_folder; }
    QString databasePath() const;
    Access access() const { return m_access; }
    int schemaVersion() const { return m_schemaVersion; }
    /// What the database held when opened (an upgrade from an older BrakeLab shows here).
    int openedSchemaVersion() const { return m_openedSchemaVersion; }
    /// A folder archive's content-addressed store (`store/` beside the database); an empty one
    /// (holding nothing) on a server, whose files are in the database.
    const ContentStore &store() const;

    /// Saves a new test: its files into the store, then one transaction with the version, its
    /// file list and its chain entry. The same logs with the same form and settings as a test
    /// that is current and not void are refused (Duplicate, with that test's id) unless
    /// `allowDuplicate`.
    ArchiveResult<SavedVersion> add(const NewTest &test, bool allowDuplicate = false);
    /// The current, not void test that holds the same inputs as `test` (inputsSha256), if any.
    ArchiveResult<std::optional<qint64>> findDuplicate(const NewTest &test);
    /// The record a version holds, as issued: its number and issue time from the version (or,
    /// saved before record numbers, from the record PDF's embedded record). NotFound when the
    /// version has no record.
    ArchiveResult<IssuedRecord> issuedRecord(const ArchivedVersion &version) const;
    /// What a new record of `version` says it replaces (ISO/IEC 17025 7.8.8): for an amended
    /// version, the record of the version it replaced and the amendment's reason; else none.
    ArchiveResult<std::optional<core::RecordAmendment>> recordAmendment(const ArchivedVersion &version);
    /// The amendment line of a record that replaces `replaced` now.
    static core::RecordAmendment amendmentOf(const IssuedRecord &replaced, const QString &reason);
    /// The void mark a reprint of `version` prints: its record, when, who and why; none when
    /// the test is not void.
    ArchiveResult<std::optional<core::RecordVoid>> recordVoid(const ArchivedVersion &version) const;
    /// Saves `test` as the next version of the one with `id`, which it replaces (Conflict when
    /// that one was replaced already or voided).
    ArchiveResult<SavedVersion> amend(qint64 id, const NewTest &test, const QString &reason,
                                      const QString &operatorName);
    /// Marks the test (its current version `id`) void.
    ArchiveResult<VoidMark> voidTest(qint64 id, const QString &reason,
                                     const QString &operatorName);

    /// The current version of every test that matches, newest test date first.
    ArchiveResult<std::vector<TestSummary>> list(const ListQuery &query);
    /// One version with its files, its successor and its void mark.
    ArchiveResult<ArchivedVersion> version(qint64 id);
    /// Every version of a test, oldest first.
    ArchiveResult<std::vector<ArchivedVersion>> history(qint64 testId);
    /// A stored file's bytes, checked against their SHA-256.
    ArchiveResult<QByteArray> fileBytes(const StoredFile &file) const;
    /// Writes a version's raw logs under their names (byte-identical; a second log of the same
    /// name gets "-2"), its record as record.pdf and results.json (versionToJson) into `folder`
    /// (created). Returns the names written.
    ArchiveResult<QStringList> exportVersion(const ArchivedVersion &version,
                                             const QString &folder) const;

    // ---- The instrument register (ISO/IEC 17025 6.4; docs/archive.md, "The instrument
    // register"). Each instrument is a chain of versions, never edited in place: adding an
    // instrument, changing it (a new certificate) or retiring it appends a version hashed with
    // the hash of the version before (and signed with the station key when there is one). On a
    // server only brakelab_supervisor adds versions (PermissionDenied otherwise).

    /// The current version of every instrument, in service and retired, in the order they were
    /// first added.
    ArchiveResult<core::InstrumentRegister> instrumentRegister();
    /// The same, as saved (with version, time and login).
    ArchiveResult<std::vector<InstrumentVersion>> currentInstruments();
    /// True when the archive holds at least one instrument version.
    ArchiveResult<bool> hasInstrumentRegister();
    /// Every version of the instrument `serial`, oldest first, each with what changed; empty
    /// when the archive has no such instrument.
    ArchiveResult<std::vector<InstrumentVersion>> instrumentHistory(const QString &serial);
    /// Saves `instrument` as a new instrument or the next version of the one with its serial;
    /// none when it is the same as its current version (nothing saved).
    ArchiveResult<std::optional<InstrumentVersion>> saveInstrument(const core::Instrument &instrument);
    /// Saves every instrument of `reg` that differs from its current version, in one
    /// transaction; returns the versions saved (an instrument the register does not name is
    /// left as it is).
    ArchiveResult<std::vector<InstrumentVersion>> saveInstruments(const core::InstrumentRegister &reg);
    /// Retires the instrument `serial` on `date`: its next version with "retired" set. NotFound
    /// for an unknown serial, Conflict when it is retired already.
    ArchiveResult<InstrumentVersion> retireInstrument(const QString &serial, const QDate &date);
    /// SHA-256 of a version's place in its instrument's chain (docs/archive.md).
    static QByteArray instrumentHash(const QByteArray &previousHash, const QString &serial,
                                     int version, const QByteArray &contentSha256);

    /// Checks everything (docs/archive.md, "verify"): SQLite integrity, the tables' guards, the
    /// chain entry by entry, every version's and void's content against its hash and its
    /// columns, the links between versions, and every stored file against its SHA-256.
    /// `progress(done, total)` may return false to stop.
    VerifyReport verify(const std::function<bool(qint64, qint64)> &progress = {});

    /// SHA-256 of an entry's place in the chain (docs/archive.md).
    static QByteArray chainHash(const QByteArray &previousHash, qint64 seq, const QString &kind,
                                const QByteArray &entrySha256);
    static QByteArray genesisHash() { return QByteArray(64, '0'); }

    /// A folder archive's new version is kept as its canonical content with the value of every
    /// "checks" and "uncertainty" key written as 0, and those values, joined by newlines,
    /// compressed (qCompress: the length as 4 bytes big-endian, then a zlib stream) in
    /// version_parts (docs/archive.md, "Size"). Splits `content` so; nullopt when its parts
    /// would not give it back exactly (it is then kept whole).
    static std::optional<std::pair<QByteArray, QByteArray>> splitContent(const QByteArray &content);
    /// The whole content, the bytes that were hashed and signed: `stored` with the parts put
    /// back in order; `stored` itself without parts (a version saved whole) or when the parts
    /// do not fit it (an edited row: its hash then tells).
    static QByteArray wholeContent(const QByteArray &stored, const QVariant &parts);

private:
    /// One run of uploadTo (archive_sync.cpp).
    class Upload;

    Archive(QString folder, Access access, std::unique_ptr<Db> db,
            std::unique_ptr<FileStore> files);
    static ArchiveResult<std::unique_ptr<Archive>> openServer(const QString &address,
                                                              Access access,
                                                              const QString &password, bool init);
    std::optional<ArchiveError> prepareSchema(bool create);
    std::optional<ArchiveError> checkFiles(const NewTest &test);
    /// A refusal of the server, in words of the action refused.
    ArchiveError refused(const ArchiveError &e, const QString &action, const QString &role) const;
    ArchiveResult<SavedVersion> save(const NewTest &test, std::optional<qint64> replaces,
                                     const QString &reason, const QString &operatorName,
                                     bool allowDuplicate = true);
    /// In a transaction: the id of the current, not void version with `test`'s inputs, or 0.
    ArchiveResult<qint64> duplicateOf(const NewTest &test);
    /// In a write transaction: the version row of Stmt::InsertVersion's `values` (the whole
    /// content at 16), its parts (a folder archive) and its rows of version_grams.
    std::optional<ArchiveError> insertVersion(QVariantList values);
    std::optional<ArchiveError> appendChain(const QString &kind, qint64 refId,
                                            const QByteArray &entrySha256);
    ArchiveResult<ArchivedVersion> readVersion(qint64 id);
    bool verifyChain(VerifyReport &report, const std::function<bool(qint64, qint64)> &progress);
    void verifyVersions(VerifyReport &report);
    void verifyVoids(VerifyReport &report);
    void verifySignatures(VerifyReport &report);
    void verifyInstruments(VerifyReport &report);
    /// In a write transaction: appends the next version of `json`'s instrument, or none when
    /// its newest version holds the same instrument.
    ArchiveResult<std::optional<InstrumentVersion>> appendInstrument(const QJsonObject &json);
    /// One row of Stmt::InstrumentRows / InstrumentHistory.
    static ArchiveResult<InstrumentVersion> instrumentVersionOf(const Row &row);
    ArchiveResult<std::vector<InstrumentVersion>> writeInstruments(
        const std::vector<QJsonObject> &instruments, const QString &action);
    std::optional<ArchiveError> signEntry(const QString &kind, qint64 refId,
                                          const QByteArray &content, const QString &when);

    QString m_folder;
    Access m_access;
    std::unique_ptr<Db> m_db;
    std::unique_ptr<FileStore> m_files; ///< the backend's files (uses m_db: declared after it)
    int m_schemaVersion = 0;
    int m_openedSchemaVersion = 0;
    QString m_login;
    std::optional<StationKey> m_key;
    std::optional<ArchiveError> m_savesRefused;
};

} // namespace brakelab::archive
