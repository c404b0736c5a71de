// SPDX-License-Identifier: GPL-3.0-or-later
// The GUM's non-linear last stage without sampling (docs/uncertainty.md U8): the stop offset
// d = |X| and the lateral deviation max(|Lat|, |X|) of GB/T 44415-2024 7.7.1 from the linear
// model of X and Lat (a normal part and one rectangular input), by their distribution functions
// (JJF 1059.1-2012 / GUM 5.1: the propagation of the distributions, here exact up to the
// quadrature of one smooth integral).
#include "core/analysis/uncertainty_last_stage.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace brakelab::core {

namespace {

constexpr double kInvSqrt2 = 0.70710678118654752;
constexpr double kInvSqrt2Pi = 0.39894228040143268;
constexpr double kLowP = 0.025, kHighP = 0.975;

double normCdf(double x)
{
    return 0.5 * std::erfc(-x * kInvSqrt2);
}

double normPdf(double x)
{
    return kInvSqrt2Pi * std::exp(-0.5 * x * x);
}

/// G(y) = y Phi(y) + phi(y), the integral of Phi up to y. Beyond |y| = 9 it is max(y, 0) to
/// within 1e-20.
double integralOfCdf(double y)
{
    if (y < -9.0)
        return 0.0;
    if (y > 9.0)
        return y;
    return y * normCdf(y) + normPdf(y);
}

/// x in [lo, hi] where f(x) = p, f increasing: regula falsi with the Illinois modification
/// (the end that stays has its value halved), to a bracket of tol.
template<class F>
double solveIncreasing(const F &f, double p, double lo, double hi, double tol, double ftol = 1e-13)
{
    double flo = f(lo) - p, fhi = f(hi) - p;
    if (flo >= 0.0)
        return lo;
    if (fhi <= 0.0)
        return hi;
    int side = 0;
    for (int i = 0; i < 200 && hi - lo > tol; ++i) {
        double x = (lo * fhi - hi * flo) / (fhi - flo);
        if (!(x > lo && x < hi))
            x = 0.5 * (lo + hi);
        const double fx = f(x) - p;
        if (std::abs(fx) <= ftol) // the distribution function's own accuracy
            return x;
        if (fx > 0.0) {
            hi = x;
            fhi = fx;
            if (side == 1)
                flo *= 0.5;
            side = 1;
        } else {
            lo = x;
            flo = fx;
            if (side == -1)
                fhi *= 0.5;
            side = -1;
        }
    }
    return lo - flo * (hi - lo) / (fhi - flo);
}

/// The Gauss-Legendre rule of 6 nodes on [-1, 1] (exact for polynomials of degree 11).
struct GaussLegendre6 {
    static constexpr std::array<double, 6> x{-0.9324695142031521, -0.6612093864662645,
                                             -0.2386191860831969, 0.2386191860831969,
                                             0.6612093864662645,  0.9324695142031521};
    static constexpr std::array<double, 6> w{0.1713244923791704, 0.3607615730481386,
                                             0.4679139345726910, 0.4679139345726910,
                                             0.3607615730481386, 0.1713244923791704};
};

/// The integral of f over [a, b] split at the sorted points `cuts` (inside or not), 6 nodes per
/// piece.
template<class F, std::size_t N>
double integratePieces(const F &f, double a, double b, std::array<double, N> cuts)
{
    std::sort(cuts.begin(), cuts.end());
    double sum = 0.0, from = a;
    auto piece = [&](double lo, double hi) {
        const double h = 0.5 * (hi - lo), c = 0.5 * (hi + lo);
        double s = 0.0;
        for (std::size_t i = 0; i < 6; ++i)
            s += GaussLegendre6::w[i] * f(c + h * GaussLegendre6::x[i]);
        return h * s;
    };
    for (double x : cuts)
        if (x > from && x < b) {
            sum += piece(from, x);
            from = x;
        }
    return sum + piece(from, b);
}

// ---- d = |X| --------------------------------------------------------------------------------

/// X = mu + sigma Z + a U, Z standard normal, U uniform on [-1, 1].
struct NormalPlusRect {
    double mu = 0.0, sigma = 0.0, a = 0.0;

    explicit NormalPlusRect(double m, double var, double rect)
        : mu(m), sigma(std::sqrt(std::max(0.0, var))), a(std::abs(rect))
    {
        // A rectangular part below 1e-5 of the normal one changes the shape by (a / sigma)^4:
        // normal with the same variance (and no cancellation in the differences below).
        if (a <= 1e-5 * sigma) {
            sigma = std::sqrt(sigma * sigma + a * a / 3.0);
            a = 0.0;
        }
        if (sigma <= 1e-12 * a)
            sigma = 0.0;
    }
    bool degenerate() const { return sigma == 0.0 && a == 0.0; }
    /// P(X <= x).
    double cdf(double x) const
    {
        if (a == 0.0)
            return normCdf((x - mu) / sigma);
        if (sigma == 0.0)
            return std::clamp((x - mu + a) / (2.0 * a), 0.0, 1.0);
        return std::clamp(sigma / (2.0 * a)
                              * (integralOfCdf((x - mu + a) / sigma)
                                 - integralOfCdf((x - mu - a) / sigma)),
                          0.0, 1.0);
    }
    /// E|X|: the folded normal's mean h(m) = m (2 Phi(m / sigma) - 1) + 2 sigma phi(m / sigma)
    /// averaged over m in [mu - a, mu + a] with its antiderivative
    /// H(m) = (m^2 + sigma^2) (Phi(m / sigma) - 1/2) + sigma m phi(m / sigma).
    double meanAbs() const
    {
        if (a == 0.0)
            return mu * (2.0 * normCdf(mu / sigma) - 1.0) + 2.0 * sigma * normPdf(mu / sigma);
        if (sigma == 0.0)
            return ((mu + a) * std::abs(mu + a) - (mu - a) * std::abs(mu - a)) / (4.0 * a);
        auto H = [&](double m) {
            return (m * m + sigma * sigma) * (normCdf(m / sigma) - 0.5)
                + sigma * m * normPdf(m / sigma);
        };
        return (H(mu + a) - H(mu - a)) / (2.0 * a);
    }
    double meanSquare() const { return mu * mu + sigma * sigma + a * a / 3.0; }
    double reach() const { return std::abs(mu) + a + 10.0 * sigma; }
};

} // namespace

DistributionStats stopOffsetStats(const OffsetModel &m)
{
    const NormalPlusRect x(m.meanX, m.varX, m.rectX);
    DistributionStats s;
    if (x.degenerate()) {
        s.low = s.high = std::abs(x.mu);
        return s;
    }
    const auto cdf = [&](double t) { return x.cdf(t) - x.cdf(-t); };
    const double top = x.reach(), tol = 1e-10 * top;
    s.low = solveIncreasing(cdf, kLowP, 0.0, top, tol);
    s.high = solveIncreasing(cdf, kHighP, 0.0, top, tol);
    const double mean = x.meanAbs();
    s.u = std::sqrt(std::max(0.0, x.meanSquare() - mean * mean));
    return s;
}

DistributionStats lateralDeviationStats(const OffsetModel &m)
{
    // X = muX + sigmaX z + cX U; Lat = muL + beta z + s w + cL U (z, w standard normal, U
    // uniform on [-1, 1], independent): Lat's normal part given X's.
    const double muX = m.meanX, muL = m.meanLat, cX = m.rectX, cL = m.rectLat;
    const double sdL = std::sqrt(std::max(0.0, m.varLat));
    const double scale = std::abs(cX) + std::abs(cL) + std::sqrt(std::max(0.0, m.varX)) + sdL;
    DistributionStats out;
    if (!(scale > 0.0)) {
        out.low = out.high = std::max(std::abs(muX), std::abs(muL));
        return out;
    }
    double sigmaX = std::sqrt(std::max(0.0, m.varX)), beta = 0.0, s2 = m.varLat;
    if (sigmaX > 1e-12 * scale) {
        beta = m.covXLat / sigmaX;
        s2 = m.varLat - m.covXLat * m.covXLat / m.varX;
    } else {
        sigmaX = 0.0;
    }
    // A vanishing conditional spread (Lat fixed by X and U) as a step 1e-12 of the scale wide.
    const double s = std::max(std::sqrt(std::max(0.0, s2)), 1e-12 * scale);

    // integral over u in [u1, u2] of Phi((k - u cL) / s).
    auto integralOverU = [&](double k, double u1, double u2) {
        const double du = u2 - u1;
        if (std::abs(cL) * du <= 1e-7 * s)
            return du * normCdf((k - 0.5 * (u1 + u2) * cL) / s);
        return s / cL * (integralOfCdf((k - u1 * cL) / s) - integralOfCdf((k - u2 * cL) / s));
    };
    // P(|X| <= t, |Lat| <= t | z): U restricted by |X| <= t, Lat's normal part in closed form.
    auto given = [&](double z, double t) {
        const double x0 = muX + sigmaX * z, l0 = muL + beta * z;
        double u1 = -1.0, u2 = 1.0;
        if (cX != 0.0) {
            const double ua = (-t - x0) / cX, ub = (t - x0) / cX;
            u1 = std::max(-1.0, std::min(ua, ub));
            u2 = std::min(1.0, std::max(ua, ub));
        } else if (std::abs(x0) > t) {
            return 0.0;
        }
        if (u2 <= u1)
            return 0.0;
        return 0.5 * (integralOverU(t - l0, u1, u2) - integralOverU(-t - l0, u1, u2));
    };
    constexpr double kZ = 6.5; // beyond, the normal's mass is below 1e-10
    // The normal weight resolved to 2e-7 (6 nodes on pieces 3 wide, 3.5 in the tails).
    auto cdf = [&](double t) {
        if (sigmaX == 0.0)
            return given(0.0, t);
        const double reach = t + std::abs(cX);
        const double zlo = std::max(-kZ, (-reach - muX) / sigmaX);
        const double zhi = std::min(kZ, (reach - muX) / sigmaX);
        if (zhi <= zlo)
            return 0.0;
        // The kinks: where the interval of U reaches -1 or 1.
        const std::array<double, 7> cuts{(t - cX - muX) / sigmaX, (t + cX - muX) / sigmaX,
                                         (-t - cX - muX) / sigmaX, (-t + cX - muX) / sigmaX,
                                         -3.0, 0.0, 3.0};
        return std::clamp(
            integratePieces([&](double z) { return normPdf(z) * given(z, t); }, zlo, zhi, cuts),
            0.0, 1.0);
    };
    const double sdX = std::sqrt(std::max(0.0, m.varX));
    const double top = std::max(std::abs(muX) + std::abs(cX) + 8.0 * sdX,
                                std::abs(muL) + std::abs(cL) + 8.0 * sdL);
    // Brackets from the marginals, in closed form: M >= |X| and M >= |Lat|, so F_M <= F_|X| and
    // F_M <= F_|Lat|; and F_M >= F_|X| + F_|Lat| - 1 (Bonferroni).
    const NormalPlusRect x(muX, m.varX, cX), l(muL, m.varLat, cL);
    const auto cdfD = [&](double t) { return x.cdf(t) - x.cdf(-t); };
    const auto cdfL = [&](double t) { return l.cdf(t) - l.cdf(-t); };
    const auto both = [&](double t) { return cdfD(t) + cdfL(t); };
    const double tol = 1e-8 * top;
    auto quantile = [&](double p) {
        const double lo = std::max(solveIncreasing(cdfD, p, 0.0, top, tol),
                                   solveIncreasing(cdfL, p, 0.0, top, tol));
        const double hi = std::max(lo, solveIncreasing(both, 1.0 + p, 0.0, top, tol));
        // The quadrature is good to about 2e-7 of the distribution function (1e-8 of the
        // figure's scale at the quantiles' densities).
        return solveIncreasing(cdf, p, lo, hi, tol, 1e-8);
    };
    out.low = quantile(kLowP);
    out.high = quantile(kHighP);
    // The moments of M from those of the larger of |X| and |Lat| (B, in closed form) and
    // E M - E B = int (F_B - F_M), E M^2 - E B^2 = int 2 t (F_B - F_M) over [0, top] (M >= B:
    // the integrand is P(B <= t < M) >= 0), split where F_M changes fastest.
    const bool baseX = x.meanAbs() >= l.meanAbs();
    const NormalPlusRect &base = baseX ? x : l;
    const auto cdfBase = [&](double t) { return baseX ? cdfD(t) : cdfL(t); };
    double m1 = base.meanAbs(), m2 = base.meanSquare();
    const double w = out.high - out.low;
    std::array<double, 6> edges{0.0, out.low, 0.5 * (out.low + out.high), out.high,
                                out.high + w, top};
    std::sort(edges.begin(), edges.end());
    // 4 nodes per piece: the integrand is smooth and small (the moments need 1e-4 of u).
    static constexpr std::array<double, 4> gx{-0.8611363115940526, -0.3399810435848563,
                                              0.3399810435848563, 0.8611363115940526};
    static constexpr std::array<double, 4> gw{0.3478548451374538, 0.6521451548625461,
                                              0.6521451548625461, 0.3478548451374538};
    for (std::size_t j = 0; j + 1 < edges.size(); ++j) {
        const double lo = edges[j], hi = std::min(edges[j + 1], top);
        if (hi <= lo)
            continue;
        const double h = 0.5 * (hi - lo), c = 0.5 * (hi + lo);
        for (std::size_t i = 0; i < gx.size(); ++i) {
            const double t = c + h * gx[i];
            const double between = std::max(0.0, cdfBase(t) - cdf(t));
            m1 += h * gw[i] * between;
            m2 += h * gw[i] * 2.0 * t * between;
        }
    }
    out.u = std::sqrt(std::max(0.0, m2 - m1 * m1));
    return out;
}

} // namespace brakelab::core
