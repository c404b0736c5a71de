// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/formats/stream_decoder.h"

/// NMEA 0183 2.x-4.11 decoder (receiver-formats.md section 1).
///
/// Sentences (any talker, dispatch on the 3-letter type): GGA, RMC, GLL, VTG, HDT, THS, GST,
/// ZDA, GNS, HPR ($GNHPR/$GPHPR, ComNav/Unicore), and proprietary $PSAT,HPR (Hemisphere),
/// $PTNL,AVR (Trimble; quality 3 fixed, 2 float), $PSSN,HRP (Septentrio), $PASHR (true heading).
/// Other sentences are ignored (counted). Sentences up to 1024 bytes (beyond the 82 of the
/// standard) are accepted. The XOR checksum is verified; a sentence without checksum is
/// rejected unless DecoderOptions::acceptNmeaWithoutChecksum (gpsd also drops them).
///
/// Time: UTC hhmmss.ss of the sentence, merged per epoch by time; VTG/HDT/THS (no time field)
/// join the epoch of the last timed sentence. The date comes from RMC (status A) or ZDA (year
/// >= 1980), else from an absolute time of another protocol in the same stream; the sentences
/// before the first date are held back (at most kMaxUndatedEpochs epochs) and then dated. A
/// stream with no date at all gives GPS seconds of day (UTC + GPS-UTC, 18 s unless the stream
/// says otherwise; midnight wraps counted) and RecordedRun::absoluteTime = false.
///
/// Position: ellipsoidal height = GGA/GNS altitude + geoid separation (NaN when the separation
/// field is empty: BrakeLab has no geoid model). Fix quality from GGA; RMC/GNS/VTG mode letters
/// (R 4, F 5, D 2, A 1, E 6, M 7, S 8, P 3, N 0) only when no GGA. RMC status V and GGA quality
/// 0 contribute no position/speed. Speed from RMC/VTG knots (1 kn = 1852/3600 m/s).
/// GST: hAcc = hypot(sigma lat, sigma lon), vAcc = sigma alt. HDT/THS/HPR/AVR/HRP/PASHR give
/// true heading (HeadingSource::DualAntenna); RMC/VTG COG is CourseOverGround.
namespace brakelab::core::formats {

/// Undated epochs held back waiting for a date before the stream is taken as seconds of day.
inline constexpr int kMaxUndatedEpochs = 100;

namespace nmea_detail {
/// An NMEA number field: [+|-]digits[.digits] or [+|-].digits; NaN when empty or malformed.
/// Up to 15 significant digits it is parsed by hand (integer mantissa / exact power of ten, one
/// correctly rounded division); anything else goes to std::from_chars. Either way the result is
/// the correctly rounded double, the one std::from_chars gives.
/// `readLimit`: where the bytes readable from `begin` end (nullptr: at `end`); with 8 bytes
/// readable, a number of up to 8 bytes is read as one word.
double parseDecimal(const char *begin, const char *end, const char *readLimit = nullptr);
/// Appends the leading decimal digits of [p, e) to m (m = m * 10 + digit, eight at a time);
/// returns the first non-digit.
const char *digits(const char *p, const char *e, quint64 &m);
} // namespace nmea_detail

/// Where an NMEA stream may be cut for a parallel decode (StreamDecoder::decodeBuffer): the `$`
/// of the first GGA/RMC/GNS/GST/ZDA sentence in [from, limit) that starts a line and whose UTC
/// time differs from the timed sentence before it, so every sentence of one epoch, the untimed
/// VTG/HDT/THS after it included, stays on one side. -1 when there is none.
qint64 findNmeaEpochStart(QByteArrayView data, qint64 from, qint64 limit);

/// NMEA-only decoder: other protocols in the stream are counted and ignored.
class NmeaDecoder : public StreamDecoder
{
public:
    explicit NmeaDecoder(DecoderOptions options = {})
        : StreamDecoder(QStringLiteral("nmea"), frameKindBit(FrameKind::Nmea) | frameKindBit(FrameKind::Rtcm3),
                        std::move(options))
    {
    }
};

} // namespace brakelab::core::formats
