// SPDX-License-Identifier: GPL-3.0-or-later
// Preferences > Receivers: importing a receiver profile keeps it in the station's settings (a
// malformed one is refused with its line and key, in the interface's language), removing it
// drops it.
#include "core/formats/receiver_profile.h"
#include "ui/app_settings.h"
#include "ui/language.h"
#include "ui/settings_dialog.h"

#include <QCoreApplication>
#include <QFile>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

using namespace brakelab;

namespace {

const QByteArray kProfile
    = "{\n  \"name\": \"XYZ brake box\",\n  \"vendor\": \"XYZ Instruments\",\n"
      "  \"sentences\": [ { \"tag\": \"$PXYZ,EVT\",\n"
      "    \"time\": { \"field\": 2, \"format\": \"hhmmss\" } } ]\n}\n";

QString write(const QTemporaryDir &dir, const char *name, const QByteArray &bytes)
{
    QFile f(dir.filePath(QString::fromLatin1(name)));
    f.open(QIODevice::WriteOnly);
    f.write(bytes);
    return f.fileName();
}

} // namespace

class TestReceiverSettings : public QObject
{
    Q_OBJECT
    QTemporaryDir m_dir;

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("BrakeLabTestReceivers"));
        QVERIFY(m_dir.isValid());
    }

    void importKeepRemove()
    {
        ui::Language::set(QStringLiteral("en"));
        ui::AppSettings s;
        ui::SettingsDialog dlg(s);
        QVERIFY(dlg.importReceiverProfile(write(m_dir, "xyz.json", kProfile)));
        QCOMPARE(dlg.receiverProfileNames(), QStringList { QStringLiteral("XYZ brake box") });
        // Imported again: replaced, not listed twice.
        QVERIFY(dlg.importReceiverProfile(write(m_dir, "xyz.json", kProfile)));
        QCOMPARE(dlg.receiverProfileNames().size(), 1);
        ui::AppSettings out = dlg.settings();
        QCOMPARE(out.receiverProfiles.size(), 1);
        out.save();
        const ui::AppSettings back = ui::AppSettings::load();
        QCOMPARE(back.receiverProfiles, out.receiverProfiles);
        const auto combined = back.receiverProfile();
        QVERIFY(combined);
        QVERIFY(!combined->required); // tried on every log
        QCOMPARE(combined->sentences.size(), std::size_t(1));

        ui::SettingsDialog again(back);
        QCOMPARE(again.receiverProfileNames().size(), 1);
        again.removeReceiverProfile(0);
        QVERIFY(again.receiverProfileNames().isEmpty());
        QVERIFY(again.settings().receiverProfiles.isEmpty());
        QVERIFY(!again.settings().receiverProfile());
    }

    void malformedProfileIsRefused_data()
    {
        QTest::addColumn<QString>("lang");
        QTest::addColumn<QString>("words");
        QTest::newRow("en") << QStringLiteral("en") << QStringLiteral("chanel");
        QTest::newRow("zh_CN") << QStringLiteral("zh_CN") << QStringLiteral("chanel");
    }

    void malformedProfileIsRefused()
    {
        QFETCH(QString, lang);
        QFETCH(QString, words);
        ui::Language::set(lang);
        QByteArray bad = kProfile;
        bad.replace("\"tag\": \"$PXYZ,EVT\",", "\"tag\": \"$PXYZ,EVT\", \"chanel\": 1,");
        ui::SettingsDialog dlg(ui::AppSettings {});
        QVERIFY(!dlg.importReceiverProfile(write(m_dir, "bad.json", bad)));
        QVERIFY(dlg.receiverProfileNames().isEmpty());
        const QString e = dlg.importError();
        QVERIFY2(e.contains(QStringLiteral("bad.json")) && e.contains(words) && e.contains(u'4'),
            qPrintable(e));
        if (lang == QLatin1String("zh_CN"))
            QVERIFY2(e.contains(QStringLiteral("行")), qPrintable(e));
        ui::Language::set(QStringLiteral("en"));
    }
};

QTEST_MAIN(TestReceiverSettings)
#include "tst_receiver_settings.moc"
