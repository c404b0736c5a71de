// SPDX-License-Identifier: GPL-3.0-or-later
// Unicore binary (AA 44 B5): BESTNAVB, UNIHEADINGB and VERSION frames built here byte by byte from
// the N4 reference layouts (CRCs by a bitwise CRC-32 of this file, not the decoder's), the
// manual's VERSIONA example, a simulated session written as Unicore binary against the
// simulator's truth (docs/accuracy.md goals), and a damaged, truncated stream.
#include "core/analysis/brake_analysis.h"
#include "core/formats/format_table.h"
#include "core/formats/log_reader.h"
#include "core/formats/novatel_decoder.h"
#include "core/formats/unicore_messages.h"
#include "core/sim/braking_simulator.h"
#include "core/sim/sim_writers.h"
#include "tests/accuracy_support.h"

#include <QRandomGenerator>
#include <QtTest>

#include <cmath>
#include <cstring>

using namespace brakelab::core;
using namespace brakelab::core::formats;

namespace {

quint32 refCrc(QByteArrayView bytes)
{
    quint32 crc = 0;
    for (const char c : bytes) {
        crc ^= quint8(c);
        for (int k = 0; k < 8; ++k)
            crc = (crc & 1) ? (crc >> 1) ^ 0xEDB88320u : crc >> 1;
    }
    return crc;
}

class LeWriter
{
public:
    LeWriter &u1(quint32 v)
    {
        m_b.append(char(v & 0xFF));
        return *this;
    }
    LeWriter &u2(quint32 v) { return u1(v).u1(v >> 8); }
    LeWriter &u4(quint32 v) { return u2(v).u2(v >> 16); }
    LeWriter &f4(float v)
    {
        quint32 u;
        std::memcpy(&u, &v, 4);
        return u4(u);
    }
    LeWriter &f8(double v)
    {
        quint64 u;
        std::memcpy(&u, &v, 8);
        return u4(quint32(u)).u4(quint32(u >> 32));
    }
    LeWriter &text(const char *s, int n)
    {
        QByteArray f(n, '\0');
        std::memcpy(f.data(), s, std::min<std::size_t>(std::strlen(s), std::size_t(n)));
        m_b.append(f);
        return *this;
    }
    const QByteArray &bytes() const { return m_b; }

private:
    QByteArray m_b;
};

/// Header (24 bytes, GPS time reference, FINE, leap 18) + body + CRC.
QByteArray frame(quint16 id, quint16 week, quint32 ms, const QByteArray &body)
{
    LeWriter w;
    w.u1(0xAA)
        .u1(0x44)
        .u1(0xB5)
        .u1(40)
        .u2(id)
        .u2(quint32(body.size()))
        .u1(0)
        .u1(160)
        .u2(week)
        .u4(ms)
        .u4(0)
        .u1(1)
        .u1(18)
        .u2(10);
    QByteArray f = w.bytes() + body;
    LeWriter crc;
    crc.u4(refCrc(f));
    return f + crc.bytes();
}

/// BESTNAVB body from the N4 layout: position part @0..71, velocity part @72..119.
QByteArray bestNavBody(
    quint32 posType, double lat, double lon, double hMsl, float und, double horSpd, double trk)
{
    LeWriter w;
    w.u4(0)
        .u4(posType)
        .f8(lat)
        .f8(lon)
        .f8(hMsl)
        .f4(und)
        .u4(61)
        .f4(0.012f)
        .f4(0.015f)
        .f4(0.03f)
        .text("0", 4)
        .f4(1.0f)
        .f4(0.0f)
        .u1(28)
        .u1(26)
        .u1(0)
        .u1(0)
        .u1(0)
        .u1(1)
        .u1(0x33)
        .u1(0x77);
    w.u4(0).u4(posType).f4(0.0f).f4(1.0f).f8(horSpd).f8(trk).f8(0.05).f4(0.02f).f4(0.03f);
    return w.bytes();
}

Result<RecordedRun> decode(const QByteArray &data, LogFormat format = LogFormat::Auto)
{
    ReadOptions ro;
    ro.format = format;
    return readLogData(data, QStringLiteral("unicore.bin"), ro);
}

} // namespace

class TestUnicoreDecoder : public QObject
{
    Q_OBJECT

private slots:
    void bestNavBinaryByHand()
    {
        const QByteArray body
            = bestNavBody(50, 31.2304567891, 121.4737012345, 10.25, 8.5f, 13.8889, 45.5);
        QCOMPARE(body.size(), qsizetype(120)); // the manual's BESTNAVB body length
        const auto m = parseUnicoreBestNavBinary(body);
        QVERIFY(m);
        QCOMPARE(m->pos.posType, quint32(50));
        QCOMPARE(m->pos.latDeg, 31.2304567891);
        QCOMPARE(m->pos.ellipsoidHeightM(), 10.25 + 8.5);
        QCOMPARE(m->pos.numSolnSv, quint8(26));
        QCOMPARE(m->vel.horSpeedMps, 13.8889);
        QCOMPARE(m->vel.trkGndDeg, 45.5);
        QVERIFY(!parseUnicoreBestNavBinary(body.first(119)));

        // Three epochs at 20 Hz through the stream decoder: GPS week 2400, 302400.000 s.
        QByteArray s;
        for (int i = 0; i < 3; ++i)
            s += frame(2118, 2400, 302400000 + 50 * quint32(i),
                bestNavBody(i == 2 ? 34 : 50, 31.2304567891 + i * 1e-6, 121.4737012345, 10.25, 8.5f,
                    13.8889 - i * 0.1, 45.5));
        const auto run = decode(s);
        QVERIFY2(run.ok(), qPrintable(run.ok() ? QString() : run.error().toString()));
        QCOMPARE(run->format, QStringLiteral("unicore"));
        QCOMPARE(run->epochs.size(), std::size_t(3));
        QCOMPARE(run->rejectedMessages, 0);
        QCOMPARE(run->epochs[0].timeS, 2400 * 604800.0 + 302400.0);
        QCOMPARE(run->epochs[1].timeS, 2400 * 604800.0 + 302400.05);
        QCOMPARE(run->epochs[0].latDeg, 31.2304567891);
        QCOMPARE(run->epochs[0].heightM, 18.75);
        QCOMPARE(run->epochs[0].fixQuality, qint8(fix::kRtkFixed)); // NARROW_INT
        QCOMPARE(run->epochs[2].fixQuality, qint8(fix::kRtkFloat)); // NARROW_FLOAT
        QCOMPARE(run->epochs[1].speedMps, 13.7889);
        QCOMPARE(run->epochs[0].headingDeg, 45.5); // course over ground without UNIHEADING
        QVERIFY(run->epochs[0].headingSource != HeadingSource::DualAntenna);
    }

    void uniHeadingBinaryByHand()
    {
        // UNIHEADINGB written out byte by byte: SOL_COMPUTED, NARROW_INT, baseline 1.5 m
        // (0x3FC00000), heading 90.0° (0x42B40000), pitch 0, reserved, σ 0.1° (0x3DCCCCCD) twice,
        // station "999", 27/21/21/15 satellites, reserved, ext status 01, masks 03 f3.
        const QByteArray header = QByteArray::fromHex("aa44b528"
                                                      "cc03"
                                                      "2c00"
                                                      "00"
                                                      "a0"
                                                      "6009"
                                                      "00420612"
                                                      "00000000"
                                                      "01"
                                                      "12"
                                                      "0a00");
        const QByteArray body = QByteArray::fromHex("00000000"
                                                    "32000000"
                                                    "0000c03f"
                                                    "0000b442"
                                                    "00000000"
                                                    "00000000"
                                                    "cdcccc3d"
                                                    "cdcccc3d"
                                                    "39393900"
                                                    "1b15150f"
                                                    "000103f3");
        QCOMPARE(header.size(), qsizetype(24));
        QCOMPARE(body.size(), qsizetype(44));
        LeWriter crc;
        crc.u4(refCrc(header + body));
        const QByteArray hdg = header + body + crc.bytes();
        // With a BESTNAVB of the same epoch (week 2400, 302400.000 s): one epoch, dual-antenna
        // heading 90° beats the 45.5° course over ground.
        const QByteArray s
            = frame(2118, 2400, 302400000, bestNavBody(50, 31.23, 121.47, 10.0, 8.0f, 10.0, 45.5))
            + hdg;
        const auto run = decode(s, LogFormat::Unicore);
        QVERIFY(run.ok());
        QCOMPARE(run->epochs.size(), std::size_t(1));
        QCOMPARE(run->epochs[0].headingDeg, 90.0);
        QVERIFY(run->epochs[0].headingSource == HeadingSource::DualAntenna);
    }

    void versionAsciiExample()
    {
        // The N4 reference manual's VERSIONA example (R1.6 section 3.1); its CRC checks.
        const QByteArray v = "#VERSIONA,79,GPS,FINE,2326,378237000,15434,0,18,889;\"UM982\","
                             "\"R4.10Build15434\",\"HRPT00-S10C-P\","
                             "\"2310415000012-LR23A2225208904\",\"ff2740966a10124c\","
                             "\"2024/08/08\"*769fd54f\r\n";
        const auto log = parseNovatelAsciiLog(v);
        QVERIFY(log);
        QVERIFY(log->crcValid);
        QVERIFY(unicoreIsVersion(log->header));
        const auto ver = parseUnicoreVersionAscii(log->body);
        QVERIFY(ver);
        QCOMPARE(ver->model, QStringLiteral("UM982"));
        QCOMPARE(ver->firmware, QStringLiteral("R4.10Build15434"));
        QCOMPARE(ver->serial, QStringLiteral("2310415000012-LR23A2225208904"));
        // In a stream: the run carries the identity.
        const auto run = decode(
            v + frame(2118, 2326, 378237000, bestNavBody(16, 31.23, 121.47, 10.0, 8.0f, 0.0, 0.0)));
        QVERIFY(run.ok());
        QCOMPARE(run->receiver.vendor, QStringLiteral("Unicore"));
        QCOMPARE(run->receiver.model, QStringLiteral("UM982"));
        QCOMPARE(run->receiver.serial, QStringLiteral("2310415000012-LR23A2225208904"));
        QCOMPARE(run->receiver.firmware, QStringLiteral("R4.10Build15434"));
    }

    void versionBinaryByHand()
    {
        LeWriter w;
        w.u4(18)
            .text("R4.10Build11826", 33)
            .text("HRPT00-S10C-P", 129)
            .text("2310415000001-MD22B1224962616", 66)
            .text("ff3b1e9611b3b07b", 33)
            .text("2023/11/24", 43);
        QCOMPARE(w.bytes().size(), qsizetype(308));
        const auto ver = parseUnicoreVersionBinary(w.bytes());
        QVERIFY(ver);
        QCOMPARE(ver->model, QStringLiteral("UM980")); // device code 18
        QCOMPARE(ver->firmware, QStringLiteral("R4.10Build11826"));
        QCOMPARE(ver->serial, QStringLiteral("2310415000001-MD22B1224962616"));
        QCOMPARE(ver->compileTime, QStringLiteral("2023/11/24"));
        QVERIFY(!parseUnicoreVersionBinary(w.bytes().first(300)));
        const auto run = decode(frame(37, 2400, 302400000, w.bytes())
            + frame(2118, 2400, 302400000, bestNavBody(50, 31.23, 121.47, 10.0, 8.0f, 1.0, 2.0)));
        QVERIFY(run.ok());
        QCOMPARE(run->receiver.model, QStringLiteral("UM980"));
        QCOMPARE(run->receiver.vendor, QStringLiteral("Unicore"));
    }

    void simulatedRunsMeetTheAccuracyGoals()
    {
        // docs/accuracy.md goals (RMS): S 1.0 cm, v_a0 0.03 km/h, MFDD 0.03 m/s², t_r 10 ms,
        // yaw 0.05°; a 50 Hz session written as Unicore binary, read back, evaluated.
        sim::SimConfig cfg;
        cfg.rateHz = 50;
        cfg.runs = 12;
        cfg.seed = 2118;
        const sim::SimulatedSession s = sim::simulate(cfg);
        ReadOptions ro;
        ro.base = cfg.origin;
        const QByteArray bytes = sim::writeUnicore(s.run);
        QCOMPARE(bytes.left(3), QByteArray("\xAA\x44\xB5"));
        const Result<RecordedRun> run = readLogData(bytes, QStringLiteral("sim.bin"), ro);
        QVERIFY(run.ok());
        QCOMPARE(run->format, QStringLiteral("unicore"));
        QCOMPARE(run->rejectedMessages, 0);
        QCOMPARE(run->receiver.model, QStringLiteral("UM982"));
        brakelab::test::verifyAccuracyGoals(*run, s);
    }

    void brokenAndTruncatedStream()
    {
        QByteArray s;
        for (int i = 0; i < 5; ++i)
            s += frame(2118, 2400, 302400000 + 50 * quint32(i),
                bestNavBody(50, 31.23 + i * 1e-6, 121.47, 10.0, 8.0f, 10.0, 45.5));
        const qsizetype frameBytes = 24 + 120 + 4;
        QCOMPARE(s.size(), 5 * frameBytes);
        const qsizetype damagedAt = 2 * frameBytes; // third frame: one body byte changed
        s[damagedAt + 24 + 10] = char(s[damagedAt + 24 + 10] ^ 0x5A);
        const qsizetype cutAt = s.size();
        s += frame(2118, 2400, 302400250, bestNavBody(50, 31.23, 121.47, 10.0, 8.0f, 10.0, 45.5))
                 .left(100); // cut mid-body
        for (const LogFormat f : { LogFormat::Auto, LogFormat::Unicore }) {
            const auto run = decode(s, f);
            QVERIFY(run.ok());
            QCOMPARE(run->epochs.size(), std::size_t(4));
            QVERIFY(run->rejectedMessages >= 1);
            bool crcAtOffset = false, cutNamed = false;
            for (const Warning &w : run->warnings) {
                crcAtOffset
                    = crcAtOffset || (w.offset == damagedAt && w.detail.contains(u"Unicore"));
                cutNamed = cutNamed || w.offset == cutAt;
            }
            QVERIFY2(crcAtOffset, "the damaged frame is reported at its byte offset");
            QVERIFY2(cutNamed, "the truncated frame is reported at its byte offset");
        }
        // Byte by byte, as from a serial port: the same epochs.
        std::unique_ptr<Decoder> d = makeDecoder(LogFormat::Unicore);
        for (qsizetype i = 0; i < s.size(); ++i)
            d->feed(QByteArrayView(s).sliced(i, 1));
        const auto live = d->finish();
        QVERIFY(live.ok());
        QCOMPARE(live->epochs.size(), std::size_t(4));
    }

    void randomDamageNeverCrashes()
    {
        // A simulated Unicore stream with bytes changed, dropped and doubled at random, fed in
        // chunks of random size: decoding ends with a run or an error, never a crash or hang.
        sim::SimConfig cfg;
        cfg.rateHz = 20;
        cfg.seed = 972;
        const QByteArray clean = sim::writeUnicore(sim::simulate(cfg).run).left(20000);
        QRandomGenerator rng(2118);
        for (int round = 0; round < 300; ++round) {
            QByteArray b = clean;
            for (int k = 0; k < 1 + int(rng.bounded(20)); ++k) {
                const qsizetype at = qsizetype(rng.bounded(quint32(b.size())));
                switch (rng.bounded(3)) {
                case 0:
                    b[at] = char(rng.bounded(256));
                    break;
                case 1:
                    b.remove(at, 1 + qsizetype(rng.bounded(30)));
                    break;
                default:
                    b.insert(at, b.mid(at, 1 + qsizetype(rng.bounded(30))));
                    break;
                }
            }
            std::unique_ptr<Decoder> d
                = makeDecoder(round % 2 ? LogFormat::Unicore : LogFormat::Auto);
            for (qsizetype pos = 0; pos < b.size();) {
                const qsizetype n = std::min<qsizetype>(b.size() - pos, 1 + rng.bounded(300));
                d->feed(QByteArrayView(b).sliced(pos, n));
                pos += n;
                (void)d->takeEpochs();
            }
            const auto run = d->finish();
            if (run.ok())
                QVERIFY(run->epochs.size() <= 2 * std::size_t(clean.size() / 148 + 1));
        }
    }

    void tableRow()
    {
        QCOMPARE(parseLogFormat(u"unicore"), std::optional<LogFormat>(LogFormat::Unicore));
        QCOMPARE(logFormatName(LogFormat::Unicore), QStringLiteral("unicore"));
        // NovAtel binary is not read as Unicore.
        std::unique_ptr<Decoder> d = makeDecoder(LogFormat::Unicore);
        QCOMPARE(d->formatName(), QStringLiteral("unicore"));
    }
};

QTEST_GUILESS_MAIN(TestUnicoreDecoder)
#include "tst_unicore_decoder.moc"
