// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Pure parsers for the NovAtel OEM7 logs and their Unicore UM98x variants that BrakeLab needs
// (docs receiver-formats.md section 3): headers (NovAtel ASCII/binary, Unicore ASCII/binary),
// BESTPOS, BESTVEL, HEADING/HEADING2/UNIHEADING, MARKxTIME, MARKxPOS and TIME, in the ASCII
// and the binary encodings. Nothing here allocates: text fields are views into the caller's
// frame, binary fields are read little-endian byte by byte after a length check.
// Binary layouts: novatel/novatel_oem7_driver oem7_messages.h@0c0e135 (BESTPOS, BESTVEL,
// HEADING2, TIME) and https://docs.novatel.com/OEM7/Content/Logs/ (HEADING, MARKxTIME);
// Unicore header: rtklibexplorer/RTKLIB src/rcv/unicore.c@968da9a.

#include <QByteArrayView>
#include <QString>
#include <QtGlobal>

#include <cmath>
#include <limits>
#include <optional>

namespace brakelab::core::formats {

namespace novatel {
inline constexpr quint8 kSync1 = 0xAA;
inline constexpr quint8 kSync2 = 0x44;
inline constexpr quint8 kSync3Long = 0x12; ///< NovAtel binary, 28-byte header
inline constexpr quint8 kSync3Short = 0x13; ///< NovAtel short binary, 12-byte header
inline constexpr quint8 kSync3Unicore = 0xB5; ///< Unicore binary, 24-byte header
inline constexpr qsizetype kLongHeaderBytes = 28;
inline constexpr qsizetype kShortHeaderBytes = 12;
inline constexpr qsizetype kUnicoreHeaderBytes = 24;
inline constexpr qsizetype kCrcBytes = 4;

/// Message IDs (NovAtel OEM7 logs reference; Unicore reuses 42/99/971 and adds UNIHEADING).
inline constexpr quint16 kIdVersion = 37;
inline constexpr quint16 kIdBestPos = 42;
inline constexpr quint16 kIdBestVel = 99;
inline constexpr quint16 kIdTime = 101;
inline constexpr quint16 kIdMarkPos = 181;
inline constexpr quint16 kIdMarkTime = 231; ///< deprecated MARKTIME, event input 1
inline constexpr quint16 kIdMark2Pos = 615;
inline constexpr quint16 kIdMark2Time = 616;
inline constexpr quint16 kIdHeading = 971;
inline constexpr quint16 kIdUniHeading = 972; ///< Unicore (PX4/PX4-GPSDrivers src/unicore.h)
inline constexpr quint16 kIdMark3Time = 1075;
inline constexpr quint16 kIdMark4Time = 1076;
inline constexpr quint16 kIdMark1Time = 1130;
inline constexpr quint16 kIdHeading2 = 1335;
/// Unicore BESTNAV: BESTPOS and BESTVEL in one log (ID from the N4 reference as quoted by
/// public Unicore drivers; only the ASCII form is decoded, the binary layout is [verify]).
inline constexpr quint16 kIdBestNav = 2118;
inline constexpr quint16 kIdMark3Pos = 1738;
inline constexpr quint16 kIdMark4Pos = 1739;

/// Solution status: 0 is SOL_COMPUTED, everything else means "no usable solution".
inline constexpr quint32 kSolComputed = 0;

/// Position/velocity type codes used by the fix mapping (PositionOrVelocityType.msg@0c0e135).
inline constexpr quint32 kPosNone = 0;
inline constexpr quint32 kPosSingle = 16;
inline constexpr quint32 kPosPsrDiff = 17;
inline constexpr quint32 kPosL1Float = 32;
inline constexpr quint32 kPosNarrowFloat = 34;
inline constexpr quint32 kPosL1Int = 48;
inline constexpr quint32 kPosWideInt = 49;
inline constexpr quint32 kPosNarrowInt = 50;

/// Time status FINESTEERING, the normal state of a tracking receiver.
inline constexpr quint8 kTimeStatusFineSteering = 180;

/// Clock status VALID (MARKxTIME, TIME).
inline constexpr quint32 kClockValid = 0;

/// BDT = GPST - 14 s; BDT week 0 began at GPS week 1356 (2006-01-01). docs section 6.
inline constexpr double kBdsMinusGpsS = -14.0;
inline constexpr int kBdsWeekOffset = 1356;
inline constexpr double kSecondsPerWeek = 604800.0;
} // namespace novatel

/// CRC-32 of NovAtel and Unicore logs: reflected polynomial 0xEDB88320, init 0, no final XOR
/// (not zlib's crc32). ASCII: over the bytes between '#' and '*'; binary: from the first sync
/// byte to the end of the body.
quint32 novatelCrc32(QByteArrayView bytes);

/// GGA quality code (receiver-formats.md section 0) for a NovAtel/Unicore solution status and
/// position type: a solution that is not SOL_COMPUTED is "no fix".
int novatelFixQuality(quint32 solStatus, quint32 posType);

/// Numeric code of an ASCII enumeration field (SOL_COMPUTED, NARROW_INT, FINESTEERING, VALID...).
/// A field that is already a number is returned as that number. Nullopt for unknown names.
std::optional<quint32> novatelSolStatusCode(QByteArrayView text);
std::optional<quint32> novatelPosTypeCode(QByteArrayView text);
std::optional<quint8> novatelTimeStatusCode(QByteArrayView text);
std::optional<quint32> novatelClockStatusCode(QByteArrayView text);

/// Message ID of an ASCII log name with or without the trailing 'A' ("BESTPOSA", "MARK2TIME",
/// "UNIHEADINGA"); 0 for logs BrakeLab does not decode.
quint16 novatelMessageId(QByteArrayView name);

/// Event input (1..4) of a MARKxTIME/MARKxPOS message ID, 0 for other IDs.
int novatelMarkChannel(quint16 messageId);
bool novatelIsMarkTime(quint16 messageId);
bool novatelIsMarkPos(quint16 messageId);

/// Which receiver family wrote the header.
enum class NovatelDialect : quint8 { NovAtel, Unicore };
/// Time reference of the header time (Unicore may stamp BDS time).
enum class NovatelTimeRef : quint8 { Gps, Bds };

/// A decoded log header, ASCII or binary, NovAtel or Unicore.
struct NovatelHeader {
    NovatelDialect dialect = NovatelDialect::NovAtel;
    bool binary = false;
    bool shortHeader = false; ///< NovAtel '%' ASCII or AA 44 13 binary: week and time only
    quint16 messageId = 0; ///< 0 for a log BrakeLab does not decode
    QByteArrayView name; ///< ASCII only: the log name as written ("BESTPOSA")
    NovatelTimeRef timeRef = NovatelTimeRef::Gps;
    quint8 timeStatus = 0; ///< 20 UNKNOWN ... 180 FINESTEERING; 0 when not given
    quint32 week = 0; ///< week number in timeRef's own numbering as written
    double towS = std::numeric_limits<double>::quiet_NaN(); ///< seconds of week in timeRef
    quint32 receiverStatus = 0;
    std::optional<int> leapSeconds; ///< Unicore headers: GPS - UTC, s
    double outputDelayS = 0.0; ///< Unicore headers: output delay
    qsizetype bodyOffset = 0; ///< binary: where the body starts in the frame
    qsizetype bodyBytes = 0; ///< binary: body length from the header

    /// Header time on the GPS timeline, s since the GPS epoch. A BDS-stamped Unicore header is
    /// moved by +14 s; its week is taken as a BDT week when it is below 1356, otherwise as
    /// already GPS-numbered (receivers differ here; receiver-formats.md marks Unicore [verify]).
    double gpsTimeS() const;
    /// False for time status UNKNOWN (20), a zero or implausible week (>= 10000) or a time of
    /// week outside 0..604800 s, when the time tag means nothing.
    bool timeUsable() const;
};

/// One ASCII log split into header and body. The views point into the caller's frame.
struct NovatelAsciiLog {
    NovatelHeader header;
    QByteArrayView body; ///< between ';' and '*'
    quint32 crc = 0; ///< as printed after '*'
    bool crcValid = false; ///< printed CRC equals novatelCrc32 of the bytes between '#' and '*'
};

/// Splits one ASCII log (`#...;...*xxxxxxxx`, trailing CR/LF allowed; also `%` short headers)
/// and decodes its header. Nullopt when the frame is not shaped like a log.
std::optional<NovatelAsciiLog> parseNovatelAsciiLog(QByteArrayView frame);

/// Decodes the header of one binary frame (AA 44 12 / AA 44 13 / AA 44 B5) and checks that the
/// frame holds header + body + CRC. Does not check the CRC (see novatelBinaryCrcValid).
std::optional<NovatelHeader> parseNovatelBinaryHeader(QByteArrayView frame);

/// True when the 4 bytes after the body equal the CRC-32 of sync..body.
bool novatelBinaryCrcValid(QByteArrayView frame, const NovatelHeader &header);

/// BESTPOS / MARKxPOS (same layout). Height is above mean sea level; add the undulation for the
/// ellipsoidal height.
struct NovatelBestPos {
    quint32 solStatus = 0;
    quint32 posType = 0;
    double latDeg = 0.0;
    double lonDeg = 0.0;
    double hgtMslM = 0.0;
    double undulationM = 0.0; ///< geoid - ellipsoid separation
    quint32 datumId = 0; ///< 61 = WGS84
    double latSigmaM = 0.0;
    double lonSigmaM = 0.0;
    double hgtSigmaM = 0.0;
    double diffAgeS = 0.0;
    double solAgeS = 0.0;
    quint8 numSv = 0;
    quint8 numSolnSv = 0;
    quint8 numSolnL1Sv = 0;
    quint8 numSolnMultiSv = 0;
    quint8 extSolStat = 0;
    quint8 galBdsSigMask = 0; ///< "Galileo and BeiDou signals used" (NovAtel OEM7)
    quint8 gpsGloSigMask = 0; ///< "GPS and GLONASS signals used"

    double ellipsoidHeightM() const { return hgtMslM + undulationM; }
    int fixQuality() const { return novatelFixQuality(solStatus, posType); }
};

/// BESTVEL. The velocity is valid `latencyS` before the header time.
struct NovatelBestVel {
    quint32 solStatus = 0;
    quint32 velType = 0;
    double latencyS = 0.0;
    double diffAgeS = 0.0;
    double horSpeedMps = 0.0;
    double trkGndDeg = 0.0; ///< direction of motion, degrees from true north
    double vertSpeedMps = 0.0;
};

/// HEADING / HEADING2 / UNIHEADING: dual-antenna baseline, heading clockwise from true north,
/// base (primary) to rover (secondary) antenna.
struct NovatelHeading {
    quint32 solStatus = 0;
    quint32 posType = 0;
    double lengthM = 0.0;
    double headingDeg = 0.0;
    double pitchDeg = 0.0;
    double headingSigmaDeg = 0.0;
    double pitchSigmaDeg = 0.0;
    quint8 numSv = 0;
    quint8 numSolnSv = 0;

    bool valid() const { return solStatus == novatel::kSolComputed; }
    int fixQuality() const { return novatelFixQuality(solStatus, posType); }
};

/// MARKxTIME / MARKTIME: receiver clock at the mark's leading edge.
struct NovatelMarkTime {
    quint32 week = 0;
    double secondsS = 0.0; ///< receiver time of week at the mark
    double offsetS = 0.0; ///< receiver clock offset; GPS = seconds - offset
    double offsetStdS = 0.0;
    double utcOffsetS = 0.0; ///< UTC = GPS + utc offset (about -18 s)
    quint32 clockStatus = 0;

    /// GPS time of the mark, s since the GPS epoch.
    double gpsTimeS() const { return week * novatel::kSecondsPerWeek + secondsS - offsetS; }
};

/// TIME: clock model and the UTC offset.
struct NovatelTime {
    quint32 clockStatus = 0;
    double offsetS = 0.0;
    double offsetStdS = 0.0;
    double utcOffsetS = 0.0; ///< UTC - GPS, s (-18 since 2017)
    quint32 utcYear = 0;
    quint8 utcMonth = 0;
    quint8 utcDay = 0;
    quint8 utcHour = 0;
    quint8 utcMinute = 0;
    quint32 utcMs = 0;
    quint32 utcStatus = 0; ///< 0 INVALID, 1 VALID, 2 WARNING
};

/// ASCII bodies (the text between ';' and '*'). Nullopt on a missing or malformed field.
std::optional<NovatelBestPos> parseNovatelBestPosAscii(QByteArrayView body);
std::optional<NovatelBestVel> parseNovatelBestVelAscii(QByteArrayView body);
/// `twoStationIds`: HEADING2 carries rover and master IDs, HEADING/UNIHEADING only one.
std::optional<NovatelHeading> parseNovatelHeadingAscii(QByteArrayView body, bool twoStationIds);
std::optional<NovatelMarkTime> parseNovatelMarkTimeAscii(QByteArrayView body);
std::optional<NovatelTime> parseNovatelTimeAscii(QByteArrayView body);

/// Unicore BESTNAVA: the 21 BESTPOS fields followed by the BESTVEL fields.
struct UnicoreBestNav {
    NovatelBestPos pos;
    NovatelBestVel vel;
};
std::optional<UnicoreBestNav> parseUnicoreBestNavAscii(QByteArrayView body);

/// Binary bodies (header and CRC removed). Nullopt when the body is shorter than the layout.
std::optional<NovatelBestPos> parseNovatelBestPosBinary(QByteArrayView body);

/// NovAtel VERSION: the receiver card's component (type GPSCARD, else the first one).
struct NovatelVersion {
    QString model;     ///< "L12LRVA"
    QString serial;    ///< product serial number, "DAB07280012"
    QString hwVersion; ///< "OEMV3G-4.00-X2T": hardware platform - revision
    QString swVersion; ///< firmware, "3.301"
};
/// ASCII body: #comp, then per component type, "model", "psn", "hw version", "sw version",
/// "boot version", "comp date", "comp time".
std::optional<NovatelVersion> parseNovatelVersionAscii(QByteArrayView body);
/// Binary body: #comp u4, then 108 bytes per component: type u4 (1 GPSCARD), model char[16],
/// psn char[16], hw version char[16], sw version char[16], boot char[16], date/time char[12].
std::optional<NovatelVersion> parseNovatelVersionBinary(QByteArrayView body);
std::optional<NovatelBestVel> parseNovatelBestVelBinary(QByteArrayView body);
std::optional<NovatelHeading> parseNovatelHeadingBinary(QByteArrayView body, bool twoStationIds);
std::optional<NovatelMarkTime> parseNovatelMarkTimeBinary(QByteArrayView body);
std::optional<NovatelTime> parseNovatelTimeBinary(QByteArrayView body);

} // namespace brakelab::core::formats
