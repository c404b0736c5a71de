// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Braking-run simulator: a continuous vehicle truth (GB/T 44415-2024 clauses 6.2.3, 6.3) sampled
// as receiver epochs with Gaussian noise. The ground truth of every clause 7 quantity is computed
// here from the continuous model, independently of core/analysis, so the evaluation can be tested
// against it.

#include "core/model/gnss_epoch.h"
#include "core/model/recorded_run.h"

#include <QtGlobal>

#include <memory>
#include <vector>

namespace brakelab::core::sim {

/// Shape of the deceleration build-up after the dead time.
enum class RampShape : quint8 {
    RaisedCosine, ///< a = c + (F - c) (1 - cos(pi u / T)) / 2, smooth start and end
    Linear, ///< a = c + (F - c) u / T
};

/// A time window for fault injection. With run >= 0 the bounds are relative to that run's true
/// pedal time; with run < 0 they are relative to the start of the session (first epoch).
struct SimWindow {
    int run = -1;
    double fromS = 0.0;
    double toS = 0.0;
};

/// Parameters of a simulated test session. Defaults give a plausible passenger-car run at 50 km/h.
/// Every "spread" is the half-width of a uniform per-run variation; set it to 0 for exact tests.
struct SimConfig {
    double rateHz = 100.0; ///< receiver epoch rate
    /// Braking runs in one session. Between runs the vehicle stands still for standstillS, then
    /// accelerates at reaccelMps2 along its current heading and coasts again: positions are
    /// continuous, there is no teleport.
    int runs = 1;
    double nominalSpeedKmh = 50.0; ///< target speed at the pedal
    double speedSpreadKmh = 2.0; ///< pedal speed = nominal +- spread (uniform)
    double coastS = 3.0; ///< steady coasting before the pedal (>= 1.5 s, clause 6.3.4)
    double coastDecelMps2 = 0.15; ///< rolling resistance while coasting (|a| <= 0.3, 6.3.2)
    double deadTimeS = 0.10; ///< pedal -> deceleration starts
    double deadTimeSpreadS = 0.02;
    double riseTimeS = 0.25; ///< deceleration ramp from the coast value to full
    RampShape rampShape = RampShape::RaisedCosine;
    double fullDecelMps2 = 7.5;
    double fullDecelSpreadMps2 = 0.3;
    /// ABS modulation a = F + R sin(2 pi f u), starting at the end of the ramp. R is limited to
    /// 0.9 F so the speed decreases monotonically.
    double absRippleMps2 = 0.5;
    double absRippleHz = 8.0;
    /// The modulation starts at a random moment within its first period after the ramp (drawn
    /// per run from its own stream), so that its phase at the 0.8 and 0.1 v_a0 crossings varies
    /// from run to run as on a real vehicle; false: it starts at the end of the ramp.
    bool absRippleRandomOnset = true;
    /// Yaw rate during braking, scaled by the ramp, until the stop. Per run the magnitude is
    /// multiplied by U(1 - yawSpread, 1 + yawSpread) and, with randomSigns, a random sign.
    double brakeYawRateDegS = 0.8;
    double yawSpread = 0.5;
    double slipAngleDeg = 0.3; ///< course - heading during braking (scaled by the ramp)
    double preYawRateDegS = 0.05; ///< residual yaw rate while coasting/accelerating
    bool randomSigns = true; ///< random sign per run for yaw rates and slip
    double gradePercent = 0.5; ///< longitudinal grade: dUp/ds = grade / 100
    double standstillS = 2.0; ///< recorded after each stop
    double reaccelMps2 = 2.5; ///< acceleration between runs
    double initialHeadingDeg = 37.0;
    double startEastM = -120.0, startNorthM = 80.0, startUpM = -1.2; ///< ENU at the first epoch
    /// Main antenna position from the vehicle centre (GB/T 44415 6.2.3), m, forward and left.
    /// The truth is the vehicle centre's; the epochs are the antenna's: its position turned with
    /// the body yaw, its velocity with the yaw rate (v + omega x r).
    double antennaForwardM = 0.0, antennaLeftM = 0.0;
    double sigmaHorizM = 0.008; ///< per ENU axis
    double sigmaVertM = 0.015;
    double sigmaSpeedMps = 0.02; ///< along-track and cross-track velocity noise
    double sigmaHeadingDeg = 0.08;
    /// Time-correlated noise on top of the white part: a first-order Gauss-Markov process per
    /// channel (x_k = rho x_(k-1) + sqrt(1 - rho^2) sigma w, rho = exp(-dt / tau)), the RTK
    /// multipath and atmosphere that drift over seconds. Standard deviations; 0 = none.
    double gmSigmaHorizM = 0.0; ///< per ENU axis
    double gmSigmaVertM = 0.0;
    double gmSigmaSpeedMps = 0.0;
    double gmSigmaHeadingDeg = 0.0;
    double gmTauS = 2.0;
    /// true: heading = body yaw + noise (dual antenna); false: course over ground from the noisy
    /// velocity vector, NaN below cogMinSpeedMps.
    bool dualAntennaHeading = true;
    double cogMinSpeedMps = 0.5;
    int satellites = 24;
    float correctionAgeS = 1.0f;
    quint64 seed = 1;
    GeodeticOrigin origin { 30.5, 114.3, 25.0 }; ///< base station, for the geodetic output
    /// Absolute GPS time of the first epoch (week 2400, TOW 200000 s). Pedal times get a random
    /// sub-epoch phase so they never fall on the epoch grid.
    double startGpsTimeS = 2400.0 * 604800.0 + 200000.0;
    /// Truth integration step; positions use 5-point Gauss-Legendre per step (speed, distance,
    /// heading are closed form).
    double truthStepS = 1e-3;

    // Fault injection.
    std::vector<SimWindow> floatWindows; ///< fixQuality 5, noise x floatSigmaScale
    double floatSigmaScale = 10.0;
    std::vector<SimWindow> dropoutWindows; ///< no epochs at all (a gap)
    std::vector<int> missingPedalRuns; ///< runs whose EventMark is not written
};

/// Continuous state of the simulated vehicle at one instant.
struct TruthState {
    double eastM = kNaN, northM = kNaN, upM = kNaN; ///< main antenna, ENU about the origin
    double speedMps = kNaN; ///< horizontal speed
    double decelMps2 = kNaN; ///< longitudinal deceleration (positive when slowing)
    double distanceM = kNaN; ///< horizontal path length since the session start
    double headingDeg = kNaN; ///< body yaw, unwrapped (may leave [0, 360))
    double courseDeg = kNaN; ///< direction of motion, unwrapped
    double yawRateDegS = kNaN;
};

/// The continuous truth of a whole session (piecewise closed-form speed/heading, integrated
/// position). Immutable and shared by the RunTruth objects.
class TruthTrajectory
{
public:
    /// One phase of the motion with closed-form speed and heading; u = t - t0.
    struct Piece {
        enum class Kind : quint8 { Constant, Ramp, Full } kind = Kind::Constant;
        double t0 = 0, t1 = 0; ///< session-relative seconds
        double v0 = 0, s0 = 0, psi0Deg = 0;
        double c = 0; ///< Constant: decel; Ramp: decel at start
        double full = 0; ///< Ramp/Full: full decel
        double rise = 1; ///< Ramp: duration T
        RampShape shape = RampShape::RaisedCosine;
        double ripple = 0, omega = 0; ///< Full
        double rippleDelay = 0; ///< Full: the modulation starts at t0 + rippleDelay
        double preYawDegS = 0, brakeYawDegS = 0, slipDeg = 0;
        double e0 = 0, n0 = 0; ///< position at t0
        std::vector<double> nodesE, nodesN; ///< cumulative position at t0 + k h
        double h = 0;
    };

    TruthTrajectory(std::vector<Piece> pieces, double startGpsTimeS, double upAtStartM,
        double gradePercent, double stepS);

    /// State at session-relative time (clamped to the trajectory span).
    TruthState stateAtRelative(double tRelS) const;
    /// State at absolute GPS time.
    TruthState stateAt(double gpsTimeS) const { return stateAtRelative(gpsTimeS - m_startGpsS); }
    double startGpsTimeS() const { return m_startGpsS; }
    double endRelativeS() const { return m_pieces.empty() ? 0.0 : m_pieces.back().t1; }
    const std::vector<Piece> &pieces() const { return m_pieces; }

private:
    const Piece &pieceAt(double t) const;
    void integratePositions();

    std::vector<Piece> m_pieces;
    double m_startGpsS = 0;
    double m_up0M = 0;
    double m_grade = 0;
    double m_stepS = 1e-3;
};

/// Ground truth of one braking run, on the same absolute GPS timeline as the epochs.
struct RunTruth {
    double pedalTimeS = kNaN; ///< t_a0, absolute GPS s (double: ~0.24 us resolution at 1.45e9 s)
    /// t_a0 and the stop in session-relative seconds (exact; use with stateAtRelative()).
    double pedalRelativeS = kNaN, stopRelativeS = kNaN;
    double vA0Mps = kNaN; ///< true speed at t_a0
    double eastA0M = kNaN, northA0M = kNaN, upA0M = kNaN;
    double decelStartTimeS = kNaN; ///< t_a0 + dead time
    double rampEndTimeS = kNaN; ///< decel reaches full (may be after the stop)
    double fullDecelMps2 = kNaN; ///< the run's drawn full decel
    double stopTimeS = kNaN; ///< true standstill time
    double eastStopM = kNaN, northStopM = kNaN, upStopM = kNaN;
    /// True 3-D path length pedal -> standstill (horizontal length x sqrt(1 + grade^2)).
    double brakingDistanceM = kNaN;
    double horizontalDistanceM = kNaN;
    /// (vb^2 - ve^2) / (2 (se - sb)), vb = 0.8 vA0, ve = 0.1 vA0 at their exact crossings, with
    /// the horizontal path length (consistent with the horizontal receiver speed; the 3-D length
    /// differs by sqrt(1 + grade^2), 12 ppm at 0.5 %).
    double mfddMps2 = kNaN;
    double vbTimeS = kNaN, veTimeS = kNaN; ///< crossing times of 0.8 and 0.1 vA0
    double sbM = kNaN, seM = kNaN; ///< horizontal distance pedal -> those crossings
    double headingA0Deg = kNaN, headingStopDeg = kNaN; ///< body yaw, wrapped to [0, 360)
    double yawDeg = kNaN; ///< formula (9), signed, clockwise positive
    /// Total least-squares line through the true horizontal positions in [t_a0 - 1.5 s, t_a0]
    /// (1 ms grid): centroid and unit direction, oriented along the travel.
    double baselineE = kNaN, baselineN = kNaN, baselineDirE = kNaN, baselineDirN = kNaN;
    double stopOffsetM = kNaN; ///< |distance| of the true stop position from the baseline
    double stopOffsetSignedM = kNaN; ///< the same, positive left of the travel direction
    double lateralDeviationM = kNaN; ///< max |distance| of the true path pedal -> stop (1 ms grid)
    std::shared_ptr<const TruthTrajectory> trajectory;

    /// First time after t_a0 the TRUE deceleration reaches thresholdMps2, minus t_a0 (root found
    /// to 1e-9 s after a 0.1 ms scan), NaN if it never does before the stop.
    double coordinationTimeS(double thresholdMps2) const;
    /// Formula (10) on the truth: d + W/2 cos|yaw| + L/2 sin|yaw| - Wx/2, d = stopOffsetM.
    double laneDepartureM(double vehicleWidthM, double vehicleLengthM, double laneWidthM) const;
};

/// A simulated recording and the truth of each of its runs.
struct SimulatedSession {
    RecordedRun run;
    std::vector<RunTruth> truths;
    std::shared_ptr<const TruthTrajectory> trajectory;
    double endTimeS = kNaN; ///< absolute GPS time of the end of the truth (last epoch <= this)
};

/// Simulates config.runs braking runs. Deterministic for a given config (including the seed).
SimulatedSession simulate(const SimConfig &config);

/// Wraps an angle to [0, 360).
double wrapDeg360(double deg);

/// Formula (9): psiD - psiA0 brought into (-180, 180].
double yawFormula9Deg(double psiA0Deg, double psiDDeg);

} // namespace brakelab::core::sim
