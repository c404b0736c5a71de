// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/archive/db.h"

#include "core/archive/tls_probe.h"

#include <QAtomicInteger>
#include <QDir>
#include <QFileInfo>
#include <QRandomGenerator>
#include <QRegularExpression>
#include <QSqlError>
#include <QSqlRecord>
#include <QStorageInfo>
#include <QThread>
#include <QUrl>

namespace brakelab::archive {

namespace {

    QAtomicInteger<quint64> g_connectionSerial { 0 };

    /// Less than this free on the archive's file system makes an I/O error a full disk.
    constexpr qint64 kFullDiskBytes = 4 * 1024 * 1024;

    using core::MessageCode;

    ArchiveError error(ArchiveErrorCode code, MessageCode message, QStringList args = {})
    {
        return ArchiveError::coded(code, message, std::move(args));
    }

    /// libpq's words (PostgreSQL 15 with OpenSSL 3, found by connecting psql to a server set up
    /// each way, tests/archive/tst_archive_tls.cpp) for the connection's TLS failing: which check
    /// failed, for which host, in the operator's words. nullopt for any other failure.
    std::optional<ArchiveError> tlsError(const ServerAddress &address, const QString &driverText)
    {
        const QString text = driverText.simplified();
        const QString server = address.serverName();
        const QString what = QStringLiteral("cannot connect");
        auto has = [&](const char *words) {
            return text.contains(QLatin1String(words), Qt::CaseInsensitive);
        };
        if (has("server does not support SSL"))
            return error(ArchiveErrorCode::Io, MessageCode::ArchiveTlsNotOffered,
                { server, what, text });
        if (has("does not match host name"))
            return error(ArchiveErrorCode::Io, MessageCode::ArchiveTlsWrongHost,
                { server, address.host, what, text });
        // The server's own certificate: OpenSSL's verification on this side.
        if (has("certificate has expired") || has("certificate is not yet valid"))
            return error(ArchiveErrorCode::Io, MessageCode::ArchiveTlsExpired, { server, what, text });
        if (has("certificate verify failed")) {
            if (const std::optional<bool> expired = serverCertificateOutOfDate(address))
                if (*expired)
                    return error(ArchiveErrorCode::Io, MessageCode::ArchiveTlsExpired,
                        { server, what, text });
            return error(ArchiveErrorCode::Io, MessageCode::ArchiveTlsUntrusted,
                { server, address.parameter(QStringLiteral("sslrootcert")), what, text });
        }
        // This side's certificate, judged by the server (its TLS alert, or its pg_hba.conf).
        if (has("connection requires a valid client certificate"))
            return error(ArchiveErrorCode::PermissionDenied, MessageCode::ArchiveTlsClientNeeded,
                { server, address.user, what, text });
        if (has("alert unknown ca") || has("alert certificate revoked")
            || has("alert bad certificate") || has("alert certificate unknown")
            || has("alert certificate expired") || has("alert unsupported certificate")
            || has("certificate authentication failed"))
            return error(ArchiveErrorCode::PermissionDenied, MessageCode::ArchiveTlsClientRefused,
                { server, address.user, what, text });
        // A server that takes only encrypted connections (hostssl), asked without TLS.
        if (has("no pg_hba.conf entry") && has("no encryption"))
            return error(ArchiveErrorCode::PermissionDenied, MessageCode::ArchiveTlsRequired,
                { server, address.host, address.parameter(QStringLiteral("sslmode")) });
        return std::nullopt;
    }

} // namespace

Db::Db(const Dialect &dialect, QString file, Access access)
    : m_dialect(dialect)
    , m_file(std::move(file))
    , m_access(access)
    , m_thread(QThread::currentThread())
{
    // Named per object and thread: two archives (or two threads) never share a connection.
    m_connection = QStringLiteral("brakelab-archive-%1-%2")
                       .arg(++g_connectionSerial)
                       .arg(quintptr(m_thread), 0, 16);
}

Db::~Db()
{
    Q_ASSERT(QThread::currentThread() == m_thread);
    m_cache.clear(); // every query before the connection goes
    {
        QSqlDatabase db = QSqlDatabase::database(m_connection, false);
        if (db.isOpen())
            db.close();
    }
    QSqlDatabase::removeDatabase(m_connection);
}

ArchiveResult<std::unique_ptr<Db>> Db::open(const QString &file, Access access,
                                            const Dialect &dialect)
{
    if (!QSqlDatabase::isDriverAvailable(dialect.driver))
        return error(ArchiveErrorCode::Io, MessageCode::ArchiveDriverMissing,
            { dialect.driver, QStringLiteral("libqt6sql6-sqlite") });
    auto attempt = [&](bool fallback) -> ArchiveResult<std::unique_ptr<Db>> {
        std::unique_ptr<Db> d(new Db(dialect, file, access));
        QSqlDatabase db = QSqlDatabase::addDatabase(dialect.driver, d->m_connection);
        QString options = dialect.connectOptions;
        if (access == Access::ReadOnly)
            options += dialect.readOnlyOption;
        if (fallback) {
            db.setDatabaseName(dialect.readOnlyFallbackName.arg(
                QString::fromLatin1(QUrl::toPercentEncoding(QFileInfo(file).absoluteFilePath(), "/"))));
            options += dialect.readOnlyFallbackOption;
        } else {
            db.setDatabaseName(file);
        }
        db.setConnectOptions(options);
        if (!db.open()) {
            const QSqlError e = db.lastError();
            return d->classify(e.nativeErrorCode(),
                               e.databaseText().isEmpty() ? e.text() : e.databaseText(),
                               QStringLiteral("cannot open %1").arg(QDir::toNativeSeparators(file)));
        }
        for (const QString &sql : dialect.onOpen)
            if (auto e = d->execText(sql))
                return *e;
        return d;
    };
    ArchiveResult<std::unique_ptr<Db>> d = attempt(false);
    if (!d && access == Access::ReadOnly && !dialect.readOnlyFallbackName.isEmpty()
        && (d.error().code == ArchiveErrorCode::ReadOnly || d.error().code == ArchiveErrorCode::Io))
        return attempt(true);
    return d;
}

ArchiveResult<std::unique_ptr<Db>> Db::openServer(const ServerAddress &address,
                                                  const QString &password, Access access,
                                                  const Dialect &dialect)
{
    if (!QSqlDatabase::isDriverAvailable(dialect.driver))
        return error(ArchiveErrorCode::Io, MessageCode::ArchiveDriverMissing,
            { dialect.driver, QStringLiteral("libqt6sql6-psql") });
    // Refused before any byte goes to the network: an unverified connection off this machine,
    // a certificate file that is not there, a client key others can read.
    if (auto e = address.checkSecurity())
        return *e;
    std::unique_ptr<Db> d(new Db(dialect, address.toString(), access));
    QSqlDatabase db = QSqlDatabase::addDatabase(dialect.driver, d->m_connection);
    db.setHostName(address.host);
    db.setPort(address.port);
    db.setUserName(address.user);
    db.setDatabaseName(address.database);
    if (!password.isEmpty())
        db.setPassword(password);
    // The dialect's defaults, then the address's parameters (which take the place of a default
    // of the same name).
    QStringList options;
    for (const QString &o : dialect.connectOptions.split(u';', Qt::SkipEmptyParts))
        if (address.parameter(o.section(u'=', 0, 0).trimmed()).isEmpty())
            options << o;
    if (!address.parameters.isEmpty())
        options << address.connectOptions();
    db.setConnectOptions(options.join(u';'));
    if (!db.open()) {
        const QSqlError e = db.lastError();
        const QString text = e.databaseText().isEmpty() ? e.text() : e.databaseText();
        if (auto tls = tlsError(address, text))
            return *tls;
        return d->classify(e.nativeErrorCode(), text, QStringLiteral("cannot connect"));
    }
    for (const QString &sql : dialect.onOpen)
        if (auto e = d->execText(sql))
            return *e;
    if (access == Access::ReadOnly)
        if (auto e = d->execText(QStringLiteral("SET SESSION CHARACTERISTICS AS TRANSACTION "
                                                "READ ONLY")))
            return *e;
    return d;
}

ArchiveError Db::classify(const QString &code, const QString &driverText,
                          const QString &what) const
{
    if (m_dialect.server) {
        // One line: libpq's messages end in a newline and may hold a second line of detail
        // (the CONTEXT of a trigger, not for the operator); Qt appends the SQLSTATE.
        QString text = driverText.simplified();
        text = text.section(QLatin1String(" CONTEXT:"), 0, 0);
        if (!code.isEmpty())
            text.remove(QStringLiteral(" (%1)").arg(code));
        if (text.startsWith(QLatin1String("ERROR: ")))
            text = text.mid(7);
        const QString where = m_file; // the server address, without password
        const QStringList technical { where, what, text };
        if (m_dialect.passwordCodes.contains(code)
            || text.contains(QLatin1String("no password supplied"))
            || text.contains(QLatin1String("password authentication failed")))
            return error(
                ArchiveErrorCode::PasswordNeeded, MessageCode::ArchiveServerPassword, technical);
        if (m_dialect.permissionCodes.contains(code))
            return error(ArchiveErrorCode::PermissionDenied, MessageCode::ArchiveServerRefuses,
                { where, text });
        if (m_dialect.busyCodes.contains(code))
            return error(ArchiveErrorCode::Busy, MessageCode::ArchiveServerBusy, technical);
        if (m_dialect.fullCodes.contains(code))
            return error(ArchiveErrorCode::DiskFull, MessageCode::ArchiveServerFull, technical);
        if (m_dialect.readOnlyCodes.contains(code))
            return error(ArchiveErrorCode::ReadOnly, MessageCode::ArchiveServerReadOnly, technical);
        if (m_dialect.corruptCodes.contains(code))
            return error(ArchiveErrorCode::Corrupt, MessageCode::ArchiveServerDamaged, technical);
        const auto absentDatabase = [this, &text] {
            for (const QString &p : m_dialect.notADatabaseTexts)
                if (text.contains(QRegularExpression(p)))
                    return true;
            return false;
        };
        if (m_dialect.notADatabaseCodes.contains(code) || absentDatabase())
            return error(
                ArchiveErrorCode::NotAnArchive, MessageCode::ArchiveServerNoArchive, technical);
        if (code.isEmpty() || code.startsWith(QLatin1String("08"))
            || m_dialect.ioCodes.contains(code))
            return error(ArchiveErrorCode::Io, MessageCode::ArchiveServerUnreachable, technical);
        return error(ArchiveErrorCode::Io, MessageCode::ArchiveServerError, technical);
    }
    const QString folder = QFileInfo(m_file).absolutePath();
    const QString shownFolder = QDir::toNativeSeparators(folder);
    ArchiveErrorCode c = ArchiveErrorCode::Io;
    if (m_dialect.busyCodes.contains(code)) {
        c = ArchiveErrorCode::Busy;
    } else if (m_dialect.fullCodes.contains(code)) {
        c = ArchiveErrorCode::DiskFull;
    } else if (m_dialect.readOnlyCodes.contains(code)) {
        c = ArchiveErrorCode::ReadOnly;
    } else if (m_dialect.corruptCodes.contains(code)) {
        c = ArchiveErrorCode::Corrupt;
    } else if (m_dialect.notADatabaseCodes.contains(code)) {
        c = ArchiveErrorCode::NotAnArchive;
    } else if (m_dialect.ioCodes.contains(code) || m_dialect.cantOpenCodes.contains(code)) {
        // SQLite reports a full disk as FULL only for some writes; a failed write of the WAL
        // or of the -shm file comes as an I/O error. Ask the file system.
        const QStorageInfo fs(folder);
        if (fs.isValid() && fs.bytesAvailable() >= 0 && fs.bytesAvailable() < kFullDiskBytes)
            c = ArchiveErrorCode::DiskFull;
        else if (fs.isValid() && fs.isReadOnly())
            c = ArchiveErrorCode::ReadOnly;
        else if (m_access == Access::ReadWrite && !QFileInfo(folder).isWritable())
            c = ArchiveErrorCode::ReadOnly;
    }
    const QString shownFile = QDir::toNativeSeparators(m_file);
    switch (c) {
    case ArchiveErrorCode::DiskFull:
        return error(c, MessageCode::ArchiveDiskFull, { shownFolder, what, driverText });
    case ArchiveErrorCode::ReadOnly:
        return error(c, MessageCode::ArchiveReadOnly, { shownFolder, what, driverText });
    case ArchiveErrorCode::Busy:
        return error(c, MessageCode::ArchiveLocked, { shownFolder, what, driverText });
    case ArchiveErrorCode::Corrupt:
        return error(c, MessageCode::ArchiveDamaged, { shownFile, what, driverText });
    case ArchiveErrorCode::NotAnArchive:
        return error(c, MessageCode::ArchiveNotBrakeLab, { shownFile, what, driverText });
    default:
        break;
    }
    return error(c, MessageCode::ArchiveDatabaseError, { shownFile, what, driverText });
}

ArchiveResult<QSqlQuery *> Db::prepared(const QString &sql)
{
    Q_ASSERT(QThread::currentThread() == m_thread);
    if (sql.isEmpty())
        return error(ArchiveErrorCode::Io, MessageCode::ArchiveNoStatement, { m_dialect.driver });
    auto it = m_cache.find(sql);
    if (it != m_cache.end())
        return it.value().get();
    auto q = std::make_shared<QSqlQuery>(QSqlDatabase::database(m_connection, false));
    q->setForwardOnly(true);
    if (!q->prepare(sql)) {
        const QSqlError e = q->lastError();
        return classify(e.nativeErrorCode(), e.databaseText(),
                        QStringLiteral("cannot prepare '%1'").arg(sql.left(60)));
    }
    m_cache.insert(sql, q);
    return q.get();
}

std::optional<ArchiveError> Db::run(QSqlQuery &q, const QVariantList &values, const QString &what)
{
    for (int i = 0; i < values.size(); ++i) {
        const QVariant &v = values.at(i);
        // A null QString would bind as SQL NULL: text columns are NOT NULL, "" is meant.
        if (v.typeId() == QMetaType::QString && v.toString().isNull())
            q.bindValue(i, QStringLiteral(""));
        else
            q.bindValue(i, v);
    }
    if (!q.exec()) {
        const QSqlError e = q.lastError();
        q.finish();
        return classify(e.nativeErrorCode(), e.databaseText().isEmpty() ? e.text()
                                                                        : e.databaseText(),
                        what);
    }
    return std::nullopt;
}

ArchiveResult<std::vector<Row>> Db::rows(const QString &sql, const QVariantList &values)
{
    ArchiveResult<QSqlQuery *> q = prepared(sql);
    if (!q)
        return q.error();
    QSqlQuery &query = **q;
    if (auto e = run(query, values, QStringLiteral("query failed")))
        return *e;
    std::vector<Row> out;
    const int columns = query.record().count();
    while (query.next()) {
        Row r;
        r.reserve(columns);
        for (int c = 0; c < columns; ++c)
            r.append(query.value(c));
        out.push_back(std::move(r));
    }
    const QSqlError e = query.lastError();
    query.finish(); // a statement left open keeps its snapshot (and blocks checkpoints)
    if (e.isValid())
        return classify(e.nativeErrorCode(), e.databaseText(), QStringLiteral("query failed"));
    return out;
}

ArchiveResult<std::vector<Row>> Db::rows(Stmt stmt, const QVariantList &values)
{
    return rows(m_dialect.text(stmt), values);
}

std::optional<ArchiveError> Db::exec(Stmt stmt, const QVariantList &values)
{
    ArchiveResult<QSqlQuery *> q = prepared(m_dialect.text(stmt));
    if (!q)
        return q.error();
    auto e = run(**q, values, QStringLiteral("statement failed"));
    (*q)->finish();
    return e;
}

std::optional<ArchiveError> Db::execText(const QString &sql)
{
    Q_ASSERT(QThread::currentThread() == m_thread);
    QSqlQuery q(QSqlDatabase::database(m_connection, false));
    if (!q.exec(sql)) {
        const QSqlError e = q.lastError();
        return classify(e.nativeErrorCode(), e.databaseText().isEmpty() ? e.text()
                                                                        : e.databaseText(),
                        QStringLiteral("'%1' failed").arg(sql.left(60)));
    }
    q.finish();
    return std::nullopt;
}

ArchiveResult<QVariant> Db::value(Stmt stmt, const QVariantList &values, const QVariant &fallback)
{
    ArchiveResult<std::vector<Row>> r = rows(stmt, values);
    if (!r)
        return r.error();
    if (r->empty() || r->front().isEmpty())
        return fallback;
    return r->front().front();
}

std::optional<ArchiveError>
Db::transaction(const QString &begin, const QStringList &then,
                const std::function<std::optional<ArchiveError>()> &body)
{
    for (int attempt = 1;; ++attempt) {
        std::optional<ArchiveError> e = execText(begin);
        if (!e) {
            for (const QString &sql : then)
                if (!e)
                    e = execText(sql);
            if (!e)
                e = body();
            if (!e)
                e = execText(m_dialect.commit);
            if (!e)
                return std::nullopt;
            execText(m_dialect.rollback); // may fail when the error ended the transaction
        }
        if (!isBusy(*e) || attempt >= kMaxAttempts)
            return e;
        // SQLite has already waited its busy timeout; back off a little more, with jitter so
        // that two writers do not retry in step.
        const int waitMs = std::min(1000, 25 << attempt)
            + int(QRandomGenerator::global()->bounded(25));
        QThread::msleep(ulong(waitMs));
    }
}

std::optional<ArchiveError> Db::write(const std::function<std::optional<ArchiveError>()> &body)
{
    if (m_access == Access::ReadOnly)
        return error(ArchiveErrorCode::ReadOnly, MessageCode::ArchiveDatabaseReadOnly,
            { QDir::toNativeSeparators(m_file) });
    return transaction(m_dialect.beginWrite, m_dialect.writeLock, body);
}

std::optional<ArchiveError> Db::read(const std::function<std::optional<ArchiveError>()> &body)
{
    return transaction(m_dialect.beginRead, {}, body);
}

} // namespace brakelab::archive
