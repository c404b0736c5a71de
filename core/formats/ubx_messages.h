// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Pure payload parsers for the u-blox UBX messages BrakeLab needs (docs receiver-formats.md
// section 2). Every parser reads little-endian fields byte by byte from the payload (no struct
// casts), checks the payload length first and allocates nothing. Offsets: semuconsulting/pyubx2
// src/pyubx2/ubxtypes_get.py@bf9459f, cross-checked with KumarRobotics/ublox ublox_msgs/msg/.
// Raw integers are converted to SI (m, m/s, s) and degrees here, so the callers never see the
// receiver's scale factors.

#include <QByteArrayView>
#include <QtGlobal>

#include <cmath>
#include <QLatin1StringView>
#include <QString>
#include <QStringList>

#include <limits>
#include <optional>

namespace brakelab::core::formats {

/// UBX frame constants: `B5 62 class id len(u2) payload ck_a ck_b`.
namespace ubx {
inline constexpr quint8 kSync1 = 0xB5;
inline constexpr quint8 kSync2 = 0x62;
inline constexpr qsizetype kHeaderBytes = 6; ///< sync, class, id, length
inline constexpr qsizetype kOverheadBytes = 8; ///< header + 2 checksum bytes

inline constexpr quint8 kClassNav = 0x01;
inline constexpr quint8 kClassTim = 0x0D;
inline constexpr quint8 kIdNavPvt = 0x07;
inline constexpr quint8 kIdNavHpposllh = 0x14;
inline constexpr quint8 kIdNavTimegps = 0x20;
inline constexpr quint8 kIdNavTimels = 0x26;
inline constexpr quint8 kIdNavRelposned = 0x3C;
inline constexpr quint8 kIdTimTm2 = 0x03;
inline constexpr quint8 kClassMon = 0x0A;
inline constexpr quint8 kClassSec = 0x27;
inline constexpr quint8 kIdMonVer = 0x04;
inline constexpr quint8 kIdNavSat = 0x35;
inline constexpr quint8 kIdNavSig = 0x43;
inline constexpr quint8 kIdSecUniqid = 0x03;

inline constexpr qsizetype kNavPvtBytes = 92;
inline constexpr qsizetype kNavHpposllhBytes = 36;
inline constexpr qsizetype kNavRelposnedV0Bytes = 40;
inline constexpr qsizetype kNavRelposnedV1Bytes = 64;
inline constexpr qsizetype kNavTimegpsBytes = 16;
inline constexpr qsizetype kNavTimelsBytes = 24;
inline constexpr qsizetype kTimTm2Bytes = 28;

inline constexpr double kSecondsPerWeek = 604800.0;
} // namespace ubx

/// The two bytes of the UBX 8-bit Fletcher checksum (A += b; B += A, modulo 256).
struct UbxChecksum {
    quint8 a = 0;
    quint8 b = 0;
    friend bool operator==(const UbxChecksum &, const UbxChecksum &) = default;
};

/// MON-VER: software version (char[30]), hardware version (char[10]) and the extension strings
/// (char[30] each, e.g. "FWVER=HPG 1.32", "MOD=ZED-F9P", "PROTVER=27.31").
struct UbxMonVer {
    QString swVersion;
    QString hwVersion;
    QStringList extensions;
    /// The value of the extension "KEY=value", empty when absent.
    QString extension(QLatin1StringView key) const;
};
/// Nullopt when the payload is not 40 + 30·N bytes.
std::optional<UbxMonVer> parseUbxMonVer(QByteArrayView payload);

/// Fletcher checksum over `bytes`, which must be class, id, length and payload (no sync bytes).
UbxChecksum ubxChecksum(QByteArrayView bytes);

/// True when `frame` is one complete UBX frame (sync, header, payload, checksum) whose length
/// field matches its size and whose checksum is right.
bool ubxFrameValid(QByteArrayView frame);

/// UBX-NAV-PVT (0x01 0x07, 92 B): navigation solution of one epoch.
struct UbxNavPvt {
    quint32 iTowMs = 0; ///< GPS time of week of the epoch, ms
    quint16 year = 0; ///< UTC date and time (valid when validDate()/validTime())
    quint8 month = 0;
    quint8 day = 0;
    quint8 hour = 0;
    quint8 minute = 0;
    quint8 second = 0;
    quint8 valid = 0; ///< b0 validDate, b1 validTime, b2 fullyResolved
    quint32 tAccNs = 0;
    qint32 nanoNs = 0; ///< fraction of the UTC second, ns (may be negative)
    quint8 fixType = 0; ///< 0 none, 1 DR, 2 2D, 3 3D, 4 GNSS+DR, 5 time only
    quint8 flags = 0; ///< b0 gnssFixOK, b1 diffSoln, b5 headVehValid, b6-7 carrSoln
    quint8 flags2 = 0;
    quint8 numSv = 0;
    double lonDeg = 0.0;
    double latDeg = 0.0;
    double heightM = 0.0; ///< above the ellipsoid
    double hMslM = 0.0; ///< above mean sea level
    double hAccM = 0.0;
    double vAccM = 0.0;
    double velNMps = 0.0;
    double velEMps = 0.0;
    double velDMps = 0.0;
    double gSpeedMps = 0.0; ///< 2-D ground speed
    double headMotDeg = 0.0; ///< heading of motion (course over ground)
    double sAccMps = 0.0;
    double headAccDeg = 0.0;
    double pDop = 0.0;
    quint16 flags3 = 0; ///< b0 invalidLlh, b1-4 lastCorrectionAge
    double headVehDeg = 0.0; ///< vehicle heading, F9R sensor fusion only (headVehValid)
    double magDecDeg = 0.0;
    double magAccDeg = 0.0;

    bool validDate() const { return valid & 0x01; }
    bool validTime() const { return valid & 0x02; }
    bool fullyResolved() const { return valid & 0x04; }
    bool gnssFixOk() const { return flags & 0x01; }
    bool diffSoln() const { return flags & 0x02; }
    bool headVehValid() const { return flags & 0x20; }
    int carrSoln() const { return (flags >> 6) & 0x03; } ///< 0 none, 1 float, 2 fixed
    bool invalidLlh() const { return flags3 & 0x0001; }
    int lastCorrectionAgeCode() const { return (flags3 >> 1) & 0x0F; }
    /// Upper bound of the lastCorrectionAge interval, s; NaN when the receiver says "not
    /// available" (code 0). Interval table: u-blox F9 HPG interface description, NAV-PVT.
    double lastCorrectionAgeS() const;
    /// GGA quality code (receiver-formats.md section 0).
    int fixQuality() const;
};

/// UBX-NAV-HPPOSLLH (0x01 0x14, 36 B): high-precision geodetic position; the Hp parts are
/// already added.
struct UbxNavHpposllh {
    quint8 version = 0;
    quint8 flags = 0; ///< b0 invalidLlh
    quint32 iTowMs = 0;
    double lonDeg = 0.0; ///< lon * 1e-7 + lonHp * 1e-9
    double latDeg = 0.0;
    double heightM = 0.0; ///< ellipsoidal, height * 1e-3 + heightHp * 1e-4
    double hMslM = 0.0;
    double hAccM = 0.0;
    double vAccM = 0.0;

    bool invalidLlh() const { return flags & 0x01; }
};

/// UBX-NAV-RELPOSNED (0x01 0x3C): position relative to the reference station (static base) or,
/// in moving-base mode, the primary antenna. Version 1 (F9, 64 B) and version 0 (M8P, 40 B);
/// version 0 has neither length nor heading (they stay NaN).
struct UbxNavRelposned {
    quint8 version = 0;
    quint16 refStationId = 0;
    quint32 iTowMs = 0;
    double relPosNM = 0.0; ///< cm part + HP part (0.1 mm)
    double relPosEM = 0.0;
    double relPosDM = 0.0;
    double relPosLengthM = std::numeric_limits<double>::quiet_NaN();
    /// Baseline heading, degrees; NaN unless version 1 and relPosHeadingValid (flags b8).
    double relPosHeadingDeg = std::numeric_limits<double>::quiet_NaN();
    double accNM = 0.0;
    double accEM = 0.0;
    double accDM = 0.0;
    double accLengthM = std::numeric_limits<double>::quiet_NaN();
    double accHeadingDeg = std::numeric_limits<double>::quiet_NaN();
    quint32 flags = 0;

    bool gnssFixOk() const { return flags & 0x001; }
    bool diffSoln() const { return flags & 0x002; }
    bool relPosValid() const { return flags & 0x004; }
    int carrSoln() const { return int((flags >> 3) & 0x3); }
    bool isMoving() const { return flags & 0x020; }
    bool refPosMiss() const { return flags & 0x040; }
    bool refObsMiss() const { return flags & 0x080; }
    bool relPosHeadingValid() const { return version >= 1 && (flags & 0x100); }
    bool relPosNormalized() const { return version >= 1 && (flags & 0x200); }
    int fixQuality() const; ///< GGA quality code of the relative solution
};

/// UBX-NAV-TIMEGPS (0x01 0x20, 16 B): GPS week and the receiver's leap-second value.
struct UbxNavTimegps {
    quint32 iTowMs = 0;
    qint32 fTowNs = 0;
    qint16 week = 0;
    qint8 leapS = 0; ///< GPS - UTC, s
    quint8 valid = 0;
    quint32 tAccNs = 0;

    bool towValid() const { return valid & 0x01; }
    bool weekValid() const { return valid & 0x02; }
    bool leapSValid() const { return valid & 0x04; }
    /// Seconds since the GPS epoch (week * 604800 + iTOW + fTOW).
    double gpsTimeS() const { return week * ubx::kSecondsPerWeek + iTowMs * 1e-3 + fTowNs * 1e-9; }
};

/// UBX-NAV-TIMELS (0x01 0x26, 24 B): leap-second state and the next announced change.
struct UbxNavTimels {
    quint32 iTowMs = 0;
    quint8 version = 0;
    quint8 srcOfCurrLs = 0;
    qint8 currLs = 0; ///< GPS - UTC, s
    quint8 srcOfLsChange = 0;
    qint8 lsChange = 0;
    qint32 timeToLsEventS = 0;
    quint16 dateOfLsGpsWn = 0;
    quint16 dateOfLsGpsDn = 0;
    quint8 valid = 0;

    bool validCurrLs() const { return valid & 0x01; }
    bool validTimeToLsEvent() const { return valid & 0x02; }
};

/// UBX-TIM-TM2 (0x0D 0x03, 28 B): time mark on an EXTINT input (the brake-pedal switch).
struct UbxTimTm2 {
    /// Time base of the mark times (flags b3-4).
    enum class TimeBase : quint8 { Receiver = 0, Gnss = 1, Utc = 2, Reserved = 3 };

    quint8 channel = 0; ///< EXTINT number
    quint8 flags = 0;
    quint16 count = 0; ///< rising-edge counter
    quint16 wnR = 0;
    quint16 wnF = 0;
    quint32 towMsR = 0;
    quint32 towSubMsR = 0; ///< ns within the ms
    quint32 towMsF = 0;
    quint32 towSubMsF = 0;
    quint32 accEstNs = 0;

    bool runningMode() const { return flags & 0x01; }
    bool run() const { return flags & 0x02; }
    bool newFallingEdge() const { return flags & 0x04; }
    TimeBase timeBase() const { return TimeBase((flags >> 3) & 0x03); }
    bool utcAvailable() const { return flags & 0x20; }
    bool timeValid() const { return flags & 0x40; }
    bool newRisingEdge() const { return flags & 0x80; }
    /// A usable rising edge: time valid (b6) and a new rising edge (b7).
    bool hasRisingEdge() const { return timeValid() && newRisingEdge(); }
    /// Rising edge, s since the time base's epoch: wnR * 604800 + towMsR * 1e-3 + towSubMsR * 1e-9.
    double risingTimeS() const
    {
        return wnR * ubx::kSecondsPerWeek + towMsR * 1e-3 + towSubMsR * 1e-9;
    }
    /// The rising edge on the GPS timeline; a UTC time base is shifted by `leapSeconds`
    /// (GPS - UTC). The receiver time base is taken as GPS (u-blox aligns it to GPS time);
    /// the caller warns about it. Nullopt without a usable rising edge or for a reserved base.
    std::optional<double> risingGpsTimeS(int leapSeconds) const;
};

/// Payload parsers. `payload` is the payload only (no header, no checksum); a wrong length
/// (or an unknown RELPOSNED version) gives nullopt.
std::optional<UbxNavPvt> parseUbxNavPvt(QByteArrayView payload);
std::optional<UbxNavHpposllh> parseUbxNavHpposllh(QByteArrayView payload);
std::optional<UbxNavRelposned> parseUbxNavRelposned(QByteArrayView payload);
std::optional<UbxNavTimegps> parseUbxNavTimegps(QByteArrayView payload);
std::optional<UbxNavTimels> parseUbxNavTimels(QByteArrayView payload);
std::optional<UbxTimTm2> parseUbxTimTm2(QByteArrayView payload);

/// The payload length a known message must have, or -1 for messages BrakeLab does not decode.
/// NAV-RELPOSNED returns the version 1 length (version 0 is 40 B).
qsizetype ubxExpectedPayloadBytes(quint8 msgClass, quint8 msgId);

/// Short name ("NAV-PVT") of a message BrakeLab decodes, or nullptr.
const char *ubxMessageName(quint8 msgClass, quint8 msgId);

} // namespace brakelab::core::formats
