// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/formats/checksums.h"
#include "core/formats/gnss_time.h"
#include "core/formats/log_reader.h"
#include "core/formats/nmea_decoder.h"
#include "core/formats/stream_framer.h"
#include "core/sim/braking_simulator.h"
#include "core/sim/sim_writers.h"
#include "tests/test_support.h"

#include <QElapsedTimer>
#include <QtTest>

#include <charconv>
#include <cmath>
#include <cstring>
#include <random>

using namespace brakelab::core;
using namespace brakelab::core::formats;

namespace {

/// "$" + body + "*hh\r\n" with the XOR checksum computed here.
QByteArray nmea(const QByteArray &body)
{
    const quint8 ck = nmeaXor(body.constData(), body.constData() + body.size());
    return "$" + body + "*" + QByteArray::number(ck, 16).rightJustified(2, '0').toUpper() + "\r\n";
}

const QByteArray kVector = "$GNGGA,001043.00,4404.14036,N,12118.85961,W,1,12,0.98,1113.0,M,-21.3,M*47\r\n";

RecordedRun decode(const QByteArray &data, DecoderOptions opts = {})
{
    NmeaDecoder d(opts);
    d.feed(data);
    Result<RecordedRun> r = d.finish();
    if (!r)
        qWarning() << r.error().toString();
    return r ? std::move(r).value() : RecordedRun{};
}

bool near(double a, double b, double tol) { return std::abs(a - b) <= tol; }

/// A 10 Hz drive with GGA + RMC + VTG + GST + HDT per epoch, dated by RMC.
QByteArray drive(int epochs)
{
    QByteArray s;
    for (int i = 0; i < epochs; ++i) {
        const int cs = i * 10; // centiseconds from 12:00:00
        const int sec = cs / 100;
        const QByteArray t = QByteArray::number(12 + sec / 3600).rightJustified(2, '0')
            + QByteArray::number(sec / 60 % 60).rightJustified(2, '0')
            + QByteArray::number(sec % 60).rightJustified(2, '0') + "."
            + QByteArray::number(cs % 100).rightJustified(2, '0');
        const QByteArray lat = "3106." + QByteArray::number(12345678 + i * 100).rightJustified(8, '0');
        s += nmea("GNGGA," + t + "," + lat + ",N,12118.12345678,E,4,18,0.6,12.345,M,8.500,M,1.2,0001");
        s += nmea("GNRMC," + t + ",A," + lat + ",N,12118.12345678,E,48.6,90.5,140526,,,R,V");
        s += nmea("GNVTG,90.5,T,,M,48.6,N,90.0,K,R");
        s += nmea("GNGST," + t + ",0.5,0.02,0.01,45,0.012,0.016,0.030");
        s += nmea("GNHDT,91.25,T");
    }
    return s;
}

} // namespace

class TstNmeaDecoder : public QObject
{
    Q_OBJECT

private slots:
    void gpsTime();
    void testVector();
    void talkers();
    void longSentence();
    void mergedEpochAndDate();
    void zdaDateAndMidnight();
    void badChecksumAndTruncated();
    void missingChecksum();
    void byteByByteEqualsWhole();
    void modeCharFix();
    void rmcInvalid();
    void emptyTimeField();
    void proprietaryHeadings();
    void nothingDecodable();
    void throughput();
    void numberParser();
    void numberParserMatchesFromChars();
};

void TstNmeaDecoder::gpsTime()
{
    // 2017-01-01 00:00:00 UTC = GPS week 1930 (starts that Sunday), TOW 18 s.
    QCOMPARE(gpsNsFromUtc(CalendarDate{2017, 1, 1}, 0), gpsNsFromWeekTowMs(1930, 18'000));
    QCOMPARE(leapSecondsAtUtcDay(daysFromCivil(2016, 12, 31)), 17);
    QCOMPARE(leapSecondsAtUtcDay(daysFromCivil(1980, 1, 6)), 0);
    // NovAtel capture (testdata/novatel): week 1957 TOW 339804.750 = UTC 2017-07-12 22:23:06.75.
    CalendarDate d;
    qint64 nsOfDay = 0;
    utcFromGpsNs(gpsNsFromWeekTowMs(1957, 339'804'750), d, nsOfDay);
    QCOMPARE(d.year, 2017);
    QCOMPARE(d.month, 7);
    QCOMPARE(d.day, 12);
    QCOMPARE(nsOfDay, parseHhmmssNs("222306.75", "222306.75" + 9));
    QCOMPARE(gpsNsFromBdsNs(0), 14 * kNsPerS);
    QCOMPARE(resolveTowNear(10 * kNsPerS, gpsNsFromWeekTowMs(2000, 604'790'000)),
             gpsNsFromWeekTowMs(2001, 10'000));
    QCOMPARE(parseHhmmssNs("235959.999", "235959.999" + 10), (86399 * 1000 + 999) * kNsPerMs);
    QCOMPARE(parseHhmmssNs("246000", "246000" + 6), -1);
    DayWrapTracker w;
    QCOMPARE(w.unwrap(86'399 * kNsPerS), 86'399 * kNsPerS);
    QCOMPARE(w.unwrap(1 * kNsPerS), 86'401 * kNsPerS);
}

void TstNmeaDecoder::testVector()
{
    const RecordedRun run = decode(kVector);
    QCOMPARE(run.epochs.size(), size_t(1));
    const GnssEpoch &e = run.epochs[0];
    QVERIFY(near(e.latDeg, 44.0 + 4.14036 / 60.0, 1e-12));
    QVERIFY(near(e.lonDeg, -(121.0 + 18.85961 / 60.0), 1e-12));
    QVERIFY(near(e.heightM, 1113.0 - 21.3, 1e-9)); // ellipsoidal = MSL + separation
    QCOMPARE(int(e.fixQuality), fix::kAutonomous);
    QCOMPARE(e.satellites, qint16(12));
    // No date in the stream: GPS seconds of day (UTC 00:10:43 + 18 s).
    QVERIFY(!run.absoluteTime);
    QVERIFY(near(e.timeS, 643.0 + 18.0, 1e-9));
    QCOMPARE(run.originSource, OriginSource::FirstEpoch);
    QVERIFY(near(e.eastM, 0, 1e-9) && near(e.northM, 0, 1e-9) && near(e.upM, 0, 1e-9));
    QCOMPARE(run.format, QStringLiteral("nmea"));
    QCOMPARE(run.rejectedMessages, 0);
}

void TstNmeaDecoder::talkers()
{
    for (const char *talker : {"GP", "GN", "GB", "BD", "GL", "GA", "GQ", "GI"}) {
        const QByteArray s = nmea(QByteArray(talker) + "GGA,001043.00,4404.14036,N,12118.85961,W,4,12,0.98,1113.0,M,-21.3,M,,");
        const RecordedRun run = decode(s);
        QCOMPARE(run.epochs.size(), size_t(1));
        QCOMPARE(int(run.epochs[0].fixQuality), fix::kRtkFixed);
    }
}

void TstNmeaDecoder::longSentence()
{
    // 8-decimal high-precision GGA, beyond the standard's 82 bytes (receiver-formats.md 1).
    const QByteArray s = nmea("GPGGA,120000.000,3106.1234567890,N,12118.1234567890,E,4,32,0.50,"
                              "12.3456,M,8.5000,M,1.0,0001,EXTRA,FIELDS,FOR,LENGTH");
    QVERIFY(s.size() > 100);
    const RecordedRun run = decode(s);
    QCOMPARE(run.epochs.size(), size_t(1));
    QVERIFY(near(run.epochs[0].latDeg, 31.0 + 6.123456789 / 60.0, 1e-12));
}

void TstNmeaDecoder::mergedEpochAndDate()
{
    const RecordedRun run = decode(drive(20));
    QCOMPARE(run.epochs.size(), size_t(20));
    QVERIFY(run.absoluteTime);
    const GnssEpoch &e = run.epochs[3];
    // UTC 2026-05-14 12:00:00.3 -> GPS = + 18 s.
    const double expect = double(gpsNsFromUtc(CalendarDate{2026, 5, 14}, 12 * 3600 * kNsPerS + 300 * kNsPerMs)) * 1e-9;
    QVERIFY(near(e.timeS, expect, 1e-6));
    QVERIFY(near(e.timeS - run.epochs[2].timeS, 0.1, 1e-6));
    QCOMPARE(int(e.fixQuality), fix::kRtkFixed);
    QVERIFY(near(e.heightM, 12.345 + 8.5, 1e-9));
    QVERIFY(near(e.speedMps, 48.6 * 1852.0 / 3600.0, 1e-9));
    QCOMPARE(e.headingSource, HeadingSource::DualAntenna);
    QVERIFY(near(e.headingDeg, 91.25, 1e-9));
    QVERIFY(near(e.hAccM, std::hypot(0.012, 0.016), 1e-6));
    QVERIFY(near(e.vAccM, 0.030, 1e-6));
    QVERIFY(near(e.correctionAgeS, 1.2, 1e-6));
    QCOMPARE(e.satellites, qint16(18));
    // Moving east at about 25 m/s over 0.1 s: east grows, north grows 100e-8 min per epoch.
    QVERIFY(run.epochs[19].northM > run.epochs[0].northM);
    QVERIFY(e.sourceLine > 0);
}

void TstNmeaDecoder::zdaDateAndMidnight()
{
    QByteArray s;
    s += nmea("GPGGA,235959.50,3106.0,N,12118.0,E,1,08,1.0,10.0,M,5.0,M,,");
    s += nmea("GPZDA,235959.50,31,12,2024,00,00");
    s += nmea("GPGGA,000000.00,3106.0,N,12118.0,E,1,08,1.0,10.0,M,5.0,M,,");
    s += nmea("GPGGA,000000.50,3106.0,N,12118.0,E,1,08,1.0,10.0,M,5.0,M,,");
    const RecordedRun run = decode(s);
    QCOMPARE(run.epochs.size(), size_t(3));
    QVERIFY(run.absoluteTime);
    const double t0 = double(gpsNsFromUtc(CalendarDate{2024, 12, 31}, (86399 * 1000 + 500) * kNsPerMs)) * 1e-9;
    QVERIFY(near(run.epochs[0].timeS, t0, 1e-6));
    QVERIFY(near(run.epochs[1].timeS - t0, 0.5, 1e-6));
    QVERIFY(near(run.epochs[2].timeS - t0, 1.0, 1e-6));
    // Without a date: seconds of day keep growing across midnight.
    QByteArray u;
    u += nmea("GPGGA,235959.50,3106.0,N,12118.0,E,1,08,1.0,10.0,M,5.0,M,,");
    u += nmea("GPGGA,000000.50,3106.0,N,12118.0,E,1,08,1.0,10.0,M,5.0,M,,");
    const RecordedRun r2 = decode(u);
    QVERIFY(!r2.absoluteTime);
    QCOMPARE(r2.epochs.size(), size_t(2));
    QVERIFY(near(r2.epochs[1].timeS - r2.epochs[0].timeS, 1.0, 1e-6));
    QVERIFY(near(r2.epochs[1].timeS, 86400.5 + 18.0, 1e-6));
}

void TstNmeaDecoder::badChecksumAndTruncated()
{
    QByteArray bad = kVector;
    bad[bad.size() - 3] = '8'; // *87
    const QByteArray truncated = kVector.left(40);
    QByteArray s = kVector + bad + truncated + nmea("GNGGA,001044.00,4404.14036,N,12118.85961,W,1,12,0.98,1113.0,M,-21.3,M") + kVector.left(50);
    NmeaDecoder d;
    d.feed(s);
    Result<RecordedRun> r = d.finish();
    QVERIFY(r);
    QCOMPARE(r->epochs.size(), size_t(2));
    QCOMPARE(r->rejectedMessages, 3); // bad checksum, cut by the next '$', cut by end of file
    QVERIFY(r->warnings.size() >= 3);
    QCOMPARE(r->warnings[0].line, 2);
    QCOMPARE(r->warnings[0].offset, kVector.size());
    QVERIFY(r->warnings[0].detail.contains(QStringLiteral("bad checksum")));
}

void TstNmeaDecoder::missingChecksum()
{
    const QByteArray s = "$GPGGA,001043.00,4404.14036,N,12118.85961,W,1,12,0.98,1113.0,M,-21.3,M,,\r\n";
    // Default: rejected (like gpsd), so nothing usable.
    NmeaDecoder strict;
    strict.feed(s);
    const Result<RecordedRun> r = strict.finish();
    QVERIFY(!r);
    QCOMPARE(r.error().code, ErrorCode::Format);
    DecoderOptions lax;
    lax.acceptNmeaWithoutChecksum = true;
    const RecordedRun run = decode(s, lax);
    QCOMPARE(run.epochs.size(), size_t(1));
    QVERIFY(!run.warnings.empty());
}

void TstNmeaDecoder::byteByByteEqualsWhole()
{
    const QByteArray s = drive(30) + kVector.left(20) + drive(3);
    const RecordedRun whole = decode(s);
    NmeaDecoder d;
    std::vector<GnssEpoch> live;
    for (char c : s) {
        d.feed(QByteArrayView(&c, 1));
        for (const GnssEpoch &e : d.takeEpochs())
            live.push_back(e);
    }
    Result<RecordedRun> r = d.finish();
    QVERIFY(r);
    QCOMPARE(r->epochs.size(), whole.epochs.size());
    QCOMPARE(r->rejectedMessages, whole.rejectedMessages);
    for (size_t i = 0; i < whole.epochs.size(); ++i) {
        QCOMPARE(r->epochs[i].timeS, whole.epochs[i].timeS);
        QCOMPARE(r->epochs[i].latDeg, whole.epochs[i].latDeg);
        QCOMPARE(r->epochs[i].speedMps, whole.epochs[i].speedMps);
    }
    // Live epochs come out while feeding (all but the last held ones).
    QVERIFY(live.size() >= whole.epochs.size() - 6);
    QVERIFY(live.front().hasPosition());
}

void TstNmeaDecoder::modeCharFix()
{
    const RecordedRun fixed = decode(nmea("GNRMC,120000.00,A,3106.0,N,12118.0,E,1.0,90.0,140526,,,R"));
    QCOMPARE(int(fixed.epochs.at(0).fixQuality), fix::kRtkFixed);
    QCOMPARE(fixed.epochs[0].headingSource, HeadingSource::CourseOverGround);
    const RecordedRun flt = decode(nmea("GNRMC,120000.00,A,3106.0,N,12118.0,E,1.0,90.0,140526,,,F"));
    QCOMPARE(int(flt.epochs.at(0).fixQuality), fix::kRtkFloat);
    // GGA quality beats the mode letter regardless of order.
    const RecordedRun both = decode(nmea("GNRMC,120000.00,A,3106.0,N,12118.0,E,1.0,90.0,140526,,,F")
                                    + nmea("GNGGA,120000.00,3106.0,N,12118.0,E,4,12,1.0,1.0,M,2.0,M,,"));
    QCOMPARE(int(both.epochs.at(0).fixQuality), fix::kRtkFixed);
    const RecordedRun gns = decode(nmea("GNGNS,120000.00,3106.0,N,12118.0,E,RRFN,20,0.6,10.0,5.0,1.0,0001,V"));
    QCOMPARE(int(gns.epochs.at(0).fixQuality), fix::kRtkFixed);
    QVERIFY(near(gns.epochs[0].heightM, 15.0, 1e-9));
}

void TstNmeaDecoder::rmcInvalid()
{
    NmeaDecoder d;
    d.feed(nmea("GPRMC,120000.00,V,3106.0,N,12118.0,E,1.0,90.0,140526,,,N"));
    const Result<RecordedRun> r = d.finish();
    QVERIFY(!r);
    QCOMPARE(r.error().code, ErrorCode::NoData);
}

void TstNmeaDecoder::emptyTimeField()
{
    // Sentences with an empty time field (a receiver before its first fix; found by fuzz_nmea)
    // contribute nothing and leave the epochs around them alone.
    const QByteArray base = drive(3);
    QByteArray withEmpty = base;
    const qsizetype second = withEmpty.indexOf("$GNGGA", 1);
    withEmpty.insert(second, nmea("GNGGA,,3106.0,N,12118.0,E,1,08,1.0,10.0,M,8.5,M,,")
                                 + nmea("GNRMC,,A,3106.0,N,12118.0,E,1.0,90.0,140526,,,A")
                                 + nmea("GNZDA,,14,05,2026,,") + nmea("GNGST,,0.5,,,,,,")
                                 // no fields at all: the time field does not even exist
                                 + nmea("GNGGA") + nmea("GNRMC") + nmea("GNZDA"));
    const RecordedRun a = decode(base), b = decode(withEmpty);
    QCOMPARE(b.epochs.size(), a.epochs.size());
    for (std::size_t i = 0; i < a.epochs.size(); ++i) {
        QCOMPARE(b.epochs[i].timeS, a.epochs[i].timeS);
        QCOMPARE(b.epochs[i].latDeg, a.epochs[i].latDeg);
    }
}

void TstNmeaDecoder::proprietaryHeadings()
{
    const QByteArray base = nmea("GNGGA,181059.60,3106.0,N,12118.0,E,4,12,1.0,1.0,M,2.0,M,,")
        + nmea("GNVTG,10.0,T,,M,10.0,N,18.5,K,R");
    struct Case {
        QByteArray sentence;
        double heading;
    } cases[] = {
        {"$PTNL,AVR,181059.6,+149.4688,Yaw,+0.0134,Tilt,,,60.191,3,2.5,6*00\r\n", 149.4688},
        {nmea("PSAT,HPR,181059.60,89.58,3.35,,N"), 89.58},
        {nmea("GNHPR,181059.60,090.10,000.20,000.00,4,14,1.00,0004"), 90.10},
        {nmea("PSSN,HRP,181059.60,061222,152.236,,-0.708,0.084,,0.181,21,2,2.400,E"), 152.236},
        {nmea("GNHDT,271.5,T"), 271.5},
        {nmea("GNTHS,45.5,A"), 45.5},
    };
    for (const Case &c : cases) {
        const RecordedRun run = decode(base + c.sentence);
        QCOMPARE(run.epochs.size(), size_t(1));
        QCOMPARE(run.rejectedMessages, 0);
        QCOMPARE(run.epochs[0].headingSource, HeadingSource::DualAntenna);
        QVERIFY2(near(run.epochs[0].headingDeg, c.heading, 1e-9), c.sentence.constData());
    }
    // Trimble quality 0 (no heading): course over ground stays.
    const RecordedRun none = decode(base + nmea("PTNL,AVR,181059.6,+149.4688,Yaw,+0.0134,Tilt,,,60.191,0,2.5,6"));
    QCOMPARE(none.epochs[0].headingSource, HeadingSource::CourseOverGround);
    QVERIFY(near(none.epochs[0].headingDeg, 10.0, 1e-9));
    QVERIFY(near(none.epochs[0].speedMps, 10.0 * 1852.0 / 3600.0, 1e-9));
}

void TstNmeaDecoder::nothingDecodable()
{
    const Result<RecordedRun> text = readLogData("hello world\nthis is no log\n", QStringLiteral("x.txt"));
    QVERIFY(!text);
    QCOMPARE(text.error().code, ErrorCode::Format);
    const Result<RecordedRun> gsv = readLogData(nmea("GPGSV,3,1,12,28,14,150,41,09,15,254,41,10,43,192,47,13,06,081,36"), QStringLiteral("x.nmea"));
    QVERIFY(!gsv);
    QCOMPARE(gsv.error().code, ErrorCode::NoData);
    QVERIFY(gsv.error().detail.contains(QStringLiteral("1 NMEA")));
    // The registry names and detects formats.
    QCOMPARE(parseLogFormat(u"NMEA"), std::optional<LogFormat>(LogFormat::Nmea));
    QVERIFY(!parseLogFormat(u"gpx"));
    QCOMPARE(detectLogFormat("# brakelab-run 1\n"), LogFormat::Csv);
    QCOMPARE(detectLogFormat("File created on 01/03/2016 @ 14:26\r\n"), LogFormat::Vbo);
    QCOMPARE(detectLogFormat(kVector), LogFormat::Mixed);
    const auto base = parseGeodeticOrigin(u"31.1, 121.3, 12.5");
    QVERIFY(base && near(base->heightM, 12.5, 0));
    QVERIFY(!parseGeodeticOrigin(u"31.1,121.3"));
}

void TstNmeaDecoder::throughput()
{
    // Measured, not asserted (speed depends on the machine): the goal is >= 500 MB/s.
    const QByteArray big = drive(200000); // 5.5 h at 10 Hz, about 70 MB
    QElapsedTimer t;
    t.start();
    NmeaDecoder d;
    d.feed(big);
    const double feedS = double(t.nsecsElapsed()) * 1e-9;
    const Result<RecordedRun> r = d.finish();
    const double s = double(t.nsecsElapsed()) * 1e-9;
    QVERIFY(r);
    qInfo("NMEA decode: %.0f MB in %.3f s (feed %.3f s) = %.0f MB/s, %zu epochs",
          big.size() / 1e6, s, feedS, big.size() / 1e6 / s, r->epochs.size());
    // Framing alone.
    struct Null : FrameSink {
        qint64 n = 0;
        void onFrame(const Frame &) override { ++n; }
        void onReject(const FrameReject &) override {}
    } sink;
    t.restart();
    StreamFramer framer(sink);
    framer.feed(big);
    framer.finish();
    const double fs = double(t.nsecsElapsed()) * 1e-9;
    qInfo("framing only: %.0f MB/s (%lld frames)", big.size() / 1e6 / fs, sink.n);
}

namespace {

double parseNum(const char *s) { return nmea_detail::parseDecimal(s, s + std::strlen(s)); }

/// The reference: std::from_chars on the field (a leading '+' skipped, as the decoder does).
double referenceNum(const char *b, const char *e)
{
    if (b != e && *b == '+')
        ++b;
    double v = std::numeric_limits<double>::quiet_NaN();
    const auto r = std::from_chars(b, e, v);
    if (r.ec != std::errc() || r.ptr != e)
        return std::numeric_limits<double>::quiet_NaN();
    return v;
}

bool sameDouble(double a, double b)
{
    if (std::isnan(a) || std::isnan(b))
        return std::isnan(a) && std::isnan(b);
    return std::memcmp(&a, &b, sizeof a) == 0;
}

} // namespace

void TstNmeaDecoder::numberParser()
{
    QVERIFY(std::isnan(parseNum("")));
    QVERIFY(std::isnan(parseNum("+")));
    QVERIFY(std::isnan(parseNum("-")));
    QVERIFY(std::isnan(parseNum(".")));
    QVERIFY(std::isnan(parseNum("-.")));
    QVERIFY(std::isnan(parseNum("1.2.3")));
    QVERIFY(std::isnan(parseNum("12a")));
    QVERIFY(std::isnan(parseNum("M")));
    QVERIFY(std::isnan(parseNum(" 1")));
    QVERIFY(std::isnan(parseNum("1 ")));
    QVERIFY(std::isnan(parseNum("--1")));
    QVERIFY(std::isnan(parseNum("1234567a.5")));
    QVERIFY(std::isnan(parseNum("12345678.1234567x")));
    QCOMPARE(parseNum("-0.5"), -0.5);
    QCOMPARE(parseNum("123."), 123.0);
    QCOMPARE(parseNum(".5"), 0.5);
    QCOMPARE(parseNum("+2.25"), 2.25);
    QCOMPARE(parseNum("0"), 0.0);
    QVERIFY(std::signbit(parseNum("-0.0")));
    QCOMPARE(parseNum("16.0145"), 16.0145);
    QCOMPARE(parseNum("-10.0000"), -10.0);
    QCOMPARE(parseNum("3030.04329557"), 3030.04329557);     // 8-decimal minutes
    QCOMPARE(parseNum("11417.92500122"), 11417.92500122);
    QCOMPARE(parseNum("123456789.012345"), 123456789.012345); // 15 significant digits
    QCOMPARE(parseNum("1234567890.123456"), 1234567890.123456); // 16: from_chars path
    QCOMPARE(parseNum("0.1234567890123456"), 0.1234567890123456);
    QCOMPARE(parseNum("1e3"), 1000.0); // exponent: from_chars path, as before
    for (const char *s : {"-0.5", "123.", ".5", "0.1", "0.3", "9007199254740993", "1234567890.123456",
                          "999999999999999.9", "0.000000000000001", "00000000000000000001.5",
                          "12345678", "1234567812345678", "-87654321.12345678"})
        QVERIFY2(sameDouble(parseNum(s), referenceNum(s, s + std::strlen(s))), s);

    // Digits helper: stops at the first non-digit, eight at a time or one by one.
    const char t[] = "1234567890123x";
    quint64 m = 0;
    QCOMPARE(nmea_detail::digits(t, t + 14, m) - t, qsizetype(13));
    QCOMPARE(m, quint64(1234567890123));
    const char u[] = "1234567/12";
    m = 0;
    QCOMPARE(nmea_detail::digits(u, u + 10, m) - u, qsizetype(7));
    QCOMPARE(m, quint64(1234567));
}

void TstNmeaDecoder::numberParserMatchesFromChars()
{
    // 1. Every field of the simulated log and of the gpsd captures: the same double.
    QList<QByteArray> texts;
    {
        sim::SimConfig cfg;
        cfg.rateHz = 100;
        cfg.runs = 3;
        cfg.seed = 11;
        texts << sim::writeNmea(sim::simulate(cfg).run);
    }
    const QString dir = brakelab::test::sharedTestData(QStringLiteral("gpsd"));
    if (!dir.isEmpty()) {
        for (const QString &name : QDir(dir).entryList({QStringLiteral("*.log")}, QDir::Files)) {
            QFile f(QDir(dir).filePath(name));
            if (f.open(QIODevice::ReadOnly))
                texts << f.readAll();
        }
    }
    qint64 fields = 0;
    for (const QByteArray &text : texts) {
        for (const QByteArray &line : text.split('\n')) {
            QByteArray body = line.trimmed();
            const qsizetype star = body.lastIndexOf('*');
            if (star > 0)
                body.truncate(star);
            for (const QByteArray &field : body.split(',')) {
                const char *b = field.constData(), *e = b + field.size();
                ++fields;
                if (!sameDouble(nmea_detail::parseDecimal(b, e), referenceNum(b, e)))
                    QFAIL(qPrintable(QStringLiteral("field '%1'").arg(QString::fromLatin1(field))));
            }
        }
    }
    QVERIFY(fields > 10000);
    // 2. Random decimals of 1..18 significant digits, point anywhere, optional sign.
    std::mt19937_64 rng(1234);
    char buf[32];
    for (int i = 0; i < 300000; ++i) {
        const int n = 1 + int(rng() % 18);
        int k = 0;
        const int sign = int(rng() % 3);
        if (sign == 1)
            buf[k++] = '-';
        else if (sign == 2)
            buf[k++] = '+';
        const int point = int(rng() % (n + 1)); // digits before the point
        for (int d = 0; d < n; ++d) {
            if (d == point && rng() % 4 != 0)
                buf[k++] = '.';
            buf[k++] = char('0' + rng() % 10);
        }
        if (point == n && rng() % 2)
            buf[k++] = '.';
        buf[k] = '\0';
        if (!sameDouble(nmea_detail::parseDecimal(buf, buf + k), referenceNum(buf, buf + k)))
            QFAIL(buf);
        // The same with readable bytes after the field (the one-word path for up to 8 bytes):
        // junk digits, points and commas behind it must not leak in.
        char padded[40];
        std::memcpy(padded, buf, size_t(k));
        for (int j = k; j < k + 8; ++j)
            padded[j] = "0123456789.,*-"[rng() % 14];
        if (!sameDouble(nmea_detail::parseDecimal(padded, padded + k, padded + k + 8),
                        referenceNum(buf, buf + k)))
            QFAIL(buf);
    }
    // Malformed short fields in the one-word path: NaN exactly where from_chars rejects.
    for (const char *bad : {".", "-", "+", "1.2.3", "--1", "1-2", "1e5", "12a", "..5", "-.", " 12"}) {
        char padded[24] = {};
        const int k = int(std::strlen(bad));
        std::memcpy(padded, bad, size_t(k));
        std::memcpy(padded + k, "12345678", 8);
        QVERIFY2(sameDouble(nmea_detail::parseDecimal(padded, padded + k, padded + k + 8),
                            referenceNum(bad, bad + k)),
                 bad);
    }
}

QTEST_GUILESS_MAIN(TstNmeaDecoder)
#include "tst_nmea_decoder.moc"
