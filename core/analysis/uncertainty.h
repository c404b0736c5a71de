// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Measurement uncertainty of every clause 7 figure (JJF 1059.1-2012 / GUM; JJF 1059.2-2012 /
// GUM Supplement 1) and the decision rule of every verdict (ILAC-G8:09/2019, CNAS-GL015). The
// model, its inputs and every choice are written down in docs/uncertainty.md.

#include "core/model/gnss_epoch.h"
#include "core/result.h"

#include <QJsonObject>
#include <QString>

#include <array>
#include <functional>
#include <optional>
#include <vector>

namespace brakelab::core {

namespace clause7 {
struct RunFigures;
}

struct BrakeRunResult;
struct TestConditions;
struct RawChannels;
struct Channels;

enum class UncertaintyMethod {
    None,       ///< no uncertainty evaluated
    Gum,        ///< law of propagation (JJF 1059.1), the default
    MonteCarlo, ///< Monte Carlo (JJF 1059.2 / GUM-S1), adaptive number of trials (7.9)
};

/// ILAC-G8:09/2019 4.2: simple acceptance (w = 0, shared risk) or a guard band w = U.
enum class DecisionRule { Simple, Guarded };

/// The type B inputs (the receiver's calibration certificate; defaults GB/T 44415 Table 1 and
/// 5.4.2.3) and the noise of the run: BUDGET.json (docs/cli.md). SI inside. A value of 0
/// removes that input.
struct UncertaintyBudget {
    double speedMpeMps = 0.25 / 3.6;  ///< Table 1: +-0.25 km/h
    double positionMpeM = 0.025;      ///< Table 1: +-25 mm
    double headingMpeDeg = 0.3;       ///< Table 1: +-0.3 deg
    double timeMpeS = 1e-6;           ///< Table 1: +-1 us
    double pedalDelayMinS = 0.0;      ///< 5.4.2.3: the switch delay lies in [min, max]
    double pedalDelayMaxS = 0.005;
    /// true: the receiver's noise is estimated from the run itself ("noise": "from_data");
    /// false: white per-epoch standard deviations below.
    bool noiseFromData = true;
    double noisePositionM = 0.0;   ///< horizontal, per axis
    double noiseUpM = 0.0;
    double noiseSpeedMps = 0.0;
    double noiseHeadingDeg = 0.0;

    /// BUDGET.json: every key optional (the default above), unknown keys an error.
    static Result<UncertaintyBudget> fromJson(const QByteArray &json);
    static Result<UncertaintyBudget> fromJsonObject(const QJsonObject &o);
    /// The budget in BUDGET.json's form and units (km/h, m, deg, s).
    QJsonObject toJson() const;
    bool operator==(const UncertaintyBudget &) const = default;
};

/// The receiver noise the evaluation used: white per epoch, plus a random-walk part whose
/// variance grows by `drift` per second (from the standstill after the stop).
struct NoiseModel {
    double positionM = 0.0, upM = 0.0, speedMps = 0.0, headingDeg = 0.0; ///< white, 1 sigma
    double positionDriftM2PerS = 0.0, upDriftM2PerS = 0.0, headingDriftDeg2PerS = 0.0;
    bool fromData = false;
    bool standstillUsed = false; ///< the drift could be estimated (a standstill was recorded)
};

/// The uncertainty model's version (docs/uncertainty.md): 1 as first issued; 2 moves t_r's
/// interval by the processing's shift of the crossing (U6); 3 gives d's and the lateral
/// deviation's interval of the last stage in closed form instead of sampling it (U8). A session, an archived test and a
/// record keep theirs (settings.uncertainty.model, absent = 1), so that they evaluate again to
/// the figures they were issued with.
inline constexpr int kUncertaintyModel = 3;

/// How the uncertainty is evaluated (TestConditions::uncertainty).
struct UncertaintyOptions {
    UncertaintyMethod method = UncertaintyMethod::Gum;
    int model = kUncertaintyModel;
    UncertaintyBudget budget;
    /// The budget was given (`--budget`, a budget of the settings other than the defaults): the
    /// certificates of the register do not replace its maximum errors.
    bool budgetGiven = false;
    DecisionRule rule = DecisionRule::Simple;
    /// Monte Carlo trials: 0 = adaptive (GUM-S1 7.9, blocks of 10 000, at least two), else this
    /// fixed number.
    qint64 trials = 0;
    quint64 seed = 1; ///< Monte Carlo is deterministic for a given seed, whatever the threads
    /// Progress of a Monte Carlo evaluation in [0, 1]; return false to cancel. Called from
    /// worker threads, serialised.
    std::function<bool(double)> progress;
    /// The receiver noise of the whole log (estimateLogNoise), used for each of its runs when the
    /// budget takes the noise from the data; unset: each run's own data.
    std::optional<NoiseModel> logNoise;

    /// No uncertainty evaluated.
    static UncertaintyOptions none()
    {
        UncertaintyOptions o;
        o.method = UncertaintyMethod::None;
        return o;
    }
};

/// The figures with an uncertainty, in the order of the JSON keys of docs/cli.md.
enum class UncertainFigure {
    InitialSpeed,     ///< v_a0_kmh
    BrakingDistance,  ///< braking_distance_m
    Mfdd,             ///< mfdd_ms2
    CoordinationTime, ///< coordination_time_s
    CorrectedDistance,///< corrected_distance_m
    Yaw,              ///< yaw_deg
    StopOffset,       ///< stop_offset_m
    LateralDeviation, ///< lateral_deviation_m
    LaneDeparture,    ///< lane_departure_m
};
inline constexpr int kUncertainFigureCount = 9;
/// The figure's key as `analyze --json` prints it ("v_a0_kmh", ...).
const char *uncertainFigureKey(UncertainFigure f);
/// The figure's value in a run result, SI.
double uncertainFigureValue(const BrakeRunResult &r, UncertainFigure f);
/// SI to the printed unit of the figure (3.6 for v_a0, 1 otherwise).
double uncertainFigureScale(UncertainFigure f);

/// One input's contribution to a figure's standard uncertainty, SI (figure units).
struct BudgetContribution {
    QString input; ///< "pedal_delay", "speed_mpe", "position_noise", ... (docs/uncertainty.md)
    double u = 0.0;
};

/// The uncertainty of one figure, SI.
struct FigureUncertainty {
    double u = kNaN;    ///< combined standard uncertainty
    double U = kNaN;    ///< expanded uncertainty (k = 2); with an asymmetric interval the larger
                        ///< distance from the value to an end
    double low = kNaN, high = kNaN; ///< coverage interval, about 95 %
    bool monteCarlo = false; ///< the interval is a Monte Carlo one (full, or of the last stage)
    std::vector<BudgetContribution> budget; ///< largest first
};

/// The uncertainty of one run.
struct RunUncertainty {
    UncertaintyMethod method = UncertaintyMethod::None;
    double k = 2.0;
    qint64 trials = 0; ///< Monte Carlo trials made (0 for GUM)
    bool converged = true; ///< adaptive Monte Carlo reached its numerical tolerance
    bool cancelled = false;
    std::array<FigureUncertainty, kUncertainFigureCount> figures;
    NoiseModel noise;
    /// Probability that the vehicle conforms, per verdict id ("braking", "distance", ...).
    std::vector<std::pair<QString, double>> conformance;
};

/// The names of the inputs, in the order the budgets list them when equal.
const std::vector<QString> &uncertaintyInputNames();

/// Evaluates the uncertainty of one run (its figures already computed on `c`, the processed
/// channels of the whole log, from `raw`: `figures` is evaluateFigures of the span, the run's
/// pedal time and `cond`). Thread-safe: no shared state.
RunUncertainty evaluateRunUncertainty(const RawChannels &raw, const Channels &c,
                                      std::size_t spanStart, std::size_t spanEnd,
                                      const clause7::RunFigures &figures,
                                      const BrakeRunResult &run, const TestConditions &cond,
                                      double nominalDtS, const UncertaintyOptions &options);

/// The receiver noise from every run of a log (docs/uncertainty.md U3): the steady windows'
/// residuals and the standstills' variograms pooled over the runs (one receiver, one session),
/// so that the slowly varying part is estimated from all the standstills, not from one. `spans`
/// are the channels the runs were evaluated on and `figures` their figures there.
NoiseModel estimateLogNoise(const RawChannels &raw, const Channels &c,
                            const std::vector<std::pair<std::size_t, std::size_t>> &spans,
                            const std::vector<const clause7::RunFigures *> &figures);

/// Judges the verdicts of a run again with the decision rule and the run's uncertainty: every
/// verdict gets its rule and its probability of conformance; with the guard band a verdict is
/// pass or fail only when the whole interval is on one side of the limit, otherwise
/// conditional pass / conditional fail (ILAC-G8 4.2.2). The overall status follows.
void applyDecisionRule(BrakeRunResult &run, DecisionRule rule);

/// Standard normal distribution function.
double normalCdf(double x);

} // namespace brakelab::core
