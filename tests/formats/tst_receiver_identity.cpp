// SPDX-License-Identifier: GPL-3.0-or-later
// What a log says about its receiver (RecordedRun::receiver): UBX MON-VER / SEC-UNIQID /
// NAV-SAT / NAV-SIG, NovAtel VERSION and BESTPOS signal masks, SBF ReceiverSetup and PVTGeodetic
// SignalInfo, NMEA GSA / GSV, the VBOX .vbo comment lines and .vbb header. Hand-built frames
// (bytes written here, independently of the decoders) and the real captures in ../shared, whose
// expected values were read by hand from the files (strings, xxd, awk over the sentences).
#include "core/analysis/result_json.h"
#include "core/formats/log_reader.h"
#include "core/formats/novatel_messages.h"
#include "core/formats/receiver_signals.h"
#include "core/formats/stream_decoder.h"
#include "core/report/session.h"
#include "core/report/text_report.h"
#include "core/sim/braking_simulator.h"
#include "core/sim/sim_writers.h"

#include "tests/test_support.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QtTest>

using namespace brakelab::core;
using namespace brakelab::core::formats;

namespace {

QByteArray le(quint64 v, int n)
{
    QByteArray b;
    for (int i = 0; i < n; ++i)
        b.append(char((v >> (8 * i)) & 0xFF));
    return b;
}

/// char[size], NUL-padded.
QByteArray text(const QByteArray &s, int size)
{
    QByteArray b = s.left(size);
    b.append(QByteArray(size - b.size(), '\0'));
    return b;
}

/// A complete UBX frame, Fletcher checksum computed here.
QByteArray ubxFrame(quint8 cls, quint8 id, const QByteArray &payload)
{
    QByteArray f;
    f.append(char(0xB5)).append(char(0x62)).append(char(cls)).append(char(id));
    f.append(le(quint64(payload.size()), 2));
    f.append(payload);
    unsigned a = 0, b = 0;
    for (int i = 2; i < f.size(); ++i) {
        a = (a + quint8(f[i])) % 256;
        b = (b + a) % 256;
    }
    f.append(char(a)).append(char(b));
    return f;
}

QStringList names(std::initializer_list<const char *> list)
{
    QStringList out;
    for (const char *n : list)
        out.append(QLatin1String(n));
    return out;
}

/// A simulated braking session (epochs and one pedal event) to carry the identity messages.
RecordedRun simulatedRun()
{
    sim::SimConfig cfg;
    cfg.rateHz = 10;
    cfg.runs = 1;
    cfg.seed = 11;
    return sim::simulate(cfg).run;
}

Result<RecordedRun> decodeBytes(const QByteArray &bytes, LogFormat format = LogFormat::Auto)
{
    ReadOptions ro;
    ro.format = format;
    return readLogData(bytes, QStringLiteral("test"), ro);
}

} // namespace

class TstReceiverIdentity : public QObject
{
    Q_OBJECT

private slots:
    void signalTables();
    void ubxMonVerAndSignals();
    void ubxNavSatOnlyUsed();
    void novatelVersionAscii();
    void novatelVersionBinary();
    void realNovatelOemv();
    void realVbb();
    void realVboRaceCar();
    void realVboBrakeStop();
    void realSbfSignalInfo();
    void simulatedSbfSetup();
    void nmeaGsaGsv();
    void realGpsdNmea();
    void parallelPiecesJoinTheirSignals();
    void mergeAndJson();
    void sessionFileAndTextReport();
};

void TstReceiverIdentity::signalTables()
{
    // u-blox gnssId/sigId (F9 interface description): BeiDou 2 = B2I D1, Galileo 5 = E5 bI.
    QCOMPARE(ubxBand(3, 2), std::optional<Band>(Band::B2I));
    QCOMPARE(ubxBand(2, 5), std::optional<Band>(Band::E5b));
    QCOMPARE(ubxBand(6, 2), std::optional<Band>(Band::G2));
    QVERIFY(!ubxBand(0, 1)); // no GPS sigId 1
    QCOMPARE(ubxGnss(6), std::optional<Gnss>(Gnss::Glo));
    QVERIFY(!ubxGnss(4)); // IMES
    // Septentrio signal types: 28 BDS B1I, 20 GAL E5a; 16 reserved.
    Gnss g;
    Band b;
    QVERIFY(sbfSignal(28, g, b));
    QCOMPARE(g, Gnss::Bds);
    QCOMPARE(b, Band::B1I);
    QVERIFY(sbfSignal(20, g, b));
    QCOMPARE(b, Band::E5a);
    QVERIFY(!sbfSignal(16, g, b));
    QVERIFY(!sbfSignal(23, g, b)); // MSS L-band: no GNSS
    // NovAtel masks: GPS/GLO 0x21 = GPS L1 + GLONASS L2; Gal/BDS 0x50 = BDS B1 + B3.
    SignalSet s;
    addNovatelSignalMasks(0x50, 0x21, s);
    ReceiverIdentity id;
    s.addTo(id);
    QCOMPARE(id.constellations, names({"GPS", "GLO", "BDS"}));
    QCOMPARE(id.frequencies, names({"L1", "G2", "B1I", "B3I"}));
}

void TstReceiverIdentity::ubxMonVerAndSignals()
{
    const RecordedRun truth = simulatedRun();
    // MON-VER of a ZED-F9P: swVersion "EXT CORE 1.00 (61b2dd)", hwVersion "00190000",
    // extensions as the receiver prints them.
    QByteArray monVer = text("EXT CORE 1.00 (61b2dd)", 30) + text("00190000", 10);
    for (const char *e : {"ROM BASE 0x118B2060", "FWVER=HPG 1.32", "PROTVER=27.31",
                          "MOD=ZED-F9P", "GPS;GLO;GAL;BDS", "QZSS"})
        monVer += text(e, 30);
    // SEC-UNIQID version 1: unique id 5 bytes 0x12 0x34 0x56 0x78 0x9A.
    const QByteArray uniq = le(1, 1) + QByteArray(3, '\0') + QByteArray::fromHex("123456789a");
    // NAV-SIG, 3 signals: GPS L1C/A used (sigFlags 0x0008 prUsed), BeiDou B2I D1 used
    // (0x0010 crUsed), Galileo E5 bI tracked but not used (flags 0x0001 health only).
    auto sig = [](quint8 gnss, quint8 sv, quint8 sigId, quint16 flags) {
        return le(gnss, 1) + le(sv, 1) + le(sigId, 1) + le(0, 1) + le(0, 2) + le(40, 1)
            + le(7, 1) + le(0, 1) + le(0, 1) + le(flags, 2) + QByteArray(4, '\0');
    };
    const QByteArray navSig = le(100000, 4) + le(0, 1) + le(3, 1) + QByteArray(2, '\0')
        + sig(0, 5, 0, 0x0008) + sig(3, 12, 2, 0x0010) + sig(2, 7, 5, 0x0001);
    QByteArray bytes = ubxFrame(0x0A, 0x04, {}) // the host's MON-VER poll: not an answer
        + ubxFrame(0x0A, 0x04, monVer) + ubxFrame(0x27, 0x03, uniq) + ubxFrame(0x01, 0x43, navSig);
    bytes += sim::writeUbx(truth);
    const Result<RecordedRun> r = decodeBytes(bytes);
    QVERIFY2(r, qPrintable(r ? QString() : r.error().toString()));
    const ReceiverIdentity &id = r->receiver;
    QCOMPARE(id.vendor, QStringLiteral("u-blox"));
    QCOMPARE(id.model, QStringLiteral("ZED-F9P"));
    QCOMPARE(id.firmware, QStringLiteral("HPG 1.32"));
    QCOMPARE(id.serial, QStringLiteral("123456789A"));
    QCOMPARE(id.constellations, names({"GPS", "BDS"}));
    QCOMPARE(id.frequencies, names({"L1", "B2I"}));
    QCOMPARE(r->rejectedMessages, 0);
    // Without "MOD=" and "FWVER=" (u-blox 8): the hardware and software versions.
    const QByteArray m8 = text("ROM CORE 3.01 (107888)", 30) + text("00080000", 10);
    const Result<RecordedRun> r8 = decodeBytes(ubxFrame(0x0A, 0x04, m8) + sim::writeUbx(truth));
    QVERIFY(r8);
    QCOMPARE(r8->receiver.model, QStringLiteral("00080000")); // no MOD=: the hardware version
    QCOMPARE(r8->receiver.firmware, QStringLiteral("ROM CORE 3.01 (107888)"));
    QVERIFY(r8->receiver.serial.isEmpty());
    // A MON-VER whose length is not 40 + 30 N is rejected, not read.
    const Result<RecordedRun> bad
        = decodeBytes(ubxFrame(0x0A, 0x04, m8 + "x") + sim::writeUbx(truth));
    QVERIFY(bad);
    QCOMPARE(bad->rejectedMessages, 1);
    QVERIFY(bad->receiver.vendor.isEmpty());
    // ... with a coded warning that the application words in its language.
    QVERIFY(std::any_of(bad->warnings.begin(), bad->warnings.end(), [](const Warning &w) {
        return w.message == MessageCode::RejectWrongLength && w.args.value(1) == QLatin1String("MON-VER");
    }));
}

void TstReceiverIdentity::ubxNavSatOnlyUsed()
{
    // NAV-SAT, 2 satellites: GLONASS R3 used (flags bit 3), QZSS J2 not used.
    auto sv = [](quint8 gnss, quint8 svId, quint32 flags) {
        return le(gnss, 1) + le(svId, 1) + le(38, 1) + le(40, 1) + le(120, 2) + le(0, 2)
            + le(flags, 4);
    };
    const QByteArray navSat = le(5000, 4) + le(1, 1) + le(2, 1) + QByteArray(2, '\0')
        + sv(6, 3, 0x0000000F) + sv(5, 2, 0x00000007);
    const Result<RecordedRun> r
        = decodeBytes(ubxFrame(0x01, 0x35, navSat) + sim::writeUbx(simulatedRun()));
    QVERIFY(r);
    QCOMPARE(r->receiver.constellations, QStringList{QStringLiteral("GLO")});
    QVERIFY(r->receiver.frequencies.isEmpty()); // NAV-SAT names no signal
    QVERIFY(r->receiver.vendor.isEmpty());      // NAV-SAT is no identity
}

void TstReceiverIdentity::novatelVersionAscii()
{
    // The VERSIONA of the OEMV-3 capture, CRC computed over the text between '#' and '*'.
    const QByteArray body = "VERSIONA,COM1_30,0,67.0,FINESTEERING,1687,419287.347,00000000,3681,"
                            "3153;2,GPSCARD,\"L12LRVA\",\"DAB07280012\",\"OEMV3G-4.00-X2T\","
                            "\"3.301\",\"3.000\",\"2007/Dec/20\",\"12:48:12\",ENCLOSURE,\"DL-V3\","
                            "\"NBV07290013\",\"5.00\",\"\",\"\",\"\",\"\"";
    const QByteArray log = "#" + body + "*"
        + QByteArray::number(novatelCrc32(body), 16).rightJustified(8, '0') + "\r\n";
    const Result<RecordedRun> r = decodeBytes(log + sim::writeNovatelAscii(simulatedRun()));
    QVERIFY2(r, qPrintable(r ? QString() : r.error().toString()));
    QCOMPARE(r->receiver.vendor, QStringLiteral("NovAtel"));
    QCOMPARE(r->receiver.model, QStringLiteral("OEMV3G L12LRVA"));
    QCOMPARE(r->receiver.serial, QStringLiteral("DAB07280012")); // the card's, not the enclosure's
    QCOMPARE(r->receiver.firmware, QStringLiteral("3.301"));
    // The simulator's BESTPOSA masks: Galileo/BeiDou 0x30 (B1, B2), GPS/GLONASS 0x33.
    QCOMPARE(r->receiver.constellations, names({"GPS", "GLO", "BDS"}));
    QCOMPARE(r->receiver.frequencies, names({"L1", "L2", "G1", "G2", "B1I", "B2I"}));
}

void TstReceiverIdentity::novatelVersionBinary()
{
    // VERSIONB (id 37): 28-byte header, #comp = 2 (ENCLOSURE type 3 first, then GPSCARD type 1).
    auto comp = [](quint32 type, const char *model, const char *psn, const char *hw,
                   const char *sw) {
        return le(type, 4) + text(model, 16) + text(psn, 16) + text(hw, 16) + text(sw, 16)
            + text("", 16) + text("2023/Jan/10", 12) + text("10:00:00", 12);
    };
    const QByteArray body = le(2, 4) + comp(3, "ENC", "ENC123", "E-1", "1.0")
        + comp(1, "FFNRNNCBN", "BMHR17080005E", "OEM7720-1.01", "OM7CR0810RN0000");
    QByteArray header = QByteArray::fromHex("aa4412") + le(28, 1) + le(37, 2) + le(0, 1)
        + le(0x20, 1) + le(quint64(body.size()), 2) + le(0, 2) + le(0, 1) + le(180, 1)
        + le(2300, 2) + le(100000000, 4) + le(0, 4) + le(0, 2) + le(0, 2);
    QCOMPARE(header.size(), 28);
    const QByteArray frame0 = header + body;
    const QByteArray frame = frame0 + le(novatelCrc32(frame0), 4);
    const Result<RecordedRun> r = decodeBytes(frame + sim::writeNovatelAscii(simulatedRun()));
    QVERIFY2(r, qPrintable(r ? QString() : r.error().toString()));
    QCOMPARE(r->rejectedMessages, 0);
    QCOMPARE(r->receiver.vendor, QStringLiteral("NovAtel"));
    QCOMPARE(r->receiver.model, QStringLiteral("OEM7720 FFNRNNCBN"));
    QCOMPARE(r->receiver.serial, QStringLiteral("BMHR17080005E"));
    QCOMPARE(r->receiver.firmware, QStringLiteral("OM7CR0810RN0000"));
}

void TstReceiverIdentity::realNovatelOemv()
{
    BRAKELAB_REQUIRE_SHARED(path, "real/novatel-oemv-static-1hz.asc");
    const Result<RecordedRun> r = readLogFile(path);
    QVERIFY2(r, qPrintable(r ? QString() : r.error().toString()));
    // #VERSIONA: GPSCARD "L12LRVA" "DAB07280012" "OEMV3G-4.00-X2T" "3.301"; every #BESTPOSA
    // (84, all SOL_COMPUTED) ends "...,06,00,03": no Galileo/BeiDou signal, GPS L1 and L2.
    QCOMPARE(r->receiver.vendor, QStringLiteral("NovAtel"));
    QCOMPARE(r->receiver.model, QStringLiteral("OEMV3G L12LRVA"));
    QCOMPARE(r->receiver.serial, QStringLiteral("DAB07280012"));
    QCOMPARE(r->receiver.firmware, QStringLiteral("3.301"));
    QCOMPARE(r->receiver.constellations, QStringList{QStringLiteral("GPS")});
    QCOMPARE(r->receiver.frequencies, names({"L1", "L2"}));
}

void TstReceiverIdentity::realVbb()
{
    BRAKELAB_REQUIRE_SHARED(path, "real/racelogic-brakestop-100hz.vbb");
    const Result<RecordedRun> r = readLogFile(path);
    QVERIFY2(r, qPrintable(r ? QString() : r.error().toString()));
    // Header dictionary (strings of the file): UnitType 27490, SerialNumber 12411,
    // "PPC Version" "00.00 build 0543", "GNSS Version" " 5.5.2+2306270006".
    QCOMPARE(r->receiver.vendor, QStringLiteral("Racelogic"));
    QCOMPARE(r->receiver.model, QStringLiteral("VBOX 27490"));
    QCOMPARE(r->receiver.serial, QStringLiteral("12411"));
    QCOMPARE(r->receiver.firmware, QStringLiteral("00.00 build 0543 / GNSS 5.5.2+2306270006"));
    QVERIFY(r->receiver.constellations.isEmpty());
}

void TstReceiverIdentity::realVboRaceCar()
{
    BRAKELAB_REQUIRE_SHARED(path, "real/vbox-hd2-racecar-25hz.vbo");
    const Result<RecordedRun> r = readLogFile(path);
    QVERIFY2(r, qPrintable(r ? QString() : r.error().toString()));
    // [comments]: "Type   : VBVDHD2-V12 2cam HDMI 25Hz", "Serial : 013449",
    // "Firmware : 01.05.05.03 23/10/2023 17:17:51", <GNSS> "Engine   : uBlox fw:4.040 hw:...".
    QCOMPARE(r->receiver.vendor, QStringLiteral("Racelogic"));
    QCOMPARE(r->receiver.model, QStringLiteral("VBVDHD2-V12 2cam HDMI 25Hz"));
    QCOMPARE(r->receiver.serial, QStringLiteral("013449"));
    QCOMPARE(r->receiver.firmware, QStringLiteral("01.05.05.03 / GNSS uBlox fw:4.040"));
}

void TstReceiverIdentity::realVboBrakeStop()
{
    BRAKELAB_REQUIRE_SHARED(path, "real/racelogic-brakestop-100hz.vbo");
    const Result<RecordedRun> r = readLogFile(path);
    QVERIFY(r);
    // Only "Racelogic" and the converter's free text ("Original VBB: UnitType 27490, Serial
    // Number 12411, ..."), which is no VBOX header line: the vendor, nothing more.
    QCOMPARE(r->receiver.vendor, QStringLiteral("Racelogic"));
    QVERIFY(r->receiver.model.isEmpty());
    QVERIFY(r->receiver.serial.isEmpty());
    QVERIFY(r->receiver.firmware.isEmpty());
    // A masked serial ("Serial Number : ######", VBOX 3i example) is unknown, not "######".
    BRAKELAB_REQUIRE_SHARED(v3i, "vbo/racelogic-vbox3i-100hz-example.vbo");
    const Result<RecordedRun> r3 = readLogFile(v3i);
    QVERIFY(r3);
    QCOMPARE(r3->receiver.vendor, QStringLiteral("Racelogic"));
    QVERIFY(r3->receiver.serial.isEmpty());
}

void TstReceiverIdentity::realSbfSignalInfo()
{
    BRAKELAB_REQUIRE_SHARED(path, "sbf/pygpsdata_x5_pvtgeod.log");
    const Result<RecordedRun> r = readLogFile(path);
    QVERIFY2(r, qPrintable(r ? QString() : r.error().toString()));
    // PVTGeodetic rev 2 at TOW 482847000: Mode 6, Error 0, SignalInfo @80 = 0x50220101: signal
    // types 0 GPS L1CA, 8 GLO L1CA, 17 GAL E1, 21 GAL E5b, 28 BDS B1I, 30 BDS B3I.
    QCOMPARE(r->receiver.constellations, names({"GPS", "GLO", "GAL", "BDS"}));
    QCOMPARE(r->receiver.frequencies, names({"L1", "G1", "E1", "E5b", "B1I", "B3I"}));
    QVERIFY(r->receiver.vendor.isEmpty()); // no ReceiverSetup block in the capture
}

void TstReceiverIdentity::simulatedSbfSetup()
{
    // The simulator's ReceiverSetup (revision 3): RxSerialNumber @156 "3012345", RxName @176,
    // RxVersion @196 "4.14.10", ProductName @328 "mosaic-H (simulated)".
    const QByteArray bytes = sim::writeSbf(simulatedRun());
    QCOMPARE(bytes.mid(156, 7), QByteArray("3012345"));
    QCOMPARE(bytes.mid(196, 7), QByteArray("4.14.10"));
    QCOMPARE(bytes.mid(328, 8), QByteArray("mosaic-H"));
    const Result<RecordedRun> r = decodeBytes(bytes, LogFormat::Sbf);
    QVERIFY2(r, qPrintable(r ? QString() : r.error().toString()));
    QCOMPARE(r->receiver.vendor, QStringLiteral("Septentrio"));
    QCOMPARE(r->receiver.model, QStringLiteral("mosaic-H (simulated)"));
    QCOMPARE(r->receiver.serial, QStringLiteral("3012345"));
    QCOMPARE(r->receiver.firmware, QStringLiteral("4.14.10"));
}

void TstReceiverIdentity::nmeaGsaGsv()
{
    const QByteArray gga = sim::writeNmea(simulatedRun());
    // NMEA 4.10 GSA with system ids 1 (GPS; 40 is an SBAS number), 4 (BeiDou) and 2 (GLONASS);
    // a GPGSV with signal id 8 (L5-Q) and a C/N0, a GAGSV with signal id 7 (E1) whose
    // constellation GSA never used, a GLGSV with signal 3 (G2) but no C/N0 at all.
    const QByteArray extra = sim::nmeaSentence("GNGSA,A,3,05,12,40,,,,,,,,,,1.2,0.7,1.0,1")
        + sim::nmeaSentence("GNGSA,A,3,21,23,,,,,,,,,,,1.2,0.7,1.0,4")
        + sim::nmeaSentence("GNGSA,A,3,70,,,,,,,,,,,,1.2,0.7,1.0,2")
        + sim::nmeaSentence("GPGSV,1,1,02,05,40,100,41,12,30,200,,8")
        + sim::nmeaSentence("GAGSV,1,1,01,07,40,100,40,7")
        + sim::nmeaSentence("GLGSV,1,1,01,70,40,100,,3");
    const Result<RecordedRun> r = decodeBytes(extra + gga, LogFormat::Nmea);
    QVERIFY2(r, qPrintable(r ? QString() : r.error().toString()));
    QCOMPARE(r->receiver.constellations, names({"GPS", "GLO", "BDS", "SBAS"}));
    QCOMPARE(r->receiver.frequencies, QStringList{QStringLiteral("L5")});
    // NMEA before 4.10: GPGSA lists GLONASS (65-96) and GPS satellites together.
    const Result<RecordedRun> old = decodeBytes(
        sim::nmeaSentence("GPGSA,A,3,07,08,70,75,,,,,,,,,1.1,0.6,0.9") + gga, LogFormat::Nmea);
    QVERIFY(old);
    QCOMPARE(old->receiver.constellations, names({"GPS", "GLO"}));
    // A GSA without a fix uses nothing.
    const Result<RecordedRun> noFix = decodeBytes(
        sim::nmeaSentence("GNGSA,A,1,07,08,,,,,,,,,,,99.0,99.0,99.0,1") + gga, LogFormat::Nmea);
    QVERIFY(noFix);
    QVERIFY(noFix->receiver.isEmpty());
}

void TstReceiverIdentity::realGpsdNmea()
{
    BRAKELAB_REQUIRE_SHARED(path, "gpsd/ublox-f9p-hpnmea.log");
    const Result<RecordedRun> r = readLogFile(path);
    QVERIFY2(r, qPrintable(r ? QString() : r.error().toString()));
    // GNGSA system ids 1..4 (GPS list has SBAS 44, 46, 51); GPGSV signal ids 1 (L1 C/A) and
    // 6 (L2C-L), GLGSV 1 (G1 C/A) and 3 (G2 C/A), all with C/N0s.
    QCOMPARE(r->receiver.constellations, names({"GPS", "GLO", "GAL", "BDS", "SBAS"}));
    QCOMPARE(r->receiver.frequencies, names({"L1", "L2", "G1", "G2"}));
    // The Quectel L76K: GNGSA system ids 1, 4, 2; its GSV signal id 0 ("all signals") names
    // no band.
    BRAKELAB_REQUIRE_SHARED(quectel, "gpsd/quectel-l76k-nmea.log");
    const Result<RecordedRun> q = readLogFile(quectel);
    QVERIFY2(q, qPrintable(q ? QString() : q.error().toString()));
    QCOMPARE(q->receiver.constellations, names({"GPS", "GLO", "BDS"}));
    QVERIFY(q->receiver.frequencies.isEmpty());
}

void TstReceiverIdentity::parallelPiecesJoinTheirSignals()
{
    // A long NMEA log decoded in pieces: a GPS GSA in the first piece, a BeiDou GSA in the
    // second, a BeiDou GSV (signal 1, B1I) in the last: the joined run names them all, as one
    // pass does.
    sim::SimConfig cfg;
    cfg.rateHz = 20;
    cfg.runs = 3;
    cfg.seed = 4;
    const QByteArray nmea = sim::writeNmea(sim::simulate(cfg).run);
    const qsizetype mid = nmea.indexOf("\n$GNRMC", nmea.size() / 3) + 1;
    QVERIFY(mid > 0);
    const QByteArray bytes = sim::nmeaSentence("GNGSA,A,3,05,12,,,,,,,,,,,1.2,0.7,1.0,1")
        + nmea.left(mid) + sim::nmeaSentence("GNGSA,A,3,21,23,,,,,,,,,,,1.2,0.7,1.0,4")
        + nmea.mid(mid) + sim::nmeaSentence("GBGSV,1,1,01,21,40,100,35,1");
    BufferDecodeOptions o;
    o.threads = 4;
    o.minPieceBytes = 4096;
    o.cutSearchBytes = 4096;
    BufferDecodeStats stats;
    const Result<RecordedRun> r = StreamDecoder::decodeBuffer(
        [] { return std::make_unique<MixedStreamDecoder>(); }, bytes, {}, o, &stats);
    QVERIFY2(r, qPrintable(r ? QString() : r.error().toString()));
    QVERIFY(stats.pieces > 1 && stats.joined);
    QCOMPARE(r->receiver.constellations, names({"GPS", "BDS"}));
    QCOMPARE(r->receiver.frequencies, names({"B1I"}));
}

void TstReceiverIdentity::mergeAndJson()
{
    // A VBOX with its identity; JSON keys only for what is known.
    ReceiverIdentity a;
    a.vendor = QStringLiteral("Racelogic");
    a.serial = QStringLiteral("013449");
    a.constellations = QStringList{QStringLiteral("GPS")};
    ReceiverIdentity b;
    b.vendor = QStringLiteral("u-blox");
    b.model = QStringLiteral("ZED-F9P");
    b.constellations = QStringList{QStringLiteral("GPS"), QStringLiteral("BDS")};
    a.merge(b);
    QCOMPARE(a.vendor, QStringLiteral("Racelogic"));
    QCOMPARE(a.model, QStringLiteral("ZED-F9P"));
    QCOMPARE(a.constellations, names({"GPS", "BDS"}));
    const QJsonObject o = receiverToJson(a);
    QCOMPARE(o.value(QStringLiteral("vendor")).toString(), QStringLiteral("Racelogic"));
    QCOMPARE(o.value(QStringLiteral("serial")).toString(), QStringLiteral("013449"));
    QVERIFY(!o.contains(QStringLiteral("firmware")));
    QVERIFY(!o.contains(QStringLiteral("frequencies")));
    QCOMPARE(o.value(QStringLiteral("constellations")).toArray().size(), 2);
    QVERIFY(receiverToJson(ReceiverIdentity{}).isEmpty());
}

void TstReceiverIdentity::sessionFileAndTextReport()
{
    // The session file keeps the receiver of each source for its readers; the text report of
    // analyze names it.
    const QByteArray bytes = sim::writeSbf(simulatedRun());
    Result<RecordedRun> r = decodeBytes(bytes, LogFormat::Sbf);
    QVERIFY(r);
    Session s;
    SessionSource src;
    src.path = QStringLiteral("/tmp/run.sbf");
    src.sha256Hex = sha256Hex(bytes);
    src.sizeBytes = bytes.size();
    src.format = LogFormat::Sbf;
    src.log = *r;
    s.addSource(std::move(src));
    s.evaluate();
    const QJsonObject rx = s.toJson(QString(), 0)
                               .value(QStringLiteral("sources"))
                               .toArray()
                               .at(0)
                               .toObject()
                               .value(QStringLiteral("receiver"))
                               .toObject();
    QCOMPARE(rx.value(QStringLiteral("vendor")).toString(), QStringLiteral("Septentrio"));
    QCOMPARE(rx.value(QStringLiteral("serial")).toString(), QStringLiteral("3012345"));
    // The session file reads back (the key is for readers; parsing ignores it).
    QVERIFY(parseSessionJson(QJsonDocument(s.toJson(QString(), 0)).toJson()));
    const Result<LogAnalysis> a = analyzeLog(*r, TestConditions{});
    QVERIFY(a);
    const QString text = analysisToText(*r, *a, TestConditions{});
    QVERIFY2(text.contains(QStringLiteral("\nReceiver: Septentrio mosaic-H (simulated), serial number "
                                          "3012345, firmware 4.14.10\n")),
             qPrintable(text));
    QCOMPARE(receiverSummary(r->receiver, true),
             QStringLiteral("Septentrio mosaic-H (simulated)，序列号 3012345，固件 4.14.10"));
}

QTEST_GUILESS_MAIN(TstReceiverIdentity)
#include "tst_receiver_identity.moc"
