// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/analysis/brake_analysis.h"
#include "core/model/instruments.h"
#include "core/model/recorded_run.h"
#include "ui/units.h"

#include <QString>
#include <QStringList>

#include <memory>
#include <optional>

namespace brakelab::core::formats {
struct ReceiverProfile;
}

namespace brakelab::ui {

/// The user's preferences (QSettings, organisation/application names set by main()). Tests set
/// QStandardPaths::setTestModeEnabled(true) and their own organisation name first.
struct AppSettings {
    QString language;                   ///< "zh_CN", "en"; empty = system locale
    QString defaultPreset = QStringLiteral("passenger-unladen");
    core::FilterMode filter = core::FilterMode::Iso15037;
    SpeedUnit speedUnit = SpeedUnit::Kmh;
    std::optional<core::GeodeticOrigin> base; ///< user ENU origin for new sessions
    int embedLimitMb = 16;              ///< logs up to this size are embedded in session files
    QString archiveLocation;            ///< the station archive's folder; empty = the default
                                        ///< (core/archive/archive_location.h); or a
                                        ///< server address postgresql://USER@HOST/DB
    /// The station's archive server a laptop's archive folder is synced to (Archive window,
    /// Sync); empty: none. Never a password (libpq's ~/.pgpass, PGPASSWORD, or asked).
    QString archiveServer;
    /// The station key file every archived test is signed with (brakelab-cli keygen); empty:
    /// unsigned.
    QString archiveKey;
    QStringList recentFiles;
    /// Measurement uncertainty for new sessions (docs/uncertainty.md): the method, the decision
    /// rule, the Monte Carlo trials (0 = adaptive) and the receiver's calibration certificate
    /// (the budget) are kept (uncertainty/method, decision_rule, trials, budget); the model is
    /// today's (core::kUncertaintyModel) and the budget counts as given when it differs from
    /// Table 1 (core::Session::conditions()).
    core::UncertaintyOptions uncertainty;
    /// The receiver profiles the station imported (Preferences > Receivers), each as the JSON
    /// text of its file (docs/receiver-profile.md): used when logs are opened and live.
    QStringList receiverProfiles;
    /// The imported profiles as one (core::formats::combineProfiles), nullptr for none; a
    /// profile that no longer parses is left out.
    std::shared_ptr<const core::formats::ReceiverProfile> receiverProfile() const;
    /// The station's instrument register (Preferences > Instruments; ISO/IEC 17025 6.4) as the
    /// JSON of its file (core::InstrumentRegister::toJsonBytes, docs/report.md); empty: none.
    QByteArray instrumentRegister;
    /// The register above holds changes not yet saved to the station archive (made while it
    /// could not be reached; ui/archive/archive_register.h): saved there at the next chance.
    bool instrumentsPending = false;
    /// The register the sessions are evaluated with (core::Session::instruments): nullopt when
    /// none is kept, when it lists no instrument, or when it no longer parses (the checks of the
    /// instruments are then "not recorded", never failed on a guess).
    std::optional<core::InstrumentRegister> instruments() const;

    static AppSettings load();
    void save() const;
    /// Puts a file first in the recent list (at most kMaxRecent) and saves the list.
    static QStringList addRecent(const QString &path);

    static constexpr int kMaxRecent = 10;
};

} // namespace brakelab::ui
