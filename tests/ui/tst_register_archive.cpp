// SPDX-License-Identifier: GPL-3.0-or-later
// The instrument register's home is the station archive (ui/archive/archive_register.h,
// docs/archive.md "The instrument register"): the application takes the archive's register at
// start instead of its own copy, saves a change made in Preferences to the archive as the next
// version of the instrument, saves a change made while the archive could not be reached at the
// next start, keeps its copy (and says why) when the archive cannot be written, and shows a
// register only a supervisor changes without the buttons that change it, in both languages.
#include "core/archive/archive.h"
#include "core/archive/archive_location.h"
#include "core/model/instruments.h"
#include "ui/app_settings.h"
#include "ui/archive/archive_register.h"
#include "ui/instruments_page.h"
#include "ui/language.h"
#include "ui/main_window.h"

#include <QFile>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

#include <memory>

using namespace brakelab;

namespace {

core::Instrument receiver(const QString &certificate)
{
    core::Instrument i;
    i.role = core::InstrumentRole::Receiver;
    i.model = QStringLiteral("V200");
    i.serial = QStringLiteral("RX-1");
    i.certificate = certificate;
    i.validUntil = QDate(2027, 2, 28);
    return i;
}

core::InstrumentRegister registerWith(const QString &certificate)
{
    core::InstrumentRegister r;
    r.instruments.push_back(receiver(certificate));
    return r;
}

QString certificateOf(const std::optional<core::InstrumentRegister> &reg)
{
    return reg && !reg->instruments.empty() ? reg->instruments.front().certificate : QString();
}

/// The certificates of RX-1's versions in the archive at `folder`, oldest first.
QStringList historyOf(const QString &folder)
{
    auto a = archive::Archive::openExisting(folder);
    if (!a)
        return {QStringLiteral("cannot open: ") + a.error().detail};
    auto h = (*a)->instrumentHistory(QStringLiteral("RX-1"));
    if (!h)
        return {QStringLiteral("no history: ") + h.error().detail};
    QStringList out;
    for (const archive::InstrumentVersion &v : *h)
        out << v.instrument.certificate;
    return out;
}

} // namespace

class TstRegisterArchive : public QObject
{
    Q_OBJECT
    QTemporaryDir m_dir;

    /// A settings state: the archive at `location`, the copy `copy` and whether it is pending.
    void setUp(const QString &location, const QString &copyCertificate, bool pending)
    {
        QSettings().clear();
        QSettings().setValue(archive::ArchiveLocation::settingsKey(), location);
        ui::AppSettings s = ui::AppSettings::load();
        s.instrumentRegister = copyCertificate.isEmpty()
            ? QByteArray()
            : registerWith(copyCertificate).toJsonBytes();
        s.instrumentsPending = pending;
        s.save();
    }

    /// A folder archive whose register holds RX-1 with `certificate`.
    QString archiveWith(const QString &name, const QString &certificate)
    {
        const QString folder = m_dir.filePath(name);
        auto a = archive::Archive::open(folder, archive::Archive::Access::ReadWrite);
        if (!a)
            qFatal("%s", qPrintable(a.error().detail));
        auto saved = (*a)->saveInstruments(registerWith(certificate));
        if (!saved || saved->size() != 1)
            qFatal("the register was not saved");
        return folder;
    }

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("BrakeLabTestRegisterArchive"));
        QVERIFY(m_dir.isValid());
    }
    void cleanupTestCase()
    {
        QSettings().clear();
        ui::Language::set(QStringLiteral("en"));
    }

    /// The archive's register replaces the copy the settings kept: the archive is the station's.
    void theArchivesRegisterIsTaken()
    {
        const QString folder = archiveWith(QStringLiteral("a1"), QStringLiteral("JL-2"));
        setUp(folder, QStringLiteral("JL-1"), false);
        ui::MainWindow w;
        QTRY_COMPARE_WITH_TIMEOUT(int(w.instrumentRegisterLink()->source().kind),
                                  int(ui::RegisterSource::Kind::Archive), 20000);
        QCOMPARE(certificateOf(w.settings().instruments()), QStringLiteral("JL-2"));
        QCOMPARE(certificateOf(w.session().instruments), QStringLiteral("JL-2"));
        // ... and kept for the next start (the copy in use where the archive is out of reach).
        QCOMPARE(certificateOf(ui::AppSettings::load().instruments()), QStringLiteral("JL-2"));
        QCOMPARE(historyOf(folder), QStringList{QStringLiteral("JL-2")});
    }

    /// A certificate renewed in Preferences becomes the instrument's next version in the archive;
    /// the first stays in its history.
    void aChangeInPreferencesIsTheNextVersion()
    {
        const QString folder = archiveWith(QStringLiteral("a2"), QStringLiteral("JL-2"));
        setUp(folder, QString(), false);
        ui::MainWindow w;
        QTRY_COMPARE_WITH_TIMEOUT(int(w.instrumentRegisterLink()->source().kind),
                                  int(ui::RegisterSource::Kind::Archive), 20000);
        QSignalSpy saved(w.instrumentRegisterLink(), &ui::ArchiveRegister::saved);
        ui::AppSettings chosen = w.settings();
        chosen.instrumentRegister = registerWith(QStringLiteral("JL-3")).toJsonBytes();
        w.applyPreferences(chosen);
        QVERIFY(saved.wait(20000));
        QCOMPARE(saved.front().front().toInt(), 1);
        QCOMPARE(historyOf(folder), (QStringList{QStringLiteral("JL-2"), QStringLiteral("JL-3")}));
        QVERIFY(!ui::AppSettings::load().instrumentsPending);
        QCOMPARE(certificateOf(w.session().instruments), QStringLiteral("JL-3"));
    }

    /// A change made while the archive could not be written is kept on this computer, used, said,
    /// and saved to the archive at the next start.
    void aChangeOutOfReachIsSavedLater()
    {
        // A station server that does not answer (nothing listens on port 1 of this machine).
        const QString notAnswering = QStringLiteral("postgresql://zhangwei@127.0.0.1:1/brakelab");
        setUp(notAnswering, QStringLiteral("JL-1"), false);
        {
            ui::MainWindow w;
            QStringList reported;
            w.setErrorReporter([&reported](const QString &title, const QString &text) {
                reported << title + QStringLiteral(": ") + text;
            });
            QTRY_COMPARE_WITH_TIMEOUT(int(w.instrumentRegisterLink()->source().kind),
                                      int(ui::RegisterSource::Kind::Unreachable), 20000);
            QCOMPARE(certificateOf(w.settings().instruments()), QStringLiteral("JL-1"));
            ui::AppSettings chosen = w.settings();
            chosen.instrumentRegister = registerWith(QStringLiteral("JL-5")).toJsonBytes();
            QSignalSpy failed(w.instrumentRegisterLink(), &ui::ArchiveRegister::saveFailed);
            w.applyPreferences(chosen);
            QVERIFY(failed.wait(20000));
            QCOMPARE(reported.size(), 1);
            QVERIFY2(reported.front().contains(QLatin1String("kept on this computer")),
                     qPrintable(reported.front()));
            QVERIFY(ui::AppSettings::load().instrumentsPending);
            QCOMPARE(certificateOf(w.session().instruments), QStringLiteral("JL-5"));
        }
        // The station archive is back (here: the setting points to one): the pending change goes
        // there at the next start, after the version it follows.
        const QString folder = archiveWith(QStringLiteral("a3"), QStringLiteral("JL-2"));
        QSettings().setValue(archive::ArchiveLocation::settingsKey(), folder);
        ui::MainWindow w;
        QSignalSpy saved(w.instrumentRegisterLink(), &ui::ArchiveRegister::saved);
        QVERIFY(saved.wait(20000));
        QCOMPARE(historyOf(folder), (QStringList{QStringLiteral("JL-2"), QStringLiteral("JL-5")}));
        QVERIFY(!ui::AppSettings::load().instrumentsPending);
        QCOMPARE(certificateOf(w.settings().instruments()), QStringLiteral("JL-5"));
    }

    /// An archive without a register gets the copy when Preferences is confirmed.
    void anEmptyArchiveGetsTheCopy()
    {
        const QString folder = m_dir.filePath(QStringLiteral("a4"));
        setUp(folder, QStringLiteral("JL-7"), false);
        ui::MainWindow w;
        QTRY_COMPARE_WITH_TIMEOUT(int(w.instrumentRegisterLink()->source().kind),
                                  int(ui::RegisterSource::Kind::Empty), 20000);
        QVERIFY(!QFileInfo::exists(folder)); // looking makes no archive
        QSignalSpy saved(w.instrumentRegisterLink(), &ui::ArchiveRegister::saved);
        w.applyPreferences(w.settings());
        QVERIFY(saved.wait(20000));
        QCOMPARE(historyOf(folder), QStringList{QStringLiteral("JL-7")});
    }

    /// The page says where its register comes from; one that only a supervisor changes has no
    /// Add, Edit, Retire or Import; the Chinese text has no English words.
    void thePageSaysWhereTheRegisterIs_data()
    {
        QTest::addColumn<QString>("lang");
        QTest::newRow("en") << QStringLiteral("en");
        QTest::newRow("zh_CN") << QStringLiteral("zh_CN");
    }
    void thePageSaysWhereTheRegisterIs()
    {
        QFETCH(QString, lang);
        ui::Language::set(lang);
        ui::InstrumentsPage page(registerWith(QStringLiteral("JL-2")).toJsonBytes());
        ui::RegisterSource src;
        src.kind = ui::RegisterSource::Kind::ArchiveOnly;
        src.location = QStringLiteral("postgresql://zhangwei@dbhost:5432/brakelab");
        page.setSource(src);
        page.table()->selectRow(0);
        QVERIFY(page.sourceText().contains(src.location));
        QStringList enabled;
        for (QPushButton *b : page.findChildren<QPushButton *>())
            if (b->isEnabled())
                enabled << b->text();
        QCOMPARE(enabled.size(), 1); // Export register… only
        QVERIFY(!page.editable());
        if (const QString shots = qEnvironmentVariable("BRAKELAB_SHOT_DIR"); !shots.isEmpty()) {
            page.resize(page.sizeHint().expandedTo(QSize(900, 420)));
            page.grab().save(shots + QStringLiteral("/register_server_%1.png").arg(lang));
        }
        src.kind = ui::RegisterSource::Kind::Archive;
        src.location = m_dir.filePath(QStringLiteral("a1"));
        page.setSource(src);
        page.table()->selectRow(0);
        QVERIFY(page.editable());
        int on = 0;
        for (QPushButton *b : page.findChildren<QPushButton *>())
            on += b->isEnabled();
        QCOMPARE(on, 5);
        if (lang == QLatin1String("zh_CN")) {
            for (auto kind : {ui::RegisterSource::Kind::Archive, ui::RegisterSource::Kind::ArchiveOnly,
                              ui::RegisterSource::Kind::Empty}) {
                src.kind = kind;
                page.setSource(src);
                QString text = page.sourceText();
                text.remove(src.location).remove(QStringLiteral("ISO/IEC 17025"));
                QVERIFY2(!text.contains(QRegularExpression(QStringLiteral("[A-Za-z]{2,}"))),
                         qPrintable(text));
            }
        }
        ui::Language::set(QStringLiteral("en"));
    }
};

QTEST_MAIN(TstRegisterArchive)
#include "tst_register_archive.moc"
