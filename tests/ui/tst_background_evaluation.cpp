// SPDX-License-Identifier: GPL-3.0-or-later
// Opening a long log (docs/gui.md, "Opening a large log"): the window shows the first run as
// soon as it is evaluated and the run list fills as a background thread evaluates the others;
// when all are in they are exactly what the core's analyzeLog gives for the whole log (computed
// here independently from the file). Quitting, cancelling, a second file, a save and a form edit
// in the middle of the evaluation.
#include "core/analysis/brake_analysis.h"
#include "core/analysis/result_json.h"
#include "core/formats/csv_run.h"
#include "core/formats/log_reader.h"
#include "core/report/session.h"
#include "core/sim/braking_simulator.h"
#include "core/sim/sim_writers.h"
#include "ui/inspection_form.h"
#include "ui/language.h"
#include "ui/main_window.h"
#include "ui/run_list_model.h"
#include "tests/ui/main_window_support.h"

#include <QCryptographicHash>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QJsonDocument>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <memory>

using namespace brakelab;
using namespace brakelab::core;
using brakelab::test::coreAnalysis;
using brakelab::test::writeFile;
using brakelab::ui::MainWindow;

namespace {

constexpr int kRuns = 120;

QByteArray sha256Of(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return QCryptographicHash::hash(f.readAll(), QCryptographicHash::Sha256).toHex();
}

QByteArray json(const LogAnalysis &a)
{
    return QJsonDocument(analysisToJson(a)).toJson(QJsonDocument::Compact);
}

} // namespace

class TstBackgroundEvaluation : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    QString m_long;  ///< NMEA + #MARK1TIMEA, 100 Hz, kRuns runs: larger than a session embeds
    QString m_short; ///< a run CSV of 3 runs

private slots:
    void initTestCase()
    {
        test::useOwnSettings("tst_background_evaluation");
        sim::SimConfig cfg;
        cfg.rateHz = 100;
        cfg.runs = kRuns;
        cfg.coastS = 2.0;
        cfg.standstillS = 1.2;
        cfg.seed = 11;
        m_long = writeFile(m_dir, QStringLiteral("long.nmea"), sim::writeNmea(sim::simulate(cfg).run));
        QVERIFY(!m_long.isEmpty());
        // Above the 16 MB a session embeds: the window maps it rather than reading it.
        QVERIFY2(QFileInfo(m_long).size() > 16 * 1024 * 1024,
                 qPrintable(QString::number(QFileInfo(m_long).size())));
        sim::SimConfig small;
        small.rateHz = 50;
        small.runs = 3;
        small.seed = 5;
        m_short = writeFile(m_dir, QStringLiteral("short.csv"),
                            formats::writeRunCsv(sim::simulate(small).run, true));
        QVERIFY(!m_short.isEmpty());
    }

    void cleanupTestCase() { QSettings().clear(); }

    /// The first run alone first, then the rows in growing batches; at the end every run and
    /// the log's SHA-256 as the core gives them. The status bar says how far it is, in both
    /// languages.
    void firstRunThenTheRest_data()
    {
        QTest::addColumn<QString>("lang");
        QTest::newRow("en") << QStringLiteral("en");
        QTest::newRow("zh_CN") << QStringLiteral("zh_CN");
    }
    void firstRunThenTheRest()
    {
        QFETCH(QString, lang);
        ui::Language::set(lang);
        MainWindow w;
        w.resize(1366, 768);
        w.show();
        QStringList errors;
        w.setErrorReporter([&](const QString &, const QString &text) { errors << text; });
        QList<int> rowsSeen;
        connect(w.runModel(), &QAbstractItemModel::rowsInserted, this,
                [&] { rowsSeen << w.runModel()->rowCount(); });
        QSignalSpy shown(&w, &MainWindow::firstRunShown);
        QSignalSpy finished(&w, &MainWindow::loadingFinished);
        int rowsAtFirst = -1;
        QString statusAtFirst;
        bool evaluatingAtFirst = false;
        connect(&w, &MainWindow::firstRunShown, this, [&] {
            rowsAtFirst = w.runModel()->rowCount();
            statusAtFirst = w.statusText();
            evaluatingAtFirst = w.isEvaluatingRuns();
        });
        w.openFiles({m_long});
        QVERIFY(shown.wait(60000));
        QCOMPARE(rowsAtFirst, 1);
        QVERIFY(evaluatingAtFirst);
        QCOMPARE(statusAtFirst, lang == QLatin1String("en")
                                    ? QStringLiteral("Evaluating runs: 1 of %1").arg(kRuns)
                                    : QStringLiteral("正在计算制动：第 1 次，共 %1 次").arg(kRuns));
        QCOMPARE(w.currentRun(), (RunRef{0, 0})); // the first run is selected and shown
        QVERIFY(finished.count() > 0 || finished.wait(120000));
        QVERIFY2(errors.isEmpty(), qPrintable(errors.join(u'\n')));
        QVERIFY(!w.isEvaluatingRuns());

        // The batches: 4, 8, 16, 32, then 64 at most, in order.
        QVERIFY2(rowsSeen.size() >= 4, qPrintable(QString::number(rowsSeen.size())));
        QCOMPARE(rowsSeen.front(), 1 + 4);
        QCOMPARE(rowsSeen[1], 1 + 4 + 8);
        for (int i = 1; i < rowsSeen.size(); ++i)
            QVERIFY(rowsSeen[i] > rowsSeen[i - 1]);
        QCOMPARE(rowsSeen.back(), kRuns);
        QCOMPARE(w.runModel()->rowCount(), kRuns);
        QCOMPARE(w.currentRun(), (RunRef{0, 0})); // the rows came in; the selection stayed

        // Every run as the core evaluates the whole log, uncertainty and verdicts included.
        const LogAnalysis truth = coreAnalysis(m_long, w.session().conditions());
        QCOMPARE(int(truth.runs.size()), kRuns);
        const SessionSource &src = w.session().sources().front();
        QCOMPARE(src.analysis.runs.size(), truth.runs.size());
        for (std::size_t i = 0; i < truth.runs.size(); ++i) {
            const BrakeRunResult &a = src.analysis.runs[i], &b = truth.runs[i];
            QCOMPARE(a.index, int(i));
            QCOMPARE(a.vA0Mps, b.vA0Mps);
            QCOMPARE(a.mfddMps2, b.mfddMps2);
            QCOMPARE(a.brakingDistanceM, b.brakingDistanceM);
            QCOMPARE(a.uncertainty.method, UncertaintyMethod::Gum);
            const auto &ua = a.uncertainty.figures[int(UncertainFigure::Mfdd)];
            QVERIFY(std::isfinite(ua.U) && ua.U > 0);
            QCOMPARE(ua.U, b.uncertainty.figures[int(UncertainFigure::Mfdd)].U);
            QCOMPARE(a.overall, b.overall);
        }
        QCOMPARE(json(src.analysis), json(truth)); // every figure, check, note and budget
        QCOMPARE(src.sha256Hex, sha256Of(m_long));
        QCOMPARE(src.sizeBytes, QFileInfo(m_long).size());
        QVERIFY(src.rawData.isEmpty()); // too large to embed
        QCOMPARE(w.statusText(), lang == QLatin1String("en")
                                     ? QStringLiteral("%1 runs in the session").arg(kRuns)
                                     : QStringLiteral("会话中共 %1 次制动").arg(kRuns));
        if (const QString dir = qEnvironmentVariable("BRAKELAB_BACKGROUND_SCREENSHOTS");
            !dir.isEmpty())
            w.grab().save(QDir(dir).filePath(QStringLiteral("evaluated_%1.png").arg(lang)));
        ui::Language::set(QStringLiteral("en"));
    }

    /// The log named on the command line decodes while the window is built (docs/gui.md,
    /// "Opening a large log"): opened, it is not read again, and its runs and hash are what the
    /// core gives. A window told of one log and asked for another drops the first and reads
    /// the second; a session named first is not decoded ahead.
    void decodedAheadOnce()
    {
        {
            MainWindow w(QStringList{m_long});
            w.show();
            QStringList errors;
            w.setErrorReporter([&](const QString &, const QString &text) { errors << text; });
            QVERIFY(test::openAndWait(w, {m_long}));
            QVERIFY2(errors.isEmpty(), qPrintable(errors.join(u'\n')));
            QCOMPARE(w.loadWorker()->decodes(), 1);
            const LogAnalysis truth = coreAnalysis(m_long, w.session().conditions());
            QCOMPARE(int(truth.runs.size()), kRuns);
            QCOMPARE(w.session().sources().size(), std::size_t(1));
            const SessionSource &src = w.session().sources().front();
            QCOMPARE(json(src.analysis), json(truth));
            QCOMPARE(src.sha256Hex, sha256Of(m_long));
            QCOMPARE(src.path, QFileInfo(m_long).absoluteFilePath());
        }
        {
            MainWindow w(QStringList{m_short});
            w.show();
            QVERIFY(test::openAndWait(w, {m_long}));
            QCOMPARE(w.loadWorker()->decodes(), 2); // the short one ahead, then the long one
            QCOMPARE(w.session().sources().size(), std::size_t(1));
            const SessionSource &src = w.session().sources().front();
            QCOMPARE(src.path, QFileInfo(m_long).absoluteFilePath());
            QCOMPARE(json(src.analysis), json(coreAnalysis(m_long, w.session().conditions())));
            // Opened after all, the short one is read again (the ahead was dropped).
            QVERIFY(test::openAndWait(w, {m_short}));
            QCOMPARE(w.loadWorker()->decodes(), 3);
            QCOMPARE(w.session().sources().size(), std::size_t(2));
        }
        {
            MainWindow w(QStringList{QStringLiteral("/nonexistent/test.brakelab")});
            QTest::qWait(50);
            QCOMPARE(w.loadWorker()->decodes(), 0);
        }
    }

    /// Closing the window while the runs are evaluated: the background stops and is joined, at
    /// once; nothing is delivered to the window that went.
    void quitMidEvaluation()
    {
        auto w = std::make_unique<MainWindow>();
        w->show();
        QSignalSpy shown(w.get(), &MainWindow::firstRunShown);
        w->openFiles({m_long});
        QVERIFY(shown.wait(60000));
        QVERIFY(w->isEvaluatingRuns());
        QVERIFY(w->runModel()->rowCount() < kRuns);
        QTest::qWait(5); // the background thread under way
        QElapsedTimer t;
        t.start();
        w.reset();
        QVERIFY2(t.elapsed() < 5000, qPrintable(QString::number(t.elapsed())));
        QTest::qWait(50); // no late signal lands anywhere
    }

    /// Cancel in the middle: the log leaves the session, no row comes after, and the next file
    /// loads normally.
    void cancelMidEvaluation()
    {
        MainWindow w;
        w.show();
        QSignalSpy shown(&w, &MainWindow::firstRunShown);
        QSignalSpy finished(&w, &MainWindow::loadingFinished);
        w.openFiles({m_long});
        QVERIFY(shown.wait(60000));
        QVERIFY(w.isEvaluatingRuns());
        w.cancelLoading();
        QCOMPARE(w.session().sources().size(), std::size_t(0));
        QCOMPARE(w.runModel()->rowCount(), 0);
        QVERIFY(finished.count() > 0 || finished.wait(30000));
        QTest::qWait(100);
        QCOMPARE(w.runModel()->rowCount(), 0);
        QVERIFY(!w.isLoading());
        finished.clear();
        w.openFiles({m_short});
        QVERIFY(finished.wait(30000));
        QCOMPARE(w.runModel()->rowCount(), 3);
    }

    /// A second file opened while the first one's runs are evaluated waits for them; both end
    /// complete, in the order opened.
    void secondFileWhileEvaluating()
    {
        MainWindow w;
        w.show();
        QSignalSpy shown(&w, &MainWindow::firstRunShown);
        QSignalSpy finished(&w, &MainWindow::loadingFinished);
        w.openFiles({m_long});
        QVERIFY(shown.wait(60000));
        QVERIFY(w.isEvaluatingRuns());
        w.openFiles({m_short});
        QVERIFY(w.isLoading());
        QVERIFY(finished.wait(120000));
        QCOMPARE(finished.count(), 1);
        QCOMPARE(w.session().sources().size(), std::size_t(2));
        QCOMPARE(w.runModel()->rowCount(), kRuns + 3);
        const TestConditions cond = w.session().conditions();
        QCOMPARE(json(w.session().sources()[0].analysis), json(coreAnalysis(m_long, cond)));
        QCOMPARE(json(w.session().sources()[1].analysis), json(coreAnalysis(m_short, cond)));
        QCOMPARE(w.runModel()->runAt(kRuns), (RunRef{1, 0}));
    }

    /// Saving in the middle of the evaluation waits for it: the file has every run and the
    /// log's SHA-256.
    void saveMidEvaluation()
    {
        MainWindow w;
        w.show();
        QSignalSpy shown(&w, &MainWindow::firstRunShown);
        QSignalSpy finished(&w, &MainWindow::loadingFinished);
        w.openFiles({m_long});
        QVERIFY(shown.wait(60000));
        QVERIFY(w.isEvaluatingRuns());
        const QString path = m_dir.filePath(QStringLiteral("mid.brakelab"));
        QVERIFY(w.saveSession(path));
        QCOMPARE(w.runModel()->rowCount(), kRuns);
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const Result<SessionFileContent> saved = parseSessionJson(f.readAll());
        QVERIFY(saved);
        QCOMPARE(saved->sources.size(), std::size_t(1));
        QCOMPARE(saved->sources[0].sha256Hex, sha256Of(m_long));
        const LogAnalysis truth = coreAnalysis(m_long, w.session().conditions());
        QVERIFY(sameResults(saved->sources[0].savedResults, truth));
        QVERIFY(finished.count() > 0 || finished.wait(60000));
        QCOMPARE(w.runModel()->rowCount(), kRuns); // nothing twice
        QCOMPARE(json(w.session().sources()[0].analysis), json(truth));
    }

    /// A form edit in the middle: the runs still to come are those of the new form (a
    /// re-evaluation of every run), none of the old one is left.
    void formEditMidEvaluation()
    {
        MainWindow w;
        w.show();
        QSignalSpy shown(&w, &MainWindow::firstRunShown);
        QSignalSpy finished(&w, &MainWindow::loadingFinished);
        w.openFiles({m_long});
        QVERIFY(shown.wait(60000));
        QVERIFY(w.isEvaluatingRuns());
        w.formWidget()->laneWidthEdit()->setValue(2.80);
        QVERIFY(finished.count() > 0 || finished.wait(120000));
        QTRY_VERIFY_WITH_TIMEOUT(!w.isReevaluating(), 60000);
        QCOMPARE(w.runModel()->rowCount(), kRuns);
        const TestConditions cond = w.session().conditions();
        QCOMPARE(cond.laneWidthM, 2.80);
        const LogAnalysis truth = coreAnalysis(m_long, cond);
        QCOMPARE(w.session().sources()[0].analysis.runs.front().laneWidthM, 2.80);
        QCOMPARE(json(w.session().sources()[0].analysis), json(truth));
    }
};

QTEST_MAIN(TstBackgroundEvaluation)
#include "tst_background_evaluation.moc"
