// SPDX-License-Identifier: GPL-3.0-or-later
// The JSON written straight to text (core/analysis/json_text.h) against QJsonDocument's text of
// the same values: numbers over every digit count and exponent and random bit patterns, strings
// with escapes, UTF-8 and broken surrogates, and the whole `analyze --json` document
// (writeLogAnalysisJson, read back by QJsonDocument and written again by it) of simulated
// sessions with the GUM, without uncertainty and with Monte Carlo, with a trigger, a register of
// instruments and the form's test conditions, and of results edited to hold what a log rarely
// does (NaN and absent values, notes and details in Chinese, control characters, warnings,
// interrupted runs); and the document written run by run while the runs' uncertainty is still
// being evaluated (analyzeLog with a consumer, as `analyze --json`). Qt must give back the same
// bytes: the writer keeps QJsonObject's key order and Qt's number and string forms, so that the
// document read back (logAnalysisToJson, what a session stores) and the document printed are one.
#include "core/analysis/brake_analysis.h"
#include "core/analysis/json_text.h"
#include "core/analysis/result_json.h"
#include "core/sim/braking_simulator.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QtTest>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

using namespace brakelab::core;

namespace {

/// QJsonDocument's text of {"v": value}, and the writer's.
QByteArray qtText(const QJsonValue &v)
{
    QJsonObject o;
    o[QLatin1String("v")] = v;
    return QJsonDocument(o).toJson(QJsonDocument::Indented);
}

QByteArray streamedNumber(double v)
{
    JsonTextWriter w;
    w.beginObject();
    w.key("v").number(v);
    w.endObject();
    return w.take();
}

QByteArray streamedString(const QString &v)
{
    JsonTextWriter w;
    w.beginObject();
    w.key("v").string(v);
    w.endObject();
    return w.take();
}

QByteArray streamed(const LogAnalysis &a, const RecordedRun &log, std::size_t chunk = 1 << 16)
{
    QByteArray sunk;
    JsonTextWriter w([&](std::string_view s) { sunk.append(s.data(), qsizetype(s.size())); },
                     chunk);
    writeLogAnalysisJson(w, a, log);
    w.flush();
    return sunk + w.take();
}

QByteArray viaTree(const LogAnalysis &a, const RecordedRun &log)
{
    return QJsonDocument(logAnalysisToJson(a, log)).toJson(QJsonDocument::Indented);
}

/// The first line where two texts differ, for the failure message.
QByteArray firstDifference(const QByteArray &a, const QByteArray &b)
{
    const QList<QByteArray> la = a.split('\n'), lb = b.split('\n');
    for (qsizetype i = 0; i < std::min(la.size(), lb.size()); ++i)
        if (la[i] != lb[i])
            return "line " + QByteArray::number(i + 1) + ": tree '" + la[i] + "' streamed '"
                + lb[i] + "'";
    return "lengths " + QByteArray::number(a.size()) + " and " + QByteArray::number(b.size());
}

TestConditions conditions()
{
    TestConditions c;
    c.preset = LimitTable::builtin().find(QStringLiteral("passenger-unladen"));
    c.vehicleLengthM = 4.6;
    c.vehicleWidthM = 1.8;
    c.nominalSpeedMps = 50.0 / 3.6;
    return c;
}

RecordedRun session(int runs, quint64 seed)
{
    sim::SimConfig cfg;
    cfg.runs = runs;
    cfg.seed = seed;
    RecordedRun log = sim::simulate(cfg).run;
    log.sourcePath = QStringLiteral("/tmp/日志 \"a\\b\".nmea");
    log.format = QStringLiteral("nmea");
    return log;
}

} // namespace

class TstJsonText : public QObject
{
    Q_OBJECT

private slots:
    void numbersAsQtWritesThem()
    {
        // Every digit count 1..17 at every decimal exponent of a double, both signs: the choice
        // between decimal and exponent form and the exponent's digits.
        const char *digits = "12345678901234567";
        int compared = 0;
        for (int n = 1; n <= 17; ++n)
            for (int e = -330; e <= 310; ++e) {
                const QByteArray text = QByteArray(digits, n) + 'e' + QByteArray::number(e - n);
                const double d = std::strtod(text.constData(), nullptr);
                for (const double v : {d, -d}) {
                    QCOMPARE(streamedNumber(v), qtText(v));
                    ++compared;
                }
            }
        // Random bit patterns (every exponent, subnormals), random decimals and integers.
        std::mt19937_64 rng(20261225);
        std::uniform_real_distribution<double> uni(-1e4, 1e4);
        for (int i = 0; i < 100000; ++i) {
            const quint64 bits = rng();
            double v;
            std::memcpy(&v, &bits, sizeof v);
            if (!std::isfinite(v))
                continue;
            for (const double x : {v, uni(rng), std::round(uni(rng) * 1000) / 1000,
                                   double(qint64(rng() >> (rng() % 64)))}) {
                QCOMPARE(streamedNumber(x), qtText(x));
                ++compared;
            }
        }
        // The edges: zero of both signs, integral doubles up to 2^53 and beyond (QJsonValue keeps
        // 1e6 as the integer 1000000, but 1e16 and 9.9e15 as doubles: "1e+16"), 2^53 + 1, 2^63,
        // the extremes.
        const double edges[] = {0.0, -0.0, 1e6, -1e6, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21,
                                9007199254740993.0, 9223372036854775808.0, -9223372036854775808.0,
                                9223372036854774784.0, 0.1, 0.5, 1e-5, 1e-4, 1e-3, 123456.5,
                                5e-324, 2.2250738585072014e-308, 1.7976931348623157e308,
                                -1.7976931348623157e308, 100000.0, 1200000.0, 12000000.0,
                                9.9e15, 9007199254740992.0, 9007199254740994.0, -9.9e15,
                                1152921504606846976.0};
        for (const double x : edges)
            QCOMPARE(streamedNumber(x), qtText(x));
        QCOMPARE(streamedNumber(1e6), QByteArray("{\n    \"v\": 1000000\n}\n"));
        QCOMPARE(streamedNumber(1.5e-7), QByteArray("{\n    \"v\": 1.5e-07\n}\n"));
        QCOMPARE(streamedNumber(1e16), QByteArray("{\n    \"v\": 1e+16\n}\n"));
        // Not finite: null, as QJsonDocument writes an infinite or NaN double.
        for (const double x : {std::numeric_limits<double>::quiet_NaN(),
                               std::numeric_limits<double>::infinity(),
                               -std::numeric_limits<double>::infinity()})
            QCOMPARE(streamedNumber(x), qtText(x));
        QVERIFY(compared > 400000);
        // Integers as QJsonValue(qint64) and QJsonValue(int).
        for (const qint64 i : {qint64(0), qint64(-1), qint64(42), qint64(1) << 60,
                               std::numeric_limits<qint64>::min(),
                               std::numeric_limits<qint64>::max()}) {
            JsonTextWriter w;
            w.beginObject();
            w.key("v").integer(i);
            w.endObject();
            QCOMPARE(w.take(), qtText(QJsonValue(i)));
        }
    }

    void stringsAsQtWritesThem()
    {
        QString broken;
        broken += QChar(0xd800);               // a high surrogate followed by a letter
        broken += u'a';
        broken += QChar(0xdc00);               // a low surrogate alone
        broken += QChar(0xd83d);               // a pair: U+1F600
        broken += QChar(0xde00);
        broken += QChar(0xd800);               // a high surrogate at the end
        QString controls;
        for (char16_t c = 0; c < 0x20; ++c)
            controls += QChar(c);
        controls += QStringLiteral("\"\\/\x7f");
        const QString cases[] = {QString(), QStringLiteral("plain"), controls, broken,
                                 QString::fromUtf8("号牌号码 ü é € 𝄞"), QString(QChar(0xffff)),
                                 QString(QChar(0xfffe)), QString(QChar(0x7ff)),
                                 QString(QChar(0x800))};
        for (const QString &s : cases)
            QCOMPARE(streamedString(s), qtText(s));
    }

    void emptyAndNestedContainers()
    {
        QJsonObject o;
        o[QLatin1String("a")] = QJsonArray{};
        o[QLatin1String("b")] = QJsonObject{};
        o[QLatin1String("c")] = QJsonArray{QJsonArray{}, QJsonObject{}, 1, true, QJsonValue()};
        JsonTextWriter w;
        w.beginObject();
        w.key("a").beginArray();
        w.endArray();
        w.key("b").beginObject();
        w.endObject();
        w.key("c").beginArray();
        w.beginArray();
        w.endArray();
        w.beginObject();
        w.endObject();
        w.integer(1);
        w.boolean(true);
        w.null();
        w.endArray();
        w.endObject();
        QCOMPARE(w.take(), QJsonDocument(o).toJson(QJsonDocument::Indented));
    }

    void documentOfSimulatedSessions_data()
    {
        QTest::addColumn<int>("method");
        QTest::addColumn<bool>("trigger");
        QTest::addColumn<bool>("withRegister");
        QTest::newRow("gum") << int(UncertaintyMethod::Gum) << false << false;
        QTest::newRow("none") << int(UncertaintyMethod::None) << false << false;
        QTest::newRow("monte carlo") << int(UncertaintyMethod::MonteCarlo) << false << false;
        QTest::newRow("trigger, register") << int(UncertaintyMethod::Gum) << true << true;
    }

    void documentOfSimulatedSessions()
    {
        QFETCH(int, method);
        QFETCH(bool, trigger);
        QFETCH(bool, withRegister);
        RecordedRun log = session(3, 11);
        log.receiver.vendor = QStringLiteral("Unicore");
        log.receiver.model = QString::fromUtf8("UM982 «双天线»");
        log.receiver.serial = QStringLiteral("S-1");
        log.receiver.firmware = QStringLiteral("1.0\t(b)");
        log.receiver.constellations = {QStringLiteral("GPS"), QStringLiteral("BDS")};
        log.receiver.frequencies = {QStringLiteral("L1"), QStringLiteral("B1I")};
        log.rejectedMessages = 1000000; // an integral double: 1000000, not 1e+06
        TestConditions cond = conditions();
        cond.uncertainty.method = UncertaintyMethod(method);
        if (method == int(UncertaintyMethod::MonteCarlo))
            cond.uncertainty.trials = 200;
        if (trigger) {
            cond.trigger.source = TriggerSource::Deceleration;
            cond.trigger.threshold = 2.0;
        }
        if (withRegister) {
            Instrument rx;
            rx.role = InstrumentRole::Receiver;
            rx.model = QString::fromUtf8("接收机 RX-9");
            rx.serial = QStringLiteral("RX001");
            rx.certificate = QStringLiteral("CAL-1");
            rx.validUntil = QDate(2099, 12, 31);
            Instrument pedal;
            pedal.role = InstrumentRole::PedalSwitch;
            pedal.serial = QStringLiteral("P-1"); // no certificate: valid_until null
            pedal.triggerForceN = 8;
            pedal.delayS = 0.003;
            InstrumentRegister reg;
            reg.instruments = {rx, pedal};
            cond.station.instruments = reg;
            cond.station.receiverSerial = QStringLiteral("RX001");
        }
        const Result<LogAnalysis> a = analyzeLog(log, cond);
        QVERIFY(a);
        QCOMPARE(a->runs.size(), trigger ? a->runs.size() : std::size_t(3));
        QVERIFY(!a->runs.empty());
        const QByteArray tree = viaTree(*a, log);
        const QByteArray text = streamed(*a, log);
        QVERIFY2(tree == text, firstDifference(tree, text).constData());
        // Pieces of any size give the same text.
        QCOMPARE(streamed(*a, log, 1), tree);
        if (withRegister)
            QVERIFY(tree.contains("\"valid_until\": null"));
        if (method != int(UncertaintyMethod::None))
            QVERIFY(tree.contains("\"budget\": ["));
        // As `analyze --json` writes it: each run while the others' uncertainty is still being
        // evaluated (a run read before it is finished would lack its budget or its verdicts).
        QByteArray overlapped;
        std::size_t waited = 0;
        const Result<LogAnalysis> b
            = analyzeLog(log, cond, [&](const LogAnalysis &x, const RunReady &ready) {
                  JsonTextWriter w([&](std::string_view s) {
                      overlapped.append(s.data(), qsizetype(s.size()));
                  });
                  writeLogAnalysisJson(w, x, log, [&](std::size_t i) {
                      QCOMPARE(i, waited); // in order, every run
                      ++waited;
                      ready(i);
                  });
                  w.flush();
                  overlapped += w.take();
              });
        QVERIFY(b);
        QCOMPARE(waited, a->runs.size());
        QVERIFY2(overlapped == tree, firstDifference(tree, overlapped).constData());
        QCOMPARE(streamed(*b, log), tree); // and the analysis returned after it
    }

    void documentOfEditedResults()
    {
        // What a log rarely holds: every figure NaN, texts in Chinese with control characters,
        // absent and present optional keys, warnings and interrupted runs, an unconverged Monte
        // Carlo and an empty run list beside a full one.
        const RecordedRun log = session(2, 5);
        TestConditions cond = conditions();
        cond.uncertainty.method = UncertaintyMethod::Gum;
        Result<LogAnalysis> res = analyzeLog(log, cond);
        QVERIFY(res);
        LogAnalysis a = *res;
        QCOMPARE(a.runs.size(), std::size_t(2));
        BrakeRunResult &r = a.runs[0];
        const double nan = std::numeric_limits<double>::quiet_NaN();
        r.vA0Mps = r.brakingDistanceM = r.mfddMps2 = r.coordinationTimeS = nan;
        r.laneDepartureM = nan;
        r.antennaForwardM = nan;                 // a plain double: null too
        r.pedalTimeS = std::numeric_limits<double>::infinity();
        r.notes = {QString::fromUtf8("注：速度超出范围"), QStringLiteral("tab\there\nnew line"),
                   QString()};
        r.trigger.source = TriggerSource::Channel;
        r.trigger.channel = QString::fromUtf8("制动压力");
        r.trigger.threshold = 1e6;
        CheckResult c;
        c.id = QStringLiteral("wind_speed");
        c.clause = QStringLiteral("GB/T 44415-2024 5.1.2");
        c.unit = QStringLiteral("m/s");
        c.detail = QString::fromUtf8("风速 6.5 m/s \"过大\"");
        r.environment = {c};
        r.checks.push_back(c);
        Deviation d;
        d.code = QStringLiteral("check_failed");
        d.detail = QString::fromUtf8("偏差");
        r.deviations.push_back(d);
        r.uncertainty.method = UncertaintyMethod::MonteCarlo;
        r.uncertainty.converged = false;
        r.uncertainty.trials = 123456789;
        r.uncertainty.figures[0].u = nan;
        r.uncertainty.figures[0].budget.push_back({QString::fromUtf8("输入"), -0.0});
        a.runs[1].laneDepartureM = -0.25;
        a.runs[1].uncertainty.method = UncertaintyMethod::None;
        a.warnings.push_back({12, 3, QString::fromUtf8("第 12 行：校验和错误 \x01")});
        a.warnings.push_back({-1, -1, QString()});
        InterruptedRun ir;
        ir.index = 2;
        ir.pedalTimeS = 1234.5;
        ir.timeS = nan;
        ir.journalOffset = 987654321;
        ir.detail = QStringLiteral("run 3: recording interrupted");
        a.interrupted.push_back(ir);
        a.nominalRateHz = nan;
        a.budgetFromCertificate = true;
        const QByteArray tree = viaTree(a, log);
        const QByteArray text = streamed(a, log);
        QVERIFY2(tree == text, firstDifference(tree, text).constData());
        QVERIFY(tree.contains("\"converged\": false"));
        QVERIFY(tree.contains("\"channel\": \"制动压力\""));
        QVERIFY(tree.contains("\"trials\": 123456789"));

        LogAnalysis none;
        RecordedRun empty;
        QCOMPARE(streamed(none, empty), viaTree(none, empty));
    }
};

QTEST_GUILESS_MAIN(TstJsonText)
#include "tst_json_text.moc"
