// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/formats/frame_protocol.h"

#include "core/formats/message_handlers.h"

#include <array>

namespace brakelab::core::formats {

namespace {

// One row per FrameKind, in the enum's order. The probe finds the frame's end and checks its
// checksum; the handler (message_handlers.h) decodes it.
constexpr std::array<FrameProtocol, kFrameKindCount> kProtocols{{
    {FrameKind::Nmea, "NMEA", "nmea", "$!", &probeNmea, &handleNmeaFrame, true},
    {FrameKind::NovatelAscii, "NovAtel/Unicore ASCII", "novatel", "#%", &probeNovatelAscii,
     &handleNovatelAsciiFrame, true},
    {FrameKind::Ubx, "UBX", "ubx", "\xB5", &probeUbx, &handleUbxFrame, false},
    {FrameKind::Rtcm3, "RTCM3", "", "\xD3", &probeRtcm3, &handleRtcm3Frame, false},
    {FrameKind::NovatelBinary, "NovAtel binary", "novatel", "\xAA", &probeNovatelBinary,
     &handleNovatelBinaryFrame, false},
    {FrameKind::UnicoreBinary, "Unicore binary", "unicore", "", nullptr, &handleNovatelBinaryFrame,
     false},
    // `$` starts NMEA; probeNmea hands `$@` to probeSbf.
    {FrameKind::Sbf, "SBF", "sbf", "", nullptr, &handleSbfFrame, false},
}};

constexpr bool rowsInKindOrder()
{
    for (std::size_t i = 0; i < kProtocols.size(); ++i)
        if (int(kProtocols[i].kind) != int(i))
            return false;
    return true;
}
static_assert(rowsInKindOrder(), "frame protocol rows must follow FrameKind's order");

FrameSyncIndex buildIndex()
{
    FrameSyncIndex index;
    for (const FrameProtocol &row : kProtocols) {
        for (const char *b = row.syncBytes; *b; ++b) {
            Q_ASSERT(!index.bySync[quint8(*b)]); // a sync byte belongs to one row
            index.bySync[quint8(*b)] = &row;
        }
    }
    return index;
}

} // namespace

std::span<const FrameProtocol> frameProtocols() { return kProtocols; }

const FrameSyncIndex &frameSyncIndex()
{
    static const FrameSyncIndex index = buildIndex();
    return index;
}

} // namespace brakelab::core::formats
