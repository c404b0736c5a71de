// SPDX-License-Identifier: GPL-3.0-or-later
// The live pipeline and the recorder on replayed bytes (STYLE 9: "the live reader with replayed
// bytes"): runs detected and evaluated as `analyze` evaluates the same bytes, no epoch lost over
// decoder rotations, flagged stops without a pedal event, garbage, status warnings, the journal.
#include "core/analysis/result_json.h"
#include "core/formats/log_reader.h"
#include "core/live/journal.h"
#include "core/live/live_pipeline.h"
#include "core/live/live_session.h"
#include "core/sim/braking_simulator.h"
#include "core/formats/receiver_profile.h"
#include "core/sim/sim_writers.h"
#include "live_test_support.h"

#include <QBuffer>
#include <QRandomGenerator>
#include <QTemporaryDir>

using namespace brakelab;
using namespace brakelab::core;
using namespace brakelab::live;

namespace {

struct Fed {
    std::vector<LiveRun> runs;
    std::vector<LiveNotice> notices;
    LiveStatus status;
    qint64 rotations = 0;
};

/// Feeds bytes in random chunks (1..maxChunk) and finishes.
Fed feedAll(const QByteArray &bytes, LiveConfig cfg = {}, int maxChunk = 700, bool finish = true)
{
    LivePipeline p(cfg);
    Fed out;
    QRandomGenerator rng(7);
    qsizetype pos = 0;
    while (pos < bytes.size()) {
        const qsizetype n = std::min<qsizetype>(bytes.size() - pos, 1 + rng.bounded(maxChunk));
        p.feed(QByteArrayView(bytes).sliced(pos, n));
        pos += n;
        for (LiveRun &r : p.takeRuns())
            out.runs.push_back(std::move(r));
        p.takeEpochs();
    }
    if (finish)
        p.finish();
    for (LiveRun &r : p.takeRuns())
        out.runs.push_back(std::move(r));
    for (LiveNotice &n : p.takeNotices())
        out.notices.push_back(std::move(n));
    out.status = p.status();
    out.rotations = p.decoderRotations();
    return out;
}

sim::SimulatedSession session(double rateHz, int runs, quint64 seed = 3)
{
    sim::SimConfig cfg;
    cfg.rateHz = rateHz;
    cfg.runs = runs;
    cfg.seed = seed;
    return sim::simulate(cfg);
}

/// Every live run equals the run of `analyze` on the same bytes (numbers within tol).
void compareWithAnalyze(const QByteArray &bytes, const std::vector<LiveRun> &live,
    const TestConditions &cond, double tol = 1e-4)
{
    const Result<RecordedRun> file = formats::readLogData(bytes, QStringLiteral("replay"));
    QVERIFY(file.ok());
    const Result<LogAnalysis> ref = analyzeLog(*file, cond);
    QVERIFY(ref.ok());
    QCOMPARE(live.size(), ref->runs.size());
    double maxDiff = 0;
    for (std::size_t i = 0; i < live.size(); ++i) {
        QStringList diffs;
        test::compareJson(runToJson(ref->runs[i]), runToJson(live[i].result),
            QStringLiteral("run%1").arg(i), tol, diffs, maxDiff);
        QVERIFY2(diffs.isEmpty(), qPrintable(diffs.join(QStringLiteral("; "))));
    }
    qInfo("%zu runs equal to analyze; largest relative difference %.2g", live.size(), maxDiff);
}

TestConditions conditions()
{
    TestConditions c;
    c.preset = LimitTable::builtin().find(QStringLiteral("passenger-unladen"));
    c.vehicleLengthM = 4.6;
    c.vehicleWidthM = 1.8;
    return c;
}

} // namespace

class TestLivePipeline : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void nmea50HzRunsEqualAnalyze()
    {
        const sim::SimulatedSession s = session(50, 3);
        const QByteArray bytes = sim::writeNmea(s.run);
        LiveConfig cfg;
        cfg.conditions = conditions();
        const Fed fed = feedAll(bytes, cfg);
        QCOMPARE(fed.runs.size(), std::size_t(3));
        QCOMPARE(fed.status.epochsDecoded, qint64(s.run.epochs.size()));
        QCOMPARE(fed.status.eventsSeen, qint64(3));
        QCOMPARE(fed.status.epochsOutOfOrder, qint64(0));
        compareWithAnalyze(bytes, fed.runs, cfg.conditions);
        for (const LiveRun &r : fed.runs) {
            QVERIFY(r.result.valid);
            QVERIFY(std::abs(r.result.vA0Mps * 3.6 - 50) < 3);
        }
    }

    void sbf20HzRunsEqualAnalyze()
    {
        // Septentrio SBF fed in chunks cut anywhere, format detected from the first bytes.
        const sim::SimulatedSession s = session(20, 2, 11);
        const QByteArray bytes = sim::writeSbf(s.run);
        LiveConfig cfg;
        cfg.conditions = conditions();
        const Fed fed = feedAll(bytes, cfg, 97);
        QCOMPARE(fed.runs.size(), std::size_t(2));
        QCOMPARE(fed.status.epochsDecoded, qint64(s.run.epochs.size()));
        QCOMPARE(fed.status.eventsSeen, qint64(2));
        compareWithAnalyze(bytes, fed.runs, cfg.conditions);
    }
    void unicore20HzRunsEqualAnalyze()
    {
        // Unicore binary (BESTNAVB, UNIHEADINGB; pedal as #MARK1TIMEA) in chunks cut anywhere.
        const sim::SimulatedSession s = session(20, 2, 13);
        const QByteArray bytes = sim::writeUnicore(s.run);
        LiveConfig cfg;
        cfg.conditions = conditions();
        const Fed fed = feedAll(bytes, cfg, 97);
        QCOMPARE(fed.runs.size(), std::size_t(2));
        QCOMPARE(fed.status.epochsDecoded, qint64(s.run.epochs.size()));
        QCOMPARE(fed.status.eventsSeen, qint64(2));
        compareWithAnalyze(bytes, fed.runs, cfg.conditions);
    }

    void receiverProfileLive()
    {
        // The brake box's own pedal sentence instead of #MARK1TIMEA, read live through the
        // station's profile: the same runs as the file read through it.
        const sim::SimulatedSession s = session(20, 2, 17);
        QByteArray bytes;
        for (const QByteArray &line : sim::writeNmea(s.run).split('\n')) {
            if (line.isEmpty())
                continue;
            if (!line.startsWith("#MARK1TIMEA")) {
                bytes += line + '\n';
                continue;
            }
            const double sow = line.mid(line.indexOf(';') + 1).split(',').at(1).toDouble();
            const double tod = std::fmod(sow - 18.0, 86400.0);
            const int hh = int(tod / 3600), mm = int((tod - hh * 3600) / 60);
            bytes += sim::nmeaSentence("PXYZ,EVT," + QByteArray::number(hh).rightJustified(2, '0')
                                       + QByteArray::number(mm).rightJustified(2, '0')
                                       + QByteArray::number(tod - hh * 3600 - mm * 60, 'f', 7)
                                             .rightJustified(10, '0'));
        }
        const auto profile = formats::parseReceiverProfile(
            R"({"name": "XYZ", "sentences": [{"tag": "$PXYZ,EVT",
                "time": {"field": 2, "format": "hhmmss"}}]})");
        QVERIFY(profile.ok());
        auto shared = std::make_shared<formats::ReceiverProfile>(*profile);
        shared->required = false; // as the application's imported profiles
        LiveConfig cfg;
        cfg.conditions = conditions();
        cfg.decoderOptions.receiverProfile = shared;
        const Fed fed = feedAll(bytes, cfg, 97);
        QCOMPARE(fed.status.eventsSeen, qint64(2));
        QCOMPARE(fed.runs.size(), std::size_t(2));
        formats::ReadOptions ro;
        ro.receiverProfile = shared;
        const Result<RecordedRun> file = formats::readLogData(bytes, QStringLiteral("replay"), ro);
        QVERIFY(file.ok());
        const Result<LogAnalysis> ref = analyzeLog(*file, cfg.conditions);
        QVERIFY(ref.ok());
        QCOMPARE(ref->runs.size(), fed.runs.size());
        for (std::size_t i = 0; i < fed.runs.size(); ++i)
            QVERIFY(std::abs(ref->runs[i].pedalTimeS - fed.runs[i].result.pedalTimeS) < 1e-6);
        // Without the profile the same bytes hold no pedal event.
        LiveConfig plain;
        plain.conditions = conditions();
        const Fed none = feedAll(bytes, plain, 97);
        QCOMPARE(none.status.eventsSeen, qint64(0));
    }

    void ubx20HzRunsEqualAnalyze()
    {
        const sim::SimulatedSession s = session(20, 2, 5);
        const QByteArray bytes = sim::writeUbx(s.run);
        LiveConfig cfg;
        cfg.conditions = conditions();
        const Fed fed = feedAll(bytes, cfg, 300);
        QCOMPARE(fed.runs.size(), std::size_t(2));
        QCOMPARE(fed.status.epochsDecoded, qint64(s.run.epochs.size()));
        compareWithAnalyze(bytes, fed.runs, cfg.conditions);
    }

    void decoderRotationLosesNoEpoch()
    {
        // Rotate every 300 epochs: dozens of decoder replacements in a 100 Hz session.
        const sim::SimulatedSession s = session(100, 4, 9);
        for (auto writer : { &sim::writeNmea, &sim::writeUbx, &sim::writeNovatelAscii }) {
            const QByteArray bytes = writer(s.run, {});
            LiveConfig cfg;
            cfg.decoderRotateEpochs = 300;
            const Fed fed = feedAll(bytes, cfg, 2000);
            QVERIFY2(fed.rotations >= 5, qPrintable(QString::number(fed.rotations)));
            QCOMPARE(fed.status.epochsDecoded, qint64(s.run.epochs.size()));
            QCOMPARE(fed.status.epochsOutOfOrder, qint64(0));
            QCOMPARE(fed.runs.size(), std::size_t(4));
            compareWithAnalyze(bytes, fed.runs, cfg.conditions);
        }
    }

    void idleFlushDeliversTheLastRun()
    {
        // The decoder finishes an epoch only when the next starts: without more bytes, the last
        // epochs stay inside it until flushIdle() (the recorder calls it after 0.5 s of silence).
        const sim::SimulatedSession s = session(50, 1);
        const QByteArray bytes = sim::writeNmea(s.run);
        LivePipeline p;
        p.feed(bytes);
        QCOMPARE(p.takeRuns().size(), std::size_t(0));
        const qint64 before = p.status().epochsDecoded;
        QVERIFY(before < qint64(s.run.epochs.size()));
        p.flushIdle();
        QCOMPARE(p.status().epochsDecoded, qint64(s.run.epochs.size()));
        QCOMPARE(p.takeRuns().size(), std::size_t(1));
        // Streaming on after a flush neither loses nor doubles anything.
        const sim::SimulatedSession s2 = session(50, 2);
        const QByteArray all = sim::writeNmea(s2.run);
        LivePipeline q;
        const qsizetype cut = all.size() / 3;
        q.feed(QByteArrayView(all).first(cut));
        q.flushIdle();
        q.feed(QByteArrayView(all).sliced(cut));
        q.finish();
        QCOMPARE(q.status().epochsDecoded, qint64(s2.run.epochs.size()));
        QCOMPARE(q.takeRuns().size(), std::size_t(2));
    }

    void stopWithoutPedalIsFlaggedNeverEvaluated()
    {
        sim::SimConfig cfg;
        cfg.rateHz = 50;
        cfg.runs = 2;
        cfg.missingPedalRuns = { 0, 1 }; // switch not connected
        const sim::SimulatedSession s = sim::simulate(cfg);
        Fed fed = feedAll(sim::writeNmea(s.run));
        QCOMPARE(fed.runs.size(), std::size_t(0));
        int stops = 0;
        for (const LiveNotice &n : fed.notices)
            if (n.kind == LiveNotice::Kind::StopWithoutPedal) {
                ++stops;
                QVERIFY(!n.pedalInputEverSeen);
                QVERIFY(n.speedKmh > 40);
                QVERIFY(n.decelMps2 > 3);
            }
        QCOMPARE(stops, 2);
        QVERIFY(fed.status.warnings & warning::kNoPedalInput);

        // One run of three without its event: two results and one flagged stop.
        cfg.runs = 3;
        cfg.missingPedalRuns = { 1 };
        const sim::SimulatedSession s3 = sim::simulate(cfg);
        fed = feedAll(sim::writeNmea(s3.run));
        QCOMPARE(fed.runs.size(), std::size_t(2));
        stops = 0;
        for (const LiveNotice &n : fed.notices)
            if (n.kind == LiveNotice::Kind::StopWithoutPedal) {
                ++stops;
                QVERIFY(n.pedalInputEverSeen);
            }
        QCOMPARE(stops, 1);
        QVERIFY(!(fed.status.warnings & warning::kNoPedalInput));
    }

    void garbageThenDataDecodes()
    {
        QByteArray garbage(200000, '\0');
        QRandomGenerator rng(11);
        for (char &c : garbage)
            c = char(rng.bounded(256));
        const sim::SimulatedSession s = session(50, 1);
        const QByteArray good = sim::writeNmea(s.run);
        LivePipeline p;
        p.feed(garbage);
        QCOMPARE(p.status().epochsDecoded, qint64(0));
        QVERIFY(p.skippedBytes() > 100000 || p.rejectedMessages() > 0);
        QCOMPARE(p.bytesSinceLastEpoch(), qint64(garbage.size()));
        p.feed(good);
        p.finish();
        QVERIFY(p.status().epochsDecoded >= qint64(s.run.epochs.size()) - 1);
        QCOMPARE(p.takeRuns().size(), std::size_t(1));
    }

    void statusWarnings()
    {
        sim::SimConfig cfg;
        cfg.rateHz = 10; // below the 20 Hz of GB/T 44415 5.4.1.3
        cfg.runs = 1;
        cfg.floatWindows = { { 0, -1.0, 0.5 } }; // RTK float around the pedal
        const sim::SimulatedSession s = sim::simulate(cfg);
        LivePipeline p;
        p.feed(sim::writeNmea(s.run));
        const LiveStatus st = p.status();
        QVERIFY(st.warnings & warning::kLowRate);
        QVERIFY(std::abs(st.updateRateHz - 10) < 0.5);
        QVERIFY(st.hasEpoch);
        QCOMPARE(st.last.satellites, qint16(24));
        QVERIFY(std::isfinite(st.last.correctionAgeS));
        QCOMPARE(st.last.headingSource, HeadingSource::DualAntenna);
        QCOMPARE(st.format, QStringLiteral("nmea"));
        p.finish();
        bool left = false;
        for (const LiveNotice &n : p.takeNotices())
            left = left || n.kind == LiveNotice::Kind::LeftRtkFixed;
        QVERIFY(left);
        QVERIFY(!p.speedSeries().empty());
        QVERIFY(p.speedSeries().back().timeS - p.speedSeries().front().timeS <= 60.0 + 1e-9);
    }

    void recorderReplaysABuffer()
    {
        // SerialReader in its thread reading a QBuffer (STYLE 6): journal byte-identical, one run
        // file per run, runs delivered by queued signals.
        const sim::SimulatedSession s = session(50, 2);
        const QByteArray bytes = sim::writeNmea(s.run);
        QTemporaryDir tmp;
        RecorderSettings settings;
        settings.outDir = tmp.filePath(QStringLiteral("rec"));
        settings.serial.portName = QStringLiteral("replay");
        LiveSession session;
        std::vector<LiveRun> runs;
        int epochsSeen = 0;
        connect(&session, &LiveSession::runCompleted, this,
            [&](const LiveRun &r) { runs.push_back(r); });
        connect(&session, &LiveSession::epochsReceived, this,
            [&](const QList<GnssEpoch> &e) { epochsSeen += int(e.size()); });
        session.start(settings, [bytes]() -> std::unique_ptr<QIODevice> {
            auto b = std::make_unique<QBuffer>();
            b->setData(bytes);
            b->open(QIODevice::ReadOnly);
            return b;
        });
        // The last run arrives through the idle flush, without stop().
        QVERIFY(test::waitFor([&] { return runs.size() == 2; }, 20000));
        QVERIFY(session.stopAndWait());
        QCOMPARE(epochsSeen, int(s.run.epochs.size()));
        QCOMPARE(test::fileSha256(QDir(settings.outDir).filePath(Journal::rawName())),
            test::sha256(bytes));
        QVERIFY(!findUnclosedJournal(settings.outDir));
        for (const LiveRun &r : runs) {
            QVERIFY(QFileInfo::exists(r.csvPath));
            QVERIFY(QFileInfo::exists(r.jsonPath));
            QVERIFY(r.evaluationMs >= 0 && r.writtenMs >= r.evaluationMs);
            // The run file reads back and evaluates to the same run.
            const Result<RecordedRun> csv = formats::readLogFile(r.csvPath);
            QVERIFY(csv.ok());
            const Result<LogAnalysis> again = analyzeLog(*csv, {});
            QVERIFY(again.ok() && again->runs.size() == 1);
            QVERIFY(std::abs(again->runs[0].brakingDistanceM - r.result.brakingDistanceM) < 1e-3);
        }
        const QByteArray idx = test::readAll(QDir(settings.outDir).filePath(Journal::indexName()));
        QVERIFY(idx.contains("\"event\":\"open\""));
        QVERIFY(idx.contains("\"event\":\"run\""));
        QVERIFY(idx.contains("\"event\":\"close\""));
    }

    void journalMarkerAndRecovery()
    {
        QTemporaryDir tmp;
        const QString dir = tmp.filePath(QStringLiteral("j"));
        {
            Journal j;
            QVERIFY(j.open(dir).ok());
            QVERIFY(j.append("abc"));
            QCOMPARE(j.size(), qint64(3));
            // destroyed without close(): an unclean end
        }
        const auto u = findUnclosedJournal(dir);
        QVERIFY(u);
        QCOMPARE(u->rawBytes, qint64(3));
        QVERIFY(!u->processAlive); // our own pid does not count as another recorder
        Journal again;
        QVERIFY(!again.open(dir).ok()); // never overwritten
        QVERIFY(markJournalRecovered(dir).ok());
        QVERIFY(!findUnclosedJournal(dir));
        QVERIFY(test::readAll(QDir(dir).filePath(Journal::indexName())).contains("recovered"));
        QCOMPARE(test::readAll(QDir(dir).filePath(Journal::rawName())), QByteArray("abc"));
    }
};

QTEST_GUILESS_MAIN(TestLivePipeline)
#include "tst_live_pipeline.moc"
