// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/formats/gnss_time.h"
#include "core/formats/log_reader.h"
#include "core/formats/vbo_decoder.h"
#include "tests/test_support.h"

#include <QFile>
#include <QtTest>

#include <cmath>

using namespace brakelab::core;
using namespace brakelab::core::formats;

namespace {

bool near(double a, double b, double tol) { return std::abs(a - b) <= tol; }

/// A small VBOX-style file: 10 Hz, pedal (sats +64) pressed between rows 3 and 4.
QByteArray syntheticVbo(bool withDate = true)
{
    QByteArray s;
    if (withDate)
        s += "File created on 14/05/2026 at 10:00:00\r\n\r\n";
    s += "[header]\r\nsatellites\r\ntime\r\nlatitude\r\nlongitude\r\nvelocity kmh\r\nheading\r\n"
         "height\r\nevent 1 time\r\nSolution Type\r\n\r\n";
    s += "[comments]\r\nBrake test lane 2\r\n\r\n";
    s += "[column names]\r\nsats time lat long velocity heading height event-1 Solution_Type heading\r\n\r\n";
    s += "[data]\r\n";
    const char *rows[] = {
        "140 100000.00 +01866.00000000 +00123.00000000 100.000 090.00 +0010.00 0.000000 +4 1.0",
        "140 100000.10 +01866.00000000 +00123.00050000 099.000 090.00 +0010.00 0.000000 +4 1.0",
        "140 100000.20 +01866.00000000 +00123.00100000 9.800000E+01 090.00 +0010.00 0.000000 +4 1.0",
        "204 100000.30 +01866.00000000 +00123.00150000 097.000 090.00 +0010.00 4.000000E-02 +4 1.0",
        "204 100000.40 +01866.00000000 +00123.00200000 090.000 090.00 +0010.00 0.000000 +3 1.0",
        "013 100000.50 +01866.00000000 +00123.00250000 080.000 090.00 +0010.00 0.000000 +1 1.0",
        "013 garbage",
    };
    for (const char *r : rows)
        s += QByteArray(r) + "\r\n";
    return s;
}

RecordedRun decode(const QByteArray &data)
{
    VboDecoder d;
    d.feed(data);
    Result<RecordedRun> r = d.finish();
    if (!r)
        qWarning() << r.error().toString();
    return r ? std::move(r).value() : RecordedRun{};
}

} // namespace

class TstVboDecoder : public QObject
{
    Q_OBJECT

private slots:
    void realVbox3iLog();
    void synthetic();
    void noDate();
    void chunked();
    void notVbo();
    void satsOutOfRange();
    void eventTimeThatDoesNotFit();
    void realBrakeStopEventTime();
};

void TstVboDecoder::realVbox3iLog()
{
    BRAKELAB_REQUIRE_SHARED(path, "vbo/racelogic-vbox3i-100hz-example.vbo");
    ReadOptions opts;
    const Result<RecordedRun> r = readLogFile(path, opts); // auto-detected
    QVERIFY2(r, qPrintable(r ? QString() : r.error().toString()));
    const RecordedRun &run = *r;
    QCOMPARE(run.format, QStringLiteral("vbo"));
    QCOMPARE(run.epochs.size(), size_t(1833));
    QCOMPARE(run.rejectedMessages, 0);
    QVERIFY(run.absoluteTime);
    // First row: "014 142619.860 +3141.68909263 +0099.51333601 000.018 226.24 +0181.51 ...":
    // lat 3141.68909263 min N = 52.3614849 deg, long 99.51333601 min W = -1.6585556 deg.
    const GnssEpoch &e = run.epochs.front();
    QVERIFY(near(e.latDeg, 3141.68909263 / 60.0, 1e-12));
    QVERIFY(near(e.latDeg, 52.3614849, 1e-7));
    QVERIFY(near(e.lonDeg, -1.6585556, 1e-7)); // positive long = West
    QVERIFY(near(e.speedMps, 0.018 / 3.6, 1e-12));
    QVERIFY(near(e.headingDeg, 226.24, 1e-12));
    QCOMPARE(e.headingSource, HeadingSource::CourseOverGround);
    QVERIFY(near(e.heightM, 181.51, 1e-12));
    QCOMPARE(e.satellites, qint16(14));
    QCOMPARE(int(e.fixQuality), fix::kAutonomous); // Solution_Type 1
    QCOMPARE(e.sourceLine, 122);
    // Date from the header "File created on 01/03/2016 @ 14:26"; the [comments] say the
    // logger applied "GPS Time offset by -15 seconds", i.e. GPS = time + 15 s.
    const qint64 expectNs = gpsNsFromUtc(CalendarDate{2016, 3, 1},
                                         (14 * 3600 + 26 * 60 + 19) * kNsPerS + 860 * kNsPerMs, 15);
    QVERIFY(near(e.timeS, double(expectNs) * 1e-9, 1e-6));
    CalendarDate d;
    qint64 nsOfDay = 0;
    utcFromGpsNs(qint64(e.timeS * 1e9), d, nsOfDay, 15);
    QCOMPARE(d.year, 2016);
    QCOMPARE(d.month, 3);
    QCOMPARE(d.day, 1);
    // 100 Hz and time-ordered.
    QVERIFY(near(run.epochs[1].timeS - run.epochs[0].timeS, 0.01, 1e-6));
    for (size_t i = 1; i < run.epochs.size(); ++i)
        QVERIFY(run.epochs[i].timeS > run.epochs[i - 1].timeS);
    // Not a braking run: event-1 stays 0 and no trigger bit.
    QVERIFY(run.pedalEvents.empty());
    QCOMPARE(run.originSource, OriginSource::FirstEpoch);
    QVERIFY(e.hasPosition());
    QVERIFY(run.comments.join(QLatin1Char('\n')).contains(QStringLiteral("GPS Time offset")));
    // The car creeps at about 1 km/h: the whole log stays within a few metres.
    for (const GnssEpoch &x : run.epochs)
        QVERIFY(std::hypot(x.eastM, x.northM) < 50.0);
}

void TstVboDecoder::synthetic()
{
    const RecordedRun run = decode(syntheticVbo());
    QCOMPARE(run.epochs.size(), size_t(6));
    QCOMPARE(run.rejectedMessages, 1); // "013 garbage"
    QCOMPARE(run.warnings.size(), size_t(1));
    QCOMPARE(run.warnings[0].line, 27);
    const GnssEpoch &e = run.epochs[0];
    QVERIFY(near(e.latDeg, 31.1, 1e-12));
    QVERIFY(near(e.lonDeg, -2.05, 1e-12));
    QCOMPARE(e.satellites, qint16(12));                // 140 = 128 (DGPS) + 12
    QCOMPARE(int(e.fixQuality), fix::kRtkFixed);       // Solution_Type 4
    QCOMPARE(int(run.epochs[4].fixQuality), fix::kRtkFloat);
    QVERIFY(near(e.headingDeg, 90.0, 1e-12));          // first "heading" column wins
    QVERIFY(near(run.epochs[2].speedMps, 98.0 / 3.6, 1e-12)); // scientific notation
    // Pedal: sats 204 = 128 + 64 + 12 from row 4, whose event-1 says the edge was 0.04 s
    // before it (the time counts back from the sample that carries it; vbox_common.h).
    QCOMPARE(run.pedalEvents.size(), size_t(1));
    QVERIFY(near(run.pedalEvents[0].timeS - run.epochs[3].timeS, -0.04, 1e-6));
    QCOMPARE(run.pedalEvents[0].sourceLine, 24);
    // Header date 14/05/2026 (DD/MM/YYYY), 10:00:00 UTC, table leap 18 s.
    QVERIFY(near(e.timeS,
                 double(gpsNsFromUtc(CalendarDate{2026, 5, 14}, 10 * 3600 * kNsPerS)) * 1e-9, 1e-6));
    // Moving west: east decreases.
    QVERIFY(run.epochs[5].eastM < run.epochs[0].eastM);
    QVERIFY(run.comments.contains(QStringLiteral("Brake test lane 2")));
}

void TstVboDecoder::noDate()
{
    const RecordedRun run = decode(syntheticVbo(false));
    QCOMPARE(run.epochs.size(), size_t(6));
    QVERIFY(!run.absoluteTime);
    QVERIFY(near(run.epochs[0].timeS, 36000.0 + 18.0, 1e-6));
}

void TstVboDecoder::chunked()
{
    const QByteArray s = syntheticVbo();
    const RecordedRun whole = decode(s);
    for (int chunk : {1, 2, 7, 64}) {
        VboDecoder d;
        for (qsizetype i = 0; i < s.size(); i += chunk)
            d.feed(QByteArrayView(s).sliced(i, std::min<qsizetype>(chunk, s.size() - i)));
        const Result<RecordedRun> r = d.finish();
        QVERIFY(r);
        QCOMPARE(r->epochs.size(), whole.epochs.size());
        QCOMPARE(r->pedalEvents.size(), whole.pedalEvents.size());
        for (size_t i = 0; i < whole.epochs.size(); ++i) {
            QCOMPARE(r->epochs[i].timeS, whole.epochs[i].timeS);
            QCOMPARE(r->epochs[i].sourceLine, whole.epochs[i].sourceLine);
            QCOMPARE(r->epochs[i].sourceOffset, whole.epochs[i].sourceOffset);
        }
    }
}

void TstVboDecoder::satsOutOfRange()
{
    // A sats field that is no byte (a fuzzed 1.3e46, 256) gives no satellite count and no pedal,
    // and a solution type beyond any int no fix: never a number cast out of range.
    QByteArray s = "File created on 14/05/2026 @ 10:00:00\r\n\r\n[column names]\r\n"
                   "sats time lat long velocity heading Solution_Type\r\n\r\n[data]\r\n";
    s += "13444444444444444444444444444444444444444444447 100000.00 +01800.00000 -06600.00000 "
         "050.000 090.00 4\r\n";
    s += "256 100000.05 +01800.00000 -06600.00100 050.000 090.00 1e300\r\n";
    s += "076 100000.10 +01800.00000 -06600.00200 050.000 090.00 4\r\n";
    const RecordedRun run = decode(s);
    QCOMPARE(run.epochs.size(), size_t(3));
    QCOMPARE(run.epochs[0].satellites, qint16(-1));
    QCOMPARE(run.epochs[1].satellites, qint16(-1));
    QCOMPARE(int(run.epochs[1].fixQuality), int(GnssEpoch().fixQuality));
    QCOMPARE(run.epochs[2].satellites, qint16(12)); // 76 = 64 (trigger) + 12
    QCOMPARE(int(run.epochs[2].fixQuality), fix::kRtkFixed);
    QCOMPARE(run.pedalEvents.size(), size_t(1)); // the trigger of row 3 only
}

void TstVboDecoder::eventTimeThatDoesNotFit()
{
    // A trigger with an event time of 0.9 s (no capture delay is that long), one with 0 (no
    // capture) and one in a file without event-1: each pedal event at its sample time, each
    // with a warning naming its line and offset.
    QByteArray s = "File created on 14/05/2026 @ 10:00:00\r\n\r\n[column names]\r\n"
                   "sats time lat long velocity heading event-1\r\n\r\n[data]\r\n";
    s += "012 100000.00 +01800.00000 -06600.00000 050.000 090.00 0.0\r\n";
    s += "076 100000.10 +01800.00000 -06600.00100 050.000 090.00 0.9\r\n";
    s += "012 100000.20 +01800.00000 -06600.00200 050.000 090.00 0.0\r\n";
    s += "076 100000.30 +01800.00000 -06600.00300 050.000 090.00 0.0\r\n";
    const RecordedRun run = decode(s);
    QCOMPARE(run.pedalEvents.size(), size_t(2));
    QCOMPARE(run.pedalEvents[0].timeS, run.epochs[1].timeS);
    QCOMPARE(run.pedalEvents[1].timeS, run.epochs[3].timeS);
    QCOMPARE(run.warnings.size(), size_t(2));
    QCOMPARE(run.warnings[0].line, qint64(8));
    QCOMPARE(run.warnings[0].offset, run.epochs[1].sourceOffset);
    QVERIFY2(run.warnings[0].detail.contains(QStringLiteral("0.9 s does not fit")),
             qPrintable(run.warnings[0].detail));
    QCOMPARE(run.warnings[1].line, qint64(10));
    QVERIFY2(run.warnings[1].detail.contains(QStringLiteral("without an event time")),
             qPrintable(run.warnings[1].detail));

    QByteArray noColumn = "File created on 14/05/2026 @ 10:00:00\r\n\r\n[column names]\r\n"
                          "sats time lat long velocity heading\r\n\r\n[data]\r\n";
    noColumn += "012 100000.00 +01800.00000 -06600.00000 050.000 090.00\r\n";
    noColumn += "076 100000.10 +01800.00000 -06600.00100 050.000 090.00\r\n";
    const RecordedRun n = decode(noColumn);
    QCOMPARE(n.pedalEvents.size(), size_t(1));
    QCOMPARE(n.pedalEvents[0].timeS, n.epochs[1].timeS);
    QCOMPARE(n.warnings.size(), size_t(1));
    QCOMPARE(n.warnings[0].line, qint64(8));
}

void TstVboDecoder::realBrakeStopEventTime()
{
    // The brake stop of Racelogic's ExampleBrakeStop re-encoded as .vbo: the trigger flag on
    // the row of 11:28:30.970 with event-1 = 0.011581 s, longer than the 10 ms interval. The
    // edge is 0.011581 s before that row (11:28:30.958419 UTC; the .vbb's "GNSS Event time"
    // record puts the capture there, tst_vbb_decoder), not 0.011581 s after the row before.
    BRAKELAB_REQUIRE_SHARED(path, "real/racelogic-brakestop-100hz.vbo");
    const Result<RecordedRun> r = readLogFile(path);
    QVERIFY(r);
    QCOMPARE(r->pedalEvents.size(), size_t(1));
    QVERIFY(r->warnings.empty());
    const qint64 row = gpsNsFromUtc(CalendarDate{2023, 10, 20},
                                    (11 * 3600 + 28 * 60 + 30) * kNsPerS + 970 * kNsPerMs);
    QVERIFY(near(r->pedalEvents[0].timeS, double(row) * 1e-9 - 0.011581, 1e-6));
    QCOMPARE(r->pedalEvents[0].sourceLine, qint64(7813));
}

void TstVboDecoder::notVbo()
{
    VboDecoder d;
    d.feed("hello\r\nworld\r\n");
    const Result<RecordedRun> r = d.finish();
    QVERIFY(!r);
    QCOMPARE(r.error().code, ErrorCode::Format);
    VboDecoder e;
    e.feed("[column names]\r\nsats time lat long\r\n[data]\r\n");
    const Result<RecordedRun> r2 = e.finish();
    QVERIFY(!r2);
    QCOMPARE(r2.error().code, ErrorCode::NoData);
}

QTEST_GUILESS_MAIN(TstVboDecoder)
#include "tst_vbo_decoder.moc"
