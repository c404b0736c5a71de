// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Where a station archive on a PostgreSQL server is:
// `postgresql://USER@HOST[:PORT]/DBNAME[?PARAMETER=VALUE&...]` (docs/archive.md, "The archive on
// the station's server" and "The connection to the server"). The address never holds a password:
// libpq finds it in ~/.pgpass or PGPASSWORD, or the desktop application asks for it.
//
// The parameters after '?' are libpq's connection keywords, of which only these are taken
// (parameterNames()): sslmode, sslrootcert, sslcert, sslkey, sslcrl, connect_timeout,
// application_name. Anything else (password, passfile, host, options, ...) is refused.
//
// The connection to a server on another machine is encrypted and the server verified (ISO/IEC
// 17025:2017 7.11.3, protection of data against unauthorised access and change): checkSecurity()
// refuses, before any connection, an address to a host other than the loopback that does not ask
// for sslmode=verify-full (or verify-ca, given explicitly) with a readable sslrootcert (the
// station's CA certificate), and a client key that other users can read (libpq's rule).

#include "core/archive/archive_error.h"

#include <QList>
#include <QString>
#include <QStringList>

#include <optional>
#include <utility>

namespace brakelab::archive {

struct ServerAddress {
    QString user;
    QString host;
    int port = 5432;
    QString database;
    /// The connection parameters after '?', in the order given (names of parameterNames()).
    QList<std::pair<QString, QString>> parameters;

    /// "postgresql://USER@HOST:PORT/DBNAME[?k=v&...]", as shown to the operator (no password;
    /// the parameters name files, never their content).
    QString toString() const;

    /// "postgresql://USER@HOST:PORT/DBNAME" without the parameters: the server as messages
    /// name it (the files are named apart where they matter).
    QString serverName() const;

    /// The value of a parameter, or empty.
    QString parameter(const QString &name) const;
    /// Sets (or, with an empty value, removes) a parameter; a new one goes last.
    void setParameter(const QString &name, const QString &value);

    /// The parameters as libpq keywords for QSqlDatabase::setConnectOptions: `k='v'` separated
    /// by ';' (values quoted the way libpq's conninfo wants: \\ and \' escaped).
    QString connectOptions() const;

    /// True for 127.0.0.0/8, ::1, localhost and a Unix socket folder (a host beginning with '/'):
    /// the server is on this machine, the connection does not cross a network.
    bool isLoopback() const;

    /// The rules of the connection, checked before connecting (no network needed): TLS with a
    /// verified server for a host that is not the loopback (ArchiveTlsRequired), the files the
    /// parameters name readable (ArchiveTlsFileMissing), the client key not accessible to others
    /// (ArchiveTlsKeyAccess). nullopt when the address may be used.
    std::optional<ArchiveError> checkSecurity() const;

    /// libpq's rule for a client key file (fe-secure-openssl.c): owned by this user with no
    /// access for group and others (0600 or less), or owned by root with at most group read
    /// (0640). ArchiveTlsKeyAccess otherwise, ArchiveTlsFileMissing when it cannot be read.
    static std::optional<ArchiveError> checkKeyFile(const QString &path);

    /// The parameters an address may hold after '?'.
    static const QStringList &parameterNames();
    /// True when `location` names a server ("postgresql://…" or "postgres://…"), not a folder.
    static bool isServer(const QString &location);
    /// Parses an address; a clear message on a malformed one (or one with a password in it, or a
    /// parameter that is not taken).
    static ArchiveResult<ServerAddress> parse(const QString &location);
};

} // namespace brakelab::archive
