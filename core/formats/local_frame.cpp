// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/formats/local_frame.h"

#include "core/parallel.h"

#include <cmath>

namespace brakelab::core::formats {

void LocalFrame::setOrigin(const GeodeticOrigin &origin, OriginSource source)
{
    m_origin = origin;
    m_source = source;
    m_lc.Reset(origin.latDeg, origin.lonDeg, std::isfinite(origin.heightM) ? origin.heightM : 0.0);
}

void LocalFrame::toEnu(GnssEpoch &epoch) const
{
    if (!hasOrigin() || !std::isfinite(epoch.latDeg) || !std::isfinite(epoch.lonDeg))
        return;
    const bool haveHeight = std::isfinite(epoch.heightM);
    const double h = haveHeight ? epoch.heightM : m_lc.HeightOrigin();
    double x = 0, y = 0, z = 0;
    m_lc.Forward(epoch.latDeg, epoch.lonDeg, h, x, y, z);
    epoch.eastM = x;
    epoch.northM = y;
    epoch.upM = haveHeight ? z : kNaN;
}

std::optional<GeodeticOrigin> firstEpochOrigin(const std::vector<GnssEpoch> &epochs)
{
    for (const GnssEpoch &e : epochs) {
        if (std::isfinite(e.latDeg) && std::isfinite(e.lonDeg) && std::isfinite(e.heightM))
            return GeodeticOrigin{e.latDeg, e.lonDeg, e.heightM};
    }
    for (const GnssEpoch &e : epochs) {
        if (std::isfinite(e.latDeg) && std::isfinite(e.lonDeg))
            return GeodeticOrigin{e.latDeg, e.lonDeg, 0.0};
    }
    return std::nullopt;
}

bool applyLocalFrame(RecordedRun &run, const std::optional<GeodeticOrigin> &userBase,
                     const std::optional<GeodeticOrigin> &stationBase)
{
    LocalFrame frame;
    if (userBase && userBase->valid()) {
        frame.setOrigin(*userBase, OriginSource::UserSetting);
    } else if (stationBase && stationBase->valid()) {
        frame.setOrigin(*stationBase, OriginSource::BaseStationMessage);
    } else if (auto first = firstEpochOrigin(run.epochs)) {
        frame.setOrigin(*first, OriginSource::FirstEpoch);
    } else {
        return false;
    }
    run.origin = frame.origin();
    run.originSource = frame.source();
    // LocalCartesian::Forward is const: a one-hour log converts on all cores.
    parallelRanges(run.epochs.size(), 50'000, [&](std::size_t b, std::size_t e) {
        for (std::size_t i = b; i < e; ++i)
            frame.toEnu(run.epochs[i]);
    });
    return true;
}

void toEnuLive(LocalFrame &frame, std::vector<GnssEpoch> &batch,
               const std::optional<GeodeticOrigin> &userBase,
               const std::optional<GeodeticOrigin> &stationBase)
{
    if (!frame.hasOrigin()) {
        if (userBase && userBase->valid())
            frame.setOrigin(*userBase, OriginSource::UserSetting);
        else if (stationBase)
            frame.setOrigin(*stationBase, OriginSource::BaseStationMessage);
        else if (auto first = firstEpochOrigin(batch))
            frame.setOrigin(*first, OriginSource::FirstEpoch);
    }
    for (GnssEpoch &e : batch)
        frame.toEnu(e);
}

} // namespace brakelab::core::formats
