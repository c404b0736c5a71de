// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/memory_advice.h"
#include "core/model/gnss_epoch.h"

#include <limits>
#include <deque>
#include <vector>

/// Merges the partial contents of several messages of one receiver epoch into one GnssEpoch.
///
/// A handler describes what one message says as an EpochPart (NaN / -1 = "not in this message")
/// and calls EpochAssembler::add(). Parts whose times round to the same millisecond belong to
/// the same epoch. Merging rules:
///  - position (lat/lon): the part with the higher positionRank wins; equal rank -> later part
///    wins (gpsd behaviour). A part with lat/lon but no height leaves an earlier height alone.
///  - fix quality: higher fixRank wins (GGA over an RMC/GNS mode letter); equal -> later.
///  - speed: higher speedRank wins (receiver Doppler speed only; positions are never
///    differentiated); equal -> later.
///  - heading: a dual-antenna (true heading) value beats course over ground; the emitted epoch
///    records which one it used in headingSource.
///  - everything else: a later finite value overwrites.
/// An epoch is finished, and moved to the output, once a part arrives whose time differs from it
/// by more than holdNs (default 0.5 s), or by flush(). Output is in time order per release batch;
/// after a backward time jump, finish-time code sorts (see sortAndMergeEpochs).
namespace brakelab::core::formats {

/// Rank constants for EpochPart::positionRank (higher = more precise).
namespace rank {
/// NMEA positions rank by the number of decimals of the lat minutes (0..12), so a 7-decimal RMC
/// beats a 4-decimal GGA of the same epoch.
inline constexpr int kNmeaMax = 12;
inline constexpr int kOrdinary = 20;      ///< UBX NAV-PVT (1e-7 deg), NovAtel BESTPOS, VBO
inline constexpr int kHighPrecision = 30; ///< UBX NAV-HPPOSLLH, NovAtel BESTPOS-class HP logs
/// fixRank: mode letter (RMC/GNS/VTG) < GGA quality / binary fix type.
inline constexpr int kFixFromModeChar = 1;
inline constexpr int kFixFromQuality = 2;
inline constexpr int kFixBinary = 3;
/// speedRank: NMEA knots/km/h < binary Doppler speed (mm/s).
inline constexpr int kSpeedNmea = 1;
inline constexpr int kSpeedBinary = 2;
} // namespace rank

/// What one message contributes to one epoch. Default-constructed = contributes nothing.
struct EpochPart {
    qint64 timeNs = 0;        ///< epoch time on the GPS timeline (see gnss_time.h), ns
    double latDeg = kNaN;     ///< WGS-84
    double lonDeg = kNaN;
    double heightM = kNaN;    ///< ellipsoidal height, m (NaN if unknown)
    int positionRank = -1;    ///< required when lat/lon are set
    int fixQuality = -1;      ///< GGA quality code (gnss_epoch.h fix::), -1 none
    int fixRank = -1;
    int satellites = -1;
    float hAccM = std::numeric_limits<float>::quiet_NaN();
    float vAccM = std::numeric_limits<float>::quiet_NaN();
    float correctionAgeS = std::numeric_limits<float>::quiet_NaN();
    double speedMps = kNaN;   ///< horizontal Doppler speed
    int speedRank = -1;
    double courseDeg = kNaN;      ///< course over ground (velocity direction)
    double trueHeadingDeg = kNaN; ///< dual-antenna / true-heading-sensor heading
    qint64 sourceLine = -1;
    qint64 sourceOffset = -1;
};

class EpochAssembler
{
public:
    explicit EpochAssembler(qint64 holdNs = 500 * 1'000'000) : m_holdNs(holdNs) {}

    /// Contribute a part; may release older epochs to the output.
    void add(const EpochPart &part);
    /// Record a pedal event (kept apart from the epochs, sorted by finish code).
    void event(const EventMark &mark) { m_events.push_back(mark); }
    /// Release all pending epochs.
    void flush();
    /// Capacity hint for the output (a whole file fed at once): avoids reallocation copies.
    void reserve(std::size_t epochs)
    {
        m_ready.reserve(m_ready.size() + epochs);
        adviseHugePages(m_ready.data(), m_ready.capacity() * sizeof(GnssEpoch));
    }

    /// Finished epochs since the last call (lat/lon/height filled, ENU not yet).
    std::vector<GnssEpoch> takeEpochs();
    /// Append the finished epochs to `out` from now on, in place of an empty own list: the
    /// next takeEpochs() returns `out` with them (the stream decoder's whole-run list, so a
    /// large file's epochs are written once, not collected and copied per chunk).
    void appendTo(std::vector<GnssEpoch> &&out)
    {
        if (out.empty())
            return; // keep a reserve()d list
        if (m_ready.empty())
            m_ready = std::move(out);
        else
            m_ready.insert(m_ready.begin(), out.begin(), out.end());
    }
    std::vector<EventMark> takeEvents();
    /// Finished epochs not yet taken (read-only).
    const std::vector<GnssEpoch> &readyEpochs() const { return m_ready; }
    qint64 pendingCount() const { return qint64(m_pending.size()); }
    qint64 partsAdded() const { return m_parts; }

    /// Sort epochs by time (stable) and merge epochs with equal time (fill missing fields).
    static void sortAndMergeEpochs(std::vector<GnssEpoch> &epochs);

private:
    struct Pending {
        qint64 keyMs = 0;
        EpochPart acc;          ///< merged content; ranks kept for the merge rules
        qint64 firstOffset = -1;
    };
    void release(std::size_t index);
    static GnssEpoch toEpoch(const Pending &p);

    qint64 m_holdNs;
    /// Sorted by keyMs; up to hold / epoch interval entries (50 at 100 Hz). A deque: the oldest
    /// leaves from the front once per epoch, which a vector would pay for by moving the rest.
    std::deque<Pending> m_pending;
    std::vector<GnssEpoch> m_ready;
    std::vector<EventMark> m_events;
    qint64 m_parts = 0;
};

} // namespace brakelab::core::formats
