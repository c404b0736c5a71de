// SPDX-License-Identifier: GPL-3.0-or-later
// The archive on the station's PostgreSQL 15 server (docs/archive.md, "The archive on the
// station's server"): the tables of the SQLite archive with the same columns and the same
// statement ids, plus what only a server can vouch for:
//  - the files (logs, records) in the table store_files, bytea, once per SHA-256, which the server
//    checks on insert (one backup of the database is the whole archive);
//  - saved_by / saved_at of every version and void mark, set by the server from session_user and
//    its clock (a laptop cannot write another login there);
//  - the rights, held by the server: privileges (nobody is granted UPDATE, DELETE or TRUNCATE;
//    only brakelab_supervisor INSERT on voids), triggers (UPDATE, DELETE and TRUNCATE refused on
//    every table even to the owner; an amendment refused to a login outside brakelab_supervisor;
//    a chain entry refused unless it follows the newest one with the right hash and names the row
//    it hashes), no row security;
//  - appends serialised by one transaction-scoped advisory lock (pg_advisory_xact_lock), taken at
//    the start of every write transaction and again by the chain trigger.
#include "core/archive/sql_dialect.h"

namespace brakelab::archive {

namespace {

    // The advisory lock's key: "BRAKELAB" as a 64-bit number.
    const QString kLock = QStringLiteral("SELECT pg_advisory_xact_lock(4778953946134495554)");

    QString utcNow()
    {
        return QStringLiteral(
            "to_char(now() AT TIME ZONE 'UTC', 'YYYY-MM-DD\"T\"HH24:MI:SS.MS\"Z\"')");
    }

    QStringList schema()
    {
        QStringList s {
            QStringLiteral("CREATE TABLE archive_meta (key TEXT PRIMARY KEY, value TEXT NOT NULL)"),
            QStringLiteral(
                "CREATE TABLE versions ("
                " id BIGINT PRIMARY KEY,"
                " uuid TEXT NOT NULL UNIQUE,"
                " test_id BIGINT NOT NULL,"
                " test_uuid TEXT NOT NULL,"
                " version INTEGER NOT NULL CHECK (version >= 1),"
                " previous_id BIGINT UNIQUE REFERENCES versions (id),"
                " created_utc TEXT NOT NULL,"
                " test_date TEXT COLLATE \"C\" NOT NULL,"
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
                " saved_by TEXT NOT NULL DEFAULT session_user,"
                " saved_at TEXT NOT NULL DEFAULT '',"
                " plate_key TEXT COLLATE \"C\" GENERATED ALWAYS AS (upper(replace(replace(replace("
                "replace(replace(plate, ' ', ''), chr(9), ''), chr(183), ''), '-', ''), '.', ''))) "
                "STORED,"
                " vin_key TEXT COLLATE \"C\" GENERATED ALWAYS AS (upper(replace(replace(vin, ' ', "
                "''), chr(9), ''))) STORED,"
                " UNIQUE (test_id, version))"),
            // After plate_key exists (a generated column cannot use another one).
            QStringLiteral(
                "ALTER TABLE versions ADD COLUMN search_key TEXT COLLATE \"C\" GENERATED ALWAYS AS "
                "(upper(plate || chr(31) || upper(replace(replace(replace(replace(replace(plate, "
                "' ', ''), chr(9), ''), chr(183), ''), '-', ''), '.', '')) || chr(31) || vin || "
                "chr(31) || make_model || chr(31) || operator || chr(31) || site)) STORED"),
            QStringLiteral("CREATE INDEX versions_newest ON versions (test_date, id)"),
            QStringLiteral("CREATE INDEX versions_test ON versions (test_id, version)"),
            QStringLiteral("CREATE INDEX versions_plate_key ON versions (plate_key)"),
            QStringLiteral("CREATE INDEX versions_vin_key ON versions (vin_key)"),
            QStringLiteral(
                "CREATE TABLE version_files ("
                " version_id BIGINT NOT NULL REFERENCES versions (id),"
                " position INTEGER NOT NULL,"
                " role TEXT NOT NULL CHECK (role IN ('log', 'record')),"
                " name TEXT NOT NULL,"
                " sha256 TEXT NOT NULL,"
                " size_bytes BIGINT NOT NULL,"
                " PRIMARY KEY (version_id, position))"),
            QStringLiteral("CREATE INDEX version_files_sha256 ON version_files (sha256)"),
            // Content-addressed: the server refuses bytes that are not what their name says.
            QStringLiteral(
                "CREATE TABLE store_files ("
                " sha256 TEXT PRIMARY KEY,"
                " size_bytes BIGINT NOT NULL,"
                " bytes BYTEA NOT NULL,"
                " CONSTRAINT store_files_content_addressed CHECK (sha256 = encode(sha256(bytes), "
                "'hex') AND size_bytes = length(bytes)))"),
            QStringLiteral(
                "CREATE TABLE voids ("
                " id BIGINT PRIMARY KEY,"
                " uuid TEXT NOT NULL UNIQUE,"
                " version_id BIGINT NOT NULL UNIQUE REFERENCES versions (id),"
                " created_utc TEXT NOT NULL,"
                " operator TEXT NOT NULL,"
                " reason TEXT NOT NULL,"
                " content TEXT NOT NULL,"
                " sha256 TEXT NOT NULL,"
                " saved_by TEXT NOT NULL DEFAULT session_user,"
                " saved_at TEXT NOT NULL DEFAULT '')"),
            QStringLiteral(
                "CREATE TABLE chain ("
                " seq BIGINT PRIMARY KEY,"
                " kind TEXT NOT NULL CHECK (kind IN ('version', 'void')),"
                " ref_id BIGINT NOT NULL,"
                " entry_sha256 TEXT NOT NULL,"
                " prev_hash TEXT NOT NULL,"
                " hash TEXT NOT NULL UNIQUE,"
                " UNIQUE (kind, ref_id))"),
            // Nothing saved is changed or deleted, whoever asks (privileges stop the roles first;
            // these stop the tables' owner and a role granted too much by hand).
            QStringLiteral(
                "CREATE FUNCTION brakelab_refuse_change() RETURNS trigger LANGUAGE plpgsql AS $f$ "
                "BEGIN RAISE EXCEPTION 'the archive keeps every saved test as it is: % of % is "
                "refused (a correction is an amendment, a withdrawal a void)', "
                "lower(TG_OP), TG_TABLE_NAME USING ERRCODE = '42501'; END $f$"),
            QStringLiteral(
                "CREATE FUNCTION brakelab_version_insert() RETURNS trigger LANGUAGE plpgsql AS $f$ "
                "BEGIN "
                "IF NEW.previous_id IS NOT NULL AND NOT pg_has_role(session_user, "
                "'brakelab_supervisor', 'MEMBER') THEN RAISE EXCEPTION 'only a supervisor amends "
                "a test: the login % is not in the role brakelab_supervisor', session_user USING "
                "ERRCODE = '42501'; END IF; "
                "IF NEW.sha256 <> encode(sha256(convert_to(NEW.content, 'UTF8')), 'hex') THEN "
                "RAISE EXCEPTION 'test %: its content does not match its SHA-256', NEW.id; END IF; "
                "NEW.saved_by := session_user; NEW.saved_at := ") + utcNow() + QStringLiteral("; "
                "RETURN NEW; END $f$"),
            QStringLiteral(
                "CREATE FUNCTION brakelab_void_insert() RETURNS trigger LANGUAGE plpgsql AS $f$ "
                "BEGIN "
                "IF NOT pg_has_role(session_user, 'brakelab_supervisor', 'MEMBER') THEN RAISE "
                "EXCEPTION 'only a supervisor voids a test: the login % is not in the role "
                "brakelab_supervisor', session_user USING ERRCODE = '42501'; END IF; "
                "IF NEW.sha256 <> encode(sha256(convert_to(NEW.content, 'UTF8')), 'hex') THEN "
                "RAISE EXCEPTION 'void mark %: its content does not match its SHA-256', NEW.id; "
                "END IF; "
                "NEW.saved_by := session_user; NEW.saved_at := ") + utcNow() + QStringLiteral("; "
                "RETURN NEW; END $f$"),
            // One chain: every entry follows the newest one, with its hash computed as the
            // application computes it, and holds the SHA-256 of the row it names.
            QStringLiteral(
                "CREATE FUNCTION brakelab_chain_insert() RETURNS trigger LANGUAGE plpgsql AS $f$ "
                "DECLARE last_seq BIGINT; last_hash TEXT; row_sha TEXT; "
                "BEGIN "
                "PERFORM pg_advisory_xact_lock(4778953946134495554); "
                "SELECT seq, hash INTO last_seq, last_hash FROM chain ORDER BY seq DESC LIMIT 1; "
                "IF NEW.seq <> coalesce(last_seq, 0) + 1 OR NEW.prev_hash <> coalesce(last_hash, "
                "repeat('0', 64)) THEN RAISE EXCEPTION 'chain entry % does not follow the newest "
                "entry %', NEW.seq, coalesce(last_seq, 0) USING ERRCODE = '40001'; END IF; "
                "IF NEW.hash <> encode(sha256(convert_to('brakelab-archive-chain' || chr(10) || "
                "NEW.prev_hash || chr(10) || NEW.seq || chr(10) || NEW.kind || chr(10) || "
                "NEW.entry_sha256, 'UTF8')), 'hex') THEN RAISE EXCEPTION 'chain entry %: its hash "
                "is not the hash of its place in the chain', NEW.seq; END IF; "
                "IF NEW.kind = 'version' THEN SELECT sha256 INTO row_sha FROM versions WHERE id = "
                "NEW.ref_id; ELSE SELECT sha256 INTO row_sha FROM voids WHERE id = NEW.ref_id; "
                "END IF; "
                "IF row_sha IS DISTINCT FROM NEW.entry_sha256 THEN RAISE EXCEPTION 'chain entry "
                "%: % % has another SHA-256 or does not exist', NEW.seq, NEW.kind, NEW.ref_id; "
                "END IF; RETURN NEW; END $f$"),
            QStringLiteral("CREATE TRIGGER versions_insert BEFORE INSERT ON versions FOR EACH ROW "
                           "EXECUTE FUNCTION brakelab_version_insert()"),
            QStringLiteral("CREATE TRIGGER voids_insert BEFORE INSERT ON voids FOR EACH ROW "
                           "EXECUTE FUNCTION brakelab_void_insert()"),
            QStringLiteral("CREATE TRIGGER chain_insert BEFORE INSERT ON chain FOR EACH ROW "
                           "EXECUTE FUNCTION brakelab_chain_insert()"),
        };
        for (const char *t : { "archive_meta", "versions", "version_files", "store_files", "voids",
                               "chain" }) {
            const QString table = QString::fromLatin1(t);
            if (table != QLatin1String("archive_meta"))
                s << QStringLiteral("CREATE TRIGGER %1_no_change BEFORE UPDATE OR DELETE ON %1 "
                                    "FOR EACH ROW EXECUTE FUNCTION brakelab_refuse_change()")
                         .arg(table);
            s << QStringLiteral("CREATE TRIGGER %1_no_truncate BEFORE TRUNCATE ON %1 FOR EACH "
                                "STATEMENT EXECUTE FUNCTION brakelab_refuse_change()")
                     .arg(table);
        }
        return s;
    }

    /// Version 3: the table of the folder archive's sync marks (the same schema; a server
    /// archive uploads nowhere, it stays empty).
    QStringList schemaV3()
    {
        return {
            QStringLiteral(
                "CREATE TABLE synced ("
                " uuid TEXT NOT NULL,"
                " kind TEXT NOT NULL CHECK (kind IN ('version', 'void')),"
                " server TEXT NOT NULL,"
                " server_id BIGINT NOT NULL,"
                " synced_utc TEXT NOT NULL,"
                " PRIMARY KEY (uuid, server))"),
            QStringLiteral("CREATE TRIGGER synced_no_change BEFORE UPDATE OR DELETE ON synced "
                           "FOR EACH ROW EXECUTE FUNCTION brakelab_refuse_change()"),
            QStringLiteral("CREATE TRIGGER synced_no_truncate BEFORE TRUNCATE ON synced FOR EACH "
                           "STATEMENT EXECUTE FUNCTION brakelab_refuse_change()"),
        };
    }

    /// Version 4: the station key's signatures.
    QStringList schemaV4()
    {
        return {
            QStringLiteral(
                "CREATE TABLE signatures ("
                " kind TEXT NOT NULL CHECK (kind IN ('version', 'void')),"
                " ref_id BIGINT NOT NULL,"
                " public_key TEXT NOT NULL,"
                " signature TEXT NOT NULL,"
                " signed_utc TEXT NOT NULL,"
                " PRIMARY KEY (kind, ref_id))"),
            QStringLiteral("CREATE TRIGGER signatures_no_change BEFORE UPDATE OR DELETE ON "
                           "signatures FOR EACH ROW EXECUTE FUNCTION brakelab_refuse_change()"),
            QStringLiteral("CREATE TRIGGER signatures_no_truncate BEFORE TRUNCATE ON signatures "
                           "FOR EACH STATEMENT EXECUTE FUNCTION brakelab_refuse_change()"),
        };
    }

    /// Version 5: the instrument register (ISO/IEC 17025 6.4). Only a supervisor adds a
    /// version (the grant, and the trigger for the owner); the trigger also refuses a version
    /// that does not follow the instrument's newest one with the hash computed as BrakeLab
    /// computes it, or whose content does not match its SHA-256, and writes saved_by/saved_at.
    QStringList schemaV5()
    {
        return {
            QStringLiteral(
                "CREATE TABLE instrument_versions ("
                " id BIGINT PRIMARY KEY,"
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
                " saved_by TEXT NOT NULL DEFAULT session_user,"
                " saved_at TEXT NOT NULL DEFAULT '',"
                " UNIQUE (serial, version))"),
            QStringLiteral(
                "CREATE FUNCTION brakelab_instrument_insert() RETURNS trigger LANGUAGE plpgsql AS "
                "$f$ DECLARE last_version INTEGER; last_hash TEXT; "
                "BEGIN "
                "IF NOT pg_has_role(session_user, 'brakelab_supervisor', 'MEMBER') THEN RAISE "
                "EXCEPTION 'only a supervisor changes the instrument register: the login % is not "
                "in the role brakelab_supervisor', session_user USING ERRCODE = '42501'; END IF; "
                "IF NEW.login <> session_user THEN RAISE EXCEPTION 'instrument % version %: saved "
                "as %, not by the login of the connection', NEW.serial, NEW.version, NEW.login; "
                "END IF; "
                "IF NEW.sha256 <> encode(sha256(convert_to(NEW.content, 'UTF8')), 'hex') THEN "
                "RAISE EXCEPTION 'instrument % version %: its content does not match its SHA-256', "
                "NEW.serial, NEW.version; END IF; "
                "PERFORM pg_advisory_xact_lock(4778953946134495554); "
                "SELECT version, hash INTO last_version, last_hash FROM instrument_versions WHERE "
                "serial = NEW.serial ORDER BY version DESC LIMIT 1; "
                "IF NEW.version <> coalesce(last_version, 0) + 1 OR NEW.prev_hash <> "
                "coalesce(last_hash, repeat('0', 64)) THEN RAISE EXCEPTION 'instrument % version "
                "% does not follow its newest version %', NEW.serial, NEW.version, "
                "coalesce(last_version, 0) USING ERRCODE = '40001'; END IF; "
                "IF NEW.hash <> encode(sha256(convert_to('brakelab-instrument-chain' || chr(10) || "
                "NEW.prev_hash || chr(10) || NEW.serial || chr(10) || NEW.version || chr(10) || "
                "NEW.sha256, 'UTF8')), 'hex') THEN RAISE EXCEPTION 'instrument % version %: its "
                "hash is not the hash of its place in its chain', NEW.serial, NEW.version; END IF; "
                "NEW.saved_by := session_user; NEW.saved_at := ") + utcNow() + QStringLiteral("; "
                "RETURN NEW; END $f$"),
            QStringLiteral("CREATE TRIGGER instrument_versions_insert BEFORE INSERT ON "
                           "instrument_versions FOR EACH ROW EXECUTE FUNCTION "
                           "brakelab_instrument_insert()"),
            QStringLiteral("CREATE TRIGGER instrument_versions_no_change BEFORE UPDATE OR DELETE "
                           "ON instrument_versions FOR EACH ROW EXECUTE FUNCTION "
                           "brakelab_refuse_change()"),
            QStringLiteral("CREATE TRIGGER instrument_versions_no_truncate BEFORE TRUNCATE ON "
                           "instrument_versions FOR EACH STATEMENT EXECUTE FUNCTION "
                           "brakelab_refuse_change()"),
        };
    }

    /// Version 6: the characters and character pairs of every version's search_key, for the
    /// search of a text of one or two characters (docs/archive.md, "Search"); filled for the
    /// tests already saved. (The server keeps large contents compressed itself: TOAST.)
    QStringList schemaV6()
    {
        return {
            QStringLiteral("CREATE TABLE version_grams ("
                           " gram TEXT COLLATE \"C\" NOT NULL,"
                           " id BIGINT NOT NULL REFERENCES versions (id),"
                           " PRIMARY KEY (gram, id))"),
            QStringLiteral(
                "INSERT INTO version_grams (gram, id) SELECT DISTINCT substr(v.search_key, p.i, "
                "n.n), v.id FROM versions v CROSS JOIN LATERAL generate_series(1, "
                "length(v.search_key)) AS p(i) CROSS JOIN (VALUES (1), (2)) AS n(n) "
                "WHERE p.i + n.n - 1 <= length(v.search_key)"),
            QStringLiteral("CREATE TRIGGER version_grams_no_change BEFORE UPDATE OR DELETE ON "
                           "version_grams FOR EACH ROW EXECUTE FUNCTION brakelab_refuse_change()"),
            QStringLiteral("CREATE TRIGGER version_grams_no_truncate BEFORE TRUNCATE ON "
                           "version_grams FOR EACH STATEMENT EXECUTE FUNCTION "
                           "brakelab_refuse_change()"),
        };
    }

    /// The group roles and their rights; run by every `archive init` (idempotent).
    QStringList roles()
    {
        QStringList s {
            QStringLiteral(
                "DO $f$ BEGIN "
                "IF NOT EXISTS (SELECT FROM pg_roles WHERE rolname = 'brakelab_operator') THEN "
                "CREATE ROLE brakelab_operator NOLOGIN; END IF; "
                "IF NOT EXISTS (SELECT FROM pg_roles WHERE rolname = 'brakelab_supervisor') THEN "
                "CREATE ROLE brakelab_supervisor NOLOGIN; END IF; "
                "IF NOT EXISTS (SELECT FROM pg_roles WHERE rolname = 'brakelab_auditor') THEN "
                "CREATE ROLE brakelab_auditor NOLOGIN; END IF; END $f$"),
            QStringLiteral("REVOKE ALL ON archive_meta, versions, version_files, store_files, "
                           "voids, chain, synced, signatures, instrument_versions, version_grams FROM PUBLIC, brakelab_operator, brakelab_supervisor, "
                           "brakelab_auditor"),
            QStringLiteral("GRANT USAGE ON SCHEMA public TO brakelab_operator, "
                           "brakelab_supervisor, brakelab_auditor"),
            QStringLiteral("GRANT SELECT ON archive_meta, versions, version_files, store_files, "
                           "voids, chain, synced, signatures, instrument_versions, version_grams TO brakelab_operator, brakelab_supervisor, "
                           "brakelab_auditor"),
            QStringLiteral("GRANT INSERT ON versions, version_files, store_files, chain, "
                           "signatures, version_grams TO brakelab_operator, brakelab_supervisor"),
            QStringLiteral("GRANT INSERT ON voids TO brakelab_supervisor"),
            // The instrument register: only a supervisor changes it (ISO/IEC 17025 6.4.1, 6.2.6).
            QStringLiteral("GRANT INSERT ON instrument_versions TO brakelab_supervisor"),
            QStringLiteral("REVOKE ALL ON FUNCTION brakelab_refuse_change(), "
                           "brakelab_version_insert(), brakelab_void_insert(), "
                           "brakelab_chain_insert(), brakelab_instrument_insert() FROM PUBLIC"),
        };
        return s;
    }

    Dialect makePostgres()
    {
        Dialect d;
        d.driver = QStringLiteral("QPSQL");
        d.server = true;
        d.connectOptions = QStringLiteral("connect_timeout=10;application_name=BrakeLab");
        d.onOpen = { QStringLiteral("SET client_encoding = 'UTF8'"),
            QStringLiteral("SET client_min_messages = 'error'"),
            QStringLiteral("SET lock_timeout = '30s'") };
        d.beginWrite = QStringLiteral("BEGIN ISOLATION LEVEL READ COMMITTED");
        d.writeLock = { kLock };
        // One snapshot for list, show and verify.
        d.beginRead = QStringLiteral("BEGIN ISOLATION LEVEL REPEATABLE READ READ ONLY");
        d.commit = QStringLiteral("COMMIT");
        d.rollback = QStringLiteral("ROLLBACK");
        // The server's archive begins at schema version 2 (search columns included).
        d.migrations = { schema(), {}, schemaV3(), schemaV4(), schemaV5(), schemaV6() };
        d.serverRoles = roles();
        d.guardTriggers = { QStringLiteral("archive_meta_no_truncate"),
            QStringLiteral("chain_insert"), QStringLiteral("chain_no_change"),
            QStringLiteral("chain_no_truncate"), QStringLiteral("store_files_no_change"),
            QStringLiteral("store_files_no_truncate"), QStringLiteral("version_files_no_change"),
            QStringLiteral("version_files_no_truncate"), QStringLiteral("versions_insert"),
            QStringLiteral("versions_no_change"), QStringLiteral("versions_no_truncate"),
            QStringLiteral("voids_insert"), QStringLiteral("voids_no_change"),
            QStringLiteral("voids_no_truncate"), QStringLiteral("synced_no_change"),
            QStringLiteral("synced_no_truncate"), QStringLiteral("signatures_no_change"),
            QStringLiteral("signatures_no_truncate"), QStringLiteral("instrument_versions_insert"),
            QStringLiteral("instrument_versions_no_change"),
            QStringLiteral("instrument_versions_no_truncate"),
            QStringLiteral("version_grams_no_change"), QStringLiteral("version_grams_no_truncate") };
        // SQLSTATE codes (Qt's QPSQL driver reports them as the native error code).
        d.busyCodes = { QStringLiteral("40001"), QStringLiteral("40P01"), QStringLiteral("55P03") };
        d.fullCodes = { QStringLiteral("53100") };
        d.readOnlyCodes = { QStringLiteral("25006") };
        d.corruptCodes = { QStringLiteral("XX001"), QStringLiteral("XX002") };
        d.notADatabaseCodes = { QStringLiteral("3D000"), QStringLiteral("42P01") };
        d.notADatabaseTexts = { QStringLiteral(R"(database ".*" does not exist)") };
        d.permissionCodes = { QStringLiteral("42501") };
        d.passwordCodes = { QStringLiteral("28P01"), QStringLiteral("28000") };
        d.ioCodes = { QStringLiteral("08000"), QStringLiteral("08003"), QStringLiteral("08006"),
            QStringLiteral("08001"), QStringLiteral("08004"), QStringLiteral("57P01") };

        auto set = [&d](Stmt s, const char *text) { d.sql[std::size_t(s)] = QString::fromUtf8(text); };
        setPortableStatements(d);
        set(Stmt::HasMetaTable, "SELECT count(*) FROM pg_tables WHERE schemaname = "
                                "current_schema() AND tablename = 'archive_meta'");
        set(Stmt::CountObjects, "SELECT count(*) FROM pg_class c JOIN pg_namespace n ON n.oid = "
                                "c.relnamespace WHERE n.nspname = current_schema()");
        set(Stmt::VersionById,
            "SELECT id, uuid, test_id, test_uuid, version, previous_id, created_utc, content, "
            "sha256, saved_by, NULL FROM versions WHERE id = ?");
        set(Stmt::VoidOfVersion,
            "SELECT id, created_utc, operator, reason, saved_by FROM voids WHERE version_id = ?");
        set(Stmt::StoreFileKnown, "SELECT count(*) FROM store_files WHERE sha256 = ?");
        // The server keeps its own pages' checksums; verify checks the archive's content.
        set(Stmt::IntegrityCheck, "SELECT 'ok'");
        set(Stmt::ChainHighWater, "SELECT coalesce(max(seq), 0) FROM chain");
        set(Stmt::VersionVerifyPage,
            "SELECT v.id, convert_to(v.content, 'UTF8'), v.sha256, "
            "v.uuid, v.test_uuid, v.version, v.created_utc, v.test_date, v.plate, v.vin, "
            "v.make_model, v.operator, v.site, v.station, v.verdict, v.runs, v.test_id, "
            "v.previous_id, CAST(json_build_array(j.c -> 'uuid', j.c -> 'test_uuid', "
            "j.c -> 'version', j.c -> 'created_utc', j.c -> 'meta', j.c -> 'summary', "
            "j.c -> 'files', j.c -> 'previous') AS text), "
            "p.id, p.version, p.test_id, p.test_uuid, p.uuid, p.sha256, "
            "(SELECT string_agg(CAST(f.position AS text) || chr(31) || f.role || chr(31) || "
            "f.name || chr(31) || f.sha256 || chr(31) || CAST(f.size_bytes AS text), chr(30)) "
            "FROM version_files f WHERE f.version_id = v.id), NULL "
            "FROM versions v CROSS JOIN LATERAL (SELECT CAST(v.content AS json) AS c) j "
            "LEFT JOIN versions p ON p.id = v.previous_id "
            "WHERE v.id > ? ORDER BY v.id LIMIT ?");
        set(Stmt::VoidContentPage,
            "SELECT id, convert_to(content, 'UTF8'), sha256, version_id FROM voids WHERE id > ? "
            "ORDER BY id LIMIT ?");
        set(Stmt::VoidMismatches,
            "SELECT x.id, x.version_id, v.id FROM voids x LEFT JOIN versions v "
            "ON v.id = x.version_id CROSS JOIN LATERAL (SELECT CAST(x.content AS json) AS c) j "
            "WHERE x.uuid IS DISTINCT FROM (j.c ->> 'uuid') "
            "OR x.created_utc IS DISTINCT FROM (j.c ->> 'created_utc') "
            "OR x.operator IS DISTINCT FROM coalesce(j.c ->> 'operator', '') "
            "OR x.reason IS DISTINCT FROM (j.c ->> 'reason') OR v.id IS NULL "
            "OR v.uuid IS DISTINCT FROM (j.c ->> 'version_uuid') "
            "OR v.sha256 IS DISTINCT FROM (j.c ->> 'version_sha256') ORDER BY x.id");
        // The files in the database: also their stored size and the SHA-256 the server computes
        // of their bytes (NULL: not stored).
        set(Stmt::DistinctStoreFiles,
            "SELECT d.sha256, d.max_size, d.min_size, d.version_id, d.name, s.size_bytes, "
            "encode(sha256(s.bytes), 'hex') FROM (SELECT sha256, max(size_bytes) AS max_size, "
            "min(size_bytes) AS min_size, min(version_id) AS version_id, min(name) AS name "
            "FROM version_files GROUP BY sha256) d LEFT JOIN store_files s ON s.sha256 = d.sha256 "
            "ORDER BY d.sha256");
        set(Stmt::GuardTriggers,
            "SELECT t.tgname FROM pg_trigger t JOIN pg_class c ON c.oid = t.tgrelid JOIN "
            "pg_namespace n ON n.oid = c.relnamespace WHERE n.nspname = current_schema() AND "
            "NOT t.tgisinternal AND t.tgenabled <> 'D' ORDER BY t.tgname");
        // No trigram index on the server: every substring search is the newest-first scan.
        set(Stmt::SearchCount, "SELECT 0 * length(CAST(? AS text)) + CAST(? AS integer)");
        set(Stmt::SignaturePage,
            "SELECT s.kind, s.ref_id, s.public_key, s.signature, s.signed_utc, "
            "CASE s.kind WHEN 'version' THEN (SELECT convert_to(content, 'UTF8') FROM versions "
            "WHERE id = s.ref_id) ELSE (SELECT convert_to(content, 'UTF8') FROM voids WHERE id = "
            "s.ref_id) END, NULL FROM signatures s WHERE (s.kind, s.ref_id) > (CAST(? AS text), "
            "CAST(? AS bigint)) ORDER BY s.kind, s.ref_id LIMIT ?");
        set(Stmt::VersionsWithFile,
            "SELECT v.id FROM versions v WHERE v.plate = ? AND v.vin = ? AND v.make_model = ? "
            "AND v.operator = ? AND v.site = ? AND v.station = ? AND v.plate_key = upper(replace("
            "replace(replace(replace(replace(CAST(? AS text), ' ', ''), chr(9), ''), chr(183), ''), "
            "'-', ''), '.', '')) AND EXISTS (SELECT 1 FROM version_files f WHERE f.version_id = "
            "v.id AND f.sha256 = ?) ORDER BY v.id");
        // The characters and pairs of adjacent characters of one version's search_key (substr
        // and length count characters).
        set(Stmt::InsertVersionGrams,
            "INSERT INTO version_grams (gram, id) SELECT DISTINCT substr(v.search_key, p.i, n.n), "
            "v.id FROM versions v CROSS JOIN LATERAL generate_series(1, length(v.search_key)) AS "
            "p(i) CROSS JOIN (VALUES (1), (2)) AS n(n) WHERE v.id = ? AND p.i + n.n - 1 <= "
            "length(v.search_key)");
        set(Stmt::GramCount, "SELECT count(*) FROM (SELECT 1 FROM version_grams WHERE gram IN "
                             "(CAST(? AS text), CAST(? AS text)) LIMIT CAST(? AS integer)) c");
        set(Stmt::SessionUser, "SELECT session_user");
        set(Stmt::StorePut, "INSERT INTO store_files (sha256, size_bytes, bytes) VALUES (?, ?, ?) "
                            "ON CONFLICT (sha256) DO NOTHING");
        set(Stmt::StoreGet, "SELECT bytes FROM store_files WHERE sha256 = ?");
        set(Stmt::LoginRoles,
            "SELECT r.rolname FROM pg_roles r WHERE r.rolname IN ('brakelab_operator', "
            "'brakelab_supervisor', 'brakelab_auditor') AND pg_has_role(CAST(? AS name), r.oid, "
            "'MEMBER') ORDER BY r.rolname");
        set(Stmt::LoginKnown, "SELECT rolcanlogin FROM pg_roles WHERE rolname = CAST(? AS name)");
        set(Stmt::GrantRole,
            "SELECT format('GRANT %I TO %I', CAST(? AS text), CAST(? AS text))");
        set(Stmt::RevokeRole,
            "SELECT format('REVOKE %I FROM %I', CAST(? AS text), CAST(? AS text))");
        set(Stmt::ForbiddenGrants,
            "SELECT grantee, table_name, privilege_type FROM information_schema.role_table_grants "
            "WHERE table_schema = current_schema() AND table_name IN ('archive_meta', 'versions', "
            "'version_files', 'store_files', 'voids', 'chain', 'synced', 'signatures', "
            "'instrument_versions', 'version_grams') AND privilege_type IN ('UPDATE', "
            "'DELETE', 'TRUNCATE') AND grantee NOT IN (SELECT tableowner FROM pg_tables WHERE "
            "schemaname = current_schema() AND tablename = table_name) ORDER BY 1, 2, 3");

        set(Stmt::NextInstrumentId, "SELECT coalesce(max(id), 0) + 1 FROM instrument_versions");
        set(Stmt::InstrumentRows,
            "SELECT id, serial, version, created_utc, login, content, sha256, hash, public_key, "
            "signature, saved_by FROM instrument_versions ORDER BY id");
        set(Stmt::InstrumentHistory,
            "SELECT id, serial, version, created_utc, login, content, sha256, hash, public_key, "
            "signature, saved_by FROM instrument_versions WHERE serial = ? ORDER BY version");
        set(Stmt::InstrumentVerifyRows,
            "SELECT id, serial, version, role, retired, created_utc, login, convert_to(content, "
            "'UTF8'), sha256, prev_hash, hash, public_key, signature FROM instrument_versions "
            "ORDER BY serial COLLATE \"C\", version");
        set(Stmt::InstrumentHighWater, "SELECT coalesce(max(id), 0) FROM instrument_versions");

        ListSql &l = d.list;
        l.select = QStringLiteral(
            "SELECT v.id, v.test_id, v.version, v.plate, v.vin, v.make_model, v.operator, "
            "v.site, v.test_date, v.verdict, v.runs, v.created_utc, x.id IS NOT NULL AS voided, "
            "v.saved_by, EXISTS (SELECT 1 FROM synced s WHERE s.uuid = v.uuid) "
            "FROM versions v LEFT JOIN voids x ON x.version_id = v.id");
        l.current = QStringLiteral(
            "NOT EXISTS (SELECT 1 FROM versions n WHERE n.previous_id = v.id)");
        l.platePrefix = QStringLiteral("v.plate_key >= ? AND v.plate_key < ?");
        l.vinSubstring = QStringLiteral("strpos(upper(v.vin), ?) > 0");
        l.vinSearch = l.vinSubstring;
        l.textSearch = QStringLiteral("strpos(v.search_key, ?) > 0");
        l.textLike = QStringLiteral("(strpos(v.search_key, ?) > 0 OR strpos(v.search_key, ?) > 0)");
        l.textLikeOne = QStringLiteral("strpos(v.search_key, ?) > 0");
        l.gramOne = QStringLiteral(
            "v.id IN (SELECT id FROM version_grams WHERE gram = CAST(? AS text))");
        l.gramTwo = QStringLiteral("v.id IN (SELECT id FROM version_grams WHERE gram IN (CAST(? "
                                   "AS text), CAST(? AS text)))");
        l.sameVehicle = QStringLiteral(
            "((CAST(? AS text) <> '' AND v.plate_key = ?) OR (CAST(? AS text) <> '' AND "
            "v.vin_key = ?)) AND v.test_id <> ?");
        l.dateFrom = QStringLiteral("v.test_date >= ?");
        l.dateTo = QStringLiteral("v.test_date < ?");
        l.verdict = QStringLiteral("v.verdict = ?");
        l.order = QStringLiteral("ORDER BY v.test_date DESC, v.id DESC LIMIT ?");
        return d;
    }

} // namespace

const Dialect &postgresDialect()
{
    static const Dialect d = makePostgres();
    return d;
}

} // namespace brakelab::archive
