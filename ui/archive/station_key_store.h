// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/archive/station_key.h"

#include <QString>

namespace brakelab::ui {

/// The application's unlocked station key (docs/archive.md, "The station key at rest"): asked
/// for once after the start (PassphraseDialog), kept in memory only, in libsodium's locked memory,
/// wiped when forgotten or at quit. The report's seal and the archive worker take it from here,
/// from any thread.
class StationKeyStore
{
public:
    /// The key of the key file `path`, to seal with: the unlocked one; a key file of the earlier,
    /// unencrypted kind as it is (unprotectedNoticeDue() then says once that it should be
    /// protected); a protected one with $BRAKELAB_KEY_PASSPHRASE when that is set and right.
    /// Otherwise why not (StationKeyPassphraseNeeded when nobody entered the passphrase): the
    /// record is then not sealed, and not issued.
    static archive::ArchiveResult<archive::StationKey> forSealing(const QString &path);
    /// Keeps `key`, unlocked from `path`.
    static void keep(const QString &path, const archive::StationKey &key);
    /// Whether the key of `path` is unlocked here.
    static bool isUnlocked(const QString &path);
    /// Drops the unlocked key: its secret is wiped (sodium_free) with its last copy.
    static void forget();
    /// True once per process for a key file of the earlier kind (the notice is due).
    static bool unprotectedNoticeDue();
};

} // namespace brakelab::ui
