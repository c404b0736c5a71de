// SPDX-License-Identifier: GPL-3.0-or-later
// Simulated sessions written as receiver streams (NMEA + #MARK1TIMEA, NovAtel ASCII, UBX) and
// decoded again must give the evaluation the same runs as the run CSV: same pedal times, and
// figures equal within what the formats' printed resolution allows.
#include "core/analysis/brake_analysis.h"
#include "core/formats/csv_run.h"
#include "core/formats/log_reader.h"
#include "core/sim/braking_simulator.h"
#include "core/sim/sim_writers.h"

#include <QtTest>

using namespace brakelab::core;

namespace {

TestConditions conditions()
{
    TestConditions c;
    c.mfddSpecMps2 = 6.2;
    c.nominalSpeedMps = 50 / 3.6;
    c.vehicleLengthM = 4.6;
    c.vehicleWidthM = 1.8;
    c.laneWidthM = 2.5;
    return c;
}

} // namespace

class TestFormatRoundTrip : public QObject
{
    Q_OBJECT
private slots:
    void sameRunsAsCsv_data()
    {
        QTest::addColumn<QString>("format");
        QTest::addColumn<double>("rate");
        QTest::newRow("nmea 50 Hz") << QStringLiteral("nmea") << 50.0;
        QTest::newRow("nmea 100 Hz") << QStringLiteral("nmea") << 100.0;
        QTest::newRow("novatel 20 Hz") << QStringLiteral("novatel") << 20.0;
        QTest::newRow("ubx 20 Hz") << QStringLiteral("ubx") << 20.0;
        QTest::newRow("ubx 100 Hz") << QStringLiteral("ubx") << 100.0;
        QTest::newRow("sbf 20 Hz") << QStringLiteral("sbf") << 20.0;
        QTest::newRow("sbf 100 Hz") << QStringLiteral("sbf") << 100.0;
    }
    void sameRunsAsCsv()
    {
        QFETCH(QString, format);
        QFETCH(double, rate);
        sim::SimConfig cfg;
        cfg.rateHz = rate;
        cfg.runs = 4;
        cfg.seed = 77;
        const sim::SimulatedSession s = sim::simulate(cfg);
        QByteArray bytes;
        if (format == QLatin1String("nmea"))
            bytes = sim::writeNmea(s.run);
        else if (format == QLatin1String("novatel"))
            bytes = sim::writeNovatelAscii(s.run);
        else if (format == QLatin1String("sbf"))
            bytes = sim::writeSbf(s.run);
        else
            bytes = sim::writeUbx(s.run);
        formats::ReadOptions ro;
        ro.base = cfg.origin; // the simulator's ENU origin, so positions compare directly
        const Result<RecordedRun> decoded = formats::readLogData(bytes, format, ro);
        QVERIFY2(decoded.ok(), qPrintable(decoded.ok() ? QString() : decoded.error().toString()));
        QCOMPARE(decoded->pedalEvents.size(), s.run.pedalEvents.size());
        QCOMPARE(decoded->epochs.size(), s.run.epochs.size());

        const Result<RecordedRun> csv = formats::readRunCsv(formats::writeRunCsv(s.run));
        const Result<LogAnalysis> a = analyzeLog(*decoded, conditions());
        const Result<LogAnalysis> b = analyzeLog(*csv, conditions());
        QVERIFY(a.ok() && b.ok());
        QCOMPARE(a->runs.size(), b->runs.size());
        for (std::size_t i = 0; i < a->runs.size(); ++i) {
            const BrakeRunResult &x = a->runs[i];
            const BrakeRunResult &y = b->runs[i];
            QVERIFY2(x.valid, qPrintable(x.notes.join(u';')));
            QVERIFY(qAbs(x.pedalTimeS - y.pedalTimeS) < 1e-6);
            // NMEA prints speed to 0.001 knots (0.5 mm/s), times to 10 ms, heading to 0.01 deg.
            QVERIFY2(qAbs(x.brakingDistanceM - y.brakingDistanceM) < 0.002,
                     qPrintable(QStringLiteral("S %1 vs %2").arg(x.brakingDistanceM).arg(y.brakingDistanceM)));
            QVERIFY(qAbs(x.vA0Mps - y.vA0Mps) * 3.6 < 0.01);
            QVERIFY(qAbs(x.mfddMps2 - y.mfddMps2) < 0.01);
            QVERIFY(qAbs(x.coordinationTimeS - y.coordinationTimeS) < 0.002);
            QVERIFY(qAbs(x.yawDeg - y.yawDeg) < 0.01);
            QVERIFY(qAbs(x.stopOffsetM - y.stopOffsetM) < 0.002);
            QVERIFY(qAbs(x.laneDepartureM - y.laneDepartureM) < 0.002);
            QCOMPARE(x.headingSource, HeadingSource::DualAntenna);
        }
    }
};

QTEST_GUILESS_MAIN(TestFormatRoundTrip)
#include "tst_format_roundtrip.moc"
