// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Where a station archive on a PostgreSQL server is: `postgresql://USER@HOST[:PORT]/DBNAME`
// (docs/archive.md, "The archive on the station's server"). The address never holds a password:
// libpq finds it in ~/.pgpass or PGPASSWORD, or the desktop application asks for it.

#include "core/archive/archive_error.h"

#include <QString>

namespace brakelab::archive {

struct ServerAddress {
    QString user;
    QString host;
    int port = 5432;
    QString database;

    /// "postgresql://USER@HOST:PORT/DBNAME", as shown to the operator (no password).
    QString toString() const;

    /// True when `location` names a server ("postgresql://…" or "postgres://…"), not a folder.
    static bool isServer(const QString &location);
    /// Parses an address; a clear message on a malformed one (or one with a password in it).
    static ArchiveResult<ServerAddress> parse(const QString &location);
};

} // namespace brakelab::archive
