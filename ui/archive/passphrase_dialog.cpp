// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/archive/passphrase_dialog.h"

#include "core/archive/archive_location.h"
#include "ui/archive/station_key_store.h"
#include "ui/labels.h"

#include <QApplication>
#include <QDialogButtonBox>
#include <QDir>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QShowEvent>
#include <QVBoxLayout>

namespace brakelab::ui {

namespace {
    QLineEdit *passwordField(QWidget *parent)
    {
        auto *e = new QLineEdit(parent);
        e->setEchoMode(QLineEdit::Password);
        e->setInputMethodHints(Qt::ImhHiddenText | Qt::ImhSensitiveData | Qt::ImhNoPredictiveText);
        e->setMinimumWidth(320);
        return e;
    }

    QString reasonOf(const archive::ArchiveError &e)
    {
        return e.message != core::MessageCode::None ? Labels::message(e.message, e.args)
                                                    : e.detail;
    }
} // namespace

PassphraseDialog::PassphraseDialog(Mode mode, const QString &keyPath, QWidget *parent)
    : QDialog(parent)
    , m_mode(mode)
    , m_path(keyPath)
{
    setObjectName(QStringLiteral("PassphraseDialog"));
    const QString shown = QDir::toNativeSeparators(keyPath);
    const auto info = archive::StationKey::inspect(keyPath);
    const QString fingerprint = info ? info->fingerprint : QString();
    auto *layout = new QVBoxLayout(this);
    auto *intro = m_intro = new QLabel(this);
    intro->setWordWrap(true);
    intro->setMinimumWidth(480);
    intro->setTextFormat(Qt::PlainText);
    auto *form = new QFormLayout;
    auto *buttons = new QDialogButtonBox(this);
    switch (mode) {
    case Mode::Unlock:
        setWindowTitle(tr("Station key"));
        intro->setText(tr("The station key %1 (fingerprint %2) seals the records and the archived "
                          "tests of this computer. Enter its passphrase: BrakeLab keeps the "
                          "unlocked key in memory only, until it quits.\n\nSkip: no record is "
                          "sealed, and so none is issued, until the passphrase is entered (after "
                          "Preferences, or at the next start).")
                           .arg(shown, fingerprint));
        m_current = passwordField(this);
        form->addRow(tr("Passphrase"), m_current);
        m_ok = buttons->addButton(tr("Unlock"), QDialogButtonBox::AcceptRole);
        m_skip = buttons->addButton(tr("Skip"), QDialogButtonBox::RejectRole);
        break;
    case Mode::Protect:
        setWindowTitle(tr("Protect the station key"));
        intro->setText(tr("The station key %1 (fingerprint %2) is stored without a passphrase: "
                          "whoever copies the file can seal records. Choose a passphrase of at "
                          "least %3 characters; BrakeLab asks for it once after each start.")
                           .arg(shown, fingerprint)
                           .arg(archive::StationKey::kMinPassphraseChars));
        break;
    case Mode::Change:
        setWindowTitle(tr("Change the passphrase"));
        intro->setText(tr("Enter the current passphrase of the station key %1 (fingerprint %2), "
                          "then the new one twice (at least %3 characters).")
                           .arg(shown, fingerprint)
                           .arg(archive::StationKey::kMinPassphraseChars));
        m_current = passwordField(this);
        form->addRow(tr("Current passphrase"), m_current);
        break;
    }
    if (mode != Mode::Unlock) {
        m_new = passwordField(this);
        m_repeat = passwordField(this);
        form->addRow(tr("New passphrase"), m_new);
        form->addRow(tr("Repeat the new passphrase"), m_repeat);
        m_ok = buttons->addButton(mode == Mode::Protect ? tr("Protect") : tr("Change"),
                                  QDialogButtonBox::AcceptRole);
        m_skip = buttons->addButton(tr("Cancel"), QDialogButtonBox::RejectRole);
    }
    m_ok->setDefault(true);
    m_reason = new QLabel(this);
    m_reason->setWordWrap(true);
    m_reason->setStyleSheet(QStringLiteral("color: #b00020;"));
    m_reason->setVisible(false);
    layout->addWidget(intro);
    layout->addLayout(form);
    layout->addWidget(m_reason);
    layout->addWidget(buttons);
    connect(m_ok, &QPushButton::clicked, this, [this] { submit(); });
    connect(m_skip, &QPushButton::clicked, this, &QDialog::reject);
    connect(this, &QDialog::finished, this, [this] { clearFields(); });
    (m_current ? m_current : m_new)->setFocus();
}

PassphraseDialog::~PassphraseDialog()
{
    clearFields();
}

void PassphraseDialog::clearFields()
{
    for (QLineEdit *e : { m_current, m_new, m_repeat })
        if (e)
            e->clear();
}

void PassphraseDialog::setReason(const QString &reason)
{
    m_reason->setText(reason);
    m_reason->setVisible(!reason.isEmpty());
    if (isVisible())
        fitHeights();
}

void PassphraseDialog::showEvent(QShowEvent *event)
{
    QDialog::showEvent(event);
    fitHeights();
}

void PassphraseDialog::fitHeights()
{
    layout()->activate();
    for (QLabel *l : { m_intro, m_reason })
        if (l->isVisible())
            l->setMinimumHeight(l->heightForWidth(l->width()));
    adjustSize();
}

QString PassphraseDialog::reason() const
{
    return m_reason->text();
}

bool PassphraseDialog::submit()
{
    auto fail = [this](const archive::ArchiveError &e, QLineEdit *again) {
        setReason(reasonOf(e));
        if (again) {
            again->clear();
            again->setFocus();
        }
        return false;
    };
    QByteArray current = m_current ? m_current->text().toUtf8() : QByteArray();
    QByteArray fresh = m_new ? m_new->text().toUtf8() : QByteArray();
    const QByteArray repeat = m_repeat ? m_repeat->text().toUtf8() : QByteArray();
    struct Wipe {
        QList<QByteArray *> bytes;
        ~Wipe()
        {
            for (QByteArray *b : bytes)
                b->fill('\0');
        }
    } wipe { { &current, &fresh } };
    if (m_mode != Mode::Unlock) {
        if (auto e = archive::StationKey::checkNewPassphrase(fresh, repeat))
            return fail(*e, m_repeat);
    }
    // A derivation takes about a second (Argon2id, libsodium's moderate limits).
    QApplication::setOverrideCursor(Qt::WaitCursor);
    struct Restore {
        ~Restore() { QApplication::restoreOverrideCursor(); }
    } restore;
    switch (m_mode) {
    case Mode::Unlock: {
        auto k = archive::StationKey::load(m_path, current);
        if (!k)
            return fail(k.error(), m_current);
        StationKeyStore::keep(m_path, *k);
        break;
    }
    case Mode::Protect: {
        auto k = archive::StationKey::load(m_path);
        if (!k)
            return fail(k.error(), nullptr);
        if (auto e = archive::StationKey::protect(m_path, fresh, m_limits))
            return fail(*e, nullptr);
        StationKeyStore::keep(m_path, *k);
        break;
    }
    case Mode::Change: {
        if (auto e = archive::StationKey::changePassphrase(m_path, current, fresh, m_limits))
            return fail(*e, e->message == core::MessageCode::StationKeyWrongPassphrase ? m_current
                                                                                       : nullptr);
        if (!StationKeyStore::isUnlocked(m_path))
            if (auto k = archive::StationKey::load(m_path, fresh))
                StationKeyStore::keep(m_path, *k);
        break;
    }
    }
    setReason(QString());
    accept();
    return true;
}

void PassphraseDialog::askIfLocked(QWidget *parent,
                                   const std::function<void(const QString &)> &notice)
{
    const QString path
        = QSettings().value(archive::ArchiveLocation::keySettingsKey()).toString().trimmed();
    if (path.isEmpty() || StationKeyStore::isUnlocked(path))
        return;
    auto k = StationKeyStore::forSealing(path);
    if (k) {
        if (StationKeyStore::unprotectedNoticeDue() && notice)
            notice(Labels::message(core::MessageCode::StationKeyUnprotected,
                                   { QDir::toNativeSeparators(path) }));
        return;
    }
    // Other problems (rights, a damaged file) are Preferences' and the seal's to say.
    const core::MessageCode why = k.error().message;
    if (why != core::MessageCode::StationKeyPassphraseNeeded
        && why != core::MessageCode::StationKeyWrongPassphrase)
        return;
    PassphraseDialog dlg(Mode::Unlock, path, parent);
    if (why == core::MessageCode::StationKeyWrongPassphrase)
        dlg.setReason(reasonOf(k.error()));
    dlg.exec();
}

} // namespace brakelab::ui
