// SPDX-License-Identifier: GPL-3.0-or-later
// Measurement uncertainty (docs/uncertainty.md): the coverage of the intervals on simulated runs
// whose truth the simulator computes from its continuous model (core/sim, independent of
// core/analysis), the GUM interval against the Monte Carlo one (GUM-S1 clause 8), the filter's
// transpose, BUDGET.json, Monte Carlo determinism whatever the threads, the sample quantiles
// against a full sort, and the decision rule (ILAC-G8:09/2019) on hand-made results.
#include "core/analysis/brake_analysis.h"
#include "core/analysis/result_json.h"
#include "core/analysis/sample_stats.h"
#include "core/analysis/uncertainty.h"
#include "core/analysis/zero_phase_filter.h"
#include "core/formats/log_reader.h"
#include "core/sim/braking_simulator.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QtTest>

#include <array>
#include <cmath>
#include <random>

using namespace brakelab::core;

namespace {

constexpr double kNominal = 50.0 / 3.6;
constexpr double kSpec = 5.8;
constexpr double kLength = 4.6, kWidth = 1.8, kLane = 3.5;
constexpr int kFigures = kUncertainFigureCount;

TestConditions conditions(const UncertaintyOptions &u)
{
    TestConditions c;
    c.nominalSpeedMps = kNominal;
    c.mfddSpecMps2 = kSpec;
    c.vehicleLengthM = kLength;
    c.vehicleWidthM = kWidth;
    c.laneWidthM = kLane;
    c.uncertainty = u;
    return c;
}

/// The budget whose only inputs are the receiver's white noise at the simulator's true sigma.
UncertaintyBudget trueNoiseOnly(const sim::SimConfig &s)
{
    UncertaintyBudget b;
    b.speedMpeMps = b.positionMpeM = b.headingMpeDeg = b.timeMpeS = 0.0;
    b.pedalDelayMinS = b.pedalDelayMaxS = 0.0;
    b.noiseFromData = false;
    b.noisePositionM = s.sigmaHorizM;
    b.noiseUpM = s.sigmaVertM;
    b.noiseSpeedMps = s.sigmaSpeedMps;
    b.noiseHeadingDeg = s.sigmaHeadingDeg;
    return b;
}

UncertaintyBudget fromDataOnly()
{
    UncertaintyBudget b;
    b.speedMpeMps = b.positionMpeM = b.headingMpeDeg = b.timeMpeS = 0.0;
    b.pedalDelayMinS = b.pedalDelayMaxS = 0.0;
    b.noiseFromData = true;
    return b;
}

/// The simulator's truth of each figure, in the order of UncertainFigure (SI).
std::array<double, kFigures> truthOf(const sim::RunTruth &t)
{
    const double tr = t.coordinationTimeS(0.75 * kSpec);
    std::array<double, kFigures> v {};
    v[int(UncertainFigure::InitialSpeed)] = t.vA0Mps;
    v[int(UncertainFigure::BrakingDistance)] = t.brakingDistanceM;
    v[int(UncertainFigure::Mfdd)] = t.mfddMps2;
    v[int(UncertainFigure::CoordinationTime)] = tr;
    // Formula (8) is a model: its truth is the formula fed with the true S, t_r, v_a0 and MFDD.
    v[int(UncertainFigure::CorrectedDistance)] = t.brakingDistanceM
        + distanceCorrection(tr, kNominal, t.vA0Mps, t.mfddMps2);
    v[int(UncertainFigure::Yaw)] = t.yawDeg;
    v[int(UncertainFigure::StopOffset)] = t.stopOffsetM;
    v[int(UncertainFigure::LateralDeviation)] = t.lateralDeviationM;
    v[int(UncertainFigure::LaneDeparture)] = t.laneDepartureM(kWidth, kLength, kLane);
    return v;
}

struct Coverage {
    std::array<int, kFigures> inside {}, count {};
    std::array<double, kFigures> sumU {}, sumErr2 {};
    int runs = 0, invalid = 0;
    double rate(int f) const { return count[f] ? double(inside[f]) / count[f] : kNaN; }
    double meanU(int f) const { return count[f] ? sumU[f] / count[f] : kNaN; }
    double rms(int f) const { return count[f] ? std::sqrt(sumErr2[f] / count[f]) : kNaN; }
};

/// `sessions` simulated sessions of `runsPer` runs; for each valid run and figure, whether the
/// truth lies in the coverage interval.
Coverage coverage(sim::SimConfig base, int sessions, int runsPer, bool trueSigma)
{
    Coverage cov;
    for (int k = 0; k < sessions; ++k) {
        sim::SimConfig cfg = base;
        cfg.runs = runsPer;
        cfg.seed = base.seed * 1000 + quint64(k);
        cfg.initialHeadingDeg = 37.0 + 71.0 * k;
        const sim::SimulatedSession s = sim::simulate(cfg);
        UncertaintyOptions u;
        u.method = UncertaintyMethod::Gum;
        u.budget = trueSigma ? trueNoiseOnly(cfg) : fromDataOnly();
        const Result<LogAnalysis> a = analyzeLog(s.run, conditions(u));
        if (!a)
            qFatal("analysis failed: %s", qPrintable(a.error().toString()));
        if (a->runs.size() != s.truths.size())
            qFatal("%zu runs found, %zu simulated", a->runs.size(), s.truths.size());
        for (std::size_t i = 0; i < s.truths.size(); ++i) {
            const BrakeRunResult &r = a->runs[i];
            ++cov.runs;
            if (!r.valid) {
                ++cov.invalid;
                continue;
            }
            const std::array<double, kFigures> truth = truthOf(s.truths[i]);
            for (int f = 0; f < kFigures; ++f) {
                const FigureUncertainty &fu = r.uncertainty.figures[f];
                const double value = uncertainFigureValue(r, UncertainFigure(f));
                if (!std::isfinite(truth[f]) || !std::isfinite(value) || !std::isfinite(fu.U))
                    continue;
                ++cov.count[f];
                cov.inside[f] += truth[f] >= fu.low && truth[f] <= fu.high ? 1 : 0;
                cov.sumU[f] += fu.U;
                cov.sumErr2[f] += (value - truth[f]) * (value - truth[f]);
            }
        }
    }
    return cov;
}

QString coverageTable(const Coverage &c)
{
    QString t;
    for (int f = 0; f < kFigures; ++f)
        t += QStringLiteral("%1: %2 of %3 (%4 %), mean U %5, RMS error %6\n")
                 .arg(QLatin1String(uncertainFigureKey(UncertainFigure(f))))
                 .arg(c.inside[f])
                 .arg(c.count[f])
                 .arg(100.0 * c.rate(f), 0, 'f', 1)
                 .arg(c.meanU(f), 0, 'g', 3)
                 .arg(c.rms(f), 0, 'g', 3);
    return t;
}

sim::SimConfig whiteConfig()
{
    sim::SimConfig c;
    c.rateHz = 50.0;
    c.seed = 11;
    return c;
}

/// White noise plus a first-order Gauss-Markov part of tau = 2 s on positions, heights and
/// heading: the carrier-phase solution and the dual-antenna heading drift over seconds with
/// multipath and atmosphere. The Doppler speed stays white: a speed error constant over a run is
/// no noise the data can show (a level shift of every speed), it is the speed MPE of the
/// certificate (docs/uncertainty.md U3, U5), which this proof sets to 0.
sim::SimConfig correlatedConfig()
{
    sim::SimConfig c = whiteConfig();
    c.seed = 12;
    c.gmSigmaHorizM = 0.010;
    c.gmSigmaVertM = 0.015;
    c.gmSigmaHeadingDeg = 0.05;
    c.gmTauS = 2.0;
    return c;
}

BrakeRunResult handMadeRun(double distanceM, double uDistanceM, double mfdd, double uMfdd,
                           double limitDistanceM, double limitMfdd)
{
    BrakeRunResult r;
    r.valid = true;
    r.epochA = 0;
    r.brakingDistanceM = distanceM;
    r.mfddMps2 = mfdd;
    auto verdict = [](const char *id, double measured, double limit, bool ok) {
        VerdictResult v;
        v.id = QLatin1String(id);
        v.measured = measured;
        v.limit = limit;
        v.status = ok ? CheckStatus::Pass : CheckStatus::Fail;
        return v;
    };
    const bool dOk = distanceM <= limitDistanceM, mOk = mfdd >= limitMfdd;
    r.verdicts = { verdict("braking", kNaN, kNaN, dOk || mOk),
                   verdict("distance", distanceM, limitDistanceM, dOk),
                   verdict("mfdd", mfdd, limitMfdd, mOk) };
    r.overall = dOk || mOk ? CheckStatus::Pass : CheckStatus::Fail;
    r.uncertainty.method = UncertaintyMethod::Gum;
    auto set = [&](UncertainFigure f, double value, double u) {
        FigureUncertainty &fu = r.uncertainty.figures[int(f)];
        fu.u = u;
        fu.U = 2 * u;
        fu.low = value - 2 * u;
        fu.high = value + 2 * u;
    };
    set(UncertainFigure::BrakingDistance, distanceM, uDistanceM);
    set(UncertainFigure::CorrectedDistance, distanceM, uDistanceM);
    set(UncertainFigure::Mfdd, mfdd, uMfdd);
    const double pD = normalCdf((limitDistanceM - distanceM) / uDistanceM);
    const double pM = normalCdf((mfdd - limitMfdd) / uMfdd);
    r.uncertainty.conformance = { { QStringLiteral("distance"), pD },
                                  { QStringLiteral("mfdd"), pM } };
    return r;
}

const VerdictResult *findVerdict(const BrakeRunResult &r, const char *id)
{
    for (const VerdictResult &v : r.verdicts)
        if (v.id == QLatin1String(id))
            return &v;
    return nullptr;
}

} // namespace

class TestUncertainty : public QObject
{
    Q_OBJECT
private slots:
    void coverageOfTheIntervals_data()
    {
        QTest::addColumn<int>("kind");
        QTest::addColumn<double>("low");
        QTest::addColumn<double>("high");
        // JJF 1059.1 / the issue's proof: with the true sigma and nothing else, the true value
        // is inside the 95 % interval in 93-97 % of the runs; with the noise estimated from the
        // data 90-99 %, for white and for time-correlated noise.
        QTest::newRow("white noise, true sigma") << 0 << 0.93 << 0.97;
        QTest::newRow("white noise, from the data") << 1 << 0.90 << 0.99;
        QTest::newRow("Gauss-Markov noise, from the data") << 2 << 0.90 << 0.99;
    }
    void coverageOfTheIntervals()
    {
        QFETCH(int, kind);
        QFETCH(double, low);
        QFETCH(double, high);
        const sim::SimConfig cfg = kind == 2 ? correlatedConfig() : whiteConfig();
        const Coverage c = coverage(cfg, 50, 21, kind == 0);
        qInfo("%s", qPrintable(coverageTable(c)));
        QCOMPARE(c.invalid, 0);
        for (int f = 0; f < kFigures; ++f) {
            QVERIFY2(c.count[f] >= 1000,
                     qPrintable(QStringLiteral("%1: %2 runs")
                                    .arg(QLatin1String(uncertainFigureKey(UncertainFigure(f))))
                                    .arg(c.count[f])));
            QVERIFY2(c.rate(f) >= low && c.rate(f) <= high,
                     qPrintable(QStringLiteral("%1 outside %2-%3:\n%4")
                                    .arg(QLatin1String(uncertainFigureKey(UncertainFigure(f))))
                                    .arg(low)
                                    .arg(high)
                                    .arg(coverageTable(c))));
        }
        // Not wasteful: for S the mean U is at most 1.5 x (2 x the RMS error).
        const int s = int(UncertainFigure::BrakingDistance);
        QVERIFY2(c.meanU(s) <= 1.5 * 2.0 * c.rms(s), qPrintable(coverageTable(c)));
    }

    /// A fast rise of the deceleration (0.1 s): the zero-phase filter and the central difference
    /// cross 75 % of the prescribed MFDD (62 % of the rise here) about 5 ms late, far beyond the
    /// validation's bound of the processing row (0.8 ms at 50 Hz). The interval moves by the
    /// shift estimated on each run (docs U6): its centre's mean offset matches the mean error,
    /// and the truth is inside in most runs (31 % without the shift, on these runs).
    void coordinationTimeProcessingShiftOfAFastRise()
    {
        sim::SimConfig cfg = whiteConfig();
        cfg.riseTimeS = 0.1;
        double sumErr = 0, sumCentre = 0;
        int n = 0, inside = 0;
        for (int k = 0; k < 14; ++k) {
            sim::SimConfig c = cfg;
            c.runs = 15;
            c.seed = 7000 + quint64(k);
            c.initialHeadingDeg = 37.0 + 71.0 * k;
            const sim::SimulatedSession s = sim::simulate(c);
            UncertaintyOptions u;
            u.method = UncertaintyMethod::Gum;
            u.budget = fromDataOnly();
            TestConditions cond = conditions(u);
            cond.mfddSpecMps2 = 6.2;
            const Result<LogAnalysis> a = analyzeLog(s.run, cond);
            QVERIFY(a.ok());
            QCOMPARE(a->runs.size(), s.truths.size());
            for (std::size_t i = 0; i < s.truths.size(); ++i) {
                const BrakeRunResult &r = a->runs[i];
                if (!r.valid)
                    continue;
                const double truth = s.truths[i].coordinationTimeS(0.75 * 6.2);
                const FigureUncertainty &fu
                    = r.uncertainty.figures[int(UncertainFigure::CoordinationTime)];
                QVERIFY(std::isfinite(fu.low) && std::isfinite(fu.high));
                ++n;
                sumErr += r.coordinationTimeS - truth;
                sumCentre += r.coordinationTimeS - 0.5 * (fu.low + fu.high);
                inside += truth >= fu.low && truth <= fu.high ? 1 : 0;
            }
        }
        QVERIFY(n >= 200);
        const double bias = sumErr / n, moved = sumCentre / n;
        qInfo("t_r, rise 0.1 s: mean error %.2f ms, interval moved by %.2f ms, %d of %d inside",
              1000 * bias, 1000 * moved, inside, n);
        QVERIFY(bias > 0.004); // the processing crosses late
        QVERIFY2(std::abs(moved - bias) < 0.002, qPrintable(QString::number(moved - bias)));
        QVERIFY(double(inside) / n > 0.80);
    }

    void gumAgreesWithMonteCarlo_data()
    {
        QTest::addColumn<QString>("source");
        QTest::newRow("bundled sample") << QStringLiteral("sample");
        QTest::newRow("simulated, white noise") << QStringLiteral("white");
        QTest::newRow("simulated, Gauss-Markov noise") << QStringLiteral("gm");
    }
    void gumAgreesWithMonteCarlo()
    {
        // GUM-S1 clause 8: the GUM interval is validated when both its ends agree with the Monte
        // Carlo interval's within the numerical tolerance delta = 1/2 10^l of u written with one
        // significant digit, as U is printed (the default budget: noise from the data, Table 1,
        // 0-5 ms pedal). S, S_norm and the lateral deviation are named: the path length and the
        // largest offset of noisy positions are biased up (second order), and the Monte Carlo
        // interval shows that bias as a shift of a few millimetres that the linear model omits
        // (docs/uncertainty.md U8 says why the GUM interval stands): for them the ends agree
        // within 2 delta or half the record's last digit (5 mm), whichever is larger.
        QFETCH(QString, source);
        RecordedRun log;
        TestConditions cond = conditions({});
        if (source == QLatin1String("sample")) {
            const QString path = QStringLiteral(BRAKELAB_TEST_DATA_DIR "/../../resources/samples/demo_session.csv");
            Result<RecordedRun> r = formats::readLogFile(path, {});
            QVERIFY2(r, r ? "" : qPrintable(r.error().toString()));
            log = std::move(r).value();
            cond.laneWidthM = 2.5; // the sample session's form
        } else {
            sim::SimConfig cfg = source == QLatin1String("gm") ? correlatedConfig() : whiteConfig();
            cfg.runs = 2;
            cfg.seed += 100;
            log = sim::simulate(cfg).run;
        }
        UncertaintyOptions gum;
        UncertaintyOptions mc;
        mc.method = UncertaintyMethod::MonteCarlo;
        cond.uncertainty = gum;
        const Result<LogAnalysis> a = analyzeLog(log, cond);
        cond.uncertainty = mc;
        const Result<LogAnalysis> b = analyzeLog(log, cond);
        QVERIFY(a && b);
        QCOMPARE(a->runs.size(), b->runs.size());
        QVERIFY(!a->runs.empty());
        QString table;
        QStringList failed;
        const std::size_t runs = std::min<std::size_t>(a->runs.size(), 2);
        for (std::size_t i = 0; i < runs; ++i) {
            const RunUncertainty &g = a->runs[i].uncertainty, &m = b->runs[i].uncertainty;
            QVERIFY(m.converged);
            QVERIFY(m.trials >= 20000);
            QCOMPARE(g.method, UncertaintyMethod::Gum);
            QCOMPARE(m.method, UncertaintyMethod::MonteCarlo);
            for (int f = 0; f < kFigures; ++f) {
                const FigureUncertainty &fg = g.figures[f], &fm = m.figures[f];
                if (!std::isfinite(fg.U) || !std::isfinite(fm.U))
                    continue;
                const double delta = 0.5 * std::pow(10.0, std::floor(std::log10(fm.u)));
                const double dLow = std::abs(fg.low - fm.low), dHigh = std::abs(fg.high - fm.high);
                const QString key = QLatin1String(uncertainFigureKey(UncertainFigure(f)));
                table += QStringLiteral("run %1 %2: GUM [%3, %4] u %5, MC [%6, %7] u %8, d_low %9, d_high %10, delta %11\n")
                             .arg(i + 1).arg(key)
                             .arg(fg.low, 0, 'g', 8).arg(fg.high, 0, 'g', 8).arg(fg.u, 0, 'g', 3)
                             .arg(fm.low, 0, 'g', 8).arg(fm.high, 0, 'g', 8).arg(fm.u, 0, 'g', 3)
                             .arg(dLow, 0, 'g', 2).arg(dHigh, 0, 'g', 2).arg(delta, 0, 'g', 2);
                const bool named = f == int(UncertainFigure::BrakingDistance)
                    || f == int(UncertainFigure::CorrectedDistance)
                    || f == int(UncertainFigure::LateralDeviation);
                // The Monte Carlo end's own numerical error (delta) plus the shift, or half the
                // record's last digit (they are printed to 0.01 m), whichever is larger.
                const double tolerance = named ? std::max(2.0 * delta, 0.005) : delta;
                if (dLow > tolerance || dHigh > tolerance)
                    failed << QStringLiteral("run %1 %2").arg(i + 1).arg(key);
            }
        }
        qInfo("%s", qPrintable(table));
        QVERIFY2(failed.isEmpty(), qPrintable(failed.join(u',') + u'\n' + table));
    }

    void transposeOfTheFilter()
    {
        // <F x, y> = <x, F^T y> for random x, y: the adjoint the GUM gradients run through.
        std::mt19937_64 gen(5);
        std::normal_distribution<double> n01;
        for (const int order : { 2, 4, 8 })
            for (const std::size_t len : { std::size_t(7), std::size_t(64), std::size_t(1001) }) {
                const ZeroPhaseFilter f(50.0, 5.0, order);
                std::vector<double> x(len), y(len);
                for (std::size_t i = 0; i < len; ++i) {
                    x[i] = n01(gen);
                    y[i] = n01(gen);
                }
                std::vector<double> fx = x, fty = y;
                f.apply(fx);
                f.applyTranspose(fty);
                double a = 0, b = 0, scale = 0;
                for (std::size_t i = 0; i < len; ++i) {
                    a += fx[i] * y[i];
                    b += x[i] * fty[i];
                    scale += std::abs(fx[i] * y[i]);
                }
                QVERIFY2(std::abs(a - b) <= 1e-12 * scale,
                         qPrintable(QStringLiteral("order %1, n %2: %3 vs %4").arg(order).arg(len).arg(a).arg(b)));
                // A stretch cut out of a longer signal at one end or both: its own operator
                // (no padding at a cut) and that operator's transpose. The cut changes the
                // operator: the padded and the cut filter differ near the cut.
                for (const ZeroPhaseFilter::Ends ends : {ZeroPhaseFilter::Ends{false, true},
                                                         ZeroPhaseFilter::Ends{true, false},
                                                         ZeroPhaseFilter::Ends{false, false}}) {
                    std::vector<double> gx = x, gty = y;
                    f.apply(gx, ends);
                    f.applyTransposeColumns(gty, 1, ends);
                    double c = 0, d = 0, sc = 0, change = 0;
                    for (std::size_t i = 0; i < len; ++i) {
                        c += gx[i] * y[i];
                        d += x[i] * gty[i];
                        sc += std::abs(gx[i] * y[i]);
                        change = std::max(change, std::abs(gx[i] - fx[i]));
                    }
                    QVERIFY2(std::abs(c - d) <= 1e-12 * sc,
                             qPrintable(QStringLiteral("order %1, n %2, ends %3 %4: %5 vs %6")
                                            .arg(order).arg(len).arg(ends.start).arg(ends.end)
                                            .arg(c).arg(d)));
                    QVERIFY(change > 1e-6);
                }
                // Three columns at once give each column's transpose.
                std::vector<double> cols(3 * len);
                for (std::size_t i = 0; i < len; ++i) {
                    cols[3 * i] = y[i];
                    cols[3 * i + 1] = 2.0 * y[i];
                    cols[3 * i + 2] = x[i];
                }
                f.applyTransposeColumns(cols, 3);
                std::vector<double> ftx = x;
                f.applyTranspose(ftx);
                for (std::size_t i = 0; i < len; ++i) {
                    QVERIFY(std::abs(cols[3 * i] - fty[i]) <= 1e-12 * (1 + std::abs(fty[i])));
                    QVERIFY(std::abs(cols[3 * i + 1] - 2.0 * fty[i]) <= 1e-12 * (1 + std::abs(fty[i])));
                    QVERIFY(std::abs(cols[3 * i + 2] - ftx[i]) <= 1e-12 * (1 + std::abs(ftx[i])));
                }
                // More columns than the kernels unroll (16): column by column, the same.
                constexpr std::size_t kWide = 17;
                std::vector<double> wide(kWide * len);
                for (std::size_t i = 0; i < len; ++i)
                    for (std::size_t c = 0; c < kWide; ++c)
                        wide[kWide * i + c] = double(c + 1) * y[i];
                f.applyTransposeColumns(wide, kWide);
                for (std::size_t i = 0; i < len; ++i)
                    for (std::size_t c = 0; c < kWide; ++c)
                        QVERIFY(std::abs(wide[kWide * i + c] - double(c + 1) * fty[i])
                                <= 1e-12 * double(c + 1) * (1 + std::abs(fty[i])));
            }
    }

    void budgetFile()
    {
        // Units of BUDGET.json: km/h, m, deg, s; SI inside.
        const auto b = UncertaintyBudget::fromJson(
            R"({"speed_mpe_kmh": 0.1, "position_mpe_m": 0.02, "heading_mpe_deg": 0.2,
                "time_mpe_s": 2e-6, "pedal_delay_s": [0.001, 0.004],
                "noise": {"position_m": 0.01, "up_m": 0.02, "speed_kmh": 0.072, "heading_deg": 0.1}})");
        QVERIFY2(b, b ? "" : qPrintable(b.error().toString()));
        QCOMPARE(b->speedMpeMps, 0.1 / 3.6);
        QCOMPARE(b->positionMpeM, 0.02);
        QCOMPARE(b->headingMpeDeg, 0.2);
        QCOMPARE(b->timeMpeS, 2e-6);
        QCOMPARE(b->pedalDelayMinS, 0.001);
        QCOMPARE(b->pedalDelayMaxS, 0.004);
        QVERIFY(!b->noiseFromData);
        QCOMPARE(b->noisePositionM, 0.01);
        QCOMPARE(b->noiseUpM, 0.02);
        QCOMPARE(b->noiseSpeedMps, 0.02);
        QCOMPARE(b->noiseHeadingDeg, 0.1);
        // Round trip through its own JSON form.
        const auto again = UncertaintyBudget::fromJsonObject(b->toJson());
        QVERIFY(again);
        QCOMPARE(again->speedMpeMps, b->speedMpeMps);
        QCOMPARE(again->positionMpeM, b->positionMpeM);
        QCOMPARE(again->pedalDelayMaxS, b->pedalDelayMaxS);
        QCOMPARE(again->noiseSpeedMps, b->noiseSpeedMps);
        QCOMPARE(again->noiseFromData, b->noiseFromData);
        // Defaults: GB/T 44415 Table 1 and 5.4.2.3, noise from the data.
        const auto d = UncertaintyBudget::fromJson("{}");
        QVERIFY(d);
        QCOMPARE(d->speedMpeMps, 0.25 / 3.6);
        QCOMPARE(d->positionMpeM, 0.025);
        QCOMPARE(d->headingMpeDeg, 0.3);
        QCOMPARE(d->timeMpeS, 1e-6);
        QCOMPARE(d->pedalDelayMaxS, 0.005);
        QVERIFY(d->noiseFromData);
        // Mistakes are named.
        for (const char *bad : { R"({"speed_mpe": 0.1})", R"({"position_mpe_m": -1})",
                                 R"({"pedal_delay_s": [0.004, 0.001]})", R"({"noise": "guess"})",
                                 R"({"noise": {"position_m": "x"}})", "[1, 2]", "not json" }) {
            const auto r = UncertaintyBudget::fromJson(bad);
            QVERIFY2(!r, bad);
            QVERIFY(!r.error().detail.isEmpty());
        }
    }

    void monteCarloIsDeterministicWhateverTheThreads()
    {
        sim::SimConfig cfg = whiteConfig();
        cfg.runs = 1;
        const sim::SimulatedSession s = sim::simulate(cfg);
        UncertaintyOptions u;
        u.method = UncertaintyMethod::MonteCarlo;
        u.trials = 2000;
        u.seed = 42;
        QByteArray first;
        for (const char *threads : { "1", "2", "3" }) {
            qputenv("BRAKELAB_THREADS", threads);
            const Result<LogAnalysis> a = analyzeLog(s.run, conditions(u));
            QVERIFY(a);
            const QByteArray json = QJsonDocument(uncertaintyToJson(a->runs.front().uncertainty))
                                        .toJson(QJsonDocument::Compact);
            if (first.isEmpty())
                first = json;
            QCOMPARE(json, first);
        }
        qunsetenv("BRAKELAB_THREADS");
        // Another seed gives other trials.
        u.seed = 43;
        const Result<LogAnalysis> b = analyzeLog(s.run, conditions(u));
        QVERIFY(b);
        QVERIFY(QJsonDocument(uncertaintyToJson(b->runs.front().uncertainty)).toJson(QJsonDocument::Compact)
                != first);
    }

    void monteCarloCanBeCancelled()
    {
        sim::SimConfig cfg = whiteConfig();
        cfg.runs = 2;
        const sim::SimulatedSession s = sim::simulate(cfg);
        UncertaintyOptions u;
        u.method = UncertaintyMethod::MonteCarlo;
        double last = 0;
        int calls = 0;
        u.progress = [&](double f) {
            last = f;
            return ++calls < 3;
        };
        const Result<LogAnalysis> a = analyzeLog(s.run, conditions(u));
        QVERIFY(!a);
        QCOMPARE(a.error().code, ErrorCode::Cancelled);
        // The chunks running on the other cores when it was cancelled still report.
        QVERIFY2(calls >= 3 && calls <= 8, qPrintable(QString::number(calls)));
        QVERIFY(last > 0 && last < 0.5);
    }

    void guardedDecisionRule_data()
    {
        QTest::addColumn<double>("distance");
        QTest::addColumn<double>("mfdd");
        QTest::addColumn<int>("distanceStatus");
        QTest::addColumn<int>("mfddStatus");
        QTest::addColumn<int>("overall");
        // Limits: S <= 19.0 m, MFDD >= 5.8 m/s^2; u(S) = 0.05 m (U = 0.1 m), u(MFDD) = 0.05 (U 0.1).
        const int P = int(CheckStatus::Pass), F = int(CheckStatus::Fail),
                  CP = int(CheckStatus::ConditionalPass), CF = int(CheckStatus::ConditionalFail);
        QTest::newRow("both clear") << 18.0 << 6.5 << P << P << P;
        QTest::newRow("distance inside by less than U") << 18.95 << 5.0 << CP << F << CP;
        QTest::newRow("distance outside by less than U") << 19.05 << 5.0 << CF << F << CF;
        QTest::newRow("distance clear, MFDD conditional") << 18.0 << 5.75 << P << CF << P;
        QTest::newRow("both out by more than U") << 19.5 << 5.5 << F << F << F;
        QTest::newRow("on the limit") << 19.0 << 5.0 << CP << F << CP;
    }
    void guardedDecisionRule()
    {
        QFETCH(double, distance);
        QFETCH(double, mfdd);
        QFETCH(int, distanceStatus);
        QFETCH(int, mfddStatus);
        QFETCH(int, overall);
        BrakeRunResult simple = handMadeRun(distance, 0.05, mfdd, 0.05, 19.0, 5.8);
        BrakeRunResult guarded = simple;
        applyDecisionRule(simple, DecisionRule::Simple);
        applyDecisionRule(guarded, DecisionRule::Guarded);
        QCOMPARE(int(findVerdict(guarded, "distance")->status), distanceStatus);
        QCOMPARE(int(findVerdict(guarded, "mfdd")->status), mfddStatus);
        QCOMPARE(int(guarded.overall), overall);
        // Simple acceptance keeps the plain verdicts of the measured values.
        QCOMPARE(findVerdict(simple, "distance")->status,
                 distance <= 19.0 ? CheckStatus::Pass : CheckStatus::Fail);
        QCOMPARE(simple.overall, distance <= 19.0 || mfdd >= 5.8 ? CheckStatus::Pass : CheckStatus::Fail);
        for (const BrakeRunResult *r : { &simple, &guarded }) {
            const VerdictResult *d = findVerdict(*r, "distance");
            QCOMPARE(d->rule, r == &simple ? DecisionRule::Simple : DecisionRule::Guarded);
            // The probability of conformance of a normal measurand: Phi((limit - x) / u).
            QVERIFY(std::abs(d->conformanceProbability - normalCdf((19.0 - distance) / 0.05)) < 1e-12);
        }
        // Never a plain pass when a statement is conditional.
        if (overall == int(CheckStatus::ConditionalPass) || overall == int(CheckStatus::ConditionalFail))
            QVERIFY(guarded.overall != CheckStatus::Pass);
    }

    void sampleQuantilesAreThoseOfTheSortedSample_data()
    {
        QTest::addColumn<int>("kind");
        QTest::addColumn<int>("count");
        QTest::newRow("normal, 4000") << 0 << 4000;
        QTest::newRow("normal, 100 000") << 0 << 100000;
        QTest::newRow("folded normal (|x|), 4000") << 1 << 4000;
        QTest::newRow("one far outlier (all but it in one bucket)") << 2 << 4000;
        QTest::newRow("ties: four values") << 3 << 4001;
        QTest::newRow("all equal") << 4 << 500;
        QTest::newRow("two values") << 0 << 2;
        QTest::newRow("three values") << 0 << 3;
        QTest::newRow("with NaN and infinities left out") << 5 << 4000;
        QTest::newRow("range whose reciprocal overflows") << 6 << 1000;
    }
    void sampleQuantilesAreThoseOfTheSortedSample()
    {
        QFETCH(int, kind);
        QFETCH(int, count);
        std::mt19937_64 gen(20261216u + std::uint64_t(kind * 7 + count));
        std::normal_distribution<double> normal(3.0, 0.02);
        std::vector<double> v(static_cast<std::size_t>(count));
        for (std::size_t k = 0; k < v.size(); ++k) {
            double x = normal(gen);
            switch (kind) {
            case 1: x = std::abs(x - 3.0); break;
            case 2: x = k == 17 ? 1e9 : x; break;
            case 3: x = double(k % 4); break;
            case 4: x = 0.125; break;
            case 5: x = k % 97 == 0 ? std::nan("") : k % 89 == 0 ? (k % 2 ? 1.0 : -1.0) / 0.0 : x; break;
            case 6: x = k % 2 ? 5e-324 : 0.0; break;
            default: break;
            }
            v[k] = x;
        }
        // Reference: the finite values sorted, p (n - 1) interpolated between neighbours.
        std::vector<double> sorted;
        for (double x : v)
            if (std::isfinite(x))
                sorted.push_back(x);
        std::sort(sorted.begin(), sorted.end());
        const std::size_t n = sorted.size();
        auto quantile = [&](double p) {
            const double x = p * double(n - 1);
            const std::size_t i = std::min(std::size_t(x), n - 2);
            return sorted[i] + (x - double(i)) * (sorted[i + 1] - sorted[i]);
        };
        double mean = 0.0;
        for (double x : sorted)
            mean += x;
        mean /= double(n);
        const SampleStats st = sampleStats(v);
        QCOMPARE(st.low, quantile(0.025)); // exact: the same order statistics, the same arithmetic
        QCOMPARE(st.high, quantile(0.975));
        QVERIFY(std::abs(st.mean - mean) <= 1e-12 * std::max(1.0, std::abs(mean)));
        if (kind == 4)
            QCOMPARE(st.u, 0.0);
        QVERIFY(st.low <= st.high);
    }

    void normalDistributionFunction()
    {
        // Hand values: Phi(0) = 1/2, Phi(1.959964) = 0.975, Phi(-1) = 0.158655254.
        QVERIFY(std::abs(normalCdf(0.0) - 0.5) < 1e-15);
        QVERIFY(std::abs(normalCdf(1.959963985) - 0.975) < 1e-9);
        QVERIFY(std::abs(normalCdf(-1.0) - 0.158655253931) < 1e-10);
    }
};

QTEST_GUILESS_MAIN(TestUncertainty)
#include "tst_uncertainty.moc"
