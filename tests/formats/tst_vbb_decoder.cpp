// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/analysis/brake_analysis.h"
#include "core/formats/gnss_time.h"
#include "core/formats/log_reader.h"
#include "core/formats/vbb_decoder.h"
#include "core/formats/vbo_decoder.h"
#include "tests/test_support.h"

#include <QFile>
#include <QtTest>

#include <bit>
#include <cmath>

using namespace brakelab::core;
using namespace brakelab::core::formats;

namespace {

bool near(double a, double b, double tol) { return std::abs(a - b) <= tol; }

/// A small big-endian .vbb written field by field as Racelogic's readers document it: one
/// channel group of satellites, time, latitude, longitude, velocity, heading, height,
/// Solution Type and Event 1 time at 10 Hz, a second group without position, a trigger reported
/// on sample 4 with an event time of 0.04 s.
class VbbWriter
{
public:
    QByteArray bytes;
    void u(quint64 v, int n)
    {
        for (int i = n - 1; i >= 0; --i)
            bytes.append(char((v >> (8 * i)) & 0xFF));
    }
    void f8(double v) { u(std::bit_cast<quint64>(v), 8); }
    void f4(float v) { u(std::bit_cast<quint32>(v), 4); }
    void str(const QByteArray &s)
    {
        Q_ASSERT(s.size() < 128);
        bytes.append(char(s.size()));
        bytes.append(s);
    }
    void dictString(const QByteArray &name, const QByteArray &value)
    {
        u(6, 1), u(0, 1), str(name), u(12, 1), str(value);
    }
    void channel(quint16 id, quint8 group, const QByteArray &name, const QByteArray &units,
                 quint8 type, double scale = 1.0)
    {
        u(7, 1), u(id, 2), u(group, 1), str(name), str(name), str(units), u(type, 1), f8(scale),
            f8(0.0), str("");
    }
};

/// .NET ticks (UTC kind) of 2026-05-14 10:00:00.
quint64 ticksUtc()
{
    const qint64 days = daysFromCivil(2026, 5, 14) + 719162;
    return quint64(days * 864'000'000'000 + qint64(10) * 3600 * 10'000'000) | (quint64(1) << 62);
}

QByteArray syntheticVbb()
{
    VbbWriter w;
    w.bytes = "VBB";
    w.u(2, 1);         // format version
    w.u(1, 4);         // flags: big-endian
    w.u(ticksUtc(), 8); // created
    w.u(ticksUtc(), 8); // modified
    w.u(6, 1), w.u(0, 1), w.str("SerialNumber"), w.u(4, 1), w.u(4711, 4);
    w.dictString("PPC Version", "01.02 build 0003");
    w.u(6, 1), w.u(0, 1), w.str("GNSS Offset"), w.u(3, 1), w.u(quint16(qint16(-18)), 2);
    w.u(13, 1), w.u(0, 2), w.str("EEPROM"), w.u(13, 1), w.u(3, 1), w.bytes.append("\x01\x02\x03", 3);
    w.channel(256, 1, "satellites", "", 4);
    w.channel(257, 1, "time", "s", 5, double(0.001f)); // a float scale, as VBOX writes it
    w.channel(258, 1, "latitude", "", 9);
    w.channel(259, 1, "longitude", "", 9);
    w.channel(260, 1, "velocity", "kmh", 8);
    w.channel(261, 1, "heading", "", 8);
    w.channel(262, 1, "height", "m", 9);
    w.channel(279, 1, "Solution Type", "", 4);
    w.channel(284, 1, "Event 1 time", "", 8);
    w.u(8, 1), w.u(1, 1), w.u(9, 2);
    for (quint16 id : {256, 257, 258, 259, 260, 261, 262, 279, 284})
        w.u(id, 2);
    w.u(5, 1), w.u(1, 1), w.str("GNSS Standard Channels");
    w.channel(10752, 42, "ADC_CH1", "Volts", 8);
    w.u(8, 1), w.u(42, 1), w.u(1, 2), w.u(10752, 2);
    for (int i = 0; i < 6; ++i) {
        w.u(9, 1), w.u(quint32(360180000 + 1000 * i), 4), w.u(1, 1);
        w.u(12, 4);                                  // satellites
        w.u(quint32(36000000 + 100 * i), 4);         // 10:00:00.0 + 0.1 s * i, in ms
        w.f8(1866.0);                                // latitude, minutes N
        w.f8(-123.0 - 0.0005 * i);                   // longitude, minutes E (negative: West)
        w.f4(float(100.0 - 2.0 * i));                // km/h
        w.f4(270.0f);                                // heading
        w.f8(10.0);                                  // height
        w.u(i < 4 ? 4 : 3, 4);                       // RTK fixed, then float
        w.f4(i == 3 ? 0.04f : 0.0f);                 // Event 1 time
        w.u(9, 1), w.u(quint32(360180000 + 1000 * i), 4), w.u(42, 1), w.f4(1.5f);
    }
    return w.bytes;
}

Result<RecordedRun> decodeVbb(QByteArrayView data, int chunk = 0)
{
    VbbDecoder d;
    if (chunk <= 0)
        d.feed(data);
    else
        for (qsizetype i = 0; i < data.size(); i += chunk)
            d.feed(data.sliced(i, std::min<qsizetype>(chunk, data.size() - i)));
    return d.finish();
}

TestConditions conditions()
{
    TestConditions c;
    c.filter = FilterMode::Iso15037;
    return c;
}

} // namespace

class TstVbbDecoder : public QObject
{
    Q_OBJECT

private slots:
    void synthetic();
    void chunked();
    void detectedAndNamed();
    void truncated();
    void broken();
    void realBrakeStop();
    void realSameRunAsVbo();
    void realTruncated();
};

void TstVbbDecoder::synthetic()
{
    VbbDecoder d;
    d.feed(syntheticVbb());
    QCOMPARE(d.info().serialNumber, QStringLiteral("4711"));
    QCOMPARE(d.info().gnssOffsetS, std::optional<int>(-18));
    const Result<RecordedRun> r = d.finish();
    QVERIFY2(r, qPrintable(r ? QString() : r.error().detail));
    const RecordedRun &run = *r;
    QCOMPARE(run.format, QStringLiteral("vbb"));
    QCOMPARE(run.epochs.size(), size_t(6)); // the ADC group gives no epochs
    QCOMPARE(run.rejectedMessages, 0);
    QVERIFY(run.warnings.empty());
    QVERIFY(run.absoluteTime);
    const GnssEpoch &e = run.epochs.front();
    QVERIFY(near(e.latDeg, 31.1, 1e-12));
    QVERIFY(near(e.lonDeg, -2.05, 1e-12)); // negative minutes = West
    QVERIFY(near(e.speedMps, 100.0 / 3.6, 1e-6));
    QVERIFY(near(e.headingDeg, 270.0, 1e-12));
    QVERIFY(near(e.heightM, 10.0, 1e-12));
    QCOMPARE(e.satellites, qint16(12));
    QCOMPARE(int(e.fixQuality), fix::kRtkFixed);
    QCOMPARE(int(run.epochs[4].fixQuality), fix::kRtkFloat);
    // 10:00:00 UTC on the header's date, GPS = UTC + 18 s ("GNSS Offset" -18).
    QVERIFY(near(e.timeS,
                 double(gpsNsFromUtc(CalendarDate{2026, 5, 14}, 10 * 3600 * kNsPerS, 18)) * 1e-9,
                 1e-9));
    // The float time scale is read as 0.001: samples exactly 0.1 s apart, not 0.1000000047.
    QVERIFY(near(run.epochs[5].timeS - run.epochs[0].timeS, 0.5, 1e-6));
    // The trigger reported on sample 4 (t0 + 0.3 s) happened 0.04 s before it.
    QCOMPARE(run.pedalEvents.size(), size_t(1));
    QVERIFY(near(run.pedalEvents[0].timeS - run.epochs[3].timeS, -double(0.04f), 1e-6));
    QVERIFY(run.pedalEvents[0].sourceOffset > 0);
    QCOMPARE(run.pedalEvents[0].sourceOffset, run.epochs[3].sourceOffset);
    QVERIFY(run.comments.contains(QStringLiteral("VBOX serial number 4711")));
    QVERIFY(run.comments.contains(QStringLiteral("PPC Version 01.02 build 0003")));
}

void TstVbbDecoder::chunked()
{
    const QByteArray s = syntheticVbb();
    const Result<RecordedRun> whole = decodeVbb(s);
    QVERIFY(whole);
    for (int chunk : {1, 2, 7, 64, 1000}) {
        const Result<RecordedRun> r = decodeVbb(s, chunk);
        QVERIFY(r);
        QCOMPARE(r->epochs.size(), whole->epochs.size());
        QCOMPARE(r->pedalEvents.size(), whole->pedalEvents.size());
        for (size_t i = 0; i < whole->epochs.size(); ++i) {
            QCOMPARE(r->epochs[i].timeS, whole->epochs[i].timeS);
            QCOMPARE(r->epochs[i].sourceOffset, whole->epochs[i].sourceOffset);
        }
    }
}

void TstVbbDecoder::detectedAndNamed()
{
    QCOMPARE(detectLogFormat(syntheticVbb()), LogFormat::Vbb);
    QCOMPARE(detectLogFormat("VBBX is not a version"), LogFormat::Mixed);
    QCOMPARE(parseLogFormat(u"VBB"), std::optional<LogFormat>(LogFormat::Vbb));
    QCOMPARE(logFormatName(LogFormat::Vbb), QStringLiteral("vbb"));
    const Result<RecordedRun> r = readLogData(syntheticVbb(), QStringLiteral("x.vbb"));
    QVERIFY(r);
    QCOMPARE(r->format, QStringLiteral("vbb"));
    QCOMPARE(r->sourcePath, QStringLiteral("x.vbb"));
}

void TstVbbDecoder::truncated()
{
    const QByteArray s = syntheticVbb();
    // Cut inside the last sample: the five before it decode, a warning names where it stopped.
    const qsizetype cut = s.size() - 20;
    const Result<RecordedRun> r = decodeVbb(s.first(cut));
    QVERIFY(r);
    QCOMPARE(r->epochs.size(), size_t(5));
    QVERIFY(!r->warnings.empty());
    const Warning &w = r->warnings.back();
    QVERIFY(w.offset > 0 && w.offset < cut);
    QVERIFY2(w.detail.contains(QStringLiteral("ends inside a record")), qPrintable(w.detail));
    QVERIFY(w.detail.startsWith(QStringLiteral("VBB decoding stopped: ")));
    // Cut inside the header: no epoch, an error with the offset.
    for (qsizetype n : {qsizetype(2), qsizetype(10), qsizetype(60)}) {
        const Result<RecordedRun> h = decodeVbb(s.first(n));
        QVERIFY(!h);
        QCOMPARE(h.error().code, ErrorCode::Format);
        QVERIFY(h.error().offset >= 0 && h.error().offset <= n);
        QVERIFY2(h.error().detail.contains(QStringLiteral("VBB")), qPrintable(h.error().detail));
        if (n < 24) // the header is 8 bytes and two 8-byte date-times
            QCOMPARE(h.error().message, MessageCode::VbbEndsInHeader);
    }
}

void TstVbbDecoder::broken()
{
    QByteArray s = syntheticVbb();
    // Not a .vbb at all.
    const Result<RecordedRun> notVbb = decodeVbb("VBX\x02 hello");
    QVERIFY(!notVbb);
    QCOMPARE(notVbb.error().code, ErrorCode::Format);
    QCOMPARE(notVbb.error().offset, qint64(0));
    QCOMPARE(notVbb.error().message, MessageCode::VbbNotVbb); // worded by the application
    // An unknown record type where the fourth sample starts: three epochs, then a warning with
    // that offset.
    const Result<RecordedRun> whole = decodeVbb(s);
    QVERIFY(whole);
    const qint64 fourth = whole->epochs[3].sourceOffset;
    QByteArray damaged = s;
    damaged[fourth] = char(0x42);
    const Result<RecordedRun> r = decodeVbb(damaged);
    QVERIFY(r);
    QCOMPARE(r->epochs.size(), size_t(3));
    QCOMPARE(r->warnings.back().offset, fourth);
    QVERIFY2(r->warnings.back().detail.contains(QStringLiteral("record type 66")),
             qPrintable(r->warnings.back().detail));
    // A string length running past any record (0xFF 0xFF ... 7-bit groups) stops with a reason.
    QByteArray longName = s.first(24);
    longName.append("\x06\x00\xFF\xFF\xFF\x7F", 6);
    const Result<RecordedRun> l = decodeVbb(longName);
    QVERIFY(!l);
    QCOMPARE(l.error().offset, qint64(24));
    QVERIFY2(l.error().detail.contains(QStringLiteral("length")), qPrintable(l.error().detail));
    // An event time that does not fit (2 s): the event at the sample time, with a warning.
    QByteArray late = s;
    const QByteArray ev = QByteArray::fromHex("3d23d70a"); // 0.04f
    const qsizetype at = late.indexOf(ev);
    QVERIFY(at > 0);
    late.replace(at, 4, QByteArray::fromHex("40000000")); // 2.0f
    const Result<RecordedRun> lr = decodeVbb(late);
    QVERIFY(lr);
    QCOMPARE(lr->pedalEvents.size(), size_t(1));
    QCOMPARE(lr->pedalEvents[0].timeS, lr->epochs[3].timeS);
    QCOMPARE(lr->warnings.size(), size_t(1));
    QCOMPARE(lr->warnings[0].offset, lr->epochs[3].sourceOffset);
    QVERIFY2(lr->warnings[0].detail.contains(QStringLiteral("does not fit")),
             qPrintable(lr->warnings[0].detail));
}

void TstVbbDecoder::realBrakeStop()
{
    BRAKELAB_REQUIRE_SHARED(path, "real/racelogic-brakestop-100hz.vbb");
    const Result<RecordedRun> r = readLogFile(path); // auto-detected
    QVERIFY2(r, qPrintable(r ? QString() : r.error().detail));
    const RecordedRun &run = *r;
    QCOMPARE(run.format, QStringLiteral("vbb"));
    // 8582 samples of "GNSS Standard Channels" at 100 Hz (85.8 s); other groups give none.
    QCOMPARE(run.epochs.size(), size_t(8582));
    QCOMPARE(run.rejectedMessages, 0);
    QVERIFY(run.absoluteTime);
    // First sample, at file offset 436864 (after 5 EEPROM/lane dumps), as hand-read with the
    // layout of Racelogic's readers: time 41233390 ms = 11:27:13.390 UTC, latitude
    // 3119.118390539653', longitude -63.44192793019917' (West), 0.02745578 km/h, heading
    // 317.48187 deg, height 176.2101491 m, 19 satellites, Solution Type 1.
    const GnssEpoch &e = run.epochs.front();
    QCOMPARE(e.sourceOffset, qint64(436864));
    QVERIFY(near(e.latDeg, 3119.118390539653 / 60.0, 1e-12));
    QVERIFY(near(e.lonDeg, -63.44192793019917 / 60.0, 1e-12));
    QVERIFY(near(e.speedMps, 0.027455776929855347 / 3.6, 1e-9));
    QVERIFY(near(e.headingDeg, 317.48187255859375, 1e-9));
    QVERIFY(near(e.heightM, 176.21014913264662, 1e-9));
    QCOMPARE(e.satellites, qint16(19));
    QCOMPARE(int(e.fixQuality), fix::kAutonomous);
    // Date 2023-10-20 (dictionary "Date"), GNSS Offset -18 s.
    const qint64 t0 = gpsNsFromUtc(CalendarDate{2023, 10, 20},
                                   (11 * 3600 + 27 * 60 + 13) * kNsPerS + 390 * kNsPerMs, 18);
    QVERIFY(near(e.timeS, double(t0) * 1e-9, 1e-6));
    QVERIFY(near(run.epochs[1].timeS - e.timeS, 0.01, 1e-6));
    // One trigger: "Event 1 time" 0.01158128 s on the sample of 11:28:30.970 UTC. The file's
    // "GNSS Event time" record has the capture at GPS 41328.958008121 s of day plus a clock
    // bias of 0.000410618 s = 41328.958418739 s, which is 11:28:30.958419 UTC: the event time
    // counts back from the sample that carries it.
    QCOMPARE(run.pedalEvents.size(), size_t(1));
    const qint64 tEv = gpsNsFromUtc(CalendarDate{2023, 10, 20},
                                    (11 * 3600 + 28 * 60 + 30) * kNsPerS + 958419 * 1000, 18);
    QVERIFY2(near(run.pedalEvents[0].timeS, double(tEv) * 1e-9, 2e-6),
             qPrintable(QString::number(run.pedalEvents[0].timeS - double(tEv) * 1e-9)));
    QVERIFY(run.pedalEvents[0].sourceOffset > e.sourceOffset);
    // The logger's identity from the header.
    VbbDecoder d;
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    d.feed(f.read(4096));
    QCOMPARE(d.info().formatVersion, 2);
    QCOMPARE(d.info().serialNumber, QStringLiteral("12411"));
    QCOMPARE(d.info().unitType, QStringLiteral("27490"));
    QVERIFY(d.info().versions.contains(
        qMakePair(QStringLiteral("GNSS Version"), QStringLiteral("5.5.2+2306270006"))));
    QVERIFY(d.info().versions.contains(
        qMakePair(QStringLiteral("PPC Version"), QStringLiteral("00.00 build 0543"))));
    QVERIFY(run.comments.contains(QStringLiteral("VBOX serial number 12411")));
}

void TstVbbDecoder::realSameRunAsVbo()
{
    BRAKELAB_REQUIRE_SHARED(vbbPath, "real/racelogic-brakestop-100hz.vbb");
    BRAKELAB_REQUIRE_SHARED(vboPath, "real/racelogic-brakestop-100hz.vbo");
    const Result<RecordedRun> vbb = readLogFile(vbbPath);
    const Result<RecordedRun> vbo = readLogFile(vboPath);
    QVERIFY(vbb);
    QVERIFY(vbo);
    QCOMPARE(vbo->format, QStringLiteral("vbo"));
    QCOMPARE(vbb->epochs.size(), vbo->epochs.size());
    for (size_t i = 0; i < vbb->epochs.size(); i += 97) {
        const GnssEpoch &a = vbb->epochs[i];
        const GnssEpoch &b = vbo->epochs[i];
        QVERIFY(near(a.timeS, b.timeS, 1e-6));
        QVERIFY(near(a.latDeg, b.latDeg, 1e-9)); // the .vbo text keeps 8 decimals of a minute
        QVERIFY(near(a.lonDeg, b.lonDeg, 1e-9));
        QVERIFY(near(a.speedMps, b.speedMps, 0.001 / 3.6));
    }
    // The same trigger in both (the .vbo writes 0.011581 s for 0.01158128 s).
    QCOMPARE(vbb->pedalEvents.size(), size_t(1));
    QCOMPARE(vbo->pedalEvents.size(), size_t(1));
    QVERIFY(near(vbb->pedalEvents[0].timeS, vbo->pedalEvents[0].timeS, 1e-6));
    QVERIFY(vbo->warnings.empty());

    const Result<LogAnalysis> a = analyzeLog(*vbb, conditions());
    const Result<LogAnalysis> b = analyzeLog(*vbo, conditions());
    QVERIFY(a);
    QVERIFY(b);
    QCOMPARE(a->runs.size(), size_t(1));
    QCOMPARE(b->runs.size(), size_t(1));
    const BrakeRunResult &ra = a->runs[0];
    const BrakeRunResult &rb = b->runs[0];
    // About 61 m from 112 km/h (testdata/real/SOURCES.md).
    QVERIFY2(ra.brakingDistanceM > 55 && ra.brakingDistanceM < 70,
             qPrintable(QString::number(ra.brakingDistanceM)));
    QVERIFY2(near(ra.vA0Mps * 3.6, 112.0, 1.0), qPrintable(QString::number(ra.vA0Mps * 3.6)));
    QVERIFY2(near(ra.brakingDistanceM, rb.brakingDistanceM, 0.02),
             qPrintable(QStringLiteral("S vbb %1 m, vbo %2 m")
                            .arg(ra.brakingDistanceM, 0, 'f', 4)
                            .arg(rb.brakingDistanceM, 0, 'f', 4)));
    QVERIFY2(near(ra.vA0Mps * 3.6, rb.vA0Mps * 3.6, 0.05),
             qPrintable(QStringLiteral("v_a0 vbb %1 km/h, vbo %2 km/h")
                            .arg(ra.vA0Mps * 3.6, 0, 'f', 4)
                            .arg(rb.vA0Mps * 3.6, 0, 'f', 4)));
}

void TstVbbDecoder::realTruncated()
{
    BRAKELAB_REQUIRE_SHARED(path, "real/racelogic-brakestop-100hz.vbb");
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray all = f.readAll();
    // Cut one byte into the 1001st sample record of group 1 (82 bytes each, 200 per 0.01 s
    // with the other groups): everything before decodes, the warning names the cut's record.
    const qsizetype cut = 436864 + 200 * 1000 + 1;
    const Result<RecordedRun> r = decodeVbb(QByteArrayView(all).first(cut), 65536);
    QVERIFY(r);
    QCOMPARE(r->epochs.size(), size_t(1000));
    QCOMPARE(r->warnings.back().offset, qint64(cut - 1));
    QVERIFY2(r->warnings.back().detail.contains(QStringLiteral("ends inside a record")),
             qPrintable(r->warnings.back().detail));
    // Cut in the EEPROM dump: no samples, the error says where.
    const Result<RecordedRun> h = decodeVbb(QByteArrayView(all).first(5000));
    QVERIFY(!h);
    QVERIFY(h.error().offset > 0 && h.error().offset < 5000);
}

QTEST_GUILESS_MAIN(TstVbbDecoder)
#include "tst_vbb_decoder.moc"
