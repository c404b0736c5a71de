// SPDX-License-Identifier: GPL-3.0-or-later
// Preferences > Archive, the connection to the station server (docs/archive.md, "The connection
// to the server"): the station's CA certificate, this computer's certificate and its key, shown
// in fields of their own and kept as parameters of the server address; the rules BrakeLab checks
// before connecting shown on the page; a refusal of the connection as the Archive window shows
// it, in both languages. The page and the message box are rendered to PNG in the build folder.
#include "../archive/archive_test_support.h"

#include "core/archive/archive.h"
#include "ui/app_settings.h"
#include "ui/archive/archive_list_model.h"
#include "ui/archive/archive_window.h"
#include "ui/fonts.h"
#include "ui/language.h"
#include "ui/settings_dialog.h"

#include <QApplication>
#include <QDialogButtonBox>
#include <QPushButton>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

using namespace brakelab;
using namespace brakelab::archive;
using brakelab::ui::ArchiveWindow;

class TstArchiveTlsSettings : public QObject
{
    Q_OBJECT

    QTemporaryDir m_tmp;

    QString file(const QString &name, QFileDevice::Permissions perm)
    {
        const QString path = m_tmp.filePath(name);
        QFile f(path);
        if (f.open(QIODevice::WriteOnly))
            f.write("-----BEGIN CERTIFICATE-----\n");
        f.close();
        QFile::setPermissions(path, perm);
        return path;
    }

    static QLineEdit *editWithText(QWidget &w, const QString &text)
    {
        for (QLineEdit *e : w.findChildren<QLineEdit *>())
            if (e->text() == text)
                return e;
        return nullptr;
    }

    /// The text of the visible label holding `words`, or empty.
    static QString labelWith(QWidget &w, const QString &words)
    {
        for (QLabel *l : w.findChildren<QLabel *>())
            if (l->text().contains(words))
                return l->text();
        return QString();
    }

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
        QCoreApplication::setApplicationName(QStringLiteral("tst_archive_tls_settings"));
    }

    void theFilesAreFieldsOfTheirOwnAndParametersOfTheAddress()
    {
        const auto rw = QFileDevice::ReadOwner | QFileDevice::WriteOwner;
        const QString ca = file(QStringLiteral("station-ca.crt"), rw | QFileDevice::ReadOther);
        const QString crt = file(QStringLiteral("lina.crt"), rw | QFileDevice::ReadOther);
        const QString key = file(QStringLiteral("lina.key"), rw);
        const QString stored = QStringLiteral("postgresql://lina@db.station:5432/brakelab?"
                                              "sslmode=verify-full&sslrootcert=%1")
                                   .arg(ca);
        for (const QString &lang : { QStringLiteral("en"), QStringLiteral("zh_CN") }) {
            ui::Language::set(lang);
            ui::AppSettings s;
            s.archiveServer = stored;
            ui::SettingsDialog dlg(s);
            dlg.showArchivePage();
            // The address without the files; the CA in its field; kept as it was.
            QLineEdit *server = editWithText(dlg, QStringLiteral("postgresql://lina@db.station:5432/brakelab"));
            QVERIFY(server);
            QLineEdit *caEdit = editWithText(dlg, ca);
            QVERIFY(caEdit);
            QCOMPARE(dlg.settings().archiveServer, stored);
            const QString required = lang == QLatin1String("en") ? QStringLiteral("would not be encrypted")
                                                                 : QStringLiteral("不会加密");
            QVERIFY(labelWith(dlg, required).isEmpty());
            // Without the CA: the page says the server would not be connected to.
            caEdit->clear();
            QCOMPARE(dlg.settings().archiveServer, QStringLiteral("postgresql://lina@db.station:5432/brakelab"));
            QVERIFY2(!labelWith(dlg, required).isEmpty(), qPrintable(lang));
            render(dlg, QStringLiteral("preferences_archive_tls_missing_%1").arg(lang));
            // The CA again, and a client certificate whose key others can read.
            caEdit->setText(ca);
            QVERIFY(labelWith(dlg, required).isEmpty());
            QCOMPARE(dlg.findChild<QLineEdit *>(QStringLiteral("sslrootcert")), caEdit);
            auto *certEdit = dlg.findChild<QLineEdit *>(QStringLiteral("sslcert"));
            auto *keyEdit = dlg.findChild<QLineEdit *>(QStringLiteral("sslkey"));
            QVERIFY(certEdit && keyEdit);
            certEdit->setText(crt);
            keyEdit->setText(key);
            QCOMPARE(dlg.settings().archiveServer,
                     QStringLiteral("postgresql://lina@db.station:5432/brakelab?sslmode=verify-full"
                                    "&sslrootcert=%1&sslcert=%2&sslkey=%3")
                         .arg(ca, crt, key));
            render(dlg, QStringLiteral("preferences_archive_tls_%1").arg(lang));
            QFile::setPermissions(key, rw | QFileDevice::ReadOther);
            keyEdit->setText(QString());
            keyEdit->setText(key); // validated again
            const QString access = lang == QLatin1String("en") ? QStringLiteral("can be read or changed by other users")
                                                               : QStringLiteral("其他用户");
            QVERIFY2(!labelWith(dlg, access).isEmpty(), qPrintable(lang));
            render(dlg, QStringLiteral("preferences_archive_tls_key_%1").arg(lang));
            QFile::setPermissions(key, rw);
            // A parameter BrakeLab does not take: named, and OK is not possible.
            server->setText(QStringLiteral("postgresql://lina@db.station:5432/brakelab?passfile=/tmp/p"));
            QVERIFY2(!labelWith(dlg, QStringLiteral("'passfile'")).isEmpty()
                         || !labelWith(dlg, QStringLiteral("“passfile”")).isEmpty(),
                     qPrintable(lang));
            QVERIFY(!dlg.findChild<QDialogButtonBox *>()->button(QDialogButtonBox::Ok)->isEnabled());
            // An address that asks for verify-ca keeps it.
            server->setText(QStringLiteral("postgresql://lina@db.station:5432/brakelab?sslmode=verify-ca"));
            QVERIFY(dlg.settings().archiveServer.startsWith(QStringLiteral(
                "postgresql://lina@db.station:5432/brakelab?sslmode=verify-ca&sslrootcert=")));
        }
        ui::Language::set(QStringLiteral("en"));
    }

    /// The Archive window's sync to a server on another machine without TLS: refused before
    /// connecting, the message box saying why, in both languages.
    void aRefusedConnectionIsExplained()
    {
        const QString laptop = m_tmp.filePath(QStringLiteral("laptop"));
        {
            auto local = Archive::open(laptop);
            QVERIFY(local);
            const core::Session session = test::sessionOf(
                { { QStringLiteral("run-1.csv"), test::simulatedCsv(2, 1) } },
                test::formFor(QStringLiteral("川A·00031"), QStringLiteral("VIN31"), QStringLiteral("赵六"),
                              QDateTime(QDate(2025, 6, 3), QTime(9, 0))));
            QVERIFY((*local)->add(newTestFromSession(session, {}, QByteArray("%PDF-1.4 record"),
                                                     QStringLiteral("en"))));
        }
        for (const QString &lang : { QStringLiteral("en"), QStringLiteral("zh_CN") }) {
            ui::Language::set(lang);
            ArchiveWindow w;
            w.show();
            w.setSyncServer(QStringLiteral("postgresql://lina@192.0.2.1/brakelab"));
            w.setFolder(laptop);
            QTRY_COMPARE_WITH_TIMEOUT(w.model()->rowCount(), 1, 15000);
            w.syncNow();
            QMessageBox *box = nullptr;
            for (int i = 0; i < 250 && !box; ++i) {
                for (QWidget *tw : QApplication::topLevelWidgets())
                    if (auto *b = qobject_cast<QMessageBox *>(tw); b && b->isVisible())
                        box = b;
                if (!box)
                    QTest::qWait(20);
            }
            QVERIFY(box);
            const QString text = box->text();
            QVERIFY2(text.contains(lang == QLatin1String("en") ? QStringLiteral("would not be encrypted and verified")
                                                               : QStringLiteral("不会加密")),
                     qPrintable(text));
            render(*box, QStringLiteral("archive_tls_refused_%1").arg(lang));
            box->close();
        }
        ui::Language::set(QStringLiteral("en"));
    }
};

QTEST_MAIN(TstArchiveTlsSettings)
#include "tst_archive_tls_settings.moc"
