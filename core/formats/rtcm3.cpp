// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/formats/rtcm3.h"

#include "core/formats/message_handlers.h"

#include <GeographicLib/Geocentric.hpp>

#include <cmath>

namespace brakelab::core::formats {

quint64 getBitsU(const char *data, int pos, int bits)
{
    quint64 v = 0;
    for (int i = pos; i < pos + bits; ++i)
        v = v << 1 | ((quint8(data[i / 8]) >> (7 - i % 8)) & 1u);
    return v;
}

qint64 getBitsS(const char *data, int pos, int bits)
{
    const quint64 u = getBitsU(data, pos, bits);
    if (bits < 64 && (u >> (bits - 1)) & 1u)
        return qint64(u | (~quint64(0) << bits));
    return qint64(u);
}

int rtcm3MessageNumber(QByteArrayView frame)
{
    if (frame.size() < 3 + 2 + 3)
        return -1;
    return int(getBitsU(frame.data() + 3, 0, 12));
}

std::optional<GeodeticOrigin> rtcm3StationArp(QByteArrayView frame)
{
    const int msg = rtcm3MessageNumber(frame);
    if (msg != 1005 && msg != 1006)
        return std::nullopt;
    const qint64 payload = frame.size() - 6;
    if (payload < 19) // 1005 is 152 bits
        return std::nullopt;
    const char *d = frame.data() + 3;
    // RTCM 10403.3 table 3.5-4: DF002 12, DF003 12, DF021 6, DF022-024 3, DF141 1, DF025 38,
    // DF142 1, DF001 1, DF026 38, DF364 2, DF027 38 (0.0001 m).
    const double x = double(getBitsS(d, 34, 38)) * 1e-4;
    const double y = double(getBitsS(d, 74, 38)) * 1e-4;
    const double z = double(getBitsS(d, 114, 38)) * 1e-4;
    if (x == 0 && y == 0 && z == 0)
        return std::nullopt;
    double lat = 0, lon = 0, h = 0;
    GeographicLib::Geocentric::WGS84().Reverse(x, y, z, lat, lon, h);
    return GeodeticOrigin{lat, lon, h};
}

void handleRtcm3Frame(const Frame &frame, DecodeContext &ctx)
{
    if (auto arp = rtcm3StationArp(frame.bytes)) {
        // A base that moves during the log makes the ENU origin ambiguous: say so once.
        if (ctx.stationOrigin
            && (std::abs(arp->latDeg - ctx.stationOrigin->latDeg) > 1e-5
                || std::abs(arp->lonDeg - ctx.stationOrigin->lonDeg) > 1e-5
                || std::abs(arp->heightM - ctx.stationOrigin->heightM) > 1.0))
            ctx.warnOnce(OnceTag::StationMoved, frame.line, frame.offset,
                         MessageCode::WarnStationMoved,
                         {QString::number(rtcm3MessageNumber(frame.bytes))});
        if (!ctx.stationOrigin)
            ctx.stationOrigin = arp;
        ctx.used(frame);
        return;
    }
    ++ctx.ignoredMessages;
}

} // namespace brakelab::core::formats
