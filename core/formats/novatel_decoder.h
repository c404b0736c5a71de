// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/formats/stream_decoder.h"

/// NovAtel OEM7 and Unicore UM98x decoder (receiver-formats.md sections 3 and 6); the handlers
/// are handleNovatelAsciiFrame / handleNovatelBinaryFrame (message_handlers.h), the parsers are
/// in novatel_messages.h.
///
/// Logs used, ASCII (`#NAMEA,...`, `%NAMEA,...`) and binary (AA 44 12 / AA 44 13 / AA 44 B5):
///  - BESTPOS: position; ellipsoidal height = hgt (MSL) + undulation; fix quality from sol
///    status + pos type (NARROW_INT/L1_INT/WIDE_INT 4, NARROW_FLOAT/L1_FLOAT 5, SINGLE 1,
///    PSRDIFF 2, otherwise or not SOL_COMPUTED 0); satellites in solution; hAcc = hypot(σlat,
///    σlon), vAcc = σhgt; differential age.
///  - BESTVEL: horizontal speed and track over ground (course), time-tagged at header time -
///    latency (a non-zero latency therefore lands in the epoch it belongs to).
///  - Unicore BESTNAVA / BESTNAVB (2118): BESTPOS + BESTVEL in one log (unicore_messages.h).
///  - Unicore VERSIONA / VERSIONB (37): vendor "Unicore", model, firmware, serial (PSN) into
///    RecordedRun::receiver.
///  - HEADING2 / HEADING / UNIHEADING: dual-antenna heading (SOL_COMPUTED only).
///  - MARK1TIME..MARK4TIME, MARKTIME: pedal event at GPS = week * 604800 + seconds - offset,
///    channel = mark input (MARKTIME = 1). A clock status other than VALID warns.
///  - MARKPOS / MARK2POS..MARK4POS: cross-check only: its header time is compared with the
///    MARKxTIME of the same input (warning beyond 1 ms); an input with MARKxPOS but no
///    MARKxTIME in the whole stream gets its events from the MARKxPOS header times.
///  - TIME: utc offset -> GPS-UTC (when utc status VALID).
/// Header time is GPS (NovAtel) or GPS/BDS (Unicore, detected by header field 2 = GPS|BDS;
/// BDS + 14 s = GPS); the Unicore leap-second field sets GPS-UTC. Logs with time status UNKNOWN
/// are skipped (one warning). Other valid logs are counted as ignored; a known log whose body
/// does not parse is rejected with a warning.
namespace brakelab::core::formats {

/// NovAtel/Unicore-only decoder (plus RTCM3 for a base-station position).
class NovatelDecoder : public StreamDecoder
{
public:
    explicit NovatelDecoder(DecoderOptions options = {})
        : StreamDecoder(QStringLiteral("novatel"),
            frameKindBit(FrameKind::NovatelAscii) | frameKindBit(FrameKind::NovatelBinary)
                | frameKindBit(FrameKind::UnicoreBinary) | frameKindBit(FrameKind::Rtcm3),
            std::move(options))
    {
    }
};

/// Unicore-only decoder (`--format unicore`): Unicore binary (AA 44 B5) and Unicore/NovAtel ASCII
/// logs (plus RTCM3), the same handlers as NovatelDecoder; NovAtel binary frames are ignored.
class UnicoreDecoder : public StreamDecoder
{
public:
    explicit UnicoreDecoder(DecoderOptions options = {})
        : StreamDecoder(QStringLiteral("unicore"),
            frameKindBit(FrameKind::NovatelAscii) | frameKindBit(FrameKind::UnicoreBinary)
                | frameKindBit(FrameKind::Rtcm3),
            std::move(options))
    {
    }
};

} // namespace brakelab::core::formats
