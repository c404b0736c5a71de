// SPDX-License-Identifier: GPL-3.0-or-later
// The station key's passphrase in the application (docs/archive.md, "The station key at rest"):
// without a configured key nothing is asked; with a protected one the prompt (filled here
// programmatically) unlocks it, a wrong passphrase keeps it open with the reason, Skip leaves
// records unsealed and so not issued; BRAKELAB_KEY_PASSPHRASE serves without a prompt;
// Preferences shows whether the key is protected and protects it or changes its passphrase.
// Both languages fit. With BRAKELAB_SHOT_DIR set, the prompt and the key row are saved as PNG.
#include "core/archive/archive.h"
#include "core/archive/archive_location.h"
#include "core/archive/station_key.h"
#include "layout_audit.h"
#include "ui/archive/archive_window.h"
#include "ui/archive/archive_worker.h"
#include "ui/archive/passphrase_dialog.h"
#include "ui/archive/station_key_store.h"
#include "ui/app_settings.h"
#include "ui/fonts.h"
#include "ui/labels.h"
#include "ui/language.h"
#include "ui/report/report_actions.h"
#include "ui/settings_dialog.h"

#include <QApplication>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QScrollArea>
#include <QSettings>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>

using namespace brakelab;
using archive::KeyDerivationLimits;
using archive::StationKey;
using ui::PassphraseDialog;

namespace {

const KeyDerivationLimits kFast = KeyDerivationLimits::leastForTests();

/// Runs `fill` on the modal PassphraseDialog once it is open (askIfLocked's exec()), or records
/// that none came within two seconds.
struct WhenPrompted {
    explicit WhenPrompted(std::function<void(PassphraseDialog *)> f)
        : fill(std::move(f))
    {
    }
    std::function<void(PassphraseDialog *)> fill;
    bool prompted = false;
    QString reason;
    /// The timers' context: they stop with this object.
    std::unique_ptr<QObject> context = std::make_unique<QObject>();

    void arm()
    {
        QTimer::singleShot(50, context.get(), [this] { poll(0); });
    }
    void poll(int tries)
    {
        if (auto *d = qobject_cast<PassphraseDialog *>(QApplication::activeModalWidget())) {
            prompted = true;
            reason = d->reason();
            fill(d);
            return;
        }
        if (tries < 40)
            QTimer::singleShot(50, context.get(), [this, tries] { poll(tries + 1); });
    }
};

bool sealedWith(const StationKey &key, QString *why)
{
    core::InspectionRecord rec;
    if (!ui::sealWithStationKey(rec, why))
        return false;
    return rec.seal && rec.seal->publicKey == key.publicKey()
        && StationKey::verify(key.publicKey(), rec.signedBytes(), rec.seal->signature);
}

} // namespace

class TstStationKeyPrompt : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;

    QString newKey(const char *name, const QByteArray &phrase, StationKey *out = nullptr)
    {
        auto k = StationKey::generate();
        const QString p = m_dir.filePath(QLatin1String(name));
        if (!k || (phrase.isEmpty() ? k->saveUnprotected(p) : k->save(p, phrase, kFast)))
            return {};
        if (out)
            *out = *k;
        return p;
    }
    static void configure(const QString &path)
    {
        if (path.isEmpty())
            QSettings().remove(archive::ArchiveLocation::keySettingsKey());
        else
            QSettings().setValue(archive::ArchiveLocation::keySettingsKey(), path);
    }

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("BrakeLabTestKeyPrompt"));
        QSettings().clear();
        qunsetenv("BRAKELAB_KEY_PASSPHRASE");
        ui::Fonts::install();
        ui::Language::set(QStringLiteral("en"));
        QVERIFY(m_dir.isValid());
    }
    void init()
    {
        ui::StationKeyStore::forget();
        qunsetenv("BRAKELAB_KEY_PASSPHRASE");
    }
    void cleanupTestCase()
    {
        configure(QString());
        ui::Language::set(QStringLiteral("en"));
    }

    void noConfiguredKeyNoPrompt()
    {
        configure(QString());
        WhenPrompted w { [](PassphraseDialog *d) { d->reject(); } };
        w.arm();
        QStringList notices;
        PassphraseDialog::askIfLocked(nullptr, [&](const QString &n) { notices << n; });
        QTest::qWait(150);
        QVERIFY(!w.prompted);
        w.context.reset(); // stops looking for a prompt
        QVERIFY(notices.isEmpty());
        QString why;
        core::InspectionRecord rec;
        QVERIFY(ui::sealWithStationKey(rec, &why)); // nothing to seal with: issued unsealed
        QVERIFY(!rec.seal);
    }

    void theUnlockPromptAsksAgainWithTheReason()
    {
        StationKey key;
        const QString path = newKey("prompt.key", "Pruefstrecke 7", &key);
        QVERIFY(!path.isEmpty());
        configure(path);
        PassphraseDialog dlg(PassphraseDialog::Mode::Unlock, path);
        dlg.show();
        QVERIFY(QTest::qWaitForWindowExposed(&dlg));
        QCOMPARE(dlg.currentField()->echoMode(), QLineEdit::Password);
        QVERIFY(!dlg.newField());
        QCOMPARE(dlg.acceptButton()->text(), QStringLiteral("Unlock"));
        QCOMPARE(dlg.skipButton()->text(), QStringLiteral("Skip"));
        // Wrong: stays open, says why, the field emptied for the next try.
        QTest::keyClicks(dlg.currentField(), QStringLiteral("Pruefstrecke 8"));
        QTest::mouseClick(dlg.acceptButton(), Qt::LeftButton);
        QVERIFY(dlg.isVisible());
        QCOMPARE(dlg.reason(), ui::Labels::message(core::MessageCode::StationKeyWrongPassphrase,
                                                   { path }));
        QVERIFY(dlg.currentField()->text().isEmpty());
        QVERIFY(!ui::StationKeyStore::isUnlocked(path));
        QString why;
        QVERIFY(!sealedWith(key, &why)); // still locked: refused, and why
        QVERIFY2(why.contains(path) && why.contains(QStringLiteral("protected by a passphrase")),
                 qPrintable(why));
        // Right: accepted, unlocked, and the seal is the key's.
        QTest::keyClicks(dlg.currentField(), QStringLiteral("Pruefstrecke 7"));
        QTest::mouseClick(dlg.acceptButton(), Qt::LeftButton);
        QCOMPARE(dlg.result(), int(QDialog::Accepted));
        QVERIFY(dlg.currentField()->text().isEmpty());
        QVERIFY(ui::StationKeyStore::isUnlocked(path));
        QVERIFY2(sealedWith(key, &why), qPrintable(why));
        // Forgotten (what quitting does): locked again.
        ui::StationKeyStore::forget();
        QVERIFY(!sealedWith(key, &why));
    }

    void afterTheStartItAsksOnceAndSkipLeavesRecordsUnsealed()
    {
        StationKey key;
        const QString path = newKey("start.key", "Anfahrt 1234", &key);
        configure(path);
        // Skip: nothing unlocked, every seal refused.
        WhenPrompted skip { [](PassphraseDialog *d) {
            QTest::mouseClick(d->skipButton(), Qt::LeftButton);
        } };
        skip.arm();
        PassphraseDialog::askIfLocked(nullptr, {});
        QVERIFY(skip.prompted);
        QVERIFY(skip.reason.isEmpty());
        QString why;
        QVERIFY(!sealedWith(key, &why));
        // Asked again (after Preferences): unlocked; then not asked any more.
        WhenPrompted enter { [](PassphraseDialog *d) {
            d->currentField()->setText(QStringLiteral("Anfahrt 1234"));
            QTest::mouseClick(d->acceptButton(), Qt::LeftButton);
        } };
        enter.arm();
        PassphraseDialog::askIfLocked(nullptr, {});
        QVERIFY(enter.prompted);
        QVERIFY(ui::StationKeyStore::isUnlocked(path));
        QVERIFY2(sealedWith(key, &why), qPrintable(why));
        WhenPrompted none { [](PassphraseDialog *d) { d->reject(); } };
        none.arm();
        PassphraseDialog::askIfLocked(nullptr, {});
        QTest::qWait(150);
        QVERIFY(!none.prompted);
        none.context.reset();
        // A key file others may read seals nothing, unlocked or not.
        QFile::setPermissions(path, QFileDevice::ReadOwner | QFileDevice::WriteOwner
                                        | QFileDevice::ReadOther);
        QVERIFY(!sealedWith(key, &why));
        QVERIFY2(why.contains(QStringLiteral("other users")), qPrintable(why));
        QFile::setPermissions(path, QFileDevice::ReadOwner | QFileDevice::WriteOwner);
    }

    /// A station key whose passphrase was not entered stops the application's saves to the
    /// archive (nothing saved unsigned) but not its reading (lists, search, the register); once
    /// the key is unlocked the same worker saves, signed.
    void aLockedKeyStopsSavesNotReading()
    {
        StationKey key;
        const QString path = newKey("archive.key", "Archiv 5678", &key);
        const QString folder = m_dir.filePath(QStringLiteral("keyed-archive"));
        core::Instrument rx;
        rx.role = core::InstrumentRole::Receiver;
        rx.serial = QStringLiteral("RX-9");
        rx.certificate = QStringLiteral("C-1");
        rx.validUntil = QDate(2099, 1, 1);
        {
            auto a = archive::Archive::open(folder);
            QVERIFY(a);
            QVERIFY((*a)->saveInstrument(rx));
        }
        configure(path);
        ui::ArchiveWorker worker;
        worker.setFolder(folder);
        QObject context;
        struct Outcome {
            bool done = false;
            QString error;
            QStringList certificates;
            bool signedVersion = false;
        };
        auto run = [&](const QString &certificate) -> Outcome {
            Outcome out;
            worker.post<Outcome>(
                &context,
                [certificate](const ui::ArchiveWorker::Access &a) {
                    Outcome o;
                    o.done = true;
                    if (!a) {
                        o.error = a.error().detail;
                        return o;
                    }
                    auto reg = (*a)->instrumentRegister();
                    if (reg)
                        for (const core::Instrument &i : reg->instruments)
                            o.certificates << i.certificate;
                    core::Instrument next;
                    next.role = core::InstrumentRole::Receiver;
                    next.serial = QStringLiteral("RX-9");
                    next.certificate = certificate;
                    next.validUntil = QDate(2099, 1, 1);
                    auto saved = (*a)->saveInstrument(next);
                    if (!saved)
                        o.error = saved.error().detail;
                    else
                        o.signedVersion = *saved && (*saved)->signature.has_value();
                    return o;
                },
                [&out](Outcome o) { out = o; });
            (void)QTest::qWaitFor([&out] { return out.done; }, 20000); // done checked below
            return out;
        };
        const Outcome locked = run(QStringLiteral("C-2"));
        QVERIFY(locked.done);
        QCOMPARE(locked.certificates, QStringList{QStringLiteral("C-1")}); // read
        QVERIFY2(locked.error.contains(QLatin1String("protected by a passphrase")),
                 qPrintable(locked.error)); // not saved
        ui::StationKeyStore::keep(path, key);
        const Outcome unlocked = run(QStringLiteral("C-3"));
        QVERIFY2(unlocked.error.isEmpty(), qPrintable(unlocked.error));
        QVERIFY(unlocked.signedVersion);
        auto a = archive::Archive::openExisting(folder);
        QVERIFY(a);
        auto history = (*a)->instrumentHistory(QStringLiteral("RX-9"));
        QVERIFY(history);
        QCOMPARE(int(history->size()), 2); // C-1 and C-3: nothing of the locked attempt
        QCOMPARE(history->back().instrument.certificate, QStringLiteral("C-3"));
        configure(QString());
    }

    void theVariableServesTheApplication()
    {
        StationKey key;
        const QString path = newKey("variable.key", "from the variable", &key);
        configure(path);
        qputenv("BRAKELAB_KEY_PASSPHRASE", "from the variable");
        WhenPrompted w { [](PassphraseDialog *d) { d->reject(); } };
        w.arm();
        PassphraseDialog::askIfLocked(nullptr, {});
        QTest::qWait(150);
        QVERIFY(!w.prompted);
        w.context.reset(); // stops looking for a prompt
        QVERIFY(ui::StationKeyStore::isUnlocked(path));
        QString why;
        QVERIFY2(sealedWith(key, &why), qPrintable(why));
        // A wrong one: asked, with the reason.
        ui::StationKeyStore::forget();
        qputenv("BRAKELAB_KEY_PASSPHRASE", "not from the variable");
        WhenPrompted asked { [](PassphraseDialog *d) {
            d->currentField()->setText(QStringLiteral("from the variable"));
            d->submit();
        } };
        asked.arm();
        PassphraseDialog::askIfLocked(nullptr, {});
        QVERIFY(asked.prompted);
        QCOMPARE(asked.reason, ui::Labels::message(core::MessageCode::StationKeyWrongPassphrase,
                                                   { path }));
        QVERIFY(ui::StationKeyStore::isUnlocked(path));
    }

    void anEarlierKeyIsUsedAndANoticeSaysItOnce()
    {
        StationKey key;
        const QString path = newKey("plain.key", QByteArray(), &key);
        configure(path);
        QStringList notices;
        WhenPrompted w { [](PassphraseDialog *d) { d->reject(); } };
        w.arm();
        PassphraseDialog::askIfLocked(nullptr, [&](const QString &n) { notices << n; });
        PassphraseDialog::askIfLocked(nullptr, [&](const QString &n) { notices << n; });
        QTest::qWait(150);
        QVERIFY(!w.prompted);
        w.context.reset(); // stops looking for a prompt
        QCOMPARE(notices, QStringList { ui::Labels::message(
                              core::MessageCode::StationKeyUnprotected, { path }) });
        QString why;
        QVERIFY2(sealedWith(key, &why), qPrintable(why));
    }

    void protectAndChangeFromTheDialog()
    {
        StationKey key;
        const QString path = newKey("migrate.key", QByteArray(), &key);
        PassphraseDialog protect(PassphraseDialog::Mode::Protect, path);
        protect.setLimits(kFast);
        QVERIFY(!protect.currentField());
        protect.newField()->setText(QStringLiteral("abcdefgh"));
        protect.repeatField()->setText(QStringLiteral("abcdefgX"));
        QVERIFY(!protect.submit());
        QCOMPARE(protect.reason(),
                 ui::Labels::message(core::MessageCode::StationKeyPassphraseMismatch, {}));
        protect.newField()->setText(QStringLiteral("abcdefg"));
        protect.repeatField()->setText(QStringLiteral("abcdefg"));
        QVERIFY(!protect.submit());
        QCOMPARE(protect.reason(), ui::Labels::message(
                                       core::MessageCode::StationKeyPassphraseTooShort, { QStringLiteral("8") }));
        QVERIFY(!StationKey::isProtected(path));
        protect.newField()->setText(QStringLiteral("abcdefgh"));
        protect.repeatField()->setText(QStringLiteral("abcdefgh"));
        QVERIFY(protect.submit());
        QVERIFY(StationKey::isProtected(path));
        QVERIFY(ui::StationKeyStore::isUnlocked(path));
        auto opened = StationKey::load(path, QByteArray("abcdefgh"));
        QVERIFY(opened && opened->publicKey() == key.publicKey());

        PassphraseDialog change(PassphraseDialog::Mode::Change, path);
        change.setLimits(kFast);
        change.currentField()->setText(QStringLiteral("abcdefgX"));
        change.newField()->setText(QStringLiteral("new passphrase"));
        change.repeatField()->setText(QStringLiteral("new passphrase"));
        QVERIFY(!change.submit());
        QCOMPARE(change.reason(),
                 ui::Labels::message(core::MessageCode::StationKeyWrongPassphrase, { path }));
        change.currentField()->setText(QStringLiteral("abcdefgh"));
        QVERIFY(change.submit());
        QVERIFY(!StationKey::load(path, QByteArray("abcdefgh")));
        QVERIFY(StationKey::load(path, QByteArray("new passphrase")));
    }

    void preferencesShowWhetherTheKeyIsProtected()
    {
        StationKey a, b;
        const QString prot = newKey("pref_protected.key", "preferences 1", &a);
        const QString plain = newKey("pref_plain.key", QByteArray(), &b);
        ui::AppSettings s;
        s.archiveKey = prot;
        {
            ui::SettingsDialog dlg(s);
            dlg.showArchivePage(); // the key's row is on Preferences > Archive
            QVERIFY(dlg.stationKeyInfo().contains(a.fingerprint()));
            QVERIFY(dlg.stationKeyInfo().contains(QStringLiteral("Protected by a passphrase")));
            QVERIFY(dlg.stationKeyPassphraseButton()->isVisibleTo(&dlg));
            QCOMPARE(dlg.stationKeyPassphraseButton()->text(), QStringLiteral("Change passphrase…"));
        }
        s.archiveKey = plain;
        {
            ui::SettingsDialog dlg(s);
            dlg.showArchivePage();
            QVERIFY(dlg.stationKeyInfo().contains(b.fingerprint()));
            QVERIFY(dlg.stationKeyInfo().contains(QStringLiteral("Stored without a passphrase")));
            QCOMPARE(dlg.stationKeyPassphraseButton()->text(),
                     QStringLiteral("Protect with a passphrase…"));
            QVERIFY(dlg.stationKeyPassphraseButton()->isVisibleTo(&dlg));
        }
        s.archiveKey.clear();
        {
            ui::SettingsDialog dlg(s);
            dlg.showArchivePage();
            QVERIFY(dlg.stationKeyInfo().isEmpty());
            QVERIFY(!dlg.stationKeyPassphraseButton()->isVisibleTo(&dlg));
        }
    }

    void theArchiveWindowSaysALockedKeyAtOnce()
    {
        StationKey key;
        const QString path = newKey("banner.key", "Banner 2468", &key);
        const QString plain = newKey("banner_plain.key", QByteArray());
        const QString folder = m_dir.filePath(QStringLiteral("banner-archive"));
        QVERIFY(archive::Archive::open(folder));
        ui::ArchiveWindow w;
        w.setFolder(folder);
        // No key configured: nothing to say.
        configure(QString());
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(!w.keyBanner()->isVisible());
        // A protected key nobody unlocked (Skip at the start): said before any save is tried.
        configure(path);
        w.updateKeyBanner();
        QVERIFY(w.keyBanner()->isVisible());
        const QString shots = qEnvironmentVariable("BRAKELAB_SHOT_DIR");
        if (!shots.isEmpty())
            w.grab().save(shots + QStringLiteral("/archive_key_banner_en.png"));
        // Unlocked (as the banner's button does through the dialog): the line goes.
        ui::StationKeyStore::keep(path, key);
        w.updateKeyBanner();
        QVERIFY(!w.keyBanner()->isVisible());
        ui::StationKeyStore::forget();
        // The passphrase in the environment serves the saves: nothing locked.
        qputenv("BRAKELAB_KEY_PASSPHRASE", "Banner 2468");
        w.updateKeyBanner();
        QVERIFY(!w.keyBanner()->isVisible());
        qunsetenv("BRAKELAB_KEY_PASSPHRASE");
        // A key of the earlier, unencrypted kind seals without a passphrase.
        configure(plain);
        w.updateKeyBanner();
        QVERIFY(!w.keyBanner()->isVisible());
        // Chinese: the line and its button in Chinese only.
        configure(path);
        ui::Language::set(QStringLiteral("zh_CN"));
        QCoreApplication::processEvents(); // the language change reaches the window
        w.updateKeyBanner();
        QVERIFY(w.keyBanner()->isVisible());
        const QRegularExpression english(QStringLiteral("[A-Za-z]{3,}"));
        for (QLabel *l : w.keyBanner()->findChildren<QLabel *>())
            QVERIFY2(!english.match(l->text()).hasMatch(), qPrintable(l->text()));
        QVERIFY2(!english.match(w.unlockButton()->text()).hasMatch(),
                 qPrintable(w.unlockButton()->text()));
        if (!shots.isEmpty())
            w.grab().save(shots + QStringLiteral("/archive_key_banner_zh.png"));
        ui::Language::set(QStringLiteral("en"));
        configure(QString());
    }

    void bothLanguagesFit_data()
    {
        QTest::addColumn<QString>("lang");
        QTest::newRow("en") << QStringLiteral("en");
        QTest::newRow("zh_CN") << QStringLiteral("zh_CN");
    }
    void bothLanguagesFit()
    {
        QFETCH(QString, lang);
        ui::Language::set(lang);
        const bool zh = lang == QLatin1String("zh_CN");
        StationKey key;
        const QString path = newKey(zh ? "shot_zh.key" : "shot_en.key", "screenshots 1", &key);
        const QString shots = qEnvironmentVariable("BRAKELAB_SHOT_DIR");
        const QRegularExpression english(QStringLiteral("[A-Za-z]{3,}"));
        auto noEnglish = [&](QString text) {
            text.remove(QDir::toNativeSeparators(path)).remove(key.fingerprint());
            text.remove(QStringLiteral("SHA256")).remove(QStringLiteral("BrakeLab")); // the name
            return !english.match(text).hasMatch();
        };
        for (auto mode : { PassphraseDialog::Mode::Unlock, PassphraseDialog::Mode::Protect,
                           PassphraseDialog::Mode::Change }) {
            PassphraseDialog dlg(mode, path);
            if (mode == PassphraseDialog::Mode::Unlock)
                dlg.setReason(ui::Labels::message(core::MessageCode::StationKeyWrongPassphrase,
                                                  { path }));
            dlg.show();
            QVERIFY(QTest::qWaitForWindowExposed(&dlg));
            QTest::qWait(50);
            if (!shots.isEmpty())
                dlg.grab().save(QStringLiteral("%1/station_key_%2_%3.png")
                                    .arg(shots, QString::number(int(mode)), lang));
            test::LayoutAudit audit;
            audit.audit(&dlg);
            for (const QString &f : audit.failures())
                qInfo("%s", qPrintable(f));
            QVERIFY2(audit.failures().isEmpty(), "texts cut off (listed above)");
            if (zh) {
                QVERIFY2(noEnglish(dlg.windowTitle()), qPrintable(dlg.windowTitle()));
                for (QLabel *l : dlg.findChildren<QLabel *>())
                    QVERIFY2(noEnglish(l->text()), qPrintable(l->text()));
                for (QPushButton *b : dlg.findChildren<QPushButton *>())
                    QVERIFY2(noEnglish(b->text()), qPrintable(b->text()));
            }
        }
        const QString plain = m_dir.filePath(QStringLiteral("shot_plain.key"));
        if (!QFileInfo::exists(plain))
            QVERIFY(!newKey("shot_plain.key", QByteArray()).isEmpty());
        ui::AppSettings s;
        for (const QString &p : { path, plain }) {
            s.archiveKey = p;
            ui::SettingsDialog dlg(s);
            dlg.showArchivePage();
            dlg.resize(760, 640);
            dlg.show();
            QVERIFY(QTest::qWaitForWindowExposed(&dlg));
            QTest::qWait(50);
            if (zh) {
                QString info = dlg.stationKeyInfo();
                info.remove(StationKey::inspect(p)->fingerprint);
                QVERIFY2(noEnglish(info), qPrintable(info));
                QVERIFY2(noEnglish(dlg.stationKeyPassphraseButton()->text()),
                         qPrintable(dlg.stationKeyPassphraseButton()->text()));
            }
            if (!shots.isEmpty())
                dlg.grab().save(QStringLiteral("%1/preferences_key_%2_%3.png")
                                    .arg(shots, p == path ? QStringLiteral("protected")
                                                          : QStringLiteral("plain"),
                                         lang));
        }
        ui::Language::set(QStringLiteral("en"));
    }
};

QTEST_MAIN(TstStationKeyPrompt)
#include "tst_station_key_prompt.moc"
