// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/formats/checksums.h"
#include "core/formats/rtcm3.h"
#include "core/formats/stream_framer.h"
#include "tests/test_support.h"

#include <QElapsedTimer>
#include <QRandomGenerator>
#include <QtTest>

using namespace brakelab::core;
using namespace brakelab::core::formats;

namespace {

struct Seen {
    FrameKind kind;
    QByteArray bytes;
    qint64 offset;
    qint64 line;
    bool checksumPresent;
    bool operator==(const Seen &o) const
    {
        return kind == o.kind && bytes == o.bytes && offset == o.offset && line == o.line
            && checksumPresent == o.checksumPresent;
    }
};

class Collector : public FrameSink
{
public:
    std::vector<Seen> frames;
    std::vector<FrameReject> rejects;
    QList<QByteArray> comments;
    qint64 skipped = 0;
    void onFrame(const Frame &f) override
    {
        frames.push_back(Seen{f.kind, f.bytes.toByteArray(), f.offset, f.line, f.checksumPresent});
    }
    void onReject(const FrameReject &r) override { rejects.push_back(r); }
    void onSkipped(qint64, qint64, qint64 length) override { skipped += length; }
    void onComment(QByteArrayView text, qint64, qint64) override { comments << text.toByteArray(); }
};

QByteArray fromHex(const char *hex) { return QByteArray::fromHex(QByteArray(hex)); }

/// RTCM 10403 example 1005 frame (station 2003, ARP ECEF 1114104.5999, -4850729.7108,
/// 3975521.4643 m).
const QByteArray kRtcm1005 = fromHex("D300133ED7D30202980EDEEF34B4BD62AC0941986F33360B98");
const QByteArray kUbxMonVerPoll = fromHex("B5620A0400000E34");
const QByteArray kGga = "$GNGGA,001043.00,4404.14036,N,12118.85961,W,1,12,0.98,1113.0,M,-21.3,M*47";
const QByteArray kHeading2 =
    "#HEADING2A,COM1,0,39.5,FINESTEERING,1622,422892.200,02040000,f9bf,6521;SOL_COMPUTED,NARROW_"
    "INT,0.927607417,178.347869873,-1.3037414550,0,0.261901051,0.391376048,\"R222\",\"AAAA\",18,"
    "17,17,16,0,01,0,33*8c48d77c";
const QByteArray kUniHeading =
    "#UNIHEADINGA,78,GPS,FINE,2428,116060000,0,0,18,11;SOL_COMPUTED,NARROW_INT,1.4773,179.0284,"
    "-2.4202,0.0000,0.8259,1.0921,\"999\",27,21,21,15,3,01,3,f3*5d424350";

QByteArray novatelBinary(bool unicore)
{
    // Synthetic frame: header + 8-byte body + CRC (the CRC routine is checked on the ASCII
    // vectors above, which use the same CRC).
    QByteArray f;
    if (unicore) {
        f = QByteArray(24, '\0');
        f[0] = char(0xAA), f[1] = 0x44, f[2] = char(0xB5);
        f[4] = char(972 & 0xFF), f[5] = char(972 >> 8);
        f[6] = 8;
    } else {
        f = QByteArray(28, '\0');
        f[0] = char(0xAA), f[1] = 0x44, f[2] = 0x12, f[3] = 28;
        f[4] = 42;
        f[8] = 8;
    }
    f += QByteArray("\x01\x02\x03\x04\x0a\x0a\x24\x23", 8);
    const quint32 crc = novatelCrc32Range(f.constData(), f.constData() + f.size());
    for (int i = 0; i < 4; ++i)
        f += char((crc >> (8 * i)) & 0xFF);
    return f;
}

QByteArray sampleStream()
{
    QByteArray s;
    s += kGga + "\r\n";
    s += kUbxMonVerPoll;
    s += kRtcm1005;
    s += kHeading2 + "\r\n";
    s += novatelBinary(false);
    s += "$GPHDT,123.456,T*32\r\n";
    s += novatelBinary(true);
    s += kUniHeading + "\r\n";
    return s;
}

Collector frameAll(const QByteArray &data, FramerOptions opts = {})
{
    Collector c;
    StreamFramer f(c, opts);
    f.feed(data);
    f.finish();
    return c;
}

} // namespace

class TstStreamFramer : public QObject
{
    Q_OBJECT

private slots:
    void checksumVectors();
    void rtcm1005Arp();
    void recognisesEveryKind();
    void splitAtEveryByte();
    void byteByByte();
    void garbageBetweenFrames();
    void randomGarbageTerminates();
    void badChecksumsAndTruncation();
    void missingChecksumOption();
    void commentsAndLines();
    void rtcmBadCrcSkipped();
};

void TstStreamFramer::checksumVectors()
{
    QCOMPARE(nmeaXor(kGga.constData() + 1, kGga.constData() + kGga.size() - 3), quint8(0x47));
    const QByteArray ubx = kUbxMonVerPoll;
    QCOMPARE(ubxFletcherRange(ubx.constData() + 2, ubx.constData() + 6), quint16(0x340E));
    const qsizetype star = kHeading2.lastIndexOf('*');
    QCOMPARE(novatelCrc32Range(kHeading2.constData() + 1, kHeading2.constData() + star), 0x8c48d77cu);
    const qsizetype star2 = kUniHeading.lastIndexOf('*');
    QCOMPARE(novatelCrc32Range(kUniHeading.constData() + 1, kUniHeading.constData() + star2),
             0x5d424350u);
    QCOMPARE(crc24q(kRtcm1005.constData(), kRtcm1005.constData() + kRtcm1005.size() - 3), 0x360B98u);
}

void TstStreamFramer::rtcm1005Arp()
{
    QCOMPARE(rtcm3MessageNumber(kRtcm1005), 1005);
    const auto arp = rtcm3StationArp(kRtcm1005);
    QVERIFY(arp.has_value());
    // ECEF 1114104.5999, -4850729.7108, 3975521.4643 m -> about 38.80 N, 77.07 W (Alexandria VA).
    QVERIFY(std::abs(arp->latDeg - 38.80) < 0.1);
    QVERIFY(std::abs(arp->lonDeg + 77.07) < 0.1);
    QCOMPARE(getBitsS("\xff\xff", 0, 16), qint64(-1));
    QCOMPARE(getBitsU("\x80\x01", 0, 1), quint64(1));
    QCOMPARE(getBitsU("\x80\x01", 15, 1), quint64(1));
}

void TstStreamFramer::recognisesEveryKind()
{
    const Collector c = frameAll(sampleStream());
    QCOMPARE(c.rejects.size(), size_t(0));
    QCOMPARE(c.skipped, 0);
    QCOMPARE(c.frames.size(), size_t(8));
    const FrameKind kinds[] = {FrameKind::Nmea, FrameKind::Ubx, FrameKind::Rtcm3,
                               FrameKind::NovatelAscii, FrameKind::NovatelBinary, FrameKind::Nmea,
                               FrameKind::UnicoreBinary, FrameKind::NovatelAscii};
    for (int i = 0; i < 8; ++i)
        QCOMPARE(c.frames[i].kind, kinds[i]);
    QCOMPARE(c.frames[0].bytes, kGga);
    QCOMPARE(c.frames[0].offset, 0);
    QCOMPARE(c.frames[0].line, 1);
    QCOMPARE(c.frames[1].offset, kGga.size() + 2);
    QCOMPARE(c.frames[1].line, 2);
    QCOMPARE(c.frames[3].bytes, kHeading2);
}

void TstStreamFramer::splitAtEveryByte()
{
    const QByteArray s = sampleStream();
    const Collector whole = frameAll(s);
    for (qsizetype k = 0; k <= s.size(); ++k) {
        Collector c;
        StreamFramer f(c);
        f.feed(QByteArrayView(s).first(k));
        f.feed(QByteArrayView(s).sliced(k));
        f.finish();
        QVERIFY2(c.frames == whole.frames, qPrintable(QStringLiteral("split at %1").arg(k)));
        QCOMPARE(c.rejects.size(), size_t(0));
        // A split between a line's CR and LF leaves no stray LF behind (nothing skipped).
        QVERIFY2(c.skipped == whole.skipped, qPrintable(QStringLiteral("split at %1: %2 skipped").arg(k).arg(c.skipped)));
    }
}

void TstStreamFramer::byteByByte()
{
    const QByteArray s = sampleStream() + sampleStream();
    Collector c;
    StreamFramer f(c);
    for (char ch : s)
        f.feed(QByteArrayView(&ch, 1));
    f.finish();
    QVERIFY(c.frames == frameAll(s).frames);
    QCOMPARE(c.skipped, frameAll(s).skipped);
    QCOMPARE(f.bytesFed(), s.size());
}

void TstStreamFramer::garbageBetweenFrames()
{
    QRandomGenerator rng(1234);
    QByteArray s;
    std::vector<std::pair<qint64, QByteArray>> expected; // offset, frame bytes
    const QByteArray frames[] = {kGga + "\r\n", kUbxMonVerPoll, kRtcm1005, kHeading2 + "\r\n",
                                 novatelBinary(false), novatelBinary(true)};
    for (int i = 0; i < 300; ++i) {
        const int n = int(rng.bounded(200));
        for (int j = 0; j < n; ++j)
            s += char(rng.bounded(256));
        const QByteArray &fr = frames[rng.bounded(6)];
        expected.emplace_back(s.size(), fr.endsWith("\r\n") ? fr.chopped(2) : fr);
        s += fr;
    }
    const Collector c = frameAll(s);
    // Every planted frame is found at its offset: resynchronising one byte after a false sync
    // never skips a real frame (random bytes may add accidental frames; they are ignored here).
    std::size_t k = 0;
    for (const Seen &f : c.frames) {
        if (k < expected.size() && f.offset == expected[k].first) {
            QCOMPARE(f.bytes, expected[k].second);
            ++k;
        }
    }
    if (k != expected.size()) {
        qInfo() << "first missing" << k << expected[k].first << expected[k].second.toHex().left(20);
        qInfo() << "before" << s.mid(expected[k].first - 100, 100).toHex(' ');
        qInfo() << "comments" << c.comments.size();
        for (const Seen &f : c.frames)
            if (f.offset > expected[k].first - 2000 && f.offset < expected[k].first + 200)
                qInfo() << "frame" << int(f.kind) << f.offset << f.bytes.size();
        for (const FrameReject &r : c.rejects)
            if (r.offset < expected[k].first && r.offset + 20000 > expected[k].first)
                qInfo() << "rej" << int(r.kind) << int(r.reason) << r.offset << r.length;
    }
    QCOMPARE(k, expected.size());
    QVERIFY(c.skipped > 0);
}

void TstStreamFramer::randomGarbageTerminates()
{
    QRandomGenerator rng(99);
    QByteArray junk(4 << 20, Qt::Uninitialized);
    for (char &ch : junk)
        ch = char(rng.bounded(256));
    // Plenty of sync bytes: every candidate must fail fast and safely.
    QByteArray syncy;
    for (int i = 0; i < (1 << 18); ++i) {
        static const char kSync[] = {'$', '#', char(0xB5), 0x62, char(0xD3), char(0xAA), 0x44, '\n', '*'};
        syncy += kSync[rng.bounded(9)];
    }
    for (const QByteArray &data : {junk, syncy}) {
        QElapsedTimer t;
        t.start();
        Collector c;
        StreamFramer f(c);
        qsizetype pos = 0;
        while (pos < data.size()) {
            const qsizetype n = std::min<qsizetype>(data.size() - pos, 1 + rng.bounded(5000));
            f.feed(QByteArrayView(data).sliced(pos, n));
            pos += n;
        }
        f.finish();
        QVERIFY(t.elapsed() < 20000);
        QCOMPARE(f.bytesFed(), data.size());
    }
}

void TstStreamFramer::badChecksumsAndTruncation()
{
    QByteArray bad = kGga;
    bad[bad.size() - 1] = '8';
    QByteArray ubxBad = kUbxMonVerPoll;
    ubxBad[7] = 0;
    const QByteArray s = bad + "\r\n" + ubxBad + "$GPGGA,0010" + kGga + "\r\n" + kGga.left(30);
    const Collector c = frameAll(s);
    QCOMPARE(c.frames.size(), size_t(1));
    QCOMPARE(c.frames[0].bytes, kGga);
    QCOMPARE(c.rejects.size(), size_t(4));
    QCOMPARE(c.rejects[0].reason, RejectReason::BadChecksum);
    QCOMPARE(c.rejects[0].offset, 0);
    QCOMPARE(c.rejects[1].kind, FrameKind::Ubx);
    QCOMPARE(c.rejects[1].reason, RejectReason::BadChecksum);
    QCOMPARE(c.rejects[2].reason, RejectReason::Truncated); // "$GPGGA,0010$GNGGA..."
    QCOMPARE(c.rejects[3].reason, RejectReason::Truncated); // end of stream
    QCOMPARE(c.rejects[3].offset, s.size() - 30);
}

void TstStreamFramer::missingChecksumOption()
{
    const QByteArray s = "$GPHDT,123.4,T\r\n";
    Collector strict = frameAll(s);
    QCOMPARE(strict.frames.size(), size_t(0));
    QCOMPARE(strict.rejects.size(), size_t(1));
    QCOMPARE(strict.rejects[0].reason, RejectReason::MissingChecksum);
    Collector lax = frameAll(s, FramerOptions{true});
    QCOMPARE(lax.frames.size(), size_t(1));
    QVERIFY(!lax.frames[0].checksumPresent);
    QCOMPARE(lax.frames[0].bytes, QByteArray("$GPHDT,123.4,T"));
}

void TstStreamFramer::commentsAndLines()
{
    const QByteArray s = "# Name: test capture\n# Chipset: x\n" + kGga + "\n\n" + kGga + "\r\n";
    const Collector c = frameAll(s);
    QCOMPARE(c.comments.size(), 2);
    QCOMPARE(c.comments[0], QByteArray("# Name: test capture"));
    QCOMPARE(c.rejects.size(), size_t(0));
    QCOMPARE(c.frames.size(), size_t(2));
    QCOMPARE(c.frames[0].line, 3);
    QCOMPARE(c.frames[1].line, 5);
    // CR-only line ends.
    const Collector cr = frameAll(kGga + "\r" + kGga + "\r");
    QCOMPARE(cr.frames.size(), size_t(2));
    // Last sentence without a line end is still complete.
    QCOMPARE(frameAll(kGga).frames.size(), size_t(1));
}

void TstStreamFramer::rtcmBadCrcSkipped()
{
    QByteArray bad = kRtcm1005;
    bad[10] = char(bad[10] ^ 0x01);
    const Collector c = frameAll(bad + kRtcm1005 + kGga + "\r\n");
    QCOMPARE(c.frames.size(), size_t(2));
    QCOMPARE(c.frames[0].kind, FrameKind::Rtcm3);
    QCOMPARE(c.frames[0].offset, bad.size());
    // The damaged frame is one reject; a false sync inside it (D3 02 ...) may add a truncation.
    QVERIFY(!c.rejects.empty());
    QCOMPARE(c.rejects[0].kind, FrameKind::Rtcm3);
    QCOMPARE(c.rejects[0].reason, RejectReason::BadChecksum);
    QCOMPARE(c.rejects[0].offset, 0);
}

QTEST_GUILESS_MAIN(TstStreamFramer)
#include "tst_stream_framer.moc"
