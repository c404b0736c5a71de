// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/archive/archive_location.h"

#include <QCoreApplication>
#include <QDir>
#include <QSettings>
#include <QStandardPaths>

#include "core/archive/server_address.h"

namespace brakelab::archive {

namespace {
    // main() of the desktop application sets these (app/main.cpp).
    const QString kOrganisation = QStringLiteral("BrakeLab");
    const QString kApplication = QStringLiteral("BrakeLab");
} // namespace

QString ArchiveLocation::defaultFolder()
{
    if (!QCoreApplication::organizationName().isEmpty())
        return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation)
            + QStringLiteral("/archive");
    // brakelab-cli has no organisation: ask for the desktop application's folder, so that both
    // programs save into one archive.
    const QString org = QCoreApplication::organizationName();
    const QString app = QCoreApplication::applicationName();
    QCoreApplication::setOrganizationName(kOrganisation);
    QCoreApplication::setApplicationName(kApplication);
    const QString folder = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation)
        + QStringLiteral("/archive");
    QCoreApplication::setOrganizationName(org);
    QCoreApplication::setApplicationName(app);
    return folder;
}

QString ArchiveLocation::resolve(const QString &explicitPath, const QString &settingsValue)
{
    // A server address is kept as written (cleanPath would fold its "//").
    auto clean = [](const QString &s) {
        return ServerAddress::isServer(s) ? s : QDir::cleanPath(s);
    };
    if (!explicitPath.trimmed().isEmpty())
        return clean(explicitPath.trimmed());
    const QString env = qEnvironmentVariable(kEnvironment).trimmed();
    if (!env.isEmpty())
        return clean(env);
    if (!settingsValue.trimmed().isEmpty())
        return clean(settingsValue.trimmed());
    return defaultFolder();
}

namespace {
    QString desktopValue(const QString &key)
    {
        if (QCoreApplication::organizationName() == kOrganisation)
            return QSettings().value(key).toString();
        return QSettings(kOrganisation, kApplication).value(key).toString();
    }
} // namespace

QString ArchiveLocation::desktopSetting()
{
    return desktopValue(settingsKey());
}

QString ArchiveLocation::desktopKeySetting()
{
    return desktopValue(keySettingsKey());
}

} // namespace brakelab::archive
