// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// What the files of the uncertainty evaluation share (docs/uncertainty.md, "Which file holds
// which section"): the model's intermediate quantities, the copy of the channels around a run,
// the linear model's inputs and the steps the driver evaluateRunUncertainty composes. Not an API:
// core/analysis/uncertainty.h is.

#include "core/analysis/channels.h"
#include "core/analysis/clause7.h"
#include "core/analysis/uncertainty.h"

#include <Eigen/Dense>

#include <array>
#include <cstdint>
#include <numbers>
#include <vector>

namespace brakelab::core::uncertainty_internal {

using clause7::RunFigures;
using clause7::RunSpan;
using clause7::SampleGradient;

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kSqrt3 = 1.7320508075688772;
constexpr double kSqrt12 = 3.4641016151377544;

// ---- U1 The model (uncertainty_model.cpp) --------------------------------------------------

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

/// The intermediate quantities of a run's figures (on the channels `c` they were evaluated on).
QVector quantities(const RunFigures &f, const Channels &c);
/// The run's final figures from the intermediate quantities (formulas (8) and (10)), SI, in the
/// order of UncertainFigure.
std::array<double, kUncertainFigureCount> finalFigures(const QVector &q, const RunFigures &f);
/// The Jacobian rows of the final figures in the intermediate quantities at q (formulas (8) and
/// (10) differentiated), in the order of UncertainFigure.
std::array<QVector, kUncertainFigureCount> jacobians(const QVector &q, const RunFigures &f);
/// The unit vector of quantity i.
QVector unitQuantity(Q i);

/// Raw and processed channels of the epochs [from, to) of the log, writable, with the run span
/// in local indices.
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

/// The epochs [from, to) of the log that a run's uncertainty reads: the run with margins for the
/// filter's ends.
struct CopyRange {
    std::size_t from = 0, to = 0;
};
/// The raw channels [from, to) of src.
void makeRawCopy(const RawChannels &src, std::size_t from, std::size_t to, RawChannels &dst);
/// The epochs [from, to) of the whole log's channels, raw and processed, copied as they are (the
/// linear model reads the processed samples of the evaluation itself).
void copyFromLog(const RawChannels &raw, const Channels &c, CopyRange range, RunCopy &out);
/// How the evaluation processed the log.
ProcessOptions processOptions(const TestConditions &cond, double nominalDtS);

/// What every step of one run's evaluation reads: the log, the run's figures on it, the copy of
/// the channels around the run and its figures there.
struct RunContext {
    const RawChannels &raw;
    const Channels &c;
    const TestConditions &cond;
    const UncertaintyOptions &opt;
    int runIndex = 0;
    double tA0 = kNaN;
    double nominalDtS = kNaN;
    RunFigures fg;     ///< the run's figures on the whole log (what the result reports)
    CopyRange range;   ///< the epochs copied
    RunCopy base;      ///< the evaluation's own processed samples around the run
    RunFigures fb;     ///< the run's figures on `base`
    QVector q;         ///< the intermediate quantities of fg
};

// ---- U3 The receiver's noise (uncertainty_noise.cpp) ----------------------------------------

/// The receiver noise of one run: from its own data (U3) or the budget's white noise.
NoiseModel estimateNoise(const RawChannels &raw, const Channels &c, const RunFigures &f,
                         std::size_t spanEnd, const UncertaintyBudget &budget);

// ---- U4-U6 The linear model (uncertainty_gum.cpp, uncertainty_processing.cpp) --------------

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


/// The linear model of one run: every independent input's effect on the intermediate
/// quantities, and the processing's and the discretisation's rows that the Monte Carlo draws
/// again.
struct LinearModel {
    std::vector<Component> comps;
    QVector processing = QVector::Zero(), discretisation = QVector::Zero();
    double trProcessingShift = 0.0;     ///< coordinationProcessingShift of the run (U6)
    double trProcessingHalfWidth = 0.0; ///< t_r's processing row, rectangular half-width
};

/// U4: the receiver noise's covariances of the quantities (analytic gradients carried back to
/// the recorded samples), one normal component per noise input; returns the position drifts'
/// sensitivities (along, across, up) for U5, from the same gradients.
std::array<QVector, 3> addNoiseComponents(const RunContext &r, const NoiseModel &noise,
                                          std::vector<Component> &comps);
/// U5: the systematic inputs, rectangular, by secants on the processed copy.
void addSystematicComponents(const RunContext &r, const std::array<QVector, 3> &driftSens,
                             std::vector<Component> &comps);
/// U6: the processing's own effect and the epoch discretisation (uncertainty_processing.cpp).
void addProcessingComponents(const RunContext &r, const NoiseModel &noise, LinearModel &model);

/// The figures of the linear model: the values, their Jacobians and the uncorrected mean
/// effects' shifts of the intervals.
struct LinearFigures {
    std::array<double, kUncertainFigureCount> y{};
    std::array<QVector, kUncertainFigureCount> jac;
    std::array<double, kUncertainFigureCount> shifts{};
};
/// U4, U7: every figure's u, budget and coverage interval from the linear model.
LinearFigures linearFigures(const RunContext &r, const std::vector<Component> &comps,
                            RunUncertainty &out);

/// Half-width U with P(|N(0, sigma^2) + U(-a, a)| <= U) = p.
double coverageHalfWidth(double sigma, double a, double p);
/// P(Z1 <= h, Z2 <= k) for a standard bivariate normal with correlation rho.
double bivariateNormalCdf(double h, double k, double rho);

/// The limits of the run's verdicts, SI (NaN without a preset).
struct Limits {
    double distance = kNaN, mfdd = kNaN, tr = kNaN;
};
Limits limitsOf(const BrakeRunResult &r);

/// U9: the GUM's probabilities of conformance, the last stage where it is not linear (U8).
void gumConformance(const RunContext &r, const std::vector<Component> &comps,
                    const LinearFigures &lin, const Limits &limits, RunUncertainty &out);

// ---- U8 The last stage (uncertainty_last_stage.cpp) -----------------------------------------

/// Samples of the last-stage Monte Carlo of d, the lateral deviation, delta d and the verdict
/// probabilities (docs/uncertainty.md U7): twice GUM-S1's minimum of 100 / (1 - p) for p = 0.95.
constexpr int kStageSamples = 4000;

/// Whether the last stage is not linear for this run: |X|, |Lat| or formula (10)'s |yaw| may
/// reach zero, or the lateral deviation's max(|Lat|, |X|) may change its argument.
bool lastStageNonLinear(const RunContext &r, const std::vector<Component> &comps);
/// d, the lateral deviation and delta d (figures 6-8) of the non-linear last stage, in closed
/// form or by sampling the linear model; `pLane` gets delta d's probability of conformance
/// where it is sampled.
void evaluateLastStage(const RunContext &r, const std::vector<Component> &comps,
                       const std::array<double, kUncertainFigureCount> &y, RunUncertainty &out,
                       double &pLane);

// ---- U7 Monte Carlo (uncertainty_monte_carlo.cpp) -------------------------------------------

/// A figure's u and probabilistically symmetric 95 % interval from samples of it (U7, U8); U
/// is the larger distance from the value to an end. Nothing for a figure not evaluated.
void fromSamples(FigureUncertainty &fu, std::vector<double> &&v, double value);

/// The Monte Carlo evaluation of the run (JJF 1059.2 / GUM-S1): every figure's interval and
/// the probabilities of conformance from the trials; out.cancelled when the progress said so.
void monteCarlo(const RunContext &r, const LinearModel &model, const NoiseModel &noise,
                const std::array<double, kUncertainFigureCount> &y, const Limits &limits,
                RunUncertainty &out);

} // namespace brakelab::core::uncertainty_internal
