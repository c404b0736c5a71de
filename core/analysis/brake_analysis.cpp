// SPDX-License-Identifier: GPL-3.0-or-later
// GB/T 44415-2024 clause 7 evaluation of braking runs. Every formula cites its clause; the
// readings of ambiguous clauses are written down in docs/clause7-readings.md.
#include "core/analysis/brake_analysis.h"

#include "core/analysis/zero_phase_filter.h"
#include "core/memory_advice.h"
#include "core/parallel.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <span>

namespace brakelab::core {

namespace {

constexpr double kKmh = 1.0 / 3.6;           // 1 km/h in m/s
constexpr double kStopSpeedMps = 0.5 * kKmh; // 7.2.2: e0 = first epoch below 0.5 km/h
constexpr double kPrePedalWindowS = 1.5;     // 6.3.4: >= 1.5 s straight and steady before t_a0
constexpr double kMaxLongAccelMps2 = 0.3;    // 6.3.2
constexpr double kMaxYawRateDegS = 0.5;      // 6.3.2
constexpr double kMinRateHz = 20.0;          // 5.4.1.3
constexpr double kRateTolerance = 0.995;     // receiver clock jitter allowance on 20 Hz
constexpr double kSpeedSteadiness = 0.03;    // ISO 15037-2 6.2.2: +-3 %
constexpr double kGapFactor = 1.5;           // an interval > 1.5 nominal periods is a gap
constexpr double kStandstillAverageS = 1.0;  // heading at standstill averaged over up to 1 s
constexpr double kCogMinSpeedMps = 5.0 * kKmh; // course over ground trusted above 5 km/h
constexpr double kSeriesMarginS = 1.0;       // plot context after the stop
constexpr double kTimeSlackS = 1e-6;         // rounding slack on time comparisons
constexpr double kVerticalCutoffHz = 1.0;    // docs/processing.md P2
constexpr std::size_t kMinFitEpochs = 8;     // a steady-window fit needs at least this many

double wrap360(double deg)
{
    double w = std::fmod(deg, 360.0);
    if (w < 0)
        w += 360.0;
    return w;
}

double median(std::vector<double> v)
{
    if (v.empty())
        return kNaN;
    const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
    std::nth_element(v.begin(), mid, v.end());
    return *mid;
}

/// Least-squares slope of y over x (mean rate of change); NaN for fewer than 2 points.
double lsSlope(const double *x, const double *y, std::size_t n)
{
    if (n < 2)
        return kNaN;
    double mx = 0, my = 0;
    for (std::size_t i = 0; i < n; ++i) {
        mx += x[i];
        my += y[i];
    }
    mx /= double(n);
    my /= double(n);
    double sxy = 0, sxx = 0;
    for (std::size_t i = 0; i < n; ++i) {
        sxy += (x[i] - mx) * (y[i] - my);
        sxx += (x[i] - mx) * (x[i] - mx);
    }
    return sxx > 0 ? sxy / sxx : kNaN;
}

/// Least-squares polynomial of the given degree through (t, y)[from, to), evaluated at tq. Time is
/// centred on tq for conditioning.
double polyFitAt(std::span<const double> t, std::span<const double> y, std::size_t from,
                 std::size_t to, int degree, double tq)
{
    const Eigen::Index n = Eigen::Index(to - from);
    Eigen::MatrixXd A(n, degree + 1);
    Eigen::VectorXd b(n);
    for (Eigen::Index i = 0; i < n; ++i) {
        const double dt = t[from + std::size_t(i)] - tq;
        double p = 1.0;
        for (int k = 0; k <= degree; ++k, p *= dt)
            A(i, k) = p;
        b(i) = y[from + std::size_t(i)];
    }
    return A.colPivHouseholderQr().solve(b)(0);
}

/// Evaluation channels of the whole log, one entry per usable epoch. The double channels share
/// one allocation: a run is analysed again on every form edit, and a single large block keeps
/// the allocator from returning and refaulting the memory each time (tests/bench).
struct Channels {
    using Channel = std::span<double>;
    std::vector<double> storage;
    std::vector<int> epoch;        // index into RecordedRun::epochs
    Channel t, e, n, u, v, psi;    // processed; psi unwrapped, NaN where unknown
    Channel rawE, rawN, rawU, rawV, rawPsi;
    Channel fv;                    // filtered speed, in both modes: t_r needs it (7.4)
    Channel decel;                 // -dv/dt of the filtered speed
    std::vector<int> block;        // gap-free block number
    std::vector<HeadingSource> psiSource;

    void allocate(std::size_t count)
    {
        Channel *all[] = {&t, &e, &n, &u, &v, &psi, &rawE, &rawN, &rawU, &rawV, &rawPsi, &fv, &decel};
        // One block for all channels, on huge pages where offered: a one-hour log's 40 MB of
        // channels would otherwise cost some 10 000 page faults (core/memory_advice.h).
        storage.reserve(count * std::size(all));
        adviseHugePages(storage.data(), storage.capacity() * sizeof(double));
        storage.assign(count * std::size(all), kNaN);
        for (std::size_t k = 0; k < std::size(all); ++k)
            *all[k] = Channel(storage.data() + k * count, count);
    }
};

/// Unwraps a heading sequence (degrees) so that steps stay within +-180; NaN entries restart.
void unwrapInPlace(std::span<double> psi, std::size_t from, std::size_t to)
{
    double prev = kNaN;
    double offset = 0;
    for (std::size_t i = from; i < to; ++i) {
        if (!std::isfinite(psi[i])) {
            prev = kNaN;
            continue;
        }
        double raw = psi[i] + offset;
        if (std::isfinite(prev)) {
            while (raw - prev > 180.0) {
                raw -= 360.0;
                offset -= 360.0;
            }
            while (raw - prev < -180.0) {
                raw += 360.0;
                offset += 360.0;
            }
        }
        psi[i] = raw;
        prev = raw;
    }
}

/// Applies the filter to each finite stretch of x[from, to).
void filterStretches(const ZeroPhaseFilter &f, std::span<double> x, std::size_t from,
                     std::size_t to)
{
    std::size_t i = from;
    while (i < to) {
        while (i < to && !std::isfinite(x[i]))
            ++i;
        std::size_t j = i;
        while (j < to && std::isfinite(x[j]))
            ++j;
        if (j > i)
            f.apply(std::span<double>(x.data() + i, j - i));
        i = j;
    }
}

Channels buildChannels(const RecordedRun &log, FilterMode mode, double nominalDt,
                       std::vector<Warning> &warnings)
{
    Channels c;
    const std::size_t total = log.epochs.size();
    c.epoch.reserve(total);
    c.psiSource.reserve(total);
    double lastTime = -std::numeric_limits<double>::infinity();
    qint64 skipped = 0;
    qint64 firstSkippedLine = -1;
    for (std::size_t i = 0; i < total; ++i) {
        const GnssEpoch &ep = log.epochs[i];
        if (!std::isfinite(ep.timeS) || !ep.hasPosition() || !std::isfinite(ep.speedMps)) {
            if (skipped++ == 0)
                firstSkippedLine = ep.sourceLine;
            continue;
        }
        if (ep.timeS <= lastTime) {
            if (skipped++ == 0)
                firstSkippedLine = ep.sourceLine;
            continue; // duplicate or backwards time: readers report these; never use dt <= 0
        }
        c.epoch.push_back(int(i));
        c.psiSource.push_back(ep.headingSource);
        lastTime = ep.timeS;
    }
    c.allocate(c.epoch.size());
    for (std::size_t k = 0; k < c.epoch.size(); ++k) {
        const GnssEpoch &ep = log.epochs[std::size_t(c.epoch[k])];
        c.t[k] = ep.timeS;
        c.rawE[k] = ep.eastM;
        c.rawN[k] = ep.northM;
        c.rawU[k] = ep.upM;
        c.rawV[k] = ep.speedMps;
        c.rawPsi[k] = ep.headingDeg;
    }
    if (skipped > 0)
        warnings.push_back({firstSkippedLine, -1,
                            QStringLiteral("%1 epochs without time, position or speed, or out of "
                                           "time order, were not evaluated")
                                .arg(skipped)});
    const std::size_t n = c.t.size();
    c.block.assign(n, 0);
    for (std::size_t i = 1; i < n; ++i)
        c.block[i] = c.block[i - 1] + ((c.t[i] - c.t[i - 1]) > kGapFactor * nominalDt ? 1 : 0);

    std::copy(c.rawE.begin(), c.rawE.end(), c.e.begin());
    std::copy(c.rawN.begin(), c.rawN.end(), c.n.begin());
    std::copy(c.rawU.begin(), c.rawU.end(), c.u.begin());
    std::copy(c.rawV.begin(), c.rawV.end(), c.v.begin());
    std::copy(c.rawPsi.begin(), c.rawPsi.end(), c.psi.begin());
    std::copy(c.rawV.begin(), c.rawV.end(), c.fv.begin());
    std::span<double> fv = c.fv;
    const ZeroPhaseFilter filter(1.0 / nominalDt);
    // The vertical channel gets a 1 Hz zero-phase low-pass instead (docs/processing.md P2).
    const ZeroPhaseFilter verticalFilter(1.0 / nominalDt, kVerticalCutoffHz);
    std::size_t b0 = 0;
    while (b0 < n) {
        std::size_t b1 = b0;
        while (b1 < n && c.block[b1] == c.block[b0])
            ++b1;
        unwrapInPlace(c.psi, b0, b1);
        unwrapInPlace(c.rawPsi, b0, b1);
        // The channels are independent: a long block (a one-hour log) filters them on all cores.
        const std::size_t channels = mode == FilterMode::Iso15037 ? 5 : 1;
        auto filterChannel = [&](std::size_t k) {
            const auto block = [&](std::span<double> x) { return x.subspan(b0, b1 - b0); };
            switch (k) {
            case 0: filter.apply(block(fv)); break;
            // ISO 15037-2 4.3.5: the evaluation channels pass the zero-phase filter.
            case 1: filter.apply(block(c.e)); break;
            case 2: filter.apply(block(c.n)); break;
            case 3: verticalFilter.apply(block(c.u)); break;
            case 4: filterStretches(filter, c.psi, b0, b1); break;
            }
        };
        parallelRanges(channels, b1 - b0 > 100'000 ? 1 : channels, [&](std::size_t from, std::size_t to) {
            for (std::size_t k = from; k < to; ++k)
                filterChannel(k);
        });
        b0 = b1;
    }
    if (mode == FilterMode::Iso15037)
        std::copy(fv.begin(), fv.end(), c.v.begin());

    // Deceleration: -dv/dt of the filtered speed by central differences within a block.
    for (std::size_t i = 0; i < n; ++i) {
        const bool hasPrev = i > 0 && c.block[i - 1] == c.block[i];
        const bool hasNext = i + 1 < n && c.block[i + 1] == c.block[i];
        const std::size_t lo = hasPrev ? i - 1 : i;
        const std::size_t hi = hasNext ? i + 1 : i;
        if (hi > lo)
            c.decel[i] = -(fv[hi] - fv[lo]) / (c.t[hi] - c.t[lo]);
    }
    return c;
}

/// Interpolated value of channel y at time t between samples i-1 and i.
double at(std::span<const double> y, std::span<const double> t, std::size_t i, double tq)
{
    return interpolateAt(t[i - 1], t[i], y[i - 1], y[i], tq);
}

double dist3(const Channels &c, std::size_t i, std::size_t j)
{
    const double de = c.e[i] - c.e[j], dn = c.n[i] - c.n[j], du = c.u[i] - c.u[j];
    return std::sqrt(de * de + dn * dn + du * du);
}

Note note(NoteCode code, double a = kNaN, double b = kNaN)
{
    return {code, {a, b}};
}

void addNote(BrakeRunResult &r, Note n)
{
    r.notes << noteText(n);
    r.noteCodes.push_back(n);
}

/// A check; the reason is kept only when it fails.
CheckResult check(QString id, QString clause, bool pass, double measured, double limit,
                  QString unit, Note reason = {})
{
    if (pass)
        reason = {};
    return {std::move(id), std::move(clause), pass ? CheckStatus::Pass : CheckStatus::Fail,
            measured, limit, std::move(unit), noteText(reason), reason};
}

CheckResult notEvaluable(QString id, QString clause, QString unit, Note reason,
                         double limit = kNaN)
{
    return {std::move(id), std::move(clause), CheckStatus::NotEvaluable, kNaN, limit,
            std::move(unit), noteText(reason), reason};
}

/// Evaluates the run of one pedal event. Channels [start, end) are the run's at most: from the
/// previous run's stop to the next pedal event or the end of the log.
BrakeRunResult evaluateRun(const Channels &c, std::size_t start, std::size_t end, double tA0,
                           int index, const TestConditions &cond, double nominalDt,
                           const RecordedRun &log)
{
    BrakeRunResult r;
    r.index = index;
    r.pedalTimeS = tA0;
    r.filter = cond.filter;
    const std::size_t n = end; // channels [start, end) belong to this run at most
    const QString gbt = QStringLiteral("GB/T 44415-2024 ");

    // Epoch a (7.1): the first epoch with t >= t_a0; a-1 must exist and be gap-free to a.
    const std::size_t a = std::size_t(
        std::lower_bound(c.t.begin() + std::ptrdiff_t(start), c.t.begin() + std::ptrdiff_t(n), tA0)
        - c.t.begin());
    const bool pedalInside = a < n && a > start && c.block[a - 1] == c.block[a];
    r.firstEpoch = c.epoch[start];
    r.lastEpoch = c.epoch[n - 1];
    if (!pedalInside) {
        const Note why = a >= n ? note(NoteCode::PedalAfterLastEpoch, tA0, c.t[n - 1])
            : a <= start        ? note(NoteCode::PedalBeforeFirstEpoch, tA0, c.t[start])
                                : note(NoteCode::PedalInGap, tA0);
        r.checks.push_back(check(QStringLiteral("pedal_event"), gbt + QStringLiteral("5.4.2.4"),
                                 false, tA0, kNaN, QStringLiteral("s"), why));
        addNote(r, why);
        return r;
    }
    r.checks.push_back(check(QStringLiteral("pedal_event"), gbt + QStringLiteral("5.4.2.4"), true,
                             tA0, kNaN, QStringLiteral("s")));
    r.epochA = c.epoch[a];

    // The steady window before the pedal, [t_a0 - 1.5 s, t_a0) (6.3.4), with 1 us of slack for
    // times that are sums of binary fractions.
    std::size_t w0 = a;
    while (w0 > start && c.t[w0 - 1] >= tA0 - kPrePedalWindowS - kTimeSlackS
           && c.block[w0 - 1] == c.block[a])
        --w0;
    const std::size_t wCount = a - w0;
    std::size_t recorded = a - 1; // first epoch of the gap-free stretch before the pedal
    while (recorded > start && c.block[recorded - 1] == c.block[a])
        --recorded;
    const double coveredS = tA0 - c.t[recorded];
    const bool iso = cond.filter == FilterMode::Iso15037;

    // Formula (1): v_a0; formulas (2)-(4): the pedal position. With ISO processing the speed at
    // t_a0 is the steady-state initial condition of ISO 15037-2 6.2: the least-squares line
    // through the recorded speeds of the steady window, at t_a0 (docs/processing.md P3).
    r.vA0Mps = at(c.v, c.t, a, tA0);
    if (iso && wCount >= kMinFitEpochs)
        r.vA0Mps = polyFitAt(c.t, c.rawV, w0, a, 1, tA0);
    r.eastA0M = at(c.e, c.t, a, tA0);
    r.northA0M = at(c.n, c.t, a, tA0);
    r.upA0M = at(c.u, c.t, a, tA0);

    // e0 (7.2.2): the first epoch at or after a with v < 0.5 km/h.
    std::size_t e0 = a;
    while (e0 < n && c.v[e0] >= kStopSpeedMps)
        ++e0;
    const bool stopped = e0 < n;

    // Path length from the pedal point to epoch k >= a, per formula (5): the horizontal first
    // term a0 -> a plus the 3-D segments a+1 .. k (docs/clause7-readings.md R2).
    const double firstTerm = std::hypot(c.e[a] - r.eastA0M, c.n[a] - r.northA0M);
    const std::size_t pathEnd = stopped ? e0 : n - 1;
    std::vector<double> path(pathEnd + 1 - a + 1, 0.0); // path[k - a + 1], path[0] for a-1
    path[0] = -std::hypot(c.e[a - 1] - r.eastA0M, c.n[a - 1] - r.northA0M);
    path[1] = firstTerm;
    bool pathGap = false;
    for (std::size_t k = a + 1; k <= pathEnd; ++k) {
        path[k - a + 1] = path[k - a] + dist3(c, k, k - 1);
        pathGap = pathGap || c.block[k] != c.block[k - 1];
    }
    auto pathTo = [&](std::size_t k) { return path[k + 1 - a]; };

    if (stopped) {
        r.epochE0 = c.epoch[e0];
        r.brakingDistanceM = pathTo(e0); // formula (5)
        r.stopEastM = c.e[e0];
        r.stopNorthM = c.n[e0];
    } else {
        addNote(r, note(NoteCode::NoStop, kStopSpeedMps));
    }

    // MFDD (7.3, formula 6): b and e are the last epochs before the speed first falls below
    // 0.8 v_a0 and 0.1 v_a0 (docs/clause7-readings.md R3).
    auto lastBefore = [&](double threshold) -> std::ptrdiff_t {
        for (std::size_t k = a; k <= pathEnd; ++k)
            if (c.v[k] < threshold)
                return std::ptrdiff_t(k) - 1;
        return -1;
    };
    const std::ptrdiff_t b = lastBefore(0.8 * r.vA0Mps);
    const std::ptrdiff_t e = lastBefore(0.1 * r.vA0Mps);
    if (b >= std::ptrdiff_t(a) - 1 && e > b) {
        r.epochB = c.epoch[std::size_t(b)];
        r.epochE = c.epoch[std::size_t(e)];
        r.vBMps = c.v[std::size_t(b)];
        r.vEMps = c.v[std::size_t(e)];
        r.sBM = pathTo(std::size_t(b));
        r.sEM = pathTo(std::size_t(e));
        r.mfddMps2 = mfddFormula(r.vBMps, r.vEMps, r.sBM, r.sEM);
    } else {
        addNote(r, note(NoteCode::MfddNotEvaluable));
    }

    // t_r (7.4): from t_a0 until the filtered deceleration first reaches 75 % of the prescribed
    // MFDD; the measured MFDD when none is prescribed or the run never reaches it.
    const double prescribed = std::isfinite(cond.mfddSpecMps2)
        ? cond.mfddSpecMps2
        : (cond.preset ? cond.preset->minMfddMps2 : kNaN);
    auto crossing = [&](double threshold) -> double {
        for (std::size_t k = a; k <= pathEnd; ++k) {
            if (c.block[k] != c.block[a])
                break;
            if (std::isfinite(c.decel[k]) && c.decel[k] >= threshold) {
                if (k == a && c.decel[a - 1] >= threshold)
                    return tA0; // already decelerating that hard at the pedal
                const double d0 = c.decel[k - 1], d1 = c.decel[k];
                const double tc = c.t[k - 1] + (threshold - d0) / (d1 - d0) * (c.t[k] - c.t[k - 1]);
                return std::max(tc, tA0);
            }
        }
        return kNaN;
    };
    if (std::isfinite(prescribed)) {
        const double tc = crossing(0.75 * prescribed);
        if (std::isfinite(tc)) {
            r.coordinationTimeS = tc - tA0;
            r.coordinationThresholdMps2 = 0.75 * prescribed;
            r.coordinationReference = CoordinationReference::Prescribed;
        } else {
            addNote(r, note(NoteCode::PrescribedMfddNotReached, prescribed));
        }
    }
    if (!std::isfinite(r.coordinationTimeS) && std::isfinite(r.mfddMps2)) {
        const double tc = crossing(0.75 * r.mfddMps2);
        if (std::isfinite(tc)) {
            r.coordinationTimeS = tc - tA0;
            r.coordinationThresholdMps2 = 0.75 * r.mfddMps2;
            r.coordinationReference = CoordinationReference::Measured;
        }
    }
    if (!std::isfinite(r.coordinationTimeS))
        addNote(r, note(NoteCode::CoordinationTimeNotEvaluable));

    // S_norm (7.5, formulas 7 and 8) at the nominal speed.
    r.nominalSpeedMps = std::isfinite(cond.nominalSpeedMps)
        ? cond.nominalSpeedMps
        : (cond.preset ? cond.preset->initialSpeedMps : kNaN);
    if (!std::isfinite(r.nominalSpeedMps))
        addNote(r, note(NoteCode::NoNominalSpeed));
    r.correctedDistanceM = r.brakingDistanceM
        + distanceCorrection(r.coordinationTimeS, r.nominalSpeedMps, r.vA0Mps, r.mfddMps2);

    // Heading at t_a0 and at the stop (7.6, formula 9).
    r.headingSource = c.psiSource[a];
    const bool cog = r.headingSource == HeadingSource::CourseOverGround;
    if (std::isfinite(c.psi[a - 1]) && std::isfinite(c.psi[a]))
        r.headingA0Deg = wrap360(at(c.psi, c.t, a, tA0));
    if (iso && wCount >= kMinFitEpochs && !cog
        && std::all_of(c.rawPsi.begin() + std::ptrdiff_t(w0), c.rawPsi.begin() + std::ptrdiff_t(a),
                       [](double x) { return std::isfinite(x); }))
        r.headingA0Deg = wrap360(polyFitAt(c.t, c.rawPsi, w0, a, 1, tA0)); // P3
    if (stopped) {
        const std::span<const double> psi = cond.filter == FilterMode::Iso15037 ? c.psi : c.rawPsi;
        if (!cog && std::isfinite(psi[e0])) {
            if (cond.filter == FilterMode::Iso15037) {
                // The heading "when the vehicle has completely stopped" is constant while it
                // stands: its mean over the standstill (up to 1 s) (docs R6).
                double sum = 0;
                int count = 0;
                for (std::size_t k = e0; k < n && c.t[k] - c.t[e0] <= kStandstillAverageS
                     && c.v[k] < kStopSpeedMps && c.block[k] == c.block[e0]
                     && std::isfinite(psi[k]);
                     ++k) {
                    sum += psi[k];
                    ++count;
                }
                r.headingStopDeg = wrap360(sum / count);
            } else {
                r.headingStopDeg = wrap360(psi[e0]);
            }
        } else {
            // Course over ground is undefined at standstill: take the last epoch still moving
            // faster than 5 km/h and say so.
            for (std::size_t k = e0; k > a; --k) {
                if (c.v[k] >= kCogMinSpeedMps && std::isfinite(psi[k])) {
                    r.headingStopDeg = wrap360(psi[k]);
                    break;
                }
            }
            addNote(r, note(NoteCode::HeadingFromCourseOverGround, kCogMinSpeedMps));
        }
    }
    r.yawDeg = yawFormula(r.headingA0Deg, r.headingStopDeg);
    if (!std::isfinite(r.yawDeg))
        addNote(r, note(NoteCode::NoHeading));

    // Baseline (7.7.1): total least squares line through the horizontal positions of the 1.5 s
    // before t_a0 (docs R5), oriented in the direction of travel.
    if (wCount >= 2) {
        Eigen::Vector2d mean = Eigen::Vector2d::Zero();
        for (std::size_t k = w0; k < a; ++k)
            mean += Eigen::Vector2d(c.e[k], c.n[k]);
        mean /= double(wCount);
        Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
        for (std::size_t k = w0; k < a; ++k) {
            const Eigen::Vector2d d = Eigen::Vector2d(c.e[k], c.n[k]) - mean;
            cov += d * d.transpose();
        }
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
        Eigen::Vector2d dir = eig.eigenvectors().col(1); // largest eigenvalue
        const Eigen::Vector2d travel(c.e[a - 1] - c.e[w0], c.n[a - 1] - c.n[w0]);
        if (dir.dot(travel) < 0)
            dir = -dir;
        r.baselineEastM = mean.x();
        r.baselineNorthM = mean.y();
        r.baselineDirEast = dir.x();
        r.baselineDirNorth = dir.y();
        // Signed distance, + to the left of travel: cross(dir, p - mean).
        auto offset = [&](double pe, double pn) {
            return dir.x() * (pn - mean.y()) - dir.y() * (pe - mean.x());
        };
        if (stopped) {
            r.stopOffsetSignedM = offset(c.e[e0], c.n[e0]);
            r.stopOffsetM = std::abs(r.stopOffsetSignedM);
            double dev = std::abs(offset(r.eastA0M, r.northA0M));
            for (std::size_t k = a; k <= e0; ++k)
                dev = std::max(dev, std::abs(offset(c.e[k], c.n[k])));
            r.lateralDeviationM = dev;
        }
    } else {
        addNote(r, note(NoteCode::NoBaseline));
    }

    // Lane departure (7.7.2, formula 10).
    r.laneWidthM = std::isfinite(cond.laneWidthM)
        ? cond.laneWidthM
        : (cond.preset ? cond.preset->laneWidthM : kNaN);
    r.vehicleLengthM = cond.vehicleLengthM;
    r.vehicleWidthM = cond.vehicleWidthM;
    if (!std::isfinite(r.laneWidthM) || !std::isfinite(r.vehicleLengthM)
        || !std::isfinite(r.vehicleWidthM))
        addNote(r, note(NoteCode::LaneInputsMissing));
    r.laneDepartureM = laneDepartureFormula(r.stopOffsetM, r.yawDeg, r.vehicleWidthM,
                                            r.vehicleLengthM, r.laneWidthM);

    // ---- Validity checks --------------------------------------------------------------------
    const std::size_t runEnd = stopped ? e0 : n - 1;
    {
        std::vector<double> dts;
        for (std::size_t k = std::max(w0, start + 1); k <= runEnd; ++k)
            if (c.block[k] == c.block[k - 1])
                dts.push_back(c.t[k] - c.t[k - 1]);
        const double rate = dts.empty() ? 1.0 / nominalDt : 1.0 / median(dts);
        r.checks.push_back(check(QStringLiteral("data_rate"), gbt + QStringLiteral("5.4.1.3"),
                                 rate >= kMinRateHz * kRateTolerance, rate, kMinRateHz,
                                 QStringLiteral("Hz"),
                                 note(NoteCode::DataRateBelowMinimum, rate, kMinRateHz)));
    }
    {
        std::size_t fixed = 0, total = 0;
        for (std::size_t k = w0; k <= runEnd; ++k, ++total)
            fixed += log.epochs[std::size_t(c.epoch[k])].fixQuality == fix::kRtkFixed ? 1 : 0;
        const double share = total ? double(fixed) / double(total) : 0.0;
        r.checks.push_back(check(QStringLiteral("rtk_fixed"), gbt + QStringLiteral("6.2.6"),
                                 fixed == total, share, 1.0, QStringLiteral("ratio"),
                                 note(NoteCode::NotRtkFixed, double(total - fixed),
                                      double(total))));
    }
    {
        double maxGap = 0;
        for (std::size_t k = std::max(w0, start + 1); k <= runEnd; ++k)
            maxGap = std::max(maxGap, c.t[k] - c.t[k - 1]);
        const bool gapBefore = w0 > start && c.block[w0] != c.block[w0 - 1]
            && c.t[w0 - 1] >= tA0 - kPrePedalWindowS - kGapFactor * nominalDt;
        if (gapBefore)
            maxGap = std::max(maxGap, c.t[w0] - c.t[w0 - 1]);
        const bool ok = !pathGap && !gapBefore && maxGap <= kGapFactor * nominalDt;
        r.checks.push_back(check(QStringLiteral("no_gap"), gbt + QStringLiteral("6.3.5"), ok,
                                 maxGap, kGapFactor * nominalDt, QStringLiteral("s"),
                                 note(NoteCode::RecordingGap, maxGap)));
    }
    const bool windowComplete = coveredS >= kPrePedalWindowS - kTimeSlackS;
    r.checks.push_back(check(QStringLiteral("pre_pedal_duration"), gbt + QStringLiteral("6.3.4"),
                             windowComplete, coveredS, kPrePedalWindowS, QStringLiteral("s"),
                             note(NoteCode::PrePedalTooShort, coveredS, kPrePedalWindowS)));
    if (wCount >= 2) {
        // Steadiness over the pre-pedal window by its mean rates (docs R7).
        std::vector<double> tt(c.t.begin() + std::ptrdiff_t(w0), c.t.begin() + std::ptrdiff_t(a));
        std::vector<double> vv(c.v.begin() + std::ptrdiff_t(w0), c.v.begin() + std::ptrdiff_t(a));
        const double accel = lsSlope(tt.data(), vv.data(), wCount);
        r.checks.push_back(check(QStringLiteral("longitudinal_accel"),
                                 gbt + QStringLiteral("6.3.2"),
                                 std::abs(accel) <= kMaxLongAccelMps2, std::abs(accel),
                                 kMaxLongAccelMps2, QStringLiteral("m/s^2"),
                                 note(NoteCode::AccelerationBeforePedal, kMaxLongAccelMps2)));
        std::vector<double> pp(c.psi.begin() + std::ptrdiff_t(w0),
                               c.psi.begin() + std::ptrdiff_t(a));
        const bool headingOk = std::all_of(pp.begin(), pp.end(), [](double x) { return std::isfinite(x); });
        if (headingOk) {
            const double yawRate = lsSlope(tt.data(), pp.data(), wCount);
            r.checks.push_back(check(QStringLiteral("yaw_rate"), gbt + QStringLiteral("6.3.2"),
                                     std::abs(yawRate) <= kMaxYawRateDegS, std::abs(yawRate),
                                     kMaxYawRateDegS, QStringLiteral("deg/s"),
                                     note(NoteCode::YawRateBeforePedal, kMaxYawRateDegS)));
        } else {
            r.checks.push_back(notEvaluable(QStringLiteral("yaw_rate"),
                                            gbt + QStringLiteral("6.3.2"), QStringLiteral("deg/s"),
                                            note(NoteCode::NoHeadingBeforePedal),
                                            kMaxYawRateDegS));
        }
        const double meanV = std::accumulate(vv.begin(), vv.end(), 0.0) / double(wCount);
        double maxDev = 0;
        for (double x : vv)
            maxDev = std::max(maxDev, std::abs(x - meanV));
        const double rel = meanV > 0 ? maxDev / meanV : kNaN;
        r.checks.push_back(check(QStringLiteral("speed_steadiness"),
                                 QStringLiteral("ISO 15037-2 6.2.2"), rel <= kSpeedSteadiness, rel,
                                 kSpeedSteadiness, QStringLiteral("ratio"),
                                 note(NoteCode::SpeedNotSteady, kSpeedSteadiness)));
    } else {
        for (const char *id : {"longitudinal_accel", "yaw_rate", "speed_steadiness"})
            r.checks.push_back(notEvaluable(QString::fromLatin1(id), gbt + QStringLiteral("6.3.2"),
                                            QString(), note(NoteCode::NoDataBeforePedal)));
    }
    {
        double minV = r.vA0Mps;
        for (std::size_t k = a; k <= runEnd; ++k)
            minV = std::min(minV, c.v[k]);
        r.checks.push_back(check(QStringLiteral("stopped"), gbt + QStringLiteral("7.2.2"), stopped,
                                 minV, kStopSpeedMps, QStringLiteral("m/s"),
                                 note(NoteCode::NotStopped)));
    }
    r.valid = std::all_of(r.checks.begin(), r.checks.end(),
                          [](const CheckResult &x) { return x.status == CheckStatus::Pass; });

    // ---- GB 7258-2017 verdicts --------------------------------------------------------------
    if (cond.preset) {
        const LimitPreset &p = *cond.preset;
        const QString gb = QStringLiteral("GB 7258-2017 7.10.2");
        auto verdict = [&](QString id, double measured, double limit, bool pass, QString unit) {
            VerdictResult v{std::move(id), CheckStatus::NotEvaluable, measured, limit,
                            std::move(unit), gb, Note{}};
            if (std::isfinite(measured) && std::isfinite(limit))
                v.status = pass ? CheckStatus::Pass : CheckStatus::Fail;
            return v;
        };
        // The distance limit holds at the prescribed initial speed: judge S_norm, the distance
        // corrected to that speed (3.6), when it could be computed (docs R8).
        const double sJudged = std::isfinite(r.correctedDistanceM) ? r.correctedDistanceM
                                                                   : kNaN;
        const VerdictResult dist = verdict(QStringLiteral("distance"), sJudged, p.maxDistanceM,
                                           sJudged <= p.maxDistanceM, QStringLiteral("m"));
        const VerdictResult mfdd = verdict(QStringLiteral("mfdd"), r.mfddMps2, p.minMfddMps2,
                                           r.mfddMps2 >= p.minMfddMps2, QStringLiteral("m/s^2"));
        const Note either = note(NoteCode::DistanceOrMfddSuffices);
        VerdictResult braking{QStringLiteral("braking"), CheckStatus::NotEvaluable, kNaN, kNaN,
                              QString(), gb + QStringLiteral(": ") + noteText(either), either};
        if (dist.status == CheckStatus::Pass || mfdd.status == CheckStatus::Pass)
            braking.status = CheckStatus::Pass;
        else if (dist.status == CheckStatus::Fail || mfdd.status == CheckStatus::Fail)
            braking.status = CheckStatus::Fail;
        const VerdictResult lane = verdict(QStringLiteral("lane"), r.laneDepartureM, 0.0,
                                           r.laneDepartureM <= 0.0, QStringLiteral("m"));
        const VerdictResult tr = verdict(QStringLiteral("coordination_time"), r.coordinationTimeS,
                                         p.maxCoordinationTimeS,
                                         r.coordinationTimeS <= p.maxCoordinationTimeS,
                                         QStringLiteral("s"));
        r.verdicts = {braking, dist, mfdd, lane, tr};
        const bool allPass = braking.status == CheckStatus::Pass
            && lane.status == CheckStatus::Pass && tr.status == CheckStatus::Pass;
        const bool anyFail = braking.status == CheckStatus::Fail
            || lane.status == CheckStatus::Fail || tr.status == CheckStatus::Fail;
        if (!r.valid)
            r.overall = CheckStatus::NotEvaluable;
        else
            r.overall = allPass ? CheckStatus::Pass
                                : (anyFail ? CheckStatus::Fail : CheckStatus::NotEvaluable);
    }

    // ---- Series for plots and reports --------------------------------------------------------
    std::size_t s1 = runEnd;
    while (s1 + 1 < c.t.size() && c.t[s1 + 1] <= c.t[runEnd] + kSeriesMarginS)
        ++s1;
    const std::size_t s0 = std::min(w0, a - 1);
    r.lastEpoch = c.epoch[s1];
    r.firstEpoch = c.epoch[s0];
    for (std::vector<double> *v : {&r.series.timeS, &r.series.speedMps, &r.series.rawSpeedMps,
                                   &r.series.decelMps2, &r.series.eastM, &r.series.northM})
        v->reserve(s1 + 1 - s0);
    for (std::size_t k = s0; k <= s1; ++k) {
        r.series.timeS.push_back(c.t[k]);
        r.series.speedMps.push_back(c.v[k]);
        r.series.rawSpeedMps.push_back(c.rawV[k]);
        r.series.decelMps2.push_back(c.decel[k]);
        r.series.eastM.push_back(c.e[k]);
        r.series.northM.push_back(c.n[k]);
    }
    return r;
}

} // namespace

double interpolateAt(double t0, double t1, double y0, double y1, double t)
{
    return y0 + (y1 - y0) * (t - t0) / (t1 - t0);
}

double mfddFormula(double vBMps, double vEMps, double sBM, double sEM)
{
    return (vBMps * vBMps - vEMps * vEMps) / (2.0 * (sEM - sBM));
}

double distanceCorrection(double coordinationTimeS, double nominalSpeedMps, double vA0Mps,
                          double mfddMps2)
{
    return coordinationTimeS * (nominalSpeedMps - vA0Mps)
        + (nominalSpeedMps * nominalSpeedMps - vA0Mps * vA0Mps) / (2.0 * mfddMps2);
}

double yawFormula(double headingA0Deg, double headingStopDeg)
{
    const double d = headingStopDeg - headingA0Deg;
    if (d > -180.0 && d < 180.0)
        return d;
    if (d >= 180.0)
        return d - 360.0;
    return 360.0 - (headingA0Deg - headingStopDeg);
}

double laneDepartureFormula(double stopOffsetM, double yawDeg, double vehicleWidthM,
                            double vehicleLengthM, double laneWidthM)
{
    const double yaw = std::abs(yawDeg) * M_PI / 180.0;
    return stopOffsetM + vehicleWidthM / 2.0 * std::cos(yaw) + vehicleLengthM / 2.0 * std::sin(yaw)
        - laneWidthM / 2.0;
}

Result<LogAnalysis> analyzeLog(const RecordedRun &log, const TestConditions &cond)
{
    LogAnalysis out;
    // Nominal epoch interval: the median positive interval of the log.
    std::vector<double> dts;
    dts.reserve(log.epochs.size());
    for (std::size_t i = 1; i < log.epochs.size(); ++i) {
        const double dt = log.epochs[i].timeS - log.epochs[i - 1].timeS;
        if (dt > 0 && std::isfinite(dt))
            dts.push_back(dt);
    }
    if (dts.empty())
        return Error{ErrorCode::NoData, -1, -1,
                     QStringLiteral("the log holds fewer than two epochs with a time")};
    const double nominalDt = median(std::move(dts));
    out.nominalRateHz = 1.0 / nominalDt;

    const Channels c = buildChannels(log, cond.filter, nominalDt, out.warnings);
    if (c.t.size() < 2)
        return Error{ErrorCode::NoData, -1, -1,
                     QStringLiteral("the log holds fewer than two epochs with time, position "
                                    "and speed")};
    if (log.pedalEvents.empty())
        return Error{ErrorCode::NotEvaluable, -1, -1,
                     QStringLiteral("the log holds no brake-pedal event: connect the pedal "
                                    "switch to the receiver's event input (GB/T 44415-2024 "
                                    "5.4.2.4)")};

    std::vector<EventMark> events = log.pedalEvents;
    std::stable_sort(events.begin(), events.end(),
                     [](const EventMark &x, const EventMark &y) { return x.timeS < y.timeS; });
    std::size_t start = 0;
    double busyUntil = -std::numeric_limits<double>::infinity();
    double lastPedal = kNaN;
    for (const EventMark &ev : events) {
        if (!std::isfinite(ev.timeS)) {
            out.warnings.push_back({ev.sourceLine, ev.sourceOffset,
                                    QStringLiteral("pedal event without a valid time ignored")});
            continue;
        }
        if (ev.timeS <= busyUntil) {
            // A run starts after the previous run's stop: switch bounce or a second press while
            // the vehicle is still braking belongs to the run in progress.
            out.warnings.push_back(
                {ev.sourceLine, ev.sourceOffset,
                 QStringLiteral("pedal event at %1 s ignored: it falls inside the run started at "
                                "%2 s")
                     .arg(ev.timeS, 0, 'f', 3)
                     .arg(lastPedal, 0, 'f', 3)});
            continue;
        }
        const std::size_t n = c.t.size();
        BrakeRunResult r = evaluateRun(c, start, n, ev.timeS, int(out.runs.size()), cond,
                                       nominalDt, log);
        if (r.epochE0 < 0 && r.epochA >= 0) {
            // No stop before the end of the log: the run cannot extend past the next pedal event,
            // or it would borrow the next run's braking for its MFDD.
            const auto next = std::upper_bound(events.begin(), events.end(), ev.timeS,
                                               [](double t, const EventMark &m) { return t < m.timeS; });
            if (next != events.end()) {
                const std::size_t end = std::size_t(
                    std::lower_bound(c.t.begin(), c.t.end(), next->timeS) - c.t.begin());
                if (end > start + 1)
                    r = evaluateRun(c, start, end, ev.timeS, int(out.runs.size()), cond,
                                    nominalDt, log);
            }
        }
        lastPedal = ev.timeS;
        if (r.epochE0 >= 0) {
            // The next run starts after this run's stop (channel index of e0).
            const auto it = std::lower_bound(c.epoch.begin(), c.epoch.end(), r.epochE0);
            start = std::size_t(it - c.epoch.begin());
            busyUntil = c.t[start];
        }
        out.runs.push_back(std::move(r));
    }
    return out;
}

} // namespace brakelab::core
