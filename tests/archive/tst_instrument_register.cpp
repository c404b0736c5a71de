// SPDX-License-Identifier: GPL-3.0-or-later
// The instrument register in the station archive (docs/archive.md, "The instrument register";
// ISO/IEC 17025 6.4): its history on both backends (a folder and a throwaway PostgreSQL server,
// pg_test_server.h), the hash chain of each instrument checked by hand and by verify against
// tampered rows, the upgrade of an archive of schema 4, and the supervisor's right on a server.
#include "archive_test_support.h"
#include "pg_test_server.h"

#include "core/archive/archive.h"
#include "core/archive/server_address.h"

#include <QCryptographicHash>
#include <QJsonDocument>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <memory>

using namespace brakelab;
using namespace brakelab::archive;

namespace {

QByteArray sha(const QByteArray &b)
{
    return QCryptographicHash::hash(b, QCryptographicHash::Sha256).toHex();
}

core::Instrument instrument(const char *json)
{
    core::Result<core::Instrument> i
        = core::Instrument::fromJson(QJsonDocument::fromJson(json).object(), QStringLiteral("test"));
    if (!i)
        qFatal("bad test instrument: %s", qPrintable(i.error().toString()));
    return *i;
}

const char *kReceiver
    = R"({"role": "receiver", "vendor": "Septentrio", "model": "AsteRx SB3", "serial": "R-3021",
         "constellations": ["GPS", "BDS"], "frequencies": ["L1", "L5", "B1I", "B3I"],
         "certificate": "JZ2026-0131", "laboratory": "NIM", "calibrated": "2026-03-01",
         "valid_until": "2027-02-28",
         "mpe": {"time_s": 1e-6, "speed_kmh": 0.1, "position_m": 0.02, "heading_deg": 0.2}})";
const char *kPedal
    = R"({"role": "pedal_switch", "model": "PS-10", "serial": "P-77", "certificate": "LX-88",
         "valid_until": "2027-01-31", "trigger_force_n": 8, "delay_ms": 3})";

core::InstrumentRegister twoInstruments()
{
    core::InstrumentRegister reg;
    reg.instruments = { instrument(kReceiver), instrument(kPedal) };
    return reg;
}

QStringList lines(const VerifyReport &r)
{
    QStringList out;
    for (const VerifyProblem &p : r.problems)
        out << p.kind + QStringLiteral(": ") + p.detail;
    return out;
}

/// The register's history as every backend must keep it: add, an unchanged add, a new
/// certificate, a retirement; the order of the history and the current view.
void checkHistory(Archive &a)
{
    auto first = a.saveInstruments(twoInstruments());
    QVERIFY2(first, first ? "" : qPrintable(first.error().detail));
    QCOMPARE(int(first->size()), 2);
    QCOMPARE(first->at(0).serial, QStringLiteral("R-3021"));
    QCOMPARE(first->at(0).version, 1);
    QCOMPARE(first->at(0).login, a.login());
    // The same register again: nothing changed, no version.
    auto same = a.saveInstruments(twoInstruments());
    QVERIFY(same);
    QCOMPARE(int(same->size()), 0);
    auto again = a.saveInstrument(instrument(kPedal));
    QVERIFY(again);
    QVERIFY(!*again);
    // A new certificate for the receiver: its version 2, the pedal switch untouched.
    core::InstrumentRegister renewed = twoInstruments();
    renewed.instruments[0].certificate = QStringLiteral("JZ2027-0007");
    renewed.instruments[0].validUntil = QDate(2028, 2, 29);
    auto second = a.saveInstruments(renewed);
    QVERIFY(second);
    QCOMPARE(int(second->size()), 1);
    QCOMPARE(second->front().serial, QStringLiteral("R-3021"));
    QCOMPARE(second->front().version, 2);
    // Retired: a version of its own.
    auto retired = a.retireInstrument(QStringLiteral("P-77"), QDate(2026, 6, 30));
    QVERIFY2(retired, retired ? "" : qPrintable(retired.error().detail));
    QCOMPARE(retired->version, 2);
    QCOMPARE(retired->instrument.retired, QDate(2026, 6, 30));
    QCOMPARE(retired->instrument.certificate, QStringLiteral("LX-88"));
    auto twice = a.retireInstrument(QStringLiteral("P-77"), QDate(2026, 7, 1));
    QVERIFY(!twice);
    QCOMPARE(twice.error().code, ArchiveErrorCode::Conflict);
    QVERIFY(twice.error().detail.contains(QLatin1String("2026-06-30")));
    auto unknown = a.retireInstrument(QStringLiteral("NOPE-1"), QDate(2026, 7, 1));
    QVERIFY(!unknown);
    QCOMPARE(unknown.error().code, ArchiveErrorCode::NotFound);

    // The history, oldest first, with what changed.
    auto h = a.instrumentHistory(QStringLiteral("R-3021"));
    QVERIFY(h);
    QCOMPARE(int(h->size()), 2);
    QCOMPARE(h->at(0).version, 1);
    QCOMPARE(h->at(1).version, 2);
    QCOMPARE(h->at(0).instrument.certificate, QStringLiteral("JZ2026-0131"));
    QCOMPARE(h->at(1).instrument.certificate, QStringLiteral("JZ2027-0007"));
    QCOMPARE(h->at(1).changed, (QStringList { QStringLiteral("certificate"), QStringLiteral("valid_until") }));
    QVERIFY(h->at(0).changed.contains(QStringLiteral("serial")));
    QVERIFY(h->at(0).created <= h->at(1).created);
    auto hp = a.instrumentHistory(QStringLiteral("P-77"));
    QVERIFY(hp);
    QCOMPARE(int(hp->size()), 2);
    QCOMPARE(hp->at(1).changed, QStringList { QStringLiteral("retired") });
    QCOMPARE(int(a.instrumentHistory(QStringLiteral("NOPE-1"))->size()), 0);

    // Each version's hash, computed by hand from docs/archive.md: the chain of the instrument.
    const QByteArray zero(64, '0');
    const QByteArray h1 = sha("brakelab-instrument-chain\n" + zero + "\nR-3021\n1\n" + sha(h->at(0).content));
    QCOMPARE(h->at(0).sha256Hex, sha(h->at(0).content));
    QCOMPARE(h->at(0).hash, h1);
    const QByteArray h2 = sha("brakelab-instrument-chain\n" + h1 + "\nR-3021\n2\n" + sha(h->at(1).content));
    QCOMPARE(h->at(1).hash, h2);
    const QJsonObject c2 = QJsonDocument::fromJson(h->at(1).content).object();
    QCOMPARE(c2.value(QLatin1String("prev_hash")).toString().toLatin1(), h1);
    QCOMPARE(c2.value(QLatin1String("format")).toString(), QStringLiteral("brakelab-instrument-version"));
    QCOMPARE(c2.value(QLatin1String("instrument")).toObject(), renewed.instruments[0].toJson());

    // The current view: both instruments, the receiver's new certificate, the switch retired.
    auto reg = a.instrumentRegister();
    QVERIFY(reg);
    QCOMPARE(int(reg->instruments.size()), 2);
    QCOMPARE(reg->instruments[0].serial, QStringLiteral("R-3021"));
    QCOMPARE(reg->instruments[0].certificate, QStringLiteral("JZ2027-0007"));
    QCOMPARE(reg->instruments[1].retired, QDate(2026, 6, 30));
    QVERIFY(reg->inService(QStringLiteral("R-3021")));
    QVERIFY(!reg->inService(QStringLiteral("P-77")));
    QVERIFY(*a.hasInstrumentRegister());

    const VerifyReport r = a.verify();
    QVERIFY2(r.intact(), qPrintable(lines(r).join(u'\n')));
    QCOMPARE(r.instrumentVersions, qint64(4));
    QCOMPARE(r.instruments, qint64(2));
}

} // namespace

class TstInstrumentRegister : public QObject
{
    Q_OBJECT

    QTemporaryDir m_tmp;
    int m_n = 0;
    std::unique_ptr<test::PgTestServer> m_pg;

    QString freshFolder() { return m_tmp.filePath(QStringLiteral("a%1").arg(++m_n)); }

    std::unique_ptr<Archive> openOrFail(const QString &where)
    {
        auto a = Archive::open(where);
        if (!a)
            qFatal("cannot open %s: %s", qPrintable(where), qPrintable(a.error().detail));
        return std::move(*a);
    }

    /// A folder archive with the history of checkHistory: R-3021 v1, P-77 v1, R-3021 v2, P-77 v2.
    QString folderWithHistory()
    {
        const QString folder = freshFolder();
        auto a = openOrFail(folder);
        checkHistory(*a);
        return folder;
    }

    bool serverUp()
    {
        if (!m_pg) {
            m_pg = std::make_unique<test::PgTestServer>();
            if (m_pg->available())
                for (const char *login : { "op", "sup", "aud" })
                    m_pg->createLogin(QLatin1String(login));
        }
        return m_pg->available();
    }

    QString freshServerArchive()
    {
        const QString name = QStringLiteral("instruments%1").arg(++m_n);
        if (!m_pg->createDatabase(name))
            qFatal("cannot create database %s", qPrintable(name));
        auto a = Archive::initServer(m_pg->url(test::PgTestServer::admin(), name));
        if (!a)
            qFatal("archive init failed: %s", qPrintable(a.error().detail));
        for (const auto &[login, role] : { std::pair { "op", "operator" }, std::pair { "sup", "supervisor" },
                                           std::pair { "aud", "auditor" } })
            if (auto e = (*a)->grant(QLatin1String(login), QLatin1String(role)))
                qFatal("grant failed: %s", qPrintable(e->detail));
        return name;
    }

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QVERIFY(m_tmp.isValid());
    }

    void cleanupTestCase() { m_pg.reset(); }

    void historyInAFolderArchive()
    {
        auto a = openOrFail(freshFolder());
        QCOMPARE(int(a->instrumentRegister()->instruments.size()), 0);
        QVERIFY(!*a->hasInstrumentRegister());
        checkHistory(*a);
        if (QTest::currentTestFailed())
            return;
        // Back in service: the retired switch added again is its version 3.
        auto back = a->saveInstrument(instrument(kPedal));
        QVERIFY(back && *back);
        QCOMPARE((*back)->version, 3);
        QVERIFY(a->instrumentRegister()->inService(QStringLiteral("P-77")));
    }

    void versionsAreSignedWithTheStationKey()
    {
        auto k = StationKey::generate();
        QVERIFY(k);
        auto a = openOrFail(freshFolder());
        a->setSigningKey(*k);
        auto saved = a->saveInstruments(twoInstruments());
        QVERIFY(saved);
        auto h = a->instrumentHistory(QStringLiteral("R-3021"));
        QVERIFY(h && h->size() == 1);
        QVERIFY(h->front().signature);
        QVERIFY(h->front().signature->valid);
        QCOMPARE(h->front().signature->fingerprint, k->fingerprint());
        const VerifyReport r = a->verify();
        QVERIFY2(r.intact(), qPrintable(lines(r).join(u'\n')));
        QCOMPARE(r.signatures, qint64(2));
        QCOMPARE(r.signers.at(k->fingerprint()).count, qint64(2));
    }

    void verifyFindsATamperedRegister_data()
    {
        QTest::addColumn<QStringList>("sql");
        QTest::addColumn<QString>("expected");
        const QString unguard = QStringLiteral("DROP TRIGGER instrument_versions_no_update");
        const QString undelete = QStringLiteral("DROP TRIGGER instrument_versions_no_delete");
        QTest::addRow("content edited")
            << QStringList { unguard, QStringLiteral("UPDATE instrument_versions SET content = "
                                                     "replace(content, 'JZ2026-0131', 'JZ2026-0999') "
                                                     "WHERE serial = 'R-3021' AND version = 1") }
            << QStringLiteral("register: instrument R-3021 version 1: its content does not match "
                              "its SHA-256 (edited)");
        QTest::addRow("first version deleted")
            << QStringList { undelete, QStringLiteral("DELETE FROM instrument_versions WHERE "
                                                      "serial = 'R-3021' AND version = 1") }
            << QStringLiteral("register: instrument R-3021: version 1 is missing (deleted)");
        QTest::addRow("broken link")
            << QStringList { undelete, QStringLiteral("DELETE FROM instrument_versions WHERE "
                                                      "serial = 'R-3021' AND version = 1") }
            << QStringLiteral("register: instrument R-3021 version 2 does not follow the version "
                              "before it: its link to version 1 does not match");
        QTest::addRow("newest version deleted")
            << QStringList { undelete, QStringLiteral("DELETE FROM instrument_versions WHERE "
                                                      "serial = 'P-77' AND version = 2") }
            << QStringLiteral("register: the instrument version numbered 4 in the register is "
                              "missing (deleted)");
        QTest::addRow("retired column edited")
            << QStringList { unguard, QStringLiteral("UPDATE instrument_versions SET retired = '' "
                                                     "WHERE serial = 'P-77' AND version = 2") }
            << QStringLiteral("register: instrument P-77 version 2: retired '' in the table "
                              "differs from '2026-06-30' in its content (edited)");
        QTest::addRow("guard removed")
            << QStringList { unguard }
            << QStringLiteral("guard: the protection instrument_versions_no_update was removed");
    }

    void verifyFindsATamperedRegister()
    {
        QFETCH(QStringList, sql);
        QFETCH(QString, expected);
        const QString folder = folderWithHistory();
        QCOMPARE(test::tamper(folder, sql), QString());
        auto a = openOrFail(folder);
        const VerifyReport r = a->verify();
        QVERIFY(!r.intact());
        const QString found = lines(r).join(u'\n');
        QVERIFY2(found.contains(expected), qPrintable(found));
    }

    void aRehashedVersionBreaksTheChain()
    {
        // Content, SHA-256 and hash of version 1 all computed again: version 2's link no longer
        // holds (its prev_hash, which its own hash and content cover, names the old hash).
        const QString folder = folderWithHistory();
        QByteArray content;
        {
            auto a = openOrFail(folder);
            content = a->instrumentHistory(QStringLiteral("R-3021"))->front().content;
        }
        const QByteArray changed = QByteArray(content).replace("2027-02-28", "2029-02-28");
        QVERIFY(changed != content);
        const QByteArray s = sha(changed);
        const QByteArray h = Archive::instrumentHash(Archive::genesisHash(), QStringLiteral("R-3021"), 1, s);
        QCOMPARE(test::tamper(folder, { QStringLiteral("DROP TRIGGER instrument_versions_no_update"),
                                        QStringLiteral("UPDATE instrument_versions SET content = '%1', "
                                                       "sha256 = '%2', hash = '%3' WHERE serial = "
                                                       "'R-3021' AND version = 1")
                                            .arg(QString::fromUtf8(changed), QString::fromLatin1(s),
                                                 QString::fromLatin1(h)) }),
                 QString());
        auto a = openOrFail(folder);
        const QString found = lines(a->verify()).join(u'\n');
        QVERIFY2(found.contains(QLatin1String("register: instrument R-3021 version 2 does not follow "
                                              "the version before it")),
                 qPrintable(found));
        QVERIFY2(!found.contains(QLatin1String("version 1: its content")), qPrintable(found));
    }

    void anArchiveOfSchema4IsUpgradedKeepingEverything()
    {
        // An archive as BrakeLab wrote it at schema 4: the current one without the register.
        const QString folder = freshFolder();
        QByteArray content;
        {
            auto a = openOrFail(folder);
            const core::Session s = test::sessionOf(
                { { QStringLiteral("run.csv"), test::simulatedCsv(1, 5) } },
                test::formFor(QStringLiteral("粤B·12345"), QStringLiteral("LSVAB4187E2012345"),
                              QStringLiteral("张伟"), QDateTime(QDate(2026, 5, 1), QTime(9, 0))));
            auto saved = a->add(newTestFromSession(s, {}, QByteArray("%PDF record"), QStringLiteral("en")));
            QVERIFY(saved);
            content = a->version(saved->id)->content;
        }
        // Schema 4 held the content whole, and neither the table of characters nor the parts
        // of schema 6.
        auto q = [](const QByteArray &t) { return QString::fromUtf8(t).replace(u'\'', QStringLiteral("''")); };
        QCOMPARE(test::tamper(folder, { QStringLiteral("DROP TABLE instrument_versions"),
                                        QStringLiteral("DELETE FROM sqlite_sequence WHERE name = 'instrument_versions'"),
                                        QStringLiteral("DROP TRIGGER versions_no_update"),
                                        QStringLiteral("UPDATE versions SET content = '%1' WHERE id = 1").arg(q(content)),
                                        QStringLiteral("CREATE TRIGGER versions_no_update BEFORE UPDATE ON versions BEGIN "
                                                       "SELECT RAISE(ABORT, 'archived tests are never changed'); END"),
                                        QStringLiteral("DROP TABLE version_parts"),
                                        QStringLiteral("DROP TABLE version_grams"),
                                        QStringLiteral("UPDATE archive_meta SET value = '4' WHERE key = 'schema_version'") }),
                 QString());
        auto a = openOrFail(folder);
        QCOMPARE(a->openedSchemaVersion(), 4);
        QCOMPARE(a->schemaVersion(), 6);
        QCOMPARE(currentSchemaVersion(), 6);
        QCOMPARE(a->version(1)->content, content);
        QVERIFY(a->saveInstrument(instrument(kReceiver)));
        const VerifyReport r = a->verify();
        QVERIFY2(r.intact(), qPrintable(lines(r).join(u'\n')));
        QCOMPARE(r.versions, qint64(1));
        QCOMPARE(r.instrumentVersions, qint64(1));
    }

    // ---- The server -----------------------------------------------------------------------

    void historyOnTheServer()
    {
        if (!serverUp())
            QSKIP(qPrintable(QStringLiteral("no throwaway PostgreSQL server: ") + m_pg->why()));
        const QString db = freshServerArchive();
        auto sup = Archive::open(m_pg->url(QStringLiteral("sup"), db));
        QVERIFY2(sup, sup ? "" : qPrintable(sup.error().detail));
        checkHistory(**sup);
        if (QTest::currentTestFailed())
            return;
        // An operator reads the same register and history; the server names who saved it.
        auto op = Archive::open(m_pg->url(QStringLiteral("op"), db));
        QVERIFY(op);
        auto reg = (*op)->instrumentRegister();
        QVERIFY(reg);
        QCOMPARE(int(reg->instruments.size()), 2);
        auto h = (*op)->instrumentHistory(QStringLiteral("R-3021"));
        QVERIFY(h && h->size() == 2);
        QCOMPARE(h->at(1).login, QStringLiteral("sup"));
        auto aud = Archive::open(m_pg->url(QStringLiteral("aud"), db));
        QVERIFY(aud);
        const VerifyReport r = (*aud)->verify();
        QVERIFY2(r.intact(), qPrintable(lines(r).join(u'\n')));
        QCOMPARE(r.instrumentVersions, qint64(4));
    }

    void onlyASupervisorChangesTheRegisterOnTheServer()
    {
        if (!serverUp())
            QSKIP(qPrintable(QStringLiteral("no throwaway PostgreSQL server: ") + m_pg->why()));
        const QString db = freshServerArchive();
        auto op = Archive::open(m_pg->url(QStringLiteral("op"), db));
        QVERIFY(op);
        auto refused = (*op)->saveInstruments(twoInstruments());
        QVERIFY(!refused);
        QCOMPARE(refused.error().code, ArchiveErrorCode::PermissionDenied);
        QVERIFY2(refused.error().detail.contains(
                     QLatin1String("does not let the login op change the instrument register: that "
                                   "needs the role brakelab_supervisor")),
                 qPrintable(refused.error().detail));
        QVERIFY(!*(*op)->hasInstrumentRegister());
        auto sup = Archive::open(m_pg->url(QStringLiteral("sup"), db));
        QVERIFY(sup);
        QVERIFY((*sup)->saveInstruments(twoInstruments()));
        auto retire = (*op)->retireInstrument(QStringLiteral("P-77"), QDate(2026, 6, 30));
        QVERIFY(!retire);
        QCOMPARE(retire.error().code, ArchiveErrorCode::PermissionDenied);
        auto aud = Archive::open(m_pg->url(QStringLiteral("aud"), db));
        QVERIFY(aud);
        core::Instrument renewed = instrument(kReceiver);
        renewed.certificate = QStringLiteral("JZ2027-0007");
        auto audSave = (*aud)->saveInstrument(renewed);
        QVERIFY(!audSave);
        QCOMPARE(audSave.error().code, ArchiveErrorCode::PermissionDenied);
        QVERIFY((*sup)->retireInstrument(QStringLiteral("P-77"), QDate(2026, 6, 30)));
        QCOMPARE(int((*op)->instrumentHistory(QStringLiteral("P-77"))->size()), 2);
        // By hand, past BrakeLab: the server refuses an edit, and a version that does not
        // follow its instrument's chain, whoever asks.
        QSqlDatabase conn = QSqlDatabase::addDatabase(QStringLiteral("QPSQL"), QStringLiteral("byhand"));
        {
            auto addr = ServerAddress::parse(m_pg->url(test::PgTestServer::admin(), db));
            QVERIFY(addr);
            conn.setHostName(addr->host);
            conn.setPort(addr->port);
            conn.setDatabaseName(addr->database);
            conn.setUserName(addr->user);
            conn.setPassword(test::PgTestServer::password());
            QVERIFY2(conn.open(), qPrintable(conn.lastError().text()));
            QSqlQuery q(conn);
            QVERIFY(!q.exec(QStringLiteral("UPDATE instrument_versions SET retired = '' WHERE serial = 'P-77'")));
            QVERIFY2(q.lastError().databaseText().contains(QLatin1String("update of instrument_versions is refused")),
                     qPrintable(q.lastError().databaseText()));
            QVERIFY(!q.exec(QStringLiteral(
                "INSERT INTO instrument_versions (id, serial, version, role, retired, created_utc, "
                "login, content, sha256, prev_hash, hash, public_key, signature) VALUES (99, 'P-77', "
                "5, 'pedal_switch', '', 'x', 'brakelab_admin', '{}', "
                "encode(sha256(convert_to('{}', 'UTF8')), 'hex'), repeat('0', 64), 'h', '', '')")));
            QVERIFY2(q.lastError().databaseText().contains(QLatin1String("does not follow its newest version 2")),
                     qPrintable(q.lastError().databaseText()));
            conn.close();
        }
        conn = QSqlDatabase();
        QSqlDatabase::removeDatabase(QStringLiteral("byhand"));
        const VerifyReport r = (*aud)->verify();
        QVERIFY2(r.intact(), qPrintable(lines(r).join(u'\n')));
    }
};

QTEST_GUILESS_MAIN(TstInstrumentRegister)
#include "tst_instrument_register.moc"
