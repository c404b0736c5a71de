// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/archive/server_address.h"

#include <QUrl>

namespace brakelab::archive {

namespace {
    ArchiveError bad(const QString &location, const QString &why)
    {
        return ArchiveError::coded(ArchiveErrorCode::InvalidInput,
            core::MessageCode::ArchiveBadAddress, { location, why });
    }
} // namespace

QString ServerAddress::toString() const
{
    return QStringLiteral("postgresql://%1@%2:%3/%4").arg(user, host).arg(port).arg(database);
}

bool ServerAddress::isServer(const QString &location)
{
    const QString l = location.trimmed();
    return l.startsWith(QLatin1String("postgresql://"), Qt::CaseInsensitive)
        || l.startsWith(QLatin1String("postgres://"), Qt::CaseInsensitive);
}

ArchiveResult<ServerAddress> ServerAddress::parse(const QString &location)
{
    const QString l = location.trimmed();
    if (!isServer(l))
        return bad(l, QStringLiteral("it does not begin with postgresql://"));
    const QUrl url(l, QUrl::StrictMode);
    if (!url.isValid())
        return bad(l, url.errorString());
    if (!url.password().isEmpty())
        return ArchiveError::coded(
            ArchiveErrorCode::InvalidInput, core::MessageCode::ArchiveAddressPassword);
    ServerAddress a;
    a.user = url.userName();
    a.host = url.host();
    a.port = url.port(5432);
    a.database = url.path().mid(1);
    if (a.user.isEmpty())
        return bad(l, QStringLiteral("no user: the server login goes before '@'"));
    if (a.host.isEmpty())
        return bad(l, QStringLiteral("no host"));
    if (a.database.isEmpty() || a.database.contains(u'/'))
        return bad(l, QStringLiteral("no database name after the host"));
    if (url.hasQuery() || url.hasFragment())
        return bad(l, QStringLiteral("options after '?' or '#' are not supported"));
    return a;
}

} // namespace brakelab::archive
