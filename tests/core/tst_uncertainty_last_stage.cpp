// SPDX-License-Identifier: GPL-3.0-or-later
// The GUM's last stage in closed form (docs/uncertainty.md U8): the stop offset d = |X| and the
// lateral deviation max(|Lat|, |X|) of a normal plus one rectangular input, against a large
// sample of the same model drawn here with the standard library's generators (independent of
// core/analysis and of its random numbers), and the coverage of d and the lateral deviation on
// simulated runs without lane inputs, where the GUM takes the closed form.
#include "core/analysis/brake_analysis.h"
#include "core/analysis/uncertainty_last_stage.h"
#include "core/sim/braking_simulator.h"

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using namespace brakelab::core;

namespace {

/// The models of the test: the first four as the one-hour log of bench_decode gives them (the
/// position MPE across as the rectangular input, noise correlated between X and Lat), then the
/// corners: no rectangular input, X without a normal part, Lat fixed by X, Lat far out, a
/// normal part larger than the rectangular one, opposite signs.
struct Case {
    const char *name;
    double muX, muL, sdX, sdL, rho, rectX, rectL;
};

const Case kCases[] = {
    {"log run 1: Lat = X, correlated", 0.02617, 0.02617, 0.0036, 0.0036, 0.999, 0.025, 0.02445},
    {"log run 4", -0.04999, -0.05047, 0.003643, 0.003616, 0.533, 0.025, 0.02342},
    {"log run 5, near zero", 0.01045, 0.01265, 0.003671, 0.003455, 0.526, 0.025, 0.03165},
    {"log run 7, at zero", -0.00235, -0.00794, 0.00366, 0.003622, 0.491, 0.025, 0.028},
    {"normal only", 0.001, 0.004, 0.010, 0.012, 0.8, 0.0, 0.0},
    {"X without normal part", 0.004, 0.006, 0.0, 0.003, 0.0, 0.025, 0.01},
    {"Lat fixed by X", 0.01, 0.013, 0.004, 0.004, 1.0, 0.02, 0.02},
    {"Lat far out", 0.002, 0.08, 0.004, 0.005, 0.5, 0.025, 0.022},
    {"normal larger than rectangular", 0.003, -0.002, 0.02, 0.015, 0.3, 0.005, 0.004},
    {"opposite signs", 0.01, -0.02, 0.006, 0.005, -0.3, 0.02, -0.015},
};

OffsetModel modelOf(const Case &c)
{
    OffsetModel m;
    m.meanX = c.muX;
    m.meanLat = c.muL;
    m.varX = c.sdX * c.sdX;
    m.varLat = c.sdL * c.sdL;
    m.covXLat = c.rho * c.sdX * c.sdL;
    m.rectX = c.rectX;
    m.rectLat = c.rectL;
    return m;
}

struct Reference {
    std::vector<double> sorted;
    double sd = 0.0;
    /// The share of the sample at or below x (the empirical distribution function).
    double cdf(double x) const
    {
        return double(std::upper_bound(sorted.begin(), sorted.end(), x) - sorted.begin())
            / double(sorted.size());
    }
};

Reference finish(std::vector<double> v)
{
    Reference r;
    double sum = 0.0;
    for (double x : v)
        sum += x;
    const double mean = sum / double(v.size());
    double ss = 0.0;
    for (double x : v)
        ss += (x - mean) * (x - mean);
    r.sd = std::sqrt(ss / double(v.size() - 1));
    std::sort(v.begin(), v.end());
    r.sorted = std::move(v);
    return r;
}

constexpr std::size_t kSample = 1000000;

} // namespace

class TestUncertaintyLastStage : public QObject
{
    Q_OBJECT
private slots:
    void againstALargeSample_data()
    {
        QTest::addColumn<int>("index");
        for (int i = 0; i < int(std::size(kCases)); ++i)
            QTest::newRow(kCases[i].name) << i;
    }
    /// The closed form against 10^6 draws of the model. The reference's own error decides the
    /// tolerance: at the closed form's 2.5 % and 97.5 % quantiles the sample's share below must
    /// be p within 4 standard errors of a binomial share, 4 sqrt(p (1 - p) / N) = 6.2e-4 (the
    /// 4000 samples the last stage drew before scatter by 2.5e-3 in that share); the standard
    /// deviation within 4 standard errors of a sample standard deviation, at most
    /// 4 sqrt((kurtosis - 1) / (4 N)) u <= 0.3 % of u for these distributions (kurtosis <= 3.6).
    void againstALargeSample()
    {
        QFETCH(int, index);
        const Case &c = kCases[index];
        const OffsetModel m = modelOf(c);
        std::mt19937_64 gen(1000 + quint64(index));
        std::normal_distribution<double> z;
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        std::vector<double> d(kSample), lat(kSample);
        const double residual = c.sdL * std::sqrt(std::max(0.0, 1.0 - c.rho * c.rho));
        for (std::size_t k = 0; k < kSample; ++k) {
            const double z1 = z(gen), z2 = z(gen), v = u(gen);
            const double x = c.muX + c.sdX * z1 + c.rectX * v;
            const double l = c.muL + c.sdL * c.rho * z1 + residual * z2 + c.rectL * v;
            d[k] = std::abs(x);
            lat[k] = std::max(std::abs(l), std::abs(x));
        }
        const double pTol = 4.0 * std::sqrt(0.025 * 0.975 / double(kSample));
        const Reference refs[2] = {finish(std::move(d)), finish(std::move(lat))};
        const DistributionStats got[2] = {stopOffsetStats(m), lateralDeviationStats(m)};
        for (int f = 0; f < 2; ++f) {
            const Reference &r = refs[f];
            const DistributionStats &s = got[f];
            const QString what = QStringLiteral("%1 %2: low %3 (sample share below %4), high %5 "
                                                "(%6), u %7 (sample %8)")
                                     .arg(QLatin1String(c.name))
                                     .arg(QLatin1String(f == 0 ? "d" : "lateral deviation"))
                                     .arg(s.low, 0, 'g', 7)
                                     .arg(r.cdf(s.low), 0, 'f', 5)
                                     .arg(s.high, 0, 'g', 7)
                                     .arg(r.cdf(s.high), 0, 'f', 5)
                                     .arg(s.u, 0, 'g', 7)
                                     .arg(r.sd, 0, 'g', 7);
            qInfo("%s", qPrintable(what));
            QVERIFY2(std::abs(r.cdf(s.low) - 0.025) <= pTol, qPrintable(what));
            QVERIFY2(std::abs(r.cdf(s.high) - 0.975) <= pTol, qPrintable(what));
            QVERIFY2(std::abs(s.u - r.sd) <= 0.003 * r.sd, qPrintable(what));
            QVERIFY(s.low >= 0.0 && s.low < s.high);
        }
    }

    /// The coverage proof of docs/uncertainty.md for d and the lateral deviation where the GUM
    /// takes the closed form (no lane inputs): 50 simulated sessions of 21 runs at 50 Hz, white
    /// noise at the true sigma as the only input (as `coverageOfTheIntervals` of
    /// tst_uncertainty.cpp), the truth from the simulator's continuous model. d: inside the
    /// interval in 93-97 % of the runs. The lateral deviation: 92.0 % on these runs, and 91.9 %
    /// with the last stage sampled as before (measured with the closed form switched off): the
    /// shortfall is the model's (the largest offset of a noisy path is biased up, U8), not the
    /// closed form's, and stays open (docs/uncertainty.md); here it must not fall below 90 %.
    void coverageWithoutLaneInputs()
    {
        int count[2] = {0, 0}, inside[2] = {0, 0}, closed[2] = {0, 0};
        for (int k = 0; k < 50; ++k) {
            sim::SimConfig cfg;
            cfg.rateHz = 50.0;
            cfg.runs = 21;
            cfg.seed = 21000 + quint64(k);
            cfg.initialHeadingDeg = 37.0 + 71.0 * k;
            const sim::SimulatedSession s = sim::simulate(cfg);
            TestConditions cond;
            cond.nominalSpeedMps = 50.0 / 3.6;
            cond.mfddSpecMps2 = 5.8;
            cond.uncertainty.method = UncertaintyMethod::Gum;
            cond.uncertainty.model = 3; // the closed form's model (docs/uncertainty.md U8)
            UncertaintyBudget &b = cond.uncertainty.budget;
            b.speedMpeMps = b.positionMpeM = b.headingMpeDeg = b.timeMpeS = 0.0;
            b.pedalDelayMinS = b.pedalDelayMaxS = 0.0;
            b.noiseFromData = false;
            b.noisePositionM = cfg.sigmaHorizM;
            b.noiseUpM = cfg.sigmaVertM;
            b.noiseSpeedMps = cfg.sigmaSpeedMps;
            b.noiseHeadingDeg = cfg.sigmaHeadingDeg;
            const Result<LogAnalysis> a = analyzeLog(s.run, cond);
            QVERIFY(a.ok());
            QCOMPARE(a->runs.size(), s.truths.size());
            for (std::size_t i = 0; i < s.truths.size(); ++i) {
                const BrakeRunResult &r = a->runs[i];
                QVERIFY(r.valid);
                const double truth[2] = {s.truths[i].stopOffsetM, s.truths[i].lateralDeviationM};
                const UncertainFigure fig[2] = {UncertainFigure::StopOffset,
                                                UncertainFigure::LateralDeviation};
                for (int f = 0; f < 2; ++f) {
                    const FigureUncertainty &fu = r.uncertainty.figures[int(fig[f])];
                    if (!std::isfinite(truth[f]) || !std::isfinite(fu.U))
                        continue;
                    ++count[f];
                    closed[f] += fu.monteCarlo ? 1 : 0;
                    inside[f] += truth[f] >= fu.low && truth[f] <= fu.high ? 1 : 0;
                }
            }
        }
        for (int f = 0; f < 2; ++f) {
            const double rate = double(inside[f]) / count[f];
            const QString what = QStringLiteral("%1: %2 of %3 inside (%4 %), %5 by the last stage")
                                     .arg(QLatin1String(f == 0 ? "d" : "lateral deviation"))
                                     .arg(inside[f])
                                     .arg(count[f])
                                     .arg(100.0 * rate, 0, 'f', 1)
                                     .arg(closed[f]);
            qInfo("%s", qPrintable(what));
            QVERIFY2(count[f] >= 1000, qPrintable(what));
            QVERIFY2(closed[f] >= 500, qPrintable(what)); // the closed form is what is tested
            QVERIFY2(rate >= (f == 0 ? 0.93 : 0.90) && rate <= 0.97, qPrintable(what));
        }
    }

    /// By hand: X uniform on [-a, a] (no normal part): P(|X| <= t) = t / a, so the quantiles are
    /// 0.025 a and 0.975 a and u = a / sqrt(12) (|X| is uniform on [0, a]).
    void uniformThroughZeroByHand()
    {
        OffsetModel m;
        m.rectX = 0.025;
        const DistributionStats s = stopOffsetStats(m);
        QVERIFY(std::abs(s.low - 0.025 * 0.025) < 1e-12);
        QVERIFY(std::abs(s.high - 0.975 * 0.025) < 1e-12);
        QVERIFY(std::abs(s.u - 0.025 / std::sqrt(12.0)) < 1e-12);
        // Lat = X exactly (the same input, no normal part): the lateral deviation is d.
        m.rectLat = 0.025;
        const DistributionStats l = lateralDeviationStats(m);
        QVERIFY2(std::abs(l.low - s.low) < 1e-9, qPrintable(QString::number(l.low)));
        QVERIFY2(std::abs(l.high - s.high) < 1e-9, qPrintable(QString::number(l.high)));
        QVERIFY2(std::abs(l.u - s.u) < 1e-6 * s.u, qPrintable(QString::number(l.u)));
    }

    /// By hand: X normal far from zero (mu = 10 sigma): |X| is X, the interval mu -+ 1.96 sigma.
    void farFromZeroIsLinear()
    {
        OffsetModel m;
        m.meanX = 0.1;
        m.varX = 0.01 * 0.01;
        const DistributionStats s = stopOffsetStats(m);
        QVERIFY(std::abs(s.low - (0.1 - 1.959963984540054 * 0.01)) < 1e-9);
        QVERIFY(std::abs(s.high - (0.1 + 1.959963984540054 * 0.01)) < 1e-9);
        QVERIFY(std::abs(s.u - 0.01) < 1e-9);
    }
};

QTEST_GUILESS_MAIN(TestUncertaintyLastStage)
#include "tst_uncertainty_last_stage.moc"
