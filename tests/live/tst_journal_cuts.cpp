// SPDX-License-Identifier: GPL-3.0-or-later
// A journal's "disconnect" records: a run the receiver link was cut in before its stop is
// reported by `analyze`, `record --recover` and the loader (readJournalCuts + analyzeLog) as
// interrupted at the last epoch before the cut and is not judged, as the live recorder ends it.
#include "core/analysis/brake_analysis.h"
#include "core/formats/log_reader.h"
#include "core/live/journal.h"
#include "core/live/live_pipeline.h"
#include "core/sim/braking_simulator.h"
#include "core/sim/sim_writers.h"
#include "live_test_support.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QProcess>
#include <QTemporaryDir>

#include <numeric>

using namespace brakelab;
using namespace brakelab::core;
using namespace brakelab::live;

namespace {

struct Stream {
    sim::SimulatedSession session;
    QByteArray bytes;
    std::vector<qsizetype> ends; ///< end offset of epoch i's chunk
    std::vector<double> times;
};

Stream nmeaStream(int runs)
{
    sim::SimConfig cfg;
    cfg.rateHz = 50;
    cfg.runs = runs;
    Stream s { sim::simulate(cfg), {}, {}, {} };
    s.bytes = sim::writeNmea(s.session.run);
    qsizetype end = 0;
    for (qsizetype n : test::epochChunks(s.session.run, &sim::writeNmea))
        s.ends.push_back(end += n);
    for (const GnssEpoch &e : s.session.run.epochs)
        s.times.push_back(e.timeS);
    return s;
}

std::size_t firstEpochAfter(const Stream &s, double timeS)
{
    std::size_t i = 0;
    while (i < s.times.size() && s.times[i] < timeS)
        ++i;
    return i;
}

/// A journal as the recorder writes it when the cable is pulled after epoch `cut - 1`: the bytes
/// before, "disconnect"; with `resumeAt`, "gap" + "connect" and the bytes from that epoch on.
/// Left unclosed (the marker stays) when `close` is false.
void writeJournal(const QString &dir, const Stream &s, std::size_t cut,
    std::optional<std::size_t> resumeAt, bool close)
{
    Journal j;
    QVERIFY(j.open(dir));
    j.mark(QStringLiteral("connect"));
    QVERIFY(j.append(QByteArrayView(s.bytes).first(s.ends[cut - 1])));
    j.mark(QStringLiteral("disconnect"), { { QStringLiteral("reason"), QStringLiteral("gone") } });
    if (resumeAt) {
        j.mark(QStringLiteral("gap"));
        j.mark(QStringLiteral("connect"));
        QVERIFY(j.append(QByteArrayView(s.bytes).sliced(s.ends[*resumeAt - 1])));
    }
    if (close)
        j.close();
    else
        j.sync(); // a crash: the marker stays
}

LogAnalysis analyzeJournal(const QString &dir)
{
    const QString raw = QDir(dir).filePath(Journal::rawName());
    Result<RecordedRun> log = formats::readLogFile(raw);
    if (!log)
        qFatal("%s", qPrintable(log.error().toString()));
    readJournalCuts(*log, raw);
    Result<LogAnalysis> a = analyzeLog(*log, TestConditions {});
    if (!a)
        qFatal("%s", qPrintable(a.error().toString()));
    return *a;
}

struct Cli {
    int code = -1;
    QByteArray out, err;
};

Cli cli(const QStringList &args)
{
    QProcess p;
    p.start(QStringLiteral(BRAKELAB_CLI), args);
    p.waitForFinished(120000);
    return { p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1,
        p.readAllStandardOutput(), p.readAllStandardError() };
}

} // namespace

class TestJournalCuts : public QObject
{
    Q_OBJECT

    QTemporaryDir m_tmp;

private slots:
    void cutAndReconnectedMidRun()
    {
        // The cable pulled 0.6 s after the pedal of run 1 and put back 1 s later: run 1 is
        // interrupted at its last epoch before the cut (as live), run 2 is judged as run 2.
        const Stream s = nmeaStream(2);
        const std::size_t cut = firstEpochAfter(s, s.session.run.pedalEvents[0].timeS + 0.6);
        const QString dir = m_tmp.filePath(QStringLiteral("reconnected"));
        writeJournal(dir, s, cut, cut + 50, true);
        const LogAnalysis a = analyzeJournal(dir);
        QCOMPARE(a.interrupted.size(), std::size_t(1));
        QCOMPARE(a.interrupted[0].index, 0);
        QCOMPARE(a.interrupted[0].pedalTimeS, s.session.run.pedalEvents[0].timeS);
        QCOMPARE(a.interrupted[0].timeS, s.times[cut - 1]);
        QCOMPARE(a.interrupted[0].journalOffset, qint64(s.ends[cut - 1]));
        QVERIFY(a.interrupted[0].detail.contains(QLatin1String("receiver disconnected")));
        QCOMPARE(a.runs.size(), std::size_t(1));
        QCOMPARE(a.runs[0].index, 1);
        QCOMPARE(a.runs[0].pedalTimeS, s.session.run.pedalEvents[1].timeS);
        QVERIFY(a.runs[0].valid);

        // The live recorder, fed the same bytes and losing the link at the same place, ends the
        // same run at the same epoch.
        LivePipeline p;
        p.feed(QByteArrayView(s.bytes).first(s.ends[cut - 1]));
        p.flushIdle();
        p.linkLost();
        const std::vector<LiveNotice> notices = p.takeNotices();
        const auto live = std::find_if(notices.begin(), notices.end(), [](const LiveNotice &n) {
            return n.kind == LiveNotice::Kind::RunInterrupted;
        });
        QVERIFY(live != notices.end());
        QCOMPARE(live->runIndex, a.interrupted[0].index);
        QCOMPARE(live->timeS, a.interrupted[0].timeS);
        QCOMPARE(live->detail, a.interrupted[0].detail);
    }

    void cutAfterTheStopIsJudged()
    {
        // A cut once the vehicle stands: the stop is recorded, the run is judged as live.
        const Stream s = nmeaStream(1);
        const RecordedRun log = *formats::readLogData(s.bytes, QStringLiteral("whole"));
        const LogAnalysis whole = *analyzeLog(log, TestConditions {});
        QCOMPARE(whole.runs.size(), std::size_t(1));
        const int e0 = whole.runs[0].epochE0;
        QVERIFY(e0 > 0);
        const std::size_t cut = firstEpochAfter(s, log.epochs[std::size_t(e0)].timeS) + 10;
        QVERIFY(cut < s.times.size());
        const QString dir = m_tmp.filePath(QStringLiteral("stopped"));
        writeJournal(dir, s, cut, std::nullopt, true);
        const LogAnalysis a = analyzeJournal(dir);
        QVERIFY(a.interrupted.empty());
        QCOMPARE(a.runs.size(), std::size_t(1));
        QVERIFY(a.runs[0].epochE0 >= 0);
        // The same run (the filter sees 10 epochs after the stop instead of the rest of the log).
        QVERIFY(std::abs(a.runs[0].brakingDistanceM - whole.runs[0].brakingDistanceM) < 0.01);
    }

    void notAJournalHasNoCuts()
    {
        // Only a journal.raw with its journal.idx: a log of another name next to an index is
        // read as it is.
        const Stream s = nmeaStream(1);
        const QString dir = m_tmp.filePath(QStringLiteral("other"));
        writeJournal(dir, s, 100, std::nullopt, true);
        const QString copy = QDir(dir).filePath(QStringLiteral("copy.nmea"));
        QVERIFY(QFile::copy(QDir(dir).filePath(Journal::rawName()), copy));
        RecordedRun log = *formats::readLogFile(copy);
        readJournalCuts(log, copy);
        QVERIFY(log.linkCuts.empty());
        readJournalCuts(log, QDir(dir).filePath(Journal::rawName()));
        QCOMPARE(log.linkCuts.size(), std::size_t(1));
    }

    void cliAnalyzeAndRecoverSayInterrupted()
    {
        // The cable pulled mid-run and the recorder killed before it came back: `record
        // --recover` and `analyze` on the journal judge no run "did not stop"; they say the run
        // was interrupted at the last epoch (receiver disconnected).
        const Stream s = nmeaStream(1);
        const std::size_t cut = firstEpochAfter(s, s.session.run.pedalEvents[0].timeS + 0.6);
        const QString dir = m_tmp.filePath(QStringLiteral("pulled"));
        writeJournal(dir, s, cut, std::nullopt, false);
        {
            // The recorder that wrote it is gone (this test process still runs).
            QFile marker(QDir(dir).filePath(Journal::openMarkerName()));
            QVERIFY(marker.open(QIODevice::WriteOnly | QIODevice::Truncate));
            marker.write("{\"pid\":999999999}\n");
        }
        const QString raw = QDir(dir).filePath(Journal::rawName());

        const Cli an = cli({ QStringLiteral("analyze"), raw, QStringLiteral("--json") });
        QVERIFY2(an.code == 0, an.err.constData());
        const QJsonObject o = QJsonDocument::fromJson(an.out).object();
        QCOMPARE(o.value(QLatin1String("runs")).toArray().size(), 0);
        const QJsonArray cuts = o.value(QLatin1String("interrupted")).toArray();
        QCOMPARE(cuts.size(), 1);
        QCOMPARE(cuts[0].toObject().value(QLatin1String("index")).toInt(), 0);
        QCOMPARE(cuts[0].toObject().value(QLatin1String("interrupted_at_s")).toDouble(),
            s.times[cut - 1]);
        QCOMPARE(cuts[0].toObject().value(QLatin1String("reason")).toString(),
            QStringLiteral("receiver_disconnected"));

        const Cli text = cli({ QStringLiteral("analyze"), raw });
        QVERIFY2(text.code == 0, text.err.constData());
        QVERIFY2(text.out.contains("Run 1: pedal at ")
                && text.out.contains("recording interrupted at ")
                && text.out.contains("(receiver disconnected); not judged"),
            text.out.constData());
        QVERIFY(!text.out.contains("stopped"));

        const Cli rec = cli({ QStringLiteral("record"), QStringLiteral("--recover"), dir });
        QVERIFY2(rec.code == 0, rec.err.constData());
        QVERIFY2(rec.out.isEmpty(), rec.out.constData()); // no run judged
        QVERIFY2(rec.err.contains("notice: run 1 (pedal at ")
                && rec.err.contains("recording interrupted at ")
                && rec.err.contains("(receiver disconnected); not evaluated")
                && rec.err.contains("0 runs, 1 interrupted (receiver disconnected)"),
            rec.err.constData());
        const QJsonObject saved = QJsonDocument::fromJson(
            test::readAll(QDir(dir).filePath(QStringLiteral("recovered.json")))).object();
        QCOMPARE(saved.value(QLatin1String("interrupted")).toArray().size(), 1);
        QVERIFY(!QFileInfo::exists(QDir(dir).filePath(Journal::openMarkerName())));
    }
};

QTEST_GUILESS_MAIN(TestJournalCuts)
#include "tst_journal_cuts.moc"
