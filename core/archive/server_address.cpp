// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/archive/server_address.h"

#include <QFileInfo>
#include <QRegularExpression>
#include <QUrl>
#include <QUrlQuery>

#ifdef Q_OS_UNIX
#include <sys/stat.h>
#endif

namespace brakelab::archive {

namespace {
    using core::MessageCode;

    ArchiveError bad(const QString &location, const QString &why)
    {
        return ArchiveError::coded(
            ArchiveErrorCode::InvalidInput, MessageCode::ArchiveBadAddress, { location, why });
    }

    ArchiveError badParameter(const QString &name, const QString &why)
    {
        return ArchiveError::coded(
            ArchiveErrorCode::InvalidInput, MessageCode::ArchiveAddressParameter, { name, why });
    }

    ArchiveError fileMissing(const QString &parameter, const QString &path)
    {
        return ArchiveError::coded(ArchiveErrorCode::InvalidInput,
            MessageCode::ArchiveTlsFileMissing, { parameter, path });
    }

    const QStringList kSslModes { QStringLiteral("disable"), QStringLiteral("allow"),
        QStringLiteral("prefer"), QStringLiteral("require"), QStringLiteral("verify-ca"),
        QStringLiteral("verify-full") };

    /// The parameters that name a file.
    bool namesFile(const QString &name)
    {
        return name == QLatin1String("sslrootcert") || name == QLatin1String("sslcert")
            || name == QLatin1String("sslkey") || name == QLatin1String("sslcrl");
    }

    bool readableFile(const QString &path)
    {
        const QFileInfo f(path);
        return f.isFile() && f.isReadable();
    }

    /// 127.0.0.0/8 written as a dotted quad.
    bool isIpv4Loopback(const QString &host)
    {
        const QStringList parts = host.split(u'.');
        if (parts.size() != 4)
            return false;
        for (const QString &p : parts) {
            bool ok = false;
            const int v = p.toInt(&ok);
            if (!ok || v < 0 || v > 255)
                return false;
        }
        return parts.first().toInt() == 127;
    }
} // namespace

const QStringList &ServerAddress::parameterNames()
{
    static const QStringList names { QStringLiteral("sslmode"), QStringLiteral("sslrootcert"),
        QStringLiteral("sslcert"), QStringLiteral("sslkey"), QStringLiteral("sslcrl"),
        QStringLiteral("connect_timeout"), QStringLiteral("application_name") };
    return names;
}

QString ServerAddress::serverName() const
{
    // A Unix socket folder is percent-encoded, as libpq writes it (%2Fvar%2Frun%2Fpostgresql).
    const QString shownHost = host.startsWith(u'/')
        ? QString::fromLatin1(QUrl::toPercentEncoding(host))
        : host.contains(u':') ? u'[' + host + u']'
                              : host;
    // Put together, not arg(): a percent-encoded host holds "%2F".
    return QStringLiteral("postgresql://") + user + u'@' + shownHost + u':' + QString::number(port)
        + u'/' + database;
}

QString ServerAddress::toString() const
{
    QString s = serverName();
    QStringList query;
    for (const auto &[name, value] : parameters)
        query << name + u'=' + QString::fromLatin1(QUrl::toPercentEncoding(value, "/:,"));
    if (!query.isEmpty())
        s += u'?' + query.join(u'&');
    return s;
}

QString ServerAddress::parameter(const QString &name) const
{
    for (const auto &[n, v] : parameters)
        if (n == name)
            return v;
    return QString();
}

void ServerAddress::setParameter(const QString &name, const QString &value)
{
    for (qsizetype i = 0; i < parameters.size(); ++i)
        if (parameters[i].first == name) {
            if (value.isEmpty())
                parameters.removeAt(i);
            else
                parameters[i].second = value;
            return;
        }
    if (!value.isEmpty())
        parameters.append({ name, value });
}

QString ServerAddress::connectOptions() const
{
    QStringList out;
    for (const auto &[name, value] : parameters) {
        QString v = value;
        v.replace(u'\\', QLatin1String("\\\\"));
        v.replace(u'\'', QLatin1String("\\'"));
        out << name + QStringLiteral("='") + v + u'\'';
    }
    return out.join(u';');
}

bool ServerAddress::isLoopback() const
{
    const QString h = host.toLower();
    return h == QLatin1String("localhost") || h.startsWith(u'/') || h == QLatin1String("::1")
        || h == QLatin1String("0:0:0:0:0:0:0:1") || isIpv4Loopback(h);
}

std::optional<ArchiveError> ServerAddress::checkKeyFile(const QString &path)
{
    if (!readableFile(path))
        return fileMissing(QStringLiteral("sslkey"), path);
#ifdef Q_OS_UNIX
    struct stat st;
    if (::stat(QFile::encodeName(path).constData(), &st) != 0)
        return fileMissing(QStringLiteral("sslkey"), path);
    // fe-secure-openssl.c (PostgreSQL 15): a key owned by root (a system-wide certificate) may
    // be readable by its group (0640); any other must be u=rw or less (0600).
    const mode_t forbidden
        = st.st_uid == 0 ? mode_t(S_IWGRP | S_IXGRP | S_IRWXO) : mode_t(S_IRWXG | S_IRWXO);
    if ((st.st_mode & forbidden) != 0)
        return ArchiveError::coded(
            ArchiveErrorCode::InvalidInput, MessageCode::ArchiveTlsKeyAccess, { path });
#endif
    return std::nullopt;
}

std::optional<ArchiveError> ServerAddress::checkSecurity() const
{
    const QString mode = parameter(QStringLiteral("sslmode"));
    const bool verifies
        = mode == QLatin1String("verify-full") || mode == QLatin1String("verify-ca");
    // GB/T 44415-2024 leaves the records' transport open; ISO/IEC 17025:2017 7.11.3 asks that
    // they be protected from unauthorised access and change: off this machine, only an
    // encrypted connection to the server the station's CA vouches for.
    if (!isLoopback() && !verifies)
        return ArchiveError::coded(ArchiveErrorCode::InvalidInput, MessageCode::ArchiveTlsRequired,
            { serverName(), host, mode });
    const QString root = parameter(QStringLiteral("sslrootcert"));
    if (verifies && root.isEmpty())
        return ArchiveError::coded(ArchiveErrorCode::InvalidInput, MessageCode::ArchiveTlsRequired,
            { serverName(), host, QString() });
    for (const QString &name :
        { QStringLiteral("sslrootcert"), QStringLiteral("sslcrl"), QStringLiteral("sslcert") }) {
        const QString path = parameter(name);
        if (!path.isEmpty() && !readableFile(path))
            return fileMissing(name, path);
    }
    const QString key = parameter(QStringLiteral("sslkey"));
    if (!key.isEmpty())
        if (auto e = checkKeyFile(key))
            return e;
    return std::nullopt;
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
    // libpq's form of a Unix socket folder as the host, "%2Fvar%2Frun%2Fpostgresql", which QUrl
    // does not take as a host name: parsed with a stand-in host, then put back.
    static const QRegularExpression socketHost(
        QStringLiteral("^(postgres(?:ql)?://[^@/?#]*@)(%2F[^:/?#]*)(.*)$"),
        QRegularExpression::CaseInsensitiveOption);
    const QRegularExpressionMatch socket = socketHost.match(l);
    const QString socketFolder
        = socket.hasMatch() ? QUrl::fromPercentEncoding(socket.captured(2).toLatin1()) : QString();
    const QUrl url(socket.hasMatch()
                       ? socket.captured(1) + QStringLiteral("localhost") + socket.captured(3)
                       : l,
        QUrl::StrictMode);
    if (!url.isValid())
        return bad(l, url.errorString());
    if (!url.password().isEmpty())
        return ArchiveError::coded(
            ArchiveErrorCode::InvalidInput, MessageCode::ArchiveAddressPassword);
    ServerAddress a;
    a.user = url.userName();
    a.host = socket.hasMatch() ? socketFolder : url.host();
    a.port = url.port(5432);
    a.database = url.path().mid(1);
    if (a.user.isEmpty())
        return bad(l, QStringLiteral("no user: the server login goes before '@'"));
    if (a.host.isEmpty())
        return bad(l, QStringLiteral("no host"));
    if (a.database.isEmpty() || a.database.contains(u'/'))
        return bad(l, QStringLiteral("no database name after the host"));
    if (url.hasFragment())
        return bad(l, QStringLiteral("'#' has no meaning in a server address"));
    const QUrlQuery query(url);
    for (const auto &[rawName, value] : query.queryItems(QUrl::FullyDecoded)) {
        const QString name = rawName.trimmed();
        if (name.compare(QLatin1String("password"), Qt::CaseInsensitive) == 0)
            return ArchiveError::coded(
                ArchiveErrorCode::InvalidInput, MessageCode::ArchiveAddressPassword);
        if (!parameterNames().contains(name))
            return badParameter(name,
                QStringLiteral("BrakeLab takes only ")
                    + parameterNames().join(QLatin1String(", ")));
        if (!a.parameter(name).isEmpty())
            return badParameter(name, QStringLiteral("given twice"));
        if (value.isEmpty())
            return badParameter(name, QStringLiteral("no value"));
        // QPSQL turns ';' into the separator of its options; libpq's words are printable.
        for (const QChar c : value)
            if (c == u';' || c.category() == QChar::Other_Control)
                return badParameter(name, QStringLiteral("a ';' or a control character"));
        if (name == QLatin1String("sslmode") && !kSslModes.contains(value))
            return badParameter(
                name, QStringLiteral("one of ") + kSslModes.join(QLatin1String(", ")));
        if (name == QLatin1String("connect_timeout")) {
            bool ok = false;
            const int s = value.toInt(&ok);
            if (!ok || s < 0 || s > 3600)
                return badParameter(name, QStringLiteral("seconds, 0 to 3600"));
        }
        if (namesFile(name) && value.trimmed() != value)
            return badParameter(name, QStringLiteral("spaces around the file name"));
        a.parameters.append({ name, value });
    }
    // libpq would take ~/.postgresql/postgresql.crt or .key for the missing one: say both.
    if (a.parameter(QStringLiteral("sslcert")).isEmpty()
        != a.parameter(QStringLiteral("sslkey")).isEmpty())
        return badParameter(a.parameter(QStringLiteral("sslcert")).isEmpty()
                ? QStringLiteral("sslkey")
                : QStringLiteral("sslcert"),
            QStringLiteral("a client certificate (sslcert) goes with its key "
                           "(sslkey)"));
    return a;
}

} // namespace brakelab::archive
