// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "ui/app_settings.h"

#include <QDialog>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QTabWidget;
class QLineEdit;
class QSpinBox;
class QLabel;
class QListWidget;
class QPushButton;

namespace brakelab::ui {

struct TlsFiles;

class InstrumentsPage;

/// Preferences: language, default preset, filtering, display units, base station, embedding,
/// archive folder; on a second page the measurement uncertainty (method, decision rule, the
/// receiver's calibration certificate); then the receiver profiles and the station's instrument
/// register (Preferences > Instruments).
class SettingsDialog : public QDialog
{
    Q_OBJECT

public:
    explicit SettingsDialog(const AppSettings &settings, QWidget *parent = nullptr);
    AppSettings settings() const;
    /// Opens on the page of the measurement uncertainty (the receiver's certificate).
    void showUncertaintyPage();
    /// Opens on the page of the receiver profiles.
    void showReceiversPage();
    /// Imports the receiver profile file `path` (what Import… does after its file dialog): true
    /// when it was added; otherwise the page says why (the key or field and line) and
    /// importError() returns it.
    bool importReceiverProfile(const QString &path);
    QString importError() const;
    /// The names of the imported profiles, as listed.
    QStringList receiverProfileNames() const;
    /// Removes the profile listed at `row` (what Remove does).
    void removeReceiverProfile(int row);
    /// Opens on the Archive page (the archive, the station server and the connection to it).
    void showArchivePage();
    /// Opens on the page of the instrument register.
    void showInstrumentsPage();
    InstrumentsPage *instrumentsPage() const { return m_instruments; }
    /// The station key's row: its fingerprint and whether it is protected, or why it cannot be
    /// used; the button that protects it or changes its passphrase (hidden when neither applies).
    QString stationKeyInfo() const;
    QPushButton *stationKeyPassphraseButton() const { return m_keyPassphrase; }

private:
    void validate();
    void buildArchivePage(const AppSettings &s);
    /// The Archive page's files of the connection to the station server.
    TlsFiles tlsFiles() const;
    void buildUncertaintyPage(const AppSettings &s);
    void buildReceiversPage();
    void refreshReceivers();
    void setBudget(const core::UncertaintyBudget &b);
    core::UncertaintyBudget budget() const;
    /// The method chosen on the uncertainty page.
    core::UncertaintyMethod method() const;

    AppSettings m_settings;
    QComboBox *m_language, *m_preset, *m_filter, *m_speedUnit;
    QLineEdit *m_base, *m_archive, *m_server = nullptr, *m_key = nullptr;
    QSpinBox *m_embed;
    QLabel *m_baseError;
    QTabWidget *m_tabs;
    QComboBox *m_method, *m_rule;
    QSpinBox *m_trials;
    QDoubleSpinBox *m_speedMpe, *m_positionMpe, *m_headingMpe, *m_timeMpe, *m_pedalMin, *m_pedalMax;
    QCheckBox *m_noiseFromData;
    QDoubleSpinBox *m_noisePosition, *m_noiseUp, *m_noiseSpeed, *m_noiseHeading;
    QLabel *m_serverError = nullptr;
    QLabel *m_keyInfo = nullptr;
    QPushButton *m_keyPassphrase = nullptr; ///< "Protect with a passphrase…" / "Change passphrase…"
    QLineEdit *m_caFile = nullptr, *m_clientCert = nullptr, *m_clientKey = nullptr;
    QLabel *m_tlsProblem = nullptr;
    QStringList m_profiles; ///< JSON texts (AppSettings::receiverProfiles)
    QListWidget *m_profileList = nullptr;
    QLabel *m_profileError = nullptr;
    QPushButton *m_removeProfile = nullptr;
    InstrumentsPage *m_instruments = nullptr;
};

} // namespace brakelab::ui
