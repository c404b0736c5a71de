// SPDX-License-Identifier: GPL-3.0-or-later
// Receiver profiles (docs/receiver-profile.md): a made-up vendor's pedal sentence, written here
// from the simulator's truth, read through a profile gives the same runs (t_a0, S, v_a0) as the
// same session in NMEA + #MARK1TIMEA; a whole vendor navigation sentence gives the epochs; a
// malformed profile and one that does not fit the log give errors naming the key or field and
// the line.
#include "core/analysis/brake_analysis.h"
#include "core/formats/log_reader.h"
#include "core/formats/receiver_profile.h"
#include "core/message.h"
#include "core/sim/braking_simulator.h"
#include "core/sim/sim_writers.h"

#include <QRandomGenerator>
#include <QtTest>

#include <cmath>

using namespace brakelab::core;
using namespace brakelab::core::formats;

namespace {

const QByteArray kEventProfile = R"({
  "brakelab_receiver_profile": 1,
  "name": "XYZ brake box",
  "vendor": "XYZ Instruments",
  "model": "BB-2",
  "sentences": [
    {
      "tag": "$PXYZ,EVT",
      "checksum": "nmea",
      "kind": "event",
      "channel": 1,
      "time": { "field": 2, "format": "hhmmss" }
    }
  ]
}
)";

/// hhmmss.sssssss UTC of an absolute GPS time.
QByteArray utcTimeOfDay(double gpsS, int leapS)
{
    const double utc = gpsS - leapS;
    const double tod = utc - 86400.0 * std::floor(utc / 86400.0);
    const int hh = int(tod / 3600), mm = int((tod - hh * 3600) / 60);
    const double ss = tod - hh * 3600 - mm * 60;
    return QByteArray::number(hh).rightJustified(2, '0')
        + QByteArray::number(mm).rightJustified(2, '0')
        + QByteArray::number(ss, 'f', 7).rightJustified(10, '0');
}

/// The NMEA stream with every #MARK1TIMEA line replaced by the vendor's $PXYZ,EVT sentence of
/// the same pedal time (from the truth's events, not from the replaced line).
QByteArray vendorStream(
    const QByteArray &nmea, const RecordedRun &truthRun, const sim::WriterOptions &o)
{
    std::vector<double> events;
    for (const EventMark &m : truthRun.pedalEvents)
        events.push_back(truthRun.absoluteTime ? m.timeS : o.gpsDayStartS + m.timeS);
    std::sort(events.begin(), events.end());
    QByteArray out;
    std::size_t next = 0;
    for (const QByteArray &line : nmea.split('\n')) {
        if (line.isEmpty())
            continue;
        if (line.startsWith("#MARK1TIMEA")) {
            out += sim::nmeaSentence(
                "PXYZ,EVT," + utcTimeOfDay(events.at(next++), o.leapSecondsS) + ",1");
            continue;
        }
        out += line + '\n';
    }
    return out;
}

TestConditions conditions()
{
    TestConditions cond;
    cond.mfddSpecMps2 = 6.2;
    cond.nominalSpeedMps = 50 / 3.6;
    cond.vehicleLengthM = 4.6;
    cond.vehicleWidthM = 1.8;
    cond.laneWidthM = 2.5;
    return cond;
}

} // namespace

class TestReceiverProfile : public QObject
{
    Q_OBJECT

private slots:
    void vendorEventSentenceGivesTheSameRuns()
    {
        sim::SimConfig cfg;
        cfg.rateHz = 20;
        cfg.runs = 4;
        cfg.seed = 44415;
        const sim::SimulatedSession s = sim::simulate(cfg);
        const sim::WriterOptions wo;
        const QByteArray nmea = sim::writeNmea(s.run, wo);
        const QByteArray vendor = vendorStream(nmea, s.run, wo);
        QVERIFY(!vendor.contains("MARK1TIME"));
        QCOMPARE(vendor.count("$PXYZ,EVT,"), qsizetype(s.run.pedalEvents.size()));

        ReadOptions ro;
        ro.base = cfg.origin;
        const auto reference = readLogData(nmea, QStringLiteral("sim.nmea"), ro);
        QVERIFY(reference.ok());
        // Without the profile the vendor's sentence is no pedal event.
        const auto plain = readLogData(vendor, QStringLiteral("vendor.nmea"), ro);
        QVERIFY(plain.ok());
        QVERIFY(plain->pedalEvents.empty());

        const auto profile = parseReceiverProfile(kEventProfile);
        QVERIFY2(profile.ok(), qPrintable(profile.ok() ? QString() : profile.error().toString()));
        ro.receiverProfile = std::make_shared<ReceiverProfile>(*profile);
        const auto run = readLogData(vendor, QStringLiteral("vendor.nmea"), ro);
        QVERIFY2(run.ok(), qPrintable(run.ok() ? QString() : run.error().toString()));
        QCOMPARE(run->pedalEvents.size(), s.run.pedalEvents.size());
        QCOMPARE(run->receiver.vendor, QStringLiteral("XYZ Instruments"));
        QCOMPARE(run->receiver.model, QStringLiteral("BB-2"));
        for (const Warning &w : run->warnings)
            QVERIFY2(!w.detail.contains(u"PXYZ"), qPrintable(w.detail));

        const auto a = analyzeLog(*reference, conditions());
        const auto b = analyzeLog(*run, conditions());
        QVERIFY(a.ok() && b.ok());
        QCOMPARE(b->runs.size(), a->runs.size());
        QCOMPARE(a->runs.size(), s.truths.size());
        for (std::size_t i = 0; i < a->runs.size(); ++i) {
            const BrakeRunResult &x = a->runs[i];
            const BrakeRunResult &y = b->runs[i];
            QVERIFY(y.valid);
            QVERIFY2(std::abs(x.pedalTimeS - y.pedalTimeS) < 1e-6,
                qPrintable(QString::number(x.pedalTimeS - y.pedalTimeS)));
            QVERIFY(std::abs(x.brakingDistanceM - y.brakingDistanceM) < 1e-4);
            QVERIFY(std::abs(x.vA0Mps - y.vA0Mps) * 3.6 < 1e-4);
            QVERIFY(std::abs(y.pedalTimeS - s.truths[i].pedalTimeS) < 1e-6);
        }
    }

    void vendorNavigationSentence()
    {
        // A receiver that speaks only its own sentence: GPS seconds of week and week, position
        // in degrees, height in feet, speed in km/h, dual-antenna heading, fix letters.
        const QByteArray profile = R"({"brakelab_receiver_profile": 1, "name": "ACME nav",
          "sentences": [
            {"tag": "#ACME", "delimiter": ";", "checksum": "none", "kind": "epoch",
             "time": {"field": 2, "format": "gps_sow"}, "week": {"field": 1},
             "latitude": {"field": 3, "format": "deg"}, "longitude": {"field": 4, "format": "deg"},
             "height": {"field": 5, "unit": "ft"},
             "speed": {"field": 6, "unit": "km/h", "scale": 0.1},
             "heading": {"field": 7, "unit": "deg", "source": "dual_antenna"},
             "fix": {"field": 8, "map": {"R": 4, "F": 5, "S": 1}}},
            {"tag": "#ACME_EV", "delimiter": ";", "checksum": "none", "kind": "event",
             "time": {"field": 2, "format": "gps_sow"}, "week": {"field": 1}}]})";
        const auto p = parseReceiverProfile(profile);
        QVERIFY2(p.ok(), qPrintable(p.ok() ? QString() : p.error().toString()));
        const QByteArray log = "#ACME;2400;302400.00;31.2000000;121.5000000;100.0;360;90.5;R\r\n"
                               "#ACME;2400;302400.05;31.2000010;121.5000000;100.0;355;90.6;F\r\n"
                               "#ACME_EV;2400;302400.0731\r\n";
        ReadOptions ro;
        ro.receiverProfile = std::make_shared<ReceiverProfile>(*p);
        const auto run = readLogData(log, QStringLiteral("acme.txt"), ro);
        QVERIFY2(run.ok(), qPrintable(run.ok() ? QString() : run.error().toString()));
        QCOMPARE(run->epochs.size(), std::size_t(2));
        QCOMPARE(run->epochs[0].timeS, 2400 * 604800.0 + 302400.0);
        QCOMPARE(run->epochs[0].latDeg, 31.2);
        QCOMPARE(run->epochs[0].heightM, 30.48);
        QCOMPARE(run->epochs[0].speedMps, 10.0);
        QCOMPARE(run->epochs[0].headingDeg, 90.5);
        QVERIFY(run->epochs[0].headingSource == HeadingSource::DualAntenna);
        QCOMPARE(run->epochs[0].fixQuality, qint8(4));
        QCOMPARE(run->epochs[1].fixQuality, qint8(5));
        QCOMPARE(run->pedalEvents.size(), std::size_t(1));
        QVERIFY(std::abs(run->pedalEvents[0].timeS - (2400 * 604800.0 + 302400.0731)) < 1e-6);
        QVERIFY(run->comments.isEmpty()); // the # lines are the profile's, not comments
    }

    void malformedProfileNamesKeyAndLine()
    {
        QByteArray unknown = kEventProfile;
        unknown.replace("\"channel\": 1,", "\"chanel\": 1,");
        auto p = parseReceiverProfile(unknown);
        QVERIFY(!p.ok());
        QCOMPARE(p.error().message, MessageCode::KeyUnknown);
        QCOMPARE(p.error().line, qint64(11)); // the line of "chanel"
        QVERIFY2(p.error().detail.contains(u"chanel"), qPrintable(p.error().detail));

        QByteArray wrongType = kEventProfile;
        wrongType.replace("\"field\": 2", "\"field\": \"2\"");
        p = parseReceiverProfile(wrongType);
        QVERIFY(!p.ok());
        QCOMPARE(p.error().message, MessageCode::KeyNotWholeNumber);
        QCOMPARE(p.error().line, qint64(12));
        QVERIFY2(
            p.error().detail.contains(u"sentences[0].time.field"), qPrintable(p.error().detail));

        QByteArray badFormat = kEventProfile;
        badFormat.replace("\"hhmmss\"", "\"hh:mm:ss\"");
        p = parseReceiverProfile(badFormat);
        QVERIFY(!p.ok());
        QCOMPARE(p.error().message, MessageCode::KeyNotOneOf);
        QCOMPARE(p.error().line, qint64(12));

        p = parseReceiverProfile("{ \"name\": \"x\",\n \"sentences\": [ }");
        QVERIFY(!p.ok());
        QCOMPARE(p.error().message, MessageCode::SessionNotJson);
        QCOMPARE(p.error().line, qint64(2));
    }

    void damagedProfilesNeverCrash()
    {
        // Profile texts with bytes changed, dropped or doubled: parsed to a profile or refused
        // with a line inside the text, never a crash; a parsed one reads a log without one.
        QRandomGenerator rng(44415);
        const QByteArray log = sim::writeNmea(sim::simulate(sim::SimConfig {}).run).left(30000)
            + sim::nmeaSentence("PXYZ,EVT,123000.5,1");
        for (int round = 0; round < 2000; ++round) {
            QByteArray b = kEventProfile;
            for (int k = 0; k < 1 + int(rng.bounded(6)); ++k) {
                const qsizetype at = qsizetype(rng.bounded(quint32(b.size())));
                switch (rng.bounded(3)) {
                case 0:
                    b[at] = char(rng.bounded(256));
                    break;
                case 1:
                    b.remove(at, 1 + qsizetype(rng.bounded(8)));
                    break;
                default:
                    b.insert(at, b.mid(at, 1 + qsizetype(rng.bounded(8))));
                    break;
                }
            }
            const auto p = parseReceiverProfile(b);
            if (!p.ok()) {
                QVERIFY(p.error().line <= b.count('\n') + 1);
                continue;
            }
            ReadOptions ro;
            ro.receiverProfile = std::make_shared<ReceiverProfile>(*p);
            (void)readLogData(log, QStringLiteral("x.nmea"), ro);
        }
    }

    void profileThatDoesNotFitTheLog()
    {
        const auto profile = parseReceiverProfile(kEventProfile);
        QVERIFY(profile.ok());
        ReadOptions ro;
        ro.receiverProfile = std::make_shared<ReceiverProfile>(*profile);
        sim::SimConfig cfg;
        cfg.rateHz = 10;
        const QByteArray nmea = sim::writeNmea(sim::simulate(cfg).run);
        // No sentence of the profile at all.
        auto run = readLogData(nmea, QStringLiteral("sim.nmea"), ro);
        QVERIFY(!run.ok());
        QCOMPARE(run.error().message, MessageCode::ProfileNoSentence);
        QVERIFY2(run.error().detail.contains(u"$PXYZ,EVT"), qPrintable(run.error().detail));
        // The sentence, but its time field holds no time: the error names field and line.
        QByteArray broken = nmea.left(nmea.indexOf('\n') + 1);
        broken += sim::nmeaSentence("PXYZ,EVT,12:30:00,1");
        broken += nmea.mid(nmea.indexOf('\n') + 1);
        run = readLogData(broken, QStringLiteral("sim.nmea"), ro);
        QVERIFY(!run.ok());
        QCOMPARE(run.error().message, MessageCode::ProfileUnfitField);
        QCOMPARE(run.error().line, qint64(2));
        QCOMPARE(run.error().args.value(1), QStringLiteral("2"));
        QVERIFY2(run.error().detail.contains(u"12:30:00"), qPrintable(run.error().detail));
        // A bad checksum is a rejected line, not an event.
        QByteArray badCk = sim::nmeaSentence("PXYZ,EVT,123000.00,1");
        badCk[badCk.size() - 3] = badCk[badCk.size() - 3] == '0' ? '1' : '0';
        run = readLogData(nmea + badCk, QStringLiteral("sim.nmea"), ro);
        QVERIFY(!run.ok());
        QCOMPARE(run.error().message, MessageCode::ProfileUnfitField);
        QCOMPARE(run.error().args.value(2), QStringLiteral("NMEA checksum"));
    }
};

QTEST_GUILESS_MAIN(TestReceiverProfile)
#include "tst_receiver_profile.moc"
