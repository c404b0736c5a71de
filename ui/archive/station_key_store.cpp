// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/archive/station_key_store.h"

#include <QMutex>

#include <optional>
#include <utility>

namespace brakelab::ui {

namespace {
    QMutex g_mutex;
    std::optional<std::pair<QString, archive::StationKey>> g_key;
    bool g_unprotectedSeen = false;
    bool g_unprotectedTold = false;
} // namespace

archive::ArchiveResult<archive::StationKey> StationKeyStore::forSealing(const QString &path)
{
    // The file is checked at every use (its owner and rights, its public key), the unlocked key
    // too: a key file others may read now seals nothing.
    auto info = archive::StationKey::inspect(path);
    if (!info)
        return info.error();
    {
        const QMutexLocker lock(&g_mutex);
        if (g_key && g_key->first == path && g_key->second.publicKey() == info->publicKey)
            return g_key->second;
    }
    if (!info->isProtected) {
        auto k = archive::StationKey::load(path);
        if (k) {
            const QMutexLocker lock(&g_mutex);
            g_unprotectedSeen = true;
        }
        return k;
    }
    if (!qEnvironmentVariableIsSet("BRAKELAB_KEY_PASSPHRASE"))
        return archive::ArchiveError::coded(archive::ArchiveErrorCode::PasswordNeeded,
                                            core::MessageCode::StationKeyPassphraseNeeded,
                                            { path });
    QByteArray phrase = qgetenv("BRAKELAB_KEY_PASSPHRASE");
    auto k = archive::StationKey::load(path, phrase);
    phrase.fill('\0');
    if (k)
        keep(path, *k);
    return k;
}

void StationKeyStore::keep(const QString &path, const archive::StationKey &key)
{
    const QMutexLocker lock(&g_mutex);
    g_key.emplace(path, key);
}

bool StationKeyStore::isUnlocked(const QString &path)
{
    const QMutexLocker lock(&g_mutex);
    return g_key && g_key->first == path;
}

void StationKeyStore::forget()
{
    const QMutexLocker lock(&g_mutex);
    g_key.reset();
}

bool StationKeyStore::unprotectedNoticeDue()
{
    const QMutexLocker lock(&g_mutex);
    if (!g_unprotectedSeen || g_unprotectedTold)
        return false;
    g_unprotectedTold = true;
    return true;
}

} // namespace brakelab::ui
