// SPDX-License-Identifier: GPL-3.0-or-later
// The test conditions of GB/T 44415-2024 clauses 5-6 and ISO 15037-2 that the data or the operator
// supply: road slope (5.2.2), ISO 15037-2 6.2.2 in full, the main antenna off the vehicle centre
// (6.2.3), the deviations list (ISO 15037-2 5.1) and the size of the correction to the nominal
// speed (7.5). Truth from the simulator (core/sim, independent of core/analysis) or by hand.
#include "core/analysis/brake_analysis.h"
#include "core/analysis/result_json.h"
#include "core/report/inspection_record.h"
#include "core/report/session.h"
#include "core/sim/braking_simulator.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QtTest>

#include <cmath>
#include <numbers>

using namespace brakelab::core;

namespace {

constexpr double kKmh = 1.0 / 3.6;

const CheckResult *findCheck(const BrakeRunResult &r, const QString &id)
{
    for (const CheckResult &c : r.checks)
        if (c.id == id)
            return &c;
    return nullptr;
}

QStringList deviationCodes(const BrakeRunResult &r)
{
    QStringList out;
    for (const Deviation &d : r.deviations)
        out << d.code;
    return out;
}

LogAnalysis analyze(const RecordedRun &log, const TestConditions &cond = {})
{
    Result<LogAnalysis> a = analyzeLog(log, cond);
    if (!a)
        qFatal("analysis failed: %s", qPrintable(a.error().toString()));
    return std::move(a).value();
}

sim::SimConfig quietConfig(double rateHz = 50.0, int runs = 2)
{
    sim::SimConfig c;
    c.rateHz = rateHz;
    c.runs = runs;
    c.seed = 77;
    return c;
}

} // namespace

class TestTestConditions : public QObject
{
    Q_OBJECT

private slots:
    void roadSlopePassAndFail_data();
    void roadSlopePassAndFail();
    void roadSlopeShortTrack();
    void steadinessOverAShortWindowSaysSo();
    void yawRateStdDev();
    void speedHalves();
    void antennaAtCentreChangesNothing();
    void antennaLeverArmAgainstCentreTruth();
    void leverArmWithoutHeading();
    void deviationsFloatAndCourseOverGround();
    void deviationsEnvironmentAndLimits();
    void environmentOutOfRangeMakesRunInvalid();
    void distanceCorrection();
    void distanceLimitOnlyAtThePresetSpeed();
    void annexRoundTripMetaAndSession();
    void annexRejectsBadValues();
};

void TestTestConditions::roadSlopePassAndFail_data()
{
    QTest::addColumn<double>("gradePercent");
    QTest::addColumn<double>("rateHz");
    QTest::addColumn<bool>("pass");
    QTest::newRow("1.6 % uphill, 50 Hz") << 1.6 << 50.0 << false;
    QTest::newRow("1.6 % downhill, 20 Hz") << -1.6 << 20.0 << false;
    QTest::newRow("0.4 %, 100 Hz") << 0.4 << 100.0 << true;
    QTest::newRow("0.4 % downhill, 20 Hz") << -0.4 << 20.0 << true;
    QTest::newRow("level") << 0.0 << 50.0 << true;
}

void TestTestConditions::roadSlopePassAndFail()
{
    QFETCH(double, gradePercent);
    QFETCH(double, rateHz);
    QFETCH(bool, pass);
    sim::SimConfig c = quietConfig(rateHz, 3);
    c.gradePercent = gradePercent;
    c.coastS = 5.0; // > 50 m of approach at 50 km/h
    const sim::SimulatedSession s = sim::simulate(c);
    const LogAnalysis a = analyze(s.run);
    QCOMPARE(int(a.runs.size()), 3);
    for (const BrakeRunResult &r : a.runs) {
        const CheckResult *chk = findCheck(r, QStringLiteral("road_slope"));
        QVERIFY(chk);
        QCOMPARE(chk->clause, QStringLiteral("GB/T 44415-2024 5.2.2"));
        QCOMPARE(chk->unit, QStringLiteral("ratio"));
        QCOMPARE(chk->limit, 0.010);
        // The simulator's grade is dUp/ds = grade/100 along the horizontal path.
        QVERIFY2(std::abs(chk->measured - std::abs(gradePercent) / 100.0) <= 0.001,
                 qPrintable(QStringLiteral("measured %1").arg(chk->measured)));
        QVERIFY(r.roadSlopeTrackM >= 50.0);
        QCOMPARE(chk->status, pass ? CheckStatus::Pass : CheckStatus::Fail);
        QCOMPARE(r.valid, pass);
        if (gradePercent != 0.0)
            QCOMPARE(r.roadSlopeSigned > 0, gradePercent > 0);
        if (!pass) {
            QCOMPARE(chk->reason.code, NoteCode::RoadSlopeTooSteep);
            QVERIFY(deviationCodes(r).contains(QStringLiteral("check_failed")));
        }
        // The grade also appears in the JSON detail.
        const QJsonObject j = runToJson(r);
        QCOMPARE(j[QLatin1String("detail")][QLatin1String("road_slope")].toDouble(), r.roadSlope);
    }
}

void TestTestConditions::roadSlopeShortTrack()
{
    // 20 km/h with 2 s of coasting: about 11 m before the pedal and 2 m of braking, well under
    // 50 m. The grade is judged over what there is, and the detail says so.
    sim::SimConfig c = quietConfig(50.0, 1);
    c.nominalSpeedKmh = 20.0;
    c.speedSpreadKmh = 0.0;
    c.coastS = 2.0;
    c.gradePercent = 0.8;
    const LogAnalysis a = analyze(sim::simulate(c).run);
    const BrakeRunResult &r = a.runs.front();
    const CheckResult *chk = findCheck(r, QStringLiteral("road_slope"));
    QVERIFY(chk);
    QVERIFY(r.roadSlopeTrackM < 50.0);
    QCOMPARE(chk->status, CheckStatus::Pass);
    QCOMPARE(chk->reason.code, NoteCode::RoadSlopeShortTrack);
    QCOMPARE(chk->reason.values[0], r.roadSlopeTrackM);
    QVERIFY(chk->detail.contains(QLatin1String("judged over that length")));
    QVERIFY(std::abs(chk->measured - 0.008) <= 0.001);

    // The same short track on a steep road fails and names the length judged.
    c.gradePercent = 2.0;
    const LogAnalysis b = analyze(sim::simulate(c).run);
    const CheckResult *steep = findCheck(b.runs.front(), QStringLiteral("road_slope"));
    QCOMPARE(steep->status, CheckStatus::Fail);
    QCOMPARE(steep->reason.code, NoteCode::RoadSlopeTooSteep);
    QCOMPARE(steep->reason.values[1], b.runs.front().roadSlopeTrackM);
}

void TestTestConditions::steadinessOverAShortWindowSaysSo()
{
    // The log starts 0.8 s before the pedal (6.3.4 asks for 1.5 s of straight, steady driving):
    // pre_pedal_duration fails, and a steadiness check that passes on those 0.8 s says that it
    // was judged over them, not over the window.
    sim::SimConfig c = quietConfig(50.0, 1);
    c.coastS = 0.8;
    const LogAnalysis a = analyze(sim::simulate(c).run);
    const BrakeRunResult &r = a.runs.front();
    const CheckResult *pre = findCheck(r, QStringLiteral("pre_pedal_duration"));
    QVERIFY(pre);
    QCOMPARE(pre->status, CheckStatus::Fail);
    QVERIFY2(pre->measured > 0.5 && pre->measured < 1.0, qPrintable(QString::number(pre->measured)));
    QVERIFY(!r.valid);
    for (const char *id : {"longitudinal_accel", "yaw_rate", "speed_steadiness"}) {
        const CheckResult *chk = findCheck(r, QLatin1String(id));
        QVERIFY2(chk, id);
        QCOMPARE(chk->status, CheckStatus::Pass);
        QCOMPARE(chk->reason.code, NoteCode::SteadyWindowShort);
        QCOMPARE(chk->reason.values[0], pre->measured);
        QCOMPARE(chk->reason.values[1], 1.5);
        QVERIFY2(chk->detail.contains(QLatin1String("not over 1.5 s")), qPrintable(chk->detail));
    }

    // With the whole window recorded, no such note.
    c.coastS = 3.0;
    const LogAnalysis full = analyze(sim::simulate(c).run);
    for (const char *id : {"longitudinal_accel", "yaw_rate", "speed_steadiness"}) {
        const CheckResult *chk = findCheck(full.runs.front(), QLatin1String(id));
        QVERIFY2(chk, id);
        QCOMPARE(chk->status, CheckStatus::Pass);
        QVERIFY2(chk->reason.isEmpty(), id);
    }
}

void TestTestConditions::yawRateStdDev()
{
    // Noise-free run with no yaw before the pedal; then a heading oscillation of one full period
    // over the 1.5 s window: psi = A sin(2 pi t / 1.5 s), so the yaw rate is 2 pi A / 1.5 cos(..)
    // and its standard deviation over the period is 2 pi A / (1.5 sqrt 2) = 2.962 A per second.
    sim::SimConfig c = quietConfig(100.0, 1);
    c.sigmaHorizM = c.sigmaVertM = c.sigmaSpeedMps = c.sigmaHeadingDeg = 0;
    c.preYawRateDegS = 0.0;
    const sim::SimulatedSession s = sim::simulate(c);
    const double tA0 = s.run.pedalEvents.front().timeS;
    for (double amplitude : {0.10, 0.25}) {
        RecordedRun log = s.run;
        for (GnssEpoch &ep : log.epochs) {
            const double u = ep.timeS - (tA0 - 1.5);
            // Over [t_a0 - 2.5 s, t_a0 + 0.5 s]: the window and the filter's run-in and run-out.
            if (u >= -1.0 && u <= 2.0)
                ep.headingDeg = sim::wrapDeg360(ep.headingDeg
                                                + amplitude * std::sin(2 * std::numbers::pi * u / 1.5));
        }
        const BrakeRunResult r = analyze(log).runs.front();
        const CheckResult *chk = findCheck(r, QStringLiteral("yaw_rate_stddev"));
        QVERIFY(chk);
        QCOMPARE(chk->clause, QStringLiteral("ISO 15037-2 6.2.2"));
        const double expected = 2.0 * std::numbers::pi * amplitude / (1.5 * std::sqrt(2.0));
        QVERIFY2(std::abs(chk->measured - expected) <= 0.05 * expected,
                 qPrintable(QStringLiteral("A %1: %2 vs %3").arg(amplitude).arg(chk->measured).arg(expected)));
        QCOMPARE(chk->status, expected <= 0.5 ? CheckStatus::Pass : CheckStatus::Fail);
        if (chk->status == CheckStatus::Fail)
            QCOMPARE(chk->reason.code, NoteCode::YawRateNotSteady);
    }
    // Without the oscillation the noise-free run has no yaw-rate fluctuation of its own: what is
    // left is the braking's yaw (0.8 deg/s) leaking in through the 2 Hz filter's run-out.
    const LogAnalysis flatRun = analyze(s.run);
    const CheckResult *flat = findCheck(flatRun.runs.front(), QStringLiteral("yaw_rate_stddev"));
    QVERIFY2(flat->measured < 0.025, qPrintable(QString::number(flat->measured)));
}

void TestTestConditions::speedHalves()
{
    // Constant speed before the pedal; the first half of the window (before t_ss = t_a0 - 0.75 s)
    // 4 % faster: the half means differ by 0.04 / 1.02 = 3.92 % of their mean, while every speed
    // stays within +-2 % of the window mean (the old steadiness check passes).
    sim::SimConfig c = quietConfig(50.0, 1);
    c.sigmaHorizM = c.sigmaVertM = c.sigmaSpeedMps = c.sigmaHeadingDeg = 0;
    c.coastDecelMps2 = 0.0;
    const sim::SimulatedSession s = sim::simulate(c);
    const double tA0 = s.run.pedalEvents.front().timeS;
    RecordedRun log = s.run;
    for (GnssEpoch &ep : log.epochs)
        if (ep.timeS >= tA0 - 1.5 - 1e-6 && ep.timeS < tA0 - 0.75)
            ep.speedMps *= 1.04;
    TestConditions literal;
    literal.filter = FilterMode::None;
    const BrakeRunResult r = analyze(log, literal).runs.front();
    const CheckResult *halves = findCheck(r, QStringLiteral("speed_halves"));
    QVERIFY(halves);
    QVERIFY2(std::abs(halves->measured - 0.04 / 1.02) < 1e-9, qPrintable(QString::number(halves->measured, 'g', 12)));
    QCOMPARE(halves->status, CheckStatus::Fail);
    QCOMPARE(halves->reason.code, NoteCode::SpeedHalvesDiffer);
    QCOMPARE(findCheck(r, QStringLiteral("speed_steadiness"))->status, CheckStatus::Pass);
    // With the ISO filter the step is smoothed over ~0.1 s: still about 3.9 %.
    const LogAnalysis isoRun = analyze(log);
    const CheckResult *iso = findCheck(isoRun.runs.front(), QStringLiteral("speed_halves"));
    QVERIFY(std::abs(iso->measured - 0.04 / 1.02) < 0.003);
    // Unmodified: both halves equal.
    QVERIFY(findCheck(analyze(s.run, literal).runs.front(), QStringLiteral("speed_halves"))->measured < 1e-12);
}

void TestTestConditions::antennaAtCentreChangesNothing()
{
    sim::SimConfig c = quietConfig(50.0, 3);
    c.antennaForwardM = 2.0;
    const RecordedRun log = sim::simulate(c).run;
    TestConditions zero;
    zero.vehicleLengthM = 12.0;
    zero.vehicleWidthM = 2.5;
    zero.laneWidthM = 3.5;
    TestConditions explicitZero = zero;
    explicitZero.antennaForwardM = 0.0;
    explicitZero.antennaLeftM = 0.0;
    const QByteArray a = QJsonDocument(analysisToJson(analyze(log, zero))).toJson();
    const QByteArray b = QJsonDocument(analysisToJson(analyze(log, explicitZero))).toJson();
    QCOMPARE(a, b);
    QVERIFY(!a.contains("antenna_off_centre"));
    // Against the figures of the formulas on the antenna's own positions (hand check of one run):
    // S is the antenna path length, as before the lever arm existed.
    const BrakeRunResult r = analyze(log, zero).runs.front();
    QVERIFY(r.antennaForwardM == 0.0 && r.antennaLeftM == 0.0);
}

void TestTestConditions::antennaLeverArmAgainstCentreTruth()
{
    // A truck: main antenna on the cab, 2 m ahead of and 0.3 m left of the vehicle centre. The
    // simulator's truth is the centre's; the epochs are the antenna's.
    constexpr double kL = 10.0, kW = 2.5, kLane = 3.5;
    double errWith = 0, errWithout = 0, lateralWith = 0;
    int n = 0;
    for (quint64 seed : {11u, 12u, 13u}) {
        sim::SimConfig c = quietConfig(50.0, 4);
        c.seed = seed;
        c.antennaForwardM = 2.0;
        c.antennaLeftM = 0.3;
        c.brakeYawRateDegS = 1.5; // a few degrees of yaw: the lever arm moves the antenna sideways
        c.initialHeadingDeg = 20.0 + 100.0 * double(seed);
        const sim::SimulatedSession s = sim::simulate(c);
        TestConditions cond;
        cond.vehicleLengthM = kL;
        cond.vehicleWidthM = kW;
        cond.laneWidthM = kLane;
        TestConditions centre = cond;
        centre.antennaForwardM = 2.0;
        centre.antennaLeftM = 0.3;
        const LogAnalysis plain = analyze(s.run, cond);
        const LogAnalysis lever = analyze(s.run, centre);
        QCOMPARE(lever.runs.size(), s.truths.size());
        for (std::size_t i = 0; i < s.truths.size(); ++i) {
            const sim::RunTruth &t = s.truths[i];
            const BrakeRunResult &a = plain.runs[i], &b = lever.runs[i];
            const double truthDd = t.laneDepartureM(kW, kL, kLane);
            errWith += std::pow(b.laneDepartureM - truthDd, 2);
            errWithout += std::pow(a.laneDepartureM - truthDd, 2);
            lateralWith += std::pow(b.lateralDeviationM - t.lateralDeviationM, 2);
            QVERIFY(std::abs(b.stopOffsetM - t.stopOffsetM) < 0.03);
            QVERIFY(deviationCodes(b).contains(QStringLiteral("antenna_off_centre")));
            QVERIFY(!deviationCodes(a).contains(QStringLiteral("antenna_off_centre")));
            ++n;
        }
    }
    const double rmsWith = std::sqrt(errWith / n), rmsWithout = std::sqrt(errWithout / n);
    qInfo("delta d RMS against the centre's truth: %.4f m with the lever arm, %.4f m without",
          rmsWith, rmsWithout);
    QVERIFY2(rmsWith < 0.012, qPrintable(QString::number(rmsWith)));
    QVERIFY2(rmsWithout > 0.03, qPrintable(QString::number(rmsWithout)));
    QVERIFY(std::sqrt(lateralWith / n) < 0.015);
}

void TestTestConditions::leverArmWithoutHeading()
{
    // Course over ground has no heading at standstill: the lever arm holds the nearest heading.
    // A log without any heading keeps the antenna positions and says so.
    sim::SimConfig c = quietConfig(50.0, 1);
    c.antennaForwardM = 2.0;
    RecordedRun log = sim::simulate(c).run;
    for (GnssEpoch &ep : log.epochs) {
        ep.headingDeg = kNaN;
        ep.headingSource = HeadingSource::None;
    }
    TestConditions cond;
    cond.antennaForwardM = 2.0;
    const BrakeRunResult r = analyze(log, cond).runs.front();
    QVERIFY(deviationCodes(r).contains(QStringLiteral("lever_arm_without_heading")));
    QVERIFY(std::isfinite(r.brakingDistanceM));
}

void TestTestConditions::deviationsFloatAndCourseOverGround()
{
    sim::SimConfig c = quietConfig(50.0, 2);
    c.floatWindows = {sim::SimWindow{0, -0.5, 0.4}}; // run 1: RTK float around the pedal
    c.dualAntennaHeading = false;                   // heading from course over ground
    const LogAnalysis a = analyze(sim::simulate(c).run);
    const BrakeRunResult &r1 = a.runs[0], &r2 = a.runs[1];
    QVERIFY(deviationCodes(r1).contains(QStringLiteral("rtk_float")));
    QVERIFY(!deviationCodes(r2).contains(QStringLiteral("rtk_float")));
    for (const BrakeRunResult &r : a.runs) {
        QVERIFY(deviationCodes(r).contains(QStringLiteral("heading_course_over_ground")));
        QVERIFY(deviationCodes(r).contains(QStringLiteral("environment_not_recorded")));
    }
    // The float deviation carries the count, as the check does: 0.9 s at 50 Hz = 45 epochs.
    for (const Deviation &d : r1.deviations)
        if (d.code == QLatin1String("rtk_float")) {
            QCOMPARE(d.note.code, NoteCode::NotRtkFixed);
            QVERIFY(std::abs(d.note.values[0] - 45.0) <= 1.0);
        }
    // JSON: deviations: [{code, detail}]
    const QJsonArray dev = runToJson(r1)[QLatin1String("deviations")].toArray();
    QVERIFY(!dev.isEmpty());
    bool found = false;
    for (const QJsonValue &v : dev)
        found = found || (v[QLatin1String("code")].toString() == QLatin1String("rtk_float")
                          && v[QLatin1String("detail")].toString().contains(QLatin1String("not RTK fixed")));
    QVERIFY(found);
    // --filter none is a deviation too.
    TestConditions literal;
    literal.filter = FilterMode::None;
    QVERIFY(deviationCodes(analyze(sim::simulate(quietConfig()).run, literal).runs[0])
                .contains(QStringLiteral("filter_none")));
}

void TestTestConditions::deviationsEnvironmentAndLimits()
{
    InspectionForm f;
    f.ambientTempC = 12.0;
    f.windSpeedMps = 4.0;       // > 3 m/s: fails 5.1.2
    f.transverseSlope = 0.025;  // > 2.0 %: fails 5.2.2
    // humidity not given
    const std::vector<CheckResult> env = environmentChecks(f);
    QCOMPARE(int(env.size()), 4);
    QCOMPARE(env[3].id, QStringLiteral("transverse_slope"));
    QCOMPARE(env[3].status, CheckStatus::Fail);
    QCOMPARE(env[3].limit, 0.020);
    TestConditions cond;
    cond.environment = env;
    const LogAnalysis a = analyze(sim::simulate(quietConfig(50.0, 1)).run, cond);
    QStringList seen;
    for (const Deviation &d : a.runs[0].deviations)
        seen << d.code + u':' + d.checkId;
    QVERIFY(seen.contains(QStringLiteral("check_failed:wind_speed")));
    QVERIFY(seen.contains(QStringLiteral("check_failed:transverse_slope")));
    QVERIFY(seen.contains(QStringLiteral("environment_missing:humidity")));
    QVERIFY(!seen.contains(QStringLiteral("environment_not_recorded:")));
    QVERIFY(!seen.contains(QStringLiteral("check_failed:ambient_temperature")));

    // An unconfirmed GB 7258 row is a deviation.
    for (const LimitPreset &p : LimitTable::builtin().presets()) {
        if (!p.uncertain)
            continue;
        TestConditions withPreset;
        withPreset.preset = &p;
        QVERIFY(deviationCodes(analyze(sim::simulate(quietConfig(50.0, 1)).run, withPreset).runs[0])
                    .contains(QStringLiteral("limit_uncertain")));
        break;
    }
}

void TestTestConditions::environmentOutOfRangeMakesRunInvalid()
{
    // GB/T 44415-2024 5.1.2: wind <= 3 m/s. A run braked in 6.5 m/s of wind is no test: invalid
    // (not "fail"), in the result, its JSON and (through valid) the record's summary (docs R13).
    const RecordedRun log = sim::simulate(quietConfig(50.0, 1)).run;
    const LimitPreset *preset = LimitTable::builtin().find(QStringLiteral("passenger-unladen"));
    QVERIFY(preset);
    auto judged = [&](double windMps, double humidityPct) {
        InspectionForm f;
        f.ambientTempC = 20.0;
        f.windSpeedMps = windMps;
        f.humidityPct = humidityPct;
        f.transverseSlope = 0.01;
        TestConditions cond;
        cond.preset = preset;
        cond.vehicleLengthM = 4.6;
        cond.vehicleWidthM = 1.8;
        cond.environment = environmentChecks(f);
        return analyze(log, cond);
    };
    const LogAnalysis calm = judged(2.0, 60.0);
    QVERIFY(calm.runs[0].valid);
    QCOMPARE(calm.runs[0].overall, CheckStatus::Pass);
    QCOMPARE(int(calm.runs[0].environment.size()), 4);

    const LogAnalysis windy = judged(6.5, 60.0);
    const BrakeRunResult &r = windy.runs[0];
    QVERIFY(!r.valid);
    QCOMPARE(r.overall, CheckStatus::NotEvaluable);
    // Every run check still passes (those of the instruments and the preparation are not
    // recorded, which invalidates nothing): it is the condition that invalidates the run.
    for (const CheckResult &c : r.checks)
        QVERIFY2(c.status
                     == (c.reason.code == NoteCode::InstrumentsNotRecorded
                                 || c.id == QLatin1String("gnss_signals")
                                 || c.id == QLatin1String("preparation")
                             ? CheckStatus::NotRecorded
                             : CheckStatus::Pass),
                 qPrintable(c.id));
    const auto wind = std::find_if(r.environment.begin(), r.environment.end(),
                                   [](const CheckResult &c) { return c.id == QLatin1String("wind_speed"); });
    QVERIFY(wind != r.environment.end());
    QCOMPARE(wind->status, CheckStatus::Fail);
    QCOMPARE(wind->measured, 6.5);
    QCOMPARE(wind->clause, QStringLiteral("GB/T 44415-2024 5.1.2"));
    const QJsonObject o = analysisToJson(windy).value(QLatin1String("runs")).toArray()[0].toObject();
    QCOMPARE(o.value(QLatin1String("valid")).toBool(), false);
    QCOMPARE(o.value(QLatin1String("overall")).toString(), QStringLiteral("not_evaluable"));
    bool windInJson = false;
    for (const QJsonValue &v : o.value(QLatin1String("environment")).toArray())
        windInJson = windInJson
            || (v[QLatin1String("id")].toString() == QLatin1String("wind_speed")
                && v[QLatin1String("status")].toString() == QLatin1String("fail"));
    QVERIFY(windInJson);

    // A condition not given is a deviation, not a failure: the run stays valid.
    const LogAnalysis unknown = judged(2.0, kNaN);
    QVERIFY(unknown.runs[0].valid);
    QVERIFY(deviationCodes(unknown.runs[0]).contains(QStringLiteral("environment_missing")));

    // The session reads the form the same way: the record's data says invalid too.
    Session session;
    session.form.windSpeedMps = 6.5;
    session.form.presetId = QStringLiteral("passenger-unladen");
    SessionSource src;
    src.log = log;
    session.addSource(std::move(src));
    session.evaluate();
    QCOMPARE(int(session.runs().size()), 1);
    QVERIFY(!session.run(session.runs().front())->valid);
    const InspectionRecord rec = buildInspectionRecord(session, RecordMetadata{}, QStringLiteral("en"),
                                                       QDateTime::currentDateTimeUtc());
    QCOMPARE(rec.summary[0].count, 0); // no valid run enters the mean
}

void TestTestConditions::distanceCorrection()
{
    // A run braked near 40 km/h judged at a nominal 41 km/h (within 5 %): formula (8) by hand
    // from the run's own t_r, v_a0 and MFDD, and no deviation.
    sim::SimConfig c = quietConfig(50.0, 1);
    c.nominalSpeedKmh = 40.0;
    c.speedSpreadKmh = 0.0;
    TestConditions cond;
    cond.nominalSpeedMps = 41.0 * kKmh;
    cond.mfddSpecMps2 = 6.2;
    const LimitPreset *preset = LimitTable::builtin().find(QStringLiteral("passenger-unladen"));
    QVERIFY(preset);
    cond.preset = preset;
    const BrakeRunResult r = analyze(sim::simulate(c).run, cond).runs.front();
    const double v0 = cond.nominalSpeedMps, va = r.vA0Mps;
    QVERIFY(std::abs(va - v0) < 0.05 * v0);
    const double expected = r.coordinationTimeS * (v0 - va) + (v0 * v0 - va * va) / (2 * r.mfddMps2);
    QVERIFY(std::abs(r.distanceCorrectionM - expected) < 1e-12);
    QVERIFY(std::abs(r.correctedDistanceM - r.brakingDistanceM - r.distanceCorrectionM) < 1e-12);
    QVERIFY(std::abs(r.distanceCorrectionM) > 0.1);
    const QJsonObject j = runToJson(r);
    QCOMPARE(j[QLatin1String("distance_correction_m")].toDouble(), r.distanceCorrectionM);
    QVERIFY(!deviationCodes(r).contains(QStringLiteral("nominal_speed_far")));

    // The same run judged at 50 km/h: v_a0 lies more than 5 % from v'_0, so formula (8) does not
    // correct it (docs/clause7-readings.md R14): S_norm and ΔS are not evaluable, the note and
    // the distance verdict name both speeds, and the deviation is listed.
    cond.nominalSpeedMps = 50.0 * kKmh;
    cond.uncertainty = UncertaintyOptions();
    const BrakeRunResult far = analyze(sim::simulate(c).run, cond).runs.front();
    QVERIFY(std::isfinite(far.brakingDistanceM));
    QVERIFY(!std::isfinite(far.correctedDistanceM));
    QVERIFY(!std::isfinite(far.distanceCorrectionM));
    QVERIFY(!std::isfinite(
        far.uncertainty.figures[std::size_t(UncertainFigure::CorrectedDistance)].u));
    const Note *why = nullptr;
    for (const Note &n : far.noteCodes)
        if (n.code == NoteCode::NominalSpeedOutOfRange)
            why = &n;
    QVERIFY(why);
    QCOMPARE(why->values[0], far.vA0Mps);
    QCOMPARE(why->values[1], cond.nominalSpeedMps);
    const QString text = noteText(*why);
    QVERIFY2(text.contains(QStringLiteral("%1 km/h").arg(far.vA0Mps * 3.6, 0, 'f', 1))
                 && text.contains(QStringLiteral("50.0 km/h")),
             qPrintable(text));
    bool verdictSaysWhy = false;
    for (const VerdictResult &v : far.verdicts)
        if (v.id == QLatin1String("distance")) {
            QCOMPARE(v.status, CheckStatus::NotEvaluable);
            verdictSaysWhy = v.reason.code == NoteCode::NominalSpeedOutOfRange
                && v.detail.contains(text);
        }
    QVERIFY(verdictSaysWhy);
    const QJsonObject jf = runToJson(far);
    QVERIFY(jf[QLatin1String("corrected_distance_m")].isNull());
    QVERIFY(jf[QLatin1String("notes")].toArray().contains(text));
    bool listed = false;
    for (const Deviation &d : far.deviations)
        if (d.code == QLatin1String("nominal_speed_far")) {
            listed = true;
            QCOMPARE(d.note.values[0], far.vA0Mps);
            QCOMPARE(d.note.values[1], cond.nominalSpeedMps);
        }
    QVERIFY(listed);
    // The evaluability is the same inside the tolerance's edge: 4.9 % from v'_0 corrects.
    cond.nominalSpeedMps = far.vA0Mps / 0.951;
    QVERIFY(std::isfinite(analyze(sim::simulate(c).run, cond).runs.front().correctedDistanceM));
    cond.nominalSpeedMps = far.vA0Mps / 0.949;
    QVERIFY(!std::isfinite(analyze(sim::simulate(c).run, cond).runs.front().correctedDistanceM));
}

void TestTestConditions::distanceLimitOnlyAtThePresetSpeed()
{
    // GB 7258-2017 7.10.2's distance limit holds at the preset's initial speed (50 km/h for a
    // passenger car): S_norm corrected to another nominal speed is not judged against it, the
    // braking verdict is then the MFDD's, and the deviation says both speeds.
    const LimitPreset *preset = LimitTable::builtin().find(QStringLiteral("passenger-unladen"));
    QVERIFY(preset);
    QCOMPARE(preset->initialSpeedMps, 50.0 * kKmh);
    sim::SimConfig c = quietConfig(50.0, 1); // 50 Hz
    c.nominalSpeedKmh = 60.0;
    c.speedSpreadKmh = 0.0;
    TestConditions cond;
    cond.preset = preset;
    cond.nominalSpeedMps = 60.0 * kKmh;
    const BrakeRunResult r = analyze(sim::simulate(c).run, cond).runs.front();
    auto verdictOf = [](const BrakeRunResult &run, const char *id) {
        for (const VerdictResult &v : run.verdicts)
            if (v.id == QLatin1String(id))
                return v;
        return VerdictResult{};
    };
    QVERIFY(std::isfinite(r.correctedDistanceM)); // the figure stays: 7.5 is computed
    const VerdictResult dist = verdictOf(r, "distance");
    QCOMPARE(dist.status, CheckStatus::NotEvaluable);
    QCOMPARE(dist.reason.code, NoteCode::DistanceLimitAtOtherSpeed);
    QCOMPARE(dist.reason.values[0], 60.0 * kKmh);
    QCOMPARE(dist.reason.values[1], 50.0 * kKmh);
    QCOMPARE(verdictOf(r, "braking").status, verdictOf(r, "mfdd").status);
    QVERIFY(deviationCodes(r).contains(QStringLiteral("nominal_speed_not_preset")));
    // At the preset's speed, the distance is judged.
    cond.nominalSpeedMps = kNaN; // the preset's 50 km/h
    c = quietConfig(50.0, 1);
    c.nominalSpeedKmh = 50.0;
    c.speedSpreadKmh = 0.0;
    const BrakeRunResult at50 = analyze(sim::simulate(c).run, cond).runs.front();
    QVERIFY(verdictOf(at50, "distance").status != CheckStatus::NotEvaluable);
    QCOMPARE(verdictOf(at50, "distance").status,
             at50.correctedDistanceM <= preset->maxDistanceM ? CheckStatus::Pass : CheckStatus::Fail);
    QVERIFY(!deviationCodes(at50).contains(QStringLiteral("nominal_speed_not_preset")));
}

void TestTestConditions::annexRoundTripMetaAndSession()
{
    const QByteArray meta = R"({
      "plate": "粤B12345", "transverse_slope_percent": 1.2,
      "antenna_forward_m": 2.1, "antenna_left_m": -0.2,
      "heavy_vehicle": {
        "manufacturer": "东风", "units": 2, "abs": true, "steering_ratio": 22.5,
        "cog_height_m": 1.35, "road_material": "沥青", "weather": "晴",
        "axles": [ {"suspension_type": "钢板弹簧", "track_m": 2.04, "pressure_cold_kpa": 830,
                    "tread_before_inner_mm": 12.5},
                   {"tyre_size": "12R22.5", "test_left_kg": 4200, "test_right_kg": 4150} ]
      }})";
    const auto parsed = parseRecordMeta(meta);
    QVERIFY2(parsed, parsed ? "" : qPrintable(parsed.error().detail));
    const InspectionForm &f = parsed->first;
    QCOMPARE(f.transverseSlope, 0.012);
    QCOMPARE(f.antennaForwardM, 2.1);
    QCOMPARE(f.antennaLeftM, -0.2);
    QCOMPARE(f.heavyVehicle.values[QLatin1String("manufacturer")].toString(), QStringLiteral("东风"));
    QCOMPARE(f.heavyVehicle.values[QLatin1String("abs")].toBool(), true);
    QCOMPARE(int(f.heavyVehicle.axles.size()), 2);
    QCOMPARE(f.heavyVehicle.axles[1].toObject()[QLatin1String("test_left_kg")].toDouble(), 4200.0);
    QVERIFY(f.heavyVehicle.hasGeneralData());
    QVERIFY(f.heavyVehicle.hasTestConditions());

    // Through a session file and back.
    Session s;
    s.form = f;
    const QByteArray json = QJsonDocument(s.toJson(QString(), 0)).toJson();
    const Result<SessionFileContent> back = parseSessionJson(json);
    QVERIFY(back);
    QVERIFY(back->form == f);
    QCOMPARE(back->form.heavyVehicle.toJson(), f.heavyVehicle.toJson());
    // The session's conditions carry the antenna and the environment.
    const TestConditions cond = s.conditions();
    QCOMPARE(cond.antennaForwardM, 2.1);
    QVERIFY(cond.environment.has_value());
    QCOMPARE(int(cond.environment->size()), 4);

    // Only test conditions (Annex B) filled: general data is empty.
    AnnexData onlyB;
    onlyB.values[QLatin1String("weather")] = QStringLiteral("rain");
    QVERIFY(!onlyB.hasGeneralData());
    QVERIFY(onlyB.hasTestConditions());
    AnnexData onlyTyres;
    onlyTyres.axles.append(QJsonObject{{QStringLiteral("pressure_after_kpa"), 850}});
    QVERIFY(!onlyTyres.hasGeneralData());
    QVERIFY(onlyTyres.hasTestConditions());
}

void TestTestConditions::annexRejectsBadValues()
{
    const char *bad[] = {
        R"({"heavy_vehicle": {"colour": "red"}})",                        // unknown key
        R"({"heavy_vehicle": {"units": "two"}})",                        // number as text
        R"({"heavy_vehicle": {"abs": "yes"}})",                          // yes/no as text
        R"({"heavy_vehicle": {"axles": [{"track_m": "2.0"}]}})",         // axle number as text
        R"({"heavy_vehicle": {"axles": [{"manufacturer": "x"}]}})",      // vehicle key in an axle
        R"({"heavy_vehicle": {"axles": [{},{},{},{},{},{},{},{},{},{},{}]}})", // 11 axles
        R"({"antenna_forward_m": "2"})",
        R"({"transverse_slope_percent": "1"})",
    };
    // The English of brakelab-cli, word for word as before the messages had codes; the code and
    // its arguments name the same key for the desktop application (ui/labels.cpp).
    const char *english[] = {
        "form.heavy_vehicle: unknown key 'colour'",
        "form.heavy_vehicle.units must be a number",
        "form.heavy_vehicle.abs must be true or false",
        "form.heavy_vehicle.axles[0].track_m must be a number",
        "form.heavy_vehicle.axles[0]: unknown key 'manufacturer'",
        "form.heavy_vehicle.axles: at most 10 axles",
        "form.antenna_forward_m must be a number or null",
        "form.transverse_slope_percent must be a number or null",
    };
    const MessageCode codes[] = {
        MessageCode::KeyUnknown,
        MessageCode::KeyNotNumber,
        MessageCode::KeyNotBool,
        MessageCode::KeyNotNumber,
        MessageCode::KeyUnknown,
        MessageCode::KeyTooManyAxles,
        MessageCode::KeyNotNumberOrNull,
        MessageCode::KeyNotNumberOrNull,
    };
    for (size_t i = 0; i < std::size(bad); ++i) {
        const auto r = parseRecordMeta(QByteArray(bad[i]));
        QVERIFY2(!r, bad[i]);
        QCOMPARE(r.error().detail, QString::fromLatin1(english[i]));
        QCOMPARE(int(r.error().message), int(codes[i]));
        QVERIFY2(r.error().args.value(0).startsWith(QLatin1String("form.")),
            qPrintable(r.error().args.join(u'|')));
    }
    const auto named = parseRecordMeta(R"({"heavy_vehicle": {"axles": [{}, {"track_m": "x"}]}})");
    QVERIFY(!named);
    QVERIFY2(named.error().detail.contains(QLatin1String("axles[1].track_m")),
             qPrintable(named.error().detail));
}

QTEST_GUILESS_MAIN(TestTestConditions)
#include "tst_test_conditions.moc"
