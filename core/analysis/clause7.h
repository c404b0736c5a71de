// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// GB/T 44415-2024 clause 7, one function per step, on the processed channels of a log
// (core/analysis/channels.h). analyzeLog composes them; the uncertainty evaluation calls them
// again on perturbed channels and differentiates them (core/analysis/uncertainty.h). Indices are
// channel indices. Readings of ambiguous clauses: docs/clause7-readings.md (R1-R9).

#include "core/analysis/run_result.h"
#include "core/analysis/channels.h"

#include <cstddef>
#include <vector>

namespace brakelab::core::clause7 {

inline constexpr double kKmh = 1.0 / 3.6;            // 1 km/h in m/s
inline constexpr double kStopSpeedMps = 0.5 * kKmh;  // 7.2.2: e0 = first epoch below 0.5 km/h
inline constexpr double kPrePedalWindowS = 1.5;      // 6.3.4: >= 1.5 s straight and steady
inline constexpr double kTimeSlackS = 1e-6;          // rounding slack on time comparisons
inline constexpr std::size_t kMinFitEpochs = 8;      // a steady-window fit needs this many
inline constexpr double kStandstillAverageS = 1.0;   // heading at standstill averaged over 1 s
inline constexpr double kCogMinSpeedMps = 5.0 * kKmh; // course over ground trusted above 5 km/h
inline constexpr double kSlopeWindowM = 50.0;        // 5.2.2: "任意 50 m 长度范围内"
inline constexpr double kSlopeApproachM = 100.0;     // approach judged before the pedal (docs R10)

/// Channel indices [start, end) a run may use: from the previous run's stop to the next pedal
/// event or the end of the log.
struct RunSpan {
    std::size_t start = 0;
    std::size_t end = 0;
};

/// The derivative of one figure with respect to every processed sample the formulas read, per
/// channel of Channels, over its indices: what the GUM's law of propagation carries back to the
/// recorded samples (docs/uncertainty.md U4). A step below that the uncertainty differentiates
/// has its derivative beside it (`...Gradient`), adding `weight` times the derivative of its
/// value to a SampleGradient: a change to a formula changes both in one place.
struct SampleGradient {
    std::vector<double> e, n, u, v, fv, psi, rawV, rawPsi;
    explicit SampleGradient(std::size_t m = 0)
        : e(m), n(m), u(m), v(m), fv(m), psi(m), rawV(m), rawPsi(m) // zeros
    {
    }
    /// this += w o.
    void add(const SampleGradient &o, double w);
};

/// 7.1 (epoch a) and 6.3.4 (the steady window before the pedal).
struct PedalWindow {
    std::size_t a = 0;        ///< first epoch with t >= t_a0 (R1)
    bool inside = false;      ///< a-1 exists and lies in a's gap-free block
    Note why;                 ///< why not, when !inside
    std::size_t w0 = 0;       ///< first epoch of [t_a0 - 1.5 s, t_a0)
    std::size_t count = 0;    ///< epochs in the window, a - w0
    std::size_t recorded = 0; ///< first epoch of the gap-free stretch before the pedal
    double coveredS = 0.0;    ///< t_a0 - t[recorded]
};
PedalWindow locatePedal(const Channels &c, RunSpan span, double tA0);

/// Formulas (1)-(4). With ISO processing and a full window, v_a0 is the least-squares line
/// through the recorded speeds of the window at t_a0 (docs/processing.md P3).
struct InitialState {
    double vA0Mps = kNaN;
    double eastM = kNaN, northM = kNaN, upM = kNaN;
    bool speedFromFit = false;
};
InitialState initialState(const Channels &c, const PedalWindow &w, double tA0, FilterMode mode);

/// 7.2.2: e0, the first epoch at or after a with v < 0.5 km/h (R3); `end` when none.
std::size_t findStop(const Channels &c, std::size_t a, std::size_t end);

/// Formula (5): path length from the pedal point, the horizontal first term a0 -> a plus the 3-D
/// segments a+1 .. k (R2), for every k in [a-1, last].
struct PathLength {
    std::size_t a = 0;
    std::vector<double> cum; ///< cum[k - a + 1]; cum[0] (k = a-1) is minus the distance a-1 -> a0
    bool gap = false;        ///< a segment crosses a gap
    double to(std::size_t k) const { return cum[k + 1 - a]; }
};
void pathLength(const Channels &c, std::size_t a, std::size_t last, const InitialState &s,
                PathLength &out);
/// The derivative of formula (5)'s path length from the pedal point (t_a0, between a-1 and a) to
/// epoch `to` (>= a-1), times `weight`, added to g.
void pathLengthGradient(const Channels &c, std::size_t a, double tA0, std::size_t to,
                        double weight, SampleGradient &g);

/// 7.3, formula (6): b and e are the last epochs before the speed first falls below 0.8 v_a0 and
/// 0.1 v_a0 (R4).
struct MfddStep {
    std::ptrdiff_t b = -1, e = -1;
    double vBMps = kNaN, vEMps = kNaN, sBM = kNaN, sEM = kNaN;
    double mfddMps2 = kNaN;
};
MfddStep mfdd(const Channels &c, std::size_t a, std::size_t last, const PathLength &path,
              double vA0Mps);
/// The derivative of formula (6)'s MFDD of step m (b and e held: they are step functions of the
/// samples) added to g; nothing when m has no MFDD.
void mfddGradient(const Channels &c, const MfddStep &m, std::size_t a, double tA0,
                  SampleGradient &g);

/// 7.4: t_r from t_a0 to the first time the filtered deceleration reaches 75 % of the prescribed
/// MFDD, or of the measured one (R5).
struct CoordinationStep {
    double timeS = kNaN;
    double thresholdMps2 = kNaN;
    CoordinationReference reference = CoordinationReference::None;
    std::ptrdiff_t crossing = -1; ///< epoch k: the crossing lies in (t[k-1], t[k]]
    bool atPedal = false;         ///< already at the threshold at t_a0
    bool prescribedNotReached = false;
};
CoordinationStep coordinationTime(const Channels &c, std::size_t a, std::size_t last, double tA0,
                                  double prescribedMps2, double measuredMfddMps2);

/// 7.6: headings at t_a0 and at the stop (R6).
struct HeadingStep {
    double a0Deg = kNaN, stopDeg = kNaN; ///< wrapped to [0, 360)
    HeadingSource source = HeadingSource::None;
    bool a0FromFit = false; ///< least-squares line through the window (P3)
    std::size_t stopFrom = 0, stopTo = 0; ///< standstill epochs averaged [from, to)
    bool stopFromMotion = false; ///< no heading at standstill: taken while still moving
    std::ptrdiff_t cogEpoch = -1; ///< that epoch (-1: none found)
};
HeadingStep headings(const Channels &c, const PedalWindow &w, std::size_t e0, bool stopped,
                     std::size_t end, double tA0, FilterMode mode);

/// 7.7.1: the braking baseline, total least squares through the window's positions (R7).
struct Baseline {
    bool ok = false;
    double eastM = kNaN, northM = kNaN; ///< centroid
    double dirEast = kNaN, dirNorth = kNaN; ///< unit direction of travel
    /// Signed distance of a point from the line, + left of travel.
    double offset(double e, double n) const { return dirEast * (n - northM) - dirNorth * (e - eastM); }
};
Baseline baseline(const Channels &c, const PedalWindow &w);

/// 7.7.2 / Table A.1: d (R8) and the lateral path deviation.
struct OffsetStep {
    double signedM = kNaN, stopOffsetM = kNaN, lateralDeviationM = kNaN;
    std::ptrdiff_t lateralEpoch = -1; ///< where the lateral deviation is largest (-1: at t_a0)
};
OffsetStep offsets(const Channels &c, const Baseline &line, std::size_t a, std::size_t e0,
                   const InitialState &s);
/// The derivative of the signed offset (Baseline::offset) of the point sum_k w_k p_k (`point`:
/// epochs and weights) from the baseline of window w, through the point and through the total
/// least-squares line (7.7.1), times `weight`, added to g.
void offsetGradient(const Channels &c, const Baseline &line, const PedalWindow &w,
                    const std::vector<std::pair<std::size_t, double>> &point, double weight,
                    SampleGradient &g);

/// 5.2.2: steepest longitudinal grade over any 50 m of the track of the run (docs R10).
struct SlopeStep {
    double steepest = kNaN; ///< |grade| as a fraction
    double signedGrade = kNaN; ///< the same window's grade, + uphill in the direction of travel
    double trackM = kNaN;   ///< horizontal length of the track judged
    std::size_t from = 0, to = 0; ///< track epochs [from, to]
};
SlopeStep roadSlope(const Channels &c, RunSpan span, std::size_t a, std::size_t last);

/// ISO 15037-2 6.2.2: the yaw-rate signal of the steady window, the heading low-passed at 2 Hz
/// (4.3.1: 0-2 Hz is the frequency range of interest) and differentiated; its standard deviation
/// over [w0, a). NaN when the window has no complete heading. `end`: the run span's end.
double yawRateStdDev(const Channels &c, const PedalWindow &w, std::size_t end,
                      double nominalDtS);

/// ISO 15037-2 6.2.2: mean speeds over t1..t_ss and t_ss..t2 (docs R11): {first, second}.
std::pair<double, double> halfWindowSpeeds(const Channels &c, const PedalWindow &w, double tA0);

/// The clause 7 steps composed: every figure of a run and how it was found, SI. What
/// analyzeLog reports and what the uncertainty evaluation perturbs and differentiates.
/// How far v_a0 may lie from the nominal braking speed v'_0 for formula (8) to correct the
/// distance to v'_0: 5 % of v'_0 (6.3.4 brakes when the vehicle has coasted to v'_0; 7.5 corrects
/// the remaining miss; docs/clause7-readings.md R14). Beyond it S_norm is not evaluable.
inline constexpr double kNominalSpeedTolerance = 0.05;

/// True when both speeds are known and |v_a0 - v'_0| > kNominalSpeedTolerance * v'_0.
bool nominalSpeedOutOfRange(double vA0Mps, double nominalSpeedMps);

struct RunFigures {
    PedalWindow window;
    InitialState initial;
    std::size_t e0 = 0;
    bool stopped = false;
    std::size_t pathEnd = 0; ///< e0, or the last epoch of the span when not stopped
    PathLength path;
    double brakingDistanceM = kNaN;
    MfddStep mfdd;
    CoordinationStep coordination;
    double prescribedMfddMps2 = kNaN;
    double nominalSpeedMps = kNaN;
    bool nominalSpeedOutOfRange = false; ///< v_a0 too far from v'_0: no S_norm (R14)
    double distanceCorrectionM = kNaN, correctedDistanceM = kNaN;
    HeadingStep heading;
    double yawDeg = kNaN;
    Baseline line;
    OffsetStep offset;
    double laneWidthM = kNaN, vehicleLengthM = kNaN, vehicleWidthM = kNaN;
    double laneDepartureM = kNaN;
};
/// All figures of the run of the pedal event at tA0 on channels [span.start, span.end). When
/// the pedal is not inside the data (window.inside false) nothing else is computed.
RunFigures evaluateFigures(const Channels &c, RunSpan span, double tA0,
                           const TestConditions &cond);

/// Least-squares line through (t, y)[from, to) evaluated at tq.
double lineAt(std::span<const double> t, std::span<const double> y, std::size_t from,
              std::size_t to, double tq);
/// lineAt's value as sum_k w_k y_k: scale w_k added to g[k] for k in [from, to).
void lineAtWeights(std::span<const double> t, std::size_t from, std::size_t to, double tq,
                   double scale, std::vector<double> &g);

double wrap360(double deg);

} // namespace brakelab::core::clause7
