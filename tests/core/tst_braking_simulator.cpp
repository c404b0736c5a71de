// SPDX-License-Identifier: GPL-3.0-or-later
// The simulator's truth against hand calculations, and the sampled epochs against the truth.
#include "core/sim/braking_simulator.h"

#include <GeographicLib/LocalCartesian.hpp>

#include <QtTest>

#include <cmath>
#include <numbers>

using namespace brakelab::core;
using namespace brakelab::core::sim;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Deterministic, noise-free straight-line configuration: every spread, yaw, slip, grade and
// ripple is zero, so the closed forms apply.
SimConfig exactConfig()
{
    SimConfig c;
    c.speedSpreadKmh = 0;
    c.deadTimeSpreadS = 0;
    c.fullDecelSpreadMps2 = 0;
    c.absRippleMps2 = 0;
    c.brakeYawRateDegS = 0;
    c.yawSpread = 0;
    c.slipAngleDeg = 0;
    c.preYawRateDegS = 0;
    c.randomSigns = false;
    c.gradePercent = 0;
    c.coastDecelMps2 = 0;
    c.rampShape = RampShape::Linear;
    c.sigmaHorizM = c.sigmaVertM = c.sigmaSpeedMps = c.sigmaHeadingDeg = 0;
    return c;
}

double wrappedDiffDeg(double a, double b)
{
    double d = std::fmod(a - b, 360.0);
    if (d > 180.0)
        d -= 360.0;
    if (d <= -180.0)
        d += 360.0;
    return d;
}

} // namespace

class TestBrakingSimulator : public QObject
{
    Q_OBJECT

private slots:
    void closedFormDistance_data();
    void closedFormDistance();
    void mfddEqualsFullDecel_data();
    void mfddEqualsFullDecel();
    void yawIsIntegralOfYawRate();
    void coordinationTimeOnLinearRamp();
    void stepHalvingConverges();
    void baselineAndOffsets();
    void laneDepartureFormula10();
    void samplingRateAndCount_data();
    void samplingRateAndCount();
    void noiseStatistics();
    void deterministicForSeed();
    void pedalTimeOffGrid();
    void headingWrapsThrough360();
    void courseOverGroundHeading();
    void multiRunContinuity();
    void geodeticRoundTrip();
    void faultInjection();
};

void TestBrakingSimulator::closedFormDistance_data()
{
    QTest::addColumn<double>("speedKmh");
    QTest::addColumn<double>("dead");
    QTest::addColumn<double>("rise");
    QTest::addColumn<double>("full");
    QTest::addColumn<double>("coast");
    QTest::addColumn<double>("grade");
    QTest::newRow("50 km/h") << 50.0 << 0.10 << 0.25 << 7.5 << 0.0 << 0.0;
    QTest::newRow("80 km/h slow ramp") << 80.0 << 0.20 << 0.60 << 6.0 << 0.0 << 0.0;
    QTest::newRow("30 km/h no dead") << 30.0 << 0.0 << 0.30 << 8.0 << 0.0 << 0.0;
    QTest::newRow("coast decel") << 50.0 << 0.12 << 0.30 << 7.0 << 0.15 << 0.0;
    QTest::newRow("grade 1 %") << 50.0 << 0.10 << 0.25 << 7.5 << 0.0 << 1.0;
}

void TestBrakingSimulator::closedFormDistance()
{
    QFETCH(double, speedKmh);
    QFETCH(double, dead);
    QFETCH(double, rise);
    QFETCH(double, full);
    QFETCH(double, coast);
    QFETCH(double, grade);
    SimConfig c = exactConfig();
    c.nominalSpeedKmh = speedKmh;
    c.deadTimeS = dead;
    c.riseTimeS = rise;
    c.fullDecelMps2 = full;
    c.coastDecelMps2 = coast;
    c.gradePercent = grade;
    const SimulatedSession s = simulate(c);
    QCOMPARE(s.truths.size(), size_t(1));
    const RunTruth &t = s.truths[0];
    // The coast lasts coastS plus a sub-epoch phase; with coast = 0 the speed is exactly nominal.
    const double v = t.vA0Mps;
    if (coast == 0.0)
        QVERIFY(std::abs(v - speedKmh / 3.6) < 1e-12);
    else
        QVERIFY(v < speedKmh / 3.6 && v > speedKmh / 3.6 - coast * 0.02);
    // Hand calculation: dead time at coast decel, linear ramp c -> F over T, then constant F.
    const double sDead = v * dead - 0.5 * coast * dead * dead;
    const double v1 = v - coast * dead;
    const double sRamp = v1 * rise - 0.5 * coast * rise * rise - (full - coast) * rise * rise / 6.0;
    const double v2 = v1 - coast * rise - (full - coast) * rise / 2.0;
    const double expectedHoriz = sDead + sRamp + v2 * v2 / (2.0 * full);
    const double expected = expectedHoriz * std::sqrt(1.0 + grade * grade / 1e4);
    QVERIFY2(std::abs(t.brakingDistanceM - expected) < 5e-4,
        qPrintable(QStringLiteral("S %1 expected %2")
                       .arg(t.brakingDistanceM, 0, 'f', 6)
                       .arg(expected, 0, 'f', 6)));
    // Stop time: dead + rise + v2 / F.
    QVERIFY(std::abs(t.stopTimeS - t.pedalTimeS - (dead + rise + v2 / full)) < 1e-6);
    // The integrated position agrees with the path length (straight line, no grade in plan).
    const double chord = std::hypot(t.eastStopM - t.eastA0M, t.northStopM - t.northA0M);
    QVERIFY(std::abs(chord - expectedHoriz) < 5e-4);
    QVERIFY(std::abs((t.upStopM - t.upA0M) - grade / 100.0 * expectedHoriz) < 1e-6);
}

void TestBrakingSimulator::mfddEqualsFullDecel_data()
{
    QTest::addColumn<int>("shape");
    QTest::addColumn<double>("coast");
    QTest::newRow("linear") << int(RampShape::Linear) << 0.0;
    QTest::newRow("raised cosine") << int(RampShape::RaisedCosine) << 0.0;
    QTest::newRow("raised cosine, coast decel") << int(RampShape::RaisedCosine) << 0.2;
}

void TestBrakingSimulator::mfddEqualsFullDecel()
{
    QFETCH(int, shape);
    QFETCH(double, coast);
    SimConfig c = exactConfig();
    c.rampShape = RampShape(shape);
    c.coastDecelMps2 = coast;
    c.fullDecelMps2 = 6.8;
    c.gradePercent = 0.8; // MFDD uses the horizontal distance: unaffected
    const RunTruth t = simulate(c).truths[0];
    const TruthState rampEnd = simulate(c).trajectory->stateAt(t.rampEndTimeS);
    QVERIFY(rampEnd.speedMps > 0.8 * t.vA0Mps); // precondition: fully developed before vb
    QVERIFY2(std::abs(t.mfddMps2 - 6.8) < 1e-9, qPrintable(QString::number(t.mfddMps2, 'g', 15)));
    // The crossings are exact: true speeds there are 0.8 and 0.1 vA0.
    // (absolute GPS seconds resolve 0.24 us: 2 um/s of speed at 7 m/s^2)
    QVERIFY(std::abs(t.trajectory->stateAt(t.vbTimeS).speedMps - 0.8 * t.vA0Mps) < 1e-5);
    QVERIFY(std::abs(t.trajectory->stateAt(t.veTimeS).speedMps - 0.1 * t.vA0Mps) < 1e-5);
    QVERIFY(t.vbTimeS < t.veTimeS && t.veTimeS < t.stopTimeS);
}

void TestBrakingSimulator::yawIsIntegralOfYawRate()
{
    for (const RampShape shape : { RampShape::Linear, RampShape::RaisedCosine }) {
        SimConfig c = exactConfig();
        c.rampShape = shape;
        c.brakeYawRateDegS = 1.3;
        c.preYawRateDegS = 0.05;
        c.initialHeadingDeg = 120.0;
        const RunTruth t = simulate(c).truths[0];
        // Yaw rate = pre + brake * r(t) until the stop; both ramp shapes integrate to T/2.
        const double rise = c.riseTimeS;
        const double expected = 0.05 * (t.stopTimeS - t.pedalTimeS)
            + 1.3 * (rise / 2.0 + (t.stopTimeS - t.rampEndTimeS));
        QVERIFY2(std::abs(t.yawDeg - expected) < 1e-6,
            qPrintable(QStringLiteral("yaw %1 expected %2").arg(t.yawDeg).arg(expected)));
        QVERIFY(t.yawDeg > 0.0); // clockwise positive like the heading
        QVERIFY(std::abs(t.headingStopDeg - t.headingA0Deg - expected) < 1e-6);
        // Heading at the pedal: initial + pre * (pedal - start).
        QVERIFY(std::abs(t.headingA0Deg - (120.0 + 0.05 * t.pedalRelativeS)) < 1e-9);
        QVERIFY(std::abs(t.pedalTimeS - c.startGpsTimeS - t.pedalRelativeS) < 1e-6);
    }
}

void TestBrakingSimulator::coordinationTimeOnLinearRamp()
{
    SimConfig c = exactConfig();
    c.deadTimeS = 0.12;
    c.riseTimeS = 0.4;
    c.fullDecelMps2 = 8.0;
    RunTruth t = simulate(c).truths[0];
    const double thr = 0.75 * 6.0;
    QVERIFY(std::abs(t.coordinationTimeS(thr) - (0.12 + 0.4 * thr / 8.0)) < 1e-8);
    QVERIFY(std::abs(t.coordinationTimeS(8.0) - 0.52) < 1e-6);
    QVERIFY(std::isnan(t.coordinationTimeS(8.5))); // never reached without ripple
    // With a coast deceleration the ramp starts from c: t = dead + T (thr - c) / (F - c).
    c.coastDecelMps2 = 0.2;
    t = simulate(c).truths[0];
    QVERIFY(std::abs(t.coordinationTimeS(thr) - (0.12 + 0.4 * (thr - 0.2) / 7.8)) < 1e-8);
    QCOMPARE(t.coordinationTimeS(0.1), 0.0); // already reached at the pedal
    // ABS ripple lets the decel exceed full: F + R sin(w u) = F + R/2 at u = 1/(12 f).
    c.coastDecelMps2 = 0.0;
    c.absRippleMps2 = 0.6;
    c.absRippleHz = 10.0;
    c.absRippleRandomOnset = false;
    t = simulate(c).truths[0];
    QVERIFY(std::abs(t.coordinationTimeS(8.3) - (0.52 + 1.0 / 120.0)) < 1e-8);
    // With a random onset u0 within the first period, the same crossing comes u0 later.
    c.absRippleRandomOnset = true;
    t = simulate(c).truths[0];
    const double delay = t.coordinationTimeS(8.3) - (0.52 + 1.0 / 120.0);
    QVERIFY2(delay >= -1e-8 && delay < 0.1 + 1e-8, qPrintable(QString::number(delay)));
}

void TestBrakingSimulator::stepHalvingConverges()
{
    SimConfig c; // full model: ripple, yaw, slip, grade, raised cosine
    c.brakeYawRateDegS = 3.0;
    c.slipAngleDeg = 1.0;
    c.truthStepS = 2e-3;
    const SimulatedSession coarse = simulate(c);
    c.truthStepS = 1e-3;
    const SimulatedSession fine = simulate(c);
    const RunTruth &a = coarse.truths[0];
    const RunTruth &b = fine.truths[0];
    QVERIFY(std::abs(a.brakingDistanceM - b.brakingDistanceM) < 1e-4);
    QVERIFY(std::hypot(a.eastStopM - b.eastStopM, a.northStopM - b.northStopM) < 1e-4);
    QVERIFY(std::abs(a.stopOffsetM - b.stopOffsetM) < 1e-4);
    QVERIFY(std::abs(a.mfddMps2 - b.mfddMps2) < 1e-9);
    // Independent check: the 3-D chord length of the integrated positions on a 0.1 ms grid
    // equals the closed-form path length.
    double chord = 0.0;
    TruthState prev = b.trajectory->stateAtRelative(b.pedalRelativeS);
    const double span = b.stopRelativeS - b.pedalRelativeS;
    const int n = int(std::ceil(span / 1e-4));
    for (int i = 1; i <= n; ++i) {
        const TruthState st = b.trajectory->stateAtRelative(b.pedalRelativeS + span * i / n);
        chord += std::sqrt(std::pow(st.eastM - prev.eastM, 2) + std::pow(st.northM - prev.northM, 2)
            + std::pow(st.upM - prev.upM, 2));
        prev = st;
    }
    QVERIFY2(std::abs(chord - b.brakingDistanceM) < 1e-4,
        qPrintable(QStringLiteral("chord %1 S %2")
                       .arg(chord, 0, 'f', 6)
                       .arg(b.brakingDistanceM, 0, 'f', 6)));
}

void TestBrakingSimulator::baselineAndOffsets()
{
    // Straight run: baseline along the initial heading, no offset.
    SimConfig c = exactConfig();
    c.initialHeadingDeg = 37.0;
    RunTruth t = simulate(c).truths[0];
    QVERIFY(std::abs(t.baselineDirE - std::sin(37.0 * kDeg)) < 1e-9);
    QVERIFY(std::abs(t.baselineDirN - std::cos(37.0 * kDeg)) < 1e-9);
    QVERIFY(t.stopOffsetM < 1e-6);
    QVERIFY(t.lateralDeviationM < 1e-6);
    // Baseline centroid is the middle of the last 1.5 s (constant speed): 0.75 s before t_a0.
    QVERIFY(
        std::abs(std::hypot(t.baselineE - t.eastA0M, t.baselineN - t.northA0M) - 0.75 * t.vA0Mps)
        < 1e-6);

    // Clockwise (right) yaw during braking: the stop lies right of the baseline, signed < 0.
    c.brakeYawRateDegS = 2.0;
    t = simulate(c).truths[0];
    QVERIFY(t.stopOffsetSignedM < -0.01);
    QCOMPARE(t.stopOffsetM, -t.stopOffsetSignedM);
    QVERIFY(t.lateralDeviationM >= t.stopOffsetM - 1e-12);
    // Hand check, small-angle: offset = integral of v * psi over the braking, psi in rad.
    double offset = 0.0;
    const double h = 1e-4;
    for (double tt = t.pedalRelativeS; tt < t.stopRelativeS; tt += h) {
        const TruthState st = t.trajectory->stateAtRelative(tt + h / 2);
        offset += st.speedMps * std::sin((st.courseDeg - c.initialHeadingDeg) * kDeg) * h;
    }
    QVERIFY2(std::abs(offset - t.stopOffsetM) < 1e-4,
        qPrintable(QStringLiteral("%1 vs %2").arg(offset).arg(t.stopOffsetM)));

    // Counter-clockwise yaw: left, positive.
    c.brakeYawRateDegS = -2.0;
    t = simulate(c).truths[0];
    QVERIFY(t.stopOffsetSignedM > 0.01);
}

void TestBrakingSimulator::laneDepartureFormula10()
{
    RunTruth t;
    t.stopOffsetM = 0.30;
    t.yawDeg = -4.0;
    // 0.30 + 0.9 cos 4 + 2.3 sin 4 - 1.75
    const double expected = 0.30 + 0.9 * std::cos(4 * kDeg) + 2.3 * std::sin(4 * kDeg) - 1.75;
    QVERIFY(std::abs(t.laneDepartureM(1.8, 4.6, 3.5) - expected) < 1e-12);
    QVERIFY(std::abs(expected - (-0.391752)) < 1e-6); // by hand: 0.3 + 0.897808 + 0.160440 - 1.75
}

void TestBrakingSimulator::samplingRateAndCount_data()
{
    QTest::addColumn<double>("rate");
    QTest::newRow("20 Hz") << 20.0;
    QTest::newRow("50 Hz") << 50.0;
    QTest::newRow("100 Hz") << 100.0;
}

void TestBrakingSimulator::samplingRateAndCount()
{
    QFETCH(double, rate);
    SimConfig c = exactConfig();
    c.rateHz = rate;
    c.runs = 2;
    const SimulatedSession s = simulate(c);
    const auto &ep = s.run.epochs;
    QVERIFY(ep.size() > 10);
    QCOMPARE(ep.front().timeS, c.startGpsTimeS);
    for (size_t i = 1; i < ep.size(); ++i)
        QVERIFY(std::abs(ep[i].timeS - ep[i - 1].timeS - 1.0 / rate) < 1e-6);
    // Session end = last stop + standstill; epochs fill [start, end] on the grid.
    const double end = s.truths.back().stopTimeS + c.standstillS;
    QVERIFY(std::abs(s.endTimeS - end) < 1e-6);
    const size_t expected = size_t(std::floor((end - c.startGpsTimeS) * rate)) + 1;
    QCOMPARE(ep.size(), expected);
    QVERIFY(ep.back().timeS <= s.endTimeS + 1e-6);
    QCOMPARE(s.run.pedalEvents.size(), size_t(2));
    QCOMPARE(s.run.format, QStringLiteral("sim"));
    QVERIFY(s.run.absoluteTime);
    QVERIFY(s.run.origin.valid());
    for (const GnssEpoch &e : ep) {
        QCOMPARE(e.fixQuality, qint8(fix::kRtkFixed));
        QCOMPARE(e.satellites, qint16(24));
        QCOMPARE(e.headingSource, HeadingSource::DualAntenna);
    }
}

void TestBrakingSimulator::noiseStatistics()
{
    SimConfig c;
    c.runs = 3;
    c.sigmaHorizM = 0.01;
    c.sigmaVertM = 0.02;
    c.sigmaSpeedMps = 0.03;
    c.sigmaHeadingDeg = 0.1;
    const SimulatedSession s = simulate(c);
    std::array<double, 5> sum {}, sum2 {};
    int n = 0, nSpeed = 0;
    double sumV = 0, sumV2 = 0;
    for (const GnssEpoch &e : s.run.epochs) {
        const TruthState st = s.trajectory->stateAt(e.timeS);
        const std::array<double, 5> d { e.eastM - st.eastM, e.northM - st.northM, e.upM - st.upM,
            wrappedDiffDeg(e.headingDeg, st.headingDeg), 0.0 };
        for (size_t k = 0; k < 4; ++k) {
            sum[k] += d[k];
            sum2[k] += d[k] * d[k];
        }
        ++n;
        if (st.speedMps > 1.0) { // away from the clamp at 0
            sumV += e.speedMps - st.speedMps;
            sumV2 += std::pow(e.speedMps - st.speedMps, 2);
            ++nSpeed;
        }
    }
    QVERIFY(n > 2000 && nSpeed > 1000);
    const std::array<double, 4> sigma { 0.01, 0.01, 0.02, 0.1 };
    for (size_t k = 0; k < 4; ++k) {
        const double mean = sum[k] / n;
        const double sd = std::sqrt(sum2[k] / n - mean * mean);
        QVERIFY2(std::abs(sd / sigma[k] - 1.0) < 0.10,
            qPrintable(QStringLiteral("axis %1 sd %2").arg(k).arg(sd)));
        QVERIFY(std::abs(mean) < 4.0 * sigma[k] / std::sqrt(double(n)));
    }
    const double meanV = sumV / nSpeed;
    const double sdV = std::sqrt(sumV2 / nSpeed - meanV * meanV);
    QVERIFY2(std::abs(sdV / 0.03 - 1.0) < 0.10, qPrintable(QString::number(sdV)));
    for (const GnssEpoch &e : s.run.epochs)
        QVERIFY(e.speedMps >= 0.0);
}

void TestBrakingSimulator::deterministicForSeed()
{
    SimConfig c;
    c.runs = 2;
    const SimulatedSession a = simulate(c);
    const SimulatedSession b = simulate(c);
    QCOMPARE(a.run.epochs.size(), b.run.epochs.size());
    for (size_t i = 0; i < a.run.epochs.size(); ++i) {
        QCOMPARE(a.run.epochs[i].eastM, b.run.epochs[i].eastM);
        QCOMPARE(a.run.epochs[i].headingDeg, b.run.epochs[i].headingDeg);
        QCOMPARE(a.run.epochs[i].speedMps, b.run.epochs[i].speedMps);
    }
    QCOMPARE(a.truths[1].brakingDistanceM, b.truths[1].brakingDistanceM);
    c.seed = 2;
    const SimulatedSession d = simulate(c);
    QVERIFY(d.truths[0].vA0Mps != a.truths[0].vA0Mps);
    QVERIFY(d.run.epochs[0].eastM != a.run.epochs[0].eastM);
    // The per-run draws do not depend on the epoch rate (separate noise stream).
    c.seed = 1;
    c.rateHz = 20;
    const SimulatedSession e = simulate(c);
    QCOMPARE(e.truths[0].fullDecelMps2, a.truths[0].fullDecelMps2);
}

void TestBrakingSimulator::pedalTimeOffGrid()
{
    for (const double rate : { 20.0, 50.0, 100.0 }) {
        for (quint64 seed = 1; seed <= 5; ++seed) {
            SimConfig c;
            c.rateHz = rate;
            c.seed = seed;
            c.runs = 2;
            const SimulatedSession s = simulate(c);
            QCOMPARE(s.run.pedalEvents.size(), s.truths.size());
            for (size_t r = 0; r < s.truths.size(); ++r) {
                const double k = (s.truths[r].pedalTimeS - c.startGpsTimeS) * rate;
                const double frac = k - std::floor(k);
                QVERIFY2(frac > 0.05 && frac < 0.95, qPrintable(QString::number(frac)));
                QCOMPARE(s.run.pedalEvents[r].timeS, s.truths[r].pedalTimeS);
                QCOMPARE(s.run.pedalEvents[r].channel, 1);
                // At least 1.5 s of steady coasting recorded before the pedal (clause 6.3.4).
                const TruthState before = s.trajectory->stateAt(s.truths[r].pedalTimeS - 1.5);
                QVERIFY(std::abs(before.decelMps2 - c.coastDecelMps2) < 1e-12);
            }
        }
    }
}

void TestBrakingSimulator::headingWrapsThrough360()
{
    // Crossing 360 -> 0 clockwise while coasting.
    SimConfig c = exactConfig();
    c.initialHeadingDeg = 359.8;
    c.preYawRateDegS = 0.2;
    c.brakeYawRateDegS = 1.0;
    c.sigmaHeadingDeg = 0.05;
    SimulatedSession s = simulate(c);
    bool sawWrap = false;
    for (size_t i = 0; i < s.run.epochs.size(); ++i) {
        const GnssEpoch &e = s.run.epochs[i];
        QVERIFY(e.headingDeg >= 0.0 && e.headingDeg < 360.0);
        QVERIFY(std::abs(wrappedDiffDeg(e.headingDeg, s.trajectory->stateAt(e.timeS).headingDeg))
            < 0.5);
        if (i > 0 && s.run.epochs[i - 1].headingDeg > 359.0 && e.headingDeg < 1.0)
            sawWrap = true;
    }
    QVERIFY(sawWrap);
    RunTruth t = s.truths[0];
    QVERIFY(t.headingA0Deg < 5.0); // wrapped past 0 before the pedal
    const double expected = 0.2 * (t.stopTimeS - t.pedalTimeS)
        + 1.0 * (c.riseTimeS / 2 + t.stopTimeS - t.rampEndTimeS);
    QVERIFY(std::abs(t.yawDeg - expected) < 1e-6);

    // Counter-clockwise through 0 during braking: formula (9) gives a negative yaw.
    c.initialHeadingDeg = 0.3;
    c.preYawRateDegS = 0.0;
    c.brakeYawRateDegS = -2.0;
    s = simulate(c);
    t = s.truths[0];
    QVERIFY(std::abs(t.headingA0Deg - 0.3) < 1e-9);
    QVERIFY(t.headingStopDeg > 350.0);
    const double expectedNeg = -2.0 * (c.riseTimeS / 2 + t.stopTimeS - t.rampEndTimeS);
    QVERIFY(std::abs(t.yawDeg - expectedNeg) < 1e-6);
    QCOMPARE(yawFormula9Deg(350.0, 10.0), 20.0);
    QCOMPARE(yawFormula9Deg(10.0, 350.0), -20.0);
    QCOMPARE(yawFormula9Deg(10.0, 20.0), 10.0);
    QCOMPARE(wrapDeg360(-0.0), 0.0);
    QCOMPARE(wrapDeg360(-1e-17), 0.0);
    QCOMPARE(wrapDeg360(720.5), 0.5);
}

void TestBrakingSimulator::courseOverGroundHeading()
{
    SimConfig c;
    c.dualAntennaHeading = false;
    c.initialHeadingDeg = 200.0;
    c.slipAngleDeg = 2.0;
    c.randomSigns = false;
    const SimulatedSession s = simulate(c);
    int nan = 0, valid = 0, nSlip = 0;
    double slipSum = 0.0;
    for (const GnssEpoch &e : s.run.epochs) {
        QCOMPARE(e.headingSource, HeadingSource::CourseOverGround);
        const TruthState st = s.trajectory->stateAt(e.timeS);
        if (st.speedMps < 0.3) {
            QVERIFY(std::isnan(e.headingDeg));
            ++nan;
        } else if (st.speedMps > 3.0) {
            // The course, not the body heading (they differ by the slip while braking); the
            // cross-track velocity noise gives sigma = atan(sigmaSpeed / v).
            const double tol = 5.0 * std::atan(c.sigmaSpeedMps / st.speedMps) / kDeg;
            QVERIFY(std::abs(wrappedDiffDeg(e.headingDeg, st.courseDeg)) < tol);
            ++valid;
            if (st.decelMps2 > 5.0) { // fully braking: the slip is 2 degrees
                slipSum += wrappedDiffDeg(e.headingDeg, st.headingDeg);
                ++nSlip;
            }
        }
    }
    QVERIFY(nan > 100 && valid > 100 && nSlip > 50);
    QVERIFY2(std::abs(slipSum / nSlip - 2.0) < 0.15, qPrintable(QString::number(slipSum / nSlip)));
}

void TestBrakingSimulator::multiRunContinuity()
{
    SimConfig c;
    c.runs = 3;
    c.sigmaHorizM = c.sigmaVertM = 0;
    const SimulatedSession s = simulate(c);
    QCOMPARE(s.truths.size(), size_t(3));
    QCOMPARE(s.run.pedalEvents.size(), size_t(3));
    const double vMax = (c.nominalSpeedKmh + c.speedSpreadKmh) / 3.6 + c.coastDecelMps2 * 4.0;
    const auto &ep = s.run.epochs;
    for (size_t i = 1; i < ep.size(); ++i) {
        const double step
            = std::hypot(ep[i].eastM - ep[i - 1].eastM, ep[i].northM - ep[i - 1].northM);
        QVERIFY2(step <= vMax / c.rateHz + 1e-9, qPrintable(QString::number(step)));
    }
    // The truth is continuous at every phase boundary.
    for (const auto &p : s.trajectory->pieces()) {
        const TruthState a = s.trajectory->stateAtRelative(p.t0 - 1e-9);
        const TruthState b = s.trajectory->stateAtRelative(p.t0 + 1e-9);
        QVERIFY(std::hypot(a.eastM - b.eastM, a.northM - b.northM) < 1e-6);
        QVERIFY(std::abs(a.speedMps - b.speedMps) < 1e-6);
        QVERIFY(std::abs(a.headingDeg - b.headingDeg) < 1e-6);
    }
    for (size_t r = 1; r < s.truths.size(); ++r) {
        const RunTruth &prev = s.truths[r - 1];
        const RunTruth &cur = s.truths[r];
        // Standing still between the runs, then driving on: the next pedal is ahead.
        const TruthState still = s.trajectory->stateAt(prev.stopTimeS + 0.5 * c.standstillS);
        QCOMPARE(still.speedMps, 0.0);
        QVERIFY(std::abs(still.eastM - prev.eastStopM) < 1e-9);
        const double ahead = (cur.eastA0M - prev.eastStopM) * cur.baselineDirE
            + (cur.northA0M - prev.northStopM) * cur.baselineDirN;
        QVERIFY(ahead > 20.0);
        QVERIFY(std::abs(cur.vA0Mps * 3.6 - c.nominalSpeedKmh) < c.speedSpreadKmh + 0.1);
        QVERIFY(cur.pedalTimeS - prev.stopTimeS > c.standstillS + c.coastS);
    }
}

void TestBrakingSimulator::geodeticRoundTrip()
{
    SimConfig c;
    c.origin = GeodeticOrigin { 39.9, 116.4, 48.0 };
    const SimulatedSession s = simulate(c);
    GeographicLib::LocalCartesian local(39.9, 116.4, 48.0);
    double worst = 0.0;
    for (const GnssEpoch &e : s.run.epochs) {
        QVERIFY(std::isfinite(e.latDeg) && std::isfinite(e.lonDeg) && std::isfinite(e.heightM));
        double x, y, z;
        local.Forward(e.latDeg, e.lonDeg, e.heightM, x, y, z);
        worst = std::max(worst,
            std::sqrt(
                std::pow(x - e.eastM, 2) + std::pow(y - e.northM, 2) + std::pow(z - e.upM, 2)));
    }
    QVERIFY2(worst < 1e-3, qPrintable(QString::number(worst)));
    // Plausibility: 100 m north is about 100 / 111 km of latitude.
    QVERIFY(std::abs(s.run.epochs[0].latDeg - 39.9) < 0.01);
}

void TestBrakingSimulator::faultInjection()
{
    SimConfig c;
    c.runs = 2;
    c.floatWindows = { SimWindow { 0, -0.5, 0.3 } };
    c.dropoutWindows = { SimWindow { 1, 0.2, 0.45 } };
    c.missingPedalRuns = { 0 };
    const SimulatedSession s = simulate(c);
    QCOMPARE(s.run.pedalEvents.size(), size_t(1));
    QCOMPARE(s.run.pedalEvents[0].timeS, s.truths[1].pedalTimeS);
    int floats = 0;
    double maxGap = 0.0;
    for (size_t i = 0; i < s.run.epochs.size(); ++i) {
        const GnssEpoch &e = s.run.epochs[i];
        const double rel0 = e.timeS - s.truths[0].pedalTimeS;
        const bool inFloat = rel0 >= -0.5 && rel0 <= 0.3;
        QCOMPARE(e.fixQuality, qint8(inFloat ? fix::kRtkFloat : fix::kRtkFixed));
        floats += inFloat;
        const double rel1 = e.timeS - s.truths[1].pedalTimeS;
        QVERIFY(!(rel1 >= 0.2 && rel1 <= 0.45));
        if (i > 0)
            maxGap = std::max(maxGap, e.timeS - s.run.epochs[i - 1].timeS);
    }
    QCOMPARE(floats, 80);
    QVERIFY(maxGap > 0.25 && maxGap < 0.27);
}

QTEST_GUILESS_MAIN(TestBrakingSimulator)
#include "tst_braking_simulator.moc"
