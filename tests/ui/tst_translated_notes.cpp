// SPDX-License-Identifier: GPL-3.0-or-later
// The core's notes and check explanations reach the screen translated: every note code has a
// Chinese text, and a simulated session whose runs fail checks (RTK float, a gap) and carry notes
// (course-over-ground heading, no vehicle size) shows them in Chinese in zh_CN and in English in
// en, with the core's numbers in the display units.
#include "core/analysis/brake_analysis.h"
#include "core/formats/csv_run.h"
#include "core/report/session.h"
#include "core/sim/braking_simulator.h"
#include "ui/fonts.h"
#include "ui/inspection_form.h"
#include "ui/labels.h"
#include "ui/language.h"
#include "ui/main_window.h"
#include "ui/results_view.h"
#include "ui/run_list_model.h"
#include "ui/units.h"

#include <QDoubleSpinBox>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <cmath>

using namespace brakelab;
using namespace brakelab::core;
using brakelab::ui::Labels;
using brakelab::ui::MainWindow;

namespace {

bool hasHan(const QString &s)
{
    return std::any_of(s.begin(), s.end(),
                       [](QChar c) { return c.unicode() >= 0x4E00 && c.unicode() <= 0x9FFF; });
}

const CheckResult *findCheck(const BrakeRunResult &r, const char *id)
{
    for (const CheckResult &c : r.checks)
        if (c.id == QLatin1String(id))
            return &c;
    return nullptr;
}

bool hasNote(const BrakeRunResult &r, NoteCode code)
{
    return std::any_of(r.noteCodes.begin(), r.noteCodes.end(),
                       [&](const Note &n) { return n.code == code; });
}

/// Two runs at 50 Hz with course-over-ground heading: run 1 partly RTK float before the pedal,
/// run 2 with 0.2 s without epochs while braking.
sim::SimConfig faultyConfig()
{
    sim::SimConfig cfg;
    cfg.rateHz = 50;
    cfg.runs = 2;
    cfg.seed = 11;
    cfg.dualAntennaHeading = false;
    cfg.floatWindows = {{0, -1.0, 0.4}};
    cfg.dropoutWindows = {{1, 0.6, 0.8}};
    return cfg;
}

} // namespace

class TstTranslatedNotes : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    QString m_csv;

    bool openAndWait(MainWindow &w)
    {
        QSignalSpy spy(&w, &MainWindow::loadingFinished);
        w.openFiles({m_csv});
        return spy.count() > 0 || spy.wait(30000);
    }

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        ui::Fonts::install(); // as the application does at start
        QCoreApplication::setOrganizationName(QStringLiteral("BrakeLabTest"));
        QCoreApplication::setApplicationName(QStringLiteral("tst_translated_notes"));
        QSettings().clear();
        QVERIFY(m_dir.isValid());
        m_csv = m_dir.filePath(QStringLiteral("faulty.csv"));
        QFile f(m_csv);
        const QByteArray bytes = formats::writeRunCsv(sim::simulate(faultyConfig()).run, true);
        QVERIFY(f.open(QIODevice::WriteOnly) && f.write(bytes) == bytes.size());
    }

    void cleanupTestCase()
    {
        QSettings().clear();
        ui::Language::set(QStringLiteral("en"));
    }

    // ---- Every code has its own Chinese text, and English in en --------------------------------
    void everyNoteCodeIsTranslated()
    {
        const ui::Units units;
        for (int i = 1; i < kNoteCodeCount; ++i) {
            const Note n{NoteCode(i), {1.5, 20.0}};
            ui::Language::set(QStringLiteral("en"));
            const QString en = Labels::note(n, units, false);
            ui::Language::set(QStringLiteral("zh_CN"));
            const QString zh = Labels::note(n, units, false);
            const QString core = noteText(n);
            QVERIFY2(!en.isEmpty() && !core.isEmpty(), qPrintable(QString::number(i)));
            QVERIFY2(!hasHan(en), qPrintable(en));
            QVERIFY2(hasHan(zh) && zh != en,
                     qPrintable(QStringLiteral("code %1 untranslated: %2").arg(i).arg(zh)));
        }
        QVERIFY(Labels::note(Note{}, units, false).isEmpty());
        ui::Language::set(QStringLiteral("en"));
    }

    // ---- The results view of a run with failed checks and notes --------------------------------
    void resultsViewShowsTranslatedNotes_data()
    {
        QTest::addColumn<QString>("lang");
        QTest::newRow("zh_CN") << QStringLiteral("zh_CN");
        QTest::newRow("en") << QStringLiteral("en");
    }

    void resultsViewShowsTranslatedNotes()
    {
        QFETCH(QString, lang);
        const bool zh = lang == QLatin1String("zh_CN");
        QSettings().clear();
        ui::Language::set(lang);
        MainWindow w;
        w.show();
        QVERIFY(openAndWait(w));
        QCOMPARE(w.session().runs().size(), std::size_t(2));
        const ui::ResultsView *view = w.resultsView();
        const ui::Units units; // km/h, the default

        // Run 1: not RTK fixed throughout.
        w.selectRun(0);
        const BrakeRunResult *r = w.session().run({0, 0});
        QVERIFY(r);
        const CheckResult *fix = findCheck(*r, "rtk_fixed");
        QVERIFY(fix && fix->status == CheckStatus::Fail);
        QCOMPARE(fix->reason.code, NoteCode::NotRtkFixed);
        const QString notFixed = QString::number(std::llround(fix->reason.values[0]));
        const QString total = QString::number(std::llround(fix->reason.values[1]));
        QVERIFY(notFixed != QLatin1String("0"));
        const QString fixText = zh
            ? QStringLiteral("本次制动的 %1 个测量点中有 %2 个不是 RTK 固定解。").arg(total, notFixed)
            : QStringLiteral("%1 of %2 epochs of the run are not RTK fixed.").arg(notFixed, total);
        QCOMPARE(view->detailText(QStringLiteral("check:rtk_fixed")), fixText);
        const QStringList notes = view->noteTexts();
        QVERIFY2(notes.contains((zh ? QStringLiteral("RTK 固定解：") : QStringLiteral("RTK fixed solution: "))
                                + fixText),
                 qPrintable(notes.join(u'\n')));
        // Course over ground: the heading at the stop is taken above 5 km/h, in the display unit.
        QVERIFY(hasNote(*r, NoteCode::HeadingFromCourseOverGround));
        const QString cog = zh
            ? QStringLiteral("航向取自对地航向：停止时的航向取车速高于 %1 的最后一个测量点；"
                             "横摆角为近似值（7.6）。")
            : QStringLiteral("Heading from course over ground: the heading at the stop is taken "
                             "at the last epoch above %1; the yaw angle is approximate (7.6).");
        QVERIFY2(notes.contains(cog.arg(units.formatSpeed(5.0 / 3.6))), qPrintable(notes.join(u'\n')));
        // No vehicle length and width in the form.
        QVERIFY(hasNote(*r, NoteCode::LaneInputsMissing));
        QVERIFY2(notes.contains(zh ? QStringLiteral("未给定车道规定宽度、车辆长度或车辆宽度："
                                                    "车身出线量无法评价（7.7.2）。")
                                   : QStringLiteral("Lane width, vehicle length or vehicle width "
                                                    "not given: lane departure not evaluable "
                                                    "(7.7.2).")),
                 qPrintable(notes.join(u'\n')));
        // Nothing of the core's English reaches the zh_CN screen.
        if (zh)
            for (const QString &line : notes)
                QVERIFY2(hasHan(line) && !r->notes.contains(line), qPrintable(line));

        // Deviations from the standard (ISO 15037-2 5.1): RTK float, course over ground, and the
        // environment data the empty form does not record, each in the screen's language.
        const QStringList dev = view->deviationTexts();
        QCOMPARE(dev.size(), int(r->deviations.size()));
        QVERIFY2(dev.contains(fixText), qPrintable(dev.join(u'\n')));
        QVERIFY2(dev.contains(zh ? QStringLiteral("方位角取自对地航向而非双天线定向：横摆角为近似值。")
                                 : QStringLiteral("Heading from course over ground instead of a dual "
                                                  "antenna: the yaw angle is approximate.")),
                 qPrintable(dev.join(u'\n')));
        QVERIFY2(dev.contains(zh ? QStringLiteral("未记录环境数据：环境温度、风速、相对湿度和横向坡度"
                                                  "（5.1、5.2.2）。")
                                 : QStringLiteral("No environment data recorded: temperature, wind, "
                                                  "humidity and transverse slope (5.1, 5.2.2).")),
                 qPrintable(dev.join(u'\n')));
        if (zh)
            for (const QString &line : dev)
                QVERIFY2(hasHan(line), qPrintable(line));

        // Run 2: a gap while braking.
        w.selectRun(1);
        r = w.session().run({0, 1});
        QVERIFY(r);
        const CheckResult *gap = findCheck(*r, "no_gap");
        QVERIFY(gap && gap->status == CheckStatus::Fail);
        const QString gapText = zh ? QStringLiteral("记录中断 %1。") : QStringLiteral("The recording has a gap of %1.");
        QCOMPARE(view->detailText(QStringLiteral("check:no_gap")),
                 gapText.arg(units.formatTime(gap->reason.values[0])));
        // The banner says the failure with its value, not the requirement's name.
        QVERIFY2(view->bannerText().contains(
                     (zh ? QStringLiteral("记录中断 %1（限值 %2）")
                         : QStringLiteral("Gap of %1 in the recording (limit %2)"))
                         .arg(view->valueText(QStringLiteral("check:no_gap")),
                              view->limitText(QStringLiteral("check:no_gap")))),
                 qPrintable(view->bannerText()));
        QVERIFY(!view->bannerText().contains(zh ? QStringLiteral("记录无中断")
                                                : QStringLiteral("No gap in the recording")));

        // The other language at once, without reloading.
        w.setLanguage(zh ? QStringLiteral("en") : QStringLiteral("zh_CN"));
        QCoreApplication::processEvents();
        const QString other = zh ? QStringLiteral("The recording has a gap of %1.")
                                 : QStringLiteral("记录中断 %1。");
        QCOMPARE(view->detailText(QStringLiteral("check:no_gap")),
                 other.arg(units.formatTime(gap->reason.values[0])));
    }

    // ---- The banner names the failure, with its value -------------------------------------------
    void bannerSaysTheFailure_data()
    {
        QTest::addColumn<QString>("lang");
        QTest::newRow("zh_CN") << QStringLiteral("zh_CN");
        QTest::newRow("en") << QStringLiteral("en");
    }

    void bannerSaysTheFailure()
    {
        QFETCH(QString, lang);
        const bool zh = lang == QLatin1String("zh_CN");
        ui::Language::set(lang);
        const LimitPreset *preset = LimitTable::builtin().find(QStringLiteral("passenger-unladen"));
        QVERIFY(preset);
        sim::SimConfig cfg;
        cfg.rateHz = 50;
        cfg.runs = 1;
        cfg.seed = 5;
        const RecordedRun log = sim::simulate(cfg).run;
        TestConditions cond;
        cond.preset = preset;
        cond.vehicleLengthM = 4.6;
        cond.vehicleWidthM = 1.8;
        auto evaluate = [&](const RecordedRun &l, const TestConditions &c) {
            Result<LogAnalysis> a = analyzeLog(l, c);
            if (!a || a->runs.empty())
                qFatal("no run");
            return a->runs.front();
        };
        ui::ResultsView view;
        view.resize(900, 760);
        const ui::Units units;
        // BRAKELAB_RESULTS_SCREENSHOTS=DIR: each case rendered to DIR/results_<case>_<lang>.png.
        const QString shots = qEnvironmentVariable("BRAKELAB_RESULTS_SCREENSHOTS");
        auto shot = [&](const char *name) {
            if (!shots.isEmpty())
                view.grab().save(QDir(shots).filePath(
                    QStringLiteral("results_%1_%2.png").arg(QLatin1String(name), lang)));
        };

        // A car that leaves a 1.9 m lane: "FAIL — leaves the lane by 0.xx m", not "within the
        // lane"; the limit with the value's precision in both places.
        TestConditions narrow = cond;
        narrow.laneWidthM = 1.9;
        const BrakeRunResult lane = evaluate(log, narrow);
        QCOMPARE(lane.overall, CheckStatus::Fail);
        view.setRun(log, lane, preset, QStringLiteral("preset"), 1);
        const QString dd = units.formatDistance(lane.laneDepartureM, 2);
        QCOMPARE(view.bannerText(), zh ? QStringLiteral("第 1 次制动：不合格 — 出线 %1").arg(dd)
                                       : QStringLiteral("Run 1: FAIL — Leaves the lane by %1").arg(dd));
        QCOMPARE(view.limitText(QStringLiteral("lane_departure")), QStringLiteral("≤ 0.00 m"));
        QCOMPARE(view.limitText(QStringLiteral("verdict:lane")), QStringLiteral("≤ 0.00 m"));
        QCOMPARE(view.valueText(QStringLiteral("verdict:lane")), dd);
        // Internals stay off the screen: no epoch indices.
        QVERIFY(view.valueText(QStringLiteral("epochs")).isEmpty());
        shot("lane");

        // A recording that ends while braking: "did not stop (lowest speed …)".
        RecordedRun cut = log;
        const double until = log.pedalEvents.front().timeS + 0.8;
        cut.epochs.erase(std::remove_if(cut.epochs.begin(), cut.epochs.end(),
                                        [&](const GnssEpoch &e) { return e.timeS > until; }),
                         cut.epochs.end());
        const BrakeRunResult moving = evaluate(cut, cond);
        QVERIFY(!moving.valid);
        view.setRun(cut, moving, preset, QStringLiteral("preset"), 1);
        shot("not_stopped");
        const QString lowest = view.valueText(QStringLiteral("check:stopped"));
        QVERIFY2(view.bannerText().contains(zh ? QStringLiteral("未完全停止（最低车速 %1）").arg(lowest)
                                               : QStringLiteral("Did not stop (lowest speed %1)").arg(lowest)),
                 qPrintable(view.bannerText()));
        QVERIFY(!view.bannerText().contains(zh ? QStringLiteral("车辆完全停止")
                                               : QStringLiteral("Vehicle came to a stop")));

        // 0 % RTK fixed: the share and the requirement.
        RecordedRun floating = log;
        for (GnssEpoch &e : floating.epochs)
            e.fixQuality = fix::kRtkFloat;
        const BrakeRunResult fl = evaluate(floating, cond);
        view.setRun(floating, fl, preset, QStringLiteral("preset"), 1);
        shot("rtk");
        const QString zero = units.formatNumber(0.0, 1) + QStringLiteral(" %");
        const QString all = units.formatNumber(100.0, 1) + QStringLiteral(" %");
        QVERIFY2(view.bannerText().contains(zh ? QStringLiteral("RTK 固定解 %1（要求 %2）").arg(zero, all)
                                               : QStringLiteral("RTK fixed solution %1 (required %2)")
                                                     .arg(zero, all)),
                 qPrintable(view.bannerText()));

        // Wind 6.5 m/s (5.1.2): invalid, the condition listed out of range, the checks passed.
        InspectionForm form;
        form.windSpeedMps = 6.5;
        TestConditions windy = cond;
        windy.environment = environmentChecks(form);
        const BrakeRunResult w = evaluate(log, windy);
        view.setRun(log, w, preset, QStringLiteral("preset"), 1);
        view.show();
        shot("wind");
        QCOMPARE(view.bannerText(),
                 zh ? QStringLiteral("第 1 次制动：无效 — 风速 6.5 m/s（限值 ≤ 3.0 m/s）")
                    : QStringLiteral("Run 1: INVALID — Wind speed 6.5 m/s (limit ≤ 3.0 m/s)"));
        QCOMPARE(view.verdictText(QStringLiteral("environment:wind_speed")),
                 Labels::status(CheckStatus::Fail));
        QCOMPARE(view.valueText(QStringLiteral("overall")), Labels::runStatus(w));
        QCOMPARE(Labels::runStatus(w), zh ? QStringLiteral("无效") : QStringLiteral("Invalid"));
        ui::Language::set(QStringLiteral("en"));
    }

    // ---- The window: wind out of range makes the run invalid in the list and the view ----------
    // ---- What the log says of its receiver, next to the log format --------------------------
    void resultsViewNamesTheReceiver_data()
    {
        QTest::addColumn<QString>("lang");
        QTest::newRow("zh_CN") << QStringLiteral("zh_CN");
        QTest::newRow("en") << QStringLiteral("en");
    }

    void resultsViewNamesTheReceiver()
    {
        QFETCH(QString, lang);
        const bool zh = lang == QLatin1String("zh_CN");
        ui::Language::set(lang);
        sim::SimConfig cfg;
        cfg.rateHz = 20;
        cfg.runs = 1;
        cfg.seed = 5;
        RecordedRun log = sim::simulate(cfg).run;
        const Result<LogAnalysis> a = analyzeLog(log, TestConditions{});
        QVERIFY(a && !a->runs.empty());
        ui::ResultsView view;
        view.resize(900, 900);
        // Nothing known: said so, in the language.
        view.setRun(log, a->runs.front(), nullptr, QString(), 1);
        QCOMPARE(view.valueText(QStringLiteral("receiver")),
                 zh ? QStringLiteral("记录中未注明") : QStringLiteral("Not stated in the log"));
        log.receiver.vendor = QStringLiteral("Racelogic");
        log.receiver.model = QStringLiteral("VBVDHD2-V12 2cam HDMI 25Hz");
        log.receiver.serial = QStringLiteral("013449");
        log.receiver.firmware = QStringLiteral("01.05.05.03 / GNSS uBlox fw:4.040");
        log.receiver.constellations = QStringList{QStringLiteral("GPS"), QStringLiteral("BDS")};
        log.receiver.frequencies = QStringList{QStringLiteral("L1"), QStringLiteral("B1I")};
        view.setRun(log, a->runs.front(), nullptr, QString(), 1);
        QCOMPARE(view.valueText(QStringLiteral("receiver")),
                 zh ? QStringLiteral("Racelogic VBVDHD2-V12 2cam HDMI 25Hz，序列号 013449，"
                                     "固件 01.05.05.03 / GNSS uBlox fw:4.040")
                    : QStringLiteral("Racelogic VBVDHD2-V12 2cam HDMI 25Hz, serial number 013449, "
                                     "firmware 01.05.05.03 / GNSS uBlox fw:4.040"));
        QCOMPARE(view.valueText(QStringLiteral("receiver_signals")), QStringLiteral("GPS, BDS; L1, B1I"));
        const QString shots = qEnvironmentVariable("BRAKELAB_RESULTS_SCREENSHOTS");
        if (!shots.isEmpty())
            view.grab().save(QDir(shots).filePath(QStringLiteral("results_receiver_%1.png").arg(lang)));
    }

    void windOutOfRangeInvalidInTheWindow()
    {
        ui::Language::set(QStringLiteral("en"));
        QSettings().clear();
        const QString clean = m_dir.filePath(QStringLiteral("clean.csv"));
        {
            sim::SimConfig cfg;
            cfg.rateHz = 50;
            cfg.runs = 1;
            cfg.seed = 21;
            QFile f(clean);
            const QByteArray bytes = formats::writeRunCsv(sim::simulate(cfg).run, true);
            QVERIFY(f.open(QIODevice::WriteOnly) && f.write(bytes) == bytes.size());
        }
        MainWindow w;
        w.show();
        QSignalSpy loaded(&w, &MainWindow::loadingFinished);
        w.openFiles({clean});
        QVERIFY(loaded.count() > 0 || loaded.wait(30000));
        w.selectRun(0);
        auto status = [&] {
            return w.runModel()->index(0, 0).data(ui::RunListModel::StatusKeyRole).toString();
        };
        QCOMPARE(status(), QStringLiteral("not_judged")); // valid, no preset
        QSignalSpy finished(&w, &MainWindow::evaluationFinished);
        w.formWidget()->windEdit()->setValue(6.5);
        QVERIFY(finished.wait(20000));
        QCOMPARE(status(), QStringLiteral("invalid"));
        QVERIFY(!w.session().run({0, 0})->valid);
        QVERIFY2(w.resultsView()->bannerText().contains(
                     QStringLiteral("INVALID — Wind speed 6.5 m/s (limit ≤ 3.0 m/s)")),
                 qPrintable(w.resultsView()->bannerText()));
        QCOMPARE(w.resultsView()->verdictText(QStringLiteral("environment:wind_speed")),
                 QStringLiteral("Fail"));
        w.formWidget()->windEdit()->setValue(2.0);
        QVERIFY(finished.wait(20000));
        QCOMPARE(status(), QStringLiteral("not_judged"));
    }

    // ---- Decoder diagnostics stay as the receiver's words, their place is translated -----------
    void errorPlaceTranslated()
    {
        const Error line{ErrorCode::Format, 12, -1, QStringLiteral("bad checksum")};
        const Error offset{ErrorCode::Format, -1, 4096, QStringLiteral("UBX length out of range")};
        ui::Language::set(QStringLiteral("zh_CN"));
        QCOMPARE(Labels::errorDetail(line), QStringLiteral("第 12 行：bad checksum"));
        QCOMPARE(Labels::errorDetail(offset), QStringLiteral("字节偏移 4096：UBX length out of range"));
        ui::Language::set(QStringLiteral("en"));
        QCOMPARE(Labels::errorDetail(line), QStringLiteral("Line 12: bad checksum"));
    }

    // ---- Physical values follow the display unit ---------------------------------------------------
    void noteValuesInDisplayUnits()
    {
        ui::Language::set(QStringLiteral("zh_CN"));
        ui::Units mps;
        mps.speedUnit = ui::SpeedUnit::Mps;
        const Note stop{NoteCode::NoStop, {0.5 / 3.6, kNaN}};
        QCOMPARE(Labels::note(stop, mps, false),
                 QStringLiteral("车辆未完全停止：制动踏板促动后车速始终未低于 %1（7.2.2）。")
                     .arg(mps.formatSpeed(0.5 / 3.6)));
        QVERIFY(Labels::note(stop, mps, false).contains(QStringLiteral("m/s")));
        ui::Language::set(QStringLiteral("en"));
        QVERIFY(Labels::note(stop, ui::Units(), false).contains(QStringLiteral("0.50 km/h")));
        // The core's English, for JSON and the text report, is unchanged.
        QCOMPARE(noteText(stop), QStringLiteral("the vehicle did not stop: the speed never fell "
                                                "below 0.5 km/h after the pedal event (7.2.2)"));
    }
};

QTEST_MAIN(TstTranslatedNotes)
#include "tst_translated_notes.moc"
