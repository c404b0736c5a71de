// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Unicore UM98x (N4 high-precision products) logs that differ from their NovAtel counterparts:
// BESTNAVB (2118, binary BESTPOS + BESTVEL in one body) and VERSION (37, the receiver's identity).
// Layouts: Unicore "Reference Commands Manual for N4 High Precision Products" as tabulated by
// semuconsulting/pyunigps (unitypes_get.py, unitypes_decodes.py); UNIHEADING (972) has the 44-byte
// NovAtel HEADING layout and is parsed by parseNovatelHeadingBinary. That manual documents no
// event-mark (pedal input) log: docs/decoding.md, "Unicore binary".

#include "core/formats/novatel_messages.h"

#include <QString>

namespace brakelab::core::formats {

namespace unicore {
    inline constexpr quint16 kIdVersion = 37;
    /// BESTNAVB body: BESTPOS part 0..71, BESTVEL part 72..111, σvert/σhor speed 112..119.
    inline constexpr qsizetype kBestNavBytes = 120;
    inline constexpr qsizetype kBestNavVelAt = 72;
    /// VERSIONB body: device u4, then NUL-padded text: firmware 33, auth type 129, PSN 66,
    /// efuse id 33, compile time 43.
    inline constexpr qsizetype kVersionBytes = 308;
} // namespace unicore

/// Unicore BESTNAVB. Nullopt when the body is shorter than 120 bytes or the position is not a
/// finite number.
std::optional<UnicoreBestNav> parseUnicoreBestNavBinary(QByteArrayView body);

/// What Unicore VERSION says of the receiver.
struct UnicoreVersion {
    QString model; ///< "UM982" (binary: from the device code)
    QString firmware; ///< "R4.10Build15434"
    QString serial; ///< PSN, "2310415000012-LR23A2225208904"
    QString authType; ///< "HRPT00-S10C-P"
    QString compileTime; ///< "2024/08/08"
};

/// Product name of a VERSION device code ("UM982" for 17); "" for a code the manual does not list.
QString unicoreDeviceName(quint32 code);
/// VERSIONB body (308 bytes); nullopt when shorter.
std::optional<UnicoreVersion> parseUnicoreVersionBinary(QByteArrayView body);
/// VERSIONA body: "UM982","R4.10Build15434","HRPT00-S10C-P","<PSN>","<efuse>","<date>"
/// (quotes optional); nullopt with fewer than two fields.
std::optional<UnicoreVersion> parseUnicoreVersionAscii(QByteArrayView body);
/// True for a Unicore header of VERSION (binary id 37, ASCII name VERSIONA).
bool unicoreIsVersion(const NovatelHeader &header);

} // namespace brakelab::core::formats
