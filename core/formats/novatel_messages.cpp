// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/formats/novatel_messages.h"

#include "core/formats/le_reader.h"
#include "core/formats/checksums.h"
#include "core/model/gnss_epoch.h"

#include <array>
#include <bit>
#include <charconv>
#include <cstring>

namespace brakelab::core::formats {

namespace {

// ---- little-endian reads
// ---------------------------------------------------------------------


// ---- ASCII fields
// ----------------------------------------------------------------------------

/// Up to kMaxFields comma-separated fields of one header or body, as views. A field that starts
/// with '"' runs to the closing quote, so a quoted station ID may hold a comma.
class Fields
{
public:
    static constexpr int kMaxFields = 40;

    explicit Fields(QByteArrayView text)
    {
        qsizetype start = 0;
        const qsizetype n = text.size();
        while (m_count < kMaxFields) {
            qsizetype i = start;
            if (i < n && text[i] == '"') {
                ++i;
                while (i < n && text[i] != '"')
                    ++i;
                if (i < n)
                    ++i;
            }
            while (i < n && text[i] != ',')
                ++i;
            m_fields[m_count++] = text.sliced(start, i - start);
            if (i >= n)
                break;
            start = i + 1;
        }
    }

    int size() const { return m_count; }
    QByteArrayView operator[](int i) const { return i < m_count ? m_fields[i] : QByteArrayView(); }

private:
    std::array<QByteArrayView, kMaxFields> m_fields {};
    int m_count = 0;
};

std::optional<double> toDouble(QByteArrayView f)
{
    if (!f.isEmpty() && f[0] == '+')
        f = f.sliced(1);
    if (f.isEmpty())
        return std::nullopt;
    double v = 0.0;
    const auto res = std::from_chars(f.data(), f.data() + f.size(), v);
    if (res.ec != std::errc() || res.ptr != f.data() + f.size() || !std::isfinite(v))
        return std::nullopt;
    return v;
}

template <typename T> std::optional<T> toInt(QByteArrayView f, int base = 10)
{
    if (!f.isEmpty() && f[0] == '+')
        f = f.sliced(1);
    if (f.isEmpty())
        return std::nullopt;
    T v = 0;
    const auto res = std::from_chars(f.data(), f.data() + f.size(), v, base);
    if (res.ec != std::errc() || res.ptr != f.data() + f.size())
        return std::nullopt;
    return v;
}

struct NamedCode {
    const char *name;
    quint32 code;
};

std::optional<quint32> lookup(QByteArrayView text, const NamedCode *table, std::size_t n)
{
    if (const auto num = toInt<quint32>(text))
        return num;
    for (std::size_t i = 0; i < n; ++i) {
        if (text == QByteArrayView(table[i].name))
            return table[i].code;
    }
    return std::nullopt;
}

// NovAtel OEM7 enumerations (OEM7 Commands and Logs Reference, BESTPOS tables "Solution
// Status", "Position or Velocity Type"; novatel_oem7_driver
// PositionOrVelocityType.msg@0c0e135).
constexpr NamedCode kSolStatus[] = {
    { "SOL_COMPUTED", 0 },
    { "INSUFFICIENT_OBS", 1 },
    { "NO_CONVERGENCE", 2 },
    { "SINGULARITY", 3 },
    { "COV_TRACE", 4 },
    { "TEST_DIST", 5 },
    { "COLD_START", 6 },
    { "V_H_LIMIT", 7 },
    { "VARIANCE", 8 },
    { "RESIDUALS", 9 },
    { "INTEGRITY_WARNING", 13 },
    { "PENDING", 18 },
    { "INVALID_FIX", 19 },
    { "UNAUTHORIZED", 20 },
    { "INVALID_RATE", 22 },
};

constexpr NamedCode kPosType[] = {
    { "NONE", 0 },
    { "FIXEDPOS", 1 },
    { "FIXEDHEIGHT", 2 },
    { "DOPPLER_VELOCITY", 8 },
    { "SINGLE", 16 },
    { "PSRDIFF", 17 },
    { "WAAS", 18 },
    { "SBAS", 18 },
    { "PROPAGATED", 19 },
    { "L1_FLOAT", 32 },
    { "IONOFREE_FLOAT", 33 },
    { "NARROW_FLOAT", 34 },
    { "L1_INT", 48 },
    { "WIDE_INT", 49 },
    { "NARROW_INT", 50 },
    { "RTK_DIRECT_INS", 51 },
    { "INS_SBAS", 52 },
    { "INS", 52 },
    { "INS_PSRSP", 53 },
    { "INS_PSRDIFF", 54 },
    { "INS_RTKFLOAT", 55 },
    { "INS_RTKFIXED", 56 },
    { "PPP_CONVERGING", 68 },
    { "PPP", 69 },
    { "OPERATIONAL", 70 },
    { "WARNING", 71 },
    { "OUT_OF_BOUNDS", 72 },
    { "INS_PPP_CONVERGING", 73 },
    { "INS_PPP", 74 },
    { "PPP_BASIC_CONVERGING", 77 },
    { "PPP_BASIC", 78 },
    { "INS_PPP_BASIC_CONVERGING", 79 },
    { "INS_PPP_BASIC", 80 },
};

constexpr NamedCode kTimeStatus[] = {
    { "UNKNOWN", 20 },
    { "APPROXIMATE", 60 },
    { "COARSEADJUSTING", 80 },
    { "COARSE", 100 },
    { "COARSESTEERING", 120 },
    { "FREEWHEELING", 130 },
    { "FINEADJUSTING", 140 },
    { "FINE", 160 },
    { "FINEBACKUPSTEERING", 170 },
    { "FINESTEERING", 180 },
    { "SATTIME", 200 },
};

constexpr NamedCode kClockStatus[] = {
    { "VALID", 0 },
    { "CONVERGING", 1 },
    { "ITERATING", 2 },
    { "INVALID", 3 },
    { "ERROR", 4 },
};

constexpr NamedCode kUtcStatus[] = { { "INVALID", 0 }, { "VALID", 1 }, { "WARNING", 2 } };

constexpr NamedCode kDatum[] = { { "WGS84", 61 } };

struct NamedId {
    const char *name; // without the trailing 'A'
    quint16 id;
};

constexpr NamedId kMessageIds[] = {
    { "BESTPOS", novatel::kIdBestPos },
    { "BESTVEL", novatel::kIdBestVel },
    { "TIME", novatel::kIdTime },
    { "MARKPOS", novatel::kIdMarkPos },
    { "MARK1POS", novatel::kIdMarkPos },
    { "MARKTIME", novatel::kIdMarkTime },
    { "MARK2POS", novatel::kIdMark2Pos },
    { "MARK2TIME", novatel::kIdMark2Time },
    { "HEADING", novatel::kIdHeading },
    { "UNIHEADING", novatel::kIdUniHeading },
    { "MARK3TIME", novatel::kIdMark3Time },
    { "MARK4TIME", novatel::kIdMark4Time },
    { "MARK1TIME", novatel::kIdMark1Time },
    { "HEADING2", novatel::kIdHeading2 },
    { "MARK3POS", novatel::kIdMark3Pos },
    { "MARK4POS", novatel::kIdMark4Pos },
    { "BESTNAV", novatel::kIdBestNav },
    { "VERSION", novatel::kIdVersion },
};

bool isUnicoreTimeRef(QByteArrayView f)
{
    return f == QByteArrayView("GPS") || f == QByteArrayView("BDS") || f == QByteArrayView("GPST")
        || f == QByteArrayView("BDST");
}

std::optional<NovatelHeader> parseAsciiHeader(QByteArrayView text, bool shortHeader)
{
    const Fields f(text);
    NovatelHeader h;
    h.name = f[0];
    h.messageId = novatelMessageId(h.name);
    if (h.name.isEmpty())
        return std::nullopt;
    if (shortHeader) {
        // %NAMEA,week,seconds
        const auto week = toInt<quint32>(f[1]);
        const auto tow = toDouble(f[2]);
        if (f.size() < 3 || !week || !tow)
            return std::nullopt;
        h.shortHeader = true;
        h.week = *week;
        h.towS = *tow;
        return h;
    }
    if (f.size() < 10)
        return std::nullopt;
    if (isUnicoreTimeRef(f[2])) {
        // #NAMEA,cpuidle,GPS|BDS,timestatus,week,ms,reserved,version,leap,delay
        h.dialect = NovatelDialect::Unicore;
        h.timeRef = f[2].startsWith("BDS") ? NovatelTimeRef::Bds : NovatelTimeRef::Gps;
        const auto ts = novatelTimeStatusCode(f[3]);
        const auto week = toInt<quint32>(f[4]);
        const auto ms = toInt<quint64>(f[5]);
        if (!week || !ms)
            return std::nullopt;
        h.timeStatus = ts.value_or(0);
        h.week = *week;
        h.towS = double(*ms) * 1e-3;
        if (const auto leap = toInt<int>(f[8]))
            h.leapSeconds = *leap;
        if (const auto delay = toDouble(f[9]))
            h.outputDelayS = *delay * 1e-3;
        return h;
    }
    // #NAMEA,port,seq,idle,timestatus,week,seconds,rxstatus,reserved,swver
    const auto ts = novatelTimeStatusCode(f[4]);
    const auto week = toInt<quint32>(f[5]);
    const auto tow = toDouble(f[6]);
    if (!week || !tow)
        return std::nullopt;
    h.timeStatus = ts.value_or(0);
    h.week = *week;
    h.towS = *tow;
    h.receiverStatus = toInt<quint32>(f[7], 16).value_or(0);
    return h;
}

} // namespace

quint32 novatelCrc32(QByteArrayView bytes)
{
    return novatelCrc32Range(bytes.data(), bytes.data() + bytes.size());
}

int novatelFixQuality(quint32 solStatus, quint32 posType)
{
    if (solStatus != novatel::kSolComputed)
        return fix::kNone;
    switch (posType) {
    case novatel::kPosNarrowInt:
    case novatel::kPosL1Int:
    case novatel::kPosWideInt:
        return fix::kRtkFixed;
    case novatel::kPosNarrowFloat:
    case novatel::kPosL1Float:
        return fix::kRtkFloat;
    case novatel::kPosSingle:
        return fix::kAutonomous;
    case novatel::kPosPsrDiff:
        return fix::kDifferential;
    default:
        return fix::kNone;
    }
}

std::optional<quint32> novatelSolStatusCode(QByteArrayView text)
{
    return lookup(text, kSolStatus, std::size(kSolStatus));
}

std::optional<quint32> novatelPosTypeCode(QByteArrayView text)
{
    return lookup(text, kPosType, std::size(kPosType));
}

std::optional<quint8> novatelTimeStatusCode(QByteArrayView text)
{
    const auto v = lookup(text, kTimeStatus, std::size(kTimeStatus));
    if (!v || *v > 255)
        return std::nullopt;
    return quint8(*v);
}

std::optional<quint32> novatelClockStatusCode(QByteArrayView text)
{
    return lookup(text, kClockStatus, std::size(kClockStatus));
}

quint16 novatelMessageId(QByteArrayView name)
{
    if (!name.isEmpty() && (name[0] == '#' || name[0] == '%'))
        name = name.sliced(1);
    // Binary and abbreviated names are never passed here; strip the ASCII suffix 'A'.
    for (const NamedId &n : kMessageIds) {
        const QByteArrayView candidate(n.name);
        if (name == candidate
            || (name.size() == candidate.size() + 1 && name.startsWith(candidate)
                && name.back() == 'A'))
            return n.id;
    }
    return 0;
}

int novatelMarkChannel(quint16 messageId)
{
    switch (messageId) {
    case novatel::kIdMarkTime:
    case novatel::kIdMark1Time:
    case novatel::kIdMarkPos:
        return 1;
    case novatel::kIdMark2Time:
    case novatel::kIdMark2Pos:
        return 2;
    case novatel::kIdMark3Time:
    case novatel::kIdMark3Pos:
        return 3;
    case novatel::kIdMark4Time:
    case novatel::kIdMark4Pos:
        return 4;
    default:
        return 0;
    }
}

bool novatelIsMarkTime(quint16 id)
{
    return id == novatel::kIdMarkTime || id == novatel::kIdMark1Time || id == novatel::kIdMark2Time
        || id == novatel::kIdMark3Time || id == novatel::kIdMark4Time;
}

bool novatelIsMarkPos(quint16 id)
{
    return id == novatel::kIdMarkPos || id == novatel::kIdMark2Pos || id == novatel::kIdMark3Pos
        || id == novatel::kIdMark4Pos;
}

double NovatelHeader::gpsTimeS() const
{
    if (timeRef == NovatelTimeRef::Bds) {
        // BDT week numbers count from 2006 (GPS week 1356) and stay far below it for decades,
        // so a week below 1356 is a BDT week; a larger one is already GPS-numbered.
        const double weekGps = week < quint32(novatel::kBdsWeekOffset)
            ? double(week) + novatel::kBdsWeekOffset
            : double(week);
        return weekGps * novatel::kSecondsPerWeek + towS - novatel::kBdsMinusGpsS;
    }
    return double(week) * novatel::kSecondsPerWeek + towS;
}

bool NovatelHeader::timeUsable() const
{
    // The week bound (GPS week 10000 is in 2171) also keeps the ns arithmetic of the callers
    // far from overflow whatever a corrupt header says.
    return week != 0 && week < 10000 && std::isfinite(towS) && towS >= 0.0
        && towS <= novatel::kSecondsPerWeek && timeStatus != 20;
}

std::optional<NovatelAsciiLog> parseNovatelAsciiLog(QByteArrayView frame)
{
    while (!frame.isEmpty() && (frame.back() == '\n' || frame.back() == '\r'))
        frame.chop(1);
    if (frame.size() < 2 || (frame[0] != '#' && frame[0] != '%'))
        return std::nullopt;
    const qsizetype star = frame.lastIndexOf('*');
    const qsizetype semi = frame.indexOf(';');
    if (star < 0 || semi < 0 || semi > star)
        return std::nullopt;
    const QByteArrayView crcText = frame.sliced(star + 1);
    const auto crc = toInt<quint32>(crcText, 16);
    if (crcText.size() != 8 || !crc)
        return std::nullopt;
    auto header = parseAsciiHeader(frame.sliced(1, semi - 1), frame[0] == '%');
    if (!header)
        return std::nullopt;
    NovatelAsciiLog log;
    log.header = *header;
    log.body = frame.sliced(semi + 1, star - semi - 1);
    log.crc = *crc;
    log.crcValid = novatelCrc32(frame.sliced(1, star - 1)) == *crc;
    return log;
}

std::optional<NovatelHeader> parseNovatelBinaryHeader(QByteArrayView frame)
{
    const LeReader r(frame);
    if (frame.size() < novatel::kShortHeaderBytes || r.u1(0) != novatel::kSync1
        || r.u1(1) != novatel::kSync2)
        return std::nullopt;
    NovatelHeader h;
    h.binary = true;
    switch (r.u1(2)) {
    case novatel::kSync3Long:
        if (frame.size() < novatel::kLongHeaderBytes)
            return std::nullopt;
        h.bodyOffset = r.u1(3); // header length field (28 today; newer firmware may grow it)
        if (h.bodyOffset < novatel::kLongHeaderBytes)
            return std::nullopt;
        h.messageId = r.u2(4);
        h.bodyBytes = r.u2(8);
        h.timeStatus = r.u1(13);
        h.week = r.u2(14);
        h.towS = r.u4(16) * 1e-3;
        h.receiverStatus = r.u4(20);
        break;
    case novatel::kSync3Short:
        h.shortHeader = true;
        h.bodyOffset = novatel::kShortHeaderBytes;
        h.bodyBytes = r.u1(3);
        h.messageId = r.u2(4);
        h.week = r.u2(6);
        h.towS = r.u4(8) * 1e-3;
        break;
    case novatel::kSync3Unicore:
        if (frame.size() < novatel::kUnicoreHeaderBytes)
            return std::nullopt;
        h.dialect = NovatelDialect::Unicore;
        h.bodyOffset = novatel::kUnicoreHeaderBytes;
        h.messageId = r.u2(4);
        h.bodyBytes = r.u2(6);
        h.timeRef = r.u1(8) == 1 ? NovatelTimeRef::Bds : NovatelTimeRef::Gps;
        h.timeStatus = r.u1(9);
        h.week = r.u2(10);
        h.towS = r.u4(12) * 1e-3;
        h.leapSeconds = int(r.u1(21));
        h.outputDelayS = r.u2(22) * 1e-3;
        break;
    default:
        return std::nullopt;
    }
    if (frame.size() < h.bodyOffset + h.bodyBytes + novatel::kCrcBytes)
        return std::nullopt;
    return h;
}

bool novatelBinaryCrcValid(QByteArrayView frame, const NovatelHeader &header)
{
    const qsizetype end = header.bodyOffset + header.bodyBytes;
    if (frame.size() < end + novatel::kCrcBytes)
        return false;
    return novatelCrc32(frame.first(end)) == LeReader(frame).u4(end);
}

// ---- ASCII bodies ----------------------------------------------------------------------------

std::optional<NovatelBestPos> parseNovatelBestPosAscii(QByteArrayView body)
{
    // sol stat, pos type, lat, lon, hgt, undulation, datum, σlat, σlon, σhgt, stn id, diff age,
    // sol age, #SVs, #solnSVs, #solnL1SVs, #solnMultiSVs, reserved, ext sol stat, masks x2
    const Fields f(body);
    if (f.size() < 17)
        return std::nullopt;
    const auto sol = novatelSolStatusCode(f[0]);
    const auto pos = novatelPosTypeCode(f[1]);
    const auto lat = toDouble(f[2]);
    const auto lon = toDouble(f[3]);
    const auto hgt = toDouble(f[4]);
    const auto und = toDouble(f[5]);
    if (!sol || !pos || !lat || !lon || !hgt || !und)
        return std::nullopt;
    NovatelBestPos m;
    m.solStatus = *sol;
    m.posType = *pos;
    m.latDeg = *lat;
    m.lonDeg = *lon;
    m.hgtMslM = *hgt;
    m.undulationM = *und;
    m.datumId = lookup(f[6], kDatum, std::size(kDatum)).value_or(0);
    m.latSigmaM = toDouble(f[7]).value_or(kNaN);
    m.lonSigmaM = toDouble(f[8]).value_or(kNaN);
    m.hgtSigmaM = toDouble(f[9]).value_or(kNaN);
    m.diffAgeS = toDouble(f[11]).value_or(kNaN);
    m.solAgeS = toDouble(f[12]).value_or(kNaN);
    m.numSv = toInt<quint8>(f[13]).value_or(0);
    m.numSolnSv = toInt<quint8>(f[14]).value_or(0);
    m.numSolnL1Sv = toInt<quint8>(f[15]).value_or(0);
    m.numSolnMultiSv = toInt<quint8>(f[16]).value_or(0);
    m.extSolStat = toInt<quint8>(f[18], 16).value_or(0);
    m.galBdsSigMask = toInt<quint8>(f[19], 16).value_or(0);
    m.gpsGloSigMask = toInt<quint8>(f[20], 16).value_or(0);
    return m;
}

std::optional<NovatelBestVel> parseNovatelBestVelAscii(QByteArrayView body)
{
    // sol stat, vel type, latency, diff age, hor spd, trk gnd, vert spd, reserved
    const Fields f(body);
    if (f.size() < 7)
        return std::nullopt;
    const auto sol = novatelSolStatusCode(f[0]);
    const auto type = novatelPosTypeCode(f[1]);
    const auto latency = toDouble(f[2]);
    const auto age = toDouble(f[3]);
    const auto hor = toDouble(f[4]);
    const auto trk = toDouble(f[5]);
    const auto vert = toDouble(f[6]);
    if (!sol || !type || !latency || !hor || !trk || !vert)
        return std::nullopt;
    NovatelBestVel m;
    m.solStatus = *sol;
    m.velType = *type;
    m.latencyS = *latency;
    m.diffAgeS = age.value_or(kNaN);
    m.horSpeedMps = *hor;
    m.trkGndDeg = *trk;
    m.vertSpeedMps = *vert;
    return m;
}

std::optional<NovatelHeading> parseNovatelHeadingAscii(QByteArrayView body, bool twoStationIds)
{
    // sol stat, pos type, length, heading, pitch, reserved, σhdg, σpitch, stn id(s), #SVs,
    // #solnSVs, ...
    const Fields f(body);
    const int svAt = twoStationIds ? 10 : 9;
    if (f.size() < 8)
        return std::nullopt;
    const auto sol = novatelSolStatusCode(f[0]);
    const auto pos = novatelPosTypeCode(f[1]);
    const auto length = toDouble(f[2]);
    const auto heading = toDouble(f[3]);
    const auto pitch = toDouble(f[4]);
    if (!sol || !pos || !length || !heading || !pitch)
        return std::nullopt;
    NovatelHeading m;
    m.solStatus = *sol;
    m.posType = *pos;
    m.lengthM = *length;
    m.headingDeg = *heading;
    m.pitchDeg = *pitch;
    m.headingSigmaDeg = toDouble(f[6]).value_or(kNaN);
    m.pitchSigmaDeg = toDouble(f[7]).value_or(kNaN);
    m.numSv = toInt<quint8>(f[svAt]).value_or(0);
    m.numSolnSv = toInt<quint8>(f[svAt + 1]).value_or(0);
    return m;
}

std::optional<NovatelMarkTime> parseNovatelMarkTimeAscii(QByteArrayView body)
{
    // week, seconds, offset, offset std, utc offset, status
    const Fields f(body);
    if (f.size() < 6)
        return std::nullopt;
    const auto week = toInt<quint32>(f[0]);
    const auto seconds = toDouble(f[1]);
    const auto offset = toDouble(f[2]);
    const auto offsetStd = toDouble(f[3]);
    const auto utc = toDouble(f[4]);
    const auto status = novatelClockStatusCode(f[5]);
    if (!week || !seconds || !offset || !utc || !status)
        return std::nullopt;
    NovatelMarkTime m;
    m.week = *week;
    m.secondsS = *seconds;
    m.offsetS = *offset;
    m.offsetStdS = offsetStd.value_or(kNaN);
    m.utcOffsetS = *utc;
    m.clockStatus = *status;
    return m;
}

std::optional<NovatelTime> parseNovatelTimeAscii(QByteArrayView body)
{
    // clock status, offset, offset std, utc offset, year, month, day, hour, min, ms, utc status
    const Fields f(body);
    if (f.size() < 11)
        return std::nullopt;
    const auto clock = novatelClockStatusCode(f[0]);
    const auto offset = toDouble(f[1]);
    const auto utc = toDouble(f[3]);
    const auto utcStatus = lookup(f[10], kUtcStatus, std::size(kUtcStatus));
    if (!clock || !offset || !utc || !utcStatus)
        return std::nullopt;
    NovatelTime m;
    m.clockStatus = *clock;
    m.offsetS = *offset;
    m.offsetStdS = toDouble(f[2]).value_or(kNaN);
    m.utcOffsetS = *utc;
    m.utcYear = toInt<quint32>(f[4]).value_or(0);
    m.utcMonth = toInt<quint8>(f[5]).value_or(0);
    m.utcDay = toInt<quint8>(f[6]).value_or(0);
    m.utcHour = toInt<quint8>(f[7]).value_or(0);
    m.utcMinute = toInt<quint8>(f[8]).value_or(0);
    m.utcMs = toInt<quint32>(f[9]).value_or(0);
    m.utcStatus = *utcStatus;
    return m;
}

std::optional<UnicoreBestNav> parseUnicoreBestNavAscii(QByteArrayView body)
{
    // The velocity part starts after the 21st field of the position part.
    constexpr int kPosFields = 21;
    qsizetype at = 0;
    for (int commas = 0; commas < kPosFields; ++at) {
        if (at >= body.size())
            return std::nullopt;
        if (body[at] == '"') { // quoted station ID
            const qsizetype close = body.indexOf('"', at + 1);
            if (close < 0)
                return std::nullopt;
            at = close;
        } else if (body[at] == ',') {
            ++commas;
        }
    }
    const auto pos = parseNovatelBestPosAscii(body.first(at - 1));
    const auto vel = parseNovatelBestVelAscii(body.sliced(at));
    if (!pos || !vel)
        return std::nullopt;
    return UnicoreBestNav { *pos, *vel };
}

// ---- binary bodies ---------------------------------------------------------------------------

std::optional<NovatelBestPos> parseNovatelBestPosBinary(QByteArrayView body)
{
    if (body.size() < 72)
        return std::nullopt;
    const LeReader r(body);
    NovatelBestPos m;
    m.solStatus = r.u4(0);
    m.posType = r.u4(4);
    m.latDeg = r.f8(8);
    m.lonDeg = r.f8(16);
    m.hgtMslM = r.f8(24);
    m.undulationM = r.f4(32);
    m.datumId = r.u4(36);
    m.latSigmaM = r.f4(40);
    m.lonSigmaM = r.f4(44);
    m.hgtSigmaM = r.f4(48);
    m.diffAgeS = r.f4(56);
    m.solAgeS = r.f4(60);
    m.numSv = r.u1(64);
    m.numSolnSv = r.u1(65);
    m.numSolnL1Sv = r.u1(66);
    m.numSolnMultiSv = r.u1(67);
    m.extSolStat = r.u1(69);
    m.galBdsSigMask = r.u1(70);
    m.gpsGloSigMask = r.u1(71);
    if (!std::isfinite(m.latDeg) || !std::isfinite(m.lonDeg) || !std::isfinite(m.hgtMslM))
        return std::nullopt;
    return m;
}

std::optional<NovatelBestVel> parseNovatelBestVelBinary(QByteArrayView body)
{
    if (body.size() < 44)
        return std::nullopt;
    const LeReader r(body);
    NovatelBestVel m;
    m.solStatus = r.u4(0);
    m.velType = r.u4(4);
    m.latencyS = r.f4(8);
    m.diffAgeS = r.f4(12);
    m.horSpeedMps = r.f8(16);
    m.trkGndDeg = r.f8(24);
    m.vertSpeedMps = r.f8(32);
    return m;
}

std::optional<NovatelHeading> parseNovatelHeadingBinary(QByteArrayView body, bool twoStationIds)
{
    // HEADING2 (48 B) has rover and master IDs at 32/36 and #SVs at 40; HEADING and UNIHEADING
    // (44 B) one ID at 32 and #SVs at 36.
    const qsizetype svAt = twoStationIds ? 40 : 36;
    if (body.size() < (twoStationIds ? 48 : 44))
        return std::nullopt;
    const LeReader r(body);
    NovatelHeading m;
    m.solStatus = r.u4(0);
    m.posType = r.u4(4);
    m.lengthM = r.f4(8);
    m.headingDeg = r.f4(12);
    m.pitchDeg = r.f4(16);
    m.headingSigmaDeg = r.f4(24);
    m.pitchSigmaDeg = r.f4(28);
    m.numSv = r.u1(svAt);
    m.numSolnSv = r.u1(svAt + 1);
    return m;
}

std::optional<NovatelMarkTime> parseNovatelMarkTimeBinary(QByteArrayView body)
{
    // week Ulong @0, seconds Double @4, offset @12, offset std @20, utc offset @28, status @36
    if (body.size() < 40)
        return std::nullopt;
    const LeReader r(body);
    NovatelMarkTime m;
    m.week = r.u4(0);
    m.secondsS = r.f8(4);
    m.offsetS = r.f8(12);
    m.offsetStdS = r.f8(20);
    m.utcOffsetS = r.f8(28);
    m.clockStatus = r.u4(36);
    if (!std::isfinite(m.secondsS) || !std::isfinite(m.offsetS))
        return std::nullopt;
    return m;
}

std::optional<NovatelTime> parseNovatelTimeBinary(QByteArrayView body)
{
    if (body.size() < 44)
        return std::nullopt;
    const LeReader r(body);
    NovatelTime m;
    m.clockStatus = r.u4(0);
    m.offsetS = r.f8(4);
    m.offsetStdS = r.f8(12);
    m.utcOffsetS = r.f8(20);
    m.utcYear = r.u4(28);
    m.utcMonth = r.u1(32);
    m.utcDay = r.u1(33);
    m.utcHour = r.u1(34);
    m.utcMinute = r.u1(35);
    m.utcMs = r.u4(36);
    m.utcStatus = r.u4(40);
    return m;
}

// ---- VERSION -------------------------------------------------------------------------------

namespace {
QString unquoted(QByteArrayView f)
{
    f = f.trimmed();
    if (f.size() >= 2 && f.front() == '"' && f.back() == '"')
        f = f.sliced(1, f.size() - 2);
    return QString::fromLatin1(f).trimmed();
}

QString charField(QByteArrayView body, qsizetype at, qsizetype size)
{
    QByteArrayView f = body.sliced(at, size);
    const qsizetype nul = f.indexOf('\0');
    if (nul >= 0)
        f = f.first(nul);
    return QString::fromLatin1(f).trimmed();
}
} // namespace

std::optional<NovatelVersion> parseNovatelVersionAscii(QByteArrayView body)
{
    const Fields f(body);
    const auto comps = toInt<int>(f[0]);
    if (!comps || *comps < 1 || f.size() < 1 + 8)
        return std::nullopt;
    int pick = -1;
    for (int c = 0; c < *comps && 1 + 8 * c + 8 <= f.size(); ++c) {
        if (pick < 0 || f[1 + 8 * c] == QByteArrayView("GPSCARD")) {
            const bool card = f[1 + 8 * c] == QByteArrayView("GPSCARD");
            pick = c;
            if (card)
                break;
        }
    }
    if (pick < 0)
        return std::nullopt;
    const int at = 1 + 8 * pick;
    NovatelVersion v;
    v.model = unquoted(f[at + 1]);
    v.serial = unquoted(f[at + 2]);
    v.hwVersion = unquoted(f[at + 3]);
    v.swVersion = unquoted(f[at + 4]);
    return v;
}

std::optional<NovatelVersion> parseNovatelVersionBinary(QByteArrayView body)
{
    constexpr qsizetype kComp = 108;
    if (body.size() < 4 + kComp)
        return std::nullopt;
    const LeReader r(body);
    const quint32 comps = r.u4(0);
    if (comps < 1 || qsizetype(comps) > (body.size() - 4) / kComp)
        return std::nullopt;
    qsizetype at = 4;
    for (quint32 c = 0; c < comps; ++c)
        if (r.u4(4 + qsizetype(c) * kComp) == 1) { // GPSCARD
            at = 4 + qsizetype(c) * kComp;
            break;
        }
    NovatelVersion v;
    v.model = charField(body, at + 4, 16);
    v.serial = charField(body, at + 20, 16);
    v.hwVersion = charField(body, at + 36, 16);
    v.swVersion = charField(body, at + 52, 16);
    return v;
}

} // namespace brakelab::core::formats
