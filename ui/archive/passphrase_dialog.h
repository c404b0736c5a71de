// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/archive/station_key.h"

#include <QDialog>

#include <functional>

class QLabel;
class QLineEdit;
class QPushButton;

namespace brakelab::ui {

/// The passphrase of the station key (docs/archive.md, "The station key at rest"): Unlock asks
/// for it once after the start (Skip: records are not sealed, and so not issued); Protect gives a
/// key file of the earlier, unencrypted kind one; Change replaces it. A wrong or unfit entry keeps
/// the dialog open and says why. The fields echo as passwords; nothing typed is kept after the
/// dialog closes except the unlocked key (StationKeyStore).
class PassphraseDialog : public QDialog
{
    Q_OBJECT

public:
    enum class Mode { Unlock, Protect, Change };

    PassphraseDialog(Mode mode, const QString &keyPath, QWidget *parent = nullptr);
    ~PassphraseDialog() override;

    /// The key derivation's limits for Protect and Change (libsodium's moderate ones; the tests
    /// take the least).
    void setLimits(const archive::KeyDerivationLimits &limits) { m_limits = limits; }
    /// Shows why the passphrase is asked again (a wrong one from BRAKELAB_KEY_PASSPHRASE).
    void setReason(const QString &reason);
    QString reason() const;

    /// What the dialog's main button does: true (and accepted) when the key was unlocked, protected
    /// or given its new passphrase; otherwise the reason is shown and the dialog stays open.
    bool submit();

    QLineEdit *currentField() const { return m_current; } ///< Unlock and Change
    QLineEdit *newField() const { return m_new; }         ///< Protect and Change
    QLineEdit *repeatField() const { return m_repeat; }   ///< Protect and Change
    QPushButton *acceptButton() const { return m_ok; }
    QPushButton *skipButton() const { return m_skip; }    ///< Unlock: Skip; otherwise Cancel

    /// After the start, and after Preferences: when a station key is configured and protected and
    /// not unlocked, asks for its passphrase (BRAKELAB_KEY_PASSPHRASE first; a wrong one asks
    /// with the reason). A key of the earlier kind is used, and `notice` says once that it should
    /// be protected. Nothing is asked when no key is configured.
    static void askIfLocked(QWidget *parent, const std::function<void(const QString &)> &notice);

protected:
    void showEvent(QShowEvent *event) override;

private:
    void clearFields();
    /// The word-wrapped texts as high as their width needs (a dialog does not grow for them).
    void fitHeights();

    Mode m_mode;
    QString m_path;
    archive::KeyDerivationLimits m_limits = archive::KeyDerivationLimits::moderate();
    QLineEdit *m_current = nullptr, *m_new = nullptr, *m_repeat = nullptr;
    QLabel *m_intro = nullptr, *m_reason = nullptr;
    QPushButton *m_ok = nullptr, *m_skip = nullptr;
};

} // namespace brakelab::ui
