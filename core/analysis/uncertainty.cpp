// SPDX-License-Identifier: GPL-3.0-or-later
// Measurement uncertainty of the clause 7 figures: the model of docs/uncertainty.md, the law of
// propagation (JJF 1059.1-2012 / GUM 5.1, 5.2) with analytic sensitivities to every recorded
// sample and numeric ones to the systematic inputs, and the Monte Carlo method (JJF 1059.2-2012 /
// GUM-S1 7, adaptive number of trials 7.9) on the same model. Decision rules: ILAC-G8:09/2019.
#include "core/analysis/uncertainty.h"
#include "core/analysis/uncertainty_last_stage.h"

#include "core/analysis/brake_analysis.h"
#include "core/analysis/channels.h"
#include "core/analysis/clause7.h"
#include "core/analysis/sample_stats.h"
#include "core/analysis/zero_phase_filter.h"
#include "core/parallel.h"

#include <QJsonArray>
#include <QJsonDocument>

#include <Eigen/Dense>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <cmath>
#include <mutex>
#include <numbers>
#include <numeric>

namespace brakelab::core {

namespace {

using namespace clause7;

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kSqrt3 = 1.7320508075688772;
constexpr double kSqrt12 = 3.4641016151377544;
constexpr double kCoverageK = 2.0;
/// Samples of the last-stage Monte Carlo of d, the lateral deviation, delta d and the verdict
/// probabilities (docs/uncertainty.md U7): twice GUM-S1's minimum of 100 / (1 - p) for p = 0.95.
constexpr int kStageSamples = 4000;
constexpr qint64 kMcBlock = 10000;   // GUM-S1 7.9.2: M = max(J, 10^4)
constexpr int kMcChunk = 500;        // trials per RNG stream (fixed: results independent of threads)
constexpr int kMcMaxBlocks = 60;     // 600 000 trials at most
constexpr double kPreMarginS = 1.2;  // channels copied before the steady window (filter run-in)
constexpr double kPostMarginS = 1.6; // after the stop: 1 s standstill heading + filter run-out
constexpr double kStandstillMaxS = 6.0; // standstill used for the noise estimate

// ---- Small random number generator: xoshiro256** with Box-Muller normals -----------------

struct Rng {
    std::uint64_t s[4];
    explicit Rng(std::uint64_t seed)
    {
        for (std::uint64_t &x : s) { // splitmix64
            seed += 0x9E3779B97F4A7C15ull;
            std::uint64_t z = seed;
            z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
            z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
            x = z ^ (z >> 31);
        }
    }
    static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
    [[gnu::always_inline]] std::uint64_t next()
    {
        const std::uint64_t r = rotl(s[1] * 5, 7) * 9;
        const std::uint64_t t = s[1] << 17;
        s[2] ^= s[0];
        s[3] ^= s[1];
        s[1] ^= s[2];
        s[0] ^= s[3];
        s[2] ^= t;
        s[3] = rotl(s[3], 45);
        return r;
    }
    double uniform() { return double(next() >> 11) * 0x1.0p-53; } // [0, 1)
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    /// A standard normal deviate: the ziggurat of Marsaglia and Tsang (2000), 128 layers (their
    /// RNOR, with 32 bits of the generator's output per try).
    double normal()
    {
        const Ziggurat &z = ziggurat();
        const std::int32_t hz = std::int32_t(std::uint32_t(next() >> 32));
        const std::uint32_t iz = std::uint32_t(hz) & 127u;
        if (std::uint32_t(hz < 0 ? -std::int64_t(hz) : hz) < z.k[iz]) [[likely]]
            return double(hz) * z.w[iz];
        return normalSlow(hz, iz);
    }

    /// The ziggurat's wedges and tail (about 1 % of the draws).
    [[gnu::noinline]] double normalSlow(std::int32_t hz, std::uint32_t iz)
    {
        const Ziggurat &z = ziggurat();
        for (;;) {
            const double x = double(hz) * z.w[iz];
            if (iz == 0) {
                // The tail beyond r (Marsaglia 1964).
                constexpr double r = 3.442619855899;
                double a, b;
                do {
                    a = -std::log(1.0 - uniform()) / r;
                    b = -std::log(1.0 - uniform());
                } while (b + b < a * a);
                return hz > 0 ? r + a : -r - a;
            }
            if (z.f[iz] + uniform() * (z.f[iz - 1] - z.f[iz]) < std::exp(-0.5 * x * x))
                return x;
            hz = std::int32_t(std::uint32_t(next() >> 32));
            iz = std::uint32_t(hz) & 127u;
            if (std::uint32_t(hz < 0 ? -std::int64_t(hz) : hz) < z.k[iz])
                return double(hz) * z.w[iz];
        }
    }

private:
    struct Ziggurat {
        std::uint32_t k[128];
        double w[128], f[128];
        Ziggurat()
        {
            constexpr double m1 = 2147483648.0, vn = 9.91256303526217e-3;
            double dn = 3.442619855899, tn = dn;
            const double q = vn / std::exp(-0.5 * dn * dn);
            k[0] = std::uint32_t((dn / q) * m1);
            k[1] = 0;
            w[0] = q / m1;
            w[127] = dn / m1;
            f[0] = 1.0;
            f[127] = std::exp(-0.5 * dn * dn);
            for (int i = 126; i >= 1; --i) {
                dn = std::sqrt(-2.0 * std::log(vn / dn + std::exp(-0.5 * dn * dn)));
                k[i + 1] = std::uint32_t((dn / tn) * m1);
                tn = dn;
                f[i] = std::exp(-0.5 * dn * dn);
                w[i] = dn / m1;
            }
        }
    };
    static const Ziggurat &ziggurat()
    {
        return s_ziggurat;
    }
    static const Ziggurat s_ziggurat;
};

const Rng::Ziggurat Rng::s_ziggurat;

std::uint64_t mixSeed(std::uint64_t a, std::uint64_t b, std::uint64_t c, std::uint64_t d)
{
    std::uint64_t h = 0x243F6A8885A308D3ull;
    for (std::uint64_t v : {a, b, c, d}) {
        h ^= v + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
        h *= 0xFF51AFD7ED558CCDull;
    }
    return h;
}

// ---- The intermediate quantities of the model ---------------------------------------------
// Q: v_a0, S, MFDD, t_r, yaw, X (signed stop offset), Lat (signed offset where the lateral
// deviation is largest). S_norm, d, the lateral deviation and delta d are functions of them.
enum Q { QVa0, QS, QMfdd, QTr, QYaw, QX, QLat, kQ };

using QVector = Eigen::Matrix<double, kQ, 1>;
using QMatrix = Eigen::Matrix<double, kQ, kQ>;

// Budget inputs, in the order of uncertaintyInputNames().
enum Input {
    InPositionNoise,
    InUpNoise,
    InSpeedNoise,
    InHeadingNoise,
    InPedalDelay,
    InSpeedMpe,
    InPositionMpe,
    InHeadingMpe,
    InTimeMpe,
    InProcessing,
    InDiscretisation,
    kInputs
};

QVector quantities(const RunFigures &f, const Channels &c)
{
    QVector q;
    q.setConstant(kNaN);
    if (!f.window.inside)
        return q;
    q[QVa0] = f.initial.vA0Mps;
    q[QS] = f.brakingDistanceM;
    q[QMfdd] = f.mfdd.mfddMps2;
    q[QTr] = f.coordination.timeS;
    q[QYaw] = f.yawDeg;
    if (f.line.ok && f.stopped) {
        q[QX] = f.offset.signedM;
        if (f.offset.lateralEpoch >= 0) {
            const std::size_t k = std::size_t(f.offset.lateralEpoch);
            q[QLat] = f.line.offset(c.e[k], c.n[k]);
        } else {
            q[QLat] = f.line.offset(f.initial.eastM, f.initial.northM);
        }
    }
    return q;
}

/// The run's final figures from the intermediate quantities (formulas (8) and (10)), SI, in the
/// order of UncertainFigure.
std::array<double, kUncertainFigureCount> finalFigures(const QVector &q, const RunFigures &f)
{
    std::array<double, kUncertainFigureCount> y{};
    y[0] = q[QVa0];
    y[1] = q[QS];
    y[2] = q[QMfdd];
    y[3] = q[QTr];
    y[4] = f.nominalSpeedOutOfRange // no S_norm far from v'_0 (R14), as the figure itself
        ? kNaN
        : q[QS] + distanceCorrection(q[QTr], f.nominalSpeedMps, q[QVa0], q[QMfdd]);
    y[5] = q[QYaw];
    y[6] = std::abs(q[QX]);
    y[7] = std::max(std::abs(q[QLat]), std::abs(q[QX]));
    y[8] = laneDepartureFormula(std::abs(q[QX]), q[QYaw], f.vehicleWidthM, f.vehicleLengthM,
                                f.laneWidthM);
    return y;
}

// ---- A copy of the channels around one run -----------------------------------------------

/// Raw and processed channels of the epochs [from, to) of the log, writable, with the run span
/// in local indices.
struct RunCopy {
    RawChannels raw;
    Channels ch;
    std::size_t from = 0;   ///< global index of local 0
    RunSpan span;           ///< local
    /// What perturbed() changed: the speed, the horizontal position (through the lever arm), the
    /// heading.
    bool dirtySpeed = false, dirtyPosition = false, dirtyHeading = false;
};

void makeRawCopy(const RawChannels &src, std::size_t from, std::size_t to, RawChannels &dst)
{
    auto cut = [&](const auto &v, auto &out) {
        out.assign(v.begin() + std::ptrdiff_t(from), v.begin() + std::ptrdiff_t(to));
    };
    cut(src.epoch, dst.epoch);
    cut(src.t, dst.t);
    cut(src.e, dst.e);
    cut(src.n, dst.n);
    cut(src.u, dst.u);
    cut(src.v, dst.v);
    cut(src.psi, dst.psi);
    cut(src.psiSource, dst.psiSource);
    cut(src.fix, dst.fix);
}

/// The epochs [from, to) of the whole log's channels, raw and processed, copied as they are (the
/// linear model reads the processed samples of the evaluation itself).
void copyFromLog(const RawChannels &raw, const Channels &c, std::size_t from, std::size_t to,
                 RunCopy &out)
{
    makeRawCopy(raw, from, to, out.raw);
    const std::size_t n = to - from;
    Channels &d = out.ch;
    d.t = out.raw.t;
    d.rawE = out.raw.e;
    d.rawN = out.raw.n;
    d.rawU = out.raw.u;
    d.rawV = out.raw.v;
    d.epoch = out.raw.epoch;
    d.psiSource = out.raw.psiSource;
    d.fix = out.raw.fix;
    Channels::Channel *own[] = {&d.e, &d.n, &d.u, &d.v, &d.psi, &d.rawPsi, &d.fv, &d.decel};
    const std::span<const double> src[] = {c.e, c.n, c.u, c.v, c.psi, c.rawPsi, c.fv, c.decel};
    d.storage.resize(n * std::size(own));
    for (std::size_t k = 0; k < std::size(own); ++k) {
        *own[k] = Channels::Channel(d.storage.data() + k * n, n);
        std::copy(src[k].begin() + std::ptrdiff_t(from), src[k].begin() + std::ptrdiff_t(to),
                  own[k]->begin());
    }
    d.block.assign(c.block.begin() + std::ptrdiff_t(from), c.block.begin() + std::ptrdiff_t(to));
    d.leverArmApplied = c.leverArmApplied;
    d.leverArmMissingHeading = c.leverArmMissingHeading;
    out.from = from;
    out.span = {0, n};
}

ProcessOptions processOptions(const TestConditions &cond, double nominalDtS)
{
    ProcessOptions po;
    po.filter = cond.filter;
    po.nominalDtS = nominalDtS;
    po.antennaForwardM = cond.antennaForwardM;
    po.antennaLeftM = cond.antennaLeftM;
    return po;
}

// ---- Sensitivities of the intermediate quantities to the processed samples ---------------

/// d q / d (processed sample) per channel, over the local indices of a RunCopy.
struct Gradient {
    std::vector<double> e, n, u, v, fv, psi, rawV, rawPsi;
    explicit Gradient(std::size_t m = 0)
        : e(m), n(m), u(m), v(m), fv(m), psi(m), rawV(m), rawPsi(m) // zeros
    {
    }
    void add(const Gradient &o, double w)
    {
        for (auto [a, b] : {std::pair{&e, &o.e}, {&n, &o.n}, {&u, &o.u}, {&v, &o.v},
                            {&fv, &o.fv}, {&psi, &o.psi}, {&rawV, &o.rawV},
                            {&rawPsi, &o.rawPsi}})
            for (std::size_t k = 0; k < a->size(); ++k)
                (*a)[k] += w * (*b)[k];
    }
};

/// Least-squares weights of a line through (t, y)[w0, a) evaluated at tq: value = sum w_k y_k.
void lineWeights(const Channels &c, std::size_t w0, std::size_t a, double tq, std::vector<double> &g,
                 double scale)
{
    const double n = double(a - w0);
    double tm = 0.0;
    for (std::size_t k = w0; k < a; ++k)
        tm += c.t[k];
    tm /= n;
    double sxx = 0.0;
    for (std::size_t k = w0; k < a; ++k)
        sxx += (c.t[k] - tm) * (c.t[k] - tm);
    for (std::size_t k = w0; k < a; ++k)
        g[k] += scale * (1.0 / n + (c.t[k] - tm) * (tq - tm) / sxx);
}

/// Formula (5)'s path length from the pedal point to epoch `to` (>= a-1): its gradient.
void pathGradient(const Channels &c, const RunFigures &f, double tA0, std::size_t to, double w,
                  Gradient &g)
{
    const std::size_t a = f.window.a;
    const double lambda = (tA0 - c.t[a - 1]) / (c.t[a] - c.t[a - 1]);
    const double de = c.e[a] - c.e[a - 1], dn = c.n[a] - c.n[a - 1];
    const double len = std::hypot(de, dn);
    if (len > 0.0) {
        // to = a-1: minus the distance a-1 -> a0 = -lambda |p_a - p_(a-1)|; otherwise the first
        // term (1 - lambda) |p_a - p_(a-1)|.
        const double factor = to + 1 == a ? -lambda : (1.0 - lambda);
        const double ue = de / len, un = dn / len;
        g.e[a] += w * factor * ue;
        g.n[a] += w * factor * un;
        g.e[a - 1] -= w * factor * ue;
        g.n[a - 1] -= w * factor * un;
    }
    for (std::size_t k = a + 1; k <= to; ++k) {
        const double ex = c.e[k] - c.e[k - 1], nx = c.n[k] - c.n[k - 1], ux = c.u[k] - c.u[k - 1];
        const double l = std::sqrt(ex * ex + nx * nx + ux * ux);
        if (l <= 0.0)
            continue; // standing still: no first-order sensitivity (the Monte Carlo sees more)
        g.e[k] += w * ex / l;
        g.n[k] += w * nx / l;
        g.u[k] += w * ux / l;
        g.e[k - 1] -= w * ex / l;
        g.n[k - 1] -= w * nx / l;
        g.u[k - 1] -= w * ux / l;
    }
}

/// The signed distance of processed point(s) from the baseline: its gradient through the point
/// (weights per epoch) and through the total least-squares line of the window (7.7.1).
void offsetGradient(const Channels &c, const RunFigures &f,
                    const std::vector<std::pair<std::size_t, double>> &point, double w, Gradient &g)
{
    const Baseline &line = f.line;
    const double pe = -line.dirNorth, pn = line.dirEast; // dir-perp: + left of travel
    double px = 0.0, py = 0.0;
    for (auto [k, wk] : point) {
        g.e[k] += w * wk * pe;
        g.n[k] += w * wk * pn;
        px += wk * c.e[k];
        py += wk * c.n[k];
    }
    const std::size_t w0 = f.window.w0, a = f.window.a;
    const double n = double(a - w0);
    double ss = 0.0, cc = 0.0;
    for (std::size_t k = w0; k < a; ++k) {
        const double s = line.dirEast * (c.e[k] - line.eastM) + line.dirNorth * (c.n[k] - line.northM);
        const double x = pe * (c.e[k] - line.eastM) + pn * (c.n[k] - line.northM);
        ss += s * s;
        cc += x * x;
    }
    const double along = line.dirEast * (px - line.eastM) + line.dirNorth * (py - line.northM);
    const double den = ss - cc;
    for (std::size_t k = w0; k < a; ++k) {
        // The centroid moves the line sideways; the direction turns it by
        // dtheta = sum (s_k perp + c_k dir) . dp_k / (sum s^2 - sum c^2), and the point's offset
        // changes by -along(point) dtheta.
        g.e[k] -= w * pe / n;
        g.n[k] -= w * pn / n;
        if (den > 0.0) {
            const double s = line.dirEast * (c.e[k] - line.eastM) + line.dirNorth * (c.n[k] - line.northM);
            const double x = pe * (c.e[k] - line.eastM) + pn * (c.n[k] - line.northM);
            const double te = s * pe + x * line.dirEast, tn = s * pn + x * line.dirNorth;
            g.e[k] -= w * along * te / den;
            g.n[k] -= w * along * tn / den;
        }
    }
}

std::array<Gradient, kQ> gradients(const Channels &c, const RunFigures &f, double tA0,
                                   FilterMode mode)
{
    const std::size_t m = c.size();
    std::array<Gradient, kQ> g;
    for (Gradient &x : g)
        x = Gradient(m);
    if (!f.window.inside)
        return g;
    const std::size_t a = f.window.a;
    const double lambda = (tA0 - c.t[a - 1]) / (c.t[a] - c.t[a - 1]);
    const bool iso = mode == FilterMode::Iso15037;

    // v_a0: formula (1), or the line through the recorded speeds of the window (P3).
    if (f.initial.speedFromFit) {
        lineWeights(c, f.window.w0, a, tA0, g[QVa0].rawV, 1.0);
    } else {
        g[QVa0].v[a - 1] += 1.0 - lambda;
        g[QVa0].v[a] += lambda;
    }
    // S: formula (5) to e0.
    if (f.stopped)
        pathGradient(c, f, tA0, f.e0, 1.0, g[QS]);
    // MFDD: formula (6).
    const MfddStep &md = f.mfdd;
    if (md.b >= 0 && std::isfinite(md.mfddMps2)) {
        const double d = md.sEM - md.sBM;
        g[QMfdd].v[std::size_t(md.b)] += md.vBMps / d;
        g[QMfdd].v[std::size_t(md.e)] -= md.vEMps / d;
        pathGradient(c, f, tA0, std::size_t(md.e), -md.mfddMps2 / d, g[QMfdd]);
        pathGradient(c, f, tA0, std::size_t(md.b), md.mfddMps2 / d, g[QMfdd]);
    }
    // t_r: the interpolated crossing of the threshold by the filtered deceleration (7.4).
    const CoordinationStep &tr = f.coordination;
    if (std::isfinite(tr.timeS) && !tr.atPedal && tr.crossing > std::ptrdiff_t(a) - 1) {
        const std::size_t k = std::size_t(tr.crossing);
        const double d0 = c.decel[k - 1], d1 = c.decel[k], dt = c.t[k] - c.t[k - 1];
        const double dd = d1 - d0;
        const double thr = tr.thresholdMps2;
        const double c0 = dt * (thr - d1) / (dd * dd), c1 = -dt * (thr - d0) / (dd * dd);
        auto decelGrad = [&](std::size_t i, double w) {
            const bool hasPrev = i > 0 && c.block[i - 1] == c.block[i];
            const bool hasNext = i + 1 < m && c.block[i + 1] == c.block[i];
            const std::size_t lo = hasPrev ? i - 1 : i, hi = hasNext ? i + 1 : i;
            if (hi == lo)
                return;
            const double span = c.t[hi] - c.t[lo];
            g[QTr].fv[hi] -= w / span;
            g[QTr].fv[lo] += w / span;
        };
        decelGrad(k - 1, c0);
        decelGrad(k, c1);
        if (tr.reference == CoordinationReference::Measured)
            g[QTr].add(g[QMfdd], 0.75 * dt / dd);
    }
    // Yaw: formula (9), psi_d minus psi_a0 (R6, P3).
    if (std::isfinite(f.yawDeg)) {
        if (f.heading.a0FromFit) {
            lineWeights(c, f.window.w0, a, tA0, g[QYaw].rawPsi, -1.0);
        } else {
            g[QYaw].psi[a - 1] -= 1.0 - lambda;
            g[QYaw].psi[a] -= lambda;
        }
        std::vector<double> &stopChannel = iso ? g[QYaw].psi : g[QYaw].rawPsi;
        if (f.heading.stopFromMotion) {
            if (f.heading.cogEpoch >= 0)
                stopChannel[std::size_t(f.heading.cogEpoch)] += 1.0;
        } else {
            const std::size_t from = f.heading.stopFrom, to = f.heading.stopTo;
            for (std::size_t k = from; k < to; ++k)
                stopChannel[k] += 1.0 / double(to - from);
        }
    }
    // X and Lat: signed distances from the baseline (7.7).
    if (f.line.ok && f.stopped) {
        offsetGradient(c, f, {{f.e0, 1.0}}, 1.0, g[QX]);
        if (f.offset.lateralEpoch >= 0)
            offsetGradient(c, f, {{std::size_t(f.offset.lateralEpoch), 1.0}}, 1.0, g[QLat]);
        else
            offsetGradient(c, f, {{a - 1, 1.0 - lambda}, {a, lambda}}, 1.0, g[QLat]);
    }
    // In ISO processing the speed the formulas read is the filtered one.
    if (iso)
        for (Gradient &x : g)
            for (std::size_t k = 0; k < m; ++k) {
                x.fv[k] += x.v[k];
                x.v[k] = 0.0;
            }
    return g;
}

/// The same sensitivities carried back to the recorded samples: through the lever arm (the
/// centre's position depends on the heading) and the transpose of the filters (docs U4).
struct RawGradient {
    std::vector<double> e, n, u, v, psi;
};

/// Where a gradient is not zero: [lo, hi).
struct Support {
    std::size_t lo = 0, hi = 0;
};

/// [i, j): where v[lo, hi) is not zero (i == j when it all is). Four samples per test: most
/// gradients are zero over most of a copy, and some over all of it.
Support nonZeroSpan(const std::vector<double> &v, std::size_t lo, std::size_t hi)
{
    const double *x = v.data();
    std::size_t i = lo;
    while (i + 4 <= hi && ((x[i] == 0.0) & (x[i + 1] == 0.0) & (x[i + 2] == 0.0) & (x[i + 3] == 0.0)))
        i += 4;
    while (i < hi && x[i] == 0.0)
        ++i;
    std::size_t j = hi;
    while (j >= i + 4 && ((x[j - 1] == 0.0) & (x[j - 2] == 0.0) & (x[j - 3] == 0.0) & (x[j - 4] == 0.0)))
        j -= 4;
    while (j > i && x[j - 1] == 0.0)
        --j;
    return {i, j};
}

Support supportOf(const std::vector<double> &v)
{
    return nonZeroSpan(v, 0, v.size());
}

std::array<RawGradient, kQ> toRaw(std::array<Gradient, kQ> &&gs, const Channels &c,
                                  const TestConditions &cond, double nominalDtS)
{
    const std::size_t m = c.size();
    std::array<RawGradient, kQ> rs;
    for (int q = 0; q < kQ; ++q) {
        Gradient &g = gs[std::size_t(q)];
        RawGradient &r = rs[std::size_t(q)];
        r.e = std::move(g.e);
        r.n = std::move(g.n);
        r.u = std::move(g.u);
        r.v = std::move(g.v);
        r.psi = std::move(g.psi);
        if (c.leverArmApplied) {
            const double x = cond.antennaForwardM, y = cond.antennaLeftM;
            for (std::size_t k = 0; k < m; ++k) {
                if (!std::isfinite(c.psi[k]) || (r.e[k] == 0.0 && r.n[k] == 0.0))
                    continue;
                const double p = c.psi[k] * kDeg, s = std::sin(p), co = std::cos(p);
                r.psi[k] += (r.e[k] * (-x * co - y * s) + r.n[k] * (x * s - y * co)) * kDeg;
            }
        }
    }
    const ZeroPhaseFilter filter(1.0 / nominalDtS);
    const ZeroPhaseFilter vertical(1.0 / nominalDtS, 1.0);
    const bool iso = cond.filter == FilterMode::Iso15037;
    std::array<std::vector<double>, kQ> fv;
    for (int q = 0; q < kQ; ++q)
        fv[std::size_t(q)] = std::move(gs[std::size_t(q)].fv);
    // The channels a filter runs over: 0 fv, 1 e, 2 n, 3 u, 4 psi.
    auto channel = [&](int ch, int q) -> std::vector<double> & {
        RawGradient &r = rs[std::size_t(q)];
        switch (ch) {
        case 0: return fv[std::size_t(q)];
        case 1: return r.e;
        case 2: return r.n;
        case 3: return r.u;
        default: return r.psi;
        }
    };
    // The transpose of one filter over [lo, hi) for every channel and quantity whose gradient is
    // not zero there, as columns of one pass.
    std::vector<double> buf;
    std::vector<std::pair<int, int>> cols;
    auto transpose = [&](const ZeroPhaseFilter &f, std::size_t lo, std::size_t hi,
                         std::initializer_list<int> channels) {
        cols.clear();
        std::size_t first = hi, last = lo;
        for (int ch : channels)
            for (int q = 0; q < kQ; ++q) {
                const auto [i, j] = nonZeroSpan(channel(ch, q), lo, hi);
                if (j > i) {
                    cols.push_back({ch, q});
                    first = std::min(first, i);
                    last = std::max(last, j);
                }
            }
        if (cols.empty())
            return;
        // Where the sensitivities are: the filter forgets within three periods of its cut-off
        // (0.6 s at 5 Hz, 3 s for the height's 1 Hz), so the transpose over their span plus
        // that margin each side is that of the whole stretch to far below the noise model's
        // accuracy (checked against the whole copy: position noise within 3e-6 of its u). A cut
        // end is not padded: the evaluation's filter runs on through it.
        const std::size_t margin = std::size_t(std::lround(3.0 / f.cutoffHz() / nominalDtS));
        ZeroPhaseFilter::Ends ends;
        if (first > lo + margin) {
            lo = first - margin;
            ends.start = false;
        }
        if (last + margin < hi) {
            hi = last + margin;
            ends.end = false;
        }
        if (hi - lo < 2)
            return;
        // Columns in groups of four (zero columns added): the filter's column loop then runs
        // in whole vectors; the columns are independent, so the others' sums are unchanged.
        const std::size_t used = cols.size(), nc = used > 1 ? (used + 3) / 4 * 4 : used;
        const std::size_t n = hi - lo;
        buf.assign(n * nc, 0.0);
        for (std::size_t j = 0; j < used; ++j) {
            const std::vector<double> &v = channel(cols[j].first, cols[j].second);
            for (std::size_t k = 0; k < n; ++k)
                buf[k * nc + j] = v[lo + k];
        }
        f.applyTransposeColumns(buf, nc, ends);
        for (std::size_t j = 0; j < used; ++j) {
            std::vector<double> &v = channel(cols[j].first, cols[j].second);
            for (std::size_t k = 0; k < n; ++k)
                v[lo + k] = buf[k * nc + j];
        }
    };
    std::size_t b0 = 0;
    while (b0 < m) {
        std::size_t b1 = b0;
        while (b1 < m && c.block[b1] == c.block[b0])
            ++b1;
        if (iso) {
            // The horizontal position and the speed from it share the filter: one pass.
            transpose(filter, b0, b1, {0, 1, 2});
            transpose(vertical, b0, b1, {3});
            // The heading is filtered per finite stretch.
            std::size_t i = b0;
            while (i < b1) {
                while (i < b1 && !std::isfinite(c.rawPsi[i]))
                    ++i;
                std::size_t j = i;
                while (j < b1 && std::isfinite(c.rawPsi[j]))
                    ++j;
                if (j > i)
                    transpose(filter, i, j, {4});
                i = j;
            }
        } else {
            transpose(filter, b0, b1, {0});
        }
        b0 = b1;
    }
    for (int q = 0; q < kQ; ++q) {
        RawGradient &r = rs[std::size_t(q)];
        const Gradient &g = gs[std::size_t(q)];
        for (std::size_t k = 0; k < m; ++k) {
            r.v[k] += fv[std::size_t(q)][k] + g.rawV[k];
            r.psi[k] += g.rawPsi[k];
        }
    }
    return rs;
}


/// The white noise's and the random walk's Gram matrices of the raw gradients, per channel (e,
/// n, u, v, psi): white[c](i, j) = sum_k g_i[k] g_j[k], and walk[c] (only where `drift[c]`,
/// else zero) the covariances of the linear functionals sum_k a_k W(t_k) of a random walk W
/// with unit variance growth per second. With A_k = sum_(i>=k) a_i, cov(sum a_i W_i,
/// sum b_j W_j) = sum_k A_k B_k (t_k - t_(k-1)) for functionals blind to a constant (their
/// constant part is the systematic offset of the type B input; a functional that is not has
/// its mean over all samples removed): the Gram matrix of w_k = A_k sqrt(t_k - t_(k-1)). A
/// dot product per pair over the overlap of their supports.
/// sum_k a[k] b[k] over [lo, hi), in order.
double dotRange(const double *a, const double *b, std::size_t lo, std::size_t hi)
{
    double s = 0.0;
    for (std::size_t k = lo; k < hi; ++k)
        s += a[k] * b[k];
    return s;
}

void gradientGrams(const std::array<RawGradient, kQ> &r, std::span<const double> t,
                   const bool drift[5], std::array<QMatrix, 5> &white,
                   std::array<QMatrix, 5> &walk)
{
    const std::size_t m = t.size();
    std::vector<double> sqrtDt(m, 0.0);
    for (std::size_t k = 1; k < m; ++k)
        sqrtDt[k] = std::sqrt(std::max(0.0, t[k] - t[k - 1]));
    std::array<std::vector<double>, kQ> w;
    std::array<Support, kQ> sup, wsup;
    for (int ch = 0; ch < 5; ++ch) {
        auto vec = [&](int q) -> const std::vector<double> & {
            const RawGradient &x = r[std::size_t(q)];
            switch (ch) {
            case 0: return x.e;
            case 1: return x.n;
            case 2: return x.u;
            case 3: return x.v;
            default: return x.psi;
            }
        };
        for (int q = 0; q < kQ; ++q)
            sup[std::size_t(q)] = supportOf(vec(q));
        QMatrix &g = white[std::size_t(ch)];
        for (int i = 0; i < kQ; ++i)
            for (int j = i; j < kQ; ++j) {
                const Support a = sup[std::size_t(i)], b = sup[std::size_t(j)];
                const std::size_t lo = std::max(a.lo, b.lo), hi = std::min(a.hi, b.hi);
                g(i, j) = g(j, i) = lo < hi ? dotRange(vec(i).data(), vec(j).data(), lo, hi) : 0.0;
            }
        QMatrix &c = walk[std::size_t(ch)];
        c.setZero();
        if (!drift[ch])
            continue;
        // w of every quantity over its range [lo, hi). A functional blind to a constant (its
        // sum 0) needs only its support: A_k is 0 outside.
        for (int q = 0; q < kQ; ++q) {
            const std::vector<double> &a = vec(q);
            const Support sa = sup[std::size_t(q)];
            wsup[std::size_t(q)] = {};
            if (sa.hi <= sa.lo)
                continue;
            double suma = 0, absa = 0;
            for (std::size_t k = sa.lo; k < sa.hi; ++k) {
                suma += a[k];
                absa += std::abs(a[k]);
            }
            const bool zeroMean = std::abs(suma) <= 1e-12 * absa;
            const double ma = zeroMean ? 0.0 : suma / double(m);
            const std::size_t lo = zeroMean ? sa.lo : 0, hi = zeroMean ? sa.hi : m;
            std::vector<double> &x = w[std::size_t(q)];
            x.assign(m, 0.0);
            double tail = 0.0;
            for (std::size_t k = hi; k-- > lo + 1;) {
                tail += a[k] - ma;
                x[k] = tail * sqrtDt[k];
            }
            wsup[std::size_t(q)] = {lo, hi};
        }
        for (int i = 0; i < kQ; ++i)
            for (int j = i; j < kQ; ++j) {
                const Support a = wsup[std::size_t(i)], b = wsup[std::size_t(j)];
                const std::size_t lo = std::max(a.lo, b.lo), hi = std::min(a.hi, b.hi);
                c(i, j) = c(j, i) = lo < hi
                    ? dotRange(w[std::size_t(i)].data(), w[std::size_t(j)].data(), lo, hi)
                    : 0.0;
            }
    }
}

// ---- Noise of the receiver from the run's own data (docs U3) ------------------------------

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

// ---- The run's model, linearised ------------------------------------------------------------


/// Systematic inputs on the processed copy, by central differences (docs U5): each perturbation
/// is invariant under the zero-phase filter (a constant, or a line in time), so it is applied to
/// the processed samples directly.
struct Perturbation {
    double tShiftS = 0;       ///< t_a0 moves by this
    double speedMps = 0;      ///< constant speed offset
    double headingDeg = 0;    ///< heading drift reached at the stop
};

QVector perturbed(RunCopy &work, const RunCopy &base, const RunFigures &f, double tA0,
                  const Perturbation &p, const TestConditions &cond)
{
    Channels &c = work.ch;
    const std::size_t m = c.size();
    // Undo the previous perturbation: the channels it may have touched (a time shift touches
    // none).
    auto reset = [&](std::span<double> dst, std::span<const double> src) {
        std::copy(src.begin(), src.end(), dst.begin());
    };
    if (work.dirtyPosition) {
        reset(c.e, base.ch.e);
        reset(c.n, base.ch.n);
    }
    if (work.dirtySpeed) {
        reset(c.v, base.ch.v);
        reset(c.fv, base.ch.fv);
        reset(work.raw.v, base.raw.v);
    }
    if (work.dirtyHeading) {
        reset(c.psi, base.ch.psi);
        reset(c.rawPsi, base.ch.rawPsi);
    }
    work.dirtySpeed = p.speedMps != 0.0;
    work.dirtyPosition = p.headingDeg != 0.0 && c.leverArmApplied;
    work.dirtyHeading = p.headingDeg != 0.0;
    const double tStop = f.stopped ? c.t[f.e0] : c.t[m - 1];
    const double span = std::max(tStop - tA0, 1e-3);
    for (std::size_t k = 0; k < m; ++k) {
        if (p.speedMps != 0.0) {
            work.raw.v[k] += p.speedMps;
            c.v[k] += p.speedMps;
            c.fv[k] += p.speedMps;
        }
        const double r = std::clamp((c.t[k] - tA0) / span, 0.0, 1.0);
        if (p.headingDeg != 0.0) {
            const double d = r * p.headingDeg;
            if (std::isfinite(c.psi[k])) {
                if (c.leverArmApplied) {
                    const double ps = c.psi[k] * kDeg, s = std::sin(ps), co = std::cos(ps);
                    const double x = cond.antennaForwardM, y = cond.antennaLeftM;
                    c.e[k] += (-x * co - y * s) * d * kDeg;
                    c.n[k] += (x * s - y * co) * d * kDeg;
                }
                c.psi[k] += d;
            }
            c.rawPsi[k] += d;
        }
    }
    const RunFigures g = evaluateFigures(c, work.span, tA0 + p.tShiftS, cond);
    return quantities(g, c);
}

/// The sensitivities of the quantities to the position drifts of docs U5 (along the baseline,
/// across it and up; 0 at t_a0, growing linearly to the stop), per metre reached at the stop. No
/// step of clause 7 locates an epoch by position (b, e and e0 by speed) and the baseline is fitted
/// to the window before t_a0, where the drift is 0: every quantity is linear in the drift, its
/// gradient applied to it (the secant of perturbed() differs by the drift's square over the path,
/// below 1e-6 of it), except Lat, the offset where it is largest, which may move to another epoch.
/// Lat by the central secant over +-h across, on the run's own offsets as offsets() takes them.
std::array<QVector, 3> positionDriftSensitivities(const std::array<Gradient, kQ> &g,
                                                  const Channels &c, const RunFigures &f,
                                                  double tA0, double h)
{
    std::array<QVector, 3> s;
    for (QVector &x : s)
        x.setZero();
    const std::size_t m = c.size();
    if (m == 0)
        return s;
    const double tStop = f.stopped ? c.t[f.e0] : c.t[m - 1];
    const double span = std::max(tStop - tA0, 1e-3);
    auto ramp = [&](std::size_t k) { return std::clamp((c.t[k] - tA0) / span, 0.0, 1.0); };
    const double de = f.line.ok ? f.line.dirEast : 0.0, dn = f.line.ok ? f.line.dirNorth : 0.0;
    for (std::size_t k = 0; k < m; ++k) {
        const double r = ramp(k);
        if (r == 0.0)
            continue;
        for (int q = 0; q < kQ; ++q) {
            const Gradient &x = g[std::size_t(q)];
            s[0][q] += r * (x.e[k] * de + x.n[k] * dn);
            s[1][q] += r * (x.n[k] * de - x.e[k] * dn);
            s[2][q] += r * x.u[k];
        }
    }
    s[0][QLat] = s[1][QLat] = s[2][QLat] = 0.0;
    if (f.line.ok && f.stopped && f.window.inside) {
        // A drift across moves every offset by r_k times it (along and up move none).
        const std::size_t a = f.window.a;
        const double lambda = (tA0 - c.t[a - 1]) / (c.t[a] - c.t[a - 1]);
        const double start = f.line.offset(f.initial.eastM, f.initial.northM);
        const double rStart = lambda * ramp(a);
        bool atStop = true;
        auto lat = [&](double across) {
            double best = start + rStart * across, dev = std::abs(best);
            std::size_t where = a - 1; // the pedal point
            for (std::size_t k = a; k <= f.e0; ++k) {
                const double o = f.line.offset(c.e[k], c.n[k]) + ramp(k) * across;
                if (std::abs(o) > dev) {
                    dev = std::abs(o);
                    best = o;
                    where = k;
                }
            }
            atStop = atStop && where == f.e0;
            return best;
        };
        const double v = (lat(h) - lat(-h)) / (2.0 * h);
        // Largest at the stop both ways: Lat is X, to the bit (the last stage then draws X only).
        s[1][QLat] = atStop ? s[1][QX] : std::isfinite(v) ? v : 0.0;
    }
    return s;
}

/// Central-difference sensitivity of the quantities to one systematic input.
QVector sensitivity(RunCopy &work, const RunCopy &base, const RunFigures &f, double tA0,
                    Perturbation p, const TestConditions &cond)
{
    Perturbation minus = p;
    for (double *x : {&minus.tShiftS, &minus.speedMps, &minus.headingDeg})
        *x = -*x;
    const QVector a = perturbed(work, base, f, tA0, p, cond);
    const QVector b = perturbed(work, base, f, tA0, minus, cond);
    const double h = p.tShiftS + p.speedMps + p.headingDeg;
    QVector s = (a - b) / (2.0 * h);
    for (int i = 0; i < kQ; ++i)
        if (!std::isfinite(s[i]))
            s[i] = 0.0;
    return s;
}

/// The processing's shift of a level crossing on the rise of the deceleration (docs U6), from
/// noise-free ramps processed as the runs are: for ramps of rise time T (raised cosine and
/// linear, from the coast to the full deceleration), the processed deceleration's 10-90 % rise
/// time and, per level, how late the processed deceleration crosses it. A table per sample rate.
struct RiseShiftTable {
    static constexpr int kLevels = 19; ///< levels 0.05, 0.10, ..., 0.95 of the rise
    struct Row {
        double processedRiseS = kNaN;                 ///< 10-90 % of the processed ramp
        std::array<std::array<double, kLevels>, 2> shiftS{}; ///< [shape][level]
    };
    std::vector<Row> rows; ///< by increasing rise time

    explicit RiseShiftTable(double rate)
    {
        static constexpr double kRises[] = {0.02, 0.05, 0.08, 0.1, 0.13, 0.16, 0.2, 0.25, 0.3,
                                            0.4, 0.5, 0.6, 0.8, 1.0, 1.3, 1.6, 2.0};
        const ZeroPhaseFilter filter(rate);
        const double dt = 1.0 / rate;
        constexpr int kPhases = 4;
        for (double T : kRises) {
            Row row;
            double riseSum = 0.0;
            for (int shape = 0; shape < 2; ++shape) {
                // The ramp a(u) rises on [0, T] from 0 to 1 (raised cosine or linear); the
                // speed falls by its integral over [0, u].
                const auto integral = [&](double u) {
                    if (u <= 0.0)
                        return 0.0;
                    const double w = std::min(u, T);
                    const double in = shape == 0 ? 0.5 * (w - T / M_PI * std::sin(M_PI * w / T))
                                                 : 0.5 * w * w / T;
                    return in + std::max(0.0, u - T);
                };
                for (int ph = 0; ph < kPhases; ++ph) {
                    const double start = 1.5 + dt * ph / kPhases; // the ramp's start
                    const std::size_t n = std::size_t(std::ceil((start + T + 2.5) * rate));
                    std::vector<double> v(n), d(n);
                    for (std::size_t k = 0; k < n; ++k)
                        v[k] = -integral(double(k) * dt - start);
                    filter.apply(std::span<double>(v));
                    for (std::size_t k = 0; k < n; ++k) {
                        const std::size_t lo = k > 0 ? k - 1 : k, hi = k + 1 < n ? k + 1 : k;
                        d[k] = -(v[hi] - v[lo]) / (double(hi - lo) * dt);
                    }
                    const auto crossing = [&](double level) {
                        for (std::size_t k = 1; k < n; ++k)
                            if (d[k] >= level && d[k - 1] < level)
                                return (double(k - 1) + (level - d[k - 1]) / (d[k] - d[k - 1])) * dt;
                        return kNaN;
                    };
                    // The true crossing of level x: the ramp's inverse.
                    const auto truth = [&](double x) {
                        return start + (shape == 0 ? T / M_PI * std::acos(1.0 - 2.0 * x) : x * T);
                    };
                    for (int l = 0; l < kLevels; ++l) {
                        const double x = 0.05 * (l + 1);
                        row.shiftS[std::size_t(shape)][std::size_t(l)]
                            += (crossing(x) - truth(x)) / kPhases;
                    }
                    riseSum += crossing(0.9) - crossing(0.1);
                }
            }
            row.processedRiseS = riseSum / (2 * kPhases);
            rows.push_back(row);
        }
    }
};

/// The table of a sample rate, computed once for all threads (the threads of one log share
/// its rate; each remembers the last one it used).
const RiseShiftTable &riseShiftTable(double rate)
{
    thread_local double cachedRate = 0.0;
    thread_local const RiseShiftTable *cached = nullptr;
    if (cached && cachedRate == rate)
        return *cached;
    static std::mutex mutex;
    static std::map<double, std::unique_ptr<const RiseShiftTable>> tables;
    const std::lock_guard lock(mutex);
    std::unique_ptr<const RiseShiftTable> &t = tables[rate];
    if (!t)
        t = std::make_unique<const RiseShiftTable>(rate);
    cachedRate = rate;
    cached = t.get();
    return *t;
}

/// Where the processing moves t_r's crossing of the threshold (docs U6): the zero-phase filter
/// and the central difference smooth the deceleration's rise, and a level above the middle of a
/// short rise is crossed late (by 5-8 ms for a rise of 0.1 s at 62 % of it). From the run: the
/// coast deceleration before the pedal, the full one over [b, e], the processed rise's 10-90 %
/// time; the shift of RiseShiftTable's raised cosine at that rise and level. `spread` gets half
/// the difference from the linear ramp's. 0 when there is no rise to read.
double coordinationProcessingShift(const Channels &c, const RunFigures &f, double rate,
                                   double *spread)
{
    *spread = 0.0;
    const CoordinationStep &tr = f.coordination;
    const MfddStep &md = f.mfdd;
    const std::size_t a = f.window.a;
    if (tr.crossing <= 0 || tr.atPedal || !std::isfinite(tr.thresholdMps2) || md.b < 0
        || md.e <= md.b || f.window.count < 2 || a < 1)
        return 0.0;
    double coast = 0.0;
    for (std::size_t k = f.window.w0; k < a; ++k)
        coast += c.decel[k];
    coast /= double(a - f.window.w0);
    std::vector<double> plateau(c.decel.begin() + md.b, c.decel.begin() + md.e + 1);
    std::nth_element(plateau.begin(), plateau.begin() + std::ptrdiff_t(plateau.size() / 2),
                     plateau.end());
    const double full = plateau[plateau.size() / 2];
    if (!std::isfinite(coast) || !std::isfinite(full) || full - coast < 1.0)
        return 0.0;
    const auto crossing = [&](double level) {
        for (std::size_t k = a; k < std::size_t(md.e); ++k)
            if (c.block[k] == c.block[a] && c.decel[k] >= level && c.decel[k - 1] < level)
                return c.t[k - 1] + (level - c.decel[k - 1]) / (c.decel[k] - c.decel[k - 1])
                    * (c.t[k] - c.t[k - 1]);
        return kNaN;
    };
    const double rise = crossing(coast + 0.9 * (full - coast)) - crossing(coast + 0.1 * (full - coast));
    const double level = (tr.thresholdMps2 - coast) / (full - coast);
    if (!std::isfinite(rise) || !(level > 0.0 && level < 1.0))
        return 0.0;
    const auto &rows = riseShiftTable(rate).rows;
    // Interpolate in the processed rise (clamped to the table) and in the level.
    std::size_t r = 1;
    while (r + 1 < rows.size() && rows[r].processedRiseS < rise)
        ++r;
    const double w = std::clamp((rise - rows[r - 1].processedRiseS)
                                    / (rows[r].processedRiseS - rows[r - 1].processedRiseS),
                                0.0, 1.0);
    const double lx = std::clamp(level / 0.05 - 1.0, 0.0, double(RiseShiftTable::kLevels - 1));
    const std::size_t l0 = std::min<std::size_t>(std::size_t(lx), RiseShiftTable::kLevels - 2);
    const double wl = lx - double(l0);
    std::array<double, 2> byShape{};
    for (std::size_t shape = 0; shape < 2; ++shape) {
        const auto at = [&](const RiseShiftTable::Row &row) {
            return (1.0 - wl) * row.shiftS[shape][l0] + wl * row.shiftS[shape][l0 + 1];
        };
        byShape[shape] = (1.0 - w) * at(rows[r - 1]) + w * at(rows[r]);
    }
    *spread = 0.5 * std::abs(byShape[0] - byShape[1]);
    // A brake's deceleration builds up smoothly (the pressure's rise has no corners): the
    // raised cosine is the model, the linear ramp's difference from it the model's uncertainty.
    const double shift = byShape[0];
    return std::isfinite(shift) ? shift : 0.0;
}

/// The processing's own effect (docs U6): the zero-phase filter on a noise-free run, from the
/// method validation on simulated runs (docs/accuracy.md), and for the MFDD from the run's ABS
/// modulation, which the filter takes out of v_b and v_e.
QVector processingUncertainty(const RunCopy &rc, const RunFigures &f, FilterMode mode,
                              double nominalDtS, double speedNoise)
{
    QVector u = QVector::Zero();
    if (mode != FilterMode::Iso15037)
        return u;
    const double rate = 1.0 / nominalDtS;
    // Largest noise-free differences between the processed and the literal figures over the
    // validation sweep (20-100 Hz, rise 0.1-0.6 s, ABS 0-1 m/s^2), as rectangular half-widths.
    u[QS] = 0.0015 / kSqrt3;
    u[QTr] = (0.0005 + 0.032 / rate) / kSqrt3; // 2.1 ms at 20 Hz, 0.8 ms at 50, 0.5 at 100
    const MfddStep &md = f.mfdd;
    const Channels &c = rc.ch;
    if (md.b >= 0 && std::isfinite(md.mfddMps2)) {
        // The modulation the filter removed, from recorded minus filtered speed over [b, e],
        // less the white noise that the filter removes with it.
        double ss = 0.0;
        int n = 0;
        for (std::size_t k = std::size_t(md.b); k <= std::size_t(md.e); ++k) {
            const double r = c.rawV[k] - c.fv[k];
            ss += r * r;
            ++n;
        }
        // Share of white noise power in recorded minus filtered: the mean of (1 - G)^2 over
        // [0, fs/2], G = |H|^2 the forward-backward net gain (zero phase, real).
        thread_local double cachedRate = 0.0, cachedStop = 0.0;
        if (rate != cachedRate) {
            const ZeroPhaseFilter filter(rate);
            double stop = 0.0;
            constexpr int kSteps = 400;
            for (int i = 0; i < kSteps; ++i) {
                const double g = filter.designGain((i + 0.5) * 0.5 * rate / kSteps);
                stop += (1.0 - g) * (1.0 - g);
            }
            cachedRate = rate;
            cachedStop = stop / kSteps;
        }
        const double ripple = std::sqrt(std::max(0.0, ss / std::max(n, 1)
                                                          - cachedStop * speedNoise * speedNoise));
        // A speed error rho shifts the threshold crossings by rho / a, S_b by v_b rho / a and
        // S_e by v_e rho / a (independent at the two ends).
        const double a = md.mfddMps2, d = md.sEM - md.sBM;
        const double shift = std::hypot(md.vBMps, md.vEMps) * ripple / a;
        u[QMfdd] = std::hypot(a * shift / d, 0.0010 / kSqrt3);
    }
    return u;
}

/// The epoch discretisation (docs U6): the stop lies anywhere between e0-1 and e0; b and e
/// could equally be their successors.
QVector discretisationUncertainty(const RunCopy &rc, const RunFigures &f)
{
    QVector u = QVector::Zero();
    const Channels &c = rc.ch;
    if (f.stopped && f.e0 > f.window.a)
        u[QS] = (f.path.to(f.e0) - f.path.to(f.e0 - 1)) / kSqrt12;
    const MfddStep &md = f.mfdd;
    if (md.b >= 0 && std::isfinite(md.mfddMps2) && md.e > md.b + 1) {
        const std::size_t b = std::size_t(md.b), e = std::size_t(md.e);
        const double mb = mfddFormula(c.v[b + 1], md.vEMps, f.path.to(b + 1), md.sEM);
        const double me = e + 1 <= f.pathEnd
            ? mfddFormula(md.vBMps, c.v[e + 1], md.sBM, f.path.to(e + 1))
            : md.mfddMps2;
        u[QMfdd] = std::hypot(mb - md.mfddMps2, me - md.mfddMps2) / kSqrt12;
    }
    return u;
}

/// The Jacobian rows of the final figures in the intermediate quantities at q (formulas (8) and
/// (10) differentiated), in the order of UncertainFigure.
std::array<QVector, kUncertainFigureCount> jacobians(const QVector &q, const RunFigures &f)
{
    std::array<QVector, kUncertainFigureCount> j;
    for (QVector &x : j)
        x.setZero();
    j[0][QVa0] = 1.0;
    j[1][QS] = 1.0;
    j[2][QMfdd] = 1.0;
    j[3][QTr] = 1.0;
    // S_norm = S + t_r (v0 - va0) + (v0^2 - va0^2) / (2 MFDD)
    const double v0 = f.nominalSpeedMps, va = q[QVa0], a = q[QMfdd], tr = q[QTr];
    j[4][QS] = 1.0;
    j[4][QTr] = v0 - va;
    j[4][QVa0] = -tr - va / a;
    j[4][QMfdd] = -(v0 * v0 - va * va) / (2.0 * a * a);
    j[5][QYaw] = 1.0;
    const double sx = q[QX] >= 0 ? 1.0 : -1.0;
    j[6][QX] = sx;
    if (std::abs(q[QLat]) > std::abs(q[QX]))
        j[7][QLat] = q[QLat] >= 0 ? 1.0 : -1.0;
    else
        j[7][QX] = sx;
    // delta d = |X| + W/2 cos|yaw| + L/2 sin|yaw| - Wx/2
    const double y = std::abs(q[QYaw]) * kDeg, sy = q[QYaw] >= 0 ? 1.0 : -1.0;
    j[8][QX] = sx;
    j[8][QYaw] = sy * (-0.5 * f.vehicleWidthM * std::sin(y) + 0.5 * f.vehicleLengthM * std::cos(y))
        * kDeg;
    return j;
}

/// The limits of the run's verdicts, SI (NaN without a preset).
struct Limits {
    double distance = kNaN, mfdd = kNaN, tr = kNaN;
};

Limits limitsOf(const BrakeRunResult &r)
{
    Limits l;
    for (const VerdictResult &v : r.verdicts) {
        if (v.id == QLatin1String("distance"))
            l.distance = v.limit;
        else if (v.id == QLatin1String("mfdd"))
            l.mfdd = v.limit;
        else if (v.id == QLatin1String("coordination_time"))
            l.tr = v.limit;
    }
    return l;
}

/// A figure's u and probabilistically symmetric 95 % interval from samples of the final figures
/// (U7, U8); U is the larger distance from the value to an end. Nothing for a figure not evaluated.
void fromSamples(FigureUncertainty &fu, std::vector<double> &&v, double value)
{
    if (!std::isfinite(value))
        return;
    const SampleStats st = sampleStats(std::move(v));
    fu.u = st.u;
    fu.low = st.low;
    fu.high = st.high;
    fu.U = std::max(value - st.low, st.high - value);
    fu.monteCarlo = true;
}

void fromSamples(FigureUncertainty &fu, const std::vector<std::array<double, kUncertainFigureCount>> &samples,
                 int figure, double value)
{
    if (!std::isfinite(value))
        return;
    std::vector<double> v;
    v.reserve(samples.size());
    for (const auto &x : samples)
        v.push_back(x[std::size_t(figure)]);
    fromSamples(fu, std::move(v), value);
}

/// Probabilities of conformance from samples of the final figures.
void conformanceFromSamples(const std::vector<std::array<double, kUncertainFigureCount>> &ys,
                            const Limits &l, RunUncertainty &out)
{
    std::size_t nDist = 0, nMfdd = 0, nTr = 0, nLane = 0, nBrake = 0, total = 0, laneTotal = 0;
    for (const auto &y : ys) {
        if (!std::isfinite(y[4]) || !std::isfinite(y[2]))
            continue;
        ++total;
        const bool dist = y[4] <= l.distance, mfdd = y[2] >= l.mfdd;
        nDist += dist;
        nMfdd += mfdd;
        nBrake += dist || mfdd;
        nTr += y[3] <= l.tr;
        if (std::isfinite(y[8])) {
            ++laneTotal;
            nLane += y[8] <= 0.0;
        }
    }
    auto frac = [](std::size_t a, std::size_t n) { return n ? double(a) / double(n) : kNaN; };
    out.conformance = {{QStringLiteral("braking"), frac(nBrake, total)},
                       {QStringLiteral("distance"), frac(nDist, total)},
                       {QStringLiteral("mfdd"), frac(nMfdd, total)},
                       {QStringLiteral("lane"), frac(nLane, laneTotal)},
                       {QStringLiteral("coordination_time"), frac(nTr, total)}};
}

/// One independent input of the linear model.
struct Component {
    Input input = InPositionNoise; ///< the budget entry it belongs to
    bool rect = false;             ///< rectangular over centre +-halfWidth (else normal)
    QVector sens = QVector::Zero(); ///< rectangular: change of the quantities per unit input
    double halfWidth = 0.0;
    /// Rectangular: the input's expectation. Non-zero only for an effect the evaluation does not
    /// correct (the pedal switch's mean delay, docs U5): it moves the interval, not the value.
    double centre = 0.0;
    QMatrix cov = QMatrix::Zero(); ///< normal: covariance of the quantities
    static Component normal(Input in, const QMatrix &c)
    {
        Component x;
        x.input = in;
        x.cov = c;
        return x;
    }
    static Component rectangular(Input in, const QVector &s, double a, double centre = 0.0)
    {
        Component x;
        x.input = in;
        x.rect = true;
        x.sens = s;
        x.halfWidth = a;
        x.centre = centre;
        return x;
    }
};

/// P(Z1 <= h, Z2 <= k) for a standard bivariate normal with correlation rho: Phi(h) Phi(k) plus
/// the integral over the correlation (Plackett 1954), 20-point Gauss-Legendre.
double bivariateNormalCdf(double h, double k, double rho)
{
    rho = std::clamp(rho, -0.999, 0.999);
    static constexpr double x[10] = {0.0765265211334973, 0.2277858511416451, 0.3737060887154195,
                                     0.5108670019508271, 0.6360536807265150, 0.7463319064601508,
                                     0.8391169718222188, 0.9122344282513259, 0.9639719272779138,
                                     0.9931285991850949};
    static constexpr double w[10] = {0.1527533871307258, 0.1491729864726037, 0.1420961093183820,
                                     0.1316886384491766, 0.1181945319615184, 0.1019301198172404,
                                     0.0832767415767048, 0.0626720483341091, 0.0406014298003869,
                                     0.0176140071391521};
    double sum = 0.0;
    for (int i = 0; i < 10; ++i)
        for (double sgn : {-1.0, 1.0}) {
            const double r = 0.5 * rho * (1.0 + sgn * x[i]);
            const double one = 1.0 - r * r;
            sum += w[i] * std::exp(-(h * h - 2.0 * h * k * r + k * k) / (2.0 * one)) / std::sqrt(one);
        }
    return normalCdf(h) * normalCdf(k) + 0.5 * rho * sum / (2.0 * std::numbers::pi);
}

/// Half-width U with P(|N(0, sigma^2) + U(-a, a)| <= U) = p: the normal part convolved with
/// one rectangular distribution in closed form, G(x) = x Phi(x) + phi(x) the integral of Phi.
double coverageHalfWidth(double sigma, double a, double p)
{
    if (a <= 0.0)
        return sigma * 1.959963984540054;
    if (sigma <= 1e-12 * a)
        return p * a;
    auto G = [](double x) {
        return x * normalCdf(x) + std::exp(-0.5 * x * x) / std::sqrt(2.0 * std::numbers::pi);
    };
    auto prob = [&](double u) {
        return sigma / (2.0 * a)
            * (G((u + a) / sigma) - G((u - a) / sigma) - G((-u + a) / sigma) + G((-u - a) / sigma));
    };
    // Newton on prob(u) = p, whose derivative is twice the density of the sum at u, kept inside
    // a bracket that shrinks with every step (bisection where Newton would leave it).
    auto density2 = [&](double u) {
        return (normalCdf((u + a) / sigma) - normalCdf((u - a) / sigma)) / a;
    };
    double lo = 0.0, hi = a + 6.0 * sigma, u = std::min(hi, a * p + 2.0 * sigma);
    for (int i = 0; i < 60; ++i) {
        const double f = prob(u) - p;
        (f < 0.0 ? lo : hi) = u;
        const double d = density2(u);
        double next = d > 0.0 ? u - f / d : 0.5 * (lo + hi);
        if (!(next > lo && next < hi))
            next = 0.5 * (lo + hi);
        const bool done = std::abs(next - u) <= 1e-9 * (a + sigma);
        u = next;
        if (done || hi - lo <= 1e-9 * (a + sigma))
            break;
    }
    return u;
}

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

/// What the Monte Carlo draws beside the receiver noise, and how it enters.
struct SystematicDraw {
    double pedalS = 0, timeS = 0, speedMps = 0, alongM = 0, crossM = 0, upM = 0, headingDeg = 0;
};

struct McContext {
    const RunCopy *base = nullptr;
    const RunFigures *baseFigures = nullptr; ///< on the copy
    QVector qBase, qEstimate;
    const RunFigures *estimate = nullptr;    ///< on the whole log (nominal speed, lane inputs)
    const TestConditions *cond = nullptr;
    ProcessOptions po;
    NoiseModel noise;
    UncertaintyBudget budget;
    QVector processing, discretisation;
    double trProcessingShift = 0.0; ///< coordinationProcessingShift of the run
    double trProcessingHalfWidth = 0.0; ///< t_r's processing row, rectangular half-width
    double tA0 = kNaN, tStop = kNaN;
};

void runTrials(const McContext &ctx, std::uint64_t seed, int count,
               std::vector<std::array<double, kUncertainFigureCount>> &out)
{
    const RawChannels &b = ctx.base->raw;
    const std::size_t m = b.size();
    RawChannels trial = b;
    Channels ch;
    Rng rng(seed);
    const UncertaintyBudget &bu = ctx.budget;
    const NoiseModel &nz = ctx.noise;
    const double span = std::max(ctx.tStop - ctx.tA0, 1e-3);
    const double de = ctx.baseFigures->line.ok ? ctx.baseFigures->line.dirEast : 0.0;
    const double dn = ctx.baseFigures->line.ok ? ctx.baseFigures->line.dirNorth : 0.0;
    const double walkH = std::sqrt(nz.positionDriftM2PerS), walkU = std::sqrt(nz.upDriftM2PerS),
                 walkP = std::sqrt(nz.headingDriftDeg2PerS);
    for (int i = 0; i < count; ++i) {
        SystematicDraw s;
        s.pedalS = rng.uniform(bu.pedalDelayMinS, bu.pedalDelayMaxS);
        s.timeS = rng.uniform(-bu.timeMpeS, bu.timeMpeS);
        s.speedMps = rng.uniform(-bu.speedMpeMps, bu.speedMpeMps);
        s.alongM = rng.uniform(-bu.positionMpeM, bu.positionMpeM);
        s.crossM = rng.uniform(-bu.positionMpeM, bu.positionMpeM);
        s.upM = rng.uniform(-bu.positionMpeM, bu.positionMpeM);
        s.headingDeg = rng.uniform(-bu.headingMpeDeg, bu.headingMpeDeg);
        double we = 0, wn = 0, wu = 0, wp = 0;
        for (std::size_t k = 0; k < m; ++k) {
            const double sdt = k ? std::sqrt(b.t[k] - b.t[k - 1]) : 0.0;
            if (walkH > 0) {
                we += walkH * sdt * rng.normal();
                wn += walkH * sdt * rng.normal();
            }
            if (walkU > 0)
                wu += walkU * sdt * rng.normal();
            if (walkP > 0)
                wp += walkP * sdt * rng.normal();
            const double r = std::clamp((b.t[k] - ctx.tA0) / span, 0.0, 1.0);
            trial.e[k] = b.e[k] + nz.positionM * rng.normal() + we + r * (s.alongM * de - s.crossM * dn);
            trial.n[k] = b.n[k] + nz.positionM * rng.normal() + wn + r * (s.alongM * dn + s.crossM * de);
            trial.u[k] = b.u[k] + nz.upM * rng.normal() + wu + r * s.upM;
            trial.v[k] = b.v[k] + nz.speedMps * rng.normal() + s.speedMps;
            trial.psi[k] = b.psi[k] + nz.headingDeg * rng.normal() + wp + r * s.headingDeg;
        }
        processChannels(trial, 0, m, ctx.po, ch);
        // The switch fires late by the delay: the pedal was applied that much earlier.
        const RunFigures f = evaluateFigures(ch, ctx.base->span, ctx.tA0 - s.pedalS + s.timeS, *ctx.cond);
        QVector q = ctx.qEstimate + (quantities(f, ch) - ctx.qBase);
        // Processing (normal, or rectangular where tabulated) and discretisation (rectangular).
        q[QS] += ctx.processing[QS] * kSqrt3 * (2.0 * rng.uniform() - 1.0)
            + ctx.discretisation[QS] * kSqrt3 * (2.0 * rng.uniform() - 1.0);
        q[QTr] += ctx.trProcessingHalfWidth * (2.0 * rng.uniform() - 1.0)
            - ctx.trProcessingShift;
        q[QMfdd] += ctx.processing[QMfdd] * rng.normal()
            + ctx.discretisation[QMfdd] * kSqrt3 * (2.0 * rng.uniform() - 1.0);
        out.push_back(finalFigures(q, *ctx.estimate));
    }
}

} // namespace

const std::vector<QString> &uncertaintyInputNames()
{
    static const std::vector<QString> names{
        QStringLiteral("position_noise"), QStringLiteral("up_noise"),
        QStringLiteral("speed_noise"),    QStringLiteral("heading_noise"),
        QStringLiteral("pedal_delay"),    QStringLiteral("speed_mpe"),
        QStringLiteral("position_mpe"),   QStringLiteral("heading_mpe"),
        QStringLiteral("time_mpe"),       QStringLiteral("processing"),
        QStringLiteral("epoch_discretisation")};
    return names;
}

const char *uncertainFigureKey(UncertainFigure f)
{
    static const char *keys[kUncertainFigureCount] = {
        "v_a0_kmh", "braking_distance_m", "mfdd_ms2", "coordination_time_s",
        "corrected_distance_m", "yaw_deg", "stop_offset_m", "lateral_deviation_m",
        "lane_departure_m"};
    return keys[int(f)];
}

double uncertainFigureScale(UncertainFigure f)
{
    return f == UncertainFigure::InitialSpeed ? 3.6 : 1.0;
}

double uncertainFigureValue(const BrakeRunResult &r, UncertainFigure f)
{
    switch (f) {
    case UncertainFigure::InitialSpeed: return r.vA0Mps;
    case UncertainFigure::BrakingDistance: return r.brakingDistanceM;
    case UncertainFigure::Mfdd: return r.mfddMps2;
    case UncertainFigure::CoordinationTime: return r.coordinationTimeS;
    case UncertainFigure::CorrectedDistance: return r.correctedDistanceM;
    case UncertainFigure::Yaw: return r.yawDeg;
    case UncertainFigure::StopOffset: return r.stopOffsetM;
    case UncertainFigure::LateralDeviation: return r.lateralDeviationM;
    case UncertainFigure::LaneDeparture: return r.laneDepartureM;
    }
    return kNaN;
}

QString uncertaintyMethodKey(UncertaintyMethod m)
{
    switch (m) {
    case UncertaintyMethod::Gum: return QStringLiteral("gum");
    case UncertaintyMethod::MonteCarlo: return QStringLiteral("mc");
    case UncertaintyMethod::None: break;
    }
    return QStringLiteral("none");
}

QString decisionRuleKey(DecisionRule r)
{
    return r == DecisionRule::Guarded ? QStringLiteral("guarded") : QStringLiteral("simple");
}

double normalCdf(double x)
{
    return 0.5 * std::erfc(-x / std::numbers::sqrt2);
}

// ---- BUDGET.json ---------------------------------------------------------------------------

Result<UncertaintyBudget> UncertaintyBudget::fromJson(const QByteArray &json)
{
    QJsonParseError pe;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &pe);
    if (pe.error != QJsonParseError::NoError)
        return Error{ErrorCode::Format, -1, pe.offset,
                     QStringLiteral("BUDGET.json is not JSON: %1").arg(pe.errorString())};
    if (!doc.isObject())
        return Error{ErrorCode::Format, -1, -1, QStringLiteral("BUDGET.json must hold one object")};
    return fromJsonObject(doc.object());
}

Result<UncertaintyBudget> UncertaintyBudget::fromJsonObject(const QJsonObject &o)
{
    UncertaintyBudget b;
    auto bad = [](const QString &what) {
        return Error{ErrorCode::Format, -1, -1, QStringLiteral("BUDGET.json: %1").arg(what)};
    };
    static const QStringList known{QStringLiteral("speed_mpe_kmh"), QStringLiteral("position_mpe_m"),
                                   QStringLiteral("heading_mpe_deg"), QStringLiteral("time_mpe_s"),
                                   QStringLiteral("pedal_delay_s"), QStringLiteral("noise")};
    for (const QString &k : o.keys())
        if (!known.contains(k))
            return bad(QStringLiteral("unknown key '%1'").arg(k));
    auto number = [&](const char *key, double &out, double scale) -> bool {
        const QJsonValue v = o.value(QLatin1String(key));
        if (v.isUndefined())
            return true;
        if (!v.isDouble() || !std::isfinite(v.toDouble()) || v.toDouble() < 0)
            return false;
        out = v.toDouble() * scale;
        return true;
    };
    if (!number("speed_mpe_kmh", b.speedMpeMps, 1.0 / 3.6))
        return bad(QStringLiteral("speed_mpe_kmh must be a number >= 0"));
    if (!number("position_mpe_m", b.positionMpeM, 1.0))
        return bad(QStringLiteral("position_mpe_m must be a number >= 0"));
    if (!number("heading_mpe_deg", b.headingMpeDeg, 1.0))
        return bad(QStringLiteral("heading_mpe_deg must be a number >= 0"));
    if (!number("time_mpe_s", b.timeMpeS, 1.0))
        return bad(QStringLiteral("time_mpe_s must be a number >= 0"));
    const QJsonValue pedal = o.value(QLatin1String("pedal_delay_s"));
    if (!pedal.isUndefined()) {
        const QJsonArray a = pedal.toArray();
        if (pedal.isDouble() && pedal.toDouble() == 0.0) {
            b.pedalDelayMinS = b.pedalDelayMaxS = 0.0;
        } else if (a.size() == 2 && a[0].isDouble() && a[1].isDouble()
                   && a[0].toDouble() <= a[1].toDouble() && std::isfinite(a[0].toDouble())
                   && std::isfinite(a[1].toDouble())) {
            b.pedalDelayMinS = a[0].toDouble();
            b.pedalDelayMaxS = a[1].toDouble();
        } else {
            return bad(QStringLiteral("pedal_delay_s must be [min, max] in seconds (or 0)"));
        }
    }
    const QJsonValue noise = o.value(QLatin1String("noise"));
    if (noise.isString()) {
        if (noise.toString() != QLatin1String("from_data"))
            return bad(QStringLiteral("noise must be \"from_data\" or an object"));
    } else if (noise.isObject()) {
        const QJsonObject n = noise.toObject();
        static const QStringList nk{QStringLiteral("position_m"), QStringLiteral("up_m"),
                                    QStringLiteral("speed_kmh"), QStringLiteral("heading_deg")};
        for (const QString &k : n.keys())
            if (!nk.contains(k))
                return bad(QStringLiteral("unknown key 'noise.%1'").arg(k));
        b.noiseFromData = false;
        auto sigma = [&](const char *key, double &out, double scale) {
            const QJsonValue v = n.value(QLatin1String(key));
            if (v.isUndefined())
                return true;
            if (!v.isDouble() || v.toDouble() < 0 || !std::isfinite(v.toDouble()))
                return false;
            out = v.toDouble() * scale;
            return true;
        };
        if (!sigma("position_m", b.noisePositionM, 1.0) || !sigma("up_m", b.noiseUpM, 1.0)
            || !sigma("speed_kmh", b.noiseSpeedMps, 1.0 / 3.6)
            || !sigma("heading_deg", b.noiseHeadingDeg, 1.0))
            return bad(QStringLiteral("noise.* must be standard deviations >= 0"));
    } else if (!noise.isUndefined()) {
        return bad(QStringLiteral("noise must be \"from_data\" or an object"));
    }
    return b;
}

QJsonObject UncertaintyBudget::toJson() const
{
    QJsonObject o;
    o[QLatin1String("speed_mpe_kmh")] = speedMpeMps * 3.6;
    o[QLatin1String("position_mpe_m")] = positionMpeM;
    o[QLatin1String("heading_mpe_deg")] = headingMpeDeg;
    o[QLatin1String("time_mpe_s")] = timeMpeS;
    o[QLatin1String("pedal_delay_s")] = QJsonArray{QJsonValue(pedalDelayMinS), QJsonValue(pedalDelayMaxS)};
    if (noiseFromData) {
        o[QLatin1String("noise")] = QStringLiteral("from_data");
    } else {
        QJsonObject n;
        n[QLatin1String("position_m")] = noisePositionM;
        n[QLatin1String("up_m")] = noiseUpM;
        n[QLatin1String("speed_kmh")] = noiseSpeedMps * 3.6;
        n[QLatin1String("heading_deg")] = noiseHeadingDeg;
        o[QLatin1String("noise")] = n;
    }
    return o;
}

// ---- The evaluation of one run ------------------------------------------------------------

NoiseModel estimateLogNoise(const RawChannels &raw, const Channels &c,
                            const std::vector<std::pair<std::size_t, std::size_t>> &spans,
                            const std::vector<double> &pedalTimesS, const TestConditions &cond)
{
    // Each run's statistics on all cores, added in the runs' order.
    const std::size_t count = std::min(spans.size(), pedalTimesS.size());
    std::vector<NoiseStats> each(count);
    parallelItems(count, [&](std::size_t i) {
        const RunFigures f = evaluateFigures(c, {spans[i].first, spans[i].second}, pedalTimesS[i], cond);
        if (f.window.inside && f.window.count >= 2)
            addNoiseStats(each[i], raw, c, f, spans[i].second);
    });
    NoiseStats s;
    for (const NoiseStats &x : each)
        s.add(x);
    return noiseFromStats(s);
}

RunUncertainty evaluateRunUncertainty(const RawChannels &raw, const Channels &c,
                                      std::size_t spanStart, std::size_t spanEnd,
                                      const BrakeRunResult &run, const TestConditions &cond,
                                      double nominalDtS, const UncertaintyOptions &opt)
{
    RunUncertainty out;
    out.method = opt.method;
    if (opt.method == UncertaintyMethod::None)
        return out;
    const double tA0 = run.pedalTimeS;
    const RunFigures fg = evaluateFigures(c, {spanStart, spanEnd}, tA0, cond);
    if (!fg.window.inside || fg.window.count < 2)
        return out;
    const UncertaintyBudget &bu = opt.budget;
    out.noise = bu.noiseFromData && opt.logNoise ? *opt.logNoise : estimateNoise(raw, c, fg, spanEnd, bu);

    // The channels around the run, copied and processed again on their own (the filter's ends
    // lie kPreMarginS / kPostMarginS away from every epoch the formulas read).
    std::size_t from = fg.window.w0, to = fg.pathEnd + 1;
    while (from > spanStart && c.t[fg.window.w0] - c.t[from - 1] <= kPreMarginS)
        --from;
    while (to < spanEnd && c.t[to] - c.t[fg.pathEnd] <= kPostMarginS)
        ++to;
    // The linear model reads the evaluation's own processed samples around the run.
    RunCopy base;
    copyFromLog(raw, c, from, to, base);
    const ProcessOptions po = processOptions(cond, nominalDtS);
    const RunFigures fb = evaluateFigures(base.ch, base.span, tA0, cond);
    if (!fb.window.inside)
        return out;
    const QVector q = quantities(fg, c);

    // ---- Linear model: the inputs' effects on the intermediate quantities -------------------
    std::vector<Component> comps;
    // The position drifts' sensitivities (docs U5), from the gradients below.
    const double driftStep = std::max(bu.positionMpeM / kSqrt3, 1e-3);
    std::array<QVector, 3> driftSens;
    {
        std::array<Gradient, kQ> g = gradients(base.ch, fb, tA0, cond.filter);
        driftSens = positionDriftSensitivities(g, base.ch, fb, tA0, driftStep);
        const std::array<RawGradient, kQ> r = toRaw(std::move(g), base.ch, cond, nominalDtS);
        const NoiseModel &nz = out.noise;
        // Per channel (e, n, u, v, psi) the Gram matrices of the raw gradients (white noise)
        // and of their walk vectors (drift), all quantities at once (docs U4).
        const bool drift[5] = {nz.positionDriftM2PerS > 0, nz.positionDriftM2PerS > 0,
                               nz.upDriftM2PerS > 0, false, nz.headingDriftDeg2PerS > 0};
        std::array<QMatrix, 5> white, walk;
        gradientGrams(r, base.ch.t, drift, white, walk);
        std::array<QMatrix, 4> noiseCov;
        noiseCov[0] = nz.positionM * nz.positionM * (white[0] + white[1]);
        if (nz.positionDriftM2PerS > 0)
            noiseCov[0] += nz.positionDriftM2PerS * (walk[0] + walk[1]);
        noiseCov[1] = nz.upM * nz.upM * white[2];
        if (nz.upDriftM2PerS > 0)
            noiseCov[1] += nz.upDriftM2PerS * walk[2];
        noiseCov[2] = nz.speedMps * nz.speedMps * white[3];
        noiseCov[3] = nz.headingDeg * nz.headingDeg * white[4];
        if (nz.headingDriftDeg2PerS > 0)
            noiseCov[3] += nz.headingDriftDeg2PerS * walk[4];
        for (auto [in, k] : {std::pair{InPositionNoise, 0}, {InUpNoise, 1}, {InSpeedNoise, 2},
                             {InHeadingNoise, 3}})
            comps.push_back(Component::normal(in, noiseCov[std::size_t(k)]));
    }
    {
        // Systematic inputs (docs U5), rectangular over +-a: the sensitivities by secants on the
        // processed copy; the position drifts' from the gradients (positionDriftSensitivities).
        RunCopy work;
        copyFromLog(raw, c, from, to, work);
        auto add = [&](Input in, Perturbation p, double a) {
            if (a <= 0.0)
                return;
            const QVector sens = sensitivity(work, base, fb, tA0, p, cond);
            comps.push_back(Component::rectangular(in, sens, a));
        };
        // The step is the input's own standard uncertainty (at least a small floor): the epoch
        // selections b, e and e0 are step functions of the inputs, and a secant over +-u gives
        // the change the input causes at its own scale (docs U5).
        // The pedal's delay and the receiver's time error both move t_a0 against the epochs: one
        // sensitivity serves both.
        Perturbation p;
        const double aPedal = 0.5 * (bu.pedalDelayMaxS - bu.pedalDelayMinS);
        const double pedalMean = 0.5 * (bu.pedalDelayMaxS + bu.pedalDelayMinS);
        p.tShiftS = std::max(aPedal / kSqrt3, 1e-4);
        if (aPedal > 0.0 || pedalMean > 0.0 || bu.timeMpeS > 0.0) {
            const QVector sens = sensitivity(work, base, fb, tA0, p, cond);
            // The switch fires late by the delay: t_a0 of the pedal itself is earlier by the
            // delay's mean, which the figures (t_a0 at the switch signal, clause 7) keep.
            if (aPedal > 0.0 || pedalMean > 0.0)
                comps.push_back(Component::rectangular(InPedalDelay, sens, aPedal, -pedalMean));
            if (bu.timeMpeS > 0.0)
                comps.push_back(Component::rectangular(InTimeMpe, sens, bu.timeMpeS));
        }
        p = {};
        p.speedMps = std::max(bu.speedMpeMps / kSqrt3, 1e-3);
        add(InSpeedMpe, p, bu.speedMpeMps);
        if (bu.positionMpeM > 0.0)
            for (const QVector &sens : driftSens) // along, across, up
                comps.push_back(Component::rectangular(InPositionMpe, sens, bu.positionMpeM));
        p = {};
        p.headingDeg = std::max(bu.headingMpeDeg / kSqrt3, 1e-3);
        add(InHeadingMpe, p, bu.headingMpeDeg);
    }
    const QVector proc = processingUncertainty(base, fb, cond.filter, nominalDtS, out.noise.speedMps);
    const QVector disc = discretisationUncertainty(base, fb);
    auto unit = [](Q i) {
        QVector e = QVector::Zero();
        e[i] = 1.0;
        return e;
    };
    if (proc[QS] > 0)
        comps.push_back(Component::rectangular(InProcessing, unit(QS), proc[QS] * kSqrt3));
    // t_r: the processing's shift of the crossing, estimated on this run, is an effect the
    // figure does not correct: it moves the interval (as the pedal delay's mean does), and the
    // validation's bound stays as the uncertainty of that estimate.
    double trSpread = 0.0;
    const double trShift = cond.filter == FilterMode::Iso15037 && opt.model >= 2
        ? coordinationProcessingShift(base.ch, fb, 1.0 / nominalDtS, &trSpread)
        : 0.0;
    const double trHalfWidth = std::hypot(proc[QTr] * kSqrt3, trSpread);
    if (trHalfWidth > 0 || trShift != 0.0)
        comps.push_back(Component::rectangular(InProcessing, unit(QTr), trHalfWidth, -trShift));
    if (proc[QMfdd] > 0) {
        QMatrix m = QMatrix::Zero();
        m(QMfdd, QMfdd) = proc[QMfdd] * proc[QMfdd];
        comps.push_back(Component::normal(InProcessing, m));
    }
    if (disc[QS] > 0)
        comps.push_back(Component::rectangular(InDiscretisation, unit(QS), disc[QS] * kSqrt3));
    if (disc[QMfdd] > 0)
        comps.push_back(Component::rectangular(InDiscretisation, unit(QMfdd), disc[QMfdd] * kSqrt3));

    // ---- Figures: linear propagation, the budgets and the coverage intervals ----------------
    const std::array<double, kUncertainFigureCount> y = finalFigures(q, fg);
    const std::array<QVector, kUncertainFigureCount> jac = jacobians(q, fg);
    std::array<double, kUncertainFigureCount> shifts{};
    for (int fi = 0; fi < kUncertainFigureCount; ++fi) {
        FigureUncertainty &fu = out.figures[std::size_t(fi)];
        if (!std::isfinite(y[std::size_t(fi)]))
            continue;
        QVector j = jac[std::size_t(fi)];
        for (int i = 0; i < kQ; ++i)
            if (!std::isfinite(q[i]))
                j[i] = 0.0;
        std::array<double, kInputs> var{};
        double normalVar = 0.0;
        double shift = 0.0;
        std::vector<double> halfWidths;
        for (const Component &cp : comps) {
            if (cp.rect) {
                shift += double(j.dot(cp.sens)) * cp.centre;
                const double a = std::abs(double(j.dot(cp.sens))) * cp.halfWidth;
                var[cp.input] += a * a / 3.0;
                halfWidths.push_back(a);
            } else {
                const double v = std::max(0.0, double(j.transpose() * cp.cov * j));
                var[cp.input] += v;
                normalVar += v;
            }
        }
        double total = 0.0;
        for (int in = 0; in < kInputs; ++in) {
            total += var[std::size_t(in)];
            fu.budget.push_back({uncertaintyInputNames()[std::size_t(in)], std::sqrt(var[std::size_t(in)])});
        }
        std::stable_sort(fu.budget.begin(), fu.budget.end(),
                         [](const BudgetContribution &x, const BudgetContribution &z) { return x.u > z.u; });
        fu.u = std::sqrt(total);
        // The coverage interval of the linear model's output: the largest rectangular input
        // kept as it is, the others with the normal part (JJF 1059.1 / GUM G.6.5: a dominant
        // rectangular input makes k smaller than 2). Symmetric about the value.
        const auto dominant = std::max_element(halfWidths.begin(), halfWidths.end());
        const double aDom = dominant == halfWidths.end() ? 0.0 : *dominant;
        const double sigma = std::sqrt(std::max(0.0, total - aDom * aDom / 3.0));
        // An uncorrected mean effect (the pedal delay's) moves the interval off the value; U is
        // then the larger distance from the value to an end.
        const double half = coverageHalfWidth(sigma, aDom, 0.95);
        shifts[std::size_t(fi)] = shift;
        fu.low = y[std::size_t(fi)] + shift - half;
        fu.high = y[std::size_t(fi)] + shift + half;
        fu.U = half + std::abs(shift);
    }
    const Limits limits = limitsOf(run);

    if (opt.method == UncertaintyMethod::Gum) {
        // Standard uncertainties and covariance of the intermediate quantities.
        QMatrix totalCov = QMatrix::Zero();
        for (const Component &cp : comps)
            totalCov += cp.rect ? QMatrix(cp.sens * cp.sens.transpose() * cp.halfWidth * cp.halfWidth / 3.0)
                                : cp.cov;
        // The last stage by sampling the linear model with the inputs' own distributions where
        // it is not linear: |X| near 0, the largest |offset| and formula (10)'s |yaw| near 0
        // (docs U8). Elsewhere the linear result stands.
        // Near zero: the distribution of the linear combination w . q reaches zero, i.e. its
        // expectation lies within the rectangular inputs' summed half-widths plus four standard
        // deviations of its normal part (beyond, the probability of a change of sign is below
        // 3e-5 and |.| or max(.) of it is linear). With no rectangular part this is 4 u.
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
        auto nearZero = [&](Q i) { return std::isfinite(q[i]) && reachesZero(unit(i)); };
        // The lateral deviation max(|Lat|, |X|) is not linear either where |Lat| - |X| may
        // change sign (Lat at an epoch before the stop, hardly farther out than X).
        QVector latOverX = QVector::Zero();
        if (std::isfinite(q[QLat]) && std::isfinite(q[QX]) && q[QLat] != q[QX]) {
            latOverX[QLat] = q[QLat] >= 0 ? 1.0 : -1.0;
            latOverX[QX] = q[QX] >= 0 ? -1.0 : 1.0;
        }
        const bool laneInputs = std::isfinite(fg.vehicleWidthM) && std::isfinite(fg.vehicleLengthM);
        const bool kink = nearZero(QX) || nearZero(QLat) || (laneInputs && nearZero(QYaw))
            || (latOverX.any() && reachesZero(latOverX));
        auto probability = [&](int fi, double limit, bool upper) {
            const FigureUncertainty &fu = out.figures[std::size_t(fi)];
            const double v = y[std::size_t(fi)] + shifts[std::size_t(fi)]; // the expectation
            if (!std::isfinite(limit) || !std::isfinite(fu.u) || !std::isfinite(v))
                return kNaN;
            if (fu.u <= 0.0)
                return upper ? double(v <= limit) : double(v >= limit);
            return normalCdf((upper ? limit - v : v - limit) / fu.u);
        };
        // The verdict probabilities of the linear figures from the normal distribution, the
        // braking one (distance or MFDD) from their joint normal distribution.
        const double pDist = probability(4, limits.distance, true);
        const double pMfdd = probability(2, limits.mfdd, false);
        double pBrake = kNaN;
        if (std::isfinite(pDist) && std::isfinite(pMfdd)) {
            const QVector &js = jac[4], &jm = jac[2];
            const double us = out.figures[4].u, um = out.figures[2].u;
            const double rho = us > 0 && um > 0
                ? double(js.transpose() * totalCov * jm) / (us * um) : 0.0;
            const double za = (limits.distance - y[4] - shifts[4]) / std::max(us, 1e-300);
            const double zb = (y[2] + shifts[2] - limits.mfdd) / std::max(um, 1e-300);
            pBrake = pDist + pMfdd - bivariateNormalCdf(za, zb, -rho);
            pBrake = std::clamp(pBrake, 0.0, 1.0);
        }
        double pLane = probability(8, 0.0, true);
        if (kink) {
            // The last stage sampled: |X|, max(|Lat|, |X|) and formula (10) of the sampled
            // yaw, X and Lat. Where Lat is X in value and in every input's effect (the largest
            // offset is the stop's own, and no secant moved it elsewhere), the lateral deviation
            // is |X| itself and Lat is not drawn; the yaw only for formula (10).
            const bool lane = std::isfinite(y[8]);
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
            // Without lane inputs and with at most one rectangular input kept as such (the
            // position MPE across, as a rule), d and the lateral deviation from their
            // distributions in closed form instead of samples (docs U8).
            // Otherwise (and always with the lane inputs: formula (10) reads the yaw) by
            // sampling the same model. The budgets stay the linear ones (the same inputs).
            // Model 3 (docs U8): records and sessions of models 1 and 2 evaluate again to the
            // sampled figures they were issued with.
            if (lane || opt.model < 3 || !offsetsInClosedForm(q, comps, latIsX, y, out)) {
                const std::uint64_t seed = mixSeed(opt.seed, quint64(run.index), 0x5747, 0);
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
                        dd[k] = laneDepartureFormula(d[k], dd[k], fg.vehicleWidthM,
                                                     fg.vehicleLengthM, fg.laneWidthM);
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
        }
        out.conformance = {{QStringLiteral("braking"), pBrake},
                           {QStringLiteral("distance"), pDist},
                           {QStringLiteral("mfdd"), pMfdd},
                           {QStringLiteral("lane"), pLane},
                           {QStringLiteral("coordination_time"), probability(3, limits.tr, true)}};
        return out;
    }

    // ---- Monte Carlo (JJF 1059.2 / GUM-S1) --------------------------------------------------
    // The trials process their perturbed copies of the raw epochs around the run; the copy is
    // processed once unperturbed, and each trial's figures enter as differences from it, so
    // that the filter's ends at the copy's edges cancel.
    RunCopy mcBase;
    mcBase.from = from;
    makeRawCopy(raw, from, to, mcBase.raw);
    processChannels(mcBase.raw, 0, mcBase.raw.size(), po, mcBase.ch);
    mcBase.span = {0, mcBase.raw.size()};
    const RunFigures fmc = evaluateFigures(mcBase.ch, mcBase.span, tA0, cond);
    if (!fmc.window.inside)
        return out;
    const QVector qBase = quantities(fmc, mcBase.ch);
    McContext ctx;
    ctx.base = &mcBase;
    ctx.baseFigures = &fmc;
    ctx.qBase = qBase;
    ctx.qEstimate = q;
    ctx.estimate = &fg;
    ctx.cond = &cond;
    ctx.po = po;
    ctx.noise = out.noise;
    ctx.budget = bu;
    ctx.processing = proc;
    ctx.trProcessingShift = trShift;
    ctx.trProcessingHalfWidth = trHalfWidth;
    ctx.discretisation = disc;
    ctx.tA0 = tA0;
    ctx.tStop = fmc.stopped ? mcBase.ch.t[fmc.e0] : mcBase.ch.t[mcBase.ch.size() - 1];
    std::vector<std::array<double, kUncertainFigureCount>> all;
    std::vector<std::array<std::vector<double>, 4>> blockStats(kUncertainFigureCount);
    std::atomic<bool> cancel{false};
    std::mutex progressMutex;
    const bool fixed = opt.trials > 0;
    const qint64 target = fixed ? opt.trials : kMcBlock;
    int block = 0;
    qint64 done = 0;
    while (true) {
        const qint64 thisBlock = fixed ? target : kMcBlock;
        const int chunks = int((thisBlock + kMcChunk - 1) / kMcChunk);
        std::vector<std::vector<std::array<double, kUncertainFigureCount>>> parts(static_cast<std::size_t>(chunks));
        parallelItems(std::size_t(chunks), [&](std::size_t k) {
            if (cancel.load())
                return;
            const int count = int(std::min<qint64>(kMcChunk, thisBlock - qint64(k) * kMcChunk));
            parts[k].reserve(std::size_t(count));
            runTrials(ctx, mixSeed(opt.seed, quint64(run.index), quint64(block), k), count, parts[k]);
            if (opt.progress) {
                const std::lock_guard lock(progressMutex);
                done += count;
                const double fraction = fixed ? double(done) / double(target)
                                              : std::min(0.99, double(block + 1) / 4.0);
                if (!opt.progress(fraction))
                    cancel.store(true);
            }
        });
        if (cancel.load()) {
            out.cancelled = true;
            return out;
        }
        std::vector<std::array<double, kUncertainFigureCount>> blockValues;
        for (auto &p : parts)
            blockValues.insert(blockValues.end(), p.begin(), p.end());
        for (int fi = 0; fi < kUncertainFigureCount; ++fi) {
            std::vector<double> v;
            for (const auto &x : blockValues)
                v.push_back(x[std::size_t(fi)]);
            const SampleStats st = sampleStats(std::move(v));
            blockStats[std::size_t(fi)][0].push_back(st.mean);
            blockStats[std::size_t(fi)][1].push_back(st.u);
            blockStats[std::size_t(fi)][2].push_back(st.low);
            blockStats[std::size_t(fi)][3].push_back(st.high);
        }
        all.insert(all.end(), blockValues.begin(), blockValues.end());
        ++block;
        if (fixed)
            break;
        if (block < 2)
            continue;
        // GUM-S1 7.9.4: stable when twice the standard deviation of each block average is within
        // the numerical tolerance delta = 1/2 10^l of u written with one significant digit
        // (ndig = 1, 7.9.2: U is printed with one significant digit at the record's resolution,
        // docs U7).
        bool stable = true;
        for (int fi = 0; fi < kUncertainFigureCount && stable; ++fi) {
            std::vector<double> v;
            for (const auto &x : all)
                v.push_back(x[std::size_t(fi)]);
            const SampleStats st = sampleStats(std::move(v));
            if (!std::isfinite(st.u) || st.u <= 0.0)
                continue;
            const double l = std::floor(std::log10(st.u));
            const double delta = 0.5 * std::pow(10.0, l);
            for (const std::vector<double> &bs : blockStats[std::size_t(fi)]) {
                const double mean = std::accumulate(bs.begin(), bs.end(), 0.0) / double(bs.size());
                double ss = 0.0;
                for (double x : bs)
                    ss += (x - mean) * (x - mean);
                const double sAvg = std::sqrt(ss / (double(bs.size()) * double(bs.size() - 1)));
                if (!(2.0 * sAvg <= delta))
                    stable = false;
            }
        }
        if (stable)
            break;
        if (block >= kMcMaxBlocks) {
            out.converged = false;
            break;
        }
    }
    out.trials = qint64(all.size());
    for (int fi = 0; fi < kUncertainFigureCount; ++fi)
        fromSamples(out.figures[std::size_t(fi)], all, fi, y[std::size_t(fi)]);
    conformanceFromSamples(all, limits, out);
    return out;
}

// ---- Decision rule (ILAC-G8:09/2019) -------------------------------------------------------

void applyDecisionRule(BrakeRunResult &r, DecisionRule rule)
{
    const RunUncertainty &un = r.uncertainty;
    auto interval = [&](const QString &id, double &low, double &high) {
        UncertainFigure f = UncertainFigure::CorrectedDistance;
        if (id == QLatin1String("mfdd"))
            f = UncertainFigure::Mfdd;
        else if (id == QLatin1String("lane"))
            f = UncertainFigure::LaneDeparture;
        else if (id == QLatin1String("coordination_time"))
            f = UncertainFigure::CoordinationTime;
        const FigureUncertainty &fu = un.figures[std::size_t(f)];
        low = fu.low;
        high = fu.high;
    };
    double pMfdd = kNaN;
    bool distanceNotJudged = false;
    for (VerdictResult &v : r.verdicts) {
        v.rule = rule;
        v.conformanceProbability = kNaN;
        for (const auto &[id, p] : un.conformance)
            if (id == v.id)
                v.conformanceProbability = p;
        if (v.id == QLatin1String("mfdd"))
            pMfdd = v.conformanceProbability;
        if (v.id == QLatin1String("distance") && v.status == CheckStatus::NotEvaluable
            && v.reason.code == NoteCode::DistanceLimitAtOtherSpeed)
            distanceNotJudged = true;
    }
    if (distanceNotJudged) {
        // The distance is not judged (S_norm at another speed than the limit's): braking is the
        // MFDD's alone, and so is its probability of conformance.
        for (VerdictResult &v : r.verdicts) {
            if (v.id == QLatin1String("distance"))
                v.conformanceProbability = kNaN;
            else if (v.id == QLatin1String("braking"))
                v.conformanceProbability = pMfdd;
        }
    }
    if (rule == DecisionRule::Guarded && un.method != UncertaintyMethod::None) {
        // Guard band w = U: pass when the whole interval conforms, fail when none of it does,
        // otherwise conditional (ILAC-G8 4.2.2, non-binary statement).
        for (VerdictResult &v : r.verdicts) {
            if (v.id == QLatin1String("braking") || v.status == CheckStatus::NotEvaluable)
                continue;
            double low = kNaN, high = kNaN;
            interval(v.id, low, high);
            if (!std::isfinite(low) || !std::isfinite(high))
                continue;
            const bool upper = v.id != QLatin1String("mfdd");
            const bool inside = upper ? high <= v.limit : low >= v.limit;
            const bool outside = upper ? low > v.limit : high < v.limit;
            const bool measuredOk = v.status == CheckStatus::Pass;
            v.status = inside ? CheckStatus::Pass
                : outside     ? CheckStatus::Fail
                : measuredOk  ? CheckStatus::ConditionalPass
                              : CheckStatus::ConditionalFail;
        }
        // Braking: the distance or the MFDD (GB 7258 7.10.2): the better of the two.
        VerdictResult *braking = nullptr, *dist = nullptr, *mfdd = nullptr;
        for (VerdictResult &v : r.verdicts) {
            if (v.id == QLatin1String("braking"))
                braking = &v;
            else if (v.id == QLatin1String("distance"))
                dist = &v;
            else if (v.id == QLatin1String("mfdd"))
                mfdd = &v;
        }
        if (braking && dist && mfdd) {
            auto rank = [](CheckStatus s) {
                switch (s) {
                case CheckStatus::Pass: return 4;
                case CheckStatus::ConditionalPass: return 3;
                case CheckStatus::ConditionalFail: return 2;
                case CheckStatus::Fail: return 1;
                case CheckStatus::NotEvaluable:
                case CheckStatus::Deviation:
                case CheckStatus::NotRecorded: break;
                }
                return 0;
            };
            const CheckStatus best = rank(dist->status) >= rank(mfdd->status) ? dist->status : mfdd->status;
            braking->status = best;
        }
        // The overall verdict: any fail fails; otherwise any conditional statement makes it
        // conditional, never a plain pass.
        if (r.valid && !r.verdicts.empty()) {
            bool anyFail = false, anyCondFail = false, anyCond = false, anyNone = false;
            for (const VerdictResult &v : r.verdicts) {
                if (v.id == QLatin1String("distance") || v.id == QLatin1String("mfdd"))
                    continue;
                anyFail = anyFail || v.status == CheckStatus::Fail;
                anyCondFail = anyCondFail || v.status == CheckStatus::ConditionalFail;
                anyCond = anyCond || v.status == CheckStatus::ConditionalPass;
                anyNone = anyNone || v.status == CheckStatus::NotEvaluable;
            }
            r.overall = anyFail ? CheckStatus::Fail
                : anyCondFail   ? CheckStatus::ConditionalFail
                : anyNone       ? CheckStatus::NotEvaluable
                : anyCond       ? CheckStatus::ConditionalPass
                                : CheckStatus::Pass;
        }
    }
}

} // namespace brakelab::core
