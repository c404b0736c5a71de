// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/sim/sim_writers.h"

#include "core/formats/checksums.h"
#include "core/formats/sbf_decoder.h"

#include <GeographicLib/LocalCartesian.hpp>

#include <QDate>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <bit>
#include <numbers>

namespace brakelab::core::sim {

namespace {

    constexpr double kDegToRad = std::numbers::pi / 180.0;
    constexpr double kWeekS = 604800.0;
    constexpr double kKnotMps = 1852.0 / 3600.0;

    // printf into a QByteArray (the NMEA/NovAtel fields are plain ASCII numbers).
    template <typename... Args> QByteArray fmt(const char *format, Args... args)
    {
        char buf[256];
        const int n = std::snprintf(buf, sizeof buf, format, args...);
        return QByteArray(buf, std::clamp(n, 0, int(sizeof buf) - 1));
    }

    struct Geodetic {
        double latDeg = kNaN, lonDeg = kNaN, heightM = kNaN;
        bool valid() const
        {
            return std::isfinite(latDeg) && std::isfinite(lonDeg) && std::isfinite(heightM);
        }
    };

    // The epoch's geodetic position, or one derived from ENU and the run's origin.
    class GeodeticSource
    {
    public:
        explicit GeodeticSource(const RecordedRun &run)
        {
            if (run.origin.valid())
                m_local.Reset(run.origin.latDeg, run.origin.lonDeg, run.origin.heightM);
            m_haveOrigin = run.origin.valid();
        }
        Geodetic of(const GnssEpoch &e) const
        {
            Geodetic g { e.latDeg, e.lonDeg, e.heightM };
            if (!g.valid() && m_haveOrigin && e.hasPosition())
                m_local.Reverse(e.eastM, e.northM, e.upM, g.latDeg, g.lonDeg, g.heightM);
            return g;
        }

    private:
        GeographicLib::LocalCartesian m_local;
        bool m_haveOrigin = false;
    };

    double absoluteGps(const RecordedRun &run, double timeS, const WriterOptions &o)
    {
        return run.absoluteTime ? timeS : o.gpsDayStartS + timeS;
    }

    // GPS week and seconds of week, rounded to the given number of decimals first so that e.g.
    // 604799.9999 never prints as 604800.000.
    struct WeekTime {
        int week = 0;
        double towS = 0.0;
    };

    WeekTime weekTime(double gpsS, int decimals)
    {
        const double scale = std::pow(10.0, decimals);
        const qint64 units = qint64(std::llround(gpsS * scale));
        const qint64 perWeek = qint64(std::llround(kWeekS * scale));
        WeekTime w;
        w.week = int(units / perWeek);
        w.towS = double(units % perWeek) / scale;
        return w;
    }

    // UTC calendar of a GPS time, at centisecond resolution.
    struct UtcTime {
        QDate date;
        int hour = 0, minute = 0, second = 0, centi = 0;
    };

    UtcTime utcOf(double gpsS, int leapS)
    {
        const double utc = gpsS - leapS; // seconds since 1980-01-06 00:00 UTC on the UTC scale
        const qint64 cs = qint64(std::llround(utc * 100.0));
        const qint64 days = cs / 8640000;
        qint64 rest = cs % 8640000;
        UtcTime u;
        u.date = QDate(1980, 1, 6).addDays(days);
        u.hour = int(rest / 360000);
        rest %= 360000;
        u.minute = int(rest / 6000);
        rest %= 6000;
        u.second = int(rest / 100);
        u.centi = int(rest % 100);
        return u;
    }

    QByteArray nmeaTime(const UtcTime &u)
    {
        return fmt("%02d%02d%02d.%02d", u.hour, u.minute, u.second, u.centi);
    }

    // ddmm.mmmmmmmm / dddmm.mmmmmmmm with 8 decimal minutes, rounded in integer units of 1e-8 min.
    QByteArray nmeaAngle(double deg, int degDigits)
    {
        const qint64 units = qint64(std::llround(std::abs(deg) * 60.0 * 1e8));
        const qint64 perDeg = qint64(60) * 100000000;
        const qint64 d = units / perDeg;
        const qint64 rem = units % perDeg;
        return fmt(degDigits == 2 ? "%02lld%02lld.%08lld" : "%03lld%02lld.%08lld", (long long)d,
            (long long)(rem / 100000000), (long long)(rem % 100000000));
    }

    char rmcMode(int fixQuality)
    {
        switch (fixQuality) {
        case fix::kRtkFixed:
            return 'R';
        case fix::kRtkFloat:
            return 'F';
        case fix::kDifferential:
            return 'D';
        case fix::kAutonomous:
            return 'A';
        case fix::kDeadReckoning:
            return 'E';
        default:
            return 'N';
        }
    }

    bool dualHeading(const GnssEpoch &e)
    {
        return e.headingSource == HeadingSource::DualAntenna && std::isfinite(e.headingDeg);
    }

    // NovAtel solution / position type names (receiver-formats.md section 0).
    struct NovatelType {
        const char *solStat;
        const char *posType;
    };

    NovatelType novatelType(int fixQuality)
    {
        switch (fixQuality) {
        case fix::kRtkFixed:
            return { "SOL_COMPUTED", "NARROW_INT" };
        case fix::kRtkFloat:
            return { "SOL_COMPUTED", "NARROW_FLOAT" };
        case fix::kDifferential:
            return { "SOL_COMPUTED", "PSRDIFF" };
        case fix::kAutonomous:
            return { "SOL_COMPUTED", "SINGLE" };
        default:
            return { "INSUFFICIENT_OBS", "NONE" };
        }
    }

    QByteArray novatelHeader(const char *name, double gpsS, const char *reserved)
    {
        const WeekTime w = weekTime(gpsS, 3);
        return fmt("%s,COM1,0,85.5,FINESTEERING,%d,%.3f,02000000,%s,16809;", name, w.week, w.towS,
            reserved);
    }

    QByteArray markLog(const EventMark &mark, double gpsS, const WriterOptions &o)
    {
        const int channel = std::clamp(mark.channel, 1, 4);
        const QByteArray name = fmt("MARK%dTIMEA", channel);
        const double rxS = gpsS + o.markClockOffsetS; // receiver clock: GPS = seconds - offset
        const int week = int(std::floor(rxS / kWeekS));
        const double tow = rxS - week * kWeekS;
        QByteArray body = novatelHeader(name.constData(), gpsS, "ba1a");
        body += fmt("%d,%.9f,%.9f,0.000000010,%.9f,VALID", week, tow, o.markClockOffsetS,
            double(-o.leapSecondsS));
        return novatelAsciiLog(body);
    }

    // Interleave events: each is written after the last epoch whose time is <= the event.
    template <typename WriteEpoch, typename WriteEvent>
    void interleave(const RecordedRun &run, const WriterOptions &o, WriteEpoch writeEpoch,
        WriteEvent writeEvent)
    {
        std::vector<const EventMark *> events;
        if (o.writeEvents)
            for (const EventMark &m : run.pedalEvents)
                if (std::isfinite(m.timeS))
                    events.push_back(&m);
        std::stable_sort(events.begin(), events.end(),
            [](const EventMark *a, const EventMark *b) { return a->timeS < b->timeS; });
        size_t next = 0;
        // Events before the first epoch come first.
        while (next < events.size() && !run.epochs.empty()
            && events[next]->timeS < run.epochs.front().timeS)
            writeEvent(*events[next++]);
        for (size_t i = 0; i < run.epochs.size(); ++i) {
            writeEpoch(run.epochs[i]);
            const double limit = i + 1 < run.epochs.size() ? run.epochs[i + 1].timeS : INFINITY;
            while (next < events.size() && events[next]->timeS < limit)
                writeEvent(*events[next++]);
        }
        while (next < events.size())
            writeEvent(*events[next++]);
    }

    // Little-endian payload builder.
    class Payload
    {
    public:
        explicit Payload(int size)
            : m_bytes(size, '\0')
        {
        }
        void u1(int offset, quint8 v) { m_bytes[offset] = char(v); }
        void i1(int offset, qint8 v) { m_bytes[offset] = char(v); }
        void u2(int offset, quint16 v) { put(offset, v, 2); }
        void u4(int offset, quint32 v) { put(offset, v, 4); }
        void i4(int offset, qint32 v) { put(offset, quint32(v), 4); }
        void f4(int offset, float v) { put(offset, std::bit_cast<quint32>(v), 4); }
        void f8(int offset, double v) { put(offset, std::bit_cast<quint64>(v), 8); }
        void text(int offset, QByteArrayView s, int size)
        {
            for (int k = 0; k < size && k < s.size(); ++k)
                m_bytes[offset + k] = s[k];
        }
        const QByteArray &bytes() const { return m_bytes; }

    private:
        void put(int offset, quint64 v, int n)
        {
            for (int k = 0; k < n; ++k)
                m_bytes[offset + k] = char((v >> (8 * k)) & 0xff);
        }
        QByteArray m_bytes;
    };

    qint32 roundI4(double v)
    {
        return qint32(std::clamp(std::llround(v), qint64(INT32_MIN), qint64(INT32_MAX)));
    }

    quint32 roundU4(double v)
    {
        if (!std::isfinite(v) || v < 0)
            return 0;
        return quint32(std::min(std::llround(v), qint64(UINT32_MAX)));
    }

    // value in units of `coarse` split into a coarse i4 and a fine remainder (|rem| < ratio).
    void splitHp(double value, double fineUnitsPerValue, int ratio, qint32 &coarse, qint8 &fine)
    {
        const qint64 total = qint64(std::llround(value * fineUnitsPerValue));
        coarse = qint32(total / ratio); // truncation toward zero keeps the sign of the remainder
        fine = qint8(total % ratio);
    }

} // namespace

// The checksums are the decoders' own (core/formats/checksums.h), so writer and reader can never
// disagree silently; both are pinned by the published vectors in tests/core/tst_sim_writers.cpp.
QByteArray nmeaChecksum(QByteArrayView body)
{
    return fmt("%02X", unsigned(formats::nmeaXor(body.data(), body.data() + body.size())));
}

quint32 novatelCrc32Value(QByteArrayView bytes)
{
    return formats::novatelCrc32Range(bytes.data(), bytes.data() + bytes.size());
}

QByteArray novatelCrc32(QByteArrayView bytes)
{
    return fmt("%08x", unsigned(novatelCrc32Value(bytes)));
}

QByteArray ubxChecksum(QByteArrayView classToPayload)
{
    const quint16 ck = formats::ubxFletcherRange(classToPayload.data(),
                                                 classToPayload.data() + classToPayload.size());
    QByteArray out(2, '\0');
    out[0] = char(ck & 0xff);
    out[1] = char(ck >> 8);
    return out;
}

QByteArray nmeaSentence(QByteArrayView body)
{
    QByteArray out;
    out.reserve(body.size() + 6);
    out += '$';
    out += body;
    out += '*';
    out += nmeaChecksum(body);
    out += "\r\n";
    return out;
}

QByteArray novatelAsciiLog(QByteArrayView body)
{
    QByteArray out;
    out.reserve(body.size() + 12);
    out += '#';
    out += body;
    out += '*';
    out += novatelCrc32(body);
    out += "\r\n";
    return out;
}

QByteArray ubxFrame(quint8 msgClass, quint8 msgId, QByteArrayView payload)
{
    QByteArray body;
    body.reserve(payload.size() + 4);
    body += char(msgClass);
    body += char(msgId);
    body += char(payload.size() & 0xff);
    body += char((payload.size() >> 8) & 0xff);
    body += payload;
    QByteArray out = QByteArrayLiteral("\xB5\x62");
    out += body;
    out += ubxChecksum(body);
    return out;
}

QByteArray writeNmea(const RecordedRun &run, const WriterOptions &o)
{
    QByteArray out;
    const GeodeticSource geo(run);
    const QByteArray &tk = o.talker;
    auto epoch = [&](const GnssEpoch &e) {
        const Geodetic g = geo.of(e);
        if (!g.valid())
            return;
        const UtcTime u = utcOf(absoluteGps(run, e.timeS, o), o.leapSecondsS);
        const QByteArray time = nmeaTime(u);
        const QByteArray lat = nmeaAngle(g.latDeg, 2) + (g.latDeg < 0 ? ",S" : ",N");
        const QByteArray lon = nmeaAngle(g.lonDeg, 3) + (g.lonDeg < 0 ? ",W" : ",E");
        const QByteArray sats = e.satellites >= 0 ? fmt("%02d", int(e.satellites)) : QByteArray();
        const QByteArray age = std::isfinite(e.correctionAgeS)
            ? fmt("%.1f", double(e.correctionAgeS))
            : QByteArray();
        const QByteArray station
            = std::isfinite(e.correctionAgeS) ? fmt("%04d", o.stationId) : QByteArray();
        out += nmeaSentence(tk + "GGA," + time + ',' + lat + ',' + lon + ','
            + QByteArray::number(int(e.fixQuality)) + ',' + sats + ',' + fmt("%.1f", o.hdop) + ','
            + fmt("%.4f", g.heightM - o.geoidSeparationM) + ",M," + fmt("%.4f", o.geoidSeparationM)
            + ",M," + age + ',' + station);
        const bool valid = e.fixQuality > fix::kNone;
        const double speed = std::isfinite(e.speedMps) ? e.speedMps : 0.0;
        const QByteArray cog
            = std::isfinite(e.headingDeg) ? fmt("%.3f", e.headingDeg) : QByteArray();
        const QByteArray date
            = fmt("%02d%02d%02d", u.date.day(), u.date.month(), u.date.year() % 100);
        const char mode = rmcMode(e.fixQuality);
        out += nmeaSentence(tk + "RMC," + time + (valid ? ",A," : ",V,") + lat + ',' + lon + ','
            + fmt("%.4f", speed / kKnotMps) + ',' + cog + ',' + date + ",,," + mode);
        out += nmeaSentence(tk + "VTG," + cog + ",T,,M," + fmt("%.4f", speed / kKnotMps) + ",N,"
            + fmt("%.4f", speed * 3.6) + ",K," + mode);
        if (dualHeading(e))
            out += nmeaSentence(tk + "HDT," + fmt("%.3f", e.headingDeg) + ",T");
    };
    auto event = [&](const EventMark &m) { out += markLog(m, absoluteGps(run, m.timeS, o), o); };
    interleave(run, o, epoch, event);
    return out;
}

QByteArray writeNovatelAscii(const RecordedRun &run, const WriterOptions &o)
{
    QByteArray out;
    const GeodeticSource geo(run);
    auto epoch = [&](const GnssEpoch &e) {
        const Geodetic g = geo.of(e);
        if (!g.valid())
            return;
        const double t = absoluteGps(run, e.timeS, o);
        const NovatelType type = novatelType(e.fixQuality);
        const double hAcc = std::isfinite(e.hAccM) ? double(e.hAccM) : 0.01;
        const double vAcc = std::isfinite(e.vAccM) ? double(e.vAccM) : 0.02;
        const double age = std::isfinite(e.correctionAgeS) ? double(e.correctionAgeS) : 0.0;
        const int sats = std::max(0, int(e.satellites));
        QByteArray pos = novatelHeader("BESTPOSA", t, "b1f6");
        pos += fmt("%s,%s,%.11f,%.11f,%.4f,%.4f,WGS84,%.4f,%.4f,%.4f,\"%d\",%.3f,0.000,"
                   "%d,%d,%d,%d,0,01,30,33",
            type.solStat, type.posType, g.latDeg, g.lonDeg, g.heightM - o.geoidSeparationM,
            o.geoidSeparationM, hAcc, hAcc, vAcc, o.stationId, age, sats, sats, sats, sats);
        out += novatelAsciiLog(pos);
        const double speed = std::isfinite(e.speedMps) ? e.speedMps : 0.0;
        const double trk = std::isfinite(e.headingDeg) ? e.headingDeg : 0.0;
        QByteArray vel = novatelHeader("BESTVELA", t, "10a2");
        vel += fmt(
            "%s,%s,0.000,%.3f,%.4f,%.6f,0.0000,0.0", type.solStat, type.posType, age, speed, trk);
        out += novatelAsciiLog(vel);
        if (dualHeading(e)) {
            QByteArray hdg = novatelHeader("HEADING2A", t, "f9bf");
            hdg += fmt("%s,%s,%.9f,%.9f,0.0000000000,0,%.9f,%.9f,\"R222\",\"AAAA\","
                       "%d,%d,%d,%d,0,01,0,33",
                type.solStat, type.posType, o.headingBaselineM, e.headingDeg, o.headingSigmaDeg,
                2.0 * o.headingSigmaDeg, sats, sats, sats, sats);
            out += novatelAsciiLog(hdg);
        }
    };
    auto event = [&](const EventMark &m) { out += markLog(m, absoluteGps(run, m.timeS, o), o); };
    interleave(run, o, epoch, event);
    return out;
}

QByteArray writeUbx(const RecordedRun &run, const WriterOptions &o)
{
    QByteArray out;
    const GeodeticSource geo(run);
    quint16 edgeCount = 0;
    auto epoch = [&](const GnssEpoch &e) {
        const Geodetic g = geo.of(e);
        if (!g.valid())
            return;
        const double t = absoluteGps(run, e.timeS, o);
        const WeekTime w = weekTime(t, 3);
        const quint32 iTow = quint32(std::llround(w.towS * 1000.0));
        const double utcS = t - o.leapSecondsS;
        // nano: from the unrounded time, relative to the printed whole second.
        const double frac = utcS - std::floor(utcS);
        const int carr = e.fixQuality == fix::kRtkFixed ? 2
            : e.fixQuality == fix::kRtkFloat            ? 1
                                                        : 0;
        const bool fixOk = e.fixQuality > fix::kNone;
        const bool diff = e.fixQuality >= fix::kDifferential && e.fixQuality <= fix::kRtkFloat;
        const double speed = std::isfinite(e.speedMps) ? e.speedMps : 0.0;
        const double motion = std::isfinite(e.headingDeg) ? e.headingDeg : 0.0;
        const double hAccMm = std::isfinite(e.hAccM) ? 1000.0 * double(e.hAccM) : 10.0;
        const double vAccMm = std::isfinite(e.vAccM) ? 1000.0 * double(e.vAccM) : 20.0;
        const double hMsl = g.heightM - o.geoidSeparationM;

        // NAV-PVT (receiver-formats.md section 2).
        Payload pvt(92);
        pvt.u4(0, iTow);
        // Calendar from the whole second below utcS, so nano stays in [0, 1e9).
        const UtcTime us = utcOf(std::floor(utcS) + o.leapSecondsS, o.leapSecondsS);
        pvt.u2(4, quint16(us.date.year()));
        pvt.u1(6, quint8(us.date.month()));
        pvt.u1(7, quint8(us.date.day()));
        pvt.u1(8, quint8(us.hour));
        pvt.u1(9, quint8(us.minute));
        pvt.u1(10, quint8(us.second));
        pvt.u1(11, 0x07); // validDate, validTime, fullyResolved
        pvt.u4(12, 20); // tAcc ns
        pvt.i4(16, qint32(std::min<qint64>(std::llround(frac * 1e9), 999999999)));
        pvt.u1(20, fixOk ? 3 : 0);
        pvt.u1(21, quint8((fixOk ? 0x01 : 0) | (diff ? 0x02 : 0) | (carr << 6)));
        pvt.u1(22, 0xE0); // confirmedAvai, confirmedDate, confirmedTime
        pvt.u1(23, quint8(std::max(0, int(e.satellites))));
        pvt.i4(24, roundI4(g.lonDeg * 1e7));
        pvt.i4(28, roundI4(g.latDeg * 1e7));
        pvt.i4(32, roundI4(g.heightM * 1e3));
        pvt.i4(36, roundI4(hMsl * 1e3));
        pvt.u4(40, roundU4(hAccMm));
        pvt.u4(44, roundU4(vAccMm));
        pvt.i4(48, roundI4(speed * std::cos(motion * kDegToRad) * 1e3));
        pvt.i4(52, roundI4(speed * std::sin(motion * kDegToRad) * 1e3));
        pvt.i4(56, 0);
        pvt.i4(60, roundI4(speed * 1e3));
        pvt.i4(64, roundI4(motion * 1e5));
        pvt.u4(68, 30); // sAcc mm/s
        pvt.u4(72, 50000); // headAcc 0.5 deg
        pvt.u2(76, quint16(std::llround(o.pdop * 100.0)));
        const double age = std::isfinite(e.correctionAgeS) ? double(e.correctionAgeS) : -1.0;
        const int ageCode = age < 0 ? 0
            : age < 1               ? 1
            : age < 2               ? 2
            : age < 5               ? 3
            : age < 10              ? 4
                                    : 5;
        pvt.u2(78, quint16(ageCode << 1));
        out += ubxFrame(0x01, 0x07, pvt.bytes());

        // NAV-HPPOSLLH.
        Payload hp(36);
        hp.u1(0, 0);
        hp.u1(3, 0);
        hp.u4(4, iTow);
        qint32 c = 0;
        qint8 f = 0;
        splitHp(g.lonDeg, 1e9, 100, c, f);
        hp.i4(8, c);
        hp.i1(24, f);
        splitHp(g.latDeg, 1e9, 100, c, f);
        hp.i4(12, c);
        hp.i1(25, f);
        splitHp(g.heightM, 1e4, 10, c, f);
        hp.i4(16, c);
        hp.i1(26, f);
        splitHp(hMsl, 1e4, 10, c, f);
        hp.i4(20, c);
        hp.i1(27, f);
        hp.u4(28, roundU4(hAccMm * 10.0));
        hp.u4(32, roundU4(vAccMm * 10.0));
        out += ubxFrame(0x01, 0x14, hp.bytes());

        // NAV-RELPOSNED v1, moving base: the baseline main -> orientation antenna.
        const bool headingValid = dualHeading(e);
        const double hdg = headingValid ? e.headingDeg : 0.0;
        Payload rel(64);
        rel.u1(0, 1);
        rel.u2(2, quint16(o.stationId));
        rel.u4(4, iTow);
        const double relN = o.headingBaselineM * std::cos(hdg * kDegToRad);
        const double relE = o.headingBaselineM * std::sin(hdg * kDegToRad);
        splitHp(relN, 1e4, 100, c, f); // 0.1 mm units, 100 per cm
        rel.i4(8, c);
        rel.i1(32, f);
        splitHp(relE, 1e4, 100, c, f);
        rel.i4(12, c);
        rel.i1(33, f);
        rel.i4(16, 0);
        splitHp(o.headingBaselineM, 1e4, 100, c, f);
        rel.i4(20, c);
        rel.i1(35, f);
        rel.i4(24, roundI4(hdg * 1e5));
        rel.u4(36, 20);
        rel.u4(40, 20);
        rel.u4(44, 30);
        rel.u4(48, 20);
        rel.u4(52, roundU4(o.headingSigmaDeg * 1e5));
        quint32 flags = (fixOk ? 0x01u : 0u) | (diff ? 0x02u : 0u) | 0x04u | (quint32(carr) << 3)
            | 0x20u; // isMoving (moving-base baseline)
        if (headingValid)
            flags |= 0x100u;
        rel.u4(60, flags);
        out += ubxFrame(0x01, 0x3C, rel.bytes());
    };
    auto event = [&](const EventMark &m) {
        const double t = absoluteGps(run, m.timeS, o);
        const int week = int(std::floor(t / kWeekS));
        const double tow = t - week * kWeekS;
        qint64 ms = qint64(std::floor(tow * 1000.0));
        qint64 subNs = qint64(std::llround((tow * 1000.0 - double(ms)) * 1e6));
        if (subNs >= 1000000) {
            ++ms;
            subNs -= 1000000;
        }
        ++edgeCount;
        Payload tm(28);
        tm.u1(0, quint8(std::max(0, m.channel - 1))); // EXTINT0 for the first input
        // running mode + run, timeBase GNSS (1 << 3), utc available, time valid, new rising edge
        tm.u1(1, quint8(0x01 | 0x02 | (1 << 3) | 0x20 | 0x40 | 0x80));
        tm.u2(2, edgeCount);
        tm.u2(4, quint16(week));
        tm.u2(6, 0);
        tm.u4(8, quint32(ms));
        tm.u4(12, quint32(subNs));
        tm.u4(16, 0);
        tm.u4(20, 0);
        tm.u4(24, 20);
        out += ubxFrame(0x0D, 0x03, tm.bytes());
    };
    interleave(run, o, epoch, event);
    return out;
}

QByteArray sbfBlock(quint16 number, quint8 revision, QByteArrayView body)
{
    // Header + time stamp + body, padded to a multiple of 4 (receiver-formats.md section 4).
    const int length = int((8 + body.size() + 3) / 4 * 4);
    QByteArray out(length, '\0');
    out[0] = '$';
    out[1] = '@';
    const quint16 id = quint16((number & 0x1FFF) | (quint16(revision) << 13));
    out[4] = char(id & 0xff);
    out[5] = char(id >> 8);
    out[6] = char(length & 0xff);
    out[7] = char(length >> 8);
    std::copy(body.begin(), body.end(), out.begin() + 8);
    const quint16 crc = formats::sbfCrc16(QByteArrayView(out).sliced(4));
    out[2] = char(crc & 0xff);
    out[3] = char(crc >> 8);
    return out;
}

QByteArray unicoreBinaryLog(quint16 id, double gpsS, QByteArrayView body, int leapSecondsS)
{
    const WeekTime w = weekTime(gpsS, 3);
    Payload h(24);
    h.u1(0, 0xAA);
    h.u1(1, 0x44);
    h.u1(2, 0xB5);
    h.u1(3, 40); // CPU idle, %
    h.u2(4, id);
    h.u2(6, quint16(body.size()));
    h.u1(8, 0); // time reference GPST
    h.u1(9, 160); // time status FINE
    h.u2(10, quint16(w.week));
    h.u4(12, quint32(std::llround(w.towS * 1000.0)));
    h.u4(16, 0);
    h.u1(20, 1); // version
    h.u1(21, quint8(leapSecondsS));
    h.u2(22, 10); // output delay, ms
    QByteArray out = h.bytes() + body.toByteArray();
    const quint32 crc = novatelCrc32Value(out);
    for (int k = 0; k < 4; ++k)
        out.append(char((crc >> (8 * k)) & 0xff));
    return out;
}

QByteArray writeUnicore(const RecordedRun &run, const WriterOptions &o)
{
    QByteArray out;
    const GeodeticSource geo(run);
    {
        Payload ver(308); // VERSIONB: device, firmware, auth type, PSN, efuse id, compile time
        ver.u4(0, 17); // UM982
        ver.text(4, "R4.10Build00000", 33);
        ver.text(37, "HRPT00-S10C-P", 129);
        ver.text(166, "BRAKELAB-SIM-0001", 66);
        ver.text(232, "0000000000000000", 33);
        ver.text(265, "2026/01/06", 43);
        const double t0 = run.epochs.empty() ? o.gpsDayStartS : absoluteGps(run, run.epochs.front().timeS, o);
        out += unicoreBinaryLog(37, t0, ver.bytes(), o.leapSecondsS);
    }
    auto epoch = [&](const GnssEpoch &e) {
        const Geodetic g = geo.of(e);
        if (!g.valid())
            return;
        const double t = absoluteGps(run, e.timeS, o);
        const quint32 posType = e.fixQuality == fix::kRtkFixed ? 50
            : e.fixQuality == fix::kRtkFloat                   ? 34
            : e.fixQuality == fix::kDifferential               ? 17
            : e.fixQuality > fix::kNone                        ? 16
                                                               : 0;
        const quint32 solStat = posType == 0 ? 1 : 0; // SOL_COMPUTED or INSUFFICIENT_OBS
        const float hAcc = std::isfinite(e.hAccM) ? e.hAccM : 0.01f;
        const float vAcc = std::isfinite(e.vAccM) ? e.vAccM : 0.02f;
        const float age = std::isfinite(e.correctionAgeS) ? e.correctionAgeS : 0.0f;
        const quint8 sats = quint8(std::clamp(int(e.satellites), 0, 255));
        const double speed = std::isfinite(e.speedMps) ? e.speedMps : 0.0;
        const double trk = std::isfinite(e.headingDeg) ? e.headingDeg : 0.0;
        Payload nav(120); // BESTNAVB (2118)
        nav.u4(0, solStat);
        nav.u4(4, posType);
        nav.f8(8, g.latDeg);
        nav.f8(16, g.lonDeg);
        nav.f8(24, g.heightM - o.geoidSeparationM);
        nav.f4(32, float(o.geoidSeparationM));
        nav.u4(36, 61); // WGS84
        nav.f4(40, hAcc);
        nav.f4(44, hAcc);
        nav.f4(48, vAcc);
        nav.text(52, QByteArray::number(o.stationId), 4);
        nav.f4(56, age);
        nav.f4(60, 0.0f);
        nav.u1(64, sats);
        nav.u1(65, sats);
        nav.u1(69, 0x01);
        nav.u4(72, solStat);
        nav.u4(76, posType);
        nav.f4(80, 0.0f); // latency
        nav.f4(84, age);
        nav.f8(88, speed);
        nav.f8(96, trk);
        nav.f8(104, 0.0);
        nav.f4(112, 0.02f);
        nav.f4(116, 0.02f);
        out += unicoreBinaryLog(2118, t, nav.bytes(), o.leapSecondsS);
        if (dualHeading(e)) {
            Payload hdg(44); // UNIHEADINGB (972)
            hdg.u4(0, solStat);
            hdg.u4(4, posType);
            hdg.f4(8, float(o.headingBaselineM));
            hdg.f4(12, float(e.headingDeg));
            hdg.f4(16, 0.0f);
            hdg.f4(24, float(o.headingSigmaDeg));
            hdg.f4(28, float(2.0 * o.headingSigmaDeg));
            hdg.text(32, "999", 4);
            hdg.u1(36, sats);
            hdg.u1(37, sats);
            hdg.u1(38, sats);
            hdg.u1(39, sats);
            out += unicoreBinaryLog(972, t, hdg.bytes(), o.leapSecondsS);
        }
    };
    auto event = [&](const EventMark &m) { out += markLog(m, absoluteGps(run, m.timeS, o), o); };
    interleave(run, o, epoch, event);
    return out;
}

QByteArray writeSbf(const RecordedRun &run, const WriterOptions &o)
{
    QByteArray out;
    const GeodeticSource geo(run);
    // Body offsets below are those of the reference guide minus the 8-byte header.
    {
        Payload setup(368 - 8); // ReceiverSetup revision 3 (up to ProductName)
        const double t0 = run.epochs.empty() ? o.gpsDayStartS : absoluteGps(run, run.epochs.front().timeS, o);
        const WeekTime w = weekTime(t0, 3);
        setup.u4(0, quint32(std::llround(w.towS * 1000.0)));
        setup.u2(4, quint16(w.week));
        setup.text(16 - 8, "BRAKELAB-SIM", 60);          // MarkerName
        setup.text(156 - 8, "3012345", 20);              // RxSerialNumber
        setup.text(176 - 8, "BRAKELAB-SIM", 20);         // RxName
        setup.text(196 - 8, "4.14.10", 20);              // RxVersion
        setup.text(288 - 8, "4.14.10.1", 40);            // GNSSFWVersion
        setup.text(328 - 8, "mosaic-H (simulated)", 40); // ProductName
        out += sbfBlock(formats::sbf::kReceiverSetup, 3, setup.bytes());
    }
    auto epoch = [&](const GnssEpoch &e) {
        const Geodetic g = geo.of(e);
        if (!g.valid())
            return;
        const double t = absoluteGps(run, e.timeS, o);
        const WeekTime w = weekTime(t, 3);
        const quint32 tow = quint32(std::llround(w.towS * 1000.0));
        const double speed = std::isfinite(e.speedMps) ? e.speedMps : 0.0;
        const double motion = std::isfinite(e.headingDeg) ? e.headingDeg : 0.0;
        const int mode = e.fixQuality == fix::kRtkFixed ? 4
            : e.fixQuality == fix::kRtkFloat            ? 5
            : e.fixQuality == fix::kDifferential        ? 2
            : e.fixQuality > fix::kNone                 ? 1
                                                        : 0;
        Payload pvt(96 - 8); // PVTGeodetic revision 2
        pvt.u4(0, tow);
        pvt.u2(4, quint16(w.week));
        pvt.u1(14 - 8, quint8(mode));
        pvt.u1(15 - 8, mode == 0 ? 1 : 0); // Error 1: not enough measurements
        pvt.f8(16 - 8, g.latDeg * kDegToRad);
        pvt.f8(24 - 8, g.lonDeg * kDegToRad);
        pvt.f8(32 - 8, g.heightM);
        pvt.f4(40 - 8, float(o.geoidSeparationM));
        pvt.f4(44 - 8, float(speed * std::cos(motion * kDegToRad)));
        pvt.f4(48 - 8, float(speed * std::sin(motion * kDegToRad)));
        pvt.f4(52 - 8, 0.0f);
        pvt.f4(56 - 8, speed >= 0.1 ? float(motion) : float(formats::sbf::kDoNotUse));
        pvt.f8(60 - 8, 0.0); // RxClkBias, ms
        pvt.f4(68 - 8, 0.0f);
        pvt.u1(72 - 8, 0); // TimeSystem GPS
        pvt.u1(74 - 8, quint8(std::max(0, int(e.satellites))));
        const double age = std::isfinite(e.correctionAgeS) ? double(e.correctionAgeS) : -1.0;
        pvt.u2(78 - 8, age >= 0 ? quint16(std::min(65534.0, std::round(age * 100.0))) : 65535);
        pvt.u2(90 - 8, std::isfinite(e.hAccM) ? quint16(std::min(65534.0, std::round(e.hAccM * 100.0))) : 1);
        pvt.u2(92 - 8, std::isfinite(e.vAccM) ? quint16(std::min(65534.0, std::round(e.vAccM * 100.0))) : 2);
        out += sbfBlock(formats::sbf::kPvtGeodetic, 2, pvt.bytes());

        if (dualHeading(e)) {
            Payload att(48 - 8); // AttEuler revision 0 (44 bytes, padded)
            att.u4(0, tow);
            att.u2(4, quint16(w.week));
            att.u1(14 - 8, quint8(std::max(0, int(e.satellites))));
            att.u2(16 - 8, mode == 4 ? 2 : 1); // heading and pitch, fixed / float ambiguities
            att.f4(20 - 8, float(e.headingDeg));
            att.f4(24 - 8, 0.0f);
            att.f4(28 - 8, float(formats::sbf::kDoNotUse)); // roll: one baseline
            out += sbfBlock(formats::sbf::kAttEuler, 0, att.bytes());
        }
    };
    auto event = [&](const EventMark &m) {
        // Receiver time = GPS + clock bias; TOW is the whole ms below, Offset the rest.
        const double rx = absoluteGps(run, m.timeS, o) + o.markClockOffsetS;
        const int week = int(std::floor(rx / kWeekS));
        const double towS = rx - week * kWeekS;
        const qint64 ms = qint64(std::floor(towS * 1000.0));
        Payload ev(32 - 8); // ExtEvent revision 1
        ev.u4(0, quint32(ms));
        ev.u2(4, quint16(week));
        ev.u1(14 - 8, m.channel == 2 ? 2 : 1);
        ev.u1(15 - 8, 0); // rising edge
        ev.f4(16 - 8, float(towS - double(ms) / 1000.0));
        ev.f8(20 - 8, o.markClockOffsetS);
        ev.u2(28 - 8, 0);
        out += sbfBlock(formats::sbf::kExtEvent, 1, ev.bytes());
    };
    interleave(run, o, epoch, event);
    return out;
}

} // namespace brakelab::core::sim
