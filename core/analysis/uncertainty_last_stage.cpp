// SPDX-License-Identifier: GPL-3.0-or-later
// The GUM's non-linear last stage without sampling (docs/uncertainty.md U8): the stop offset
// d = |X| and the lateral deviation max(|Lat|, |X|) of GB/T 44415-2024 7.7.1 from the linear
// model of X and Lat (a normal part and one rectangular input), by their distribution functions
// (JJF 1059.1-2012 / GUM 5.1: the propagation of the distributions, here exact up to the
// quadrature of one smooth integral).
#include "core/analysis/uncertainty_last_stage.h"

#include "core/analysis/brake_analysis.h"
#include "core/analysis/uncertainty_internal.h"
#include "core/analysis/uncertainty_rng.h"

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


// ---- The last stage of a run's GUM evaluation ----------------------------------------------

namespace uncertainty_internal {

namespace {

using namespace clause7;

/// Samples of the last stage's inputs (yaw, X, Lat: the only quantities the non-linear final
/// figures read, docs U8) from the linear model with the inputs' own distributions: one normal
/// vector (the normal parts together, their marginal) plus every rectangular input that moves
/// one of them. The linear figures keep their normal distribution. Only the rows the figures
/// being sampled read are drawn (`rows`, D of the three); the others keep the estimate.
struct StageDraws {
    std::vector<double> yaw, x, lat; ///< empty where that row is not drawn
};

/// The linear model of the rows being sampled: the expectation (the estimate moved by the
/// rectangular inputs' centres), the normal part's covariance and the rectangular inputs kept as
/// such, as columns of their change at the half-width. One that carries less than a tenth of the
/// variance of each row joins the normal part with its variance (as the linear figures' coverage
/// keeps only the dominant rectangular one, U7): the shape of a small part does not show in the
/// sum.
template<int D>
struct StageModel {
    using Vec = Eigen::Matrix<double, D, 1>;
    using Mat = Eigen::Matrix<double, D, D>;
    Vec shifted;
    Mat cov;
    std::vector<Vec> rect;
};

template<int D>
StageModel<D> stageModel(const QVector &q, const std::vector<Component> &comps,
                         const std::array<int, D> &rows)
{
    using Vec = typename StageModel<D>::Vec;
    StageModel<D> out;
    typename StageModel<D>::Mat &cov = out.cov;
    Vec &shifted = out.shifted;
    cov.setZero();
    Vec finite;
    for (int a = 0; a < D; ++a) {
        finite[a] = std::isfinite(q[rows[std::size_t(a)]]) ? 1.0 : 0.0;
        shifted[a] = q[rows[std::size_t(a)]];
    }
    auto part = [&](const QVector &v) {
        Vec r;
        for (int a = 0; a < D; ++a)
            r[a] = v[rows[std::size_t(a)]];
        return Vec(finite.cwiseProduct(r));
    };
    for (const Component &c : comps)
        if (!c.rect)
            for (int a = 0; a < D; ++a)
                for (int b = 0; b < D; ++b)
                    cov(a, b) += c.cov(rows[std::size_t(a)], rows[std::size_t(b)]);
    cov = finite.asDiagonal() * cov * finite.asDiagonal();
    std::vector<Vec> columns;
    Vec total = cov.diagonal();
    for (const Component &c : comps)
        if (c.rect) {
            const Vec s = part(c.sens);
            shifted += s * c.centre;
            if (s.cwiseAbs().maxCoeff() * c.halfWidth > 0.0) {
                columns.push_back(s * c.halfWidth);
                total += columns.back().cwiseAbs2() / 3.0;
            }
        }
    for (const Vec &col : columns) {
        bool dominant = false;
        for (int a = 0; a < D; ++a)
            dominant = dominant || col[a] * col[a] / 3.0 >= 0.1 * total[a];
        if (dominant)
            out.rect.push_back(col);
        else
            cov += col * col.transpose() / 3.0;
    }
    return out;
}

template<int D>
StageDraws stageSamples(const QVector &q, const std::vector<Component> &comps,
                        const std::array<int, D> &rows, int count, std::uint64_t seed)
{
    using Vec = Eigen::Matrix<double, D, 1>;
    using Mat = Eigen::Matrix<double, D, D>;
    const StageModel<D> model = stageModel<D>(q, comps, rows);
    const Vec &shifted = model.shifted;
    const Mat &cov = model.cov;
    const std::vector<Vec> &rect = model.rect;
    // A square root of the (positive semi-definite) covariance by its eigen-decomposition.
    const Eigen::SelfAdjointEigenSolver<Mat> eig(cov);
    const Mat root = eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
    Rng rng(seed);
    StageDraws out;
    std::array<double *, D> dst;
    for (int a = 0; a < D; ++a) {
        std::vector<double> &v = rows[std::size_t(a)] == QYaw ? out.yaw
            : rows[std::size_t(a)] == QX                       ? out.x
                                                               : out.lat;
        v.resize(static_cast<std::size_t>(count));
        dst[std::size_t(a)] = v.data();
    }
    for (int k = 0; k < count; ++k) {
        Vec z;
        for (int a = 0; a < D; ++a)
            z[a] = rng.normal();
        Vec s = shifted + root * z;
        for (const Vec &r : rect)
            s.noalias() += r * (2.0 * rng.uniform() - 1.0);
        for (int a = 0; a < D; ++a)
            dst[std::size_t(a)][k] = s[a];
    }
    return out;
}

/// d and the lateral deviation (figures 6 and 7) of the last stage from the distributions of
/// X and Lat in closed form (core/analysis/uncertainty_last_stage.h), where the stage's model
/// keeps at most one rectangular input; false (nothing set) otherwise. Lat is not read where it
/// is X (`latIsX`).
bool offsetsInClosedForm(const QVector &q, const std::vector<Component> &comps, bool latIsX,
                         const std::array<double, kUncertainFigureCount> &y, RunUncertainty &out)
{
    OffsetModel om;
    if (latIsX) {
        const StageModel<1> sm = stageModel<1>(q, comps, {QX});
        if (sm.rect.size() > 1)
            return false;
        om.meanX = sm.shifted[0];
        om.varX = sm.cov(0, 0);
        om.rectX = sm.rect.empty() ? 0.0 : sm.rect[0][0];
    } else {
        const StageModel<2> sm = stageModel<2>(q, comps, {QX, QLat});
        if (sm.rect.size() > 1)
            return false;
        om.meanX = sm.shifted[0];
        om.meanLat = sm.shifted[1];
        om.varX = sm.cov(0, 0);
        om.covXLat = sm.cov(0, 1);
        om.varLat = sm.cov(1, 1);
        om.rectX = sm.rect.empty() ? 0.0 : sm.rect[0][0];
        om.rectLat = sm.rect.empty() ? 0.0 : sm.rect[0][1];
    }
    auto set = [&](int fi, const DistributionStats &st) {
        FigureUncertainty &fu = out.figures[std::size_t(fi)];
        fu.u = st.u;
        fu.low = st.low;
        fu.high = st.high;
        fu.U = std::max(y[std::size_t(fi)] - st.low, st.high - y[std::size_t(fi)]);
        fu.monteCarlo = true; // the last stage's own interval, not the linear one (U8)
    };
    if (!std::isfinite(om.meanX) || (!latIsX && !std::isfinite(om.meanLat)))
        return false;
    const DistributionStats d = stopOffsetStats(om);
    if (std::isfinite(y[6]))
        set(6, d);
    if (std::isfinite(y[7]))
        set(7, latIsX ? d : lateralDeviationStats(om));
    return true;
}

} // namespace

bool lastStageNonLinear(const RunContext &r, const std::vector<Component> &comps)
{
    const QVector &q = r.q;
    // The last stage by sampling the linear model with the inputs' own distributions where it
    // is not linear: |X| near 0, the largest |offset| and formula (10)'s |yaw| near 0.
    // Near zero: the distribution of the linear combination w . q reaches zero, i.e. its
    // expectation lies within the rectangular inputs' summed half-widths plus four standard
    // deviations of its normal part (beyond, the probability of a change of sign is below 3e-5
    // and |.| or max(.) of it is linear). With no rectangular part this is 4 u.
    auto reachesZero = [&](const QVector &w) {
        double mean = w.dot(q), reach = 0.0, normalVar = 0.0;
        if (!std::isfinite(mean))
            return false;
        for (const Component &cp : comps)
            if (cp.rect) {
                mean += w.dot(cp.sens) * cp.centre;
                reach += std::abs(w.dot(cp.sens)) * cp.halfWidth;
            } else {
                normalVar += std::max(0.0, double(w.transpose() * cp.cov * w));
            }
        return std::abs(mean) < reach + 4.0 * std::sqrt(normalVar);
    };
    auto nearZero = [&](Q i) { return std::isfinite(q[i]) && reachesZero(unitQuantity(i)); };
    // The lateral deviation max(|Lat|, |X|) is not linear either where |Lat| - |X| may change
    // sign (Lat at an epoch before the stop, hardly farther out than X).
    QVector latOverX = QVector::Zero();
    if (std::isfinite(q[QLat]) && std::isfinite(q[QX]) && q[QLat] != q[QX]) {
        latOverX[QLat] = q[QLat] >= 0 ? 1.0 : -1.0;
        latOverX[QX] = q[QX] >= 0 ? -1.0 : 1.0;
    }
    const bool laneInputs = std::isfinite(r.fg.vehicleWidthM) && std::isfinite(r.fg.vehicleLengthM);
    return nearZero(QX) || nearZero(QLat) || (laneInputs && nearZero(QYaw))
        || (latOverX.any() && reachesZero(latOverX));
}

namespace {

/// Where Lat is X in value and in every input's effect (the largest offset is the stop's own,
/// and no secant moved it elsewhere): the lateral deviation is |X| itself and Lat is not drawn.
bool latIsXEverywhere(const QVector &q, const std::vector<Component> &comps)
{
    bool latIsX = q[QLat] == q[QX];
    for (const Component &cp : comps) {
        if (!latIsX)
            break;
        if (cp.rect)
            latIsX = cp.sens[QLat] == cp.sens[QX];
        else
            latIsX = cp.cov(QLat, QLat) == cp.cov(QX, QX) && cp.cov(QLat, QX) == cp.cov(QX, QX)
                && cp.cov(QLat, QYaw) == cp.cov(QX, QYaw);
    }
    return latIsX;
}

/// The last stage sampled: |X|, max(|Lat|, |X|) and formula (10) of the sampled yaw, X and Lat
/// (the yaw only for formula (10)). The budgets stay the linear ones (the same inputs).
void sampledLastStage(const RunContext &r, const std::vector<Component> &comps, bool latIsX,
                      bool lane, const std::array<double, kUncertainFigureCount> &y,
                      RunUncertainty &out, double &pLane)
{
    const QVector &q = r.q;
    const RunFigures &fg = r.fg;
    const std::uint64_t seed = mixSeed(r.opt.seed, quint64(r.runIndex), 0x5747, 0);
    StageDraws ss = lane
        ? (latIsX ? stageSamples<2>(q, comps, {QYaw, QX}, kStageSamples, seed)
                  : stageSamples<3>(q, comps, {QYaw, QX, QLat}, kStageSamples, seed))
        : (latIsX ? stageSamples<1>(q, comps, {QX}, kStageSamples, seed)
                  : stageSamples<2>(q, comps, {QX, QLat}, kStageSamples, seed));
    std::vector<double> d = std::move(ss.x);
    for (double &x : d)
        x = std::abs(x);
    if (!latIsX) {
        std::vector<double> lat = std::move(ss.lat);
        for (std::size_t k = 0; k < lat.size(); ++k)
            lat[k] = std::max(std::abs(lat[k]), d[k]);
        fromSamples(out.figures[7], std::move(lat), y[7]);
    }
    if (lane) {
        std::vector<double> dd = std::move(ss.yaw);
        std::size_t in = 0;
        for (std::size_t k = 0; k < dd.size(); ++k) {
            dd[k] = laneDepartureFormula(d[k], dd[k], fg.vehicleWidthM, fg.vehicleLengthM,
                                         fg.laneWidthM);
            in += dd[k] <= 0.0;
        }
        pLane = double(in) / double(dd.size());
        fromSamples(out.figures[8], std::move(dd), y[8]);
    }
    fromSamples(out.figures[6], std::move(d), y[6]);
    if (latIsX && std::isfinite(y[7])) {
        // The budget stays the linear one of the lateral deviation (the same inputs).
        FigureUncertainty &fl = out.figures[7];
        const FigureUncertainty &fd = out.figures[6];
        fl.u = fd.u;
        fl.U = fd.U;
        fl.low = fd.low;
        fl.high = fd.high;
        fl.monteCarlo = fd.monteCarlo;
    }
}

} // namespace

void evaluateLastStage(const RunContext &r, const std::vector<Component> &comps,
                       const std::array<double, kUncertainFigureCount> &y, RunUncertainty &out,
                       double &pLane)
{
    const bool lane = std::isfinite(y[8]);
    const bool latIsX = latIsXEverywhere(r.q, comps);
    // Without lane inputs and with at most one rectangular input kept as such (the position MPE
    // across, as a rule), d and the lateral deviation from their distributions in closed form
    // instead of samples. Otherwise (and always with the lane inputs: formula (10) reads the
    // yaw) by sampling the same model. Model 3: records and sessions of models 1 and 2 evaluate
    // again to the sampled figures they were issued with.
    if (lane || r.opt.model < 3 || !offsetsInClosedForm(r.q, comps, latIsX, y, out))
        sampledLastStage(r, comps, latIsX, lane, y, out, pLane);
}

} // namespace uncertainty_internal

} // namespace brakelab::core
