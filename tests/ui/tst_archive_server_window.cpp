// SPDX-License-Identifier: GPL-3.0-or-later
// The Archive window on the station's server and a laptop's Sync to it, against a throwaway
// PostgreSQL server (tests/archive/pg_test_server.h); rendered in both languages. Skips, saying
// why, without PostgreSQL.
#include "../archive/archive_test_support.h"
#include "../archive/pg_test_server.h"

#include "core/archive/archive.h"
#include "core/archive/archive_location.h"
#include "core/archive/station_key.h"
#include "ui/app_settings.h"
#include "ui/archive/archive_list_model.h"
#include "ui/archive/archive_window.h"
#include "ui/archive/archive_worker.h"
#include "ui/fonts.h"
#include "ui/language.h"
#include "ui/settings_dialog.h"

#include <QApplication>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTableView>
#include <QTextBrowser>
#include <QtTest>

using namespace brakelab;
using namespace brakelab::archive;
using brakelab::ui::ArchiveWindow;
using brakelab::ui::ArchiveWorker;

namespace {

NewTest makeTest(const QString &plate, const QString &op, int seed, int day)
{
    const core::Session s = test::sessionOf(
        { { QStringLiteral("lane-%1.csv").arg(seed), test::simulatedCsv(2, quint64(seed)) } },
        test::formFor(plate, QStringLiteral("LSVAB4187E20%1").arg(seed, 5, 10, QLatin1Char('0')), op,
                      QDateTime(QDate(2025, 6, day), QTime(10, 15))));
    return newTestFromSession(s, {}, QByteArray("%PDF-1.4 record ") + plate.toUtf8(), QStringLiteral("zh_CN"));
}

} // namespace

class TstArchiveServerWindow : public QObject
{
    Q_OBJECT

    std::unique_ptr<test::PgTestServer> m_pg;
    QTemporaryDir m_tmp;
    const QString m_db = QStringLiteral("station");
    QString m_laptop;
    QString m_keyFile, m_fingerprint, m_signedFolder;

    void render(QWidget &w, const QString &name)
    {
        w.show();
        QTest::qWait(100);
        const QString png = QStringLiteral(BRAKELAB_BINARY_DIR "/%1.png").arg(name);
        QVERIFY(w.grab().save(png));
        qInfo("rendered %s", qPrintable(png));
    }

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        ui::Fonts::install();
        QCoreApplication::setOrganizationName(QStringLiteral("BrakeLabTest"));
        QCoreApplication::setApplicationName(QStringLiteral("tst_archive_server_window"));
        QSettings().clear();
        qunsetenv("BRAKELAB_ARCHIVE");
        m_pg = std::make_unique<test::PgTestServer>();
        if (!m_pg->available())
            QSKIP(qPrintable(QStringLiteral("no throwaway PostgreSQL server: ") + m_pg->why()));
        for (const char *login : { "op", "sup", "aud" })
            QVERIFY(m_pg->createLogin(QLatin1String(login)));
        QVERIFY(m_pg->createDatabase(m_db));
        auto admin = Archive::initServer(m_pg->url(test::PgTestServer::admin(), m_db));
        QVERIFY2(admin, admin ? "" : qPrintable(admin.error().detail));
        QVERIFY(!(*admin)->grant(QStringLiteral("op"), QStringLiteral("operator")));
        QVERIFY(!(*admin)->grant(QStringLiteral("sup"), QStringLiteral("supervisor")));
        QVERIFY(!(*admin)->grant(QStringLiteral("aud"), QStringLiteral("auditor")));
        auto op = Archive::open(m_pg->url(QStringLiteral("op"), m_db));
        QVERIFY(op);
        QVERIFY((*op)->add(makeTest(QStringLiteral("粤B·12345"), QStringLiteral("张伟"), 1, 3)));
        QVERIFY((*op)->add(makeTest(QStringLiteral("粤B·67890"), QStringLiteral("王芳"), 2, 4)));
        // A laptop's folder archive with two tests the server does not hold.
        m_laptop = m_tmp.filePath(QStringLiteral("laptop"));
        auto local = Archive::open(m_laptop);
        QVERIFY(local);
        QVERIFY((*local)->add(makeTest(QStringLiteral("川A·00011"), QStringLiteral("赵六"), 11, 5)));
        QVERIFY((*local)->add(makeTest(QStringLiteral("川A·00012"), QStringLiteral("赵六"), 12, 6)));
    }

    void cleanupTestCase() { m_pg.reset(); }

    void init() { ui::Language::set(QStringLiteral("en")); }

    void theWindowAsksForThePasswordOnce()
    {
        const QByteArray saved = qgetenv("PGPASSWORD");
        qunsetenv("PGPASSWORD"); // libpq finds none: the window asks
        int asked = 0;
        QString askedFor;
        ArchiveWorker::setPasswordAsker([&](const QString &server) {
            ++asked;
            askedFor = server;
            return test::PgTestServer::password();
        });
        const QString url = m_pg->url(QStringLiteral("aud"), m_db);
        ArchiveWindow w;
        w.setErrorReporter([](const QString &t, const QString &x) { QFAIL(qPrintable(t + u' ' + x)); });
        w.show();
        QSignalSpy listed(&w, &ArchiveWindow::listed);
        w.setFolder(url);
        QTRY_COMPARE_WITH_TIMEOUT(w.model()->rowCount(), 2, 15000);
        QCOMPARE(asked, 1);
        QCOMPARE(askedFor, url);
        QCOMPARE(ArchiveWorker::password(url), test::PgTestServer::password());
        // The server archive has no Sync (it is the station's).
        w.setSyncServer(url);
        QVERIFY(!w.syncButton()->isVisible());
        QTRY_VERIFY_WITH_TIMEOUT(w.currentVersion().has_value(), 10000);
        QVERIFY(w.details()->toPlainText().contains(QLatin1String("Server login")));
        QVERIFY(w.details()->toPlainText().contains(QLatin1String("op")));
        // Never written to the settings.
        QSettings settings;
        for (const QString &k : settings.allKeys())
            QVERIFY(!settings.value(k).toString().contains(test::PgTestServer::password()));
        ArchiveWorker::setPasswordAsker({});
        qputenv("PGPASSWORD", saved);
    }

    void syncUploadsTheLaptopsTests()
    {
        ArchiveWindow w;
        QStringList errors;
        w.setErrorReporter([&](const QString &t, const QString &x) { errors << t + u' ' + x; });
        w.show();
        w.setSyncServer(m_pg->url(QStringLiteral("op"), m_db));
        w.setFolder(m_laptop);
        QTRY_COMPARE_WITH_TIMEOUT(w.model()->rowCount(), 2, 15000);
        QVERIFY(w.syncButton()->isVisible());
        QSignalSpy synced(&w, &ArchiveWindow::synced);
        w.syncButton()->click();
        QVERIFY(synced.wait(30000));
        QVERIFY2(errors.isEmpty(), qPrintable(errors.join(u'\n')));
        QVERIFY2(synced.first().first().toString().contains(QLatin1String("2 tests uploaded, 0 already")),
                 qPrintable(synced.first().first().toString()));
        QTRY_COMPARE_WITH_TIMEOUT(w.model()->index(0, ui::ArchiveListModel::ColStatus).data().toString(),
                                  QStringLiteral("Synced"), 10000);
        auto server = Archive::open(m_pg->url(QStringLiteral("aud"), m_db));
        QVERIFY(server);
        QCOMPARE(int((*server)->list({})->size()), 4);
        // Again: nothing twice.
        synced.clear();
        w.syncNow();
        QVERIFY(synced.wait(30000));
        QVERIFY2(synced.first().first().toString().contains(QLatin1String("0 tests uploaded, 2 already")),
                 qPrintable(synced.first().first().toString()));
        QCOMPARE(int((*server)->list({})->size()), 4);
    }

    void theDesktopApplicationSignsWithTheStationKey()
    {
        const QString keyFile = m_tmp.filePath(QStringLiteral("station.key"));
        auto key = StationKey::generate();
        QVERIFY(key && !key->saveUnprotected(keyFile));
        QSettings().setValue(ArchiveLocation::keySettingsKey(), keyFile);
        const QString folder = m_tmp.filePath(QStringLiteral("signed"));
        ArchiveWorker worker;
        worker.setFolder(folder);
        std::optional<bool> saved;
        const NewTest t = makeTest(QStringLiteral("沪A·5"), QStringLiteral("钱七"), 31, 7);
        worker.post<bool>(
            this, [t](const ArchiveWorker::Access &a) { return a && bool((*a)->add(t)); },
            [&saved](bool ok) { saved = ok; }, true);
        QTRY_VERIFY_WITH_TIMEOUT(saved.has_value(), 15000);
        QVERIFY(*saved);
        {
            ArchiveWindow w;
            w.resize(1180, 640);
            w.setFolder(folder);
            w.show();
            QTRY_VERIFY_WITH_TIMEOUT(w.currentVersion().has_value(), 15000);
            QVERIFY(w.currentVersion()->signature && w.currentVersion()->signature->valid);
            QVERIFY2(w.details()->toPlainText().contains(QStringLiteral("by the station key %1").arg(key->fingerprint())),
                     qPrintable(w.details()->toPlainText()));
            m_signedFolder = folder;
        }
        // A key file others can read stops saving (the archive is still read), with a message
        // saying what to do.
        QFile::setPermissions(keyFile, QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ReadOther);
        ArchiveWorker other;
        other.setFolder(m_tmp.filePath(QStringLiteral("signed2")));
        std::optional<QString> why;
        const NewTest t2 = makeTest(QStringLiteral("沪A·6"), QStringLiteral("钱七"), 32, 7);
        other.post<QString>(
            this,
            [t2](const ArchiveWorker::Access &a) {
                if (!a)
                    return a.error().detail;
                auto added = (*a)->add(t2);
                return added ? QString() : added.error().detail;
            },
            [&why](QString w) { why = w; }, true);
        QTRY_VERIFY_WITH_TIMEOUT(why.has_value(), 15000);
        QVERIFY2(why->contains(QLatin1String("chmod 600")), qPrintable(*why));
        QFile::setPermissions(keyFile, QFileDevice::ReadOwner | QFileDevice::WriteOwner);
        m_keyFile = keyFile;
        m_fingerprint = key->fingerprint();
    }

    void rendersInBothLanguages()
    {
        for (const QString &lang : { QStringLiteral("en"), QStringLiteral("zh_CN") }) {
            ui::Language::set(lang);
            {
                ArchiveWindow w;
                w.resize(1180, 640);
                w.setSyncServer(m_pg->url(QStringLiteral("sup"), m_db));
                w.setFolder(m_laptop);
                w.show();
                QTRY_COMPARE_WITH_TIMEOUT(w.model()->rowCount(), 2, 15000);
                QTRY_VERIFY_WITH_TIMEOUT(w.currentVersion().has_value(), 10000);
                QCOMPARE(w.syncButton()->text(), lang == QLatin1String("en") ? QStringLiteral("&Sync to station server")
                                                                             : QStringLiteral("同步到站服务器(&S)"));
                render(w, QStringLiteral("archive_sync_%1").arg(lang));
            }
            {
                ArchiveWindow w;
                w.resize(1180, 640);
                w.setFolder(m_pg->url(QStringLiteral("aud"), m_db));
                w.show();
                QTRY_COMPARE_WITH_TIMEOUT(w.model()->rowCount(), 4, 15000);
                QTRY_VERIFY_WITH_TIMEOUT(w.currentVersion().has_value(), 10000);
                render(w, QStringLiteral("archive_server_%1").arg(lang));
            }
            if (!m_signedFolder.isEmpty()) {
                ArchiveWindow w;
                w.resize(1180, 640);
                w.setFolder(m_signedFolder);
                w.show();
                QTRY_VERIFY_WITH_TIMEOUT(w.currentVersion().has_value(), 15000);
                render(w, QStringLiteral("archive_signed_%1").arg(lang));
            }
            {
                ui::AppSettings s;
                s.archiveLocation = m_laptop;
                s.archiveKey = m_keyFile;
                s.archiveServer = QStringLiteral("postgresql://op:secret@db.station/archive");
                ui::SettingsDialog dlg(s);
                QLabel *problem = nullptr;
                for (QLabel *l : dlg.findChildren<QLabel *>())
                    if (l->text().contains(lang == QLatin1String("en") ? QStringLiteral("password") : QStringLiteral("密码")))
                        problem = l;
                QVERIFY2(problem, "a password in the address is refused");
                render(dlg, QStringLiteral("preferences_server_bad_%1").arg(lang));
                QLineEdit *server = nullptr;
                for (QLineEdit *e : dlg.findChildren<QLineEdit *>())
                    if (e->text() == s.archiveServer)
                        server = e;
                QVERIFY(server);
                server->setText(QStringLiteral("postgresql://op@db.station:5432/archive"));
                QCOMPARE(dlg.settings().archiveServer, QStringLiteral("postgresql://op@db.station:5432/archive"));
                bool fingerprintShown = false;
                for (QLabel *l : dlg.findChildren<QLabel *>())
                    fingerprintShown = fingerprintShown || (!m_fingerprint.isEmpty() && l->text().contains(m_fingerprint));
                QVERIFY(fingerprintShown);
                render(dlg, QStringLiteral("preferences_server_%1").arg(lang));
            }
        }
        ui::Language::set(QStringLiteral("en"));
    }

    /// An amendment an operator's login may not upload: the window says which test and why, in
    /// Chinese without the server's English; with BRAKELAB_SHOT_DIR set, grabbed to PNG. Last:
    /// it leaves a test on the server.
    void anAbsentDatabaseIsWordedAsNoArchive()
    {
        // An address whose server answers but has no such database: the window says so, in
        // both languages, and does not send the operator to the network or to a folder.
        for (const QString &lang : { QStringLiteral("en"), QStringLiteral("zh_CN") }) {
            ui::Language::set(lang);
            ArchiveWindow w;
            w.setFolder(m_pg->url(QStringLiteral("op"), QStringLiteral("no_such_archive")));
            w.show();
            QTRY_VERIFY_WITH_TIMEOUT(!w.statusLabel()->toolTip().isEmpty(), 15000);
            const QString text = w.statusLabel()->toolTip();
            if (lang == QLatin1String("en")) {
                QVERIFY2(text.startsWith(QLatin1String("The station server's database holds no "
                                                       "BrakeLab archive")),
                         qPrintable(text));
                QVERIFY2(text.contains(QLatin1String("no_such_archive")), qPrintable(text));
                QVERIFY2(!text.contains(QLatin1String("network")), qPrintable(text));
            } else {
                QVERIFY2(text.contains(QStringLiteral("站服务器")), qPrintable(text));
                QVERIFY2(!text.contains(QStringLiteral("网络")), qPrintable(text));
                QVERIFY2(!text.contains(QStringLiteral("文件夹")), qPrintable(text));
            }
        }
    }

    void aRefusedUploadIsWorded()
    {
        const QString laptop = m_tmp.filePath(QStringLiteral("laptop-amended"));
        {
            auto local = Archive::open(laptop);
            QVERIFY(local);
            QVERIFY((*local)->add(
                makeTest(QStringLiteral("川A·00021"), QStringLiteral("赵六"), 21, 7)));
            QVERIFY((*local)->amend(1,
                makeTest(QStringLiteral("川A·00021"), QStringLiteral("赵六"), 21, 8),
                QStringLiteral("时间填错"), QStringLiteral("赵六")));
        }
        for (const QString &lang : { QStringLiteral("en"), QStringLiteral("zh_CN") }) {
            ui::Language::set(lang);
            ArchiveWindow w;
            w.show();
            w.setSyncServer(m_pg->url(QStringLiteral("op"), m_db));
            w.setFolder(laptop);
            QTRY_COMPARE_WITH_TIMEOUT(w.model()->rowCount(), 1, 15000);
            QSignalSpy synced(&w, &ArchiveWindow::synced);
            w.syncNow(); // the default reporter: a message box
            QVERIFY(synced.wait(30000));
            QMessageBox *box = nullptr;
            for (int i = 0; i < 50 && !box; ++i) {
                for (QWidget *tw : QApplication::topLevelWidgets())
                    if (auto *b = qobject_cast<QMessageBox *>(tw); b && b->isVisible())
                        box = b;
                if (!box)
                    QTest::qWait(20);
            }
            QVERIFY(box);
            const QString text = box->text();
            if (lang == QLatin1String("en")) {
                QVERIFY2(
                    text.contains(QStringLiteral("Test 2 (version 2) was not uploaded: the archive "
                                                 "server")),
                    qPrintable(text));
                QVERIFY2(
                    text.contains(QStringLiteral("refuses this: only a supervisor amends a test")),
                    qPrintable(text));
            } else {
                QVERIFY2(text.contains(QStringLiteral("检验 2（版本 2）未上传：档案服务器")),
                    qPrintable(text));
                QVERIFY2(text.contains(QStringLiteral("拒绝了此操作。")), qPrintable(text));
                QString rest = text;
                rest.remove(m_pg->url(QStringLiteral("op"), m_db));
                for (const QString &name :
                    { QStringLiteral("brakelab_supervisor"), QStringLiteral("op") })
                    rest.remove(name);
                QVERIFY2(!rest.contains(QRegularExpression(QStringLiteral("[A-Za-z]{2,}"))),
                    qPrintable(text));
            }
            const QString shots = qEnvironmentVariable("BRAKELAB_SHOT_DIR");
            if (!shots.isEmpty())
                box->grab().save(
                    QDir(shots).filePath(QStringLiteral("sync_refused_%1.png").arg(lang)));
            box->close();
        }
        ui::Language::set(QStringLiteral("en"));
    }
};

QTEST_MAIN(TstArchiveServerWindow)
#include "tst_archive_server_window.moc"
