// SPDX-License-Identifier: GPL-3.0-or-later
// The window on a laptop screen (docs/gui.md, "Small screens"). The offscreen platform is given
// one screen of the size in BRAKELAB_LAYOUT_SCREEN (default 1366x768; ctest runs it again as
// 1920x1080 with QT_SCALE_FACTOR=1.25, i.e. 1536 × 864 logical pixels). The window opens by its
// own rule (MainWindow::showOnScreen) inside the screen's available area; then, in English and in
// Chinese, the main window with the demo session, the same while recording live (a run completed
// and shown in the live panel) and the Preferences dialog are searched for any text that is cut
// off or elided (tests/ui/layout_audit.h walks every visible widget: labels, buttons, headers,
// cells, chart legends ...). Qt's own texts come in Chinese (qt6-translations-l10n).
#include "core/sim/braking_simulator.h"
#include "core/sim/sim_writers.h"
#include "layout_audit.h"
#include "ui/app_settings.h"
#include "ui/archive/archive_window.h"
#include "ui/fonts.h"
#include "ui/language.h"
#include "ui/live/journal_recovery.h"
#include "ui/live/live_panel.h"
#include "ui/main_window.h"
#include "ui/results_view.h"
#include "ui/report/report_actions.h"
#include "ui/run_list_model.h"
#include "ui/settings_dialog.h"
#include "ui/units.h"

#include <QBuffer>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QLibraryInfo>
#include <QPushButton>
#include <QScreen>
#include <QSettings>
#include <QSignalSpy>
#include <QTimer>
#include <QTreeWidget>
#include <QTreeWidgetItemIterator>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

using namespace brakelab;
using brakelab::ui::MainWindow;

namespace {

QSize g_screenPixels(1366, 768);

QString demoSession()
{
    return QDir::cleanPath(QStringLiteral(BRAKELAB_TEST_DATA_DIR)
                           + QStringLiteral("/../../resources/samples/demo_session.brakelab"));
}

/// The simulated receiver of the live case: three runs, replayed as fast as they are read.
live::SerialReader::DeviceFactory replay()
{
    core::sim::SimConfig cfg;
    cfg.rateHz = 20;
    cfg.runs = 2;
    cfg.seed = 5;
    const QByteArray bytes = core::sim::writeNmea(core::sim::simulate(cfg).run);
    return [bytes]() -> std::unique_ptr<QIODevice> {
        auto b = std::make_unique<QBuffer>();
        b->setData(bytes);
        b->open(QIODevice::ReadOnly);
        return b;
    };
}

/// Each text that does not fit on its own line of the test's output; the summary for QVERIFY2.
QString report(const QString &what, const test::LayoutAudit &audit)
{
    for (const QString &f : audit.failures())
        qInfo("%s: %s", qPrintable(what), qPrintable(f));
    return QStringLiteral("%1: %2 of %3 texts do not fit (listed above)")
        .arg(what)
        .arg(audit.failures().size())
        .arg(audit.textsChecked());
}

/// The rows "en" and "zh_CN" of a test's column `lang`.
void languageRows()
{
    QTest::addColumn<QString>("lang");
    QTest::newRow("en") << QStringLiteral("en");
    QTest::newRow("zh_CN") << QStringLiteral("zh_CN");
}

void settle(QWidget &w);

/// The demo session opened in the shown window `w`, its first run selected, the layouts settled.
bool openDemo(MainWindow &w)
{
    if (!QTest::qWaitForWindowExposed(&w))
        return false;
    QSignalSpy loaded(&w, &MainWindow::loadingFinished);
    w.openFiles({demoSession()});
    if (!loaded.wait(20000))
        return false;
    w.selectRun(0);
    settle(w);
    return true;
}

void settle(QWidget &w)
{
    // Layouts, the charts' deferred layout and the item views' delayed layout.
    for (int i = 0; i < 5; ++i) {
        QCoreApplication::processEvents();
        QTest::qWait(30);
    }
    w.repaint();
    QCoreApplication::processEvents();
}

} // namespace

class TstLayout : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("BrakeLabTest"));
        // ctest runs this test twice at once (ui_tst_layout_scaled sets QT_SCALE_FACTOR): each
        // keeps its own settings, so that one's saved window does not reach the other.
        QCoreApplication::setApplicationName(
            QStringLiteral("tst_layout") + QString::fromLocal8Bit(qgetenv("QT_SCALE_FACTOR")));
        QSettings().clear();
        ui::Fonts::install();
        QVERIFY(m_dir.isValid());
        QVERIFY(QFile::exists(demoSession()));
        ui::setRecordingFolder(m_dir.filePath(QStringLiteral("live")));
        qInfo("screen %dx%d device pixels, scale %s: %dx%d logical, available %dx%d",
              g_screenPixels.width(), g_screenPixels.height(),
              qEnvironmentVariable("QT_SCALE_FACTOR", QStringLiteral("1")).toLatin1().constData(),
              QGuiApplication::primaryScreen()->size().width(),
              QGuiApplication::primaryScreen()->size().height(),
              QGuiApplication::primaryScreen()->availableGeometry().width(),
              QGuiApplication::primaryScreen()->availableGeometry().height());
    }

    void cleanupTestCase()
    {
        QSettings().clear();
        ui::Language::set(QStringLiteral("en"));
    }

    void screenIsTheLaptops()
    {
        const double scale = qEnvironmentVariable("QT_SCALE_FACTOR", QStringLiteral("1")).toDouble();
        const QSize logical = QGuiApplication::primaryScreen()->size();
        QCOMPARE(logical.width(), qRound(g_screenPixels.width() / scale));
        QCOMPARE(logical.height(), qRound(g_screenPixels.height() / scale));
    }

    // ---- The window opens inside the screen ---------------------------------------------------
    void opensInsideTheScreen()
    {
        QSettings().remove(QStringLiteral("window"));
        // At 125 % a maximised window's device pixels (1920) convert to 1537 logical ones: a
        // rounding of one logical pixel, not a window larger than the screen.
        const QRect available = QGuiApplication::primaryScreen()->availableGeometry().adjusted(
            0, 0, 1, 1);
        {
            MainWindow w;
            w.showOnScreen();
            QVERIFY(QTest::qWaitForWindowExposed(&w));
            QVERIFY2(available.contains(w.frameGeometry()),
                     qPrintable(QStringLiteral("%1,%2 %3x%4 outside %5x%6")
                                    .arg(w.frameGeometry().x()).arg(w.frameGeometry().y())
                                    .arg(w.frameGeometry().width()).arg(w.frameGeometry().height())
                                    .arg(available.width()).arg(available.height())));
            // A geometry saved on a large monitor is not restored here.
            w.showNormal();
            w.setGeometry(100, 100, 2400, 1300);
            w.close();
        }
        {
            MainWindow w;
            w.showOnScreen();
            QVERIFY(QTest::qWaitForWindowExposed(&w));
            QVERIFY(available.contains(w.frameGeometry()));
            // One that fits is restored.
            w.showNormal();
            w.setGeometry(40, 30, 1200, 680);
            QCoreApplication::processEvents();
            w.close();
        }
        MainWindow w;
        w.showOnScreen();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QCOMPARE(w.geometry(), QRect(40, 30, 1200, 680));
        QCOMPARE(MainWindow::initialGeometry(QRect(0, 0, 2560, 1400), QRect(0, 0, 2400, 1300)).size(),
                 QSize(2400, 1300));
        QVERIFY(MainWindow::initialGeometry(QRect(0, 0, 1366, 740), QRect(0, 0, 1500, 950)).isNull());
        QVERIFY(MainWindow::initialGeometry(QRect(0, 0, 1366, 740), QRect()).isNull());
        QSettings().remove(QStringLiteral("window"));
    }

    // ---- Every text fits ----------------------------------------------------------------------
    void mainWindowTextsFit_data()
    {
        QTest::addColumn<QString>("lang");
        QTest::addColumn<bool>("live");
        QTest::newRow("en") << QStringLiteral("en") << false;
        QTest::newRow("zh_CN") << QStringLiteral("zh_CN") << false;
        QTest::newRow("en, recording live") << QStringLiteral("en") << true;
        QTest::newRow("zh_CN, recording live") << QStringLiteral("zh_CN") << true;
    }

    void mainWindowTextsFit()
    {
        QFETCH(QString, lang);
        QFETCH(bool, live);
        QSettings().remove(QStringLiteral("window"));
        ui::Language::set(lang);
        MainWindow w;
        w.setErrorReporter([](const QString &t, const QString &m) { QFAIL(qPrintable(t + m)); });
        w.showOnScreen();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QSignalSpy loaded(&w, &MainWindow::loadingFinished);
        w.openFiles({demoSession()});
        QVERIFY(loaded.wait(20000));
        w.selectRun(0);
        if (live) {
            w.liveDock()->show();
            ui::LivePanel *panel = w.livePanel();
            panel->setDeviceFactory(replay());
            QVERIFY(panel->start());
            // Both runs recorded and shown (the session had 3 runs).
            QTRY_COMPARE_WITH_TIMEOUT(w.runModel()->rowCount(), 5, 20000);
            QVERIFY(panel->isRecording());
        }
        settle(w);
        test::LayoutAudit audit;
        audit.audit(&w);
        QVERIFY2(audit.failures().isEmpty(),
                 qPrintable(report(QStringLiteral("main window %1 %2x%3%4")
                                       .arg(lang).arg(w.width()).arg(w.height())
                                       .arg(live ? QStringLiteral(", live") : QString()),
                                   audit)));
        QVERIFY(audit.textsChecked() > 100);
        if (live) {
            // In the vehicle: the receiver's state and the last run's v_a0, S, MFDD and verdict
            // at once (no scrolling), in type twice the normal size.
            ui::LivePanel *panel = w.livePanel();
            QVERIFY(w.isCompactLive() == (w.width() < MainWindow::kRoomyWidth));
            QWidget *glance = panel->glanceBlock();
            QVERIFY(glance->isVisible());
            const QRect inWindow(glance->mapTo(&w, QPoint(0, 0)), glance->size());
            QVERIFY(w.rect().contains(inWindow));
            const QStringList texts = panel->glanceTexts();
            QCOMPARE(texts.size(), 6);
            for (int i = 2; i < 6; ++i)
                QVERIFY2(texts[i] != ui::Units::missing(), qPrintable(texts.join(u'|')));
            QVERIFY(texts[0].contains(ui::LivePanel::fixName(4))); // RTK fixed
            const double normal = QApplication::font().pointSizeF();
            int big = 0;
            for (QLabel *l : glance->findChildren<QLabel *>())
                if (texts.mid(2).contains(l->text())) {
                    QVERIFY2(l->font().pointSizeF() >= 1.9 * normal,
                             qPrintable(QStringLiteral("%1: %2 pt").arg(l->text()).arg(l->font().pointSizeF())));
                    ++big;
                }
            QVERIFY(big >= 4);
            w.livePanel()->liveSession()->stopAndWait(5000);
        }
    }

    void resultsFitHalfAScreen_data() { languageRows(); }

    /// A window snapped to half of a 1920-pixel screen: the results view's texts are all whole
    /// (the limits and clauses wrap instead of leaving the items a few pixels, where words were
    /// cut).
    void resultsFitHalfAScreen()
    {
        QFETCH(QString, lang);
        QSettings().remove(QStringLiteral("window"));
        ui::Language::set(lang);
        MainWindow w;
        w.resize(960, std::min(720, g_screenPixels.height() - 60));
        w.show();
        QVERIFY(openDemo(w));
        QTreeWidget *tree = w.resultsView()->tree();
        tree->expandAll();
        settle(w);
        test::LayoutAudit audit;
        audit.audit(w.resultsView());
        QVERIFY2(audit.failures().isEmpty(),
                 qPrintable(report(QStringLiteral("results %1, window %2 px wide").arg(lang).arg(w.width()),
                                   audit)));
        QVERIFY(audit.textsChecked() > 50);
        // The items keep a readable width: a fifth of the view at least (some 20 px before).
        QVERIFY2(tree->header()->sectionSize(0) >= tree->viewport()->width() / 5,
                 qPrintable(QStringLiteral("item column %1 px of %2")
                                .arg(tree->header()->sectionSize(0))
                                .arg(tree->viewport()->width())));
        QCOMPARE(tree->header()->sectionResizeMode(2), QHeaderView::Interactive); // wraps
        ui::Language::set(QStringLiteral("en"));
    }

    void distanceCorrectionRowOnOneLine_data() { languageRows(); }

    /// The ΔS row of the results view is one line high on the laptop screen, like v_a0's.
    void distanceCorrectionRowOnOneLine()
    {
        QFETCH(QString, lang);
        QSettings().remove(QStringLiteral("window"));
        ui::Language::set(lang);
        MainWindow w;
        w.showOnScreen();
        QVERIFY(openDemo(w));
        QTreeWidget *tree = w.resultsView()->tree();
        QTreeWidgetItem *va0 = nullptr, *dS = nullptr;
        for (QTreeWidgetItemIterator it(tree); *it; ++it) {
            const QString clause = (*it)->text(4);
            if (clause == QStringLiteral("GB/T 44415 7.1"))
                va0 = *it;
            else if (clause == QStringLiteral("GB/T 44415 7.5 (8)"))
                dS = *it;
        }
        QVERIFY(va0 && dS);
        const int one = tree->visualItemRect(va0).height();
        QVERIFY(one > 0);
        QVERIFY2(tree->visualItemRect(dS).height() <= one,
                 qPrintable(QStringLiteral("%1: %2 px high, one line is %3 px (window %4 px wide)")
                                .arg(dS->text(0)).arg(tree->visualItemRect(dS).height()).arg(one)
                                .arg(w.width())));
        ui::Language::set(QStringLiteral("en"));
    }

    void preferencesTextsFit_data()
    {
        QTest::addColumn<QString>("lang");
        QTest::newRow("en") << QStringLiteral("en");
        QTest::newRow("zh_CN") << QStringLiteral("zh_CN");
    }

    void preferencesTextsFit()
    {
        QFETCH(QString, lang);
        ui::Language::set(lang);
        ui::SettingsDialog dlg(ui::AppSettings::load());
        dlg.show();
        QVERIFY(QTest::qWaitForWindowExposed(&dlg));
        settle(dlg);
        const QRect available = QGuiApplication::primaryScreen()->availableGeometry();
        QVERIFY(dlg.width() <= available.width() && dlg.height() <= available.height());
        test::LayoutAudit audit;
        audit.audit(&dlg);
        QVERIFY2(audit.failures().isEmpty(), qPrintable(report(QStringLiteral("preferences ") + lang, audit)));
        QVERIFY(audit.textsChecked() > 10);
        // The second page: the measurement uncertainty and the receiver's certificate.
        dlg.showUncertaintyPage();
        settle(dlg);
        QVERIFY(dlg.width() <= available.width() && dlg.height() <= available.height());
        test::LayoutAudit second;
        second.audit(&dlg);
        QVERIFY2(second.failures().isEmpty(), qPrintable(report(QStringLiteral("preferences, uncertainty ") + lang, second)));
        QVERIFY(second.textsChecked() > 10);
        if (qEnvironmentVariableIsSet("BRAKELAB_SHOTS"))
            dlg.grab().save(QStringLiteral("%1/preferences_uncertainty_%2.png").arg(qEnvironmentVariable("BRAKELAB_SHOTS"), lang));
        // The third page: the receiver profiles, with one imported.
        QTemporaryDir dir;
        QFile f(dir.filePath(QStringLiteral("xyz.json")));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(R"({"name": "XYZ brake box", "vendor": "XYZ Instruments", "model": "BB-2",
                    "sentences": [{"tag": "$PXYZ,EVT", "time": {"field": 2, "format": "hhmmss"}}]})");
        f.close();
        QVERIFY(dlg.importReceiverProfile(f.fileName()));
        dlg.showReceiversPage();
        settle(dlg);
        QVERIFY(dlg.width() <= available.width() && dlg.height() <= available.height());
        test::LayoutAudit third;
        third.audit(&dlg);
        QVERIFY2(third.failures().isEmpty(), qPrintable(report(QStringLiteral("preferences, receivers ") + lang, third)));
        if (qEnvironmentVariableIsSet("BRAKELAB_SHOTS"))
            dlg.grab().save(QStringLiteral("%1/preferences_receivers_%2.png").arg(qEnvironmentVariable("BRAKELAB_SHOTS"), lang));
        // The Archive page: the archive, the station server and the connection to it.
        dlg.showArchivePage();
        settle(dlg);
        QVERIFY(dlg.width() <= available.width() && dlg.height() <= available.height());
        test::LayoutAudit archive;
        archive.audit(&dlg);
        QVERIFY2(archive.failures().isEmpty(), qPrintable(report(QStringLiteral("preferences, archive ") + lang, archive)));
        QVERIFY(archive.textsChecked() > 8);
        if (qEnvironmentVariableIsSet("BRAKELAB_SHOTS"))
            dlg.grab().save(QStringLiteral("%1/preferences_archive_%2.png").arg(qEnvironmentVariable("BRAKELAB_SHOTS"), lang));
    }

    // ---- The record's dialogs fit the screen and show what they hold --------------------------
    void printPreviewFitsTheScreen()
    {
        ui::Language::set(QStringLiteral("en"));
        MainWindow w;
        w.setErrorReporter([](const QString &t, const QString &m) { QFAIL(qPrintable(t + m)); });
        w.showOnScreen();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QSignalSpy loaded(&w, &MainWindow::loadingFinished);
        w.openFiles({demoSession()});
        QVERIFY(loaded.wait(20000));
        auto *report = w.findChild<ui::ReportActions *>();
        QVERIFY(report);
        const QRect available = QGuiApplication::primaryScreen()->availableGeometry();
        QRect seen;
        QTimer::singleShot(300, &w, [&] {
            QWidget *dlg = QApplication::activeModalWidget();
            if (!dlg)
                return;
            seen = dlg->frameGeometry();
            if (qEnvironmentVariableIsSet("BRAKELAB_SHOTS"))
                dlg->grab().save(qEnvironmentVariable("BRAKELAB_SHOTS") + QStringLiteral("/preview.png"));
            qobject_cast<QDialog *>(dlg)->reject();
        });
        report->previewAction()->trigger();
        QVERIFY(seen.isValid());
        QVERIFY2(seen.width() <= available.width() && seen.height() <= available.height(),
                 qPrintable(QStringLiteral("preview %1x%2, screen %3x%4")
                                .arg(seen.width()).arg(seen.height())
                                .arg(available.width()).arg(available.height())));
    }

    // The Archive window opens with its buttons and status line on the screen (a laptop's
    // 768 pixels, less the title bar), not below it.
    void archiveWindowFitsTheScreen()
    {
        ui::Language::set(QStringLiteral("zh_CN"));
        ui::ArchiveWindow aw(nullptr);
        aw.show();
        QVERIFY(QTest::qWaitForWindowExposed(&aw));
        const QRect available = QGuiApplication::primaryScreen()->availableGeometry();
        QVERIFY2(aw.width() + 16 <= available.width() && aw.height() + 48 <= available.height(),
                 qPrintable(QStringLiteral("archive window %1x%2, screen %3x%4")
                                .arg(aw.width()).arg(aw.height())
                                .arg(available.width()).arg(available.height())));
        ui::Language::set(QStringLiteral("en"));
    }

    void stationDialogShowsTheWholeName_data()
    {
        QTest::addColumn<QString>("lang");
        QTest::newRow("en") << QStringLiteral("en");
        QTest::newRow("zh_CN") << QStringLiteral("zh_CN");
    }

    void stationDialogShowsTheWholeName()
    {
        QFETCH(QString, lang);
        ui::Language::set(lang);
        QSettings().setValue(QStringLiteral("report/station"),
                             QStringLiteral("广东省佛山市顺德区机动车安全技术检验有限公司（第二检测站）"));
        QSettings().setValue(QStringLiteral("report/reviewer"), QStringLiteral("王建国"));
        QWidget parent;
        ui::ReportActions report(&parent);
        QStringList failures;
        int width = 0;
        bool seen = false;
        QTimer::singleShot(200, &parent, [&] {
            auto *dlg = qobject_cast<QDialog *>(QApplication::activeModalWidget());
            if (!dlg)
                return;
            seen = true;
            settle(*dlg);
            width = dlg->width();
            test::LayoutAudit audit;
            audit.audit(dlg);
            failures = audit.failures();
            if (qEnvironmentVariableIsSet("BRAKELAB_SHOTS"))
                dlg->grab().save(QStringLiteral("%1/station_%2.png").arg(qEnvironmentVariable("BRAKELAB_SHOTS"), lang));
            dlg->reject();
        });
        report.stationAction()->trigger();
        QVERIFY(seen);
        QVERIFY2(failures.isEmpty(), qPrintable(failures.join(u'\n')));
        QVERIFY(width <= QGuiApplication::primaryScreen()->availableGeometry().width());
        QSettings().remove(QStringLiteral("report"));
    }

    // ---- The audit sees what it should --------------------------------------------------------
    void auditFindsCutTexts()
    {
        ui::Language::set(QStringLiteral("en"));
        QWidget w;
        w.resize(300, 200);
        auto *label = new QLabel(QStringLiteral("A label much too long for the forty pixels it gets"), &w);
        label->setGeometry(0, 0, 40, 20);
        auto *button = new QPushButton(QStringLiteral("A long button text"), &w);
        button->setGeometry(0, 30, 50, 30);
        auto *ok = new QLabel(QStringLiteral("Fits"), &w);
        ok->setGeometry(0, 70, 200, 30);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        test::LayoutAudit audit;
        audit.audit(&w);
        QCOMPARE(audit.failures().size(), 2);
        QVERIFY(audit.failures()[0].contains(QStringLiteral("A label much too long")));
        QVERIFY(audit.failures()[1].contains(QStringLiteral("A long button text")));
    }

    // ---- Qt's own texts in Chinese ------------------------------------------------------------
    void qtOwnTextsInChinese()
    {
        const QString qm = QLibraryInfo::path(QLibraryInfo::TranslationsPath)
            + QStringLiteral("/qtbase_zh_CN.qm");
        QVERIFY2(QFile::exists(qm), qPrintable(qm + QStringLiteral(" missing: install "
                                                                  "qt6-translations-l10n")));
        ui::Language::set(QStringLiteral("zh_CN"));
        QDialogButtonBox box(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
        QCOMPARE(box.button(QDialogButtonBox::Cancel)->text(), QStringLiteral("取消"));
        ui::Language::set(QStringLiteral("en"));
        QDialogButtonBox en(QDialogButtonBox::Cancel);
        QCOMPARE(en.button(QDialogButtonBox::Cancel)->text(), QStringLiteral("Cancel"));
    }
};

int main(int argc, char *argv[])
{
    // One screen of the laptop's size for the offscreen platform (its JSON configuration).
    const QStringList wh = qEnvironmentVariable("BRAKELAB_LAYOUT_SCREEN", QStringLiteral("1366x768"))
                               .split(u'x');
    if (wh.size() == 2)
        g_screenPixels = QSize(wh[0].toInt(), wh[1].toInt());
    QTemporaryDir config;
    const QString path = config.filePath(QStringLiteral("screen.json"));
    QFile f(path);
    if (!config.isValid() || !f.open(QIODevice::WriteOnly))
        return 2;
    f.write(QStringLiteral(R"({"screens": [{"name": "laptop", "x": 0, "y": 0, "width": %1,
        "height": %2, "logicalDpi": 96, "logicalBaseDpi": 96, "dpr": 1}]})")
                .arg(g_screenPixels.width())
                .arg(g_screenPixels.height())
                .toUtf8());
    f.close();
    qputenv("QT_QPA_PLATFORM", QByteArray("offscreen:configfile=") + QFile::encodeName(path));
    QApplication app(argc, argv);
    TstLayout test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_layout.moc"
