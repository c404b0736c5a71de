// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/archive/sql_dialect.h"

namespace brakelab::archive {

namespace {

    // Schema version 1. Tables are append-only: the triggers refuse UPDATE and DELETE, so that
    // not even a slip in the application (or a hand-typed statement in a database tool that
    // forgets them) changes a saved test. `content` is the canonical JSON that `sha256` hashes;
    // every other column of `versions` is an index copied out of it (verify compares them).
    const QStringList kSchemaV1 {
        QStringLiteral("CREATE TABLE archive_meta (key TEXT PRIMARY KEY NOT NULL, "
                       "value TEXT NOT NULL)"),
        QStringLiteral(
            "CREATE TABLE versions ("
            " id INTEGER PRIMARY KEY,"
            " uuid TEXT NOT NULL UNIQUE,"
            " test_id INTEGER NOT NULL,"
            " test_uuid TEXT NOT NULL,"
            " version INTEGER NOT NULL CHECK (version >= 1),"
            " previous_id INTEGER UNIQUE REFERENCES versions (id),"
            " created_utc TEXT NOT NULL,"
            " test_date TEXT NOT NULL,"
            " plate TEXT NOT NULL,"
            " vin TEXT NOT NULL,"
            " make_model TEXT NOT NULL,"
            " operator TEXT NOT NULL,"
            " site TEXT NOT NULL,"
            " station TEXT NOT NULL,"
            " verdict TEXT NOT NULL CHECK (verdict IN ('pass', 'fail', 'invalid', 'not_judged')),"
            " runs INTEGER NOT NULL,"
            " content TEXT NOT NULL,"
            " sha256 TEXT NOT NULL,"
            " UNIQUE (test_id, version))"),
        QStringLiteral("CREATE INDEX versions_date ON versions (test_date, id)"),
        QStringLiteral("CREATE INDEX versions_test ON versions (test_id, version)"),
        QStringLiteral("CREATE INDEX versions_plate ON versions (plate)"),
        QStringLiteral("CREATE INDEX versions_vin ON versions (vin)"),
        QStringLiteral(
            "CREATE TABLE version_files ("
            " version_id INTEGER NOT NULL REFERENCES versions (id),"
            " position INTEGER NOT NULL,"
            " role TEXT NOT NULL CHECK (role IN ('log', 'record')),"
            " name TEXT NOT NULL,"
            " sha256 TEXT NOT NULL,"
            " size_bytes INTEGER NOT NULL,"
            " PRIMARY KEY (version_id, position))"),
        QStringLiteral("CREATE INDEX version_files_sha256 ON version_files (sha256)"),
        QStringLiteral(
            "CREATE TABLE voids ("
            " id INTEGER PRIMARY KEY,"
            " uuid TEXT NOT NULL UNIQUE,"
            " version_id INTEGER NOT NULL UNIQUE REFERENCES versions (id),"
            " created_utc TEXT NOT NULL,"
            " operator TEXT NOT NULL,"
            " reason TEXT NOT NULL,"
            " content TEXT NOT NULL,"
            " sha256 TEXT NOT NULL)"),
        // AUTOINCREMENT: sqlite_sequence keeps the largest seq ever issued, so that the deletion
        // of the newest entries (which leaves a consistent, shorter chain) is still seen.
        QStringLiteral(
            "CREATE TABLE chain ("
            " seq INTEGER PRIMARY KEY AUTOINCREMENT,"
            " kind TEXT NOT NULL CHECK (kind IN ('version', 'void')),"
            " ref_id INTEGER NOT NULL,"
            " entry_sha256 TEXT NOT NULL,"
            " prev_hash TEXT NOT NULL,"
            " hash TEXT NOT NULL UNIQUE,"
            " UNIQUE (kind, ref_id))"),
        QStringLiteral("CREATE TRIGGER versions_no_update BEFORE UPDATE ON versions BEGIN "
                       "SELECT RAISE(ABORT, 'archived tests are never changed'); END"),
        QStringLiteral("CREATE TRIGGER versions_no_delete BEFORE DELETE ON versions BEGIN "
                       "SELECT RAISE(ABORT, 'archived tests are never deleted'); END"),
        QStringLiteral("CREATE TRIGGER version_files_no_update BEFORE UPDATE ON version_files "
                       "BEGIN SELECT RAISE(ABORT, 'archived tests are never changed'); END"),
        QStringLiteral("CREATE TRIGGER version_files_no_delete BEFORE DELETE ON version_files "
                       "BEGIN SELECT RAISE(ABORT, 'archived tests are never deleted'); END"),
        QStringLiteral("CREATE TRIGGER voids_no_update BEFORE UPDATE ON voids BEGIN "
                       "SELECT RAISE(ABORT, 'archived tests are never changed'); END"),
        QStringLiteral("CREATE TRIGGER voids_no_delete BEFORE DELETE ON voids BEGIN "
                       "SELECT RAISE(ABORT, 'archived tests are never deleted'); END"),
        QStringLiteral("CREATE TRIGGER chain_no_update BEFORE UPDATE ON chain BEGIN "
                       "SELECT RAISE(ABORT, 'the archive chain is append-only'); END"),
        QStringLiteral("CREATE TRIGGER chain_no_delete BEFORE DELETE ON chain BEGIN "
                       "SELECT RAISE(ABORT, 'the archive chain is append-only'); END"),
    };

    // Schema version 2: search. Plate and VIN normalised for comparison (粤B·12345 = 粤B12345 =
    // 粤b 12345) as generated columns with their own indexes, the searched text in the newest-first
    // index, and a trigram full-text index
    // (SQLite FTS5) of plate (as written and normalised), VIN, make and model, operator and site
    // for substring search, kept
    // by a trigger. No saved row is touched: the generated columns are computed, the index is an
    // index. (core/archive/archive_types.cpp plateKey() and vinKey() are the same rules.)
    const QStringList kSchemaV1toV2 {
        QStringLiteral(
            "ALTER TABLE versions ADD COLUMN plate_key TEXT GENERATED ALWAYS AS (upper(replace("
            "replace(replace(replace(replace(plate, ' ', ''), char(9), ''), char(183), ''), '-', "
            "''), '.', ''))) VIRTUAL"),
        QStringLiteral("ALTER TABLE versions ADD COLUMN vin_key TEXT GENERATED ALWAYS AS (upper("
                       "replace(replace(vin, ' ', ''), char(9), ''))) VIRTUAL"),
        QStringLiteral("CREATE INDEX versions_plate_key ON versions (plate_key)"),
        QStringLiteral("CREATE INDEX versions_vin_key ON versions (vin_key)"),
        QStringLiteral("DROP INDEX versions_plate"),
        QStringLiteral("DROP INDEX versions_vin"),
        // Everything the text search looks at, upper case (ASCII), in one string; kept with the
        // date order in one index, so that a search scans that index newest first, stops at the
        // limit, and never reads the rows' content.
        QStringLiteral(
            "ALTER TABLE versions ADD COLUMN search_key TEXT GENERATED ALWAYS AS (upper(plate || "
            "char(31) || plate_key || char(31) || vin || char(31) || make_model || char(31) || "
            "operator || char(31) || site)) VIRTUAL"),
        QStringLiteral("CREATE INDEX versions_newest ON versions (test_date, id, search_key, vin)"),
        QStringLiteral("DROP INDEX versions_date"),
        QStringLiteral("CREATE VIRTUAL TABLE version_search USING fts5 (plate, plate_key, vin, "
                       "make_model, operator, site, tokenize = 'trigram')"),
        QStringLiteral("INSERT INTO version_search (rowid, plate, plate_key, vin, make_model, "
                       "operator, site) SELECT id, plate, plate_key, vin, make_model, operator, "
                       "site FROM versions"),
        QStringLiteral("CREATE TRIGGER versions_search AFTER INSERT ON versions BEGIN "
                       "INSERT INTO version_search (rowid, plate, plate_key, vin, make_model, "
                       "operator, site) VALUES (new.id, new.plate, new.plate_key, new.vin, "
                       "new.make_model, new.operator, new.site); END"),
    };

    // Schema version 3: the marks of a laptop's tests uploaded to the station's server
    // (`archive sync`), append-only like the rest.
    const QStringList kSchemaV2toV3 {
        QStringLiteral(
            "CREATE TABLE synced ("
            " uuid TEXT NOT NULL,"
            " kind TEXT NOT NULL CHECK (kind IN ('version', 'void')),"
            " server TEXT NOT NULL,"
            " server_id INTEGER NOT NULL,"
            " synced_utc TEXT NOT NULL,"
            " PRIMARY KEY (uuid, server))"),
        QStringLiteral("CREATE TRIGGER synced_no_update BEFORE UPDATE ON synced BEGIN "
                       "SELECT RAISE(ABORT, 'archived tests are never changed'); END"),
        QStringLiteral("CREATE TRIGGER synced_no_delete BEFORE DELETE ON synced BEGIN "
                       "SELECT RAISE(ABORT, 'archived tests are never deleted'); END"),
    };

    // Schema version 4: the station key's signatures of versions and void marks (docs/
    // archive.md, "Signed tests"), append-only.
    const QStringList kSchemaV3toV4 {
        QStringLiteral(
            "CREATE TABLE signatures ("
            " kind TEXT NOT NULL CHECK (kind IN ('version', 'void')),"
            " ref_id INTEGER NOT NULL,"
            " public_key TEXT NOT NULL,"
            " signature TEXT NOT NULL,"
            " signed_utc TEXT NOT NULL,"
            " PRIMARY KEY (kind, ref_id))"),
        QStringLiteral("CREATE TRIGGER signatures_no_update BEFORE UPDATE ON signatures BEGIN "
                       "SELECT RAISE(ABORT, 'archived tests are never changed'); END"),
        QStringLiteral("CREATE TRIGGER signatures_no_delete BEFORE DELETE ON signatures BEGIN "
                       "SELECT RAISE(ABORT, 'archived tests are never deleted'); END"),
    };

    // Schema version 5: the station's instrument register (ISO/IEC 17025 6.4; docs/archive.md,
    // "The instrument register"). Every row is one version of one instrument, never changed: an
    // instrument added, changed (a new certificate) or retired is a new row whose prev_hash is the
    // hash of the instrument's previous version. AUTOINCREMENT: an id is never issued twice, so
    // that a deleted newest version is seen by verify.
    const QStringList kSchemaV4toV5 {
        QStringLiteral(
            "CREATE TABLE instrument_versions ("
            " id INTEGER PRIMARY KEY AUTOINCREMENT,"
            " serial TEXT NOT NULL,"
            " version INTEGER NOT NULL CHECK (version >= 1),"
            " role TEXT NOT NULL,"
            " retired TEXT NOT NULL,"
            " created_utc TEXT NOT NULL,"
            " login TEXT NOT NULL,"
            " content TEXT NOT NULL,"
            " sha256 TEXT NOT NULL,"
            " prev_hash TEXT NOT NULL,"
            " hash TEXT NOT NULL UNIQUE,"
            " public_key TEXT NOT NULL,"
            " signature TEXT NOT NULL,"
            " UNIQUE (serial, version))"),
        QStringLiteral("CREATE TRIGGER instrument_versions_no_update BEFORE UPDATE ON "
                       "instrument_versions BEGIN SELECT RAISE(ABORT, 'the instrument register "
                       "is never changed: a change is a new version'); END"),
        QStringLiteral("CREATE TRIGGER instrument_versions_no_delete BEFORE DELETE ON "
                       "instrument_versions BEGIN SELECT RAISE(ABORT, 'the instrument register "
                       "is never deleted: retire the instrument'); END"),
    };

    // Schema version 6: speed and size at the scale of a busy station (docs/archive.md, "Search",
    // "Size").
    //  - version_grams: every character and every pair of adjacent characters (code points, not
    //    bytes) of each version's search_key, so that a text of one or two characters, which the
    //    trigram index cannot serve, is found (or found in no test) through an index instead of
    //    a scan of every test. A full-text index (FTS5, contentless, without positions) whose
    //    terms are the characters' UTF-8 bytes in hex ("京A" is the term E4BAAC41): its segments
    //    are appended and merged, so that a save writes a few pages, not one page of a b-tree per
    //    character pair. Filled here for the tests already saved; a save adds its own row
    //    (InsertVersionGrams, the same expression).
    //  - version_parts: the large parts of a new version's content (every "checks" array and
    //    "uncertainty" object), zlib-compressed; the version's content column then holds the
    //    canonical JSON with each of those values written as 0. The whole content, the bytes that
    //    were hashed and signed, is the content with the parts put back (Archive::wholeContent).
    //    Versions saved before keep their whole content as it was (nothing saved is rewritten).
    const QStringList kSchemaV5toV6 {
        QStringLiteral("CREATE VIRTUAL TABLE version_grams USING fts5 (grams, content = '', "
                       "detail = none, tokenize = 'ascii')"),
        QStringLiteral(
            "WITH RECURSIVE p(id, k, i) AS (SELECT id, search_key, 1 FROM versions "
            "WHERE length(search_key) > 0 UNION ALL SELECT id, k, i + 1 FROM p WHERE i < length(k)) "
            "INSERT INTO version_grams (rowid, grams) SELECT id, group_concat(hex(substr(k, i, n)), "
            "' ') FROM p, (SELECT 1 AS n UNION ALL SELECT 2) WHERE i + n - 1 <= length(k) "
            "GROUP BY id ORDER BY id"),
        QStringLiteral("CREATE TABLE version_parts ("
                       " id INTEGER PRIMARY KEY REFERENCES versions (id),"
                       " parts BLOB NOT NULL)"),
        QStringLiteral("CREATE TRIGGER version_parts_no_update BEFORE UPDATE ON version_parts "
                       "BEGIN SELECT RAISE(ABORT, 'archived tests are never changed'); END"),
        QStringLiteral("CREATE TRIGGER version_parts_no_delete BEFORE DELETE ON version_parts "
                       "BEGIN SELECT RAISE(ABORT, 'archived tests are never deleted'); END"),
    };

    Dialect makeSqlite()
    {
        Dialect d;
        d.driver = QStringLiteral("QSQLITE");
        // SQLite waits up to 5 s for another writer itself; Db retries a few times on top.
        d.connectOptions = QStringLiteral("QSQLITE_BUSY_TIMEOUT=5000");
        d.readOnlyOption = QStringLiteral(";QSQLITE_OPEN_READONLY");
        // immutable: SQLite reads the file as it is, without the WAL's shared memory (which it
        // cannot create on a read-only medium). Saves not yet checkpointed into the file are not
        // seen; an archive closed by BrakeLab has none.
        d.readOnlyFallbackName = QStringLiteral("file:%1?immutable=1");
        d.readOnlyFallbackOption = QStringLiteral(";QSQLITE_OPEN_URI");
        // FULL: a commit is on the disk when COMMIT returns (WAL with NORMAL could lose the last
        // saves on a power cut, though never half of one).
        d.onOpen = { QStringLiteral("PRAGMA foreign_keys = ON"),
            QStringLiteral("PRAGMA synchronous = FULL") };
        // WAL: readers never wait for a writer, a commit is one append. Set again on every
        // read-write open (a database restored from a dump comes back in rollback mode).
        d.onCreate = { QStringLiteral("PRAGMA journal_mode = WAL") };
        d.onOpenWrite = d.onCreate;
        d.beginWrite = QStringLiteral("BEGIN IMMEDIATE");
        d.beginRead = QStringLiteral("BEGIN");
        d.commit = QStringLiteral("COMMIT");
        d.rollback = QStringLiteral("ROLLBACK");
        d.migrations = { kSchemaV1, kSchemaV1toV2, kSchemaV2toV3, kSchemaV3toV4, kSchemaV4toV5,
            kSchemaV5toV6 };
        d.partsTable = true;
        d.guardTriggers = { QStringLiteral("chain_no_delete"), QStringLiteral("chain_no_update"),
            QStringLiteral("version_files_no_delete"), QStringLiteral("version_files_no_update"),
            QStringLiteral("versions_no_delete"), QStringLiteral("versions_no_update"),
            QStringLiteral("voids_no_delete"), QStringLiteral("voids_no_update"),
            QStringLiteral("synced_no_delete"), QStringLiteral("synced_no_update"),
            QStringLiteral("signatures_no_delete"), QStringLiteral("signatures_no_update"),
            QStringLiteral("instrument_versions_no_delete"),
            QStringLiteral("instrument_versions_no_update"),
            QStringLiteral("version_parts_no_delete"), QStringLiteral("version_parts_no_update") };
        // sqlite3.h primary result codes (Qt's driver reports those).
        d.busyCodes = { QStringLiteral("5"), QStringLiteral("6") }; // BUSY, LOCKED
        d.fullCodes = { QStringLiteral("13") }; // FULL
        d.readOnlyCodes = { QStringLiteral("8") }; // READONLY
        d.corruptCodes = { QStringLiteral("11") }; // CORRUPT
        d.notADatabaseCodes = { QStringLiteral("26") }; // NOTADB
        d.cantOpenCodes = { QStringLiteral("14") }; // CANTOPEN
        d.ioCodes = { QStringLiteral("10") }; // IOERR

        auto set = [&d](Stmt s, const char *text) { d.sql[std::size_t(s)] = QString::fromUtf8(text); };
        setPortableStatements(d);
        set(Stmt::HasMetaTable,
            "SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = 'archive_meta'");
        set(Stmt::CountObjects, "SELECT count(*) FROM sqlite_master");
        set(Stmt::VersionById,
            "SELECT v.id, v.uuid, v.test_id, v.test_uuid, v.version, v.previous_id, v.created_utc, "
            "v.content, v.sha256, '', p.parts FROM versions v LEFT JOIN version_parts p ON p.id = "
            "v.id WHERE v.id = ?");
        set(Stmt::VoidOfVersion,
            "SELECT id, created_utc, operator, reason, '' FROM voids WHERE version_id = ?");
        set(Stmt::StoreFileKnown, "SELECT count(*) FROM version_files WHERE sha256 = ?");
        set(Stmt::IntegrityCheck, "PRAGMA integrity_check");
        set(Stmt::ChainHighWater, "SELECT coalesce(max(seq), 0) FROM sqlite_sequence "
                                  "WHERE name = 'chain'");
        // One pass over the versions: the content as stored bytes (hashed as they are, without a
        // text conversion) and what verify compares with it, the parts of the content in one call
        // of SQLite's JSON function (one parse). A content edited into malformed JSON gives NULL
        // parts (its hash then names it), not a failed query that would hide every other test.
        set(Stmt::VersionVerifyPage,
            "SELECT v.id, CAST(v.content AS BLOB), v.sha256, "
            "v.uuid, v.test_uuid, v.version, v.created_utc, v.test_date, v.plate, v.vin, "
            "v.make_model, v.operator, v.site, v.station, v.verdict, v.runs, v.test_id, "
            "v.previous_id, CASE WHEN json_valid(v.content) THEN json_extract(v.content, "
            "'$.uuid', '$.test_uuid', '$.version', '$.created_utc', '$.meta', '$.summary', "
            "'$.files', '$.previous') END, "
            "p.id, p.version, p.test_id, p.test_uuid, p.uuid, p.sha256, "
            "(SELECT group_concat(position || char(31) || role || char(31) || name || char(31) "
            "|| sha256 || char(31) || size_bytes, char(30)) FROM version_files f "
            "WHERE f.version_id = v.id), "
            "(SELECT parts FROM version_parts z WHERE z.id = v.id) "
            "FROM versions v LEFT JOIN versions p ON p.id = v.previous_id "
            "WHERE v.id > ? ORDER BY v.id LIMIT ?");
        set(Stmt::VoidContentPage,
            "SELECT id, CAST(content AS BLOB), sha256, version_id FROM voids WHERE id > ? "
            "ORDER BY id LIMIT ?");
        set(Stmt::VoidMismatches,
            "SELECT x.id, x.version_id, v.id FROM voids x LEFT JOIN versions v "
            "ON v.id = x.version_id WHERE x.uuid IS NOT json_extract(x.content, '$.uuid') "
            "OR x.created_utc IS NOT json_extract(x.content, '$.created_utc') "
            "OR x.operator IS NOT coalesce(json_extract(x.content, '$.operator'), '') "
            "OR x.reason IS NOT json_extract(x.content, '$.reason') OR v.id IS NULL "
            "OR v.uuid IS NOT json_extract(x.content, '$.version_uuid') "
            "OR v.sha256 IS NOT json_extract(x.content, '$.version_sha256') ORDER BY x.id");
        set(Stmt::DistinctStoreFiles,
            "SELECT sha256, max(size_bytes), min(size_bytes), min(version_id), min(name) "
            "FROM version_files GROUP BY sha256 ORDER BY sha256");
        set(Stmt::GuardTriggers,
            "SELECT name FROM sqlite_master WHERE type = 'trigger' ORDER BY name");
        set(Stmt::SearchCount, "SELECT count(*) FROM (SELECT rowid FROM version_search "
                               "WHERE version_search MATCH ? LIMIT ?)");
        set(Stmt::InsertVersionParts, "INSERT INTO version_parts (id, parts) VALUES (?, ?)");
        set(Stmt::InsertVersionGrams,
            "WITH RECURSIVE k(id, s) AS (SELECT id, search_key FROM versions WHERE id = ?), "
            "p(i) AS (SELECT 1 UNION ALL SELECT i + 1 FROM p WHERE i < (SELECT length(s) FROM k)) "
            "INSERT INTO version_grams (rowid, grams) SELECT k.id, coalesce((SELECT "
            "group_concat(hex(substr(k.s, p.i, n.n)), ' ') FROM p, (SELECT 1 AS n UNION ALL "
            "SELECT 2) n WHERE p.i + n.n - 1 <= length(k.s)), '') FROM k");
        set(Stmt::GramCount,
            "SELECT count(*) FROM (SELECT rowid FROM version_grams WHERE version_grams MATCH "
            "'\"' || hex(?) || '\" OR \"' || hex(?) || '\"' LIMIT ?)");
        set(Stmt::SyncVersionPage,
            "SELECT v.id, v.uuid, v.test_uuid, v.version, v.created_utc, v.test_date, v.plate, "
            "v.vin, v.make_model, v.operator, v.site, v.station, v.verdict, v.runs, v.content, "
            "v.sha256, p.parts FROM versions v LEFT JOIN version_parts p ON p.id = v.id "
            "WHERE v.id > ? ORDER BY v.id LIMIT ?");
        set(Stmt::SignaturePage,
            "SELECT s.kind, s.ref_id, s.public_key, s.signature, s.signed_utc, "
            "CASE s.kind WHEN 'version' THEN (SELECT CAST(content AS BLOB) FROM versions WHERE id = "
            "s.ref_id) ELSE (SELECT CAST(content AS BLOB) FROM voids WHERE id = s.ref_id) END, "
            "CASE s.kind WHEN 'version' THEN (SELECT parts FROM version_parts WHERE id = s.ref_id) "
            "END FROM signatures s WHERE (s.kind, s.ref_id) > (?, ?) ORDER BY s.kind, s.ref_id "
            "LIMIT ?");

        set(Stmt::NextInstrumentId,
            "SELECT max(coalesce((SELECT seq FROM sqlite_sequence WHERE name = "
            "'instrument_versions'), 0), coalesce((SELECT max(id) FROM instrument_versions), 0)) "
            "+ 1");
        set(Stmt::InstrumentRows,
            "SELECT id, serial, version, created_utc, login, content, sha256, hash, public_key, "
            "signature, '' FROM instrument_versions ORDER BY id");
        set(Stmt::InstrumentHistory,
            "SELECT id, serial, version, created_utc, login, content, sha256, hash, public_key, "
            "signature, '' FROM instrument_versions WHERE serial = ? ORDER BY version");
        set(Stmt::InstrumentVerifyRows,
            "SELECT id, serial, version, role, retired, created_utc, login, CAST(content AS BLOB), "
            "sha256, prev_hash, hash, public_key, signature FROM instrument_versions "
            "ORDER BY serial, version");
        set(Stmt::InstrumentHighWater,
            "SELECT max(coalesce((SELECT seq FROM sqlite_sequence WHERE name = "
            "'instrument_versions'), 0), coalesce((SELECT max(id) FROM instrument_versions), 0))");

        ListSql &l = d.list;
        l.select = QStringLiteral(
            "SELECT v.id, v.test_id, v.version, v.plate, v.vin, v.make_model, v.operator, "
            "v.site, v.test_date, v.verdict, v.runs, v.created_utc, x.id IS NOT NULL AS voided, '', "
            "EXISTS (SELECT 1 FROM synced s WHERE s.uuid = v.uuid) "
            "FROM versions v LEFT JOIN voids x ON x.version_id = v.id");
        l.current = QStringLiteral(
            "NOT EXISTS (SELECT 1 FROM versions n WHERE n.previous_id = v.id)");
        l.platePrefix = QStringLiteral("v.plate_key >= ? AND v.plate_key < ?");
        // Substrings: through the trigram index when the text is rare (3 characters or more and
        // at most a thousand tests, counted by SearchCount), else by a newest-first scan of the
        // index versions_newest, which stops at the limit (a frequent text is found at once).
        l.vinSubstring = QStringLiteral("instr(upper(v.vin), ?) > 0");
        l.vinSearch = QStringLiteral(
            "v.id IN (SELECT rowid FROM version_search WHERE version_search MATCH ?)");
        l.textSearch = l.vinSearch;
        l.textLike = QStringLiteral("(instr(v.search_key, ?) > 0 OR instr(v.search_key, ?) > 0)");
        l.textLikeOne = QStringLiteral("instr(v.search_key, ?) > 0");
        l.gramOne = QStringLiteral("v.id IN (SELECT rowid FROM version_grams WHERE version_grams "
                                   "MATCH '\"' || hex(?) || '\"')");
        l.gramTwo = QStringLiteral("v.id IN (SELECT rowid FROM version_grams WHERE version_grams "
                                   "MATCH '\"' || hex(?) || '\" OR \"' || hex(?) || '\"')");
        l.sameVehicle = QStringLiteral(
            "((? <> '' AND v.plate_key = ?) OR (? <> '' AND v.vin_key = ?)) AND v.test_id <> ?");
        l.dateFrom = QStringLiteral("v.test_date >= ?");
        l.dateTo = QStringLiteral("v.test_date < ?");
        l.verdict = QStringLiteral("v.verdict = ?");
        l.order = QStringLiteral("ORDER BY v.test_date DESC, v.id DESC LIMIT ?");
        return d;
    }

} // namespace

void setPortableStatements(Dialect &d)
{
    // The form's columns narrow the candidates before their contents are read: a duplicate has
    // the same form, so the same plate, VIN, make, operator, site and station; the plate's key
    // (the generated column's own expression of the bound plate) finds them by its index.
    d.sql[std::size_t(Stmt::VersionsWithFile)] = QStringLiteral(
        "SELECT v.id FROM versions v WHERE v.plate = ? AND v.vin = ? AND v.make_model = ? "
        "AND v.operator = ? AND v.site = ? AND v.station = ? AND v.plate_key = upper(replace("
        "replace(replace(replace(replace(?, ' ', ''), char(9), ''), char(183), ''), '-', ''), "
        "'.', '')) AND EXISTS (SELECT 1 FROM version_files f WHERE f.version_id = v.id AND "
        "f.sha256 = ?) ORDER BY v.id");
    auto set = [&d](Stmt s, const char *text) { d.sql[std::size_t(s)] = QString::fromUtf8(text); };
    set(Stmt::MetaGet, "SELECT value FROM archive_meta WHERE key = ?");
    set(Stmt::MetaPut, "INSERT INTO archive_meta (key, value) VALUES (?, ?)");
    set(Stmt::MetaSetVersion,
        "UPDATE archive_meta SET value = ? WHERE key = 'schema_version'");
    set(Stmt::NextVersionId, "SELECT coalesce(max(id), 0) + 1 FROM versions");
    set(Stmt::NextVoidId, "SELECT coalesce(max(id), 0) + 1 FROM voids");
    set(Stmt::LastChainEntry, "SELECT seq, hash FROM chain ORDER BY seq DESC LIMIT 1");
    set(Stmt::InsertVersion,
        "INSERT INTO versions (id, uuid, test_id, test_uuid, version, previous_id, "
        "created_utc, test_date, plate, vin, make_model, operator, site, station, verdict, "
        "runs, content, sha256) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    set(Stmt::InsertVersionFile,
        "INSERT INTO version_files (version_id, position, role, name, sha256, size_bytes) "
        "VALUES (?, ?, ?, ?, ?, ?)");
    set(Stmt::InsertVoid,
        "INSERT INTO voids (id, uuid, version_id, created_utc, operator, reason, content, "
        "sha256) VALUES (?, ?, ?, ?, ?, ?, ?, ?)");
    set(Stmt::InsertChain,
        "INSERT INTO chain (seq, kind, ref_id, entry_sha256, prev_hash, hash) "
        "VALUES (?, ?, ?, ?, ?, ?)");
    set(Stmt::VersionSuccessor, "SELECT id FROM versions WHERE previous_id = ?");
    set(Stmt::VersionFiles,
        "SELECT position, role, name, sha256, size_bytes FROM version_files "
        "WHERE version_id = ? ORDER BY position");
    set(Stmt::TestHistory,
        "SELECT id, version, created_utc, sha256 FROM versions WHERE test_id = ? "
        "ORDER BY version");
    set(Stmt::ChainPage,
        "SELECT c.seq, c.kind, c.ref_id, c.entry_sha256, c.prev_hash, c.hash, "
        "CASE c.kind WHEN 'version' THEN (SELECT sha256 FROM versions WHERE id = c.ref_id) "
        "WHEN 'void' THEN (SELECT sha256 FROM voids WHERE id = c.ref_id) END "
        "FROM chain c WHERE c.seq > ? ORDER BY c.seq LIMIT ?");
    set(Stmt::OrphanFileRows,
        "SELECT DISTINCT version_id FROM version_files "
        "WHERE version_id NOT IN (SELECT id FROM versions) ORDER BY version_id");
    set(Stmt::UnchainedVersions,
        "SELECT id FROM versions WHERE id NOT IN "
        "(SELECT ref_id FROM chain WHERE kind = 'version') ORDER BY id");
    set(Stmt::UnchainedVoids,
        "SELECT id FROM voids WHERE id NOT IN (SELECT ref_id FROM chain WHERE kind = 'void') "
        "ORDER BY id");
    set(Stmt::CountVersions, "SELECT count(*) FROM versions");
    set(Stmt::SyncVersionPage,
        "SELECT id, uuid, test_uuid, version, created_utc, test_date, plate, vin, make_model, "
        "operator, site, station, verdict, runs, content, sha256 FROM versions WHERE id > ? "
        "ORDER BY id LIMIT ?");
    set(Stmt::SyncVoidPage,
        "SELECT x.id, x.uuid, x.created_utc, x.operator, x.reason, x.content, x.sha256, v.uuid "
        "FROM voids x JOIN versions v ON v.id = x.version_id WHERE x.id > ? ORDER BY x.id "
        "LIMIT ?");
    set(Stmt::VersionByUuid, "SELECT id, test_id, sha256 FROM versions WHERE uuid = ?");
    set(Stmt::VoidByUuid, "SELECT id, sha256 FROM voids WHERE uuid = ?");
    set(Stmt::SyncedMarks, "SELECT uuid FROM synced WHERE server = ?");
    set(Stmt::InsertSignature,
        "INSERT INTO signatures (kind, ref_id, public_key, signature, signed_utc) "
        "VALUES (?, ?, ?, ?, ?)");
    set(Stmt::SignatureOf,
        "SELECT public_key, signature, signed_utc FROM signatures WHERE kind = ? AND ref_id = ?");
    set(Stmt::InstrumentLatest,
        "SELECT id, version, content, hash FROM instrument_versions WHERE serial = ? "
        "ORDER BY version DESC LIMIT 1");
    set(Stmt::InsertInstrumentVersion,
        "INSERT INTO instrument_versions (id, serial, version, role, retired, created_utc, login, "
        "content, sha256, prev_hash, hash, public_key, signature) "
        "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    set(Stmt::CountInstrumentVersions, "SELECT count(*) FROM instrument_versions");
    set(Stmt::InsertSynced,
        "INSERT INTO synced (uuid, kind, server, server_id, synced_utc) VALUES (?, ?, ?, ?, ?)");
}

const Dialect &sqliteDialect()
{
    static const Dialect d = makeSqlite();
    return d;
}

} // namespace brakelab::archive
