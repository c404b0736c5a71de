// SPDX-License-Identifier: GPL-3.0-or-later
// The operator's screen, headless (QT_QPA_PLATFORM=offscreen): simulated runs are written into a
// temporary folder with the core's simulator and opened like a user would; the charts, results,
// form, session file, language switch and error path are checked against the core's own numbers.
#include "core/analysis/brake_analysis.h"
#include "core/analysis/limits.h"
#include "core/analysis/result_json.h"
#include "core/formats/csv_run.h"
#include "core/formats/log_reader.h"
#include "core/report/session.h"
#include "core/sim/braking_simulator.h"
#include "core/sim/sim_writers.h"
#include "ui/fonts.h"
#include "ui/inspection_form.h"
#include "ui/labels.h"
#include "ui/language.h"
#include "ui/load_worker.h"
#include "ui/main_window.h"
#include "ui/preparation_form.h"
#include "ui/app_settings.h"
#include "ui/settings_dialog.h"
#include "core/live/live_types.h"
#include "ui/plots/chart_view.h"
#include "ui/plots/decimator.h"
#include "ui/plots/speed_chart.h"
#include "ui/plots/trajectory_chart.h"
#include "ui/results_view.h"
#include "ui/run_list_model.h"
#include "ui/units.h"
#include "tests/test_support.h"
#include "tests/ui/main_window_support.h"

#include <QDoubleSpinBox>
#include <QComboBox>
#include <QImage>
#include <QJsonDocument>
#include <QLineEdit>
#include <QMimeData>
#include <QProgressBar>
#include <QTreeWidget>
#include <QChartView>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QMenuBar>
#include <QLabel>
#include <QStatusBar>
#include <QFontMetricsF>
#include <QMessageBox>
#include <QPainter>
#include <QScatterSeries>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTableView>
#include <QTemporaryDir>
#include <QValueAxis>
#include <QtTest>

#include <cmath>

using namespace brakelab;
using namespace brakelab::core;
using brakelab::test::openAndWait;
using brakelab::test::writeFile;
using brakelab::ui::MainWindow;

namespace {

sim::SimConfig simConfig(int runs = 2)
{
    sim::SimConfig cfg;
    cfg.rateHz = 50;
    cfg.runs = runs;
    cfg.seed = 7;
    return cfg;
}

QXYSeries *seriesWithLabel(QChart *chart, const QString &label)
{
    for (QAbstractSeries *s : chart->series())
        if (auto *xy = qobject_cast<QXYSeries *>(s))
            if (xy->pointLabelsFormat().trimmed() == label && xy->isVisible())
                return xy;
    return nullptr;
}

/// The core's analysis of a file with the conditions of a session form.
LogAnalysis coreAnalysis(const QString &path, const Session &session)
{
    return test::coreAnalysis(path, session.conditions());
}

QAction *actionWithShortcut(QWidget &w, QKeySequence::StandardKey key)
{
    for (QAction *a : w.findChildren<QAction *>())
        if (a->shortcut() == QKeySequence(key))
            return a;
    return nullptr;
}

/// The texts of the status bar's labels.
QStringList statusTexts(QMainWindow &w)
{
    QStringList out;
    for (QLabel *l : w.statusBar()->findChildren<QLabel *>())
        out << l->text();
    return out;
}

} // namespace

class TstMainWindow : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    QString m_csv;
    sim::SimulatedSession m_sim;

private slots:
    /// The real race car log has no pedal event: opening it says so, names its channels and
    /// offers them in the form; with the trigger chosen there (Brake_Pressure_Front > 2) and the
    /// log opened again, its 23 runs are listed, invalid, their pedal check a deviation.
    void raceCarByTriggerInTheForm_data()
    {
        QTest::addColumn<QString>("lang");
        QTest::newRow("en") << QStringLiteral("en");
        QTest::newRow("zh_CN") << QStringLiteral("zh_CN");
    }
    void raceCarByTriggerInTheForm()
    {
        BRAKELAB_REQUIRE_SHARED(vbo, "real/vbox-hd2-racecar-25hz.vbo");
        QFETCH(QString, lang);
        ui::Language::set(lang);
        MainWindow w;
        w.resize(1366, 768);
        w.show();
        QStringList errors;
        w.setErrorReporter([&](const QString &, const QString &text) { errors << text; });
        QVERIFY(openAndWait(w, {vbo}));
        QCOMPARE(w.session().sources().size(), std::size_t(0));
        QCOMPARE(errors.size(), 1);
        QVERIFY2(errors[0].contains(QLatin1String("Brake_Pressure_Front")), qPrintable(errors[0]));
        QVERIFY2(errors[0].contains(lang == QLatin1String("en") ? QStringLiteral("Start of the run")
                                                                : QStringLiteral("制动起始触发")),
                 qPrintable(errors[0]));
        ui::InspectionFormWidget *f = w.formWidget();
        QVERIFY(f->triggerChannelEdit()->findText(QStringLiteral("Brake_Pressure_Front")) >= 0);
        f->triggerSourceEdit()->setCurrentIndex(1);
        QVERIFY(f->triggerChannelEdit()->isVisibleTo(f));
        f->triggerChannelEdit()->setCurrentIndex(
            f->triggerChannelEdit()->findText(QStringLiteral("Brake_Pressure_Front")));
        f->triggerThresholdEdit()->setValue(2.0);
        QCOMPARE(f->form().trigger.channel, QStringLiteral("Brake_Pressure_Front"));
        QCOMPARE(triggerText(f->form().trigger), QStringLiteral("Brake_Pressure_Front>2"));
        QVERIFY(openAndWait(w, {vbo}));
        QTRY_VERIFY(!w.isReevaluating());
        QCOMPARE(w.session().form.trigger.source, TriggerSource::Channel);
        QVERIFY2(errors.size() == 1, qPrintable(errors.join(QStringLiteral("\n"))));
        QCOMPARE(w.runModel()->rowCount(), 23);
        QCOMPARE(w.runModel()->index(22, 0).data(ui::RunListModel::StatusKeyRole).toString(),
                 QStringLiteral("invalid"));
        const BrakeRunResult *r = w.session().run({0, 22});
        QVERIFY(r);
        QCOMPARE(r->checks.front().status, CheckStatus::Deviation);
        QCOMPARE(ui::Labels::status(r->checks.front().status),
                 lang == QLatin1String("en") ? QStringLiteral("Deviation") : QStringLiteral("偏离"));
        // Why the run is invalid, as the results view says it: the trigger, not a pedal outside
        // the data.
        const QString why = ui::Labels::checkFailure(r->checks.front(), ui::Units(), true);
        QVERIFY2(why.contains(lang == QLatin1String("en") ? QStringLiteral("trigger")
                                                          : QStringLiteral("触发")),
                 qPrintable(why));
        w.selectRun(22);
        if (const QString dir = qEnvironmentVariable("BRAKELAB_TRIGGER_SCREENSHOTS"); !dir.isEmpty()) {
            QTest::qWait(400);
            w.grab().save(QDir(dir).filePath(QStringLiteral("trigger_window_%1.png").arg(lang)));
            f->grab().save(QDir(dir).filePath(QStringLiteral("trigger_form_%1.png").arg(lang)));
        }
        ui::Language::set(QStringLiteral("en"));
    }

    void initTestCase()
    {
        test::useOwnSettings("tst_main_window");
        ui::Fonts::install(); // as the application does at start
        ui::Language::set(QStringLiteral("en"));
        QVERIFY(m_dir.isValid());
        m_sim = sim::simulate(simConfig());
        m_csv = writeFile(m_dir, QStringLiteral("two_runs.csv"), formats::writeRunCsv(m_sim.run, true));
        QVERIFY(!m_csv.isEmpty());
    }

    void cleanupTestCase() { QSettings().clear(); }

    void init()
    {
        QSettings().clear();
        ui::Language::set(QStringLiteral("en"));
    }

    // ---- Charts hold the expected series and markers at the right values --------------------
    void chartsShowRunAndMarkers()
    {
        MainWindow w;
        w.resize(1400, 900);
        w.show();
        QVERIFY(openAndWait(w, {m_csv}));
        QCOMPARE(w.runModel()->rowCount(), 2);
        w.selectRun(1);
        const LogAnalysis ref = coreAnalysis(m_csv, w.session());
        QCOMPARE(ref.runs.size(), std::size_t(2));
        const BrakeRunResult &r = ref.runs[1];
        const RecordedRun &log = w.session().sources().front().log;

        ui::SpeedChart *sc = w.speedChart();
        const ui::SpeedChart::Markers &m = sc->markers();
        QCOMPARE(m.pedalX, 0.0);
        QCOMPARE(m.vA0Mps, r.vA0Mps);
        QCOMPARE(m.bX, log.epochs[std::size_t(r.epochB)].timeS - r.pedalTimeS);
        QCOMPARE(m.eX, log.epochs[std::size_t(r.epochE)].timeS - r.pedalTimeS);
        QCOMPARE(m.e0X, log.epochs[std::size_t(r.epochE0)].timeS - r.pedalTimeS);
        QCOMPARE(m.trX, r.coordinationTimeS);
        QCOMPARE(m.thresholdMps2, r.coordinationThresholdMps2);
        QVERIFY(std::abs(m.vA0Mps - m_sim.truths[1].vA0Mps) < 0.05); // and the truth agrees

        // The marker series are in the chart at those values (display unit km/h).
        QXYSeries *va0 = seriesWithLabel(sc->chart(), QStringLiteral("v_a0"));
        QVERIFY(va0);
        QCOMPARE(va0->count(), 1);
        QVERIFY(qFuzzyCompare(va0->at(0).y(), r.vA0Mps * 3.6));
        QXYSeries *b = seriesWithLabel(sc->chart(), QStringLiteral("b (0.8 v_a0)"));
        QVERIFY(b);
        QVERIFY(qFuzzyCompare(b->at(0).y(), r.vBMps * 3.6));
        QXYSeries *trLine = seriesWithLabel(sc->chart(), QStringLiteral("t_r"));
        QVERIFY(trLine);
        QCOMPARE(trLine->at(0).x(), r.coordinationTimeS);
        QXYSeries *e0 = seriesWithLabel(sc->chart(), QStringLiteral("e0"));
        QVERIFY(e0);
        // 75 % MFDD line: horizontal at the core's threshold.
        bool thresholdFound = false;
        for (QAbstractSeries *s : sc->chart()->series())
            if (s->name() == QStringLiteral("75 % MFDD")) {
                auto *l = qobject_cast<QLineSeries *>(s);
                QVERIFY(l && l->count() == 2);
                QCOMPARE(l->at(0).y(), r.coordinationThresholdMps2);
                QCOMPARE(l->at(1).y(), r.coordinationThresholdMps2);
                thresholdFound = true;
            }
        QVERIFY(thresholdFound);

        // Speed and deceleration series: the run's samples (few: full detail), display units.
        QLineSeries *speed = sc->speedSeries();
        QVERIFY(speed->count() > 100);
        QCOMPARE(std::size_t(speed->count()), r.series.timeS.size());
        for (int i = 0; i < speed->count(); i += 37) {
            QCOMPARE(speed->at(i).x(), r.series.timeS[std::size_t(i)] - r.pedalTimeS);
            QVERIFY(qFuzzyCompare(speed->at(i).y(), r.series.speedMps[std::size_t(i)] * 3.6));
        }
        QCOMPARE(std::size_t(sc->decelSeries()->count()), r.series.decelMps2.size());

        // Trajectory: path, baseline, lane of the preset's width, no outline without L and W.
        const ui::TrajectoryChart::Geometry &g = w.trajectoryChart()->geometry();
        QVERIFY(g.path.size() > 50);
        QVERIFY(g.vehicle.isEmpty());
        QCOMPARE(g.lateralDeviationM, r.lateralDeviationM);
        const double laneHalf = r.laneWidthM / 2;
        const QPointF n(-r.baselineDirNorth, r.baselineDirEast);
        const QPointF d = g.laneLeft.p1() - QPointF(r.baselineEastM, r.baselineNorthM);
        QVERIFY(std::abs(d.x() * n.x() + d.y() * n.y() - laneHalf) < 1e-9);
        // Equal axis scale: metres per pixel the same on both axes.
        QChart *tc = w.trajectoryChart()->chart();
        auto *ax = qobject_cast<QValueAxis *>(tc->axes(Qt::Horizontal).first());
        auto *ay = qobject_cast<QValueAxis *>(tc->axes(Qt::Vertical).first());
        const double mx = (ax->max() - ax->min()) / tc->plotArea().width();
        const double my = (ay->max() - ay->min()) / tc->plotArea().height();
        QVERIFY2(std::abs(mx / my - 1) < 1e-6, qPrintable(QStringLiteral("%1 vs %2").arg(mx).arg(my)));

        // Hover read-out.
        const QPointF plotCentre = sc->chart()->plotArea().center();
        const QPoint viewPos = w.speedView()->mapFromScene(sc->chart()->mapToScene(plotCentre));
        w.speedView()->showReadoutAt(viewPos);
        QVERIFY2(w.speedView()->readoutText().contains(QStringLiteral("v = ")),
                 qPrintable(w.speedView()->readoutText()));

        // Zoom in: the visible range shrinks and the series stays at full detail of that range.
        const double span0 = sc->visibleXMax() - sc->visibleXMin();
        sc->zoomBy(4.0, QPointF(0.5, 0), Qt::NoModifier);
        QVERIFY(std::abs((sc->visibleXMax() - sc->visibleXMin()) - span0 / 4) < 1e-9);
        sc->panBy(QPointF(50, 0));
        QVERIFY(sc->visibleXMin() < 0.5 - span0 / 8);
        sc->resetView();
        QCOMPARE(sc->visibleXMax() - sc->visibleXMin(), span0);
    }

    // ---- Results show the core's numbers ---------------------------------------------------
    void resultsShowCoreNumbers()
    {
        MainWindow w;
        w.show();
        QVERIFY(openAndWait(w, {m_csv}));
        w.selectRun(0);
        const LogAnalysis ref = coreAnalysis(m_csv, w.session());
        const BrakeRunResult &r = ref.runs[0];
        const ui::Units u;
        ui::ResultsView *rv = w.resultsView();
        // Each figure as the core computed it, then " ± U" (tst_uncertainty_view checks U).
        auto startsWithValue = [&](const char *key, const QString &value) {
            const QString shown = rv->valueText(QLatin1String(key));
            const QString number = value.section(u' ', 0, 0);
            return shown.startsWith(number + QStringLiteral(" ± ")) && shown.endsWith(value.section(u' ', 1));
        };
        QVERIFY(startsWithValue("v_a0", u.formatSpeed(r.vA0Mps)));
        QVERIFY(startsWithValue("braking_distance", u.formatDistance(r.brakingDistanceM)));
        QVERIFY(startsWithValue("mfdd", u.formatDecel(r.mfddMps2)));
        QVERIFY(startsWithValue("coordination_time", u.formatTime(r.coordinationTimeS)));
        QVERIFY(startsWithValue("corrected_distance", u.formatDistance(r.correctedDistanceM)));
        QVERIFY(rv->valueText(QStringLiteral("yaw")).startsWith(u.formatNumber(r.yawDeg, 2) + QStringLiteral(" ± ")));
        QVERIFY(startsWithValue("lateral_deviation", u.formatDistance(r.lateralDeviationM, 3)));
        QCOMPARE(rv->limitText(QStringLiteral("mfdd")), QStringLiteral("≥ 6.20 m/s²"));
        QCOMPARE(rv->verdictText(QStringLiteral("mfdd")), QStringLiteral("Pass"));
        QCOMPARE(rv->verdictText(QStringLiteral("verdict:braking")), QStringLiteral("Pass"));
        // The checks of the instruments and the preparation are not recorded here (no
        // register, no answers): shown so, not as a failure.
        for (const CheckResult &c : r.checks)
            QCOMPARE(rv->verdictText(QStringLiteral("check:") + c.id),
                     c.status == CheckStatus::Pass          ? QStringLiteral("Pass")
                         : c.status == CheckStatus::NotRecorded ? QStringLiteral("Not recorded")
                                                                : QStringLiteral("Fail"));
        QCOMPARE(rv->verdictText(QStringLiteral("check:instrument_calibration")),
                 QStringLiteral("Not recorded"));
        QCOMPARE(rv->valueText(QStringLiteral("check:data_rate")), QStringLiteral("50.0 Hz"));
        QCOMPARE(rv->valueText(QStringLiteral("filter")),
                 QStringLiteral("ISO 15037-2 zero-phase low-pass"));
        // Run list: the same figures.
        QCOMPARE(w.runModel()->index(0, ui::RunListModel::ColDistance).data().toString(),
                 u.formatNumber(r.brakingDistanceM, 2));
    }

    // ---- A form edit re-evaluates (off the GUI thread) and changes the verdict ----------------
    void formEditChangesVerdict()
    {
        MainWindow w;
        w.show();
        QVERIFY(openAndWait(w, {m_csv}));
        w.selectRun(0);
        ui::InspectionFormWidget *f = w.formWidget();
        auto status = [&] {
            return w.runModel()->index(0, 0).data(ui::RunListModel::StatusKeyRole).toString();
        };
        // Without L and W the lane verdict is not evaluable: not judged. The banner names the
        // figure and what it lacks, not the requirement ("Within the lane").
        QCOMPARE(status(), QStringLiteral("not_judged"));
        QVERIFY2(w.resultsView()->bannerText().contains(QStringLiteral(
                     "lane departure Δd not evaluable: enter the vehicle's length and width")),
            qPrintable(w.resultsView()->bannerText()));
        QVERIFY(!w.resultsView()->bannerText().contains(QStringLiteral("Within the lane")));
        QVERIFY(!w.isReevaluating());
        f->vehicleLengthEdit()->setValue(4600);
        f->vehicleWidthEdit()->setValue(1800);
        QCOMPARE(w.session().form.vehicleWidthM, 1.8);
        QVERIFY(w.isReevaluating());
        QTRY_COMPARE(status(), QStringLiteral("pass"));
        QTRY_VERIFY(!w.isReevaluating());
        QCOMPARE(w.resultsView()->verdictText(QStringLiteral("verdict:lane")), QStringLiteral("Pass"));
        // The trajectory's title gives Δd at the precision of the list and the results view.
        QVERIFY2(w.trajectoryChart()->chart()->title().endsWith(ui::Units().formatDistance(
                     w.session().run({0, 0})->laneDepartureM, ui::Labels::laneDecimals())),
            qPrintable(w.trajectoryChart()->chart()->title()));
        // Wind out of range (GB/T 44415-2024 5.1): the run is invalid, so it is not judged — no
        // verdict row beside "Invalid" reads pass.
        f->windEdit()->setValue(6.5);
        QTRY_COMPARE(status(), QStringLiteral("invalid"));
        QTRY_VERIFY(!w.isReevaluating());
        for (const char *key : {"verdict:braking", "verdict:lane", "verdict:coordination_time",
                 "mfdd", "coordination_time", "corrected_distance", "lane_departure", "overall"})
            QCOMPARE(w.resultsView()->verdictText(QLatin1String(key)), QStringLiteral("Not judged"));
        QCOMPARE(w.resultsView()->valueText(QStringLiteral("overall")), QStringLiteral("Invalid"));
        QCOMPARE(w.resultsView()->verdictText(QStringLiteral("check:data_rate")),
            QStringLiteral("Pass")); // the checks keep theirs
        f->windEdit()->setValue(1.0);
        QTRY_COMPARE(status(), QStringLiteral("pass"));
        QTRY_VERIFY(!w.isReevaluating());
        QCOMPARE(w.resultsView()->verdictText(QStringLiteral("verdict:lane")), QStringLiteral("Pass"));
        QCOMPARE(w.trajectoryChart()->geometry().vehicle.size(), 4);
        QVERIFY(w.trajectoryChart()->geometry().outsideLane.empty());
        // A lane as narrow as the car: it leaves the lane, the run fails, red edges appear.
        f->laneWidthEdit()->setValue(1.80);
        QTRY_COMPARE(status(), QStringLiteral("fail"));
        QCOMPARE(w.resultsView()->verdictText(QStringLiteral("verdict:lane")), QStringLiteral("Fail"));
        QVERIFY(w.resultsView()->bannerText().contains(QStringLiteral("FAIL")));
        QVERIFY(!w.trajectoryChart()->geometry().outsideLane.empty());
        const BrakeRunResult *r = w.session().run({0, 0});
        QVERIFY(r && r->laneDepartureM > 0);
        // The brake system sets the t_r limit: air brakes allow 0.60 s.
        f->laneWidthEdit()->setValue(f->laneWidthEdit()->minimum()); // back to the preset
        f->brakeSystemEdit()->setCurrentIndex(f->brakeSystemEdit()->findData(QStringLiteral("air")));
        QTRY_COMPARE(w.resultsView()->limitText(QStringLiteral("coordination_time")),
                     QStringLiteral("≤ 0.600 s"));
        // No preset: no verdict.
        f->presetEdit()->setCurrentIndex(0);
        QTRY_COMPARE(status(), QStringLiteral("not_judged"));
        QVERIFY(w.session().run({0, 0})->verdicts.empty());
        QTRY_VERIFY(!w.isReevaluating());
    }

    // ---- Edits in quick succession: the latest wins, older results never show -----------------
    void latestFormEditWins()
    {
        MainWindow w;
        w.show();
        QVERIFY(openAndWait(w, {m_csv}));
        w.selectRun(0);
        ui::InspectionFormWidget *f = w.formWidget();
        QSignalSpy finished(&w, &MainWindow::evaluationFinished);
        f->vehicleLengthEdit()->setValue(4600);
        f->vehicleWidthEdit()->setValue(1800);
        f->laneWidthEdit()->setValue(1.80); // fails
        f->laneWidthEdit()->setValue(3.00); // passes: the last edit
        QVERIFY(w.isReevaluating());
        QVERIFY(finished.wait(10000));
        QCOMPARE(finished.count(), 1); // one notice for the whole burst
        QVERIFY(!w.isReevaluating());
        QCOMPARE(w.session().run({0, 0})->laneWidthM, 3.0);
        QCOMPARE(w.runModel()->index(0, 0).data(ui::RunListModel::StatusKeyRole).toString(),
                 QStringLiteral("pass"));
        // The same figures as the core with the final form.
        const LogAnalysis a = coreAnalysis(m_csv, w.session());
        QVERIFY(sameResults(analysisToJson(a), w.session().sources().front().analysis));
        // Saving in the middle of an evaluation writes the results of the form being saved.
        f->laneWidthEdit()->setValue(1.80);
        QVERIFY(w.isReevaluating());
        const QString path = m_dir.filePath(QStringLiteral("mid_evaluation.brakelab"));
        QVERIFY(w.saveSession(path));
        QVERIFY(!w.isReevaluating());
        QCOMPARE(w.session().run({0, 0})->laneWidthM, 1.8);
        QCOMPARE(w.runModel()->index(0, 0).data(ui::RunListModel::StatusKeyRole).toString(),
                 QStringLiteral("fail"));
        QTRY_COMPARE(finished.count(), 2);
        QCOMPARE(w.session().run({0, 0})->laneWidthM, 1.8); // the dropped job changed nothing
    }

    void environmentFlags()
    {
        MainWindow w;
        ui::InspectionFormWidget *f = w.formWidget();
        QVERIFY(f->flaggedIds().isEmpty());
        f->temperatureEdit()->setValue(45);
        f->windEdit()->setValue(3.5);
        f->humidityEdit()->setValue(96);
        QCOMPARE(f->flaggedIds(), (QStringList{QStringLiteral("ambient_temperature"),
                                               QStringLiteral("wind_speed"),
                                               QStringLiteral("humidity")}));
        QVERIFY(!f->temperatureEdit()->styleSheet().isEmpty());
        f->temperatureEdit()->setValue(-2);
        QVERIFY(f->flaggedIds().contains(QStringLiteral("ambient_temperature")));
        f->temperatureEdit()->setValue(20);
        f->windEdit()->setValue(3.0);
        f->humidityEdit()->setValue(95);
        QVERIFY(f->flaggedIds().isEmpty());
    }

    // ---- Session save -> load round-trips -----------------------------------------------------
    void sessionRoundTrip_data()
    {
        QTest::addColumn<int>("embedLimitMb");
        QTest::newRow("embedded") << 16;
        QTest::newRow("referenced") << 0;
    }

    void sessionRoundTrip()
    {
        QFETCH(int, embedLimitMb);
        QSettings().setValue(QStringLiteral("session/embed_limit_mb"), embedLimitMb);
        const QString second = writeFile(m_dir, QStringLiteral("one_run.csv"),
                                         formats::writeRunCsv(sim::simulate(simConfig(1)).run));
        const QString sessionPath = m_dir.filePath(QStringLiteral("roundtrip.brakelab"));
        QStringList before;
        InspectionForm form;
        {
            MainWindow w;
            w.show();
            QVERIFY(openAndWait(w, {m_csv, second})); // two files: three runs
            QCOMPARE(w.runModel()->rowCount(), 3);
            ui::InspectionFormWidget *f = w.formWidget();
            f->plateEdit()->setText(QStringLiteral("粤A12345"));
            f->plateEdit()->textEdited(f->plateEdit()->text());
            f->vehicleLengthEdit()->setValue(4700);
            f->vehicleWidthEdit()->setValue(1850);
            f->temperatureEdit()->setValue(21.5);
            f->nominalSpeedEdit()->setValue(50);
            QTRY_VERIFY(!w.isReevaluating());
            form = w.session().form;
            QCOMPARE(form.plate, QStringLiteral("粤A12345"));
            for (int row = 0; row < 3; ++row) {
                w.selectRun(row);
                before << w.resultsView()->valueText(QStringLiteral("braking_distance"))
                       << w.resultsView()->valueText(QStringLiteral("lane_departure"))
                       << w.resultsView()->verdictText(QStringLiteral("overall"));
            }
            QVERIFY(w.saveSession(sessionPath));
        }
        const QByteArray json = [&] {
            QFile f(sessionPath);
            return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
        }();
        QCOMPARE(json.contains("\"data\""), embedLimitMb > 0);
        MainWindow w;
        w.show();
        QSignalSpy spy(&w, &MainWindow::loadingFinished);
        QVERIFY(w.openSession(sessionPath));
        QVERIFY(spy.count() > 0 || spy.wait(30000));
        QCOMPARE(w.runModel()->rowCount(), 3);
        QVERIFY2(w.reopenFindings().isEmpty(), qPrintable(w.reopenFindings().join(u'\n')));
        const InspectionForm &got = w.session().form;
        QCOMPARE(got.testTime, form.testTime);
        QCOMPARE(got.plate, form.plate);
        QCOMPARE(got.vehicleLengthM, form.vehicleLengthM);
        QCOMPARE(got.nominalSpeedMps, form.nominalSpeedMps);
        QCOMPARE(got.ambientTempC, form.ambientTempC);
        QCOMPARE(got.presetId, form.presetId);
        QCOMPARE(got, form);
        QCOMPARE(w.formWidget()->form(), form);
        QStringList after;
        for (int row = 0; row < 3; ++row) {
            w.selectRun(row);
            after << w.resultsView()->valueText(QStringLiteral("braking_distance"))
                  << w.resultsView()->valueText(QStringLiteral("lane_departure"))
                  << w.resultsView()->verdictText(QStringLiteral("overall"));
        }
        QCOMPARE(after, before);

        if (embedLimitMb == 0) {
            // A referenced file that changed is refused by its hash, and said so.
            QFile f(second);
            QVERIFY(f.open(QIODevice::Append));
            f.write("# changed\n");
            f.close();
            QStringList errors;
            w.setErrorReporter([&](const QString &, const QString &text) { errors << text; });
            QSignalSpy spy2(&w, &MainWindow::loadingFinished);
            QVERIFY(w.openSession(sessionPath));
            QVERIFY(spy2.count() > 0 || spy2.wait(30000));
            QCOMPARE(w.runModel()->rowCount(), 2);
            QCOMPARE(errors.size(), 1);
            QVERIFY(errors.front().contains(QStringLiteral("SHA-256")));
        }
    }

    // ---- Language switch changes labels -------------------------------------------------------
    void languageSwitch()
    {
        MainWindow w;
        w.show();
        QVERIFY(openAndWait(w, {m_csv}));
        w.selectRun(0);
        QCOMPARE(w.menuBar()->actions().first()->text(), QStringLiteral("&File"));
        QCOMPARE(w.speedChart()->speedSeries()->name(), QStringLiteral("Speed"));
        w.setLanguage(QStringLiteral("zh_CN"));
        QCoreApplication::processEvents();
        QVERIFY2(w.menuBar()->actions().first()->text().contains(QStringLiteral("文件")),
                 qPrintable(w.menuBar()->actions().first()->text()));
        QCOMPARE(w.speedChart()->speedSeries()->name(), QStringLiteral("速度"));
        QCOMPARE(w.resultsView()->verdictText(QStringLiteral("verdict:braking")),
                 QStringLiteral("合格"));
        QVERIFY(w.resultsView()->tree()->topLevelItem(0)->text(0).contains(QStringLiteral("检验结果")));
        QCOMPARE(w.runModel()->headerData(ui::RunListModel::ColStatus, Qt::Horizontal,
                                          Qt::DisplayRole).toString(),
                 QStringLiteral("结果"));
        QCOMPARE(QSettings().value(QStringLiteral("ui/language")).toString(),
                 QStringLiteral("zh_CN"));
        w.setLanguage(QStringLiteral("en"));
        QCoreApplication::processEvents();
        QCOMPARE(w.speedChart()->speedSeries()->name(), QStringLiteral("Speed"));
        QCOMPARE(w.resultsView()->verdictText(QStringLiteral("verdict:braking")),
                 QStringLiteral("Pass"));
    }

    // ---- A corrupt file shows an error dialog and keeps the session ------------------------
    void bannerNumbersRunsAsTheList()
    {
        // Two logs of two runs each: the third row is run 1 of the second log, and the banner
        // calls it what the list calls it.
        const QString copy = m_dir.filePath(QStringLiteral("second.csv"));
        QFile::remove(copy);
        QVERIFY(QFile::copy(m_csv, copy));
        MainWindow w;
        w.show();
        QVERIFY(openAndWait(w, {m_csv, copy}));
        QCOMPARE(w.runModel()->rowCount(), 4);
        w.selectRun(2);
        QCOMPARE(w.runModel()->data(w.runModel()->index(2, 0), Qt::DisplayRole).toInt(), 3);
        QVERIFY2(w.resultsView()->bannerText().startsWith(QStringLiteral("Run 3:")),
                 qPrintable(w.resultsView()->bannerText()));
        w.selectRun(1);
        QVERIFY(w.resultsView()->bannerText().startsWith(QStringLiteral("Run 2:")));
    }

    void corruptFileShowsErrorAndKeepsSession()
    {
        MainWindow w;
        w.show();
        QVERIFY(openAndWait(w, {m_csv}));
        QCOMPARE(w.runModel()->rowCount(), 2);
        const QString bad = writeFile(m_dir, QStringLiteral("corrupt.csv"),
                                      QByteArrayLiteral("# brakelab-run 1\n# pedal,abc\n"
                                                        "time_s,east_m\n\x01\x02\x03garbage\n"));
        const QString binary = writeFile(m_dir, QStringLiteral("noise.bin"),
                                         QByteArray(5000, '\xA5'));
        QString boxText;
        bool boxSeen = false;
        QVERIFY(openAndWait(w, {bad, binary}));
        // The default reporter opened a window-modal QMessageBox (no nested event loop).
        for (int i = 0; i < 50 && !boxSeen; ++i) {
            for (QWidget *tw : QApplication::topLevelWidgets())
                if (auto *box = qobject_cast<QMessageBox *>(tw); box && box->isVisible()) {
                    boxSeen = true;
                    boxText = box->text();
                    box->close();
                }
            if (!boxSeen)
                QTest::qWait(20);
        }
        QVERIFY(boxSeen);
        QVERIFY2(boxText.contains(QStringLiteral("corrupt.csv")), qPrintable(boxText));
        QVERIFY2(boxText.contains(QStringLiteral("noise.bin")), qPrintable(boxText));
        QCOMPARE(w.runModel()->rowCount(), 2);
        QCOMPARE(w.session().sources().size(), std::size_t(1));
        // A corrupt session file: reported, session kept.
        const QString badSession = writeFile(m_dir, QStringLiteral("bad.brakelab"),
                                             QByteArrayLiteral("{\"format\": \"nope\""));
        QStringList errors;
        w.setErrorReporter([&](const QString &, const QString &text) { errors << text; });
        QVERIFY(!w.openSession(badSession));
        QCOMPARE(errors.size(), 1);
        QCOMPARE(w.runModel()->rowCount(), 2);
        // Where the JSON breaks and what that means, in the interface's language.
        QVERIFY2(
            errors.first().contains(QStringLiteral("Byte offset 17: The file is not valid JSON")),
            qPrintable(errors.first()));
        ui::Language::set(QStringLiteral("zh_CN"));
        errors.clear();
        QVERIFY(!w.openSession(badSession));
        ui::Language::set(QStringLiteral("en"));
        QCOMPARE(errors.size(), 1);
        QVERIFY2(errors.first().contains(QStringLiteral("字节偏移 17：该文件不是有效的 JSON 文件")),
            qPrintable(errors.first()));
        QVERIFY2(!errors.first().contains(QStringLiteral("not JSON")), qPrintable(errors.first()));
        QCOMPARE(w.runModel()->rowCount(), 2);
    }

    // ---- Loading: other formats through the worker, progress and cancel --------------------
    void workerDecodesInChunksLikeTheCore()
    {
        sim::SimConfig cfg = simConfig(1);
        cfg.rateHz = 100;
        cfg.coastS = 90; // ~ 9500 epochs of NMEA: more than one 1 MB chunk
        const sim::SimulatedSession s = sim::simulate(cfg);
        const QString nmea = writeFile(m_dir, QStringLiteral("run.nmea"), sim::writeNmea(s.run));
        QVERIFY(QFileInfo(nmea).size() > 2 * ui::LoadWorker::kChunkBytes);
        ui::LoadWorker worker;
        std::shared_ptr<ui::LoadOutcome> outcome;
        QList<int> stages;
        connect(&worker, &ui::LoadWorker::progress, this,
                [&](int, int, int stage) { stages << stage; });
        connect(&worker, &ui::LoadWorker::finished, this,
                [&](std::shared_ptr<ui::LoadOutcome> o) { outcome = o; });
        ui::LoadRequest req;
        req.path = nmea;
        req.conditions.preset = nullptr;
        worker.load(req);
        QVERIFY(outcome && outcome->status == ui::LoadOutcome::Status::Ok);
        QVERIFY(stages.count(1) >= 2);
        const Result<RecordedRun> direct = formats::readLogFile(nmea);
        QVERIFY(direct.ok());
        QCOMPARE(outcome->source.log.epochs.size(), direct->epochs.size());
        const Result<LogAnalysis> a = analyzeLog(*direct, TestConditions());
        QVERIFY(a.ok());
        QVERIFY(sameResults(analysisToJson(*a), outcome->source.analysis));

        // Cancel from the first decoding progress report.
        outcome.reset();
        connect(&worker, &ui::LoadWorker::progress, this,
                [&](int, int, int stage) {
                    if (stage == 1)
                        worker.cancel();
                });
        worker.load(req);
        QVERIFY(outcome);
        QCOMPARE(outcome->status, ui::LoadOutcome::Status::Cancelled);
    }

    // ---- Cancel in the middle of decoding a large log: the session is as it was --------------
    void cancelMidDecodeKeepsSession()
    {
        MainWindow w;
        w.show();
        QVERIFY(openAndWait(w, {m_csv}));
        w.selectRun(1);
        const QByteArray before = QJsonDocument(w.session().toJson(m_dir.path(), 0)).toJson();
        const core::RunRef shown = w.currentRun();
        const QString banner = w.resultsView()->bannerText();

        // About 20 MB of 100 Hz NMEA: several progress reports while it decodes.
        sim::SimConfig cfg = simConfig(40);
        cfg.rateHz = 100;
        cfg.coastS = 20;
        const QString big = writeFile(m_dir, QStringLiteral("big.nmea"),
                                      sim::writeNmea(sim::simulate(cfg).run));
        QVERIFY(QFileInfo(big).size() > 3 * formats::kProgressChunkBytes);
        // The operator's Cancel, seen by the worker at its next report inside the decoder (the
        // worker's progress signal, delivered in its own thread).
        QList<int> decoding;
        connect(w.loadWorker(), &ui::LoadWorker::progress, w.loadWorker(),
                [&](int, int percent, int stage) {
                    if (stage != 1)
                        return;
                    decoding << percent;
                    if (percent > 30)
                        w.loadWorker()->cancel();
                },
                Qt::DirectConnection);
        QVERIFY(openAndWait(w, {big}));
        QVERIFY2(decoding.size() >= 2 && decoding.last() < 85,
                 qPrintable(QStringLiteral("%1 reports, last %2 %")
                                .arg(decoding.size())
                                .arg(decoding.isEmpty() ? -1 : decoding.last())));
        QVERIFY(!w.isLoading());
        QVERIFY(!w.progressBar()->isVisible());
        QCOMPARE(w.session().sources().size(), std::size_t(1));
        QCOMPARE(w.runModel()->rowCount(), 2);
        QCOMPARE(w.currentRun(), shown);
        QCOMPARE(w.resultsView()->bannerText(), banner);
        QCOMPARE(QJsonDocument(w.session().toJson(m_dir.path(), 0)).toJson(), before);
    }

    void progressBarWhileLoading()
    {
        sim::SimConfig cfg = simConfig(1);
        cfg.rateHz = 100;
        cfg.coastS = 120;
        const QString nmea = writeFile(m_dir, QStringLiteral("long.nmea"),
                                       sim::writeNmea(sim::simulate(cfg).run));
        MainWindow w;
        w.show();
        QSignalSpy spy(&w, &MainWindow::loadingFinished);
        w.openFiles({nmea});
        QVERIFY(w.isLoading());
        QVERIFY(w.progressBar()->isVisible());
        QVERIFY(spy.wait(60000));
        QVERIFY(!w.progressBar()->isVisible());
        QCOMPARE(w.runModel()->rowCount(), 1);
        // Whole-log mode shows every epoch's speed, decimated to the plot width.
        w.speedChart()->setLog(w.session().sources().front().log,
                               w.session().sources().front().analysis);
        QVERIFY(w.speedChart()->speedSeries()->count()
                <= 2 * int(w.speedChart()->chart()->plotArea().width()) + 4);
        QVERIFY(w.speedChart()->speedSeries()->count() > 100);
    }

    // ---- Decimation and render() ----------------------------------------------------------------
    void decimatorKeepsEnvelope()
    {
        const int n = 1'000'000;
        std::vector<double> x(n), y(n);
        for (int i = 0; i < n; ++i) {
            x[std::size_t(i)] = i * 0.001;
            y[std::size_t(i)] = std::sin(i * 0.0007) + (i == 123457 ? 5.0 : 0.0);
        }
        ui::Decimator index;
        index.setData(x, y);
        const QList<QPointF> d = index.decimate(0.0, x.back(), 800);
        const QList<QPointF> plain = ui::Decimator::decimate(x, y, 0.0, x.back(), 800);
        QCOMPARE(plain, d); // the block index gives exactly the plain scan's envelope
        QVERIFY(d.size() <= 2 * 800 + 2);
        double maxY = -1e9;
        for (const QPointF &p : d) {
            maxY = std::max(maxY, p.y());
            QVERIFY(std::isfinite(p.y()));
        }
        QCOMPARE(maxY, y[123457]); // a one-sample spike survives
        for (qsizetype i = 1; i < d.size(); ++i)
            QVERIFY(d[i].x() >= d[i - 1].x());
        // Zoomed in to 500 samples: full detail (plus the neighbours at the edges).
        const QList<QPointF> z = ui::Decimator::decimate(x, y, 100.0, 100.4995, 800);
        QCOMPARE(z.size(), 502);
    }

    // ---- Nothing the operator did is thrown away without asking -----------------------------
    void newSessionAsksBeforeDroppingRuns()
    {
        MainWindow w;
        w.show();
        QVERIFY(openAndWait(w, {m_csv}));
        QCOMPARE(w.runModel()->rowCount(), 2);
        QStringList asked;
        MainWindow::UnsavedAnswer answer = MainWindow::UnsavedAnswer::Cancel;
        w.setUnsavedAsker([&](const QString &, const QString &text, bool canSave) {
            asked << text;
            return canSave ? answer : MainWindow::UnsavedAnswer::Cancel;
        });
        QAction *newAct = actionWithShortcut(w, QKeySequence::New);
        QVERIFY(newAct);
        // Cancel keeps the session, runs and all.
        newAct->trigger();
        QCOMPARE(asked.size(), 1);
        QVERIFY(asked.front().contains(QStringLiteral("unsaved changes")));
        QCOMPARE(w.session().sources().size(), std::size_t(1));
        QCOMPARE(w.runModel()->rowCount(), 2);
        // Discard: an empty session, with nothing left of the old one on the screen.
        w.selectRun(1);
        QVERIFY(!statusTexts(w).filter(QStringLiteral("2 runs in the session")).isEmpty());
        const QRectF plot = w.speedChart()->chart()->plotArea();
        w.speedView()->showReadoutAt(w.speedView()->mapFromScene(
            w.speedChart()->chart()->mapToScene(plot.center())));
        QVERIFY(!w.speedView()->readoutText().isEmpty());
        answer = MainWindow::UnsavedAnswer::Discard;
        newAct->trigger();
        QCOMPARE(asked.size(), 2);
        QCOMPARE(w.session().sources().size(), std::size_t(0));
        QCOMPARE(w.runModel()->rowCount(), 0);
        QCOMPARE(w.speedView()->readoutText(), QString());
        QVERIFY2(statusTexts(w).filter(QStringLiteral("in the session")).isEmpty(),
                 qPrintable(statusTexts(w).join(u'|')));
        // Nothing to lose: no question.
        newAct->trigger();
        QCOMPARE(asked.size(), 2);
    }

    void openingASessionOrAnArchivedTestAsksBeforeDroppingRuns()
    {
        // A session file with one log, and one archived test (its content as the Archive window
        // hands it over).
        const QString sessionPath = m_dir.filePath(QStringLiteral("replace.brakelab"));
        {
            MainWindow w;
            QVERIFY(openAndWait(w, {m_csv}));
            QVERIFY(w.saveSession(sessionPath));
        }
        QFile f(sessionPath);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const Result<SessionFileContent> content = parseSessionJson(f.readAll());
        QVERIFY(content.ok());

        const QString copy = m_dir.filePath(QStringLiteral("replace_me.csv"));
        QFile::remove(copy);
        QVERIFY(QFile::copy(m_csv, copy));
        MainWindow w;
        w.show();
        QVERIFY(openAndWait(w, {copy, m_csv})); // two runs of each: four
        QCOMPARE(w.runModel()->rowCount(), 4);
        int asked = 0;
        MainWindow::UnsavedAnswer answer = MainWindow::UnsavedAnswer::Cancel;
        w.setUnsavedAsker([&](const QString &, const QString &, bool) {
            ++asked;
            return answer;
        });
        w.openArchivedTest(*content, 7);
        QCOMPARE(asked, 1);
        QCOMPARE(w.runModel()->rowCount(), 4);
        QVERIFY(!w.windowTitle().contains(QStringLiteral("Archived test")));
        QVERIFY(!w.openSession(sessionPath));
        QCOMPARE(asked, 2);
        QCOMPARE(w.runModel()->rowCount(), 4);
        QVERIFY(w.sessionPath().isEmpty());
        // Discarded: the archived test replaces the session.
        answer = MainWindow::UnsavedAnswer::Discard;
        QSignalSpy loaded(&w, &MainWindow::loadingFinished);
        w.openArchivedTest(*content, 7);
        QVERIFY(loaded.count() > 0 || loaded.wait(30000));
        QCOMPARE(asked, 3);
        QCOMPARE(w.runModel()->rowCount(), 2);
        QVERIFY2(w.windowTitle().startsWith(QStringLiteral("Archived test 7")),
                 qPrintable(w.windowTitle()));
        // Its title follows the language of the moment.
        w.setLanguage(QStringLiteral("zh_CN"));
        QCoreApplication::processEvents();
        QVERIFY2(!w.windowTitle().contains(QStringLiteral("Archived")), qPrintable(w.windowTitle()));
        w.setLanguage(QStringLiteral("en"));
        QCoreApplication::processEvents();
        QVERIFY2(w.windowTitle().startsWith(QStringLiteral("Archived test 7")),
                 qPrintable(w.windowTitle()));
        // Opened as it was saved: nothing to ask about.
        QVERIFY(w.openSession(sessionPath));
        QCOMPARE(asked, 3);
    }

    // ---- The run list and the status bar speak the interface's language -----------------------
    void runListHeadingKeepsItsCount()
    {
        MainWindow w;
        w.show();
        QVERIFY(openAndWait(w, {m_csv}));
        auto heading = [&w] {
            for (QLabel *l : w.findChildren<QLabel *>())
                if (l->text().startsWith(QStringLiteral("Runs")))
                    return l->text();
            return QString();
        };
        QCOMPARE(heading(), QStringLiteral("Runs (2)"));
        w.setLanguage(QStringLiteral("zh_CN"));
        w.setLanguage(QStringLiteral("en"));
        QCoreApplication::processEvents();
        QCOMPARE(heading(), QStringLiteral("Runs (2)"));
    }

    // ---- The run of a file just opened is the one shown ---------------------------------------
    // ---- A Racelogic .vbb opens from the Open dialog's list and by drag and drop --------------
    void vbbOpensByDragAndDrop()
    {
        QVERIFY(MainWindow::openDialogFilter().contains(QStringLiteral("*.vbb")));
        QVERIFY(MainWindow::openDialogFilter().contains(QStringLiteral("*.vbo")));
        BRAKELAB_REQUIRE_SHARED(vbb, "real/racelogic-brakestop-100hz.vbb");
        MainWindow w;
        w.show();
        QSignalSpy spy(&w, &MainWindow::loadingFinished);
        QMimeData mime;
        mime.setUrls({QUrl::fromLocalFile(vbb)});
        QDragEnterEvent enter(QPoint(10, 10), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(&w, &enter);
        QVERIFY(enter.isAccepted());
        QDropEvent drop(QPointF(10, 10), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(&w, &drop);
        QVERIFY(spy.count() > 0 || spy.wait(30000));
        QCOMPARE(w.runModel()->rowCount(), 1);
        QVERIFY2(w.resultsView()->bannerText().startsWith(QStringLiteral("Run 1:")),
                 qPrintable(w.resultsView()->bannerText()));
        const LogAnalysis core = coreAnalysis(vbb, w.session());
        QCOMPARE(core.runs.size(), size_t(1));
        QVERIFY(core.runs[0].vA0Mps * 3.6 > 100);
    }

    // ---- A Septentrio .sbf opens from the Open dialog's list and by drag and drop ------------
    void sbfOpensByDragAndDrop()
    {
        QVERIFY(MainWindow::openDialogFilter().contains(QStringLiteral("*.sbf")));
        const sim::SimulatedSession s = sim::simulate(simConfig(2));
        const QString sbf = writeFile(m_dir, QStringLiteral("two_runs.sbf"), sim::writeSbf(s.run));
        MainWindow w;
        w.show();
        QSignalSpy spy(&w, &MainWindow::loadingFinished);
        QMimeData mime;
        mime.setUrls({QUrl::fromLocalFile(sbf)});
        QDragEnterEvent enter(QPoint(10, 10), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(&w, &enter);
        QVERIFY(enter.isAccepted());
        QDropEvent drop(QPointF(10, 10), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(&w, &drop);
        QVERIFY(spy.count() > 0 || spy.wait(30000));
        QCOMPARE(w.runModel()->rowCount(), 2);
        QVERIFY2(w.resultsView()->bannerText().startsWith(QStringLiteral("Run 1:")),
                 qPrintable(w.resultsView()->bannerText()));
        const LogAnalysis core = coreAnalysis(sbf, w.session());
        QCOMPARE(core.runs.size(), size_t(2));
        QCOMPARE(core.runs[0].headingSource, HeadingSource::DualAntenna);
    }

    // ---- A log read through the station's receiver profile (Preferences > Receivers) ---------
    void logReadThroughTheStationsReceiverProfile()
    {
        const sim::SimulatedSession s = sim::simulate(simConfig(2));
        QByteArray vendor;
        for (const QByteArray &line : sim::writeNmea(s.run).split('\n')) {
            if (line.isEmpty())
                continue;
            if (!line.startsWith("#MARK1TIMEA")) {
                vendor += line + '\n';
                continue;
            }
            const double sow = line.mid(line.indexOf(';') + 1).split(',').at(1).toDouble();
            const double tod = std::fmod(sow - 18.0, 86400.0);
            const int hh = int(tod / 3600), mm = int((tod - hh * 3600) / 60);
            vendor += sim::nmeaSentence("PXYZ,EVT," + QByteArray::number(hh).rightJustified(2, '0')
                                        + QByteArray::number(mm).rightJustified(2, '0')
                                        + QByteArray::number(tod - hh * 3600 - mm * 60, 'f', 7)
                                              .rightJustified(10, '0'));
        }
        const QString log = writeFile(m_dir, QStringLiteral("vendor.nmea"), vendor);
        ui::AppSettings st = ui::AppSettings::load();
        st.receiverProfiles = {QStringLiteral(R"({"name": "XYZ", "vendor": "XYZ Instruments",
            "sentences": [{"tag": "$PXYZ,EVT", "time": {"field": 2, "format": "hhmmss"}}]})")};
        st.save();
        {
            MainWindow w;
            w.show();
            QVERIFY(openAndWait(w, {log}));
            QCOMPARE(w.runModel()->rowCount(), 2);
            QCOMPARE(w.session().sources().front().log.receiver.vendor, QStringLiteral("XYZ Instruments"));
        }
        st.receiverProfiles.clear();
        st.save();
        MainWindow w;
        w.show();
        QVERIFY(openAndWait(w, {log}));
        QCOMPARE(w.runModel()->rowCount(), 0); // no pedal event without the profile
    }

    void instrumentRegisterReachesTheSession()
    {
        // Preferences > Instruments: the register kept in the settings is given to the session;
        // the form's choice of receiver and the preparation answers reach its test conditions.
        ui::AppSettings st = ui::AppSettings::load();
        st.instrumentRegister = R"({"instruments": [
            {"role": "receiver", "model": "V200", "serial": "RX-A", "certificate": "C-1",
             "valid_until": "2030-01-01"},
            {"role": "receiver", "model": "V300", "serial": "RX-B"},
            {"role": "pedal_switch", "serial": "PS-1", "retired": "2026-01-01"}]})";
        st.save();
        {
            MainWindow w;
            w.show();
            QVERIFY(w.session().instruments);
            QCOMPARE(int(w.session().instruments->instruments.size()), 3);
            QVERIFY(openAndWait(w, {m_csv}));
            ui::PreparationFormWidget *p = w.formWidget()->preparationForm();
            QCOMPARE(p->receiverEdit()->count(), 3); // "from the log" and the two receivers
            QCOMPARE(p->pedalEdit()->count(), 1);    // the retired switch is not offered
            QVERIFY(p->receiverEdit()->isEnabled());
            QVERIFY(w.session().receiverSerial.isEmpty());
            QSignalSpy finished(&w, &MainWindow::evaluationFinished);
            p->receiverEdit()->setCurrentIndex(p->receiverEdit()->findData(QStringLiteral("RX-B")));
            QVERIFY(w.isReevaluating());
            QCOMPARE(w.session().receiverSerial, QStringLiteral("RX-B"));
            const TestConditions c = w.session().conditions();
            QCOMPARE(c.station.receiverSerial, QStringLiteral("RX-B"));
            QVERIFY(c.station.instruments);
            QCOMPARE(c.station.instruments->inService(QStringLiteral("RX-A"))->certificate,
                     QStringLiteral("C-1"));
            QVERIFY(finished.wait(10000));
            // A preparation answer re-evaluates and reaches the conditions.
            QComboBox *tyres = p->answerEdit(QStringLiteral("tyres"));
            tyres->setCurrentIndex(tyres->findData(int(PreparationAnswer::Yes)));
            QVERIFY(w.isReevaluating());
            QCOMPARE(w.session().conditions().station.preparation.answer(QStringLiteral("tyres")),
                     PreparationAnswer::Yes);
            QVERIFY(finished.wait(10000));
        }
        // No register kept: none given, the choice is disabled.
        st.instrumentRegister.clear();
        st.save();
        MainWindow w;
        QVERIFY(!w.session().instruments);
        QVERIFY(!w.formWidget()->preparationForm()->receiverEdit()->isEnabled());
        QVERIFY(!w.session().conditions().station.instruments);
    }

    void fileJustOpenedIsSelected()
    {
        const QString other = writeFile(m_dir, QStringLiteral("one_run.csv"),
                                        formats::writeRunCsv(sim::simulate(simConfig(1)).run, true));
        MainWindow w;
        w.show();
        QVERIFY(openAndWait(w, {m_csv}));
        QCOMPARE(w.currentRun(), (RunRef{0, 0}));
        w.selectRun(1);
        QVERIFY(openAndWait(w, {other}));
        QCOMPARE(w.runModel()->rowCount(), 3);
        QCOMPARE(w.currentRun(), (RunRef{1, 0}));
        QCOMPARE(w.runView()->currentIndex().row(), 2);
        QVERIFY(w.resultsView()->bannerText().startsWith(QStringLiteral("Run 3:")));
    }

    // ---- Two live recordings' run-001.csv are told apart --------------------------------------
    void liveRunsOfTwoRecordingsAreToldApart()
    {
        const sim::SimulatedSession one = sim::simulate(simConfig(1));
        MainWindow w;
        for (const QString &rec : {QStringLiteral("rec-0930"), QStringLiteral("rec-1015")}) {
            QVERIFY(QDir(m_dir.path()).mkpath(rec));
            live::LiveRun run;
            run.index = 0;
            run.run = one.run;
            run.csvPath = writeFile(m_dir, rec + QStringLiteral("/run-001.csv"),
                                    formats::writeRunCsv(one.run, true));
            QVERIFY(!run.csvPath.isEmpty());
            w.addLiveRun(run);
        }
        QCOMPARE(w.runModel()->rowCount(), 2);
        const QString a = w.runModel()->index(0, ui::RunListModel::ColFile).data().toString();
        const QString b = w.runModel()->index(1, ui::RunListModel::ColFile).data().toString();
        QCOMPARE(a, QStringLiteral("rec-0930/run-001.csv"));
        QCOMPARE(b, QStringLiteral("rec-1015/run-001.csv"));
        // A name of its own stays a plain file name.
        QVERIFY(openAndWait(w, {m_csv}));
        QCOMPARE(w.runModel()->index(2, ui::RunListModel::ColFile).data().toString(),
                 QStringLiteral("two_runs.csv"));
    }

    // ---- The speed chart's labels: inside the plot, off the curve -----------------------------
    void speedChartLabelsAreReadable()
    {
        MainWindow w;
        w.resize(1366, 768);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(openAndWait(w, {m_csv}));
        w.selectRun(0);
        for (int i = 0; i < 5; ++i) {
            QCoreApplication::processEvents();
            QTest::qWait(20);
        }
        ui::SpeedChart *sc = w.speedChart();
        // Every marker label inside the plot, clear of each other and of the curves and marker
        // lines as drawn (segments sampled 1 px apart), on screen and in a record-sized render.
        auto check = [&](QChart *chart, bool print) {
            const QRectF plot = sc->plotArea(print);
            const QList<ui::SpeedChart::LabelBox> boxes = sc->labelBoxes(print);
            QStringList texts;
            for (const auto &l : boxes)
                texts << l.text;
            for (const QString &name : {QStringLiteral("t_a0"), QStringLiteral("t_r"),
                                        QStringLiteral("e0"), QStringLiteral("v_a0"),
                                        QStringLiteral("b (0.8 v_a0)"),
                                        QStringLiteral("e (0.1 v_a0)")}) {
                QVERIFY2(texts.contains(name), qPrintable(name));
                QVERIFY2(seriesWithLabel(chart, name), qPrintable(name));
            }
            QList<QList<QPointF>> curves;
            for (QAbstractSeries *as : chart->series()) {
                auto *s = qobject_cast<QLineSeries *>(as);
                if (!s || !s->isVisible() || qobject_cast<QScatterSeries *>(as))
                    continue;
                QList<QPointF> c;
                for (int i = 0; i < s->count(); ++i)
                    c << chart->mapToPosition(s->at(i), s);
                curves << c;
            }
            QVERIFY(curves.size() >= 5); // speed, deceleration, threshold, three marker lines
            for (qsizetype j = 0; j < boxes.size(); ++j) {
                const QRectF r = boxes[j].box;
                const QString name = boxes[j].text;
                QVERIFY2(r.width() > 10 && r.height() > 5, qPrintable(name));
                QVERIFY2(plot.contains(r), qPrintable(QStringLiteral("%1 label %2,%3 %4x%5 outside "
                                                                     "the plot %6,%7 %8x%9")
                                                          .arg(name).arg(r.x()).arg(r.y())
                                                          .arg(r.width()).arg(r.height())
                                                          .arg(plot.x()).arg(plot.y())
                                                          .arg(plot.width()).arg(plot.height())));
                for (qsizetype k = j + 1; k < boxes.size(); ++k)
                    QVERIFY2(!r.intersects(boxes[k].box),
                             qPrintable(name + QStringLiteral(" over ") + boxes[k].text));
                for (const QList<QPointF> &curve : curves)
                    for (qsizetype i = 1; i < curve.size(); ++i) {
                        const QPointF a = curve[i - 1], b = curve[i];
                        const int steps = std::max(1, int(QLineF(a, b).length()));
                        for (int k = 0; k <= steps; ++k) {
                            const QPointF p = a + (b - a) * (double(k) / steps);
                            QVERIFY2(!r.contains(p),
                                     qPrintable(QStringLiteral("%1's label over a line at %2,%3%4")
                                                    .arg(name).arg(p.x()).arg(p.y())
                                                    .arg(print ? QStringLiteral(" (render)")
                                                               : QString())));
                        }
                    }
            }
        };
        check(sc->chart(), false);
        if (QTest::currentTestFailed())
            return;
        if (const QString png = qEnvironmentVariable("BRAKELAB_SPEED_CHART_SCREENSHOT");
            !png.isEmpty())
            w.grab().save(png);
        // The record's chart: the size the record painter gives it.
        QImage img(760, 330, QImage::Format_ARGB32);
        for (int pass = 0; pass < 2; ++pass) { // as the record painter: a pass to lay it out
            img.fill(Qt::white);
            QPainter painter(&img);
            sc->render(painter, QRectF(0, 0, img.width(), img.height()));
            painter.end();
            QCoreApplication::sendPostedEvents();
        }
        if (const QString png = qEnvironmentVariable("BRAKELAB_SPEED_CHART_SCREENSHOT");
            !png.isEmpty())
            img.save(QString(png).replace(QStringLiteral(".png"), QStringLiteral("_render.png")));
        QVERIFY(sc->printChart());
        check(sc->printChart(), true);
    }

    // ---- The trajectory chart's title keeps its two figures apart ----------------------------
    void trajectoryTitleSeparatesItsFigures()
    {
        for (const QString &lang : {QStringLiteral("en"), QStringLiteral("zh_CN")}) {
            ui::Language::set(lang);
            MainWindow w;
            w.show();
            QVERIFY(openAndWait(w, {m_csv}));
            w.selectRun(0);
            const QString title = w.trajectoryChart()->chart()->title();
            // QChart draws its title as rich text, where a run of spaces shows as one.
            QVERIFY2(!title.contains(QStringLiteral("  ")), qPrintable(title));
            QVERIFY2(title.contains(lang == QStringLiteral("en") ? QStringLiteral(" m; lane departure")
                                                                 : QStringLiteral(" m；车身出线量")),
                     qPrintable(title));
        }
        ui::Language::set(QStringLiteral("en"));
    }

    // ---- The real 112 km/h stop on the default preset's 50 km/h ----------------------------
    void realStopAtAnotherNominalSpeed()
    {
        BRAKELAB_REQUIRE_SHARED(vbo, "real/racelogic-brakestop-100hz.vbo");
        for (const QString &lang : {QStringLiteral("en"), QStringLiteral("zh_CN")}) {
            const bool zh = lang == QStringLiteral("zh_CN");
            ui::Language::set(lang);
            MainWindow w;
            w.show();
            QVERIFY(openAndWait(w, {vbo}));
            w.selectRun(0);
            ui::ResultsView *rv = w.resultsView();
            // No S_norm 12.5 m and no ΔS −48 m: not evaluable, and the row says why.
            const QString notEvaluable = zh ? QStringLiteral("无法评价") : QStringLiteral("not evaluable");
            QCOMPARE(rv->valueText(QStringLiteral("corrected_distance")), notEvaluable);
            QCOMPARE(rv->valueText(QStringLiteral("distance_correction")), notEvaluable);
            const QString why = rv->detailText(QStringLiteral("corrected_distance"));
            QVERIFY2(why.contains(QStringLiteral("112.14 km/h")) && why.contains(QStringLiteral("50.00 km/h"))
                         && why.contains(zh ? QStringLiteral("修正制动距离无法评价")
                                            : QStringLiteral("Corrected braking distance not evaluable")),
                     qPrintable(why));
            QVERIFY(rv->noteTexts().contains(why));
            QVERIFY(rv->verdictText(QStringLiteral("verdict:distance")) != ui::Labels::status(CheckStatus::Pass));
            // The pedal check gives the pedal's UTC time of day.
            QCOMPARE(rv->valueText(QStringLiteral("check:pedal_event")), QStringLiteral("11:28:30.958 UTC"));
        }
        ui::Language::set(QStringLiteral("en"));
    }

    // ---- A run that never stopped has no vehicle at a stop on the trajectory ---------------
    void trajectoryOfARunThatNeverStopped()
    {
        // The first simulated run, its log cut 1.2 s after the pedal while still braking.
        RecordedRun cut = m_sim.run;
        QVERIFY(!cut.pedalEvents.empty());
        const double tCut = cut.pedalEvents.front().timeS + 1.2;
        cut.pedalEvents.resize(1);
        std::erase_if(cut.epochs, [&](const GnssEpoch &e) { return e.timeS > tCut; });
        TestConditions cond;
        cond.vehicleLengthM = 4.5; // an outline would be drawn at a stop
        cond.vehicleWidthM = 1.8;
        cond.laneWidthM = 3.5;
        Result<LogAnalysis> a = analyzeLog(cut, cond);
        QVERIFY(a && a->runs.size() == 1);
        const BrakeRunResult &r = a->runs.front();
        QCOMPARE(r.epochE0, -1);
        QVERIFY(r.epochA >= 0);

        auto legendVisible = [](QChart *chart, const QString &name) {
            for (QLegendMarker *mk : chart->legend()->markers())
                if (mk->label() == name)
                    return mk->isVisible();
            return false;
        };
        const QString atStop = QStringLiteral("Vehicle at stop");
        const QString endOfLog = QStringLiteral("End of log, no stop");
        ui::TrajectoryChart tc;
        QChartView view(tc.chart()); // a marker is visible only in a shown chart
        view.resize(800, 500);
        view.show();
        tc.setRun(cut, r);
        const ui::TrajectoryChart::Geometry &g = tc.geometry();
        QVERIFY(g.path.size() > 10);
        QVERIFY(g.vehicle.isEmpty());
        QVERIFY(!std::isfinite(g.stop.x()));
        // What is true is drawn instead: the path's last point, named the end of the log.
        QVERIFY(!g.stopped);
        QCOMPARE(g.end, g.path.back());
        QVERIFY(!legendVisible(tc.chart(), atStop));
        QVERIFY(legendVisible(tc.chart(), endOfLog));
        // Without a stop there is no lateral path deviation (Table A.1): no point for it either.
        QVERIFY(!std::isfinite(r.lateralDeviationM));
        QVERIFY(!std::isfinite(g.deviationPoint.x()));
        QVERIFY(!legendVisible(tc.chart(), QStringLiteral("Lateral deviation")));
        bool endDrawn = false;
        for (QAbstractSeries *s : tc.chart()->series())
            if (s->name() == endOfLog)
                endDrawn = qobject_cast<QXYSeries *>(s)->count() == 1
                    && qobject_cast<QXYSeries *>(s)->at(0) == g.path.back();
        QVERIFY(endDrawn);
        // Still fitted once the legend has its entries: the whole path is inside the axes.
        QCoreApplication::processEvents();
        auto *ax = qobject_cast<QValueAxis *>(tc.chart()->axes(Qt::Horizontal).first());
        auto *ay = qobject_cast<QValueAxis *>(tc.chart()->axes(Qt::Vertical).first());
        const QRectF b = g.path.boundingRect();
        QVERIFY2(ax->min() <= b.left() && ax->max() >= b.right() && ay->min() <= b.top()
                     && ay->max() >= b.bottom(),
                 qPrintable(QStringLiteral("axes %1..%2, %3..%4; path %5..%6, %7..%8")
                                .arg(ax->min()).arg(ax->max()).arg(ay->min()).arg(ay->max())
                                .arg(b.left()).arg(b.right()).arg(b.top()).arg(b.bottom())));

        // The same chart given a run that stopped: the vehicle at the stop and no end of log.
        Result<LogAnalysis> full = analyzeLog(m_sim.run, cond);
        QVERIFY(full && !full->runs.empty() && full->runs.front().epochE0 >= 0);
        tc.setRun(m_sim.run, full->runs.front());
        QVERIFY(tc.geometry().stopped);
        QCOMPARE(tc.geometry().vehicle.size(), 4);
        QVERIFY(!std::isfinite(tc.geometry().end.x()));
        QVERIFY(legendVisible(tc.chart(), atStop));
        QVERIFY(!legendVisible(tc.chart(), endOfLog));
        QVERIFY(std::isfinite(tc.geometry().deviationPoint.x()));
        QVERIFY(legendVisible(tc.chart(), QStringLiteral("Lateral deviation")));
    }

    // ---- Preferences show the language in use ----------------------------------------------
    void preferencesShowTheLanguageInUse()
    {
        const QString system = ui::Language::nativeName(ui::Language::systemDefault());
        for (const auto &[stored, shown] :
             {std::pair{QString(), QStringLiteral("System (%1)").arg(system)},
              std::pair{QStringLiteral("zh_CN"), QStringLiteral("中文")},
              std::pair{QStringLiteral("en"), QStringLiteral("English")}}) {
            ui::AppSettings s;
            s.language = stored;
            ui::SettingsDialog dlg(s);
            QComboBox *box = nullptr;
            for (QComboBox *c : dlg.findChildren<QComboBox *>())
                if (c->findData(QStringLiteral("zh_CN")) >= 0)
                    box = c;
            QVERIFY(box);
            QCOMPARE(box->currentText(), shown);
            // OK without touching it keeps the choice: the system's stays the system's.
            QCOMPARE(dlg.settings().language, stored);
        }
    }

    void renderPaintsIntoAnyDevice()
    {
        MainWindow w;
        w.show();
        QVERIFY(openAndWait(w, {m_csv}));
        w.selectRun(0);
        for (int k = 0; k < 2; ++k) {
            QImage img(800, 400, QImage::Format_ARGB32);
            img.fill(Qt::white);
            {
                QPainter p(&img);
                if (k == 0)
                    w.speedChart()->render(p, QRectF(0, 0, 800, 400));
                else
                    w.trajectoryChart()->render(p, QRectF(0, 0, 800, 400));
            }
            int coloured = 0;
            for (int yy = 0; yy < img.height(); yy += 3)
                for (int xx = 0; xx < img.width(); xx += 3) {
                    const QColor c = img.pixelColor(xx, yy);
                    coloured += c.saturation() > 80;
                }
            QVERIFY2(coloured > 50, qPrintable(QString::number(coloured)));
        }
    }

};

QTEST_MAIN(TstMainWindow)
#include "tst_main_window.moc"
