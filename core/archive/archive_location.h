// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>

namespace brakelab::archive {

/// Where the archive is (docs/archive.md): `--db PATH` (a folder, or a server address
/// postgresql://USER@HOST[:PORT]/DBNAME, core/archive/server_address.h) first, then the BRAKELAB_ARCHIVE
/// environment variable, then the folder set in the desktop application's Preferences, then the
/// default, the desktop application's QStandardPaths::AppDataLocation + "/archive" (the same folder
/// for the desktop application and brakelab-cli).
struct ArchiveLocation {
    static constexpr const char *kEnvironment = "BRAKELAB_ARCHIVE";
    /// The Preferences key (QSettings of the desktop application).
    static QString settingsKey() { return QStringLiteral("archive/location"); }
    /// The station server a folder archive is synced to (Preferences; never a password).
    static QString serverSettingsKey() { return QStringLiteral("archive/server"); }
    /// The station key file archived tests are signed with (Preferences).
    static QString keySettingsKey() { return QStringLiteral("archive/key"); }
    /// The default folder. In the desktop application, its own AppDataLocation; in a program
    /// without organisation name (brakelab-cli), the desktop application's.
    static QString defaultFolder();
    /// The first non-empty of explicitPath, $BRAKELAB_ARCHIVE, settingsValue, defaultFolder().
    static QString resolve(const QString &explicitPath, const QString &settingsValue);
    /// The desktop application's Preferences value, read from its settings (for brakelab-cli).
    static QString desktopSetting();
    /// The station key file of the desktop application's Preferences, read the same way.
    static QString desktopKeySetting();
};

} // namespace brakelab::archive
