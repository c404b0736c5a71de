// SPDX-License-Identifier: GPL-3.0-or-later
// The connection to the station server (docs/archive.md, "The connection to the server"): the
// parameters of a server address and the rules checked before connecting (no server needed),
// then a throwaway PostgreSQL with ssl = on, certificates made by openssl and hostssl-only rules
// (pg_test_server.h, Tls::On), started once for the program: verified connections work (password
// and client certificate), each failing check is refused with its own message. The server tests
// skip, saying why, without PostgreSQL or openssl.
#include "archive_test_support.h"
#include "pg_test_server.h"

#include "core/archive/archive.h"
#include "core/archive/server_address.h"

#include <QElapsedTimer>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <memory>

using namespace brakelab;
using namespace brakelab::archive;
using core::MessageCode;

namespace {

struct CliRun {
    int code = -1;
    QString out, err;
};

NewTest makeTest(const QString &plate, const QString &op, int seed)
{
    const core::Session s = test::sessionOf(
        { { QStringLiteral("run-%1.csv").arg(seed), test::simulatedCsv(2, quint64(seed)) } },
        test::formFor(plate, QStringLiteral("VIN%1").arg(seed), op,
                      QDateTime(QDate(2025, 6, 2), QTime(10, 0))));
    return newTestFromSession(s, {}, QByteArray("%PDF-1.4 record of ") + plate.toUtf8(),
                              QStringLiteral("en"));
}

/// The message of a failed parse or open (None when it did not fail).
template<typename T>
MessageCode messageOf(const ArchiveResult<T> &r)
{
    return r ? MessageCode::None : r.error().message;
}

QString writeFile(const QTemporaryDir &dir, const QString &name, QFileDevice::Permissions perm)
{
    const QString path = dir.filePath(name);
    QFile f(path);
    f.open(QIODevice::WriteOnly);
    f.write("-----BEGIN PRIVATE KEY-----\n");
    f.close();
    QFile::setPermissions(path, perm);
    return path;
}

} // namespace

class TestArchiveTls : public QObject
{
    Q_OBJECT

    std::unique_ptr<test::PgTestServer> m_pg;
    QString m_db;

    CliRun cli(const QStringList &args, const QString &archiveVariable = {}) const
    {
        QProcess p;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
        if (!archiveVariable.isEmpty())
            env.insert(QStringLiteral("BRAKELAB_ARCHIVE"), archiveVariable);
        p.setProcessEnvironment(env);
        p.start(QStringLiteral(BRAKELAB_CLI), args);
        p.waitForFinished(120000);
        return { p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1,
                 QString::fromUtf8(p.readAllStandardOutput()),
                 QString::fromUtf8(p.readAllStandardError()) };
    }

    /// The address of `login` with the station's CA replaced by `ca` (a file of the test).
    QString withCa(const QString &login, const QString &ca) const
    {
        return m_pg->tlsUrl(login, m_db).replace(m_pg->tlsFile(QStringLiteral("ca.crt")),
                                                 m_pg->tlsFile(ca));
    }

    /// The client certificate NAME.crt / NAME.key of the test as parameters.
    QString clientCert(const QString &name) const
    {
        return QStringLiteral("&sslcert=%1&sslkey=%2")
            .arg(m_pg->tlsFile(name + QStringLiteral(".crt")),
                 m_pg->tlsFile(name + QStringLiteral(".key")));
    }

    bool serverReady()
    {
        return m_pg && m_pg->available() && !m_db.isEmpty();
    }

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        m_pg = std::make_unique<test::PgTestServer>(test::PgTestServer::Tls::On);
        if (!m_pg->available()) {
            qWarning("the server tests skip: %s", qPrintable(m_pg->why()));
            return;
        }
        for (const QString &login : { QStringLiteral("op"), QStringLiteral("sup"),
                                      test::PgTestServer::certLogin() })
            QVERIFY(m_pg->createLogin(login));
        QVERIFY(m_pg->createDatabase(QStringLiteral("station")));
        // archive init over the verified connection, as the administrator (password).
        CliRun init = cli({ QStringLiteral("archive"), QStringLiteral("init"), QStringLiteral("--db"),
                            m_pg->tlsUrl(test::PgTestServer::admin(), QStringLiteral("station")) });
        QVERIFY2(init.code == 0, qPrintable(init.out + init.err));
        // The settings that go with it: TLS on, hostssl lines for the three roles by password and
        // by certificate, and no host line.
        QVERIFY(init.out.contains(QLatin1String("    ssl = on\n")));
        QVERIFY(init.out.contains(QLatin1String("ssl_ca_file = ")));
        for (const char *role : { "operator", "supervisor", "auditor" })
            for (const char *method : { "scram-sha-256", "cert" })
                QVERIFY2(init.out.contains(QStringLiteral("hostssl station +brakelab_%1 samenet %2\n")
                                               .arg(QLatin1String(role), QLatin1String(method))),
                         qPrintable(init.out));
        QVERIFY(!init.out.contains(QLatin1String("\n    host ")));
        for (const auto &[login, role] : { std::pair { "op", "operator" },
                                           std::pair { "sup", "supervisor" },
                                           std::pair { "certop", "operator" } }) {
            CliRun grant = cli({ QStringLiteral("archive"), QStringLiteral("grant"),
                                 QLatin1String(login), QStringLiteral("--role"), QLatin1String(role),
                                 QStringLiteral("--db"),
                                 m_pg->tlsUrl(test::PgTestServer::admin(), QStringLiteral("station")) });
            QVERIFY2(grant.code == 0, qPrintable(grant.err));
        }
        m_db = QStringLiteral("station");
    }

    void cleanupTestCase() { m_pg.reset(); }

    // ---- the address (no server) ----------------------------------------------------------

    void parametersAreParsedShownAndPassedToLibpq()
    {
        auto a = ServerAddress::parse(QStringLiteral(
            "postgresql://lina@dbhost/brakelab?sslmode=verify-full&sslrootcert=/etc/brakelab/"
            "station-ca.crt&connect_timeout=5"));
        QVERIFY(a);
        QCOMPARE(a->host, QStringLiteral("dbhost"));
        QCOMPARE(a->database, QStringLiteral("brakelab"));
        QCOMPARE(a->parameters.size(), 3);
        QCOMPARE(a->parameter(QStringLiteral("sslmode")), QStringLiteral("verify-full"));
        QCOMPARE(a->parameter(QStringLiteral("sslrootcert")),
                 QStringLiteral("/etc/brakelab/station-ca.crt"));
        QCOMPARE(a->parameter(QStringLiteral("sslcert")), QString());
        QCOMPARE(a->toString(), QStringLiteral("postgresql://lina@dbhost:5432/brakelab?sslmode="
                                               "verify-full&sslrootcert=/etc/brakelab/station-ca.crt"
                                               "&connect_timeout=5"));
        QCOMPARE(a->serverName(), QStringLiteral("postgresql://lina@dbhost:5432/brakelab"));
        QCOMPARE(a->connectOptions(), QStringLiteral("sslmode='verify-full';sslrootcert='/etc/"
                                                     "brakelab/station-ca.crt';connect_timeout='5'"));
        // A file name with a space and a quote: percent-encoded in the address, quoted for libpq.
        auto q = ServerAddress::parse(QStringLiteral(
            "postgresql://lina@localhost/b?sslrootcert=/media/usb%20stick/lina's%20ca.crt"));
        QVERIFY(q);
        QCOMPARE(q->parameter(QStringLiteral("sslrootcert")),
                 QStringLiteral("/media/usb stick/lina's ca.crt"));
        QCOMPARE(q->connectOptions(), QStringLiteral("sslrootcert='/media/usb stick/lina\\'s ca.crt'"));
        auto back = ServerAddress::parse(q->toString());
        QVERIFY(back);
        QCOMPARE(back->parameter(QStringLiteral("sslrootcert")),
                 QStringLiteral("/media/usb stick/lina's ca.crt"));
        // setParameter replaces, appends, removes.
        ServerAddress s = *a;
        s.setParameter(QStringLiteral("sslmode"), QStringLiteral("verify-ca"));
        s.setParameter(QStringLiteral("sslcrl"), QStringLiteral("/etc/brakelab/station.crl"));
        s.setParameter(QStringLiteral("connect_timeout"), QString());
        QCOMPARE(s.toString(), QStringLiteral("postgresql://lina@dbhost:5432/brakelab?sslmode="
                                              "verify-ca&sslrootcert=/etc/brakelab/station-ca.crt"
                                              "&sslcrl=/etc/brakelab/station.crl"));
    }

    void parametersNotTakenAreRefused()
    {
        const QString base = QStringLiteral("postgresql://lina@dbhost/brakelab?");
        auto refused = [&](const QString &query) {
            return ServerAddress::parse(base + query);
        };
        for (const char *q : { "password=secret", "sslmode=verify-full&password=x", "PASSWORD=x" })
            QCOMPARE(messageOf(refused(QLatin1String(q))), MessageCode::ArchiveAddressPassword);
        QCOMPARE(messageOf(ServerAddress::parse(QStringLiteral("postgresql://lina:pw@dbhost/b"))),
                 MessageCode::ArchiveAddressPassword);
        for (const char *q : { "passfile=/tmp/p", "options=-c%20x", "host=elsewhere",
                               "sslmode=verify", "sslmode=", "sslmode=require&sslmode=verify-full",
                               "connect_timeout=soon", "connect_timeout=-1",
                               "sslcert=/tmp/c.crt", "sslkey=/tmp/c.key",
                               "application_name=a%3Bsslmode%3Ddisable" }) {
            auto r = refused(QLatin1String(q));
            QCOMPARE(messageOf(r), MessageCode::ArchiveAddressParameter);
        }
        auto r = refused(QStringLiteral("passfile=/tmp/p"));
        QCOMPARE(r.error().args.value(0), QStringLiteral("passfile"));
        QVERIFY(r.error().detail.contains(QLatin1String("sslrootcert")));
        QCOMPARE(refused(QStringLiteral("sslcert=/tmp/c.crt")).error().args.value(0),
                 QStringLiteral("sslcert"));
    }

    void onlyTheLoopbackMayGoUnencrypted()
    {
        for (const char *h : { "localhost", "127.0.0.1", "127.4.5.6", "[::1]", "LOCALHOST" }) {
            auto a = ServerAddress::parse(QStringLiteral("postgresql://lina@%1/b").arg(QLatin1String(h)));
            QVERIFY2(a && a->isLoopback(), h);
            QVERIFY(!a->checkSecurity());
        }
        // A Unix socket folder, as libpq writes it.
        auto socket = ServerAddress::parse(QStringLiteral("postgresql://lina@%2Fvar%2Frun%2Fpostgresql:5433/b"));
        QVERIFY(socket);
        QCOMPARE(socket->host, QStringLiteral("/var/run/postgresql"));
        QCOMPARE(socket->port, 5433);
        QVERIFY(socket->isLoopback());
        QVERIFY(!socket->checkSecurity());
        QCOMPARE(socket->toString(), QStringLiteral("postgresql://lina@%2Fvar%2Frun%2Fpostgresql:5433/b"));
        for (const char *h : { "dbhost", "192.168.1.20", "128.0.0.1", "localhost.example.net",
                               "[2001:db8::1]", "127.0.0.1.example.net" }) {
            auto a = ServerAddress::parse(QStringLiteral("postgresql://lina@%1/b").arg(QLatin1String(h)));
            QVERIFY2(a && !a->isLoopback(), h);
            auto e = a->checkSecurity();
            QVERIFY(e);
            QCOMPARE(e->message, MessageCode::ArchiveTlsRequired);
            QCOMPARE(e->args.value(0), a->serverName());
            QCOMPARE(e->args.value(2), QString()); // no sslmode asked for
        }
        QTemporaryDir dir;
        const QString ca = writeFile(dir, QStringLiteral("ca.crt"),
                                     QFileDevice::ReadOwner | QFileDevice::WriteOwner);
        auto check = [&](const QString &query) {
            return ServerAddress::parse(QStringLiteral("postgresql://lina@dbhost/b?") + query)
                ->checkSecurity();
        };
        for (const char *mode : { "disable", "allow", "prefer", "require" }) {
            auto e = check(QStringLiteral("sslmode=%1&sslrootcert=%2").arg(QLatin1String(mode), ca));
            QVERIFY(e);
            QCOMPARE(e->message, MessageCode::ArchiveTlsRequired);
            QCOMPARE(e->args.value(1), QStringLiteral("dbhost"));
            QCOMPARE(e->args.value(2), QLatin1String(mode));
            QVERIFY(e->detail.contains(QLatin1String("sslmode=verify-full")));
        }
        QCOMPARE(check(QStringLiteral("sslmode=verify-full"))->message, MessageCode::ArchiveTlsRequired);
        auto missing = check(QStringLiteral("sslmode=verify-full&sslrootcert=") + ca + u'x');
        QVERIFY(missing);
        QCOMPARE(missing->message, MessageCode::ArchiveTlsFileMissing);
        QCOMPARE(missing->args, (QStringList { QStringLiteral("sslrootcert"), ca + u'x' }));
        QVERIFY(!check(QStringLiteral("sslmode=verify-full&sslrootcert=") + ca));
        QVERIFY(!check(QStringLiteral("sslmode=verify-ca&sslrootcert=") + ca));
        QCOMPARE(check(QStringLiteral("sslmode=verify-full&sslrootcert=%1&sslcrl=%1.crl").arg(ca))
                     ->args.value(0),
                 QStringLiteral("sslcrl"));
    }

    void aRefusalComesBeforeAnyConnection()
    {
        // 192.0.2.1 (TEST-NET-1) answers nobody: a connection attempt would wait its time-out
        // (10 s); the refusal is immediate.
        QElapsedTimer t;
        t.start();
        auto a = Archive::open(QStringLiteral("postgresql://lina@192.0.2.1/brakelab?sslmode=require"));
        QCOMPARE(messageOf(a), MessageCode::ArchiveTlsRequired);
        QVERIFY2(t.elapsed() < 2000, qPrintable(QString::number(t.elapsed())));
        CliRun list = cli({ QStringLiteral("archive"), QStringLiteral("list"), QStringLiteral("--db"),
                            QStringLiteral("postgresql://lina@192.0.2.1/brakelab") });
        QVERIFY(list.code != 0);
        QVERIFY2(list.err.contains(QLatin1String("sslmode=verify-full&sslrootcert=FILE")),
                 qPrintable(list.err));
    }

    void theClientKeyMustBeTheOwnersOnly()
    {
        QTemporaryDir dir;
        const auto rw = QFileDevice::ReadOwner | QFileDevice::WriteOwner;
        QVERIFY(!ServerAddress::checkKeyFile(writeFile(dir, QStringLiteral("a.key"), rw)));
        const QString worldReadable = writeFile(dir, QStringLiteral("b.key"),
                                                rw | QFileDevice::ReadGroup | QFileDevice::ReadOther);
        auto e = ServerAddress::checkKeyFile(worldReadable);
        QVERIFY(e);
        QCOMPARE(e->message, MessageCode::ArchiveTlsKeyAccess);
        QCOMPARE(e->args.value(0), worldReadable);
        QCOMPARE(ServerAddress::checkKeyFile(writeFile(dir, QStringLiteral("c.key"),
                                                       rw | QFileDevice::WriteOther))
                     ->message,
                 MessageCode::ArchiveTlsKeyAccess);
        // Group-readable: libpq allows it only for a key owned by root (a system-wide one).
        const bool groupReadableAllowed = ::geteuid() == 0;
        QCOMPARE(!ServerAddress::checkKeyFile(writeFile(dir, QStringLiteral("d.key"),
                                                        rw | QFileDevice::ReadGroup)),
                 groupReadableAllowed);
        QCOMPARE(ServerAddress::checkKeyFile(dir.filePath(QStringLiteral("none.key")))->message,
                 MessageCode::ArchiveTlsFileMissing);
        // Through an address: refused before connecting.
        const QString crt = writeFile(dir, QStringLiteral("c.crt"), rw);
        auto a = ServerAddress::parse(QStringLiteral("postgresql://lina@localhost/b?sslcert=%1&sslkey=%2")
                                          .arg(crt, worldReadable));
        QVERIFY(a);
        QCOMPARE(a->checkSecurity()->message, MessageCode::ArchiveTlsKeyAccess);
    }

    // ---- against the TLS server -------------------------------------------------------------

    void aVerifiedConnectionSavesListsAndSyncs()
    {
        if (!serverReady())
            QSKIP(qPrintable(QStringLiteral("no TLS test server: ") + m_pg->why()));
        auto op = Archive::open(m_pg->tlsUrl(QStringLiteral("op"), m_db));
        QVERIFY2(op, qPrintable(op ? QString() : op.error().detail));
        QCOMPARE((*op)->login(), QStringLiteral("op"));
        auto saved = (*op)->add(makeTest(QStringLiteral("京A·T0001"), QStringLiteral("Lina"), 1));
        QVERIFY2(saved, qPrintable(saved ? QString() : saved.error().detail));
        auto sup = Archive::open(m_pg->tlsUrl(QStringLiteral("sup"), m_db));
        QVERIFY(sup);
        auto list = (*sup)->list({});
        QVERIFY(list);
        QCOMPARE(list->size(), size_t(1));
        QCOMPARE(list->front().plate, QStringLiteral("京A·T0001"));
        QCOMPARE(list->front().savedBy, QStringLiteral("op"));
        QVERIFY((*sup)->add(makeTest(QStringLiteral("京A·T0002"), QStringLiteral("Lina"), 2)));
        // The connection is encrypted: the server says so of this very session.
        QCOMPARE(m_pg->column(test::PgTestServer::admin(),
                              QStringLiteral("SELECT count(*) FROM pg_stat_ssl s JOIN "
                                             "pg_stat_activity a USING (pid) WHERE s.ssl AND "
                                             "a.usename = 'sup'"),
                              QStringLiteral("postgres")),
                 QStringList { QStringLiteral("1") });
        // A laptop's folder archive synced over it by the CLI.
        QTemporaryDir tmp;
        const QString folder = tmp.filePath(QStringLiteral("laptop"));
        {
            auto local = Archive::open(folder);
            QVERIFY(local);
            for (int i = 0; i < 3; ++i)
                QVERIFY((*local)->add(makeTest(QStringLiteral("川A·T%1").arg(i), QStringLiteral("赵六"),
                                               10 + i)));
        }
        CliRun sync = cli({ QStringLiteral("archive"), QStringLiteral("sync"), QStringLiteral("--from"),
                            folder, QStringLiteral("--db"), m_pg->tlsUrl(QStringLiteral("sup"), m_db) });
        QVERIFY2(sync.code == 0, qPrintable(sync.out + sync.err));
        QVERIFY2(sync.out.contains(QLatin1String("3 test versions and 0 void marks uploaded")),
                 qPrintable(sync.out));
        QCOMPARE((*sup)->list({})->size(), size_t(5));
        // A CA file whose name has a space and a quote: percent-encoded in the address, quoted
        // for libpq by BrakeLab.
        QTemporaryDir odd;
        QVERIFY(QDir().mkpath(odd.filePath(QStringLiteral("usb stick"))));
        const QString oddCa = odd.filePath(QStringLiteral("usb stick/lina's ca.crt"));
        QVERIFY(QFile::copy(m_pg->tlsFile(QStringLiteral("ca.crt")), oddCa));
        auto oddOpen = Archive::open(m_pg->tlsUrl(QStringLiteral("op"), m_db).replace(
            m_pg->tlsFile(QStringLiteral("ca.crt")),
            QString::fromLatin1(QUrl::toPercentEncoding(oddCa, "/"))));
        QVERIFY2(oddOpen, qPrintable(oddOpen ? QString() : oddOpen.error().detail));
        // BRAKELAB_ARCHIVE takes the full address too.
        CliRun listed = cli({ QStringLiteral("archive"), QStringLiteral("list") },
                          m_pg->tlsUrl(QStringLiteral("op"), m_db));
        QVERIFY2(listed.code == 0, qPrintable(listed.err));
        QVERIFY2(listed.out.count(QStringLiteral("川A·T")) == 3, qPrintable(listed.out));
        QVERIFY(listed.out.contains(QStringLiteral("京A·T0002")));
    }

    void aClientCertificateLogsIn()
    {
        if (!serverReady())
            QSKIP(qPrintable(QStringLiteral("no TLS test server: ") + m_pg->why()));
        const QString login = test::PgTestServer::certLogin();
        // No password on the way: pg_hba.conf takes this login by its certificate only.
        qunsetenv("PGPASSWORD");
        auto a = Archive::open(m_pg->tlsUrl(login, m_db, clientCert(login)));
        qputenv("PGPASSWORD", test::PgTestServer::password().toUtf8());
        QVERIFY2(a, qPrintable(a ? QString() : a.error().detail));
        QCOMPARE((*a)->login(), login);
        QVERIFY((*a)->add(makeTest(QStringLiteral("京A·C0001"), QStringLiteral("Lina"), 3)));
        // Without its certificate: asked for one.
        auto none = Archive::open(m_pg->tlsUrl(login, m_db));
        QCOMPARE(messageOf(none), MessageCode::ArchiveTlsClientNeeded);
        QCOMPARE(none.error().args.value(1), login);
    }

    void aRevokedOrForeignClientCertificateIsRefused()
    {
        if (!serverReady())
            QSKIP(qPrintable(QStringLiteral("no TLS test server: ") + m_pg->why()));
        const QString login = test::PgTestServer::certLogin();
        for (const QString &cert : { QStringLiteral("revoked"), QStringLiteral("foreign") }) {
            auto a = Archive::open(m_pg->tlsUrl(login, m_db, clientCert(cert)));
            QCOMPARE(messageOf(a), MessageCode::ArchiveTlsClientRefused);
            QCOMPARE(a.error().args.value(1), login);
            QVERIFY2(a.error().detail.contains(cert == QLatin1String("revoked")
                                                   ? QLatin1String("certificate revoked")
                                                   : QLatin1String("unknown ca")),
                     qPrintable(a.error().detail));
        }
    }

    void anotherCaAndAPlainConnectionAreRefused()
    {
        if (!serverReady())
            QSKIP(qPrintable(QStringLiteral("no TLS test server: ") + m_pg->why()));
        auto other = Archive::open(withCa(QStringLiteral("op"), QStringLiteral("foreign-ca.crt")));
        QCOMPARE(messageOf(other), MessageCode::ArchiveTlsUntrusted);
        QCOMPARE(other.error().args.value(1), m_pg->tlsFile(QStringLiteral("foreign-ca.crt")));
        // verify-ca checks the CA too.
        auto otherCa = Archive::open(withCa(QStringLiteral("op"), QStringLiteral("foreign-ca.crt"))
                                         .replace(QLatin1String("verify-full"),
                                                  QLatin1String("verify-ca")));
        QCOMPARE(messageOf(otherCa), MessageCode::ArchiveTlsUntrusted);
        // Unencrypted (allowed on the loopback by BrakeLab): the server's hostssl rules refuse.
        auto plain = Archive::open(QStringLiteral("postgresql://op@localhost:%1/%2?sslmode=disable")
                                       .arg(m_pg->port())
                                       .arg(m_db));
        QCOMPARE(messageOf(plain), MessageCode::ArchiveTlsRequired);
        QCOMPARE(plain.error().args.value(2), QStringLiteral("disable"));
    }

    void theServersOwnSocketNeedsNoTls()
    {
        if (!serverReady())
            QSKIP(qPrintable(QStringLiteral("no TLS test server: ") + m_pg->why()));
        // The Unix socket of the server (pg_hba.conf: local ... trust): on this machine, no TLS.
        const QString address = QStringLiteral("postgresql://op@")
            + QString::fromLatin1(QUrl::toPercentEncoding(m_pg->socketFolder())) + u':'
            + QString::number(m_pg->port()) + u'/' + m_db;
        auto a = Archive::open(address);
        QVERIFY2(a, qPrintable(a ? QString() : a.error().detail));
        QCOMPARE((*a)->login(), QStringLiteral("op"));
        QVERIFY((*a)->list({}));
    }

    /// Last: the server's certificate and TLS switched by reloading its settings.
    void anotherNameAnExpiredCertificateAndNoTlsAreRefused()
    {
        if (!serverReady())
            QSKIP(qPrintable(QStringLiteral("no TLS test server: ") + m_pg->why()));
        auto serve = [&](const QString &name) {
            return m_pg->reconfigure(
                { { QStringLiteral("ssl_cert_file"), m_pg->tlsFile(name + QStringLiteral(".crt")) },
                  { QStringLiteral("ssl_key_file"), m_pg->tlsFile(name + QStringLiteral(".key")) } });
        };
        QCOMPARE(serve(QStringLiteral("other-name")), QString());
        auto wrongHost = Archive::open(m_pg->tlsUrl(QStringLiteral("op"), m_db));
        QCOMPARE(messageOf(wrongHost), MessageCode::ArchiveTlsWrongHost);
        QCOMPARE(wrongHost.error().args.value(1), QStringLiteral("localhost"));
        QVERIFY(wrongHost.error().detail.contains(QLatin1String("archive.elsewhere.example")));
        // verify-ca does not check the name (the station's choice, given explicitly).
        auto caOnly = Archive::open(m_pg->tlsUrl(QStringLiteral("op"), m_db)
                                        .replace(QLatin1String("verify-full"), QLatin1String("verify-ca")));
        QVERIFY2(caOnly, qPrintable(caOnly ? QString() : caOnly.error().detail));
        caOnly->reset();

        QCOMPARE(serve(QStringLiteral("expired")), QString());
        auto expired = Archive::open(m_pg->tlsUrl(QStringLiteral("op"), m_db));
        QCOMPARE(messageOf(expired), MessageCode::ArchiveTlsExpired);

        QCOMPARE(m_pg->reconfigure({ { QStringLiteral("ssl"), QStringLiteral("off") } }), QString());
        auto noTls = Archive::open(m_pg->tlsUrl(QStringLiteral("op"), m_db));
        QCOMPARE(messageOf(noTls), MessageCode::ArchiveTlsNotOffered);

        // Back as it was: verified again.
        QCOMPARE(m_pg->reconfigure({ { QStringLiteral("ssl"), QStringLiteral("on") } }), QString());
        QCOMPARE(serve(QStringLiteral("server")), QString());
        QVERIFY(Archive::open(m_pg->tlsUrl(QStringLiteral("op"), m_db)));
    }
};

QTEST_GUILESS_MAIN(TestArchiveTls)
#include "tst_archive_tls.moc"
