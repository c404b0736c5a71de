// SPDX-License-Identifier: GPL-3.0-or-later
// Measurement uncertainty of the clause 7 figures (docs/uncertainty.md): the evaluation of one
// run as a composition of the model's steps, the law of propagation (JJF 1059.1-2012 / GUM 5.1,
// 5.2) or the Monte Carlo method (JJF 1059.2-2012 / GUM-S1 7) on the same model, and the keys
// of the figures, the inputs and the methods. Which file holds which step: docs/uncertainty.md.
#include "core/analysis/uncertainty.h"
#include "core/analysis/uncertainty_internal.h"

#include "core/analysis/brake_analysis.h"

#include <cmath>
#include <numbers>

namespace brakelab::core {

using namespace uncertainty_internal;

namespace {

constexpr double kPreMarginS = 1.2;  // channels copied before the steady window (filter run-in)
constexpr double kPostMarginS = 1.6; // after the stop: 1 s standstill heading + filter run-out

/// The channels around the run that its uncertainty reads, copied and processed again on
/// their own: the filter's ends lie kPreMarginS / kPostMarginS away from every epoch the
/// formulas read.
CopyRange copyRange(const Channels &c, const RunFigures &fg, std::size_t spanStart,
                    std::size_t spanEnd)
{
    std::size_t from = fg.window.w0, to = fg.pathEnd + 1;
    while (from > spanStart && c.t[fg.window.w0] - c.t[from - 1] <= kPreMarginS)
        --from;
    while (to < spanEnd && c.t[to] - c.t[fg.pathEnd] <= kPostMarginS)
        ++to;
    return {from, to};
}

/// The linear model of the run (docs U4-U6): the receiver noise, the systematic inputs, the
/// processing and the discretisation, in the order of the budgets.
LinearModel linearModel(const RunContext &r, const NoiseModel &noise)
{
    LinearModel model;
    const std::array<QVector, 3> driftSens = addNoiseComponents(r, noise, model.comps);
    addSystematicComponents(r, driftSens, model.comps);
    addProcessingComponents(r, noise, model);
    return model;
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

double normalCdf(double x)
{
    return 0.5 * std::erfc(-x / std::numbers::sqrt2);
}

RunUncertainty evaluateRunUncertainty(const RawChannels &raw, const Channels &c,
                                      std::size_t spanStart, std::size_t spanEnd,
                                      const clause7::RunFigures &figures,
                                      const BrakeRunResult &run, const TestConditions &cond,
                                      double nominalDtS, const UncertaintyOptions &opt)
{
    RunUncertainty out;
    out.method = opt.method;
    if (opt.method == UncertaintyMethod::None)
        return out;
    // The run on the whole log, and the receiver's noise (U3).
    RunContext r{raw, c, cond, opt, run.index, run.pedalTimeS, nominalDtS, {}, {}, {}, {}, {}};
    r.fg = figures;
    if (!r.fg.window.inside || r.fg.window.count < 2)
        return out;
    out.noise = opt.budget.noiseFromData && opt.logNoise
        ? *opt.logNoise
        : estimateNoise(raw, c, r.fg, spanEnd, opt.budget);
    // The channels around the run as the evaluation processed them, and the run's quantities.
    r.range = copyRange(c, r.fg, spanStart, spanEnd);
    copyFromLog(raw, c, r.range, r.base);
    r.fb = clause7::evaluateFigures(r.base.ch, r.base.span, r.tA0, cond);
    if (!r.fb.window.inside)
        return out;
    r.q = quantities(r.fg, c);

    // The linear model (U4-U6) and every figure's u, budget and interval from it; then the GUM's
    // probabilities and last stage (U8, U9) or the Monte Carlo's intervals (U7).
    const LinearModel model = linearModel(r, out.noise);
    const LinearFigures lin = linearFigures(r, model.comps, out);
    const Limits limits = limitsOf(run);
    if (opt.method == UncertaintyMethod::Gum)
        gumConformance(r, model.comps, lin, limits, out);
    else
        monteCarlo(r, model, out.noise, lin.y, limits, out);
    return out;
}

} // namespace brakelab::core
