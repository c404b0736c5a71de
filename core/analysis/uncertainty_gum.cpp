// SPDX-License-Identifier: GPL-3.0-or-later
// The law of propagation (JJF 1059.1-2012 / GUM 5.1, 5.2; docs/uncertainty.md U4, U5): the
// receiver noise's covariances of the intermediate quantities from their analytic gradients
// (clause7's `...Gradient` beside each formula) carried back to the recorded samples, the
// systematic inputs' sensitivities by secants, every figure's u, budget and coverage interval,
// and the GUM's probabilities of conformance (U9).
#include "core/analysis/uncertainty_internal.h"

#include "core/analysis/brake_analysis.h"
#include "core/analysis/zero_phase_filter.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace brakelab::core::uncertainty_internal {

namespace {

using namespace clause7;

// ---- U4 The gradients of the quantities in the processed samples --------------------------

/// v_a0: formula (1), or the line through the recorded speeds of the window (P3).
void speedGradient(const Channels &c, const RunFigures &f, double tA0, double lambda,
                   SampleGradient &g)
{
    const std::size_t a = f.window.a;
    if (f.initial.speedFromFit) {
        lineAtWeights(c.t, f.window.w0, a, tA0, 1.0, g.rawV);
    } else {
        g.v[a - 1] += 1.0 - lambda;
        g.v[a] += lambda;
    }
}

/// t_r: the interpolated crossing of the threshold by the filtered deceleration (7.4); with the
/// measured MFDD's threshold also through the MFDD (its gradient `mfdd`).
void coordinationGradient(const Channels &c, const RunFigures &f, const SampleGradient &mfdd,
                          SampleGradient &g)
{
    const std::size_t m = c.size();
    const std::size_t a = f.window.a;
    const CoordinationStep &tr = f.coordination;
    if (!(std::isfinite(tr.timeS) && !tr.atPedal && tr.crossing > std::ptrdiff_t(a) - 1))
        return;
    const std::size_t k = std::size_t(tr.crossing);
    const double d0 = c.decel[k - 1], d1 = c.decel[k], dt = c.t[k] - c.t[k - 1];
    const double dd = d1 - d0;
    const double thr = tr.thresholdMps2;
    const double c0 = dt * (thr - d1) / (dd * dd), c1 = -dt * (thr - d0) / (dd * dd);
    // The deceleration is the central difference of the filtered speed (docs/processing.md).
    auto decelGrad = [&](std::size_t i, double w) {
        const bool hasPrev = i > 0 && c.block[i - 1] == c.block[i];
        const bool hasNext = i + 1 < m && c.block[i + 1] == c.block[i];
        const std::size_t lo = hasPrev ? i - 1 : i, hi = hasNext ? i + 1 : i;
        if (hi == lo)
            return;
        const double span = c.t[hi] - c.t[lo];
        g.fv[hi] -= w / span;
        g.fv[lo] += w / span;
    };
    decelGrad(k - 1, c0);
    decelGrad(k, c1);
    if (tr.reference == CoordinationReference::Measured)
        g.add(mfdd, 0.75 * dt / dd);
}

/// Yaw: formula (9), psi_d minus psi_a0 (R6, P3).
void yawGradient(const Channels &c, const RunFigures &f, double tA0, double lambda, bool iso,
                 SampleGradient &g)
{
    if (!std::isfinite(f.yawDeg))
        return;
    const std::size_t a = f.window.a;
    if (f.heading.a0FromFit) {
        lineAtWeights(c.t, f.window.w0, a, tA0, -1.0, g.rawPsi);
    } else {
        g.psi[a - 1] -= 1.0 - lambda;
        g.psi[a] -= lambda;
    }
    std::vector<double> &stopChannel = iso ? g.psi : g.rawPsi;
    if (f.heading.stopFromMotion) {
        if (f.heading.cogEpoch >= 0)
            stopChannel[std::size_t(f.heading.cogEpoch)] += 1.0;
    } else {
        const std::size_t from = f.heading.stopFrom, to = f.heading.stopTo;
        for (std::size_t k = from; k < to; ++k)
            stopChannel[k] += 1.0 / double(to - from);
    }
}

/// d q / d (processed sample) of every intermediate quantity, over the local indices of a copy.
std::array<SampleGradient, kQ> gradients(const Channels &c, const RunFigures &f, double tA0,
                                         FilterMode mode)
{
    const std::size_t m = c.size();
    std::array<SampleGradient, kQ> g;
    for (SampleGradient &x : g)
        x = SampleGradient(m);
    if (!f.window.inside)
        return g;
    const std::size_t a = f.window.a;
    const double lambda = (tA0 - c.t[a - 1]) / (c.t[a] - c.t[a - 1]);
    const bool iso = mode == FilterMode::Iso15037;
    speedGradient(c, f, tA0, lambda, g[QVa0]);
    if (f.stopped)
        pathLengthGradient(c, a, tA0, f.e0, 1.0, g[QS]); // S: formula (5) to e0
    mfddGradient(c, f.mfdd, a, tA0, g[QMfdd]);
    coordinationGradient(c, f, g[QMfdd], g[QTr]);
    yawGradient(c, f, tA0, lambda, iso, g[QYaw]);
    // X and Lat: signed distances from the baseline (7.7).
    if (f.line.ok && f.stopped) {
        offsetGradient(c, f.line, f.window, {{f.e0, 1.0}}, 1.0, g[QX]);
        if (f.offset.lateralEpoch >= 0)
            offsetGradient(c, f.line, f.window, {{std::size_t(f.offset.lateralEpoch), 1.0}}, 1.0,
                           g[QLat]);
        else
            offsetGradient(c, f.line, f.window, {{a - 1, 1.0 - lambda}, {a, lambda}}, 1.0, g[QLat]);
    }
    // In ISO processing the speed the formulas read is the filtered one.
    if (iso)
        for (SampleGradient &x : g)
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

/// The transpose of the processing's filters on the gradients of every quantity (docs U4), per
/// channel a filter runs over: 0 fv, 1 e, 2 n, 3 u, 4 psi.
struct FilterTranspose {
    std::array<RawGradient, kQ> &rs;
    std::array<std::vector<double>, kQ> &fv;
    double nominalDtS;
    std::vector<double> buf;
    std::vector<std::pair<int, int>> cols;

    std::vector<double> &channel(int ch, int q)
    {
        RawGradient &r = rs[std::size_t(q)];
        switch (ch) {
        case 0: return fv[std::size_t(q)];
        case 1: return r.e;
        case 2: return r.n;
        case 3: return r.u;
        default: return r.psi;
        }
    }

    /// The transpose of filter f over [lo, hi) for every channel and quantity whose gradient is
    /// not zero there, as columns of one pass.
    void apply(const ZeroPhaseFilter &f, std::size_t lo, std::size_t hi,
               std::initializer_list<int> channels)
    {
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
    }

    /// Every filter of the processing, per gap-free block (docs/processing.md): with ISO
    /// processing the horizontal position and the speed from it, the height, the heading per
    /// finite stretch; otherwise the speed's only.
    void applyProcessing(const Channels &c, FilterMode mode)
    {
        const std::size_t m = c.size();
        const ZeroPhaseFilter filter(1.0 / nominalDtS);
        const ZeroPhaseFilter vertical(1.0 / nominalDtS, 1.0);
        const bool iso = mode == FilterMode::Iso15037;
        std::size_t b0 = 0;
        while (b0 < m) {
            std::size_t b1 = b0;
            while (b1 < m && c.block[b1] == c.block[b0])
                ++b1;
            if (iso) {
                // The horizontal position and the speed from it share the filter: one pass.
                apply(filter, b0, b1, {0, 1, 2});
                apply(vertical, b0, b1, {3});
                // The heading is filtered per finite stretch.
                std::size_t i = b0;
                while (i < b1) {
                    while (i < b1 && !std::isfinite(c.rawPsi[i]))
                        ++i;
                    std::size_t j = i;
                    while (j < b1 && std::isfinite(c.rawPsi[j]))
                        ++j;
                    if (j > i)
                        apply(filter, i, j, {4});
                    i = j;
                }
            } else {
                apply(filter, b0, b1, {0});
            }
            b0 = b1;
        }
    }
};

/// The lever arm (6.2.3): the centre's position depends on the heading, so a position's
/// sensitivity is also one to the heading.
void addLeverArm(RawGradient &r, const Channels &c, const TestConditions &cond)
{
    const std::size_t m = c.size();
    const double x = cond.antennaForwardM, y = cond.antennaLeftM;
    for (std::size_t k = 0; k < m; ++k) {
        if (!std::isfinite(c.psi[k]) || (r.e[k] == 0.0 && r.n[k] == 0.0))
            continue;
        const double p = c.psi[k] * kDeg, s = std::sin(p), co = std::cos(p);
        r.psi[k] += (r.e[k] * (-x * co - y * s) + r.n[k] * (x * s - y * co)) * kDeg;
    }
}

std::array<RawGradient, kQ> toRaw(std::array<SampleGradient, kQ> &&gs, const Channels &c,
                                  const TestConditions &cond, double nominalDtS)
{
    const std::size_t m = c.size();
    std::array<RawGradient, kQ> rs;
    for (int q = 0; q < kQ; ++q) {
        SampleGradient &g = gs[std::size_t(q)];
        RawGradient &r = rs[std::size_t(q)];
        r.e = std::move(g.e);
        r.n = std::move(g.n);
        r.u = std::move(g.u);
        r.v = std::move(g.v);
        r.psi = std::move(g.psi);
        if (c.leverArmApplied)
            addLeverArm(r, c, cond);
    }
    std::array<std::vector<double>, kQ> fv;
    for (int q = 0; q < kQ; ++q)
        fv[std::size_t(q)] = std::move(gs[std::size_t(q)].fv);
    FilterTranspose{rs, fv, nominalDtS, {}, {}}.applyProcessing(c, cond.filter);
    // The speed: the filtered one's and the recorded one's (the P3 fit); the heading's recorded.
    for (int q = 0; q < kQ; ++q) {
        RawGradient &r = rs[std::size_t(q)];
        const SampleGradient &g = gs[std::size_t(q)];
        for (std::size_t k = 0; k < m; ++k) {
            r.v[k] += fv[std::size_t(q)][k] + g.rawV[k];
            r.psi[k] += g.rawPsi[k];
        }
    }
    return rs;
}


/// sum_k a[k] b[k] over [lo, hi), in order.
double dotRange(const double *a, const double *b, std::size_t lo, std::size_t hi)
{
    double s = 0.0;
    for (std::size_t k = lo; k < hi; ++k)
        s += a[k] * b[k];
    return s;
}

/// The white noise's and the random walk's Gram matrices of the raw gradients, per channel (e,
/// n, u, v, psi): white[c](i, j) = sum_k g_i[k] g_j[k], and walk[c] (only where `drift[c]`,
/// else zero) the covariances of the linear functionals sum_k a_k W(t_k) of a random walk W
/// with unit variance growth per second. With A_k = sum_(i>=k) a_i, cov(sum a_i W_i,
/// sum b_j W_j) = sum_k A_k B_k (t_k - t_(k-1)) for functionals blind to a constant (their
/// constant part is the systematic offset of the type B input; a functional that is not has
/// its mean over all samples removed): the Gram matrix of w_k = A_k sqrt(t_k - t_(k-1)). A
/// dot product per pair over the overlap of their supports.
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
// ---- U5 Secants of the systematic inputs ---------------------------------------------------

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
std::array<QVector, 3> positionDriftSensitivities(const std::array<SampleGradient, kQ> &g,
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
            const SampleGradient &x = g[std::size_t(q)];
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
} // namespace

// ---- U4 The receiver noise's covariances ----------------------------------------------------

std::array<QVector, 3> addNoiseComponents(const RunContext &r, const NoiseModel &nz,
                                          std::vector<Component> &comps)
{
    // The position drifts' sensitivities (docs U5), from the same gradients.
    const double driftStep = std::max(r.opt.budget.positionMpeM / kSqrt3, 1e-3);
    std::array<SampleGradient, kQ> g = gradients(r.base.ch, r.fb, r.tA0, r.cond.filter);
    const std::array<QVector, 3> driftSens
        = positionDriftSensitivities(g, r.base.ch, r.fb, r.tA0, driftStep);
    const std::array<RawGradient, kQ> raw = toRaw(std::move(g), r.base.ch, r.cond, r.nominalDtS);
    // Per channel (e, n, u, v, psi) the Gram matrices of the raw gradients (white noise) and of
    // their walk vectors (drift), all quantities at once (docs U4).
    const bool drift[5] = {nz.positionDriftM2PerS > 0, nz.positionDriftM2PerS > 0,
                           nz.upDriftM2PerS > 0, false, nz.headingDriftDeg2PerS > 0};
    std::array<QMatrix, 5> white, walk;
    gradientGrams(raw, r.base.ch.t, drift, white, walk);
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
    return driftSens;
}

// ---- U5 The systematic inputs ---------------------------------------------------------------

void addSystematicComponents(const RunContext &r, const std::array<QVector, 3> &driftSens,
                             std::vector<Component> &comps)
{
    // Rectangular over +-a: the sensitivities by secants on the processed copy; the position
    // drifts' from the gradients (positionDriftSensitivities).
    const UncertaintyBudget &bu = r.opt.budget;
    RunCopy work;
    copyFromLog(r.raw, r.c, r.range, work);
    auto secant = [&](const Perturbation &p) {
        return sensitivity(work, r.base, r.fb, r.tA0, p, r.cond);
    };
    auto add = [&](Input in, Perturbation p, double a) {
        if (a <= 0.0)
            return;
        comps.push_back(Component::rectangular(in, secant(p), a));
    };
    // The step is the input's own standard uncertainty (at least a small floor): the epoch
    // selections b, e and e0 are step functions of the inputs, and a secant over +-u gives the
    // change the input causes at its own scale (docs U5).
    // The pedal's delay and the receiver's time error both move t_a0 against the epochs: one
    // sensitivity serves both.
    Perturbation p;
    const double aPedal = 0.5 * (bu.pedalDelayMaxS - bu.pedalDelayMinS);
    const double pedalMean = 0.5 * (bu.pedalDelayMaxS + bu.pedalDelayMinS);
    p.tShiftS = std::max(aPedal / kSqrt3, 1e-4);
    if (aPedal > 0.0 || pedalMean > 0.0 || bu.timeMpeS > 0.0) {
        const QVector sens = secant(p);
        // The switch fires late by the delay: t_a0 of the pedal itself is earlier by the delay's
        // mean, which the figures (t_a0 at the switch signal, clause 7) keep.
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

// ---- U4, U7 Every figure's u, budget and coverage interval ----------------------------------

namespace {

/// One figure of the linear model: u (each input's contribution in the budget, largest first)
/// and the coverage interval about value + the uncorrected mean effects' shift, which it
/// returns. j: the figure's Jacobian row.
double linearFigure(double value, QVector j, const QVector &q,
                    const std::vector<Component> &comps, FigureUncertainty &fu)
{
    for (int i = 0; i < kQ; ++i)
        if (!std::isfinite(q[i]))
            j[i] = 0.0;
    std::array<double, kInputs> var{};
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
    // The coverage interval of the linear model's output: the largest rectangular input kept as
    // it is, the others with the normal part (JJF 1059.1 / GUM G.6.5: a dominant rectangular
    // input makes k smaller than 2). Symmetric about the value.
    const auto dominant = std::max_element(halfWidths.begin(), halfWidths.end());
    const double aDom = dominant == halfWidths.end() ? 0.0 : *dominant;
    const double sigma = std::sqrt(std::max(0.0, total - aDom * aDom / 3.0));
    // An uncorrected mean effect (the pedal delay's) moves the interval off the value; U is then
    // the larger distance from the value to an end.
    const double half = coverageHalfWidth(sigma, aDom, 0.95);
    fu.low = value + shift - half;
    fu.high = value + shift + half;
    fu.U = half + std::abs(shift);
    return shift;
}

} // namespace

LinearFigures linearFigures(const RunContext &r, const std::vector<Component> &comps,
                            RunUncertainty &out)
{
    LinearFigures lin;
    lin.y = finalFigures(r.q, r.fg);
    lin.jac = jacobians(r.q, r.fg);
    for (int fi = 0; fi < kUncertainFigureCount; ++fi) {
        const std::size_t i = std::size_t(fi);
        if (std::isfinite(lin.y[i]))
            lin.shifts[i] = linearFigure(lin.y[i], lin.jac[i], r.q, comps, out.figures[i]);
    }
    return lin;
}

// ---- U2 The coverage of a normal part and a rectangular input -------------------------------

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
// ---- U9 The GUM's probabilities of conformance ----------------------------------------------

namespace {

/// The covariance of the intermediate quantities from every input.
QMatrix totalCovariance(const std::vector<Component> &comps)
{
    QMatrix totalCov = QMatrix::Zero();
    for (const Component &cp : comps)
        totalCov += cp.rect ? QMatrix(cp.sens * cp.sens.transpose() * cp.halfWidth * cp.halfWidth / 3.0)
                            : cp.cov;
    return totalCov;
}

/// The probability that figure fi, normal about its expectation (the value plus the shift), is
/// at most (`upper`) or at least the limit.
double normalProbability(const LinearFigures &lin, const RunUncertainty &out, int fi,
                         double limit, bool upper)
{
    const FigureUncertainty &fu = out.figures[std::size_t(fi)];
    const double v = lin.y[std::size_t(fi)] + lin.shifts[std::size_t(fi)]; // the expectation
    if (!std::isfinite(limit) || !std::isfinite(fu.u) || !std::isfinite(v))
        return kNaN;
    if (fu.u <= 0.0)
        return upper ? double(v <= limit) : double(v >= limit);
    return normalCdf((upper ? limit - v : v - limit) / fu.u);
}

/// The braking verdict (S_norm <= limit or MFDD >= limit, GB 7258 7.10.2) from the joint normal
/// distribution of S_norm and the MFDD.
double brakingProbability(const std::vector<Component> &comps, const LinearFigures &lin,
                          const RunUncertainty &out, const Limits &limits, double pDist,
                          double pMfdd)
{
    if (!(std::isfinite(pDist) && std::isfinite(pMfdd)))
        return kNaN;
    const QMatrix totalCov = totalCovariance(comps);
    const std::array<double, kUncertainFigureCount> &y = lin.y, &shifts = lin.shifts;
    const QVector &js = lin.jac[4], &jm = lin.jac[2];
    const double us = out.figures[4].u, um = out.figures[2].u;
    const double rho = us > 0 && um > 0 ? double(js.transpose() * totalCov * jm) / (us * um) : 0.0;
    const double za = (limits.distance - y[4] - shifts[4]) / std::max(us, 1e-300);
    const double zb = (y[2] + shifts[2] - limits.mfdd) / std::max(um, 1e-300);
    return std::clamp(pDist + pMfdd - bivariateNormalCdf(za, zb, -rho), 0.0, 1.0);
}

} // namespace

void gumConformance(const RunContext &r, const std::vector<Component> &comps,
                    const LinearFigures &lin, const Limits &limits, RunUncertainty &out)
{
    // The verdict probabilities of the linear figures from the normal distribution, the braking
    // one (distance or MFDD) from their joint normal distribution.
    const double pDist = normalProbability(lin, out, 4, limits.distance, true);
    const double pMfdd = normalProbability(lin, out, 2, limits.mfdd, false);
    const double pBrake = brakingProbability(comps, lin, out, limits, pDist, pMfdd);
    double pLane = normalProbability(lin, out, 8, 0.0, true);
    // The last stage where it is not linear (docs U8); elsewhere the linear result stands.
    if (lastStageNonLinear(r, comps))
        evaluateLastStage(r, comps, lin.y, out, pLane);
    out.conformance = {{QStringLiteral("braking"), pBrake},
                       {QStringLiteral("distance"), pDist},
                       {QStringLiteral("mfdd"), pMfdd},
                       {QStringLiteral("lane"), pLane},
                       {QStringLiteral("coordination_time"),
                        normalProbability(lin, out, 3, limits.tr, true)}};
}

} // namespace brakelab::core::uncertainty_internal
