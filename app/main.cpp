// SPDX-License-Identifier: GPL-3.0-or-later
// brakelab: the desktop application (docs/gui.md). Wiring only (STYLE 2.4):
//   brakelab [FILE…] [--lang zh_CN|en] [--archive] [--screenshot PNG] [--size WxH]
// With --screenshot the files are opened, the main window is rendered with the first run
// selected as soon as it is shown (a long log's other runs may still be evaluated), written to
// PNG, and the program exits (documentation and tests). --archive opens the
// Archive window (with --screenshot: renders it, its newest test selected, instead).
#include "ui/app_icon.h"
#include "ui/app_settings.h"
#include "ui/archive/archive_actions.h"
#include "ui/archive/archive_window.h"
#include "ui/archive/passphrase_dialog.h"
#include "ui/archive/station_key_store.h"
#include "ui/fonts.h"
#include "ui/language.h"
#include "ui/main_window.h"
#include "ui/archive/archive_list_model.h"
#include "ui/run_list_model.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QPixmap>
#include <QStatusBar>
#include <QTimer>

#include <cstdio>
#include <memory>

int main(int argc, char *argv[])
{
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("BrakeLab"));
    QApplication::setApplicationName(QStringLiteral("BrakeLab"));
    QApplication::setApplicationVersion(QStringLiteral(BRAKELAB_VERSION));
    QApplication::setWindowIcon(brakelab::ui::AppIcon::icon());
    // The desktop entry (packaging/linux): the window belongs to it (Wayland app id, task bar).
    QGuiApplication::setDesktopFileName(QStringLiteral("org.brakelab.BrakeLab"));
    brakelab::ui::Fonts::install(); // CJK fallback for every widget and chart (ui/fonts.h)

    QCommandLineParser parser;
    parser.setApplicationDescription(
        QStringLiteral("GNSS braking road tests after GB/T 44415-2024."));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(QStringLiteral("FILE"),
                                 QStringLiteral("Logs or a .brakelab session to open."),
                                 QStringLiteral("[FILE…]"));
    const QCommandLineOption langOpt(QStringLiteral("lang"),
                                     QStringLiteral("Language: zh_CN or en."),
                                     QStringLiteral("CODE"));
    const QCommandLineOption shotOpt(QStringLiteral("screenshot"),
                                     QStringLiteral("Render the main window to PNG and exit."),
                                     QStringLiteral("PNG"));
    const QCommandLineOption sizeOpt(QStringLiteral("size"),
                                     QStringLiteral("Window size for --screenshot (default "
                                                    "1366x768, a laptop screen)."),
                                     QStringLiteral("WxH"), QStringLiteral("1366x768"));
    const QCommandLineOption archiveOpt(QStringLiteral("archive"),
                                        QStringLiteral("Open the Archive window."));
    parser.addOption(langOpt);
    parser.addOption(archiveOpt);
    parser.addOption(shotOpt);
    parser.addOption(sizeOpt);
    parser.process(app);

    using namespace brakelab::ui;
    const AppSettings settings = AppSettings::load();
    QString lang = parser.value(langOpt);
    if (lang.isEmpty())
        lang = Language::resolve(settings.language);
    if (!Language::available().contains(lang)) {
        std::fprintf(stderr, "brakelab: --lang must be one of %s\n",
                     qPrintable(Language::available().join(QStringLiteral(", "))));
        return 2;
    }
    Language::set(lang);

    const QStringList files = parser.positionalArguments();
    // The first log starts decoding while the window is built, unless the files are not opened
    // (the Archive window's screenshot).
    MainWindow window(parser.isSet(shotOpt) && parser.isSet(archiveOpt) ? QStringList() : files);
    if (!parser.isSet(shotOpt)) {
        window.showOnScreen(); // within the screen (a saved geometry only where it fits)
        if (!files.isEmpty())
            window.openFiles(files);
        if (parser.isSet(archiveOpt))
            window.archiveActions()->showArchive();
        // The station key's passphrase, once after the start (docs/archive.md, "The station key
        // at rest"); the unlocked key lives in memory only and is wiped at quit.
        QObject::connect(&app, &QCoreApplication::aboutToQuit, [] { StationKeyStore::forget(); });
        QTimer::singleShot(0, &window, [&window] {
            PassphraseDialog::askIfLocked(&window, [&window](const QString &notice) {
                window.statusBar()->showMessage(notice, 30000);
            });
            // The archive opens with its key usable: its instrument register again, now.
            window.refreshInstrumentRegister();
            // An unclosed journal in the recording folder (crash, power loss): offer to recover
            // it.
            window.offerJournalRecovery();
        });
        const int code = app.exec();
        StationKeyStore::forget();
        return code;
    }

    // ---- --screenshot ----------------------------------------------------------------------
    const QString png = parser.value(shotOpt);
    const QStringList wh = parser.value(sizeOpt).split(QLatin1Char('x'));
    const QSize size = wh.size() == 2 ? QSize(wh[0].toInt(), wh[1].toInt()) : QSize();
    window.resize(size.isValid() && !size.isEmpty() ? size : QSize(1366, 768));
    int exitCode = 0;
    window.setErrorReporter([&exitCode](const QString &title, const QString &text) {
        std::fprintf(stderr, "brakelab: %s: %s\n", qPrintable(title), qPrintable(text));
        exitCode = 3;
    });
    window.show();
    if (parser.isSet(archiveOpt)) {
        // The Archive window, once its list and the newest test's details are in.
        ArchiveWindow *aw = window.archiveActions()->showArchive();
        aw->resize(size.isValid() && !size.isEmpty() ? size : QSize(1180, 760));
        auto grabArchive = [&, aw] {
            QTimer::singleShot(300, aw, [&, aw] {
                if (!aw->grab().save(png, "PNG")) {
                    std::fprintf(stderr, "brakelab: cannot write %s\n", qPrintable(png));
                    exitCode = 3;
                }
                app.exit(exitCode);
            });
        };
        QObject::connect(aw, &ArchiveWindow::detailsShown, aw, grabArchive, Qt::SingleShotConnection);
        QObject::connect(aw, &ArchiveWindow::listed, aw, [aw, grabArchive] {
            if (aw->model()->rowCount() == 0)
                grabArchive();
        }, Qt::SingleShotConnection);
        return app.exec();
    }
    auto shoot = [&] {
        if (window.runModel()->rowCount() > 0)
            window.selectRun(0);
        // Let layouts and the charts' decimation settle before grabbing.
        QTimer::singleShot(300, &window, [&] {
            const QPixmap pm = window.grab();
            if (!pm.save(png, "PNG")) {
                std::fprintf(stderr, "brakelab: cannot write %s\n", qPrintable(png));
                exitCode = 3;
            }
            app.exit(exitCode);
        });
    };
    // The window as the operator first sees it: a log's first run in (the others of a long log
    // still being evaluated, docs/gui.md "Opening a large log"), or the load over (an error).
    auto shot = std::make_shared<bool>(false);
    auto shootOnce = [shoot, shot] {
        if (!*shot) {
            *shot = true;
            shoot();
        }
    };
    QObject::connect(&window, &MainWindow::firstRunShown, &window, [&window, shootOnce] {
        if (window.queuedLoads() == 0) // the last of the files (one that fails: exit code 3)
            shootOnce();
    });
    QObject::connect(&window, &MainWindow::loadingFinished, &window, shootOnce);
    if (files.isEmpty())
        QTimer::singleShot(0, &window, shoot);
    else
        window.openFiles(files);
    return app.exec();
}
