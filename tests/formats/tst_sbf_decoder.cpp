// SPDX-License-Identifier: GPL-3.0-or-later
// Septentrio SBF: CRC, framing behind NMEA's `$`, the real mosaic-X5/mosaic-H captures of
// shared/testdata/sbf (values checked by hand from the bytes), a broken stream, a mixed stream,
// the ExtEvent pedal time, ReceiverSetup identity and chunked feeding.
#include "core/analysis/brake_analysis.h"
#include "core/formats/format_table.h"
#include "core/formats/log_reader.h"
#include "core/formats/sbf_decoder.h"
#include "core/sim/braking_simulator.h"
#include "core/sim/sim_writers.h"
#include "tests/accuracy_support.h"
#include "tests/test_support.h"

#include <QFile>
#include <QtTest>

#include <cmath>

using namespace brakelab::core;
using namespace brakelab::core::formats;

namespace {

QByteArray readAll(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

struct Decoded {
    Result<RecordedRun> run;
    qint64 sbfFrames = 0, rejects = 0, ignored = 0, usedSbf = 0;
    std::vector<Warning> warnings;
};

Decoded decode(const QByteArray &bytes, std::unique_ptr<StreamDecoder> d, int chunk = 0)
{
    if (chunk <= 0)
        d->feed(bytes);
    else
        for (qsizetype i = 0; i < bytes.size(); i += chunk)
            d->feed(QByteArrayView(bytes).sliced(i, std::min<qsizetype>(chunk, bytes.size() - i)));
    Decoded out{d->finish(), 0, 0, 0, 0, {}};
    out.sbfFrames = d->framer().frames(FrameKind::Sbf);
    out.rejects = d->framer().rejects();
    out.ignored = d->context().ignoredMessages;
    out.usedSbf = d->context().usedFrames[int(FrameKind::Sbf)];
    out.warnings = d->context().warnings;
    return out;
}

/// One block by hand: number, revision, body (TOW, WNc, fields).
QByteArray block(quint16 number, quint8 rev, const QByteArray &body)
{
    return brakelab::core::sim::sbfBlock(number, rev, body);
}

template <class T>
void put(QByteArray &b, int at, T v)
{
    std::memcpy(b.data() + at, &v, sizeof v);
}

} // namespace

class TstSbfDecoder : public QObject
{
    Q_OBJECT

private slots:
    void crcIsXmodem()
    {
        QCOMPARE(sbfCrc16("123456789"), quint16(0x31C3)); // CRC-16/XMODEM check value
    }

    void realPvtGeodetic()
    {
        BRAKELAB_REQUIRE_SHARED(path, "sbf/pygpsdata_x5_pvtgeod.log");
        ReadOptions ro;
        ro.format = LogFormat::Sbf;
        const Result<RecordedRun> run = readLogFile(path, ro);
        QVERIFY2(run.ok(), qPrintable(run.ok() ? QString() : run.error().toString()));
        QCOMPARE(run->format, QStringLiteral("sbf"));
        QCOMPARE(run->epochs.size(), std::size_t(1));
        const GnssEpoch &e = run->epochs.front();
        // By hand (python struct on the bytes at offset 0): TOW 482847000 ms, WNc 2367,
        // Mode 6 (SBAS), Error 0, lat 0.93103... rad, lon -0.039212... rad, height 131.186 m,
        // Vn 0.0012262 Ve -0.00079572 m/s, COG do-not-use, NrSV 36, H/V accuracy 102/138 cm.
        QCOMPARE(e.timeS, 2367 * 604800.0 + 482847.0);
        QVERIFY(std::abs(e.latDeg - 53.34405249154133) < 1e-12);
        QVERIFY(std::abs(e.lonDeg - -2.246685985695232) < 1e-12);
        QVERIFY(std::abs(e.heightM - 131.18596542546626) < 1e-9);
        QVERIFY(std::abs(e.speedMps - std::hypot(0.0012262271484360099, -0.0007957226480357349)) < 1e-9);
        QCOMPARE(int(e.fixQuality), fix::kDifferential);
        QCOMPARE(int(e.satellites), 36);
        QVERIFY(std::abs(e.hAccM - 1.02f) < 1e-6f);
        QVERIFY(std::abs(e.vAccM - 1.38f) < 1e-6f);
        QVERIFY(!std::isfinite(e.headingDeg)); // COG do-not-use: no -2e10 heading
    }

    void realPvtCartesian()
    {
        // sbfdata.log (mosaic-X5) holds 58 PVTCartesian blocks, one a second, and no PVTGeodetic.
        BRAKELAB_REQUIRE_SHARED(path, "sbf/sbfdata.log");
        ReadOptions ro;
        ro.format = LogFormat::Sbf;
        const Result<RecordedRun> run = readLogFile(path, ro);
        QVERIFY2(run.ok(), qPrintable(run.ok() ? QString() : run.error().toString()));
        QCOMPARE(run->epochs.size(), std::size_t(58));
        QVERIFY(run->warnings.empty());
        const GnssEpoch &e = run->epochs.front();
        // By hand (python struct on the block at offset 0): TOW 218303000 ms, WNc 2367, Mode 1,
        // X 3803640.7362816357, Y -148798.1177624689, Z 5100638.07201242 m, Vx 0.0045911926,
        // Vy 0.00088811346, Vz -0.0022744148 m/s, NrSV 15, H/V accuracy 943/1059 cm. Geodetic by
        // Heiskanen-Moritz iteration in python (not GeographicLib): 53.45071392648109 deg,
        // -2.240263913972691 deg, 81.2779485359788 m; east/north speed 0.005124345684989399 m/s.
        QCOMPARE(e.timeS, 2367 * 604800.0 + 218303.0);
        QVERIFY(std::abs(e.latDeg - 53.45071392648109) < 1e-10);
        QVERIFY(std::abs(e.lonDeg - -2.240263913972691) < 1e-10);
        QVERIFY(std::abs(e.heightM - 81.2779485359788) < 1e-4);
        QVERIFY(std::abs(e.speedMps - 0.005124345684989399) < 1e-9);
        QCOMPARE(int(e.fixQuality), fix::kAutonomous);
        QCOMPARE(int(e.satellites), 15);
        QVERIFY(std::abs(e.hAccM - 9.43f) < 1e-5f);
        QCOMPARE(run->epochs[1].timeS, 2367 * 604800.0 + 218304.0);
    }

    void realAttEulerDoNotUse()
    {
        // The mosaic-X5 AttEuler block has Error 128, NrSV 255 and every angle -2e10.
        BRAKELAB_REQUIRE_SHARED(path, "sbf/pygpsdata_x5_attitude.log");
        const Decoded d = decode(readAll(path), std::make_unique<SbfDecoder>());
        QCOMPARE(d.sbfFrames, qint64(3));
        QCOMPARE(d.rejects, qint64(0));
        QCOMPARE(d.usedSbf, qint64(0));
        QCOMPARE(d.ignored, qint64(3));
        QVERIFY(!d.run.ok()); // nothing to evaluate, and no do-not-use heading made one
    }

    void everyRealCaptureFramesWithoutReject_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<int>("blocks");
        QTest::newRow("sbfdata") << QStringLiteral("sbf/sbfdata.log") << 232;
        QTest::newRow("x5pvt") << QStringLiteral("sbf/pygpsdata_x5pvt.log") << 64;
        QTest::newRow("x5status") << QStringLiteral("sbf/pygpsdata_x5status.log") << 39;
        QTest::newRow("measurements") << QStringLiteral("sbf/pygpsdata_x5_measurements.log") << 3;
        QTest::newRow("mosaicH") << QStringLiteral("sbf/pygpsdata_mosaicH_attitude.log") << 1;
    }
    void everyRealCaptureFramesWithoutReject()
    {
        QFETCH(QString, file);
        QFETCH(int, blocks);
        const QString path = brakelab::test::sharedTestData(file);
        if (path.isEmpty())
            QSKIP("shared test data not found (set BRAKELAB_SHARED_DIR); skipped");
        const Decoded d = decode(readAll(path), std::make_unique<SbfDecoder>(), 13);
        QCOMPARE(d.sbfFrames, qint64(blocks)); // counted with a python CRC check of the bytes
        QCOMPARE(d.rejects, qint64(0));
    }

    void realMixedStream()
    {
        // NMEA GLL + RTCM3 + NMEA RMC + SBF PVTGeodetic + SBF 4052: every frame found.
        BRAKELAB_REQUIRE_SHARED(path, "sbf/pygpsdata_mixed.log");
        const Decoded d = decode(readAll(path), std::make_unique<MixedStreamDecoder>());
        QVERIFY2(d.run.ok(), qPrintable(d.run.ok() ? QString() : d.run.error().toString()));
        QCOMPARE(d.sbfFrames, qint64(2));
        QCOMPARE(d.rejects, qint64(0));
        QCOMPARE(d.usedSbf, qint64(1));
        bool found = false;
        for (const GnssEpoch &e : d.run->epochs)
            if (e.timeS == 2367 * 604800.0 + 482847.0) {
                found = true;
                QVERIFY(std::abs(e.latDeg - 53.34405249154133) < 1e-12);
            }
        QVERIFY(found);
    }

    void realBrokenStream()
    {
        // The first block has length 0: rejected at offset 0, the six blocks after it are read.
        BRAKELAB_REQUIRE_SHARED(path, "sbf/pygpsdata_bad.log");
        const Decoded d = decode(readAll(path), std::make_unique<MixedStreamDecoder>(), 5);
        QCOMPARE(d.sbfFrames, qint64(6));
        QCOMPARE(d.rejects, qint64(1));
        bool offsetNamed = false;
        for (const Warning &w : d.warnings)
            offsetNamed |= w.offset == 0 && w.line == -1 // "offset 0: ...", not a line
                && w.detail == QLatin1String("SBF frame rejected: malformed (8 bytes)");
        QVERIFY(offsetNamed);
        const Result<RecordedRun> run = readLogFile(path);
        QVERIFY(!run.ok()); // no PVT block in it
        QVERIFY(!run.error().toString().isEmpty());
    }

    void extEventPedalTime()
    {
        // TOW 100000 ms, Offset 0.25 s, RxClkBias 0.001 s: t = 100.249 s of week 2400.
        QByteArray ev(24, '\0');
        put<quint32>(ev, 0, 100000);
        put<quint16>(ev, 4, 2400);
        ev[6] = 1; // EventA
        put<float>(ev, 8, 0.25f);
        put<double>(ev, 12, 0.001);
        QByteArray pvt(88, '\0');
        put<quint32>(pvt, 0, 100000);
        put<quint16>(pvt, 4, 2400);
        pvt[6] = 4; // RTK fixed
        put<double>(pvt, 8, 0.5);
        put<double>(pvt, 16, 0.2);
        put<double>(pvt, 24, 10.0);
        put<float>(pvt, 36, 3.0f);
        put<float>(pvt, 40, 4.0f);
        put<float>(pvt, 48, float(sbf::kDoNotUse));
        const QByteArray bytes = block(sbf::kPvtGeodetic, 2, pvt) + block(sbf::kExtEvent, 1, ev);
        QCOMPARE(detectLogFormat(bytes), LogFormat::Mixed); // as UBX: read mixed, named by family
        const Decoded d = decode(bytes, std::make_unique<SbfDecoder>());
        QVERIFY(d.run.ok());
        QCOMPARE(d.run->pedalEvents.size(), std::size_t(1));
        QVERIFY(std::abs(d.run->pedalEvents[0].timeS - (2400 * 604800.0 + 100.249)) < 1e-6);
        QCOMPARE(d.run->pedalEvents[0].channel, 1);
        QVERIFY(std::abs(d.run->epochs[0].speedMps - 5.0) < 1e-6);
        QCOMPARE(int(d.run->epochs[0].fixQuality), fix::kRtkFixed);
    }

    void simulatedStreamKeepsEventsAndIdentity()
    {
        sim::SimConfig cfg;
        cfg.rateHz = 20;
        cfg.runs = 2;
        cfg.seed = 5;
        const sim::SimulatedSession s = sim::simulate(cfg);
        sim::WriterOptions wo;
        wo.markClockOffsetS = 0.000437; // receiver clock ahead of GPS
        const QByteArray bytes = sim::writeSbf(s.run, wo);
        QCOMPARE(detectLogFormat(bytes), LogFormat::Mixed); // as UBX: read mixed, named by family
        const Decoded whole = decode(bytes, std::make_unique<SbfDecoder>());
        const Decoded chunked = decode(bytes, std::make_unique<SbfDecoder>(), 7);
        QVERIFY(whole.run.ok() && chunked.run.ok());
        QCOMPARE(whole.run->epochs.size(), s.run.epochs.size());
        QCOMPARE(chunked.run->epochs.size(), s.run.epochs.size());
        QCOMPARE(whole.run->pedalEvents.size(), s.run.pedalEvents.size());
        for (std::size_t i = 0; i < s.run.pedalEvents.size(); ++i) {
            const double truth = s.run.absoluteTime ? s.run.pedalEvents[i].timeS
                                                    : wo.gpsDayStartS + s.run.pedalEvents[i].timeS;
            QVERIFY2(std::abs(whole.run->pedalEvents[i].timeS - truth) < 1e-6,
                     qPrintable(QString::number(whole.run->pedalEvents[i].timeS - truth)));
            QCOMPARE(chunked.run->pedalEvents[i].timeS, whole.run->pedalEvents[i].timeS);
        }
        for (std::size_t i = 0; i < s.run.epochs.size(); i += 37) {
            QCOMPARE(chunked.run->epochs[i].timeS, whole.run->epochs[i].timeS);
            QCOMPARE(chunked.run->epochs[i].speedMps, whole.run->epochs[i].speedMps);
            QCOMPARE(whole.run->epochs[i].headingSource, HeadingSource::DualAntenna);
        }
        QVERIFY2(whole.run->comments.contains(QStringLiteral("Septentrio product mosaic-H (simulated)")),
                 qPrintable(whole.run->comments.join(u'|')));
        QVERIFY(whole.run->comments.contains(QStringLiteral("Septentrio serial 3012345")));
        QVERIFY(whole.run->comments.contains(QStringLiteral("Septentrio receiver BRAKELAB-SIM")));
        QVERIFY(whole.run->comments.contains(QStringLiteral("Septentrio firmware 4.14.10")));
        // A corrupted CRC: that block is rejected, the rest still read.
        QByteArray bad = bytes;
        bad[400] = char(bad[400] ^ 0x55);
        const Decoded d = decode(bad, std::make_unique<SbfDecoder>());
        QVERIFY(d.run.ok());
        QCOMPARE(d.rejects, qint64(1));
        std::size_t positioned = 0;
        for (const GnssEpoch &e : d.run->epochs)
            positioned += e.hasPosition() ? 1 : 0;
        QCOMPARE(positioned, s.run.epochs.size() - 1); // the first PVTGeodetic (bytes 348..443)
    }

    void simulatedRunsMeetTheAccuracyGoals()
    {
        // docs/accuracy.md goals (RMS): S 1.0 cm, v_a0 0.03 km/h, MFDD 0.03 m/s², t_r 10 ms,
        // yaw 0.05°; a 50 Hz session written as SBF, read back and evaluated against the truth.
        sim::SimConfig cfg;
        cfg.rateHz = 50;
        cfg.runs = 12;
        cfg.seed = 4242;
        const sim::SimulatedSession s = sim::simulate(cfg);
        ReadOptions ro;
        ro.base = cfg.origin;
        const Result<RecordedRun> run = readLogData(sim::writeSbf(s.run), QStringLiteral("sim.sbf"), ro);
        QVERIFY(run.ok());
        QCOMPARE(run->format, QStringLiteral("sbf"));
        brakelab::test::verifyAccuracyGoals(*run, s);
    }

    void tableRow()
    {
        QCOMPARE(parseLogFormat(u"SBF"), std::optional<LogFormat>(LogFormat::Sbf));
        QCOMPARE(logFormatName(LogFormat::Sbf), QStringLiteral("sbf"));
        QVERIFY(logFilePatterns().contains(QStringLiteral("*.sbf")));
        QCOMPARE(detectLogFormat("$GPGGA,1*00\r\n"), LogFormat::Mixed);
    }
};

QTEST_GUILESS_MAIN(TstSbfDecoder)
#include "tst_sbf_decoder.moc"
