// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// A throwaway PostgreSQL server for the tests of the archive on a server (header only): initdb
// and pg_ctl in a temporary folder, on a free port of 127.0.0.1, stopped and removed when the
// object goes. Started once per test program. Run as root (a container), the server runs as the
// unprivileged user "nobody" (PostgreSQL refuses root). The binaries are looked for in
// $BRAKELAB_PG_BIN, then /usr/lib/postgresql/15/bin; without them (or without Qt's QPSQL
// driver), available() is false and why() says what is missing: the tests skip.
//
// Logins: the administrator "brakelab_admin" (superuser, who runs archive init) and any made by
// createLogin(); every one has the password password(), asked by the server over TCP
// (scram-sha-256), found by libpq in PGPASSWORD, which the test program sets.
//
// With Tls::On (docs/archive.md, "The connection to the server"): `openssl` (Debian openssl)
// makes in the test's folder a station CA, a server certificate for "localhost", one for
// another name and one expired (both of the station's CA), a second, foreign CA, and client
// certificates (CN = the login) of the station's CA, one of them revoked in the CRL the server
// reads, and one of the foreign CA. The server runs with ssl = on and a pg_hba.conf of hostssl
// lines only (the login certLogin() by its certificate, every other by password); the test
// program's own administration goes through the server's Unix socket. Without openssl,
// available() is false and why() says so.

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QStandardPaths>
#include <QString>
#include <QTemporaryDir>
#include <QThread>

#include <arpa/inet.h>
#include <cerrno>
#include <csignal>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <memory>

namespace brakelab::test {

class PgTestServer
{
public:
    enum class Tls { Off, On };

    static QString password() { return QStringLiteral("brakelab-test-pw"); }
    static QString admin() { return QStringLiteral("brakelab_admin"); }
    /// The login that pg_hba.conf takes by its client certificate only (Tls::On).
    static QString certLogin() { return QStringLiteral("certop"); }

    explicit PgTestServer(Tls tls = Tls::Off)
        : m_tls(tls == Tls::On)
    {
        QString bin = qEnvironmentVariable("BRAKELAB_PG_BIN");
        if (bin.isEmpty())
            bin = QStringLiteral("/usr/lib/postgresql/15/bin");
        m_bin = bin;
        if (!QFileInfo(bin + QStringLiteral("/initdb")).isExecutable()
            || !QFileInfo(bin + QStringLiteral("/pg_ctl")).isExecutable()) {
            m_why = QStringLiteral("PostgreSQL is not installed (no initdb and pg_ctl in %1; "
                                   "Debian: postgresql-15)")
                        .arg(bin);
            return;
        }
        if (!QSqlDatabase::isDriverAvailable(QStringLiteral("QPSQL"))) {
            m_why = QStringLiteral("Qt's PostgreSQL driver is not installed (Debian: "
                                   "libqt6sql6-psql)");
            return;
        }
        if (m_tls && QStandardPaths::findExecutable(QStringLiteral("openssl")).isEmpty()) {
            m_why = QStringLiteral("openssl is not installed (Debian: openssl): no certificates "
                                   "for the TLS server");
            return;
        }
        m_asRoot = ::geteuid() == 0;
        stopLeftovers();
        m_dir = std::make_unique<QTemporaryDir>(QDir::tempPath() + QStringLiteral("/brakelab-pg-XXXXXX"));
        if (!m_dir->isValid()) {
            m_why = QStringLiteral("cannot create a temporary folder");
            return;
        }
        {
            // Whose server this is: a test program that crashed leaves it for the next one.
            QFile owner(m_dir->filePath(QStringLiteral("owner.pid")));
            if (owner.open(QIODevice::WriteOnly))
                owner.write(QByteArray::number(QCoreApplication::applicationPid()));
        }
        if (m_asRoot && !chownToNobody(m_dir->path())) {
            m_why = QStringLiteral("running as root, and the folder cannot be given to 'nobody'");
            return;
        }
        const QString pwfile = m_dir->filePath(QStringLiteral("pw"));
        {
            QFile f(pwfile);
            if (!f.open(QIODevice::WriteOnly))
                return;
            f.write(password().toUtf8() + '\n');
        }
        chownToNobody(pwfile);
        QString out;
        if (!run(QStringLiteral("initdb"),
                 { QStringLiteral("-D"), dataDir(), QStringLiteral("-U"), admin(),
                   QStringLiteral("--pwfile=") + pwfile, QStringLiteral("--auth-local=trust"),
                   QStringLiteral("--auth-host=scram-sha-256"), QStringLiteral("--encoding=UTF8"),
                   QStringLiteral("--locale=C"), QStringLiteral("-N") },
                 &out)) {
            m_why = QStringLiteral("initdb failed: ") + out.right(400);
            return;
        }
        QString serverOptions = QStringLiteral("-c listen_addresses=127.0.0.1");
        if (m_tls) {
            if (!makeCertificates(&out)) {
                m_why = QStringLiteral("openssl could not make the test's certificates: ")
                    + out.right(400);
                return;
            }
            QFile hba(dataDir() + QStringLiteral("/pg_hba.conf"));
            if (!hba.open(QIODevice::WriteOnly | QIODevice::Truncate)) {
                m_why = QStringLiteral("cannot write pg_hba.conf");
                return;
            }
            hba.write(QStringLiteral("local all all trust\n"
                                     "hostssl all %1 127.0.0.1/32 cert\n"
                                     "hostssl all %1 ::1/128 cert\n"
                                     "hostssl all all 127.0.0.1/32 scram-sha-256\n"
                                     "hostssl all all ::1/128 scram-sha-256\n")
                          .arg(certLogin())
                          .toUtf8());
            hba.close();
            // In postgresql.conf, not on the command line: ALTER SYSTEM (reconfigure()) can then
            // change them.
            QFile conf(dataDir() + QStringLiteral("/postgresql.conf"));
            if (!conf.open(QIODevice::Append)) {
                m_why = QStringLiteral("cannot write postgresql.conf");
                return;
            }
            conf.write(QStringLiteral("\nssl = on\nssl_cert_file = '%1'\nssl_key_file = '%2'\n"
                                      "ssl_ca_file = '%3'\nssl_crl_file = '%4'\n")
                           .arg(tlsFile(QStringLiteral("server.crt")),
                                tlsFile(QStringLiteral("server.key")),
                                tlsFile(QStringLiteral("ca.crt")), tlsFile(QStringLiteral("ca.crl")))
                           .toUtf8());
        }
        // A free port: the system gives one to a socket bound to port 0; taken by the server a
        // moment later (another program taking it meanwhile: a second try).
        for (int attempt = 0; attempt < 3 && !m_running; ++attempt) {
            m_port = freePort();
            m_running = run(QStringLiteral("pg_ctl"),
                            { QStringLiteral("-D"), dataDir(), QStringLiteral("-l"),
                              m_dir->filePath(QStringLiteral("server.log")), QStringLiteral("-w"),
                              QStringLiteral("-t"), QStringLiteral("60"), QStringLiteral("-o"),
                              QStringLiteral("-p %1 -k %2 %3 -c fsync=off -c "
                                             "synchronous_commit=off -c max_connections=40")
                                  .arg(m_port)
                                  .arg(m_dir->path(), serverOptions),
                              QStringLiteral("start") },
                            &out);
        }
        if (!m_running) {
            QFile log(m_dir->filePath(QStringLiteral("server.log")));
            log.open(QIODevice::ReadOnly);
            m_why = QStringLiteral("the PostgreSQL server did not start: ") + out.right(300)
                + QString::fromUtf8(log.readAll().right(400));
            return;
        }
        qputenv("PGPASSWORD", password().toUtf8());
        // ~/.pgpass of the user must not answer for the test's server.
        qputenv("PGPASSFILE", QFile::encodeName(m_dir->filePath(QStringLiteral("no-pgpass"))));
    }

    ~PgTestServer()
    {
        if (m_running)
            run(QStringLiteral("pg_ctl"), { QStringLiteral("-D"), dataDir(), QStringLiteral("-w"),
                                            QStringLiteral("-m"), QStringLiteral("immediate"),
                                            QStringLiteral("stop") },
                nullptr);
    }

    bool available() const { return m_running; }
    /// The folder of the server's Unix socket.
    QString socketFolder() const { return m_dir->path(); }
    QString why() const { return m_why; }
    int port() const { return m_port; }

    /// postgresql://USER@127.0.0.1:PORT/DATABASE
    QString url(const QString &user, const QString &database) const
    {
        return QStringLiteral("postgresql://%1@127.0.0.1:%2/%3").arg(user).arg(m_port).arg(database);
    }

    /// postgresql://USER@localhost:PORT/DATABASE?sslmode=verify-full&sslrootcert=CA, then
    /// `more` ("&sslcert=...") (Tls::On): the server verified against the station's CA.
    QString tlsUrl(const QString &user, const QString &database, const QString &more = {}) const
    {
        return QStringLiteral("postgresql://%1@localhost:%2/%3?sslmode=verify-full&sslrootcert=%4")
                   .arg(user)
                   .arg(m_port)
                   .arg(database, tlsFile(QStringLiteral("ca.crt")))
            + more;
    }

    /// A file of the test's certificates (Tls::On): ca.crt, ca.crl, server.crt/.key,
    /// other-name.crt/.key, expired.crt/.key, foreign-ca.crt, and per client (certop, revoked,
    /// foreign) NAME.crt and NAME.key (mode 0600).
    QString tlsFile(const QString &name) const
    {
        return m_dir->filePath(QStringLiteral("tls/") + name);
    }

    /// Sets server settings (ALTER SYSTEM, as the administrator over the Unix socket) and makes
    /// the server read them again; new connections get them. The error text, or empty.
    QString reconfigure(const QList<std::pair<QString, QString>> &settings) const
    {
        for (const auto &[name, value] : settings)
            if (const QString e = adminSql(
                    QStringLiteral("ALTER SYSTEM SET %1 = '%2'").arg(name, value));
                !e.isEmpty())
                return e;
        const QString e = adminSql(QStringLiteral("SELECT pg_reload_conf()"));
        // The postmaster reads its files on SIGHUP, a moment after the call returns.
        QThread::msleep(400);
        return e;
    }

    /// Runs SQL as the administrator in `database`; the error text, or empty.
    QString adminSql(const QString &sql, const QString &database = QStringLiteral("postgres")) const
    {
        return sqlAs(admin(), sql, database);
    }

    /// Runs SQL as `user` in `database` (a fresh connection); the server's error text, or empty.
    QString sqlAs(const QString &user, const QString &sql, const QString &database) const
    {
        QString error;
        connected(user, database, [&](QSqlDatabase &db) {
            if (!db.open()) {
                error = db.lastError().text();
                return;
            }
            QSqlQuery q(db);
            if (!q.exec(sql))
                error = q.lastError().databaseText().isEmpty() ? q.lastError().text()
                                                                : q.lastError().databaseText();
        });
        return error.simplified();
    }

    /// The first column of every row of a query, as `user` in `database`, as text.
    QStringList column(const QString &user, const QString &sql, const QString &database) const
    {
        QStringList out;
        connected(user, database, [&](QSqlDatabase &db) {
            if (!db.open())
                return;
            QSqlQuery q(db);
            if (q.exec(sql))
                while (q.next())
                    out << q.value(0).toString();
            else
                out << QStringLiteral("error: ") + q.lastError().text();
        });
        return out;
    }

    /// A new, empty database owned by the administrator.
    bool createDatabase(const QString &name) const
    {
        return adminSql(QStringLiteral("CREATE DATABASE \"%1\"").arg(name)).isEmpty();
    }

    /// A login (role with LOGIN) with password(); existing ones are kept.
    bool createLogin(const QString &name) const
    {
        const QString e = adminSql(
            QStringLiteral("CREATE ROLE \"%1\" LOGIN PASSWORD '%2'").arg(name, password()));
        return e.isEmpty() || e.contains(QLatin1String("already exists"));
    }

private:
    /// A connection of its own as `user` to `database` (not opened), given to `use`, then closed
    /// and removed.
    template<class Fn>
    void connected(const QString &user, const QString &database, Fn &&use) const
    {
        static int serial = 0;
        const QString name = QStringLiteral("pg-test-%1").arg(++serial);
        {
            QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QPSQL"), name);
            // TLS: over the Unix socket (local ... trust), the test's own administration.
            db.setHostName(m_tls ? m_dir->path() : QStringLiteral("127.0.0.1"));
            db.setPort(m_port);
            db.setUserName(user);
            db.setPassword(password());
            db.setDatabaseName(database);
            use(db);
            db.close();
        }
        QSqlDatabase::removeDatabase(name);
    }

    QString dataDir() const { return m_dir->filePath(QStringLiteral("data")); }

    /// The certificates of Tls::On, made with openssl in tls/ (EC P-256 keys: quick to make).
    bool makeCertificates(QString *out) const
    {
        const QString dir = m_dir->filePath(QStringLiteral("tls"));
        QDir().mkpath(dir + QStringLiteral("/issued"));
        auto write = [&](const QString &name, const QByteArray &text) {
            QFile f(dir + u'/' + name);
            return f.open(QIODevice::WriteOnly | QIODevice::Truncate) && f.write(text) == text.size();
        };
        // A CA of openssl's "ca" command: its database lets it revoke and date certificates.
        const QByteArray config = QStringLiteral(
            "[ca]\ndefault_ca = station\n[station]\ndir = %1\ndatabase = $dir/index.txt\n"
            "serial = $dir/serial\nnew_certs_dir = $dir/issued\ncertificate = $dir/ca.crt\n"
            "private_key = $dir/ca.key\ndefault_md = sha256\ndefault_days = 30\n"
            "default_crl_days = 30\npolicy = any\ncopy_extensions = copy\nunique_subject = no\n"
            "[any]\ncommonName = supplied\n").arg(dir).toUtf8();
        if (!write(QStringLiteral("ca.cnf"), config) || !write(QStringLiteral("index.txt"), {})
            || !write(QStringLiteral("serial"), "1000\n"))
            return false;
        auto openssl = [&](const QStringList &args) {
            QProcess p;
            p.setProcessChannelMode(QProcess::MergedChannels);
            p.setWorkingDirectory(dir);
            p.start(QStringLiteral("openssl"), args);
            p.waitForFinished(30000);
            if (p.exitStatus() != QProcess::NormalExit || p.exitCode() != 0) {
                *out = args.join(u' ') + QStringLiteral(": ") + QString::fromLocal8Bit(p.readAll());
                return false;
            }
            return true;
        };
        const QStringList ec { QStringLiteral("-newkey"), QStringLiteral("ec"),
                               QStringLiteral("-pkeyopt"),
                               QStringLiteral("ec_paramgen_curve:prime256v1"),
                               QStringLiteral("-nodes") };
        auto ca = [&](const QString &name, const QString &cn) {
            return openssl(QStringList { QStringLiteral("req"), QStringLiteral("-x509") } + ec
                           + QStringList { QStringLiteral("-keyout"), name + QStringLiteral(".key"),
                                           QStringLiteral("-out"), name + QStringLiteral(".crt"),
                                           QStringLiteral("-days"), QStringLiteral("30"),
                                           QStringLiteral("-subj"), QStringLiteral("/CN=") + cn });
        };
        // A request for `cn` (with a DNS name when `dns` is given), signed by the station's CA
        // (and dated, when `dates` are given) or self-signed into the foreign CA's name.
        auto issue = [&](const QString &name, const QString &cn, const QString &dns,
                         const QStringList &dates, bool foreign) {
            QStringList req = QStringList { QStringLiteral("req"), QStringLiteral("-new") } + ec
                + QStringList { QStringLiteral("-keyout"), name + QStringLiteral(".key"),
                                QStringLiteral("-out"), name + QStringLiteral(".csr"),
                                QStringLiteral("-subj"), QStringLiteral("/CN=") + cn };
            if (!dns.isEmpty())
                req << QStringLiteral("-addext") << QStringLiteral("subjectAltName=DNS:") + dns;
            if (!openssl(req))
                return false;
            if (foreign)
                return openssl({ QStringLiteral("x509"), QStringLiteral("-req"),
                                 QStringLiteral("-in"), name + QStringLiteral(".csr"),
                                 QStringLiteral("-CA"), QStringLiteral("foreign-ca.crt"),
                                 QStringLiteral("-CAkey"), QStringLiteral("foreign-ca.key"),
                                 QStringLiteral("-CAcreateserial"), QStringLiteral("-days"),
                                 QStringLiteral("30"), QStringLiteral("-out"),
                                 name + QStringLiteral(".crt") });
            return openssl(QStringList { QStringLiteral("ca"), QStringLiteral("-batch"),
                                         QStringLiteral("-config"), QStringLiteral("ca.cnf"),
                                         QStringLiteral("-notext"), QStringLiteral("-in"),
                                         name + QStringLiteral(".csr"), QStringLiteral("-out"),
                                         name + QStringLiteral(".crt") }
                           + dates);
        };
        const QStringList longAgo { QStringLiteral("-startdate"), QStringLiteral("20200101000000Z"),
                                    QStringLiteral("-enddate"), QStringLiteral("20200201000000Z") };
        if (!ca(QStringLiteral("ca"), QStringLiteral("Test station CA"))
            || !ca(QStringLiteral("foreign-ca"), QStringLiteral("Some other CA"))
            || !issue(QStringLiteral("server"), QStringLiteral("localhost"),
                      QStringLiteral("localhost"), {}, false)
            || !issue(QStringLiteral("other-name"), QStringLiteral("archive.elsewhere.example"),
                      QStringLiteral("archive.elsewhere.example"), {}, false)
            || !issue(QStringLiteral("expired"), QStringLiteral("localhost"),
                      QStringLiteral("localhost"), longAgo, false)
            || !issue(certLogin(), certLogin(), {}, {}, false)
            || !issue(QStringLiteral("revoked"), certLogin(), {}, {}, false)
            || !issue(QStringLiteral("foreign"), certLogin(), {}, {}, true)
            || !openssl({ QStringLiteral("ca"), QStringLiteral("-config"), QStringLiteral("ca.cnf"),
                          QStringLiteral("-revoke"), QStringLiteral("revoked.crt") })
            || !openssl({ QStringLiteral("ca"), QStringLiteral("-config"), QStringLiteral("ca.cnf"),
                          QStringLiteral("-gencrl"), QStringLiteral("-out"),
                          QStringLiteral("ca.crl") }))
            return false;
        // Keys readable by their owner only (libpq and the server insist); the server's by the
        // server's user.
        for (const QString &f : QDir(dir).entryList({ QStringLiteral("*.key") }, QDir::Files))
            QFile::setPermissions(dir + u'/' + f, QFileDevice::ReadOwner | QFileDevice::WriteOwner);
        if (m_asRoot)
            for (const QString &f : { QStringLiteral("server"), QStringLiteral("other-name"),
                                      QStringLiteral("expired") })
                if (!chownToNobody(dir + u'/' + f + QStringLiteral(".key")))
                    return false;
        return true;
    }

    /// Stops and removes the servers of test programs that died without doing it (a crash, a
    /// timeout of ctest).
    void stopLeftovers() const
    {
        const QDir tmp(QDir::tempPath());
        for (const QString &name : tmp.entryList({ QStringLiteral("brakelab-pg-*") }, QDir::Dirs)) {
            const QString dir = tmp.filePath(name);
            QFile owner(dir + QStringLiteral("/owner.pid"));
            if (!owner.open(QIODevice::ReadOnly))
                continue;
            const qint64 pid = owner.readAll().trimmed().toLongLong();
            if (pid <= 0 || ::kill(pid_t(pid), 0) == 0 || errno != ESRCH)
                continue;
            run(QStringLiteral("pg_ctl"), { QStringLiteral("-D"), dir + QStringLiteral("/data"),
                                            QStringLiteral("-w"), QStringLiteral("-m"),
                                            QStringLiteral("immediate"), QStringLiteral("stop") },
                nullptr);
            QDir(dir).removeRecursively();
        }
    }

    static bool chownToNobody(const QString &path)
    {
        return ::chown(QFile::encodeName(path).constData(), 65534, 65534) == 0;
    }

    static int freePort()
    {
        const int s = ::socket(AF_INET, SOCK_STREAM, 0);
        sockaddr_in a {};
        a.sin_family = AF_INET;
        a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        a.sin_port = 0;
        socklen_t len = sizeof a;
        int port = 0;
        if (::bind(s, reinterpret_cast<sockaddr *>(&a), sizeof a) == 0
            && ::getsockname(s, reinterpret_cast<sockaddr *>(&a), &len) == 0)
            port = ntohs(a.sin_port);
        ::close(s);
        return port;
    }

    bool run(const QString &tool, const QStringList &args, QString *out) const
    {
        QProcess p;
        p.setProcessChannelMode(QProcess::MergedChannels);
        const QString exe = m_bin + u'/' + tool;
        if (m_asRoot)
            p.start(QStringLiteral("setpriv"),
                    QStringList { QStringLiteral("--reuid=65534"), QStringLiteral("--regid=65534"),
                                  QStringLiteral("--clear-groups"), exe }
                        + args);
        else
            p.start(exe, args);
        if (!p.waitForStarted(10000)) {
            if (out)
                *out = p.errorString();
            return false;
        }
        p.waitForFinished(120000);
        if (out)
            *out = QString::fromLocal8Bit(p.readAll());
        return p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0;
    }

    QString m_bin;
    QString m_why;
    std::unique_ptr<QTemporaryDir> m_dir;
    bool m_tls = false;
    bool m_asRoot = false;
    bool m_running = false;
    int m_port = 0;
};

} // namespace brakelab::test
