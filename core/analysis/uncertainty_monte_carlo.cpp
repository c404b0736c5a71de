// SPDX-License-Identifier: GPL-3.0-or-later
// The Monte Carlo method (JJF 1059.2-2012 / GUM-S1 7; docs/uncertainty.md U7): every trial
// draws the receiver noise and the systematic inputs, processes its copy of the raw epochs
// around the run and evaluates clause 7 again; the adaptive number of trials of GUM-S1 7.9.
// Deterministic for a given seed whatever the number of threads.
#include "core/analysis/uncertainty_internal.h"
#include "core/analysis/uncertainty_rng.h"

#include "core/analysis/brake_analysis.h"
#include "core/analysis/sample_stats.h"
#include "core/parallel.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <numeric>

namespace brakelab::core::uncertainty_internal {

const Rng::Ziggurat Rng::s_ziggurat;

namespace {

using namespace clause7;

constexpr qint64 kMcBlock = 10000;   // GUM-S1 7.9.2: M = max(J, 10^4)
constexpr int kMcChunk = 500;        // trials per RNG stream (fixed: results independent of threads)
constexpr int kMcMaxBlocks = 60;     // 600 000 trials at most

using Trial = std::array<double, kUncertainFigureCount>; ///< the final figures of one trial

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

/// One trial's systematic inputs, rectangular over the budget's bounds (U5), in this order.
SystematicDraw drawSystematic(Rng &rng, const UncertaintyBudget &bu)
{
    SystematicDraw s;
    s.pedalS = rng.uniform(bu.pedalDelayMinS, bu.pedalDelayMaxS);
    s.timeS = rng.uniform(-bu.timeMpeS, bu.timeMpeS);
    s.speedMps = rng.uniform(-bu.speedMpeMps, bu.speedMpeMps);
    s.alongM = rng.uniform(-bu.positionMpeM, bu.positionMpeM);
    s.crossM = rng.uniform(-bu.positionMpeM, bu.positionMpeM);
    s.upM = rng.uniform(-bu.positionMpeM, bu.positionMpeM);
    s.headingDeg = rng.uniform(-bu.headingMpeDeg, bu.headingMpeDeg);
    return s;
}

/// `count` trials from the stream `seed`: the receiver noise (white and random walk) and the
/// systematic inputs drawn onto the raw epochs, processed and evaluated as the run was, plus the
/// processing's and the discretisation's rows.
void runTrials(const McContext &ctx, std::uint64_t seed, int count,
               std::vector<Trial> &out)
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
        const SystematicDraw s = drawSystematic(rng, bu);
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

void fromSamples(FigureUncertainty &fu, const std::vector<Trial> &samples,
                 int figure, double value)
{
    if (!std::isfinite(value))
        return;
    std::vector<double> v;
    v.reserve(samples.size());
    for (const auto &x : samples)
        v.push_back(x[std::size_t(figure)]);
    uncertainty_internal::fromSamples(fu, std::move(v), value);
}

/// Probabilities of conformance from samples of the final figures.
void conformanceFromSamples(const std::vector<Trial> &ys,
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

/// The channels around the run as the trials start from them: the raw epochs copied and
/// processed once unperturbed, so that each trial's figures enter as differences from them and
/// the filter's ends at the copy's edges cancel.
struct McBase {
    RunCopy copy;
    RunFigures figures;
};

void prepareBase(const RunContext &r, const ProcessOptions &po, McBase &b)
{
    RunCopy &mcBase = b.copy;
    mcBase.from = r.range.from;
    makeRawCopy(r.raw, r.range.from, r.range.to, mcBase.raw);
    processChannels(mcBase.raw, 0, mcBase.raw.size(), po, mcBase.ch);
    mcBase.span = {0, mcBase.raw.size()};
    b.figures = evaluateFigures(mcBase.ch, mcBase.span, r.tA0, r.cond);
}

/// Per figure, the mean, u, low and high of every block of trials so far (GUM-S1 7.9.4).
using BlockStats = std::vector<std::array<std::vector<double>, 4>>;

void addBlockStats(const std::vector<Trial> &blockValues, BlockStats &blockStats)
{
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
}

/// GUM-S1 7.9.4: stable when twice the standard deviation of each block average is within the
/// numerical tolerance delta = 1/2 10^l of u written with one significant digit (ndig = 1,
/// 7.9.2: U is printed with one significant digit at the record's resolution, docs U7).
bool blocksStable(const std::vector<Trial> &all, const BlockStats &blockStats)
{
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
    return stable;
}

/// One block of trials on all cores, in chunks of kMcChunk with their own streams, joined in
/// the chunks' order; the progress reported after every chunk (false: cancelled, nothing
/// returned).
struct BlockRunner {
    BlockRunner(const McContext &c, const UncertaintyOptions &o, int run, qint64 fixedTrials)
        : ctx(c), opt(o), runIndex(run), fixed(fixedTrials > 0),
          target(fixed ? fixedTrials : kMcBlock)
    {
    }
    const McContext &ctx;
    const UncertaintyOptions &opt;
    const int runIndex;
    const bool fixed;    ///< a fixed number of trials, else adaptive blocks of kMcBlock
    const qint64 target; ///< the trials of one block
    qint64 done = 0;
    std::mutex progressMutex;
    std::atomic<bool> cancel{false};

    bool run(int block, qint64 thisBlock, std::vector<Trial> &blockValues)
    {
        const int chunks = int((thisBlock + kMcChunk - 1) / kMcChunk);
        std::vector<std::vector<Trial>> parts(static_cast<std::size_t>(chunks));
        parallelItems(std::size_t(chunks), [&](std::size_t k) {
            if (cancel.load())
                return;
            const int count = int(std::min<qint64>(kMcChunk, thisBlock - qint64(k) * kMcChunk));
            parts[k].reserve(std::size_t(count));
            runTrials(ctx, mixSeed(opt.seed, quint64(runIndex), quint64(block), k), count, parts[k]);
            if (opt.progress) {
                const std::lock_guard lock(progressMutex);
                done += count;
                const double fraction = fixed ? double(done) / double(target)
                                              : std::min(0.99, double(block + 1) / 4.0);
                if (!opt.progress(fraction))
                    cancel.store(true);
            }
        });
        if (cancel.load())
            return false;
        for (auto &p : parts)
            blockValues.insert(blockValues.end(), p.begin(), p.end());
        return true;
    }
};

/// What every trial reads: the base copy, the estimate, the inputs' distributions.
McContext trialContext(const RunContext &r, const LinearModel &model, const NoiseModel &noise,
                       const McBase &mcBase)
{
    const RunFigures &fmc = mcBase.figures;
    McContext ctx;
    ctx.base = &mcBase.copy;
    ctx.baseFigures = &fmc;
    ctx.qBase = quantities(fmc, mcBase.copy.ch);
    ctx.qEstimate = r.q;
    ctx.estimate = &r.fg;
    ctx.cond = &r.cond;
    ctx.po = processOptions(r.cond, r.nominalDtS);
    ctx.noise = noise;
    ctx.budget = r.opt.budget;
    ctx.processing = model.processing;
    ctx.trProcessingShift = model.trProcessingShift;
    ctx.trProcessingHalfWidth = model.trProcessingHalfWidth;
    ctx.discretisation = model.discretisation;
    ctx.tA0 = r.tA0;
    const Channels &ch = mcBase.copy.ch;
    ctx.tStop = fmc.stopped ? ch.t[fmc.e0] : ch.t[ch.size() - 1];
    return ctx;
}

} // namespace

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

void monteCarlo(const RunContext &r, const LinearModel &model, const NoiseModel &noise,
                const std::array<double, kUncertainFigureCount> &y, const Limits &limits,
                RunUncertainty &out)
{
    const UncertaintyOptions &opt = r.opt;
    McBase mcBase;
    prepareBase(r, processOptions(r.cond, r.nominalDtS), mcBase);
    if (!mcBase.figures.window.inside)
        return;
    const McContext ctx = trialContext(r, model, noise, mcBase);
    // Blocks of kMcBlock trials until the figures are stable (GUM-S1 7.9), or the fixed number.
    std::vector<Trial> all;
    BlockStats blockStats(kUncertainFigureCount);
    BlockRunner runner(ctx, opt, r.runIndex, opt.trials);
    int block = 0;
    while (true) {
        std::vector<Trial> blockValues;
        if (!runner.run(block, runner.target, blockValues)) {
            out.cancelled = true;
            return;
        }
        addBlockStats(blockValues, blockStats);
        all.insert(all.end(), blockValues.begin(), blockValues.end());
        ++block;
        if (runner.fixed)
            break;
        if (block < 2)
            continue;
        if (blocksStable(all, blockStats))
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
}

} // namespace brakelab::core::uncertainty_internal
