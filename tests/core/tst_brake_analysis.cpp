// SPDX-License-Identifier: GPL-3.0-or-later
// Clause 7 formulas against runs small enough to check on paper. The expected values are worked
// out in the comments, independently of the code under test.
#include "core/analysis/brake_analysis.h"

#include <QtTest>

#include <cmath>

using namespace brakelab::core;

namespace {

GnssEpoch epoch(double t, double e, double n, double vMps, double psi, int fixQ = fix::kRtkFixed)
{
    GnssEpoch ep;
    ep.timeS = t;
    ep.eastM = e;
    ep.northM = n;
    ep.upM = 0.0;
    ep.speedMps = vMps;
    ep.headingDeg = psi;
    ep.headingSource = HeadingSource::DualAntenna;
    ep.fixQuality = qint8(fixQ);
    return ep;
}

/// The paper run: 1 Hz, driving north, pedal at t = 0.5 s.
///   t   -2   -1    0    1     2     3     4
///   e    0    0    0    0    0.2   0.5   0.6   m
///   n  -20  -10    0   10    18    22    23   m
///   v   10   10   10    9     6     2   0.1   m/s
///   psi 359  359  359 359.5  0.5   1.5   2.0  deg
RecordedRun paperRun()
{
    RecordedRun r;
    r.epochs = {epoch(-2, 0, -20, 10, 359), epoch(-1, 0, -10, 10, 359),
                epoch(0, 0, 0, 10, 359),    epoch(1, 0, 10, 9, 359.5),
                epoch(2, 0.2, 18, 6, 0.5),  epoch(3, 0.5, 22, 2, 1.5),
                epoch(4, 0.6, 23, 0.1, 2.0)};
    r.pedalEvents = {{0.5, 1, 3, -1}};
    return r;
}

TestConditions literal()
{
    TestConditions c;
    c.filter = FilterMode::None;
    c.vehicleWidthM = 1.8;
    c.vehicleLengthM = 4.5;
    c.laneWidthM = 2.5;
    return c;
}

/// 100 Hz run, straight east, speed 15 m/s, a deceleration step of 8 m/s^2 at t = 1 s exactly,
/// pedal at 0.8 s, stop, then 1 s of standstill.
RecordedRun stepRun(double pedalS = 0.8)
{
    RecordedRun r;
    const double dt = 0.01;
    const double tStop = 1.0 + 15.0 / 8.0;
    for (int i = -300; i <= 400; ++i) {
        const double t = i * dt;
        const double v = t <= 1.0 ? 15.0 : std::max(0.0, 15.0 - 8.0 * (t - 1.0));
        const double tb = std::min(std::max(t, 1.0), tStop) - 1.0; // time braking so far
        const double x = 15.0 * std::min(t, 1.0) + 15.0 * tb - 4.0 * tb * tb; // exact integral
        r.epochs.push_back(epoch(t, x, 0, v, 90));
    }
    r.pedalEvents = {{pedalS, 1, -1, -1}};
    return r;
}

const CheckResult *findCheck(const BrakeRunResult &r, const char *id)
{
    for (const CheckResult &c : r.checks)
        if (c.id == QLatin1String(id))
            return &c;
    return nullptr;
}

} // namespace

class TestBrakeAnalysis : public QObject
{
    Q_OBJECT
private slots:
    void paperRunFormulas()
    {
        const Result<LogAnalysis> res = analyzeLog(paperRun(), literal());
        QVERIFY2(res.ok(), qPrintable(res.ok() ? QString() : res.error().toString()));
        QCOMPARE(res->runs.size(), std::size_t(1));
        const BrakeRunResult &r = res->runs.front();
        // (1): a = epoch at t=1; v_a0 = 10 + (9-10)*0.5 = 9.5 m/s.
        QCOMPARE(r.epochA, 3);
        QVERIFY(qAbs(r.vA0Mps - 9.5) < 1e-12);
        // (2)-(4): (0, 5, 0).
        QVERIFY(qAbs(r.northA0M - 5.0) < 1e-12 && qAbs(r.eastA0M) < 1e-12);
        // e0: first epoch below 0.5 km/h = 0.139 m/s is t=4.
        QCOMPARE(r.epochE0, 6);
        // (5): 5 + sqrt(0.04+64) + sqrt(0.09+16) + sqrt(0.01+1)
        //    = 5 + 8.0024996 + 4.0112342 + 1.0049876 = 18.0187214 m (sum from a+1, R2).
        QVERIFY2(qAbs(r.brakingDistanceM - 18.0187214) < 1e-6,
                 qPrintable(QString::number(r.brakingDistanceM, 'f', 7)));
        // (6): b = t=1 (next epoch 6 < 7.6), e = t=3 (next 0.1 < 0.95).
        //      (9^2 - 2^2) / (2 (17.0137338 - 5)) = 77 / 24.0274676 = 3.2046654 m/s^2.
        QCOMPARE(r.epochB, 3);
        QCOMPARE(r.epochE, 5);
        QVERIFY(qAbs(r.sBM - 5.0) < 1e-9);
        QVERIFY(qAbs(r.sEM - 17.0137338) < 1e-6);
        QVERIFY2(qAbs(r.mfddMps2 - 3.2046654) < 1e-6, qPrintable(QString::number(r.mfddMps2, 'f', 7)));
        // (9): psi_a0 = 359.25 (on the circle between 359 and 359.5), psi_d = 2.0:
        //      2 - 359.25 = -357.25 <= -180 -> 360 - (359.25 - 2) = 2.75 deg.
        QVERIFY(qAbs(r.headingA0Deg - 359.25) < 1e-9);
        QVERIFY(qAbs(r.yawDeg - 2.75) < 1e-9);
        // 7.7.1: baseline through (0,-20), (0,-10), (0,0): the line e = 0, heading north.
        QVERIFY(qAbs(std::abs(r.baselineDirNorth) - 1.0) < 1e-12);
        QVERIFY(r.baselineDirNorth > 0);
        // d = 0.6 m, to the right of travel (east of a northbound line) -> signed -0.6.
        QVERIFY(qAbs(r.stopOffsetSignedM + 0.6) < 1e-9);
        QVERIFY(qAbs(r.lateralDeviationM - 0.6) < 1e-9);
        // (10): 0.6 + 0.9 cos 2.75 deg + 2.25 sin 2.75 deg - 1.25
        //     = 0.6 + 0.8989636 + 0.1079507 - 1.25 = 0.3569143 m.
        QVERIFY2(qAbs(r.laneDepartureM - 0.3569143) < 1e-6,
                 qPrintable(QString::number(r.laneDepartureM, 'f', 7)));
    }

    void formulaInKmhMatchesSi()
    {
        // (6) as printed with km/h: (32.4^2 - 7.2^2) / (25.92 * 12) = 3.2083333 m/s^2.
        QVERIFY(qAbs(mfddFormula(9.0, 2.0, 5.0, 17.0) - 3.2083333) < 1e-6);
        // (8) at v'_0 = 50, v_a0 = 48 km/h, t_r = 0.3 s, MFDD = 7:
        //     0.3 * 2 / 3.6 + (2500 - 2304) / (25.92 * 7) = 0.1666667 + 1.0802469 = 1.2469136 m.
        QVERIFY(qAbs(distanceCorrection(0.3, 50 / 3.6, 48 / 3.6, 7.0) - 1.2469136) < 1e-6);
    }

    void yawSignAndWrap_data()
    {
        QTest::addColumn<double>("a0");
        QTest::addColumn<double>("stop");
        QTest::addColumn<double>("yaw");
        QTest::newRow("right turn is positive") << 10.0 << 12.0 << 2.0;
        QTest::newRow("left turn is negative") << 12.0 << 10.0 << -2.0;
        QTest::newRow("359 -> 1 wraps to +2") << 359.0 << 1.0 << 2.0;
        QTest::newRow("1 -> 359 wraps to -2") << 1.0 << 359.0 << -2.0;
        QTest::newRow("exactly +180 folds to -180") << 0.0 << 180.0 << -180.0;
    }
    void yawSignAndWrap()
    {
        QFETCH(double, a0);
        QFETCH(double, stop);
        QFETCH(double, yaw);
        QCOMPARE(yawFormula(a0, stop), yaw);
    }

    void laneDepartureSign()
    {
        // Centred, straight: d = 0, 1.8 m car in a 2.5 m lane: 0.9 - 1.25 = -0.35 (inside).
        QVERIFY(qAbs(laneDepartureFormula(0, 0, 1.8, 4.5, 2.5) + 0.35) < 1e-12);
        // 0.4 m off: 0.4 + 0.9 - 1.25 = +0.05 (out).
        QVERIFY(qAbs(laneDepartureFormula(0.4, 0, 1.8, 4.5, 2.5) - 0.05) < 1e-12);
        // Yaw sign does not matter (|delta psi|).
        QCOMPARE(laneDepartureFormula(0.1, 3, 1.8, 4.5, 2.5),
                 laneDepartureFormula(0.1, -3, 1.8, 4.5, 2.5));
    }

    void coordinationTimeOnStep()
    {
        // A zero-phase filter's step response is antisymmetric about the step, so the filtered
        // deceleration crosses 50 % of 8 m/s^2 exactly at t = 1 s. With a prescribed MFDD of
        // 16/3 m/s^2 the threshold is 0.75 * 16/3 = 4 m/s^2: t_r = 1.0 - 0.8 = 0.2 s.
        TestConditions c;
        c.mfddSpecMps2 = 16.0 / 3.0;
        const Result<LogAnalysis> res = analyzeLog(stepRun(), c);
        QVERIFY(res.ok());
        const BrakeRunResult &r = res->runs.front();
        QCOMPARE(r.coordinationReference, CoordinationReference::Prescribed);
        QVERIFY2(qAbs(r.coordinationTimeS - 0.2) < 0.001,
                 qPrintable(QString::number(r.coordinationTimeS, 'f', 5)));
        // The step's MFDD is 8 m/s^2 (constant deceleration between 0.8 and 0.1 v_a0).
        QVERIFY2(qAbs(r.mfddMps2 - 8.0) < 0.02, qPrintable(QString::number(r.mfddMps2, 'f', 4)));
        // Literal mode still uses the filtered deceleration for t_r (7.4 needs a derivative).
        c.filter = FilterMode::None;
        const Result<LogAnalysis> lit = analyzeLog(stepRun(), c);
        QVERIFY(qAbs(lit->runs.front().coordinationTimeS - 0.2) < 0.001);
    }

    void coordinationFallsBackToMeasured()
    {
        // Prescribed 12 m/s^2: 75 % = 9 is never reached by an 8 m/s^2 stop, so 7.4 takes the
        // measured MFDD (8): threshold 6 m/s^2 = 75 % of the step, reached just after t = 1 s.
        TestConditions c;
        c.mfddSpecMps2 = 12.0;
        const Result<LogAnalysis> res = analyzeLog(stepRun(), c);
        const BrakeRunResult &r = res->runs.front();
        QCOMPARE(r.coordinationReference, CoordinationReference::Measured);
        QVERIFY(r.coordinationTimeS > 0.2 && r.coordinationTimeS < 0.3);
        QVERIFY(qAbs(r.coordinationThresholdMps2 - 0.75 * r.mfddMps2) < 1e-12);
    }

    void brakingDistanceOfStep()
    {
        // Literal formulas on exact samples: from the pedal (0.8 s) at 15 m/s: 0.2 s * 15 = 3 m,
        // then 15^2 / (2*8) = 14.0625 m. e0 is the first epoch below 0.5 km/h, at most one
        // epoch (0.139 m/s * 0.01 s) short of the standstill: 17.0625 m within 2 mm.
        TestConditions c;
        c.filter = FilterMode::None;
        const Result<LogAnalysis> res = analyzeLog(stepRun(), c);
        const BrakeRunResult &r = res->runs.front();
        QVERIFY2(qAbs(r.brakingDistanceM - 17.0625) < 0.002,
                 qPrintable(QString::number(r.brakingDistanceM, 'f', 4)));
        QVERIFY(qAbs(r.vA0Mps - 15.0) < 1e-9);
    }

    void noPedalEventIsAnError()
    {
        RecordedRun r = paperRun();
        r.pedalEvents.clear();
        const Result<LogAnalysis> res = analyzeLog(r, literal());
        QVERIFY(!res.ok());
        QCOMPARE(res.error().code, ErrorCode::NotEvaluable);
        QVERIFY(res.error().detail.contains(QLatin1String("pedal")));
    }

    void pedalOutsideTheData_data()
    {
        QTest::addColumn<double>("pedal");
        QTest::newRow("before the first epoch") << -5.0;
        QTest::newRow("after the last epoch") << 9.0;
    }
    void pedalOutsideTheData()
    {
        QFETCH(double, pedal);
        RecordedRun r = paperRun();
        r.pedalEvents = {{pedal, 1, 7, -1}};
        const Result<LogAnalysis> res = analyzeLog(r, literal());
        QVERIFY(res.ok());
        const BrakeRunResult &run = res->runs.front();
        QVERIFY(!run.valid);
        QCOMPARE(findCheck(run, "pedal_event")->status, CheckStatus::Fail);
        QVERIFY(std::isnan(run.brakingDistanceM));
        QVERIFY(std::isnan(run.vA0Mps));
    }

    void vehicleNeverStops()
    {
        // Slows from 50 to 20 km/h and drives on: no e0, no S, no MFDD (never < 0.1 v_a0).
        RecordedRun r;
        for (int i = 0; i <= 200; ++i) {
            const double t = i * 0.05;
            const double v = t < 4 ? 13.9 : std::max(5.6, 13.9 - 5.0 * (t - 4));
            r.epochs.push_back(epoch(t, 0, 13.9 * t, v, 0));
        }
        r.pedalEvents = {{4.0, 1, -1, -1}};
        const Result<LogAnalysis> res = analyzeLog(r, literal());
        const BrakeRunResult &run = res->runs.front();
        QCOMPARE(findCheck(run, "stopped")->status, CheckStatus::Fail);
        QVERIFY(std::isnan(run.brakingDistanceM));
        QVERIFY(std::isnan(run.mfddMps2));
        QVERIFY(!run.valid);
        QVERIFY(run.notes.join(u' ').contains(QLatin1String("did not stop")));
        // Each note also comes as a code with its numbers, the English being its rendering; the
        // failed check says why in both forms.
        QCOMPARE(run.notes.size(), qsizetype(run.noteCodes.size()));
        for (std::size_t i = 0; i < run.noteCodes.size(); ++i)
            QCOMPARE(run.notes.at(qsizetype(i)), noteText(run.noteCodes[i]));
        QCOMPARE(run.noteCodes.front().code, NoteCode::NoStop);
        QCOMPARE(run.notes.front(), QStringLiteral("the vehicle did not stop: the speed never fell "
                                                   "below 0.5 km/h after the pedal event (7.2.2)"));
        const CheckResult *stopped = findCheck(run, "stopped");
        QCOMPARE(stopped->reason.code, NoteCode::NotStopped);
        QCOMPARE(stopped->detail, noteText(stopped->reason));
        QCOMPARE(findCheck(run, "rtk_fixed")->reason.code, NoteCode::None);
        QVERIFY(findCheck(run, "rtk_fixed")->detail.isEmpty());
    }

    void everyNoteCodeHasEnglish()
    {
        for (int i = 1; i < kNoteCodeCount; ++i)
            QVERIFY2(!noteText(Note{NoteCode(i), {1.0, 2.0}}).isEmpty(), qPrintable(QString::number(i)));
        QVERIFY(noteText(Note{}).isEmpty());
        QCOMPARE(noteText(Note{NoteCode::NotRtkFixed, {3, 120}}),
                 QStringLiteral("3 of 120 epochs of the run are not RTK fixed"));
        QCOMPARE(noteText(Note{NoteCode::DataRateBelowMinimum, {10.04, 20}}),
                 QStringLiteral("data update rate 10.0 Hz is below 20 Hz"));
        QCOMPARE(noteText(Note{NoteCode::SpeedNotSteady, {0.03, kNaN}}),
                 QStringLiteral("speed before the pedal varies by more than +-3 %"));
    }

    void oneEpochIsAnError()
    {
        RecordedRun r;
        r.epochs = {epoch(0, 0, 0, 10, 0)};
        r.pedalEvents = {{0.0, 1, -1, -1}};
        const Result<LogAnalysis> res = analyzeLog(r, literal());
        QVERIFY(!res.ok());
        QCOMPARE(res.error().code, ErrorCode::NoData);
    }

    void nanFieldsAreSkippedNotUsed()
    {
        // A NaN speed at t=2 must not leak into any figure: the epoch is skipped, leaving a gap
        // that the no_gap check reports.
        RecordedRun r = paperRun();
        r.epochs[4].speedMps = std::numeric_limits<double>::quiet_NaN();
        const Result<LogAnalysis> res = analyzeLog(r, literal());
        QVERIFY(res.ok());
        const BrakeRunResult &run = res->runs.front();
        QVERIFY(std::isfinite(run.vA0Mps));
        QCOMPARE(findCheck(run, "no_gap")->status, CheckStatus::Fail);
        QVERIFY(!res->warnings.empty());
    }

    void checksOnPaperRun()
    {
        const Result<LogAnalysis> res = analyzeLog(paperRun(), literal());
        const BrakeRunResult &r = res->runs.front();
        // 1 Hz: fails 5.4.1.3 with the measured rate shown.
        QCOMPARE(findCheck(r, "data_rate")->status, CheckStatus::Fail);
        QVERIFY(qAbs(findCheck(r, "data_rate")->measured - 1.0) < 1e-9);
        QCOMPARE(findCheck(r, "rtk_fixed")->status, CheckStatus::Pass);
        QCOMPARE(findCheck(r, "stopped")->status, CheckStatus::Pass);
        QVERIFY(!r.valid);
    }

    void rtkFloatFailsTheCheck()
    {
        RecordedRun r = stepRun();
        r.epochs[350].fixQuality = fix::kRtkFloat;
        const Result<LogAnalysis> res = analyzeLog(r, TestConditions{});
        const CheckResult *c = findCheck(res->runs.front(), "rtk_fixed");
        QCOMPARE(c->status, CheckStatus::Fail);
        QVERIFY(c->measured < 1.0 && c->measured > 0.99);
        // A float epoch outside the run (long before the 1.5 s window) does not matter.
        RecordedRun early = stepRun();
        early.epochs[10].fixQuality = fix::kRtkFloat;
        const Result<LogAnalysis> earlyRes = analyzeLog(early, TestConditions{});
        QCOMPARE(findCheck(earlyRes->runs.front(), "rtk_fixed")->status, CheckStatus::Pass);
    }

    void stepRunIsValid()
    {
        // 100 Hz, straight, constant speed for 3.8 s before the pedal, RTK fixed: all checks of
        // the run pass; those of the instruments and the preparation are not recorded (no
        // register, nothing answered), which leaves the run valid.
        const Result<LogAnalysis> res = analyzeLog(stepRun(), TestConditions{});
        const BrakeRunResult &r = res->runs.front();
        const QStringList station = {QStringLiteral("instrument_calibration"),
                                     QStringLiteral("instrument_accuracy"),
                                     QStringLiteral("gnss_signals"),
                                     QStringLiteral("pedal_device"),
                                     QStringLiteral("preparation")};
        QCOMPARE(r.checks.size(), std::size_t(12 + 5));
        for (const CheckResult &c : r.checks)
            QVERIFY2(c.status == (station.contains(c.id) ? CheckStatus::NotRecorded
                                                         : CheckStatus::Pass),
                     qPrintable(c.id + u' ' + c.detail));
        QVERIFY(r.valid);
    }

    void shortPrePedalWindowFails()
    {
        RecordedRun r = stepRun();
        r.epochs.erase(r.epochs.begin(), r.epochs.begin() + 250); // starts at t = -0.5 s
        const Result<LogAnalysis> res = analyzeLog(r, TestConditions{});
        const CheckResult *c = findCheck(res->runs.front(), "pre_pedal_duration");
        QCOMPARE(c->status, CheckStatus::Fail);
        QVERIFY(qAbs(c->measured - 1.3) < 1e-6);
    }

    void pedalBounceBelongsToTheRun()
    {
        RecordedRun r = stepRun();
        r.pedalEvents.push_back({1.5, 1, 99, -1});
        const Result<LogAnalysis> res = analyzeLog(r, TestConditions{});
        QCOMPARE(res->runs.size(), std::size_t(1));
        QCOMPARE(res->warnings.size(), std::size_t(1));
        QCOMPARE(res->warnings.front().line, 99);
    }

    void presetVerdicts()
    {
        // 15 m/s step run judged as a passenger car: MFDD 8 >= 6.2 passes; t_r 0.2 s (threshold
        // 75 % of 6.2 = 4.65 reached a little after t = 1) <= 0.35 passes.
        const LimitPreset *p = LimitTable::builtin().find(QStringLiteral("passenger-unladen"));
        QVERIFY(p);
        QVERIFY(qAbs(p->minMfddMps2 - 6.2) < 1e-12);
        QVERIFY(qAbs(p->maxCoordinationTimeS - 0.35) < 1e-12);
        TestConditions c;
        c.preset = p;
        c.vehicleWidthM = 1.8;
        c.vehicleLengthM = 4.5;
        const BrakeRunResult r = analyzeLog(stepRun(), c)->runs.front();
        QCOMPARE(r.verdicts.size(), std::size_t(5));
        QCOMPARE(r.verdicts[0].status, CheckStatus::Pass); // braking
        QCOMPARE(r.verdicts[2].status, CheckStatus::Pass); // mfdd
        QCOMPARE(r.verdicts[3].status, CheckStatus::Pass); // lane: straight stop, d ~ 0
        QCOMPARE(r.overall, CheckStatus::Pass);
        // A prescribed t_r limit tighter than the run's fails it.
        LimitPreset strict = *p;
        strict.maxCoordinationTimeS = 0.1;
        c.preset = &strict;
        const BrakeRunResult s = analyzeLog(stepRun(), c)->runs.front();
        QCOMPARE(s.verdicts[4].status, CheckStatus::Fail);
        QCOMPARE(s.overall, CheckStatus::Fail);
    }
};

QTEST_GUILESS_MAIN(TestBrakeAnalysis)
#include "tst_brake_analysis.moc"
