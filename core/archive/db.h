// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The archive's database connection (STYLE 11): one named QSqlDatabase per Db object, used only
// by the thread that opened it (Qt connections must not cross threads); one small helper that
// prepares a statement of the Dialect once, binds values and checks every exec(); transactions
// with the busy/locked handling in one place (bounded retries); errors classified once.

#include "core/archive/archive_error.h"
#include "core/archive/server_address.h"
#include "core/archive/sql_dialect.h"

#include <QCryptographicHash>
#include <QDateTime>
#include <QHash>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QString>
#include <QVariant>
#include <QVariantList>

#include <functional>
#include <memory>
#include <optional>
#include <vector>

class QThread;

namespace brakelab::archive {

/// SHA-256 of bytes, lowercase hex (the content hashes of the archive's rows).
inline QByteArray sha256Hex(QByteArrayView bytes)
{
    return QCryptographicHash::hash(bytes, QCryptographicHash::Sha256).toHex();
}

/// Now, UTC, with milliseconds: the archive's time stamps.
inline QString nowUtc()
{
    return QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs);
}

/// A time stamp of the archive (with or without milliseconds), UTC.
inline QDateTime parseUtc(const QString &s)
{
    QDateTime t = QDateTime::fromString(s, Qt::ISODateWithMs);
    if (!t.isValid())
        t = QDateTime::fromString(s, Qt::ISODate);
    return t.toUTC();
}

/// One result row, by column position.
using Row = QVariantList;

class Db
{
public:
    enum class Access { ReadWrite, ReadOnly };

    /// Opens (and, read-write, creates) the database file. Runs the dialect's onOpen statements.
    static ArchiveResult<std::unique_ptr<Db>> open(const QString &file, Access access,
                                                   const Dialect &dialect);
    /// Connects to the archive on a server (the dialect's driver). An empty password lets libpq
    /// look in ~/.pgpass and PGPASSWORD; PasswordNeeded when the server wants one it did not find.
    static ArchiveResult<std::unique_ptr<Db>> openServer(const ServerAddress &address,
                                                         const QString &password, Access access,
                                                         const Dialect &dialect);
    ~Db();
    Db(const Db &) = delete;
    Db &operator=(const Db &) = delete;

    const Dialect &dialect() const { return m_dialect; }
    Access access() const { return m_access; }
    QString file() const { return m_file; }

    /// Runs one statement of the dialect with these values bound in order; every row fetched.
    ArchiveResult<std::vector<Row>> rows(Stmt stmt, const QVariantList &values = {});
    /// The same, for SQL put together from the dialect's fixed fragments (ListSql).
    ArchiveResult<std::vector<Row>> rows(const QString &sql, const QVariantList &values);
    /// Runs a statement that returns no rows.
    std::optional<ArchiveError> exec(Stmt stmt, const QVariantList &values = {});
    /// Runs dialect text that is not one of the statements (schema, PRAGMAs, transactions).
    std::optional<ArchiveError> execText(const QString &sql);
    /// The first column of the first row, or `fallback` when there is no row.
    ArchiveResult<QVariant> value(Stmt stmt, const QVariantList &values = {},
                                  const QVariant &fallback = {});

    /// Runs `body` in one write transaction (taking the write lock at once). Busy or locked
    /// database (another process saving): rolled back and tried again, at most kMaxAttempts
    /// times, waiting a little longer each time. Any other error: rolled back and returned.
    /// `body` returns an error to roll back; it may run more than once.
    std::optional<ArchiveError> write(const std::function<std::optional<ArchiveError>()> &body);
    /// Runs `body` in one read transaction (one consistent snapshot), with the same retries.
    std::optional<ArchiveError> read(const std::function<std::optional<ArchiveError>()> &body);

    static constexpr int kMaxAttempts = 8;

    /// The one place that turns a driver error into an ArchiveError.
    ArchiveError classify(const QString &nativeCode, const QString &driverText,
                          const QString &what) const;

private:
    Db(const Dialect &dialect, QString file, Access access);
    std::optional<ArchiveError> transaction(const QString &begin, const QStringList &then,
                                            const std::function<std::optional<ArchiveError>()> &body);
    ArchiveResult<QSqlQuery *> prepared(const QString &sql);
    std::optional<ArchiveError> run(QSqlQuery &q, const QVariantList &values, const QString &what);
    bool isBusy(const ArchiveError &e) const { return e.code == ArchiveErrorCode::Busy; }

    const Dialect &m_dialect;
    QString m_file;
    Access m_access;
    QString m_connection;
    QThread *m_thread = nullptr;
    QHash<QString, std::shared_ptr<QSqlQuery>> m_cache; ///< prepared statements by their text
};

} // namespace brakelab::archive
