// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/formats/stream_decoder.h"

#include <QByteArrayView>

/// Septentrio Binary Format (SBF) decoder (receiver-formats.md section 4; Septentrio receiver
/// reference guides, chapter "SBF Reference"); the handler is handleSbfFrame (message_handlers.h).
///
/// Block: `$@`, CRC u2, ID u2 (bits 0-12 block number, 13-15 revision), Length u2 (the whole
/// block, a multiple of 4), TOW u4 ms and WNc u2 (GPS week, continuous), body. The CRC is
/// CRC-16-CCITT (poly 0x1021, init 0, not reflected, no final XOR) over ID .. end of block.
/// `$` also starts NMEA; the NMEA probe hands a `$@` to probeSbf.
///
/// Blocks used (fields read only as far as the block's length holds them; a newer revision's
/// extra fields are ignored, an older revision lacks the newer fields):
///  - PVTGeodetic 4007: position (radians -> degrees, ellipsoidal height), Vn/Ve -> horizontal
///    speed, COG as course over ground, NrSV, MeanCorrAge (0.01 s), HAccuracy/VAccuracy (cm,
///    revision 2). Mode bits 0-3 -> GGA quality: 1 autonomous 1, 2 DGPS 2, 3 fixed location 7,
///    4 RTK fixed 4, 5 RTK float 5, 6 SBAS 2, 7 moving-base RTK fixed 4, 8 moving-base RTK float
///    5, 10 PPP 2; 0 or Error != 0: no PVT. Do-not-use values (-2e10 floats, all-ones integers)
///    contribute nothing.
///  - PVTCartesian 4006: the same from WGS-84 ECEF X, Y, Z (m) and Vx, Vy, Vz (m/s), turned to
///    geodetic (GeographicLib::Geocentric) and to east/north velocity at the position.
///  - AttEuler 5938: Heading as dual-antenna true heading when Error is 0, Mode is not 0 (no
///    attitude) and Heading is not do-not-use.
///  - ExtEvent 5924: pedal event at t_GNSS = TOW/1000 + Offset - RxClkBias (s; reference guide,
///    ExtEvent), channel 1 for EventA, 2 for EventB. RxClkBias do-not-use: the event is taken at
///    TOW + Offset with a warning.
///  - ReceiverTime 5914: DeltaLS (GPS - UTC).
///  - ReceiverSetup 5902: the receiver's identity (RxName, RxVersion, GNSSFWVersion,
///    ProductName, MarkerName) kept with the run's comments as `Septentrio <field> <value>`.
/// Other valid blocks are counted as ignored. A block whose TOW or WNc is do-not-use gives no
/// epoch (counted as ignored).
namespace brakelab::core::formats {

namespace sbf {
inline constexpr qsizetype kHeaderBytes = 8;  ///< sync, CRC, ID, Length
inline constexpr qsizetype kTimeBytes = 14;   ///< header + TOW + WNc
inline constexpr qsizetype kMaxBlockBytes = 16384;
inline constexpr quint16 kPvtCartesian = 4006;
inline constexpr quint16 kPvtGeodetic = 4007;
inline constexpr quint16 kAttEuler = 5938;
inline constexpr quint16 kExtEvent = 5924;
inline constexpr quint16 kReceiverTime = 5914;
inline constexpr quint16 kReceiverSetup = 5902;
/// Do-not-use value of the float fields.
inline constexpr double kDoNotUse = -2e10;
} // namespace sbf

/// CRC-16-CCITT of SBF (poly 0x1021, init 0, not reflected, no final XOR = CRC-16/XMODEM).
quint16 sbfCrc16(QByteArrayView bytes);

/// SBF-only decoder (plus RTCM3 for a base-station position): other protocols in the stream are
/// counted and ignored.
class SbfDecoder : public StreamDecoder
{
public:
    explicit SbfDecoder(DecoderOptions options = {})
        : StreamDecoder(QStringLiteral("sbf"),
                        frameKindBit(FrameKind::Sbf) | frameKindBit(FrameKind::Rtcm3),
                        std::move(options))
    {
    }
};

} // namespace brakelab::core::formats
