// SPDX-License-Identifier: GPL-3.0-or-later
// The archive on a PostgreSQL server (docs/archive.md, "The archive on the station's server"),
// against a throwaway server of the test's own (pg_test_server.h), started once for the whole
// program; each test has a database of its own. Skips, saying why, without PostgreSQL.
#include "archive_test_support.h"
#include "pg_test_server.h"

#include "core/archive/archive.h"
#include "core/archive/archive_location.h"
#include "core/archive/server_address.h"

#include <QJsonDocument>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryFile>
#include <QTest>

#include <memory>

using namespace brakelab;
using namespace brakelab::archive;

namespace {

/// A test of `logs` simulated logs with a record.
NewTest makeTest(const QString &plate, const QString &vin, const QString &op, int seed, int day = 1)
{
    const core::Session s = test::sessionOf(
        { { QStringLiteral("run-%1.csv").arg(seed), test::simulatedCsv(2, quint64(seed)) } },
        test::formFor(plate, vin, op, QDateTime(QDate(2025, 5, day), QTime(9, 30))));
    return newTestFromSession(s, {}, QByteArray("%PDF-1.4 record of ") + plate.toUtf8(),
                              QStringLiteral("en"));
}

template<typename F>
ListQuery query(F set)
{
    ListQuery q;
    set(q);
    return q;
}

struct CliRun {
    int code = -1;
    QString out, err;
};

} // namespace

class TestArchiveServer : public QObject
{
    Q_OBJECT

    std::unique_ptr<test::PgTestServer> m_pg;
    int m_serial = 0;

    /// A new database with the archive made by `archive init`, and the logins op, sup, aud in
    /// their roles; returns its name.
    QString freshArchive()
    {
        const QString name = QStringLiteral("station%1").arg(++m_serial);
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

    std::unique_ptr<Archive> openAs(const QString &login, const QString &db)
    {
        auto a = Archive::open(m_pg->url(login, db));
        if (!a)
            qFatal("cannot open %s as %s: %s", qPrintable(db), qPrintable(login),
                   qPrintable(a.error().detail));
        return std::move(*a);
    }

    CliRun cli(const QStringList &args) const
    {
        QProcess p;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
        p.setProcessEnvironment(env);
        p.start(QStringLiteral(BRAKELAB_CLI), args);
        p.waitForFinished(120000);
        return { p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1,
                 QString::fromUtf8(p.readAllStandardOutput()),
                 QString::fromUtf8(p.readAllStandardError()) };
    }

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        m_pg = std::make_unique<test::PgTestServer>();
        if (!m_pg->available())
            QSKIP(qPrintable(QStringLiteral("no throwaway PostgreSQL server: ") + m_pg->why()));
        for (const char *login : { "op", "sup", "aud", "op2", "stranger" })
            QVERIFY(m_pg->createLogin(QLatin1String(login)));
    }

    void cleanupTestCase() { m_pg.reset(); }

    void addressesAreParsedAndNeverHoldAPassword()
    {
        auto a = ServerAddress::parse(QStringLiteral("postgresql://op@db.station:6543/archive"));
        QVERIFY(a);
        QCOMPARE(a->user, QStringLiteral("op"));
        QCOMPARE(a->host, QStringLiteral("db.station"));
        QCOMPARE(a->port, 6543);
        QCOMPARE(a->database, QStringLiteral("archive"));
        QCOMPARE(ServerAddress::parse(QStringLiteral("postgresql://op@db/archive"))->port, 5432);
        auto pw = ServerAddress::parse(QStringLiteral("postgresql://op:secret@db/archive"));
        QVERIFY(!pw);
        QVERIFY(pw.error().detail.contains(QLatin1String("~/.pgpass")));
        QVERIFY(!pw.error().detail.contains(QLatin1String("secret")));
        QVERIFY(!ServerAddress::parse(QStringLiteral("postgresql://db/archive")));
        QVERIFY(!ServerAddress::parse(QStringLiteral("postgresql://op@db/")));
        // The location keeps a server address as written (a folder is cleaned).
        QCOMPARE(ArchiveLocation::resolve(QStringLiteral("postgresql://op@db:5432/archive"), {}),
                 QStringLiteral("postgresql://op@db:5432/archive"));
    }

    void aServerWithoutArchiveIsRefusedUntilInit()
    {
        QVERIFY(m_pg->createDatabase(QStringLiteral("empty")));
        auto a = Archive::open(m_pg->url(QStringLiteral("op"), QStringLiteral("empty")));
        QVERIFY(!a);
        QCOMPARE(a.error().code, ArchiveErrorCode::NotAnArchive);
        QVERIFY2(a.error().detail.contains(QLatin1String("archive init")), qPrintable(a.error().detail));
        // An operator cannot create it either.
        auto i = Archive::initServer(m_pg->url(QStringLiteral("op"), QStringLiteral("empty")));
        QVERIFY(!i);
        QCOMPARE(i.error().code, ArchiveErrorCode::PermissionDenied);
    }

    void anAbsentDatabaseIsNotAnUnreachableServer()
    {
        // The server answers, but the address names a database it does not have: the operator
        // is told the address holds no archive, not to check the network.
        auto a = Archive::open(m_pg->url(QStringLiteral("op"), QStringLiteral("no_such_archive")));
        QVERIFY(!a);
        QCOMPARE(a.error().code, ArchiveErrorCode::NotAnArchive);
        QCOMPARE(a.error().message, core::MessageCode::ArchiveServerNoArchive);
        QVERIFY2(a.error().detail.contains(QLatin1String("no_such_archive")), qPrintable(a.error().detail));
        QVERIFY2(a.error().detail.contains(QLatin1String("holds no BrakeLab archive")),
                 qPrintable(a.error().detail));
    }

    void passwordsComeFromLibpqOrTheCaller()
    {
        const QString db = freshArchive();
        const QByteArray saved = qgetenv("PGPASSWORD");
        qunsetenv("PGPASSWORD");
        auto none = Archive::open(m_pg->url(QStringLiteral("op"), db));
        QVERIFY(!none);
        QCOMPARE(none.error().code, ArchiveErrorCode::PasswordNeeded);
        auto given = Archive::open(m_pg->url(QStringLiteral("op"), db), Archive::Access::ReadWrite,
                                   test::PgTestServer::password());
        QVERIFY2(given, given ? "" : qPrintable(given.error().detail));
        auto wrong = Archive::open(m_pg->url(QStringLiteral("op"), db), Archive::Access::ReadWrite,
                                   QStringLiteral("not-it"));
        QVERIFY(!wrong);
        QCOMPARE(wrong.error().code, ArchiveErrorCode::PasswordNeeded);
        qputenv("PGPASSWORD", saved);
        QVERIFY(Archive::open(m_pg->url(QStringLiteral("op"), db)));
    }

    void initIsRepeatableAndGrantPutsALoginInOneRole()
    {
        const QString db = freshArchive();
        auto admin = Archive::initServer(m_pg->url(test::PgTestServer::admin(), db));
        QVERIFY2(admin, admin ? "" : qPrintable(admin.error().detail));
        QCOMPARE((*admin)->schemaVersion(), currentSchemaVersion());
        QCOMPARE(*(*admin)->rolesOf(QStringLiteral("op")), QStringList { QStringLiteral("operator") });
        QCOMPARE(*(*admin)->rolesOf(QStringLiteral("sup")), QStringList { QStringLiteral("supervisor") });
        QCOMPARE(*(*admin)->rolesOf(QStringLiteral("aud")), QStringList { QStringLiteral("auditor") });
        QVERIFY(!(*admin)->grant(QStringLiteral("op2"), QStringLiteral("supervisor")));
        QVERIFY(!(*admin)->grant(QStringLiteral("op2"), QStringLiteral("operator")));
        QCOMPARE(*(*admin)->rolesOf(QStringLiteral("op2")), QStringList { QStringLiteral("operator") });
        auto ghost = (*admin)->grant(QStringLiteral("ghost"), QStringLiteral("operator"));
        QVERIFY(ghost);
        QCOMPARE(ghost->code, ArchiveErrorCode::NotFound);
        QVERIFY(ghost->detail.contains(QLatin1String("ghost")));
        // A login name that is not an identifier is quoted by the server, never run as SQL.
        auto odd = (*admin)->grant(QStringLiteral("x\"; DROP TABLE chain; --"), QStringLiteral("operator"));
        QVERIFY(odd);
        QCOMPARE(odd->code, ArchiveErrorCode::NotFound);
        // An operator cannot grant.
        auto op = openAs(QStringLiteral("op"), db);
        auto refused = op->grant(QStringLiteral("stranger"), QStringLiteral("supervisor"));
        QVERIFY(refused);
        QCOMPARE(refused->code, ArchiveErrorCode::PermissionDenied);
        QCOMPARE(*(*admin)->rolesOf(QStringLiteral("stranger")), QStringList {});
    }

    void theSameArchiveAsAFolder()
    {
        // The same tests saved into a folder archive and onto the server read back the same:
        // content (but for ids and times), search results, files, verify.
        const QString db = freshArchive();
        QTemporaryDir tmp;
        auto local = Archive::open(tmp.filePath(QStringLiteral("a")));
        QVERIFY(local);
        auto server = openAs(QStringLiteral("op"), db);
        const std::vector<NewTest> tests {
            makeTest(QStringLiteral("粤B·12345"), QStringLiteral("LSVAB4187E2012345"), QStringLiteral("张伟"), 1, 3),
            makeTest(QStringLiteral("粤B·67890"), QStringLiteral("LFV2A21K6A3000001"), QStringLiteral("王芳"), 2, 4),
            makeTest(QStringLiteral("鄂A·D6789"), QStringLiteral("LSVAB4187E2099999"), QStringLiteral("张伟"), 3, 5),
        };
        for (const NewTest &t : tests) {
            auto l = (*local)->add(t);
            auto s = server->add(t);
            QVERIFY2(l && s, s ? "" : qPrintable(s.error().detail));
            QCOMPARE(s->id, l->id);
        }
        for (const ListQuery &q : { ListQuery {}, query([](ListQuery &x) { x.plate = QStringLiteral("粤B 1"); }),
                                    query([](ListQuery &x) { x.vin = QStringLiteral("e20"); }),
                                    query([](ListQuery &x) { x.text = QStringLiteral("王芳"); }),
                                    query([](ListQuery &x) { x.text = QStringLiteral("粤B67"); }),
                                    query([](ListQuery &x) { x.from = QDate(2025, 5, 4); }) }) {
            auto a = (*local)->list(q);
            auto b = server->list(q);
            QVERIFY2(a && b, b ? "" : qPrintable(b.error().detail));
            QStringList ia, ib;
            for (const TestSummary &t : *a)
                ia << QString::number(t.id) + t.plate + t.date + t.verdict;
            for (const TestSummary &t : *b)
                ib << QString::number(t.id) + t.plate + t.date + t.verdict;
            QCOMPARE(ib, ia);
            QVERIFY(!ia.isEmpty());
            for (const TestSummary &t : *b)
                QCOMPARE(t.savedBy, QStringLiteral("op"));
        }
        // Texts of one or two characters (the table of characters and pairs, schema 6): the
        // server finds what the folder finds, held by some tests or by none.
        for (const char *t : { "张", "粤B", "b·", "B6", "A·", "无人", "无", "9", "伟王" }) {
            ListQuery q;
            q.text = QString::fromUtf8(t);
            auto a = (*local)->list(q);
            auto b = server->list(q);
            QVERIFY2(a && b, b ? "" : qPrintable(b.error().detail));
            QStringList ia, ib;
            for (const TestSummary &x : *a)
                ia << QString::number(x.id);
            for (const TestSummary &x : *b)
                ib << QString::number(x.id);
            QCOMPARE(ib, ia);
            QCOMPARE(ia.isEmpty(), QByteArray(t) == "无人" || QByteArray(t) == "无" || QByteArray(t) == "伟王");
        }
        auto lv = (*local)->version(2);
        auto sv = server->version(2);
        QVERIFY(lv && sv);
        QJsonObject lj = versionToJson(*lv), sj = versionToJson(*sv);
        for (const char *k : { "created", "sha256", "saved_by" }) {
            lj.remove(QLatin1String(k));
            sj.remove(QLatin1String(k));
        }
        QCOMPARE(sj, lj);
        for (std::size_t i = 0; i < sv->files.size(); ++i)
            QCOMPARE(*server->fileBytes(sv->files[i]), *(*local)->fileBytes(lv->files[i]));
        QCOMPARE(sv->savedBy, QStringLiteral("op"));
        // One copy of a file however many tests keep it (a second test of the same logs on
        // purpose: the same form would be refused as already archived).
        auto again = server->add(tests[0]);
        QVERIFY(!again);
        QCOMPARE(again.error().code, ArchiveErrorCode::Duplicate);
        QVERIFY(server->add(tests[0], true));
        QCOMPARE(m_pg->adminSql(QStringLiteral("DO $$ BEGIN IF (SELECT count(*) FROM store_files) "
                                               "<> 6 THEN RAISE EXCEPTION 'not 6'; END IF; END $$"),
                                db),
                 QString());
        const VerifyReport r = server->verify();
        QVERIFY2(r.intact(), r.problems.empty() ? "" : qPrintable(r.problems.front().detail));
        QCOMPARE(r.entries, 4);
        QCOMPARE(r.versions, 4);
        QCOMPARE(r.files, 6);
        // The chain's head is the hash of its last entry, computed as the folder archive does.
        QCOMPARE(r.headHash.size(), 64);
    }

    void anArchiveOfSchema5IsUpgradedByInit()
    {
        // A server archive of schema 5 (no table of characters): `archive init` upgrades it,
        // filling the table from the saved tests, which keep everything and stay intact.
        const QString db = freshArchive();
        QByteArray content;
        {
            auto op = openAs(QStringLiteral("op"), db);
            QVERIFY(op->add(makeTest(QStringLiteral("京A·12345"), QStringLiteral("LSVAB4187E2012345"), QStringLiteral("张伟"), 1, 3)));
            QVERIFY(op->add(makeTest(QStringLiteral("粤B·67890"), QStringLiteral("LFV2A21K6A3000001"), QStringLiteral("王芳"), 2, 4)));
            content = op->version(1)->content;
        }
        QCOMPARE(m_pg->adminSql(QStringLiteral("DROP TABLE version_grams; UPDATE archive_meta SET value = '5' "
                                               "WHERE key = 'schema_version'"),
                                db),
                 QString());
        auto old = Archive::open(m_pg->url(QStringLiteral("op"), db));
        QVERIFY(!old);
        QCOMPARE(old.error().message, core::MessageCode::ArchiveServerOldSchema);
        auto init = Archive::initServer(m_pg->url(test::PgTestServer::admin(), db));
        QVERIFY2(init, init ? "" : qPrintable(init.error().detail));
        QCOMPARE((*init)->openedSchemaVersion(), 5);
        QCOMPARE((*init)->schemaVersion(), currentSchemaVersion());
        init->reset();
        auto op = openAs(QStringLiteral("op"), db);
        QCOMPARE(op->version(1)->content, content);
        for (const auto &[text, id] : { std::pair { "京A", 1 }, std::pair { "王芳", 2 }, std::pair { "无", 0 } }) {
            ListQuery q;
            q.text = QString::fromUtf8(text);
            auto found = op->list(q);
            QVERIFY(found);
            QCOMPARE(int(found->size()), id ? 1 : 0);
            if (id)
                QCOMPARE(found->front().id, qint64(id));
        }
        QVERIFY(op->add(makeTest(QStringLiteral("鄂A·D6789"), QStringLiteral("LSVAB4187E2099999"), QStringLiteral("李娜"), 3, 5)));
        ListQuery q;
        q.text = QStringLiteral("李娜");
        QCOMPARE(op->list(q)->front().id, qint64(3));
        const VerifyReport r = op->verify();
        QVERIFY2(r.intact(), r.problems.empty() ? "" : qPrintable(r.problems.front().detail));
        QCOMPARE(r.versions, 3);
    }

    void theOperatorOfAVersionIsTheServerLogin()
    {
        const QString db = freshArchive();
        auto op = openAs(QStringLiteral("op"), db);
        QCOMPARE(op->login(), QStringLiteral("op"));
        auto s = op->add(makeTest(QStringLiteral("京A·00001"), QStringLiteral("V1"), QStringLiteral("Someone Else"), 7));
        QVERIFY(s);
        auto v = openAs(QStringLiteral("aud"), db)->version(s->id);
        QVERIFY(v);
        QCOMPARE(v->savedBy, QStringLiteral("op"));
        QCOMPARE(v->meta().value(QLatin1String("operator")).toString(), QStringLiteral("Someone Else"));
        // A row written by hand that claims another login: the server writes its own.
        QCOMPARE(m_pg->sqlAs(QStringLiteral("op"),
                             QStringLiteral("INSERT INTO versions SELECT 99, 'u99', 99, 'u99', 1, NULL, "
                                            "created_utc, test_date, plate, vin, make_model, operator, "
                                            "site, station, verdict, runs, content, sha256, 'sup', "
                                            "'2000-01-01' FROM versions WHERE id = 1"),
                             db),
                 QString());
        QCOMPARE(m_pg->sqlAs(QStringLiteral("aud"),
                             QStringLiteral("DO $$ BEGIN IF (SELECT saved_by FROM versions WHERE id = "
                                            "99) <> 'op' THEN RAISE EXCEPTION 'forged'; END IF; END $$"),
                             db),
                 QString());
        // …and verify sees a row that is in no chain entry.
        const VerifyReport r = op->verify();
        QVERIFY(!r.intact());
        bool unchained = false;
        for (const VerifyProblem &p : r.problems)
            unchained = unchained || (p.kind == QLatin1String("unchained") && p.detail.contains(QLatin1String("99")));
        QVERIFY(unchained);
    }

    void rolesAreEnforcedByTheServer()
    {
        const QString db = freshArchive();
        auto op = openAs(QStringLiteral("op"), db);
        auto sup = openAs(QStringLiteral("sup"), db);
        auto aud = openAs(QStringLiteral("aud"), db);
        const NewTest t = makeTest(QStringLiteral("京A·00002"), QStringLiteral("V2"), QStringLiteral("A"), 8);
        auto saved = op->add(t);
        QVERIFY(saved);
        // Operator: no amendment, no void.
        auto amend = op->amend(saved->id, t, QStringLiteral("typo"), QStringLiteral("A"));
        QVERIFY(!amend);
        QCOMPARE(amend.error().code, ArchiveErrorCode::PermissionDenied);
        QVERIFY2(amend.error().detail.contains(QLatin1String("only a supervisor amends"))
                     && amend.error().detail.contains(QLatin1String("brakelab_supervisor")),
                 qPrintable(amend.error().detail));
        auto voided = op->voidTest(saved->id, QStringLiteral("wrong car"), QStringLiteral("A"));
        QVERIFY(!voided);
        QCOMPARE(voided.error().code, ArchiveErrorCode::PermissionDenied);
        QVERIFY2(voided.error().detail.contains(QLatin1String("may not"))
                     || voided.error().detail.contains(QLatin1String("does not let the login op void tests")),
                 qPrintable(voided.error().detail));
        // Auditor: reads, verifies, saves nothing.
        auto audAdd = aud->add(t, true);
        QVERIFY(!audAdd);
        QCOMPARE(audAdd.error().code, ArchiveErrorCode::PermissionDenied);
        QVERIFY2(audAdd.error().detail.contains(QLatin1String("does not let the login aud save tests")),
                 qPrintable(audAdd.error().detail));
        QVERIFY(!aud->voidTest(saved->id, QStringLiteral("x"), QStringLiteral("x")));
        QVERIFY(!aud->amend(saved->id, t, QStringLiteral("x"), QStringLiteral("x")));
        QVERIFY(aud->list({}));
        QVERIFY(aud->verify().intact());
        // A login in no role reads nothing.
        auto stranger = Archive::open(m_pg->url(QStringLiteral("stranger"), db));
        QVERIFY(!stranger || !(*stranger)->list({}));
        // Supervisor: amends and voids.
        auto amended = sup->amend(saved->id, t, QStringLiteral("typo"), QStringLiteral("B"));
        QVERIFY2(amended, amended ? "" : qPrintable(amended.error().detail));
        QVERIFY(sup->voidTest(amended->id, QStringLiteral("wrong car"), QStringLiteral("B")));
        auto v = aud->version(amended->id);
        QVERIFY(v && v->voided);
        QCOMPARE(v->savedBy, QStringLiteral("sup"));
        QCOMPARE(v->voided->savedBy, QStringLiteral("sup"));
        QVERIFY(aud->verify().intact());
    }

    void noRoleChangesOrDeletesWhatIsSaved_data()
    {
        QTest::addColumn<QString>("login");
        QTest::addColumn<QString>("sql");
        QTest::addColumn<QString>("expected");
        const QStringList statements {
            QStringLiteral("UPDATE versions SET plate = 'X' WHERE id = 1"),
            QStringLiteral("DELETE FROM versions WHERE id = 2"),
            QStringLiteral("UPDATE chain SET hash = hash"),
            QStringLiteral("DELETE FROM chain WHERE seq = 3"),
            QStringLiteral("UPDATE store_files SET bytes = 'x'"),
            QStringLiteral("DELETE FROM store_files"),
            QStringLiteral("UPDATE voids SET reason = 'x'"),
            QStringLiteral("DELETE FROM voids"),
            QStringLiteral("DELETE FROM version_files"),
            QStringLiteral("TRUNCATE chain"),
        };
        for (const char *login : { "op", "sup", "aud" })
            for (const QString &sql : statements)
                QTest::addRow("%s: %s", login, qPrintable(sql))
                    << QString::fromLatin1(login) << sql << QStringLiteral("permission denied");
        // The owner of the tables (the administrator) is stopped by the triggers.
        for (const QString &sql : statements)
            if (!sql.startsWith(QLatin1String("TRUNCATE")))
                QTest::addRow("owner: %s", qPrintable(sql))
                    << test::PgTestServer::admin() << sql
                    << QStringLiteral("the archive keeps every saved test as it is");
        QTest::addRow("owner: TRUNCATE chain") << test::PgTestServer::admin()
                                               << QStringLiteral("TRUNCATE chain")
                                               << QStringLiteral("the archive keeps every saved test as it is");
        QTest::addRow("op: void by hand")
            << QStringLiteral("op")
            << QStringLiteral("INSERT INTO voids (id, uuid, version_id, created_utc, operator, reason, "
                              "content, sha256) VALUES (9, 'u', 1, 'x', 'x', 'x', '{}', "
                              "encode(sha256('{}'), 'hex'))")
            << QStringLiteral("permission denied for table voids");
        QTest::addRow("op: amend by hand")
            << QStringLiteral("op")
            << QStringLiteral("INSERT INTO versions SELECT 50, 'u50', test_id, test_uuid, 2, 1, "
                              "created_utc, test_date, plate, vin, make_model, operator, site, station, "
                              "verdict, runs, content, sha256 FROM versions WHERE id = 1")
            << QStringLiteral("only a supervisor amends a test");
        QTest::addRow("op: chain entry out of order")
            << QStringLiteral("op")
            << QStringLiteral("INSERT INTO chain VALUES (1, 'version', 1, 'a', 'b', 'c')")
            << QStringLiteral("does not follow the newest entry");
        QTest::addRow("op: file under another hash")
            << QStringLiteral("op")
            << QStringLiteral("INSERT INTO store_files VALUES (repeat('a', 64), 1, 'x')")
            << QStringLiteral("store_files_content_addressed");
    }

    void noRoleChangesOrDeletesWhatIsSaved()
    {
        QFETCH(QString, login);
        QFETCH(QString, sql);
        QFETCH(QString, expected);
        static QString db;
        if (db.isEmpty()) {
            db = freshArchive();
            auto op = openAs(QStringLiteral("op"), db);
            auto sup = openAs(QStringLiteral("sup"), db);
            auto a = op->add(makeTest(QStringLiteral("京A·1"), QStringLiteral("V1"), QStringLiteral("A"), 11));
            QVERIFY(a);
            QVERIFY(op->add(makeTest(QStringLiteral("京A·2"), QStringLiteral("V2"), QStringLiteral("A"), 12)));
            QVERIFY(sup->voidTest(a->id, QStringLiteral("wrong car"), QStringLiteral("B")));
        }
        const QString error = m_pg->sqlAs(login, sql, db);
        QVERIFY2(error.contains(expected), qPrintable(QStringLiteral("got: ") + error));
        auto aud = openAs(QStringLiteral("aud"), db);
        const VerifyReport r = aud->verify();
        QVERIFY2(r.intact(), r.problems.empty() ? "" : qPrintable(r.problems.front().detail));
        QCOMPARE(r.entries, 3);
    }

    void theCliSaysWhatTheServerRefuses()
    {
        const QString db = freshArchive();
        QTemporaryDir tmp;
        const QString log = tmp.filePath(QStringLiteral("run.csv"));
        {
            QFile f(log);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(test::simulatedCsv(1, 21));
        }
        auto url = [&](const char *login) { return m_pg->url(QLatin1String(login), db); };
        CliRun add = cli({ QStringLiteral("archive"), QStringLiteral("add"), log, QStringLiteral("--lang"),
                           QStringLiteral("en"), QStringLiteral("--db"), url("op") });
        QVERIFY2(add.code == 0, qPrintable(add.err));
        QCOMPARE(add.out.trimmed(), QStringLiteral("1"));
        CliRun audAdd = cli({ QStringLiteral("archive"), QStringLiteral("add"), log, QStringLiteral("--duplicate"),
                              QStringLiteral("--db"), url("aud") });
        QCOMPARE(audAdd.code, 3);
        QVERIFY2(audAdd.err.contains(QLatin1String("does not let the login aud save tests: that needs the role "
                                                   "brakelab_operator or brakelab_supervisor")),
                 qPrintable(audAdd.err));
        CliRun opVoid = cli({ QStringLiteral("archive"), QStringLiteral("void"), QStringLiteral("1"),
                              QStringLiteral("--reason"), QStringLiteral("x"), QStringLiteral("--db"), url("op") });
        QCOMPARE(opVoid.code, 3);
        QVERIFY2(opVoid.err.contains(QLatin1String("does not let the login op void tests: that needs the role "
                                                   "brakelab_supervisor")),
                 qPrintable(opVoid.err));
        QTemporaryFile meta;
        QVERIFY(meta.open());
        meta.write(R"({"plate": "粤B·12354"})");
        meta.close();
        CliRun opAmend = cli({ QStringLiteral("archive"), QStringLiteral("amend"), QStringLiteral("1"),
                               QStringLiteral("--meta"), meta.fileName(), QStringLiteral("--reason"),
                               QStringLiteral("typo"), QStringLiteral("--db"), url("op") });
        QCOMPARE(opAmend.code, 3);
        QVERIFY2(opAmend.err.contains(QLatin1String("only a supervisor amends a test: the login op is not "
                                                    "in the role brakelab_supervisor")),
                 qPrintable(opAmend.err));
        CliRun audVoid = cli({ QStringLiteral("archive"), QStringLiteral("void"), QStringLiteral("1"),
                               QStringLiteral("--reason"), QStringLiteral("x"), QStringLiteral("--db"), url("aud") });
        QCOMPARE(audVoid.code, 3);
        QVERIFY(audVoid.err.contains(QLatin1String("does not let the login aud void tests")));
        CliRun opGrant = cli({ QStringLiteral("archive"), QStringLiteral("grant"), QStringLiteral("op"),
                               QStringLiteral("--role"), QStringLiteral("supervisor"), QStringLiteral("--db"), url("op") });
        QCOMPARE(opGrant.code, 3);
        QVERIFY2(opGrant.err.contains(QLatin1String("refuses")), qPrintable(opGrant.err));
        CliRun supAmend = cli({ QStringLiteral("archive"), QStringLiteral("amend"), QStringLiteral("1"),
                                QStringLiteral("--meta"), meta.fileName(), QStringLiteral("--reason"),
                                QStringLiteral("typo"), QStringLiteral("--db"), url("sup") });
        QVERIFY2(supAmend.code == 0, qPrintable(supAmend.err));
        CliRun supVoid = cli({ QStringLiteral("archive"), QStringLiteral("void"), QStringLiteral("2"),
                               QStringLiteral("--reason"), QStringLiteral("wrong car"), QStringLiteral("--db"), url("sup") });
        QVERIFY2(supVoid.code == 0, qPrintable(supVoid.err));
        CliRun show = cli({ QStringLiteral("archive"), QStringLiteral("show"), QStringLiteral("2"),
                            QStringLiteral("--db"), url("aud") });
        QVERIFY(show.out.contains(QLatin1String("Saved on the server by the login sup")));
        CliRun verify = cli({ QStringLiteral("archive"), QStringLiteral("verify"), QStringLiteral("--db"), url("aud") });
        QVERIFY2(verify.code == 0, qPrintable(verify.out + verify.err));
        QVERIFY(verify.out.startsWith(QLatin1String("intact: 3 chain entries (2 test versions, 1 void marks)")));
        // init and grant through the CLI.
        QVERIFY(m_pg->createDatabase(QStringLiteral("bycli")));
        CliRun init = cli({ QStringLiteral("archive"), QStringLiteral("init"), QStringLiteral("--db"),
                            m_pg->url(test::PgTestServer::admin(), QStringLiteral("bycli")) });
        QVERIFY2(init.code == 0, qPrintable(init.err));
        CliRun grant = cli({ QStringLiteral("archive"), QStringLiteral("grant"), QStringLiteral("op2"),
                             QStringLiteral("--role"), QStringLiteral("auditor"), QStringLiteral("--db"),
                             m_pg->url(test::PgTestServer::admin(), QStringLiteral("bycli")) });
        QVERIFY2(grant.code == 0, qPrintable(grant.err));
        QVERIFY(grant.err.isEmpty()); // no notices of the server on the terminal
        CliRun bad = cli({ QStringLiteral("archive"), QStringLiteral("grant"), QStringLiteral("op2"),
                           QStringLiteral("--role"), QStringLiteral("boss"), QStringLiteral("--db"),
                           m_pg->url(test::PgTestServer::admin(), QStringLiteral("bycli")) });
        QCOMPARE(bad.code, 2);
    }

    void verifyFindsWhatASuperuserChanged()
    {
        const QString db = freshArchive();
        auto op = openAs(QStringLiteral("op"), db);
        QVERIFY(op->add(makeTest(QStringLiteral("京A·3"), QStringLiteral("V3"), QStringLiteral("A"), 13)));
        QVERIFY(op->add(makeTest(QStringLiteral("京A·4"), QStringLiteral("V4"), QStringLiteral("A"), 14)));
        for (const char *sql :
             { "ALTER TABLE versions DISABLE TRIGGER versions_no_change",
               "UPDATE versions SET plate = '京A·9' WHERE id = 1",
               "ALTER TABLE store_files DISABLE TRIGGER store_files_no_change",
               "ALTER TABLE store_files DROP CONSTRAINT store_files_content_addressed",
               "UPDATE store_files SET bytes = 'x', size_bytes = 1 WHERE sha256 = (SELECT sha256 "
               "FROM version_files WHERE version_id = 2 AND role = 'log')",
               "GRANT DELETE ON chain TO brakelab_operator" })
            QCOMPARE(m_pg->adminSql(QString::fromUtf8(sql), db), QString());
        const VerifyReport r = op->verify();
        QStringList kinds;
        for (const VerifyProblem &p : r.problems)
            kinds << p.kind + u':' + p.detail;
        const QString all = kinds.join(u'\n');
        QVERIFY2(all.contains(QLatin1String("guard:the protection versions_no_change was removed")), qPrintable(all));
        QVERIFY2(all.contains(QString::fromUtf8("row:test 1: plate '京A·9' in the table differs")), qPrintable(all));
        QVERIFY2(all.contains(QLatin1String("store_changed:stored file")), qPrintable(all));
        QVERIFY2(all.contains(QLatin1String("brakelab_operator was given the right to delete the table chain")),
                 qPrintable(all));
    }

    void syncUploadsEveryTestOnceWhateverHappens()
    {
        const QString db = freshArchive();
        QTemporaryDir tmp;
        const QString folder = tmp.filePath(QStringLiteral("laptop"));
        auto local = Archive::open(folder);
        QVERIFY(local);
        auto addLocal = [&](int from, int to) {
            for (int i = from; i < to; ++i)
                if (!(*local)->add(makeTest(QStringLiteral("川A·%1").arg(i, 5, 10, QLatin1Char('0')),
                                            QStringLiteral("VIN%1").arg(i), QStringLiteral("赵六"),
                                            100 + i, 1 + i % 28)))
                    return false;
            return true;
        };
        QVERIFY(addLocal(0, 20));
        // Amended and voided on the laptop (a folder archive has no roles).
        auto amended = (*local)->amend(3, makeTest(QStringLiteral("川A·00003X"), QStringLiteral("VIN3"),
                                                   QStringLiteral("赵六"), 103, 4),
                                       QStringLiteral("plate misread"), QStringLiteral("赵六"));
        QVERIFY(amended);
        QVERIFY((*local)->voidTest(5, QStringLiteral("wrong vehicle"), QStringLiteral("赵六")));
        const QString sup = m_pg->url(QStringLiteral("sup"), db);
        auto sync = [&](const QString &url) {
            return cli({ QStringLiteral("archive"), QStringLiteral("sync"), QStringLiteral("--from"), folder,
                         QStringLiteral("--db"), url });
        };
        CliRun first = sync(sup);
        QVERIFY2(first.code == 0, qPrintable(first.err));
        QVERIFY2(first.out.contains(QLatin1String("21 test versions and 1 void marks uploaded, 0 found on "
                                                  "the server, 0 synced before, 0 refused")),
                 qPrintable(first.out));
        CliRun second = sync(sup);
        QVERIFY2(second.code == 0, qPrintable(second.err));
        QVERIFY2(second.out.contains(QLatin1String("0 test versions and 0 void marks uploaded, 0 found on "
                                                   "the server, 22 synced before")),
                 qPrintable(second.out));
        // More tests, and a sync killed in the middle.
        QVERIFY(addLocal(20, 50));
        QProcess killed;
        killed.setProcessChannelMode(QProcess::SeparateChannels);
        killed.start(QStringLiteral(BRAKELAB_CLI),
                     { QStringLiteral("archive"), QStringLiteral("sync"), QStringLiteral("--from"), folder,
                       QStringLiteral("--db"), sup });
        QVERIFY(killed.waitForStarted());
        QByteArray seen;
        while (seen.count("uploaded test") < 10 && killed.state() == QProcess::Running) {
            killed.waitForReadyRead(10000);
            seen += killed.readAllStandardOutput();
        }
        killed.kill(); // SIGKILL
        killed.waitForFinished();
        QVERIFY2(seen.count("uploaded test") >= 10, seen.constData());
        QVERIFY2(!seen.contains("synced "), "the sync ended before it was killed");
        CliRun third = sync(sup);
        QVERIFY2(third.code == 0, qPrintable(third.err));
        CliRun fourth = sync(sup);
        QVERIFY2(fourth.out.contains(QLatin1String("0 test versions and 0 void marks uploaded, 0 found on "
                                                   "the server, 52 synced before, 0 refused")),
                 qPrintable(fourth.out));
        // Every test once on the server, byte-identical, on one unbroken chain.
        const QStringList serverRows = m_pg->column(
            QStringLiteral("aud"), QStringLiteral("SELECT uuid || ' ' || sha256 FROM versions ORDER BY 1"), db);
        QStringList localRows;
        {
            auto all = (*local)->list(query([](ListQuery &x) { x.limit = 1000; }));
            QVERIFY(all);
            QCOMPARE(int(all->size()), 50);
            for (const TestSummary &t : *all) {
                QVERIFY(t.synced);
                auto versions = (*local)->history(t.testId);
                QVERIFY(versions);
                for (const ArchivedVersion &v : *versions)
                    localRows << v.uuid + u' ' + QString::fromLatin1(v.sha256Hex);
            }
        }
        localRows.sort();
        QCOMPARE(serverRows.size(), 51);
        QCOMPARE(serverRows, localRows);
        QCOMPARE(m_pg->column(QStringLiteral("aud"), QStringLiteral("SELECT count(*) FROM voids"), db),
                 QStringList { QStringLiteral("1") });
        auto server = openAs(QStringLiteral("aud"), db);
        const VerifyReport r = server->verify();
        QVERIFY2(r.intact(), r.problems.empty() ? "" : qPrintable(r.problems.front().detail));
        QCOMPARE(r.entries, 52);
        // The original save time and operator kept; the server records who uploaded.
        auto lv = (*local)->version(amended->id);
        auto onServer = server->list(query([](ListQuery &x) { x.plate = QStringLiteral("川A00003X"); }));
        QVERIFY(lv && onServer && onServer->size() == 1);
        auto sv = server->version(onServer->front().id);
        QVERIFY(sv);
        QCOMPARE(sv->content, lv->content);
        QCOMPARE(sv->created, lv->created);
        QCOMPARE(sv->version, 2);
        QCOMPARE(sv->savedBy, QStringLiteral("sup"));
        QCOMPARE(sv->meta().value(QLatin1String("operator")).toString(), QStringLiteral("赵六"));
        QVERIFY(server->version(*sv->previousId));
    }

    void anOperatorsSyncLeavesAmendmentsAndVoidsToASupervisor()
    {
        const QString db = freshArchive();
        QTemporaryDir tmp;
        const QString folder = tmp.filePath(QStringLiteral("laptop"));
        {
            auto local = Archive::open(folder);
            QVERIFY(local);
            auto a = (*local)->add(makeTest(QStringLiteral("藏A·1"), QStringLiteral("V1"), QStringLiteral("X"), 201));
            QVERIFY(a);
            QVERIFY((*local)->add(makeTest(QStringLiteral("藏A·2"), QStringLiteral("V2"), QStringLiteral("X"), 202)));
            QVERIFY((*local)->amend(a->id, makeTest(QStringLiteral("藏A·1B"), QStringLiteral("V1"), QStringLiteral("X"), 201),
                                    QStringLiteral("typo"), QStringLiteral("X")));
            QVERIFY((*local)->voidTest(2, QStringLiteral("wrong vehicle"), QStringLiteral("X")));
        }
        CliRun op = cli({ QStringLiteral("archive"), QStringLiteral("sync"), QStringLiteral("--from"), folder,
                          QStringLiteral("--db"), m_pg->url(QStringLiteral("op"), db) });
        QCOMPARE(op.code, 1);
        QVERIFY2(op.out.contains(QLatin1String("2 test versions and 0 void marks uploaded")), qPrintable(op.out));
        QVERIFY2(op.err.contains(QLatin1String("test 3 (version 2) was not uploaded: the archive server"))
                     && op.err.contains(QLatin1String("only a supervisor amends a test")),
                 qPrintable(op.err));
        QVERIFY2(op.err.contains(QLatin1String("does not let the login op void tests")), qPrintable(op.err));
        CliRun sup = cli({ QStringLiteral("archive"), QStringLiteral("sync"), QStringLiteral("--from"), folder,
                           QStringLiteral("--db"), m_pg->url(QStringLiteral("sup"), db) });
        QVERIFY2(sup.code == 0, qPrintable(sup.err));
        QVERIFY2(sup.out.contains(QLatin1String("1 test versions and 1 void marks uploaded, 0 found on the "
                                                "server, 2 synced before, 0 refused")),
                 qPrintable(sup.out));
        QVERIFY(openAs(QStringLiteral("aud"), db)->verify().intact());
    }

    void signedOnALaptopVerifiedOnTheServer()
    {
        const QString db = freshArchive();
        QTemporaryDir tmp;
        const QString keyFile = tmp.filePath(QStringLiteral("station.key"));
        // The key's passphrase for keygen and every later use of the key by brakelab-cli.
        qputenv("BRAKELAB_KEY_PASSPHRASE", "laptop key passphrase");
        CliRun keygen = cli({ QStringLiteral("keygen"), QStringLiteral("-o"), keyFile });
        QVERIFY2(keygen.code == 0, qPrintable(keygen.err));
        auto key = StationKey::load(keyFile, QByteArray("laptop key passphrase"));
        QVERIFY(key);
        QVERIFY(keygen.out.contains(key->fingerprint()));
        const QString folder = tmp.filePath(QStringLiteral("laptop"));
        {
            auto local = Archive::open(folder);
            QVERIFY(local);
            (*local)->setSigningKey(*key);
            QVERIFY((*local)->add(makeTest(QStringLiteral("黑A·1"), QStringLiteral("V1"), QStringLiteral("X"), 301)));
        }
        CliRun sync = cli({ QStringLiteral("archive"), QStringLiteral("sync"), QStringLiteral("--from"), folder,
                            QStringLiteral("--db"), m_pg->url(QStringLiteral("op"), db) });
        QVERIFY2(sync.code == 0, qPrintable(sync.err));
        // Saved on the server with the key too.
        const QString log = tmp.filePath(QStringLiteral("run.csv"));
        {
            QFile f(log);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(test::simulatedCsv(1, 302));
        }
        CliRun add = cli({ QStringLiteral("archive"), QStringLiteral("add"), log, QStringLiteral("--key"), keyFile,
                           QStringLiteral("--db"), m_pg->url(QStringLiteral("op"), db) });
        QVERIFY2(add.code == 0, qPrintable(add.err));
        CliRun verify = cli({ QStringLiteral("archive"), QStringLiteral("verify"), QStringLiteral("--db"),
                              m_pg->url(QStringLiteral("aud"), db) });
        QVERIFY2(verify.code == 0, qPrintable(verify.out + verify.err));
        QVERIFY2(verify.out.contains(QStringLiteral("signed: 2 by the station key %1").arg(key->fingerprint())),
                 qPrintable(verify.out));
        auto v = openAs(QStringLiteral("aud"), db)->version(1);
        QVERIFY(v && v->signature && v->signature->valid);
        // Re-hashed but not re-signed, by a superuser with the guards off: refuted.
        for (const char *sql :
             { "ALTER TABLE versions DISABLE TRIGGER versions_no_change",
               "UPDATE versions SET content = replace(content, '\"make_model\":\"Demo sedan\"', "
               "'\"make_model\":\"Demo truck\"'), make_model = 'Demo truck' WHERE id = 1",
               "UPDATE versions SET sha256 = encode(sha256(convert_to(content, 'UTF8')), 'hex') WHERE id = 1" })
            QCOMPARE(m_pg->adminSql(QString::fromUtf8(sql), db), QString());
        const VerifyReport r = openAs(QStringLiteral("aud"), db)->verify();
        QStringList found;
        for (const VerifyProblem &p : r.problems)
            found << p.kind + QStringLiteral(": ") + p.detail;
        QVERIFY2(found.join(u'\n').contains(QStringLiteral("signature: test 1: its signature by %1").arg(key->fingerprint())),
                 qPrintable(found.join(u'\n')));
    }

    void threeLaptopsSavingAtOnceKeepOneChain()
    {
        const QString db = freshArchive();
        constexpr int kPerWriter = 200;
        std::vector<std::unique_ptr<QProcess>> writers;
        for (const char *tag : { "A", "B", "C" }) {
            auto p = std::make_unique<QProcess>();
            p->setProcessChannelMode(QProcess::MergedChannels);
            p->start(QStringLiteral(BRAKELAB_ARCHIVE_WRITER),
                     { QStringLiteral("save-loop"), m_pg->url(QStringLiteral("op"), db),
                       QString::number(kPerWriter), QLatin1String(tag) });
            QVERIFY(p->waitForStarted());
            writers.push_back(std::move(p));
        }
        for (auto &p : writers) {
            QVERIFY(p->waitForFinished(300000));
            const QByteArray out = p->readAll();
            QVERIFY2(p->exitCode() == 0, out.right(300).constData());
            QCOMPARE(out.count("saved "), kPerWriter);
        }
        auto aud = openAs(QStringLiteral("aud"), db);
        const VerifyReport r = aud->verify();
        QVERIFY2(r.intact(), r.problems.empty() ? "" : qPrintable(r.problems.front().detail));
        QCOMPARE(r.entries, 3 * kPerWriter);
        QCOMPARE(r.versions, 3 * kPerWriter);
        auto all = aud->list(query([](ListQuery &x) { x.limit = 10000; }));
        QVERIFY(all);
        QCOMPARE(int(all->size()), 3 * kPerWriter);
    }
};

QTEST_GUILESS_MAIN(TestArchiveServer)
#include "tst_archive_server.moc"
