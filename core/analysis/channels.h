// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The evaluation channels of a log: the usable epochs as plain arrays (raw, as the receiver
// printed them) and the processed channels the clause 7 formulas read (ISO 15037-2 4.3.5
// filtering, docs/processing.md; the vehicle centre instead of the antenna, GB/T 44415 6.2.3).
// Split in two steps so that the uncertainty evaluation can perturb the raw arrays of one run and
// process them again exactly as the evaluation does (core/analysis/uncertainty.h).

#include "core/analysis/run_result.h"
#include "core/model/recorded_run.h"
#include "core/result.h"

#include <span>
#include <vector>

namespace brakelab::core {

/// The usable epochs of a log (time, position and speed present, time strictly increasing), SI.
struct RawChannels {
    std::vector<int> epoch; ///< index into RecordedRun::epochs
    std::vector<double> t, e, n, u, v, psi; ///< psi in [0, 360), NaN when unknown
    std::vector<HeadingSource> psiSource;
    std::vector<qint8> fix; ///< GGA quality code
    std::size_t size() const { return t.size(); }
};

/// Selects the usable epochs; one warning counts the rejected ones.
RawChannels selectEpochs(const RecordedRun &log, std::vector<Warning> &warnings);

/// How raw channels are processed.
struct ProcessOptions {
    FilterMode filter = FilterMode::Iso15037;
    double nominalDtS = 0.01;
    double antennaForwardM = 0.0; ///< main antenna ahead of the vehicle centre (6.2.3)
    double antennaLeftM = 0.0;    ///< main antenna left of the vehicle centre
};

/// The processed channels over raw epochs [from, to). The raw channels are views of the
/// RawChannels they were made from, which must outlive this object; the processed ones share one
/// storage block. Movable, not copyable.
struct Channels {
    using Channel = std::span<double>;
    using RawChannel = std::span<const double>;
    std::vector<double> storage;
    RawChannel t;                   ///< GPS time
    RawChannel rawE, rawN, rawU, rawV; ///< as recorded (the antenna's)
    Channel e, n, u, v, psi; ///< processed; e/n of the vehicle centre; psi unwrapped, NaN unknown
    Channel rawPsi;          ///< recorded heading, unwrapped
    Channel fv;              ///< filtered speed, in both modes: t_r needs it (7.4)
    Channel decel;           ///< -dv/dt of the filtered speed
    std::vector<int> block;  ///< gap-free block number
    std::span<const int> epoch; ///< index into RecordedRun::epochs
    std::span<const HeadingSource> psiSource;
    std::span<const qint8> fix;
    /// The lever arm was applied to the positions (an antenna position other than 0,0 was given).
    bool leverArmApplied = false;
    /// Some block had no heading at all: its positions stay the antenna's.
    bool leverArmMissingHeading = false;

    Channels() = default;
    Channels(Channels &&) = default;
    Channels &operator=(Channels &&) = default;
    Channels(const Channels &) = delete;
    Channels &operator=(const Channels &) = delete;

    std::size_t size() const { return t.size(); }
};

/// Processes raw epochs [from, to) into `out` (ISO 15037-2 4.3.5 filter per gap-free block,
/// vertical at 1 Hz, deceleration, lever arm). `out` is reused: no allocation when it is large
/// enough.
void processChannels(const RawChannels &raw, std::size_t from, std::size_t to,
                     const ProcessOptions &options, Channels &out);

/// Median of a copy of v; NaN when empty.
double medianOf(std::vector<double> v);

} // namespace brakelab::core
