// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/model/recorded_run.h"

#include <GeographicLib/LocalCartesian.hpp>

#include <optional>

/// Geodetic -> local ENU about the run's origin (receiver-formats.md section 6; GeographicLib
/// LocalCartesian = WGS-84 geodetic -> ECEF -> rotation at the origin).
namespace brakelab::core::formats {

/// One origin, converting epochs.
class LocalFrame
{
public:
    LocalFrame() = default;
    LocalFrame(const GeodeticOrigin &origin, OriginSource source) { setOrigin(origin, source); }

    void setOrigin(const GeodeticOrigin &origin, OriginSource source);
    bool hasOrigin() const { return m_source != OriginSource::Unknown; }
    const GeodeticOrigin &origin() const { return m_origin; }
    OriginSource source() const { return m_source; }

    /// Fill east/north/up from lat/lon/height. Without a height, east/north are computed at the
    /// origin's height (error < 1e-6 m per m of height difference at 100 m range) and up stays
    /// NaN. Epochs without lat/lon are left unchanged.
    void toEnu(GnssEpoch &epoch) const;

private:
    GeodeticOrigin m_origin;
    OriginSource m_source = OriginSource::Unknown;
    GeographicLib::LocalCartesian m_lc;
};

/// Choose the run's origin and fill every epoch's ENU: userBase (UserSetting), else stationBase
/// (BaseStationMessage, e.g. RTCM 1005/1006 ARP), else the first epoch with lat/lon/height
/// (FirstEpoch; without any height, the first with lat/lon at height 0). Sets run.origin and
/// run.originSource. Returns false when no origin could be found (no positions).
bool applyLocalFrame(RecordedRun &run, const std::optional<GeodeticOrigin> &userBase,
                     const std::optional<GeodeticOrigin> &stationBase = std::nullopt);

/// The origin applyLocalFrame would pick from the epochs alone (first with position).
std::optional<GeodeticOrigin> firstEpochOrigin(const std::vector<GnssEpoch> &epochs);

/// A live decoder's takeEpochs(): the items of `all` after `taken` (which it advances) ...
template <class T>
std::vector<T> takeSince(const std::vector<T> &all, std::size_t &taken)
{
    std::vector<T> out(all.begin() + qsizetype(taken), all.end());
    taken = all.size();
    return out;
}

/// ... in ENU about the live origin: the first batch with a position fixes `frame`'s origin as
/// applyLocalFrame would (userBase, else stationBase, else the batch's first position), and
/// every batch is converted about it, so that live epochs and the saved log's agree.
void toEnuLive(LocalFrame &frame, std::vector<GnssEpoch> &batch,
               const std::optional<GeodeticOrigin> &userBase,
               const std::optional<GeodeticOrigin> &stationBase = std::nullopt);

} // namespace brakelab::core::formats
