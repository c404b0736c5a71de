// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// What goes into the archive and what comes out of it (docs/archive.md). A saved version is its
// canonical JSON (`content`), hashed; everything else is an index of it.

#include "core/analysis/limits.h"
#include "core/archive/archive_error.h"
#include "core/report/inspection_record.h"
#include "core/report/session.h"

#include <QByteArray>
#include <QDate>
#include <QDateTime>
#include <QJsonArray>
#include <QJsonObject>
#include <QMetaType>
#include <QString>

#include <map>
#include <optional>
#include <vector>

namespace brakelab::archive {

/// A file to keep with a test: a raw log or the printed record. Either `bytes` or `path` (read
/// and hashed while it is copied into the store; it must still match `sha256Hex`).
struct NewFile {
    QString name;        ///< file name shown and exported (no folder)
    QString role;        ///< "log" or "record"
    QString format;      ///< logs: the decoder requested ("auto", "csv", …); record: "pdf"
    QByteArray sha256Hex;
    qint64 sizeBytes = 0;
    QByteArray bytes;
    QString path;
};

/// A test to save: the inputs and the results exactly as the evaluation produced them.
struct NewTest {
    QJsonObject meta;      ///< META.json keys: the Table A.1 form, operator, station, reviewer
    QJsonObject settings;  ///< filter, base, mfdd_spec_ms2, limits (the GB 7258 row), budget
    QJsonArray analysis;   ///< per log, in file order: the object `analyze --json` prints
    std::vector<NewFile> files; ///< the logs (in the order of `analysis`), then the record
    QString software;      ///< "BrakeLab 0.1.0"
    QString recordLanguage; ///< language the record was printed in ("zh_CN", "en"), or empty
    QString recordNumber;  ///< the printed record's number (记录编号), or empty: no record
};

/// The SHA-256 of what makes a test the same test: the form and station data (meta), the
/// settings and the logs' SHA-256 in order. Two saves with the same inputs are one test.
QByteArray inputsSha256(const QJsonObject &meta, const QJsonObject &settings,
                        const QByteArrayList &logSha256);
QByteArray inputsSha256(const NewTest &test);

/// The record a version holds, as it was issued.
struct IssuedRecord {
    QString number;      ///< 记录编号 as printed
    QDateTime issued;    ///< its issue time (UTC)
    QString language;    ///< "zh_CN" or "en"
    QByteArray json;     ///< the canonical record embedded in its PDF (empty: none found)
};

/// The instruments the issued record names (record layout 3) and the serials chosen then, into
/// `session`: an archived test is evaluated again (reprint, open) with the instruments it was
/// issued with, not with today's register. Nothing when the record names none.
void restoreIssuedInstruments(const IssuedRecord &issued, core::Session &session);

/// The test of a session as it is now: form, settings and every log's results (each log's bytes
/// from SessionSource::rawData, or else its path), with the record PDF printed from it (may be
/// empty: no record).
NewTest newTestFromSession(const core::Session &session, const core::RecordMetadata &meta,
                           const QByteArray &recordPdf, const QString &recordLanguage);

/// The GB 7258 row as the evaluation used it (brake-system override applied), or null.
QJsonValue limitsJson(const core::LimitPreset *preset);

/// A run's badge key from its `analyze --json` object: "invalid" (a check failed), "pass",
/// "fail", "not_judged" (no preset, or a figure the verdict needs is missing).
QString runStatusKey(const QJsonObject &run);
/// The test's verdict over its runs: "invalid" without a valid run; else "fail" when a valid run
/// fails; else "pass" when every valid run passes; else "not_judged". (docs/archive.md)
QString testVerdict(const QJsonArray &analysis);
/// Every run of every log, in order: the run objects exactly as `analyze --json` prints them.
QJsonArray flattenRuns(const QJsonArray &analysis);

/// The form and the station data of a META object (unknown keys are ignored, so that a newer
/// BrakeLab's meta still opens).
core::Result<std::pair<core::InspectionForm, core::RecordMetadata>>
metaToForm(const QJsonObject &meta);
/// The evaluation settings of a settings object.
core::Result<core::EvaluationSettings> settingsFromJson(const QJsonObject &settings);

/// Normalised plate for search: ASCII upper case, without spaces, '·', '-', '.'.
QString plateKey(const QString &plate);
/// Normalised VIN: ASCII upper case without spaces.
QString vinKey(const QString &vin);

struct StoredFile {
    int position = 0;
    QString role, name, format;
    QByteArray sha256Hex;
    qint64 sizeBytes = 0;
};

struct VoidMark {
    qint64 id = 0;
    QDateTime created;   ///< UTC
    QString operatorName;
    QString savedBy;     ///< the server login that saved it (server archives; else empty)
    QString reason;
};

/// The station key's signature of a version (or void mark), as stored.
struct Signature {
    QString fingerprint;  ///< of the public key (StationKey::fingerprintOf)
    QByteArray publicKey; ///< 32 bytes
    QString signedUtc;    ///< when (the save time of what it signs)
    bool valid = false;   ///< the signature matches the content as it is now
};

/// One saved version, as read back.
struct ArchivedVersion {
    qint64 id = 0;        ///< the version's id (what the CLI prints)
    qint64 testId = 0;    ///< the id of the test's first version
    int version = 1;
    std::optional<qint64> previousId; ///< the version it replaces
    std::optional<qint64> replacedBy; ///< the version that replaced it
    QString uuid, testUuid;
    QDateTime created;    ///< UTC
    QByteArray sha256Hex; ///< of `content`
    QByteArray content;   ///< the canonical JSON, exactly as hashed
    QJsonObject json;     ///< `content` parsed
    std::vector<StoredFile> files;
    std::optional<VoidMark> voided;
    QString savedBy;      ///< the server login that saved it (server archives; else empty)
    std::optional<Signature> signature; ///< the station key's, when it was signed

    QJsonObject meta() const { return json.value(QLatin1String("meta")).toObject(); }
    /// The record number kept with the version (empty: none, or saved before record numbers).
    QString recordNumber() const { return json.value(QLatin1String("record_number")).toString(); }
    QJsonObject settings() const { return json.value(QLatin1String("settings")).toObject(); }
    QJsonArray analysis() const { return json.value(QLatin1String("analysis")).toArray(); }
    QJsonArray runs() const { return flattenRuns(analysis()); }
    QString verdict() const;
    const StoredFile *record() const;
};

/// A version as `brakelab-cli archive show --json` prints it (and export writes as results.json):
/// {"id", "version", "test", "previous", "replaced_by", "created", "sha256", "software", "meta",
/// "settings", "verdict", "amendment", "files": [{"name", "sha256", "role", "size_bytes"}],
/// "runs": [exactly as analyze --json], "analysis": [per log], "voided"}.
QJsonObject versionToJson(const ArchivedVersion &version);

/// One line of a list: the current version of a test.
struct TestSummary {
    qint64 id = 0;      ///< current version's id
    qint64 testId = 0;
    int version = 1;
    QString plate, vin, makeModel, operatorName, site;
    QString date;       ///< test date, ISO 8601 local ("2026-01-06T15:33:00")
    QString verdict;    ///< pass, fail, invalid, not_judged
    int runs = 0;
    QDateTime created;  ///< UTC, of the current version
    bool voided = false;
    QString savedBy;    ///< the server login that saved the current version (or empty)
    bool synced = false; ///< a folder archive's test uploaded to a server (archive sync)
};

/// A search. Empty fields do not filter.
struct ListQuery {
    QString plate;      ///< prefix of the normalised plate
    QString vin;        ///< substring of the VIN
    QString text;       ///< substring of plate, VIN, make and model, operator or site
    QDate from, to;     ///< test date, inclusive
    QString verdict;    ///< pass, fail, invalid, not_judged
    int limit = 100;
    /// Earlier tests of the same vehicle: same normalised plate or VIN, other than this test.
    QString samePlate, sameVin;
    qint64 excludeTestId = 0;
};

/// What a save returns.
struct SavedVersion {
    qint64 id = 0;
    qint64 testId = 0;
    int version = 1;
    QByteArray sha256Hex;
};

/// What `archive sync` did (Archive::uploadTo).
/// A test (or void mark) the server did not take, for the ui to word in its language.
struct SyncRefusal {
    qint64 localId = 0;
    int version = 0; ///< the version's number; 0: a void mark
    bool earlierRefused = false; ///< an earlier version of the test was not taken (no error)
    ArchiveError error; ///< why the server did not take it
};

struct SyncReport {
    int versionsUploaded = 0;
    int voidsUploaded = 0;
    int alreadyThere = 0;   ///< found on the server (an earlier or interrupted sync): only marked
    int alreadyMarked = 0;  ///< marked as synced before this run
    QStringList refused;    ///< one English line per test the server did not take (and why)
    std::vector<SyncRefusal> refusals; ///< the same, one per line of `refused`
};

/// One step of a sync, for progress output.
struct SyncStep {
    QString kind;     ///< "version" or "void"
    qint64 localId = 0;
    qint64 serverId = 0;
    bool uploaded = false; ///< false: it was on the server already
};

/// One version of an instrument of the station's register (docs/archive.md, "The instrument
/// register"): saved once, never changed; a change or a retirement is the next version.
struct InstrumentVersion {
    qint64 id = 0;
    QString serial;
    int version = 0;     ///< 1, 2, … per serial
    QDateTime created;   ///< when it was saved (UTC)
    QString login;       ///< who saved it: the system login (folder) or the server login
    core::Instrument instrument;
    QJsonObject instrumentJson; ///< the instrument as saved (Instrument::toJson)
    QByteArray content;  ///< the canonical JSON its SHA-256 is of
    QByteArray sha256Hex;
    QByteArray hash;     ///< its place in the instrument's chain
    std::optional<Signature> signature;
    /// instrumentHistory(): the keys of the instrument that differ from the version before
    /// (added, changed or removed); every key of the first version.
    QStringList changed;
    bool retired() const { return instrument.retired.isValid(); }
};

/// One finding of verify.
struct VerifyProblem {
    QString kind;   ///< "integrity", "chain", "content", "row", "missing_row", "store_missing",
                    ///< "store_changed", "guard", "schema", "signature", "register"
    QString detail; ///< one English line naming the test, the entry or the file
};

struct VerifyReport {
    bool intact() const { return problems.empty(); }
    std::vector<VerifyProblem> problems;
    qint64 entries = 0;  ///< chain entries checked
    qint64 versions = 0;
    qint64 voids = 0;
    qint64 files = 0;    ///< distinct store files checked
    /// Signed versions and void marks per signer's fingerprint: how many, first and last time.
    struct Signer {
        qint64 count = 0;
        QString first, last;
    };
    std::map<QString, Signer> signers;
    qint64 signatures = 0; ///< signatures checked
    qint64 instrumentVersions = 0; ///< versions of the instrument register checked
    qint64 instruments = 0;        ///< distinct instruments (serials) among them
    QByteArray headHash; ///< hash of the newest chain entry (write it down: a later verify that
                         ///< finds another head at that entry shows a rewritten chain)
};

} // namespace brakelab::archive

// A test read back from the archive travels to the desktop application's main window as the
// content of a session (signals of ui/archive).
Q_DECLARE_METATYPE(brakelab::core::SessionFileContent)
