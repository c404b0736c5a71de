// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Receiver byte streams from a RecordedRun (usually a simulated one), for round-trip tests of the
// decoders in core/formats. Field layouts follow the receiver-formats reference
// (shared/docs/receiver-formats.md) sections 1-3; time scales follow section 6 (NMEA = UTC =
// GPS - leap seconds; NovAtel headers, UBX iTOW and TIM-TM2 = GPS).

#include "core/model/recorded_run.h"

#include <QByteArray>
#include <QByteArrayView>

namespace brakelab::core::sim {

/// Options shared by the writers.
struct WriterOptions {
    /// Geoid separation N written to GGA / BESTPOS undulation / hMSL: MSL = h - N.
    double geoidSeparationM = -10.0;
    int leapSecondsS = 18; ///< GPS - UTC (receiver-formats.md section 6)
    QByteArray talker = QByteArrayLiteral("GN");
    double hdop = 0.8;
    double pdop = 1.5;
    double headingBaselineM = 1.2; ///< antenna baseline for HEADING2 / RELPOSNED
    double headingSigmaDeg = 0.1; ///< written as the heading standard deviation
    /// For runs with absoluteTime == false (GPS seconds of day): absolute GPS time of that day's
    /// 00:00 GPS. Default: 2026-01-06 (week 2400, day 2).
    double gpsDayStartS = 2400.0 * 604800.0 + 2.0 * 86400.0;
    /// NovAtel MARKxTIME: receiver clock offset; seconds = GPS + offset (GPS = seconds - offset).
    double markClockOffsetS = 0.0;
    bool writeEvents = true; ///< pedal events (MARKxTIMEA / TIM-TM2)
    int stationId = 1;
};

/// NMEA XOR checksum of the characters strictly between '$' and '*': two uppercase hex digits.
QByteArray nmeaChecksum(QByteArrayView body);
/// NovAtel/Unicore CRC-32 (reflected 0xEDB88320, init 0, no final XOR).
quint32 novatelCrc32Value(QByteArrayView bytes);
/// The same as 8 lowercase hex digits (ASCII logs: over the bytes between '#' and '*').
QByteArray novatelCrc32(QByteArrayView bytes);
/// UBX 8-bit Fletcher checksum over class, id, length and payload: the two bytes CK_A, CK_B.
QByteArray ubxChecksum(QByteArrayView classToPayload);

/// "$" + body + "*hh\r\n".
QByteArray nmeaSentence(QByteArrayView body);
/// "#" + body + "*crc32\r\n".
QByteArray novatelAsciiLog(QByteArrayView body);
/// B5 62, class, id, length (LE), payload, checksum.
QByteArray ubxFrame(quint8 msgClass, quint8 msgId, QByteArrayView payload);

/// NMEA 0183 per epoch: $xxGGA (8 decimal minutes, MSL + geoid separation), $xxRMC (knots, date),
/// $xxVTG (km/h), $xxHDT (dual-antenna heading only). Pedal events as NovAtel #MARKnTIMEA lines
/// after the last epoch not later than the event. COG fields carry the epoch heading. CRLF.
QByteArray writeNmea(const RecordedRun &run, const WriterOptions &options = {});

/// NovAtel OEM7 ASCII per epoch: #BESTPOSA (hgt = MSL, undulation), #BESTVELA (latency 0),
/// #HEADING2A (dual-antenna heading only); #MARKnTIMEA per pedal event. Full headers
/// (COM1, sequence 0, idle, FINESTEERING, week, seconds.3, status, reserved, version) and CRC.
QByteArray writeNovatelAscii(const RecordedRun &run, const WriterOptions &options = {});

/// u-blox UBX per epoch: NAV-PVT (92 B), NAV-HPPOSLLH (36 B), NAV-RELPOSNED v1 (64 B, moving-base
/// heading: relPosHeadingValid b8 when the heading is a dual-antenna one, carrSoln from the fix);
/// TIM-TM2 (28 B, rising edge, time base GNSS, count incrementing) per pedal event, after the last
/// epoch not later than the event.
QByteArray writeUbx(const RecordedRun &run, const WriterOptions &options = {});

/// One Unicore binary log: AA 44 B5, the 24-byte header (GPS time reference, time status FINE,
/// week, ms of week, leap seconds), `body`, CRC-32.
QByteArray unicoreBinaryLog(quint16 id, double gpsS, QByteArrayView body, int leapSecondsS = 18);
/// Unicore UM98x binary: VERSIONB (UM982) once, then per epoch BESTNAVB (120 B: position part
/// with hgt = MSL and undulation, velocity part with latency 0) and UNIHEADINGB (44 B,
/// dual-antenna heading only). Unicore documents no event-mark log for these receivers, so the
/// pedal events are written as NovAtel #MARKnTIMEA ASCII lines (a stand-in that gives the
/// simulated run its truth pedal time; docs/decoding.md, "Unicore binary").
QByteArray writeUnicore(const RecordedRun &run, const WriterOptions &options = {});

/// One Septentrio SBF block: `$@`, CRC-16, ID (number | revision << 13), length, `body` (TOW,
/// WNc and the fields after them), padded to a multiple of 4.
QByteArray sbfBlock(quint16 number, quint8 revision, QByteArrayView body);
/// Septentrio SBF: ReceiverSetup (rev 3) once, then per epoch PVTGeodetic (rev 2) and AttEuler
/// (dual-antenna heading only); ExtEvent (rev 1, EventA, TOW + Offset in receiver time, RxClkBias
/// = markClockOffsetS) per pedal event after the last epoch not later than the event.
QByteArray writeSbf(const RecordedRun &run, const WriterOptions &options = {});

} // namespace brakelab::core::sim
