// SPDX-License-Identifier: GPL-3.0-or-later
// GB/T 44415-2024 clause 7, step by step. Every formula cites its clause; the readings of
// ambiguous clauses are written down in docs/clause7-readings.md.
#include "core/analysis/brake_analysis.h"
#include "core/analysis/clause7.h"
#include "core/analysis/clause7_formulas.h"

#include "core/analysis/zero_phase_filter.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace brakelab::core::clause7 {

namespace {

/// Interpolated value of channel y at time tq between samples i-1 and i (formulas (1)-(4)).
double at(std::span<const double> y, std::span<const double> t, std::size_t i, double tq)
{
    return interpolateAt(t[i - 1], t[i], y[i - 1], y[i], tq);
}

double dist3(const Channels &c, std::size_t i, std::size_t j)
{
    const double de = c.e[i] - c.e[j], dn = c.n[i] - c.n[j], du = c.u[i] - c.u[j];
    return std::sqrt(de * de + dn * dn + du * du);
}

/// The interpolation weight of t_a0 between epochs a-1 and a (formulas (1)-(4)).
double pedalWeight(const Channels &c, std::size_t a, double tA0)
{
    return (tA0 - c.t[a - 1]) / (c.t[a] - c.t[a - 1]);
}

} // namespace

void SampleGradient::add(const SampleGradient &o, double w)
{
    for (auto [a, b] : {std::pair{&e, &o.e}, {&n, &o.n}, {&u, &o.u}, {&v, &o.v}, {&fv, &o.fv},
                        {&psi, &o.psi}, {&rawV, &o.rawV}, {&rawPsi, &o.rawPsi}})
        for (std::size_t k = 0; k < a->size(); ++k)
            (*a)[k] += w * (*b)[k];
}

double wrap360(double deg)
{
    double w = std::fmod(deg, 360.0);
    if (w < 0)
        w += 360.0;
    return w;
}

double lineAt(std::span<const double> t, std::span<const double> y, std::size_t from,
              std::size_t to, double tq)
{
    // Least squares through (t, y), in two passes about the means (well conditioned for GPS
    // times of 1e9 s and windows of 1.5 s): y(tq) = mean(y) + slope (tq - mean(t)).
    const double n = double(to - from);
    double tm = 0.0, ym = 0.0;
    for (std::size_t i = from; i < to; ++i) {
        tm += t[i] - tq;
        ym += y[i];
    }
    tm /= n;
    ym /= n;
    double sxy = 0.0, sxx = 0.0;
    for (std::size_t i = from; i < to; ++i) {
        const double dt = (t[i] - tq) - tm;
        sxy += dt * (y[i] - ym);
        sxx += dt * dt;
    }
    return sxx > 0.0 ? ym - (sxy / sxx) * tm : ym;
}

void lineAtWeights(std::span<const double> t, std::size_t from, std::size_t to, double tq,
                   double scale, std::vector<double> &g)
{
    // The same line: y(tq) = sum_k (1/n + (t_k - mean t)(tq - mean t) / sxx) y_k.
    const double n = double(to - from);
    double tm = 0.0;
    for (std::size_t k = from; k < to; ++k)
        tm += t[k];
    tm /= n;
    double sxx = 0.0;
    for (std::size_t k = from; k < to; ++k)
        sxx += (t[k] - tm) * (t[k] - tm);
    for (std::size_t k = from; k < to; ++k)
        g[k] += scale * (1.0 / n + (t[k] - tm) * (tq - tm) / sxx);
}

PedalWindow locatePedal(const Channels &c, RunSpan span, double tA0)
{
    PedalWindow w;
    const std::size_t start = span.start, n = span.end;
    // Epoch a (7.1): the first epoch with t >= t_a0; a-1 must exist and be gap-free to a (R1).
    w.a = std::size_t(std::lower_bound(c.t.begin() + std::ptrdiff_t(start),
                                       c.t.begin() + std::ptrdiff_t(n), tA0)
                      - c.t.begin());
    const std::size_t a = w.a;
    w.inside = a < n && a > start && c.block[a - 1] == c.block[a];
    if (!w.inside) {
        w.why = a >= n ? Note{NoteCode::PedalAfterLastEpoch, {tA0, c.t[n - 1]}}
            : a <= start ? Note{NoteCode::PedalBeforeFirstEpoch, {tA0, c.t[start]}}
                         : Note{NoteCode::PedalInGap, {tA0, kNaN}};
        return w;
    }
    // The steady window before the pedal, [t_a0 - 1.5 s, t_a0) (6.3.4), with 1 us of slack for
    // times that are sums of binary fractions.
    std::size_t w0 = a;
    while (w0 > start && c.t[w0 - 1] >= tA0 - kPrePedalWindowS - kTimeSlackS
           && c.block[w0 - 1] == c.block[a])
        --w0;
    w.w0 = w0;
    w.count = a - w0;
    std::size_t recorded = a - 1;
    while (recorded > start && c.block[recorded - 1] == c.block[a])
        --recorded;
    w.recorded = recorded;
    w.coveredS = tA0 - c.t[recorded];
    return w;
}

InitialState initialState(const Channels &c, const PedalWindow &w, double tA0, FilterMode mode)
{
    InitialState s;
    const std::size_t a = w.a;
    // Formula (1): v_a0; formulas (2)-(4): the pedal position. With ISO processing the speed at
    // t_a0 is the steady-state initial condition of ISO 15037-2 6.2: the least-squares line
    // through the recorded speeds of the steady window, at t_a0 (docs/processing.md P3).
    s.vA0Mps = at(c.v, c.t, a, tA0);
    if (mode == FilterMode::Iso15037 && w.count >= kMinFitEpochs) {
        s.vA0Mps = lineAt(c.t, c.rawV, w.w0, a, tA0);
        s.speedFromFit = true;
    }
    s.eastM = at(c.e, c.t, a, tA0);
    s.northM = at(c.n, c.t, a, tA0);
    s.upM = at(c.u, c.t, a, tA0);
    return s;
}

std::size_t findStop(const Channels &c, std::size_t a, std::size_t end)
{
    std::size_t e0 = a;
    while (e0 < end && c.v[e0] >= kStopSpeedMps)
        ++e0;
    return e0;
}

void pathLength(const Channels &c, std::size_t a, std::size_t last, const InitialState &s,
                PathLength &out)
{
    out.a = a;
    out.cum.assign(last + 1 - a + 1, 0.0);
    out.cum[0] = -std::hypot(c.e[a - 1] - s.eastM, c.n[a - 1] - s.northM);
    out.cum[1] = std::hypot(c.e[a] - s.eastM, c.n[a] - s.northM);
    out.gap = false;
    for (std::size_t k = a + 1; k <= last; ++k) {
        out.cum[k - a + 1] = out.cum[k - a] + dist3(c, k, k - 1);
        out.gap = out.gap || c.block[k] != c.block[k - 1];
    }
}

void pathLengthGradient(const Channels &c, std::size_t a, double tA0, std::size_t to,
                        double weight, SampleGradient &g)
{
    const double w = weight;
    const double lambda = pedalWeight(c, a, tA0);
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
    // The 3-D segments a+1 .. to.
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

MfddStep mfdd(const Channels &c, std::size_t a, std::size_t last, const PathLength &path,
              double vA0Mps)
{
    MfddStep m;
    auto lastBefore = [&](double threshold) -> std::ptrdiff_t {
        for (std::size_t k = a; k <= last; ++k)
            if (c.v[k] < threshold)
                return std::ptrdiff_t(k) - 1;
        return -1;
    };
    const std::ptrdiff_t b = lastBefore(0.8 * vA0Mps);
    const std::ptrdiff_t e = lastBefore(0.1 * vA0Mps);
    if (b >= std::ptrdiff_t(a) - 1 && e > b) {
        m.b = b;
        m.e = e;
        m.vBMps = c.v[std::size_t(b)];
        m.vEMps = c.v[std::size_t(e)];
        m.sBM = path.to(std::size_t(b));
        m.sEM = path.to(std::size_t(e));
        m.mfddMps2 = mfddWithPartials(m.vBMps, m.vEMps, m.sBM, m.sEM); // formula (6)
    }
    return m;
}

void mfddGradient(const Channels &c, const MfddStep &m, std::size_t a, double tA0,
                  SampleGradient &g)
{
    if (m.b < 0 || !std::isfinite(m.mfddMps2))
        return;
    // Formula (6) through v_b, v_e and through S_b, S_e (formula (5) to b and e).
    MfddPartials d;
    mfddWithPartials(m.vBMps, m.vEMps, m.sBM, m.sEM, &d);
    g.v[std::size_t(m.b)] += d.vB;
    g.v[std::size_t(m.e)] += d.vE;
    pathLengthGradient(c, a, tA0, std::size_t(m.e), d.sE, g);
    pathLengthGradient(c, a, tA0, std::size_t(m.b), d.sB, g);
}

CoordinationStep coordinationTime(const Channels &c, std::size_t a, std::size_t last, double tA0,
                                  double prescribed, double measuredMfdd)
{
    CoordinationStep s;
    auto crossing = [&](double threshold, std::ptrdiff_t &where, bool &atPedal) -> double {
        for (std::size_t k = a; k <= last; ++k) {
            if (c.block[k] != c.block[a])
                break;
            if (std::isfinite(c.decel[k]) && c.decel[k] >= threshold) {
                where = std::ptrdiff_t(k);
                if (k == a && c.decel[a - 1] >= threshold) {
                    atPedal = true;
                    return tA0; // already decelerating that hard at the pedal
                }
                const double d0 = c.decel[k - 1], d1 = c.decel[k];
                const double tc = c.t[k - 1] + (threshold - d0) / (d1 - d0) * (c.t[k] - c.t[k - 1]);
                atPedal = tc <= tA0;
                return std::max(tc, tA0);
            }
        }
        return kNaN;
    };
    if (std::isfinite(prescribed)) {
        std::ptrdiff_t where = -1;
        bool atPedal = false;
        const double tc = crossing(0.75 * prescribed, where, atPedal);
        if (std::isfinite(tc)) {
            s.timeS = tc - tA0;
            s.thresholdMps2 = 0.75 * prescribed;
            s.reference = CoordinationReference::Prescribed;
            s.crossing = where;
            s.atPedal = atPedal;
            return s;
        }
        s.prescribedNotReached = true;
    }
    if (std::isfinite(measuredMfdd)) {
        std::ptrdiff_t where = -1;
        bool atPedal = false;
        const double tc = crossing(0.75 * measuredMfdd, where, atPedal);
        if (std::isfinite(tc)) {
            s.timeS = tc - tA0;
            s.thresholdMps2 = 0.75 * measuredMfdd;
            s.reference = CoordinationReference::Measured;
            s.crossing = where;
            s.atPedal = atPedal;
        }
    }
    return s;
}

HeadingStep headings(const Channels &c, const PedalWindow &w, std::size_t e0, bool stopped,
                     std::size_t end, double tA0, FilterMode mode)
{
    HeadingStep h;
    const std::size_t a = w.a;
    const bool iso = mode == FilterMode::Iso15037;
    h.source = c.psiSource[a];
    const bool cog = h.source == HeadingSource::CourseOverGround;
    if (std::isfinite(c.psi[a - 1]) && std::isfinite(c.psi[a]))
        h.a0Deg = wrap360(at(c.psi, c.t, a, tA0));
    if (iso && w.count >= kMinFitEpochs && !cog
        && std::all_of(c.rawPsi.begin() + std::ptrdiff_t(w.w0),
                       c.rawPsi.begin() + std::ptrdiff_t(a),
                       [](double x) { return std::isfinite(x); })) {
        h.a0Deg = wrap360(lineAt(c.t, c.rawPsi, w.w0, a, tA0)); // P3
        h.a0FromFit = true;
    }
    if (!stopped)
        return h;
    const std::span<const double> psi = iso ? c.psi : c.rawPsi;
    if (!cog && std::isfinite(psi[e0])) {
        if (iso) {
            // The heading "when the vehicle has completely stopped" is constant while it stands:
            // its mean over the standstill (up to 1 s) (R6).
            double sum = 0;
            std::size_t k = e0;
            for (; k < end && c.t[k] - c.t[e0] <= kStandstillAverageS && c.v[k] < kStopSpeedMps
                 && c.block[k] == c.block[e0] && std::isfinite(psi[k]);
                 ++k)
                sum += psi[k];
            h.stopFrom = e0;
            h.stopTo = k;
            h.stopDeg = wrap360(sum / double(k - e0));
        } else {
            h.stopFrom = e0;
            h.stopTo = e0 + 1;
            h.stopDeg = wrap360(psi[e0]);
        }
    } else {
        // Course over ground is undefined at standstill: take the last epoch still moving faster
        // than 5 km/h (the caller notes it).
        h.stopFromMotion = true;
        for (std::size_t k = e0; k > a; --k) {
            if (c.v[k] >= kCogMinSpeedMps && std::isfinite(psi[k])) {
                h.stopDeg = wrap360(psi[k]);
                h.cogEpoch = std::ptrdiff_t(k);
                break;
            }
        }
    }
    return h;
}

Baseline baseline(const Channels &c, const PedalWindow &w)
{
    Baseline line;
    if (w.count < 2)
        return line;
    // 7.7.1: total least squares line through the horizontal positions of the 1.5 s before t_a0
    // (R7), oriented in the direction of travel.
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (std::size_t k = w.w0; k < w.a; ++k)
        mean += Eigen::Vector2d(c.e[k], c.n[k]);
    mean /= double(w.count);
    Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
    for (std::size_t k = w.w0; k < w.a; ++k) {
        const Eigen::Vector2d d = Eigen::Vector2d(c.e[k], c.n[k]) - mean;
        cov += d * d.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
    Eigen::Vector2d dir = eig.eigenvectors().col(1); // largest eigenvalue
    const Eigen::Vector2d travel(c.e[w.a - 1] - c.e[w.w0], c.n[w.a - 1] - c.n[w.w0]);
    if (dir.dot(travel) < 0)
        dir = -dir;
    line.ok = true;
    line.eastM = mean.x();
    line.northM = mean.y();
    line.dirEast = dir.x();
    line.dirNorth = dir.y();
    return line;
}

OffsetStep offsets(const Channels &c, const Baseline &line, std::size_t a, std::size_t e0,
                   const InitialState &s)
{
    OffsetStep o;
    o.signedM = line.offset(c.e[e0], c.n[e0]);
    o.stopOffsetM = std::abs(o.signedM);
    double dev = std::abs(line.offset(s.eastM, s.northM));
    for (std::size_t k = a; k <= e0; ++k) {
        const double x = std::abs(line.offset(c.e[k], c.n[k]));
        if (x > dev) {
            dev = x;
            o.lateralEpoch = std::ptrdiff_t(k);
        }
    }
    o.lateralDeviationM = dev;
    return o;
}

void offsetGradient(const Channels &c, const Baseline &line, const PedalWindow &win,
                    const std::vector<std::pair<std::size_t, double>> &point, double weight,
                    SampleGradient &g)
{
    const double w = weight;
    const double pe = -line.dirNorth, pn = line.dirEast; // dir-perp: + left of travel
    double px = 0.0, py = 0.0;
    for (auto [k, wk] : point) {
        g.e[k] += w * wk * pe;
        g.n[k] += w * wk * pn;
        px += wk * c.e[k];
        py += wk * c.n[k];
    }
    const std::size_t w0 = win.w0, a = win.a;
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

SlopeStep roadSlope(const Channels &c, RunSpan span, std::size_t a, std::size_t last)
{
    SlopeStep out;
    // The track of the run: the approach back from the pedal (while moving, in the pedal's
    // gap-free block, at most kSlopeApproachM of path) and the braking to `last` (docs R10).
    std::size_t from = a;
    double back = 0.0;
    while (from > span.start && c.block[from - 1] == c.block[a] && c.v[from - 1] >= kStopSpeedMps) {
        const double step = std::hypot(c.e[from] - c.e[from - 1], c.n[from] - c.n[from - 1]);
        if (back + step > kSlopeApproachM)
            break;
        back += step;
        --from;
    }
    std::size_t to = last;
    while (to > a && c.block[to] != c.block[a])
        --to;
    const std::size_t count = to + 1 - from;
    if (count < 3)
        return out;
    // Horizontal path length h and height z along the track; least-squares grade dz/dh per
    // window of 50 m from prefix sums (shifted to the track start for conditioning).
    std::vector<double> h(count), z(count);
    h[0] = 0.0;
    for (std::size_t k = 1; k < count; ++k)
        h[k] = h[k - 1]
            + std::hypot(c.e[from + k] - c.e[from + k - 1], c.n[from + k] - c.n[from + k - 1]);
    for (std::size_t k = 0; k < count; ++k)
        z[k] = c.u[from + k] - c.u[from];
    std::vector<double> sx(count + 1, 0.0), sy(count + 1, 0.0), sxx(count + 1, 0.0),
        sxy(count + 1, 0.0);
    for (std::size_t k = 0; k < count; ++k) {
        sx[k + 1] = sx[k] + h[k];
        sy[k + 1] = sy[k] + z[k];
        sxx[k + 1] = sxx[k] + h[k] * h[k];
        sxy[k + 1] = sxy[k] + h[k] * z[k];
    }
    auto grade = [&](std::size_t i, std::size_t j) { // points [i, j]
        const double m = double(j + 1 - i);
        const double x = sx[j + 1] - sx[i], y = sy[j + 1] - sy[i];
        const double xx = sxx[j + 1] - sxx[i], xy = sxy[j + 1] - sxy[i];
        const double den = m * xx - x * x;
        return den > 0 ? (m * xy - x * y) / den : kNaN;
    };
    out.from = from;
    out.to = to;
    out.trackM = h[count - 1];
    if (out.trackM < 1.0)
        return out; // nothing to judge: the vehicle hardly moved
    if (out.trackM <= kSlopeWindowM) {
        out.signedGrade = grade(0, count - 1);
        out.steepest = std::abs(out.signedGrade);
        return out;
    }
    std::size_t j = 0;
    for (std::size_t i = 0; i < count && h[count - 1] - h[i] >= kSlopeWindowM; ++i) {
        while (h[j] - h[i] < kSlopeWindowM)
            ++j;
        const double g = grade(i, j);
        if (std::isfinite(g) && !(std::abs(g) <= out.steepest)) {
            out.steepest = std::abs(g);
            out.signedGrade = g;
        }
    }
    return out;
}

double yawRateStdDev(const Channels &c, const PedalWindow &w, std::size_t end, double nominalDtS)
{
    if (w.count < 3)
        return kNaN;
    // The recorded heading from up to 1 s before the window to 0.5 s after the pedal, so that the
    // filter's ends (where odd reflection pins the output to the last noisy sample) lie outside
    // the window; the 2 Hz low-pass lets the braking's first 0.5 s leak into the window's end by
    // a negligible amount (docs R11). It must be complete.
    std::size_t from = w.w0;
    while (from > w.recorded && c.t[w.w0] - c.t[from - 1] <= 1.0
           && std::isfinite(c.rawPsi[from - 1]))
        --from;
    std::size_t to = w.a;
    while (to < end && c.block[to] == c.block[w.a] && c.t[to] - c.t[w.a] <= 0.5
           && std::isfinite(c.rawPsi[to]))
        ++to;
    std::vector<double> psi(c.rawPsi.begin() + std::ptrdiff_t(from),
                            c.rawPsi.begin() + std::ptrdiff_t(to));
    if (!std::all_of(psi.begin(), psi.end(), [](double x) { return std::isfinite(x); }))
        return kNaN;
    const ZeroPhaseFilter lowPass(1.0 / nominalDtS, 2.0);
    lowPass.apply(psi);
    std::vector<double> rate;
    rate.reserve(w.count);
    for (std::size_t k = w.w0; k < w.a; ++k) {
        const std::size_t i = k - from;
        const std::size_t lo = i > 0 ? i - 1 : i, hi = i + 1 < psi.size() ? i + 1 : i;
        rate.push_back((psi[hi] - psi[lo]) / (c.t[from + hi] - c.t[from + lo]));
    }
    const double mean = std::accumulate(rate.begin(), rate.end(), 0.0) / double(rate.size());
    double ss = 0.0;
    for (double r : rate)
        ss += (r - mean) * (r - mean);
    return std::sqrt(ss / double(rate.size() - 1));
}

std::pair<double, double> halfWindowSpeeds(const Channels &c, const PedalWindow &w, double tA0)
{
    // t1 = t_a0 - 1.5 s, t_ss = t_a0 - 0.75 s, t2 = t_a0 (docs R11).
    const double tss = tA0 - 0.5 * kPrePedalWindowS;
    double s1 = 0, s2 = 0;
    int n1 = 0, n2 = 0;
    for (std::size_t k = w.w0; k < w.a; ++k) {
        if (c.t[k] < tss) {
            s1 += c.v[k];
            ++n1;
        } else {
            s2 += c.v[k];
            ++n2;
        }
    }
    return {n1 ? s1 / n1 : kNaN, n2 ? s2 / n2 : kNaN};
}

bool nominalSpeedOutOfRange(double vA0Mps, double nominalSpeedMps)
{
    return std::isfinite(vA0Mps) && std::isfinite(nominalSpeedMps) && nominalSpeedMps > 0
        && std::abs(vA0Mps - nominalSpeedMps) > kNominalSpeedTolerance * nominalSpeedMps;
}

RunFigures evaluateFigures(const Channels &c, RunSpan span, double tA0, const TestConditions &cond)
{
    RunFigures f;
    f.window = locatePedal(c, span, tA0);
    if (!f.window.inside)
        return f;
    const std::size_t a = f.window.a, n = span.end;
    f.initial = initialState(c, f.window, tA0, cond.filter);
    f.e0 = findStop(c, a, n);
    f.stopped = f.e0 < n;
    f.pathEnd = f.stopped ? f.e0 : n - 1;
    pathLength(c, a, f.pathEnd, f.initial, f.path);
    if (f.stopped)
        f.brakingDistanceM = f.path.to(f.e0); // formula (5)
    f.mfdd = mfdd(c, a, f.pathEnd, f.path, f.initial.vA0Mps);
    f.prescribedMfddMps2 = std::isfinite(cond.mfddSpecMps2)
        ? cond.mfddSpecMps2
        : (cond.preset ? cond.preset->minMfddMps2 : kNaN);
    f.coordination = coordinationTime(c, a, f.pathEnd, tA0, f.prescribedMfddMps2, f.mfdd.mfddMps2);
    // S_norm (7.5, formulas 7 and 8) at the nominal speed.
    f.nominalSpeedMps = std::isfinite(cond.nominalSpeedMps)
        ? cond.nominalSpeedMps
        : (cond.preset ? cond.preset->initialSpeedMps : kNaN);
    // Formula (8) corrects the driver's miss of v'_0, not a run braked at another speed: beyond
    // the tolerance there is no S_norm (docs/clause7-readings.md R14).
    f.nominalSpeedOutOfRange = nominalSpeedOutOfRange(f.initial.vA0Mps, f.nominalSpeedMps);
    if (!f.nominalSpeedOutOfRange) {
        f.distanceCorrectionM = distanceCorrection(f.coordination.timeS, f.nominalSpeedMps,
                                                   f.initial.vA0Mps, f.mfdd.mfddMps2);
        f.correctedDistanceM = f.brakingDistanceM + f.distanceCorrectionM;
    }
    if (!std::isfinite(f.correctedDistanceM))
        f.distanceCorrectionM = kNaN;
    // 7.6, formula (9).
    f.heading = headings(c, f.window, f.e0, f.stopped, n, tA0, cond.filter);
    f.yawDeg = yawFormula(f.heading.a0Deg, f.heading.stopDeg);
    // 7.7.
    f.line = baseline(c, f.window);
    if (f.line.ok && f.stopped)
        f.offset = offsets(c, f.line, a, f.e0, f.initial);
    f.laneWidthM = std::isfinite(cond.laneWidthM)
        ? cond.laneWidthM
        : (cond.preset ? cond.preset->laneWidthM : kNaN);
    f.vehicleLengthM = cond.vehicleLengthM;
    f.vehicleWidthM = cond.vehicleWidthM;
    f.laneDepartureM = laneDepartureFormula(f.offset.stopOffsetM, f.yawDeg, f.vehicleWidthM,
                                            f.vehicleLengthM, f.laneWidthM);
    return f;
}

} // namespace brakelab::core::clause7
