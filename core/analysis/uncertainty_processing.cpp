// SPDX-License-Identifier: GPL-3.0-or-later
// The processing's own effect and the epoch discretisation (docs/uncertainty.md U6): the
// zero-phase filter's bounds from the method validation (docs/accuracy.md), its shift of t_r's
// crossing from processed noise-free ramps, the MFDD's ABS modulation the filter removes, and
// the epochs at which the formulas read the data.
#include "core/analysis/uncertainty_internal.h"

#include "core/analysis/brake_analysis.h"
#include "core/analysis/zero_phase_filter.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>

namespace brakelab::core::uncertainty_internal {

namespace {

using namespace clause7;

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

} // namespace

void addProcessingComponents(const RunContext &r, const NoiseModel &noise, LinearModel &model)
{
    std::vector<Component> &comps = model.comps;
    const QVector proc = processingUncertainty(r.base, r.fb, r.cond.filter, r.nominalDtS,
                                               noise.speedMps);
    const QVector disc = discretisationUncertainty(r.base, r.fb);
    if (proc[QS] > 0)
        comps.push_back(Component::rectangular(InProcessing, unitQuantity(QS), proc[QS] * kSqrt3));
    // t_r: the processing's shift of the crossing, estimated on this run, is an effect the
    // figure does not correct: it moves the interval (as the pedal delay's mean does), and the
    // validation's bound stays as the uncertainty of that estimate.
    double trSpread = 0.0;
    const double trShift = r.cond.filter == FilterMode::Iso15037 && r.opt.model >= 2
        ? coordinationProcessingShift(r.base.ch, r.fb, 1.0 / r.nominalDtS, &trSpread)
        : 0.0;
    const double trHalfWidth = std::hypot(proc[QTr] * kSqrt3, trSpread);
    if (trHalfWidth > 0 || trShift != 0.0)
        comps.push_back(
            Component::rectangular(InProcessing, unitQuantity(QTr), trHalfWidth, -trShift));
    if (proc[QMfdd] > 0) {
        QMatrix m = QMatrix::Zero();
        m(QMfdd, QMfdd) = proc[QMfdd] * proc[QMfdd];
        comps.push_back(Component::normal(InProcessing, m));
    }
    if (disc[QS] > 0)
        comps.push_back(
            Component::rectangular(InDiscretisation, unitQuantity(QS), disc[QS] * kSqrt3));
    if (disc[QMfdd] > 0)
        comps.push_back(
            Component::rectangular(InDiscretisation, unitQuantity(QMfdd), disc[QMfdd] * kSqrt3));
    model.processing = proc;
    model.discretisation = disc;
    model.trProcessingShift = trShift;
    model.trProcessingHalfWidth = trHalfWidth;
}

} // namespace brakelab::core::uncertainty_internal
