// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// A simulated session read back from a receiver format, evaluated against its truth: the
// accuracy goals of docs/accuracy.md, checked the same way for every format's decoder test.

#include "core/analysis/brake_analysis.h"
#include "core/sim/braking_simulator.h"

#include <QtTest>

#include <cmath>

namespace brakelab::test {

/// Evaluates `run` (the session `s` written in some format and decoded) and checks the RMS
/// goals of docs/accuracy.md: S 1.0 cm, v_a0 0.03 km/h, MFDD 0.03 m/s², t_r 10 ms, yaw 0.05°;
/// every run valid and its pedal time within 1 µs of the truth. QVERIFY failures return from
/// here and fail the calling test.
inline void verifyAccuracyGoals(const core::RecordedRun &run, const core::sim::SimulatedSession &s)
{
    using namespace brakelab::core;
    TestConditions cond;
    cond.mfddSpecMps2 = 6.2;
    cond.nominalSpeedMps = 50 / 3.6;
    cond.vehicleLengthM = 4.6;
    cond.vehicleWidthM = 1.8;
    cond.laneWidthM = 2.5;
    const Result<LogAnalysis> a = analyzeLog(run, cond);
    QVERIFY(a.ok());
    QCOMPARE(a->runs.size(), s.truths.size());
    double s2 = 0, v2 = 0, m2 = 0, t2 = 0, y2 = 0;
    for (std::size_t i = 0; i < s.truths.size(); ++i) {
        const sim::RunTruth &t = s.truths[i];
        const BrakeRunResult &r = a->runs[i];
        QVERIFY2(r.valid, qPrintable(r.notes.join(u';')));
        QVERIFY(std::abs(r.pedalTimeS - t.pedalTimeS) < 1e-6);
        s2 += std::pow(r.brakingDistanceM - t.brakingDistanceM, 2);
        v2 += std::pow((r.vA0Mps - t.vA0Mps) * 3.6, 2);
        m2 += std::pow(r.mfddMps2 - t.mfddMps2, 2);
        t2 += std::pow(r.coordinationTimeS - t.coordinationTimeS(0.75 * cond.mfddSpecMps2), 2);
        y2 += std::pow(r.yawDeg - t.yawDeg, 2);
    }
    const double n = double(s.truths.size());
    qInfo("RMS: S %.2f cm, v_a0 %.3f km/h, MFDD %.3f m/s2, t_r %.1f ms, yaw %.3f deg",
          100 * std::sqrt(s2 / n), std::sqrt(v2 / n), std::sqrt(m2 / n), 1000 * std::sqrt(t2 / n),
          std::sqrt(y2 / n));
    QVERIFY(std::sqrt(s2 / n) <= 0.010);
    QVERIFY(std::sqrt(v2 / n) <= 0.03);
    QVERIFY(std::sqrt(m2 / n) <= 0.03);
    QVERIFY(std::sqrt(t2 / n) <= 0.010);
    QVERIFY(std::sqrt(y2 / n) <= 0.05);
}

} // namespace brakelab::test
