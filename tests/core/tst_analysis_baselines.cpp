// SPDX-License-Identifier: GPL-3.0-or-later
// The evaluation's JSON (`analyze --json`, analysisToJson) of a fixed set of inputs against the
// baselines in tests/data/analysis-baselines: a change of the code that is meant to change no
// result (the composition of the checks, the split of a module) must leave every key and every
// number of them as they were. The inputs: the bundled sample with its preset and the default
// uncertainty, simulated sessions in every receiver format the simulator writes, and the real
// recordings of the shared folder (skipped when it is absent). A change meant to change results
// writes the baselines anew with BRAKELAB_WRITE_BASELINES=1 and shows the change in the diff.
#include "core/analysis/brake_analysis.h"
#include "core/analysis/limits.h"
#include "core/analysis/result_json.h"
#include "core/formats/log_reader.h"
#include "core/sim/braking_simulator.h"
#include "core/sim/sim_writers.h"
#include "tests/test_support.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QtTest>

using namespace brakelab;
using namespace brakelab::core;

namespace {

QString baselineDir()
{
    return QStringLiteral(BRAKELAB_TEST_DATA_DIR "/analysis-baselines");
}

/// The first difference of two JSON values as "path: a != b", or empty when equal.
QString firstDifference(const QJsonValue &a, const QJsonValue &b, const QString &path)
{
    if (a.type() != b.type())
        return path + QStringLiteral(": type differs");
    if (a.isObject()) {
        const QJsonObject x = a.toObject(), y = b.toObject();
        for (auto it = x.begin(); it != x.end(); ++it) {
            if (!y.contains(it.key()))
                return path + u'.' + it.key() + QStringLiteral(": missing now");
            const QString d = firstDifference(it.value(), y.value(it.key()), path + u'.' + it.key());
            if (!d.isEmpty())
                return d;
        }
        for (auto it = y.begin(); it != y.end(); ++it)
            if (!x.contains(it.key()))
                return path + u'.' + it.key() + QStringLiteral(": new key");
        return {};
    }
    if (a.isArray()) {
        const QJsonArray x = a.toArray(), y = b.toArray();
        if (x.size() != y.size())
            return path + QStringLiteral(": %1 elements, now %2").arg(x.size()).arg(y.size());
        for (qsizetype i = 0; i < x.size(); ++i) {
            const QString d = firstDifference(x.at(i), y.at(i), path + QStringLiteral("[%1]").arg(i));
            if (!d.isEmpty())
                return d;
        }
        return {};
    }
    if (a != b)
        return path + QStringLiteral(": %1 != %2")
                          .arg(QString::fromUtf8(QJsonDocument(QJsonArray{a}).toJson(QJsonDocument::Compact)),
                               QString::fromUtf8(QJsonDocument(QJsonArray{b}).toJson(QJsonDocument::Compact)));
    return {};
}

TestConditions sampleConditions()
{
    TestConditions c;
    c.preset = LimitTable::builtin().find(QStringLiteral("passenger-unladen"));
    c.vehicleLengthM = 4.6;
    c.vehicleWidthM = 1.8;
    c.laneWidthM = 2.5;
    c.uncertainty.method = UncertaintyMethod::Gum;
    return c;
}

/// A simulated session of three runs at 20 Hz in `format`, read back.
RecordedRun simulated(const QString &format)
{
    sim::SimConfig cfg;
    cfg.rateHz = 20;
    cfg.runs = 3;
    cfg.seed = 4711;
    const sim::SimulatedSession s = sim::simulate(cfg);
    QByteArray bytes;
    if (format == QLatin1String("nmea"))
        bytes = sim::writeNmea(s.run);
    else if (format == QLatin1String("ubx"))
        bytes = sim::writeUbx(s.run);
    else if (format == QLatin1String("novatel"))
        bytes = sim::writeNovatelAscii(s.run);
    else if (format == QLatin1String("sbf"))
        bytes = sim::writeSbf(s.run);
    else
        bytes = sim::writeUnicore(s.run);
    formats::ReadOptions o;
    auto r = formats::readLogData(bytes, QStringLiteral("simulated.") + format, o);
    if (!r)
        qFatal("%s: %s", qPrintable(format), qPrintable(r.error().toString()));
    return std::move(*r);
}

RecordedRun readFile(const QString &path, const formats::ReadOptions &o = {})
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        qFatal("cannot read %s", qPrintable(path));
    auto r = formats::readLogData(f.readAll(), path, o);
    if (!r)
        qFatal("%s: %s", qPrintable(path), qPrintable(r.error().toString()));
    return std::move(*r);
}

} // namespace

class TestAnalysisBaselines : public QObject
{
    Q_OBJECT

    void compare(const QString &name, const RecordedRun &log, const TestConditions &cond)
    {
        const Result<LogAnalysis> a = analyzeLog(log, cond);
        QVERIFY2(a.ok(), qPrintable(a ? QString() : a.error().toString()));
        const QJsonObject now = analysisToJson(*a);
        const QString path = QDir(baselineDir()).filePath(name + QStringLiteral(".json"));
        if (qEnvironmentVariableIsSet("BRAKELAB_WRITE_BASELINES")) {
            QDir().mkpath(baselineDir());
            QFile f(path);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(QJsonDocument(now).toJson(QJsonDocument::Indented));
            qInfo("wrote %s", qPrintable(path));
            return;
        }
        QFile f(path);
        QVERIFY2(f.open(QIODevice::ReadOnly), qPrintable(path + QStringLiteral(" missing")));
        const QJsonObject before = QJsonDocument::fromJson(f.readAll()).object();
        QVERIFY(!before.isEmpty());
        const QString d = firstDifference(before, now, name);
        QVERIFY2(d.isEmpty(), qPrintable(d));
    }

private slots:
    void bundledSample()
    {
        compare(QStringLiteral("demo_session"),
                readFile(QStringLiteral(BRAKELAB_TEST_DATA_DIR "/../../resources/samples/demo_session.csv")),
                sampleConditions());
    }
    void simulatedFormats_data()
    {
        QTest::addColumn<QString>("format");
        for (const char *f : {"nmea", "ubx", "novatel", "sbf", "unicore"})
            QTest::newRow(f) << QString::fromLatin1(f);
    }
    void simulatedFormats()
    {
        QFETCH(QString, format);
        TestConditions c = sampleConditions();
        c.uncertainty = UncertaintyOptions::none();
        c.nominalSpeedMps = 50 / 3.6;
        compare(QStringLiteral("simulated-") + format, simulated(format), c);
    }
    void realBrakeStop()
    {
        BRAKELAB_REQUIRE_SHARED(vbb, "real/racelogic-brakestop-100hz.vbb");
        TestConditions c = sampleConditions();
        c.nominalSpeedMps = 110 / 3.6;
        compare(QStringLiteral("racelogic-brakestop-100hz"), readFile(vbb), c);
    }
    void realRaceCarByBrakePressure()
    {
        BRAKELAB_REQUIRE_SHARED(vbo, "real/vbox-hd2-racecar-25hz.vbo");
        TestConditions c = sampleConditions();
        c.uncertainty = UncertaintyOptions::none();
        c.trigger = *parseTrigger(QStringLiteral("Brake_Pressure_Front>2"));
        compare(QStringLiteral("vbox-hd2-racecar-25hz"), readFile(vbo), c);
    }
};

QTEST_MAIN(TestAnalysisBaselines)
#include "tst_analysis_baselines.moc"
