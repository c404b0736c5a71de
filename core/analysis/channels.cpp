// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/analysis/channels.h"

#include "core/analysis/zero_phase_filter.h"
#include "core/memory_advice.h"
#include "core/parallel.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace brakelab::core {

namespace {

constexpr double kGapFactor = 1.5;        // an interval > 1.5 nominal periods is a gap
constexpr double kVerticalCutoffHz = 1.0; // docs/processing.md P2
constexpr double kDegToRad = std::numbers::pi / 180.0;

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

/// GB/T 44415 6.2.3 puts the main antenna at the vehicle centre. With the antenna at (X forward,
/// Y left) of the centre, the centre is the antenna position minus the lever arm turned with the
/// heading psi (clockwise from north): forward = (sin psi, cos psi), left = (-cos psi, sin psi)
/// in east/north. Where an epoch has no heading the nearest heading of the block stands in; a
/// block without any heading keeps the antenna positions (returns false).
bool applyLeverArm(Channels &c, std::size_t b0, std::size_t b1, double x, double y)
{
    std::size_t firstFinite = b1;
    for (std::size_t k = b0; k < b1; ++k)
        if (std::isfinite(c.psi[k])) {
            firstFinite = k;
            break;
        }
    if (firstFinite == b1)
        return false;
    double held = c.psi[firstFinite];
    for (std::size_t k = b0; k < b1; ++k) {
        if (std::isfinite(c.psi[k]))
            held = c.psi[k];
        const double r = held * kDegToRad;
        const double s = std::sin(r), co = std::cos(r);
        c.e[k] -= x * s - y * co;
        c.n[k] -= x * co + y * s;
    }
    return true;
}

} // namespace

double medianOf(std::vector<double> v)
{
    if (v.empty())
        return kNaN;
    const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
    std::nth_element(v.begin(), mid, v.end());
    return *mid;
}

RawChannels selectEpochs(const RecordedRun &log, std::vector<Warning> &warnings)
{
    RawChannels raw;
    const std::size_t total = log.epochs.size();
    double lastTime = -std::numeric_limits<double>::infinity();
    qint64 skipped = 0;
    qint64 firstSkippedLine = -1;
    std::size_t usable = 0;
    for (const GnssEpoch &ep : log.epochs)
        usable += std::isfinite(ep.timeS) && ep.hasPosition() && std::isfinite(ep.speedMps);
    for (std::vector<double> *v : {&raw.t, &raw.e, &raw.n, &raw.u, &raw.v, &raw.psi}) {
        v->reserve(usable);
        adviseHugePages(v->data(), v->capacity() * sizeof(double));
    }
    raw.epoch.reserve(usable);
    raw.psiSource.reserve(usable);
    raw.fix.reserve(usable);
    for (std::size_t i = 0; i < total; ++i) {
        const GnssEpoch &ep = log.epochs[i];
        if (!std::isfinite(ep.timeS) || !ep.hasPosition() || !std::isfinite(ep.speedMps)
            || ep.timeS <= lastTime) {
            // Without time, position or speed, or a duplicate or backwards time: readers report
            // these; the evaluation never uses dt <= 0.
            if (skipped++ == 0)
                firstSkippedLine = ep.sourceLine;
            continue;
        }
        raw.epoch.push_back(int(i));
        raw.t.push_back(ep.timeS);
        raw.e.push_back(ep.eastM);
        raw.n.push_back(ep.northM);
        raw.u.push_back(ep.upM);
        raw.v.push_back(ep.speedMps);
        raw.psi.push_back(ep.headingDeg);
        raw.psiSource.push_back(ep.headingSource);
        raw.fix.push_back(ep.fixQuality);
        lastTime = ep.timeS;
    }
    if (skipped > 0)
        warnings.push_back(Warning::coded(firstSkippedLine, -1, MessageCode::WarnEpochsSkipped,
                                          {QString::number(skipped)}));
    return raw;
}

void processChannels(const RawChannels &raw, std::size_t from, std::size_t to,
                     const ProcessOptions &options, Channels &c)
{
    const std::size_t n = to - from;
    auto view = [&](const std::vector<double> &v) { return Channels::RawChannel(v.data() + from, n); };
    c.t = view(raw.t);
    c.rawE = view(raw.e);
    c.rawN = view(raw.n);
    c.rawU = view(raw.u);
    c.rawV = view(raw.v);
    c.epoch = std::span<const int>(raw.epoch.data() + from, n);
    c.psiSource = std::span<const HeadingSource>(raw.psiSource.data() + from, n);
    c.fix = std::span<const qint8>(raw.fix.data() + from, n);

    Channels::Channel *own[] = {&c.e, &c.n, &c.u, &c.v, &c.psi, &c.rawPsi, &c.fv, &c.decel};
    constexpr std::size_t kOwn = std::size(own);
    if (c.storage.capacity() < n * kOwn) {
        // One block for all channels, on huge pages where offered: a one-hour log's channels
        // would otherwise cost some 10 000 page faults (core/memory_advice.h).
        std::vector<double>().swap(c.storage);
        c.storage.reserve(n * kOwn);
        adviseHugePages(c.storage.data(), c.storage.capacity() * sizeof(double));
    }
    c.storage.resize(n * kOwn);
    for (std::size_t k = 0; k < kOwn; ++k)
        *own[k] = Channels::Channel(c.storage.data() + k * n, n);
    std::copy(c.rawE.begin(), c.rawE.end(), c.e.begin());
    std::copy(c.rawN.begin(), c.rawN.end(), c.n.begin());
    std::copy(c.rawU.begin(), c.rawU.end(), c.u.begin());
    std::copy(c.rawV.begin(), c.rawV.end(), c.v.begin());
    std::copy(c.rawV.begin(), c.rawV.end(), c.fv.begin());
    const auto psiIn = view(raw.psi);
    std::copy(psiIn.begin(), psiIn.end(), c.psi.begin());
    std::copy(psiIn.begin(), psiIn.end(), c.rawPsi.begin());
    std::fill(c.decel.begin(), c.decel.end(), kNaN);

    const double nominalDt = options.nominalDtS;
    c.block.assign(n, 0);
    for (std::size_t i = 1; i < n; ++i)
        c.block[i] = c.block[i - 1] + ((c.t[i] - c.t[i - 1]) > kGapFactor * nominalDt ? 1 : 0);

    std::span<double> fv = c.fv;
    const ZeroPhaseFilter filter(1.0 / nominalDt);
    // The vertical channel gets a 1 Hz zero-phase low-pass instead (docs/processing.md P2).
    const ZeroPhaseFilter verticalFilter(1.0 / nominalDt, kVerticalCutoffHz);
    const bool iso = options.filter == FilterMode::Iso15037;
    const bool lever = options.antennaForwardM != 0.0 || options.antennaLeftM != 0.0;
    c.leverArmApplied = lever;
    c.leverArmMissingHeading = false;
    std::size_t b0 = 0;
    while (b0 < n) {
        std::size_t b1 = b0;
        while (b1 < n && c.block[b1] == c.block[b0])
            ++b1;
        unwrapInPlace(c.psi, b0, b1);
        unwrapInPlace(c.rawPsi, b0, b1);
        // The channels are independent: a long block (a one-hour log) filters them on all cores.
        const std::size_t channels = iso ? 5 : 1;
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
        parallelRanges(channels, b1 - b0 > 100'000 ? 1 : channels,
                       [&](std::size_t lo, std::size_t hi) {
                           for (std::size_t k = lo; k < hi; ++k)
                               filterChannel(k);
                       });
        if (lever
            && !applyLeverArm(c, b0, b1, options.antennaForwardM, options.antennaLeftM))
            c.leverArmMissingHeading = true;
        b0 = b1;
    }
    if (iso)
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
}

} // namespace brakelab::core
