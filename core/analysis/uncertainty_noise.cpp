// SPDX-License-Identifier: GPL-3.0-or-later
// The receiver's noise from the data (docs/uncertainty.md U3, type A evaluation, JJF 1059.1-2012
// 4.3): the white part from the steady windows' residuals, the random walk from the standstills'
// variograms, pooled over the runs of a log.
#include "core/analysis/uncertainty_internal.h"

#include "core/analysis/brake_analysis.h"
#include "core/parallel.h"

#include <algorithm>
#include <cmath>

namespace brakelab::core {

namespace uncertainty_internal {

namespace {

using namespace clause7;

constexpr double kStandstillMaxS = 6.0; // standstill used for the noise estimate

/// Residual variance of y about a polynomial of the given degree in t over [from, to) (NaN
/// entries make it NaN).
double residualVariance(std::span<const double> t, std::span<const double> y, std::size_t from,
                        std::size_t to, int degree)
{
    const Eigen::Index n = Eigen::Index(to - from);
    if (n <= degree + 2)
        return kNaN;
    Eigen::MatrixXd A(n, degree + 1);
    Eigen::VectorXd b(n);
    const double tc = 0.5 * (t[from] + t[to - 1]);
    for (Eigen::Index i = 0; i < n; ++i) {
        const double dt = t[from + std::size_t(i)] - tc;
        double p = 1.0;
        for (int k = 0; k <= degree; ++k, p *= dt)
            A(i, k) = p;
        b(i) = y[from + std::size_t(i)];
        if (!std::isfinite(b(i)))
            return kNaN;
    }
    const Eigen::VectorXd x = A.colPivHouseholderQr().solve(b);
    return (A * x - b).squaredNorm() / double(n - degree - 1);
}

/// The variogram D(lag) = mean (y_(i+m) - y_i)^2 of a standstill: d1 at a short lag (three
/// epochs, almost all white) and dL at half the standstill's length, `lag` seconds further. For
/// white noise plus a random walk D(lag) = 2 s^2 + kappa lag, so kappa = (dL - d1) / lag.
/// `pairs` weighs it among several standstills.
void standstillVariogram(std::span<const double> t, std::span<const double> y, std::size_t from,
                         std::size_t to, double &d1, double &dL, double &lag, double &pairs)
{
    d1 = dL = lag = kNaN;
    pairs = 0.0;
    const std::size_t n = to - from;
    if (n < 8)
        return;
    for (std::size_t k = from; k < to; ++k)
        if (!std::isfinite(y[k]))
            return;
    auto variogram = [&](std::size_t l) {
        double s = 0.0;
        for (std::size_t k = from; k + l < to; ++k)
            s += (y[k + l] - y[k]) * (y[k + l] - y[k]);
        return s / double(n - l);
    };
    // Three epochs: past the neighbours the receiver's own smoothing may correlate, and too short
    // for the slow part to show. One lag, not the largest of several: the largest of noisy
    // estimates is biased up, by as much as a weak drift adds at the long lag.
    const std::size_t lag1 = 3;
    d1 = variogram(lag1);
    const std::size_t lagL = n / 2;
    dL = variogram(lagL);
    lag = (t[from + lagL] - t[from]) - (t[from + lag1] - t[from]);
    pairs = double(n - lagL);
}

/// The sums behind the noise estimate of one run or of all the runs of a log (U3): residual
/// sums of squares of the steady windows with their degrees of freedom, and the standstills'
/// variograms weighted by their pairs.
struct NoiseStats {
    struct Channel {
        double ss = 0.0, dof = 0.0;           ///< steady window: residuals
        double d1 = 0.0, dL = 0.0, lag = 0.0; ///< standstill: pair-weighted sums
        double pairs = 0.0;
        void addSteady(double variance, double n)
        {
            if (std::isfinite(variance) && n > 0) {
                ss += variance * n;
                dof += n;
            }
        }
    };
    Channel h, u, v, psi;
    bool standstill = false;
    bool dualAntenna = false;
    void add(const NoiseStats &o)
    {
        for (auto [a, b] : {std::pair{&h, &o.h}, {&u, &o.u}, {&v, &o.v}, {&psi, &o.psi}}) {
            a->ss += b->ss;
            a->dof += b->dof;
            a->d1 += b->d1;
            a->dL += b->dL;
            a->lag += b->lag;
            a->pairs += b->pairs;
        }
        standstill = standstill || o.standstill;
        dualAntenna = dualAntenna || o.dualAntenna;
    }
};

/// Adds what one run's steady window and standstill tell of the noise.
void addNoiseStats(NoiseStats &s, const RawChannels &raw, const Channels &c, const RunFigures &f,
                   std::size_t spanEnd)
{
    const std::size_t w0 = f.window.w0, a = f.window.a;
    const std::span<const double> t(raw.t), e(raw.e), n(raw.n), u(raw.u), v(raw.v), psi(c.rawPsi);
    // The steady window: smooth motion, residuals of a quadratic (position) or a line (speed,
    // heading) are noise.
    const double m = double(a > w0 ? a - w0 : 0);
    s.h.addSteady(residualVariance(t, e, w0, a, 2), m - 3);
    s.h.addSteady(residualVariance(t, n, w0, a, 2), m - 3);
    s.u.addSteady(residualVariance(t, u, w0, a, 2), m - 3);
    s.v.addSteady(residualVariance(t, v, w0, a, 1), m - 2);
    s.psi.addSteady(residualVariance(t, psi, w0, a, 1), m - 2);
    // The standstill after the stop: constant position, the variogram shows the white part and
    // the random-walk growth.
    if (!f.stopped)
        return;
    std::size_t s1 = f.e0;
    while (s1 < spanEnd && c.block[s1] == c.block[f.e0] && raw.v[s1] < kStopSpeedMps
           && t[s1] - t[f.e0] <= kStandstillMaxS)
        ++s1;
    if (s1 <= f.e0 || t[s1 - 1] - t[f.e0] < 0.8)
        return;
    auto add = [&](NoiseStats::Channel &ch, std::span<const double> y) {
        double d1, dL, lag, pairs;
        standstillVariogram(t, y, f.e0, s1, d1, dL, lag, pairs);
        if (!std::isfinite(d1))
            return false;
        ch.d1 += d1 * pairs;
        ch.dL += dL * pairs;
        ch.lag += lag * pairs;
        ch.pairs += pairs;
        return true;
    };
    const bool he = add(s.h, e), hn = add(s.h, n);
    s.standstill = s.standstill || he || hn;
    add(s.u, u);
    if (c.psiSource[f.e0] == HeadingSource::DualAntenna) {
        s.dualAntenna = true;
        add(s.psi, psi);
    }
}

NoiseModel noiseFromStats(const NoiseStats &s)
{
    NoiseModel m;
    m.fromData = true;
    m.standstillUsed = s.standstill;
    auto white = [](const NoiseStats::Channel &ch) {
        const double steady = ch.dof > 0 ? ch.ss / ch.dof : 0.0;
        const double still = ch.pairs > 0 ? 0.5 * ch.d1 / ch.pairs : 0.0;
        return std::max(steady, still);
    };
    auto drift = [](const NoiseStats::Channel &ch) {
        return ch.lag > 0 ? std::max(0.0, (ch.dL - ch.d1) / ch.lag) : 0.0;
    };
    m.positionM = std::sqrt(white(s.h));
    m.upM = std::sqrt(white(s.u));
    m.speedMps = std::sqrt(white(s.v));
    m.headingDeg = std::sqrt(white(s.psi));
    m.positionDriftM2PerS = drift(s.h);
    m.upDriftM2PerS = drift(s.u);
    m.headingDriftDeg2PerS = s.dualAntenna ? drift(s.psi) : 0.0;
    return m;
}


} // namespace

NoiseModel estimateNoise(const RawChannels &raw, const Channels &c, const RunFigures &f,
                         std::size_t spanEnd, const UncertaintyBudget &budget)
{
    NoiseModel m;
    if (!budget.noiseFromData) {
        m.positionM = budget.noisePositionM;
        m.upM = budget.noiseUpM;
        m.speedMps = budget.noiseSpeedMps;
        m.headingDeg = budget.noiseHeadingDeg;
        return m;
    }
    NoiseStats s;
    addNoiseStats(s, raw, c, f, spanEnd);
    return noiseFromStats(s);
}

} // namespace uncertainty_internal

using namespace uncertainty_internal;

NoiseModel estimateLogNoise(const RawChannels &raw, const Channels &c,
                            const std::vector<std::pair<std::size_t, std::size_t>> &spans,
                            const std::vector<const RunFigures *> &figures)
{
    // Each run's statistics on all cores, added in the runs' order.
    const std::size_t count = std::min(spans.size(), figures.size());
    std::vector<NoiseStats> each(count);
    parallelItems(count, [&](std::size_t i) {
        const RunFigures &f = *figures[i];
        if (f.window.inside && f.window.count >= 2)
            addNoiseStats(each[i], raw, c, f, spans[i].second);
    });
    NoiseStats s;
    for (const NoiseStats &x : each)
        s.add(x);
    return noiseFromStats(s);
}

} // namespace brakelab::core
