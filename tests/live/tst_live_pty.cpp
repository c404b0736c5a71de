// SPDX-License-Identifier: GPL-3.0-or-later
// The recorder on real pseudo-terminals (socat pty pairs): `simulate --serial` streams into one
// end, `record` (or a LiveSession) reads the other. Results equal `analyze` on the same bytes,
// the journal is byte-identical to what was sent; faults: pty closed mid-run and reopened,
// garbage and a wrong baud rate, the recorder killed with SIGKILL mid-run and recovered.
// Skips when socat is missing. Every wait is bounded; processes are killed on the way out.
#include "core/analysis/result_json.h"
#include "core/live/journal.h"
#include "core/live/live_session.h"
#include "core/sim/braking_simulator.h"
#include "core/sim/sim_writers.h"
#include "live_test_support.h"

#include <QJsonDocument>
#include <QRandomGenerator>
#include <QTemporaryDir>

using namespace brakelab;
using namespace brakelab::core;
using namespace brakelab::live;
using test::waitFor;

namespace {

const QStringList kConditions = { QStringLiteral("--preset"), QStringLiteral("passenger-unladen"),
    QStringLiteral("--vehicle-length"), QStringLiteral("4.6"), QStringLiteral("--vehicle-width"),
    QStringLiteral("1.8") };

struct Run {
    int code = -1;
    QByteArray out, err;
};

Run cli(const QStringList &args, int timeoutMs = 120000)
{
    QProcess p;
    p.start(QStringLiteral(BRAKELAB_CLI), args);
    if (!p.waitForFinished(timeoutMs)) {
        p.kill();
        p.waitForFinished(5000);
    }
    return { p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, p.readAllStandardOutput(),
        p.readAllStandardError() };
}

/// A background brakelab-cli process whose output is collected as it comes.
class CliProcess
{
public:
    ~CliProcess()
    {
        if (p.state() != QProcess::NotRunning) {
            p.kill();
            p.waitForFinished(5000);
        }
    }
    void start(const QStringList &args) { p.start(QStringLiteral(BRAKELAB_CLI), args); }
    void pump()
    {
        out += p.readAllStandardOutput();
        err += p.readAllStandardError();
    }
    bool waitErr(const char *text, int timeoutMs)
    {
        return waitFor(
            [&] {
                pump();
                return err.contains(text);
            },
            timeoutMs);
    }
    bool finish(int timeoutMs)
    {
        const bool ok = waitFor(
            [&] {
                pump();
                return p.state() == QProcess::NotRunning;
            },
            timeoutMs);
        pump();
        return ok;
    }
    QProcess p;
    QByteArray out, err;
};

QList<QJsonObject> jsonLines(const QByteArray &text)
{
    QList<QJsonObject> out;
    for (const QByteArray &line : text.split('\n'))
        if (!line.trimmed().isEmpty())
            out << QJsonDocument::fromJson(line).object();
    return out;
}

QJsonArray analyzeRuns(const QString &path)
{
    const Run r = cli(
        QStringList { QStringLiteral("analyze"), path, QStringLiteral("--json") } + kConditions);
    return QJsonDocument::fromJson(r.out).object().value(QLatin1String("runs")).toArray();
}

/// Writes a simulated stream into a pty epoch by epoch, paced by GNSS time / speedup.
class PacedWriter
{
public:
    PacedWriter(const QByteArray &bytes, std::vector<qsizetype> chunks, std::vector<double> times,
        double speedup)
        : m_bytes(bytes)
        , m_chunks(std::move(chunks))
        , m_times(std::move(times))
        , m_speedup(speedup)
    {
    }
    bool open(const QString &path)
    {
        m_port.close();
        m_port.setPortName(path);
        m_port.setBaudRate(115200);
        return m_port.open(QIODevice::WriteOnly);
    }
    void close() { m_port.close(); }
    /// Writes epochs [next, until) in real time (event loop kept running).
    bool writeUntil(std::size_t until)
    {
        m_clock.start();
        const double t0 = m_next < m_times.size() ? m_times[m_next] : 0;
        while (m_next < until && m_next < m_chunks.size()) {
            const double dueMs = (m_times[m_next] - t0) / m_speedup * 1000.0;
            while (double(m_clock.elapsed()) < dueMs) {
                QCoreApplication::processEvents(QEventLoop::AllEvents, 2);
                QThread::usleep(500);
            }
            const qsizetype n = m_chunks[m_next];
            if (n > 0) {
                if (m_port.write(m_bytes.constData() + m_offset, n) != n)
                    return false;
                if (!m_port.waitForBytesWritten(2000) && m_port.bytesToWrite() > 0)
                    return false;
                m_sent.append(m_bytes.constData() + m_offset, n);
            }
            m_offset += n;
            ++m_next;
        }
        return true;
    }
    /// Drops epochs [next, next + n): lost while the cable was out.
    void skip(std::size_t n)
    {
        for (std::size_t k = 0; k < n && m_next < m_chunks.size(); ++k)
            m_offset += m_chunks[m_next++];
    }
    std::size_t next() const { return m_next; }
    const QByteArray &sent() const { return m_sent; }

private:
    QByteArray m_bytes;
    std::vector<qsizetype> m_chunks;
    std::vector<double> m_times;
    double m_speedup = 1;
    QSerialPort m_port;
    QElapsedTimer m_clock;
    std::size_t m_next = 0;
    qsizetype m_offset = 0;
    QByteArray m_sent;
};

struct Stream {
    sim::SimulatedSession session;
    QByteArray bytes;
    std::vector<qsizetype> chunks;
    std::vector<double> times;
};

Stream nmeaStream(double rateHz, int runs)
{
    sim::SimConfig cfg;
    cfg.rateHz = rateHz;
    cfg.runs = runs;
    Stream s { sim::simulate(cfg), {}, {}, {} };
    s.bytes = sim::writeNmea(s.session.run);
    s.chunks = test::epochChunks(s.session.run, &sim::writeNmea);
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

/// What a UART sampling at `rxBaud` makes of 8N1 frames sent at `txBaud`: the wrong-baud input.
QByteArray misclocked(const QByteArray &data, double txBaud, double rxBaud)
{
    std::vector<bool> line;
    for (const char c : data) {
        line.push_back(false); // start bit
        for (int b = 0; b < 8; ++b)
            line.push_back((quint8(c) >> b) & 1);
        line.push_back(true); // stop bit
    }
    const double step = txBaud / rxBaud; // sender bits per receiver bit
    QByteArray out;
    double pos = 0;
    while (pos + 10 * step < double(line.size())) {
        if (line[std::size_t(pos)]) { // idle: look for the falling edge
            pos += 1;
            continue;
        }
        quint8 v = 0;
        for (int b = 0; b < 8; ++b)
            if (line[std::size_t(pos + (1.5 + b) * step)])
                v |= quint8(1u << b);
        out += char(v);
        pos += 10 * step;
    }
    return out;
}

} // namespace

class TestLivePty : public QObject
{
    Q_OBJECT
    QTemporaryDir m_tmp;

    QString dir(const QString &name) const
    {
        const QString d = m_tmp.filePath(name);
        QDir().mkpath(d);
        return d;
    }

    /// simulate --serial into a, record from b; the same results as analyze, same bytes.
    void streamAndCompare(const QString &name, const QString &format, const QString &rate, int runs)
    {
        BRAKELAB_REQUIRE_SOCAT();
        const QString d = dir(name);
        test::PtyPair pair(d);
        QVERIFY(pair.start());
        const QString rec = QDir(d).filePath(QStringLiteral("rec"));
        CliProcess recorder;
        recorder.start(
            QStringList { QStringLiteral("record"), QStringLiteral("--port"), pair.b(),
                QStringLiteral("--out"), rec, QStringLiteral("--runs"), QString::number(runs),
                QStringLiteral("--json"), QStringLiteral("--seconds"), QStringLiteral("150") }
            + kConditions);
        QVERIFY2(recorder.waitErr("status: connected", 10000), recorder.err.constData());
        const QString sent = QDir(d).filePath(QStringLiteral("sent.") + format);
        QElapsedTimer clock;
        clock.start();
        const Run sim = cli(
            { QStringLiteral("simulate"), QStringLiteral("--format"), format,
                QStringLiteral("--rate"), rate, QStringLiteral("--runs"), QString::number(runs),
                QStringLiteral("-o"), sent, QStringLiteral("--serial"), pair.a() },
            150000);
        QVERIFY2(sim.code == 0, sim.err.constData());
        qInfo("simulate --serial: %s", sim.err.trimmed().constData());
        QVERIFY2(recorder.finish(30000), recorder.err.constData());
        QCOMPARE(recorder.p.exitCode(), 0);
        const QByteArray sentHash = test::fileSha256(sent);
        const QByteArray journalHash = test::fileSha256(QDir(rec).filePath(Journal::rawName()));
        qInfo("%s: %lld bytes sent in %.1f s, sha256 sent %s, journal %s", qPrintable(name),
            QFileInfo(sent).size(), double(clock.elapsed()) / 1000.0, sentHash.left(16).constData(),
            journalHash.left(16).constData());
        QCOMPARE(journalHash, sentHash);
        const QList<QJsonObject> live = jsonLines(recorder.out);
        const QJsonArray ref = analyzeRuns(sent);
        QCOMPARE(live.size(), runs);
        QCOMPARE(ref.size(), runs);
        double maxDiff = 0;
        for (int i = 0; i < runs; ++i) {
            QStringList diffs;
            test::compareJson(
                ref[i], live[i], QStringLiteral("run%1").arg(i), 1e-4, diffs, maxDiff);
            QVERIFY2(diffs.isEmpty(), qPrintable(diffs.join(QStringLiteral("; "))));
            QCOMPARE(live[i].value(QLatin1String("valid")).toBool(), true);
        }
        for (const QByteArray &line : recorder.err.split('\n'))
            if (line.contains("evaluated"))
                qInfo("%s", line.constData());
        qInfo("%d runs as analyze evaluates them; largest relative difference %.2g", runs, maxDiff);
        for (int i = 1; i <= runs; ++i)
            QVERIFY(QFileInfo::exists(
                QDir(rec).filePath(QStringLiteral("run-%1.csv").arg(i, 3, 10, QLatin1Char('0')))));
    }

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QVERIFY(m_tmp.isValid());
    }

    void nmea50HzWithMark1TimeEqualsAnalyze()
    {
        streamAndCompare(QStringLiteral("nmea50"), QStringLiteral("nmea"), QStringLiteral("50"), 2);
    }

    void ubx20HzEqualsAnalyze()
    {
        streamAndCompare(QStringLiteral("ubx20"), QStringLiteral("ubx"), QStringLiteral("20"), 2);
    }

    void ptyClosedMidRunReconnects()
    {
        BRAKELAB_REQUIRE_SOCAT();
        const QString d = dir(QStringLiteral("reconnect"));
        test::PtyPair pair(d);
        QVERIFY(pair.start());
        RecorderSettings settings;
        settings.serial.portName = pair.b();
        settings.outDir = QDir(d).filePath(QStringLiteral("rec"));
        settings.reconnectIntervalMs = 200;
        LiveSession session;
        std::vector<LiveRun> runs;
        std::vector<LiveNotice> notices;
        QList<ConnectionState> states;
        connect(&session, &LiveSession::runCompleted, this,
            [&](const LiveRun &r) { runs.push_back(r); });
        connect(&session, &LiveSession::noticeRaised, this,
            [&](const LiveNotice &n) { notices.push_back(n); });
        connect(&session, &LiveSession::statusChanged, this, [&](const LiveStatus &s) {
            if (states.isEmpty() || states.back() != s.connection)
                states << s.connection;
        });
        QVERIFY(session.start(settings));
        QVERIFY(waitFor(
            [&] { return session.status().connection == ConnectionState::Connected; }, 10000));

        const Stream s = nmeaStream(50, 2);
        PacedWriter writer(s.bytes, s.chunks, s.times, 2.0);
        QVERIFY(writer.open(pair.a()));
        // Cut 0.4 s after the first pedal event: the vehicle is braking.
        const std::size_t cut = firstEpochAfter(s, s.session.run.pedalEvents[0].timeS + 0.4);
        QVERIFY(writer.writeUntil(cut));
        const qsizetype before = writer.sent().size();
        // Everything written has reached the recorder before the cable is pulled.
        QVERIFY(waitFor([&] { return session.status().bytesReceived == before; }, 5000));
        writer.close();
        QElapsedTimer gapClock;
        gapClock.start();
        pair.stop();
        QVERIFY(waitFor(
            [&] { return session.status().connection == ConnectionState::Reconnecting; }, 5000));
        writer.skip(50); // 1 s of epochs lost while unplugged
        QThread::msleep(500);
        QVERIFY(pair.start());
        QVERIFY(waitFor(
            [&] { return session.status().connection == ConnectionState::Connected; }, 10000));
        const double gapS = double(gapClock.elapsed()) / 1000.0;
        QVERIFY(writer.open(pair.a()));
        QVERIFY(writer.writeUntil(s.chunks.size()));
        QVERIFY(waitFor([&] { return runs.size() == 1; }, 20000));
        QVERIFY(session.stopAndWait());

        const QByteArray journal
            = test::readAll(QDir(settings.outDir).filePath(Journal::rawName()));
        QCOMPARE(journal.left(before), s.bytes.left(before)); // every byte before the cut
        QCOMPARE(test::sha256(journal), test::sha256(writer.sent())); // one journal, both parts
        const QByteArray idx = test::readAll(QDir(settings.outDir).filePath(Journal::indexName()));
        QVERIFY(idx.contains("\"event\":\"disconnect\""));
        QVERIFY(idx.contains("\"event\":\"gap\""));
        QCOMPARE(idx.count("\"event\":\"connect\""), 2);
        QByteArray gapLine;
        for (const QByteArray &l : idx.split('\n'))
            if (l.contains("\"gap\""))
                gapLine = l;
        qInfo("cut at journal offset %lld after %lld bytes; gap line %s; port away %.2f s",
            qlonglong(before), qlonglong(before), gapLine.constData(), gapS);
        QVERIFY(gapLine.contains(QByteArray("\"offset\":") + QByteArray::number(before)));
        QVERIFY(states.contains(ConnectionState::Reconnecting));
        QCOMPARE(session.status().reconnects, qint64(1));
        bool gapNotice = false;
        for (const LiveNotice &n : notices)
            gapNotice = gapNotice || n.kind == LiveNotice::Kind::Gap;
        QVERIFY(gapNotice);
        // The cut run ends at the cut, interrupted and not judged; the next one is clean and
        // keeps its number.
        int interrupted = 0;
        for (const LiveNotice &n : notices)
            if (n.kind == LiveNotice::Kind::RunInterrupted) {
                ++interrupted;
                QCOMPARE(n.runIndex, 0);
                QVERIFY(n.detail.contains(QLatin1String("recording interrupted")));
            }
        QCOMPARE(interrupted, 1);
        QCOMPARE(runs.size(), std::size_t(1));
        QCOMPARE(runs[0].index, 1);
        QCOMPARE(runs[0].result.valid, true);
    }

    void ptyPulledMidRunIsNotJudged()
    {
        // The cable pulled while braking and not put back: no run is judged "did not stop" with
        // "no gap" passing; the run ends as interrupted at its last epoch, and the status no
        // longer reports the receiver's rate and fix.
        BRAKELAB_REQUIRE_SOCAT();
        const QString d = dir(QStringLiteral("pulled"));
        test::PtyPair pair(d);
        QVERIFY(pair.start());
        RecorderSettings settings;
        settings.serial.portName = pair.b();
        settings.outDir = QDir(d).filePath(QStringLiteral("rec"));
        settings.reconnectIntervalMs = 200;
        LiveSession session;
        std::vector<LiveRun> runs;
        std::vector<LiveNotice> notices;
        connect(&session, &LiveSession::runCompleted, this,
            [&](const LiveRun &r) { runs.push_back(r); });
        connect(&session, &LiveSession::noticeRaised, this,
            [&](const LiveNotice &n) { notices.push_back(n); });
        QVERIFY(session.start(settings));
        QVERIFY(waitFor(
            [&] { return session.status().connection == ConnectionState::Connected; }, 10000));
        const Stream s = nmeaStream(50, 1);
        PacedWriter writer(s.bytes, s.chunks, s.times, 2.0);
        QVERIFY(writer.open(pair.a()));
        const std::size_t cut = firstEpochAfter(s, s.session.run.pedalEvents[0].timeS + 0.6);
        QVERIFY(writer.writeUntil(cut));
        const qsizetype before = writer.sent().size();
        QVERIFY(waitFor([&] { return session.status().bytesReceived == before; }, 5000));
        QVERIFY(waitFor([&] { return session.status().phase == RunPhase::Braking; }, 5000));
        QVERIFY(std::isfinite(session.status().updateRateHz));
        writer.close();
        pair.stop();
        QVERIFY(waitFor(
            [&] { return session.status().connection == ConnectionState::Reconnecting; }, 5000));
        QVERIFY(waitFor(
            [&] {
                return std::any_of(notices.begin(), notices.end(), [](const LiveNotice &n) {
                    return n.kind == LiveNotice::Kind::RunInterrupted;
                });
            },
            5000));
        const LiveStatus st = session.status();
        QVERIFY(!std::isfinite(st.updateRateHz));
        QCOMPARE(st.phase, RunPhase::Idle);
        QVERIFY(st.warnings & warning::kDisconnected);
        QVERIFY(session.stopAndWait());
        QVERIFY(runs.empty()); // nothing judged, also not at the stop
        const auto it = std::find_if(notices.begin(), notices.end(), [](const LiveNotice &n) {
            return n.kind == LiveNotice::Kind::RunInterrupted;
        });
        QCOMPARE(it->runIndex, 0);
        QCOMPARE(it->pedalTimeS, s.session.run.pedalEvents[0].timeS);
        // Interrupted at the last epoch received: the one before the cut.
        QCOMPARE(it->timeS, s.times[cut - 1]);
        QVERIFY(it->detail.contains(QLatin1String("receiver disconnected")));
    }

    void garbageAndWrongBaudRate()
    {
        BRAKELAB_REQUIRE_SOCAT();
        const QString d = dir(QStringLiteral("garbage"));
        test::PtyPair pair(d);
        QVERIFY(pair.start());
        const QString rec = QDir(d).filePath(QStringLiteral("rec"));
        CliProcess recorder;
        recorder.start({ QStringLiteral("record"), QStringLiteral("--port"), pair.b(),
            QStringLiteral("--out"), rec, QStringLiteral("--seconds"), QStringLiteral("9") });
        QVERIFY(recorder.waitErr("status: connected", 10000));
        QSerialPort port;
        port.setPortName(pair.a());
        QVERIFY(port.open(QIODevice::WriteOnly));
        QByteArray sent;
        QRandomGenerator rng(5);
        // 3 s of line noise, then 4 s of a 115200 Bd NMEA stream read at 38400 Bd. (A pty has no
        // baud rate, so the mis-clocking is computed, bit by bit.)
        const Stream s = nmeaStream(50, 1);
        const QByteArray wrong = misclocked(s.bytes, 115200, 38400);
        QElapsedTimer clock;
        clock.start();
        qsizetype wrongPos = 0;
        while (clock.elapsed() < 7000) {
            QByteArray chunk;
            if (clock.elapsed() < 3000) {
                chunk.resize(200);
                for (char &c : chunk)
                    c = char(rng.bounded(256));
            } else {
                chunk = wrong.mid(wrongPos, 400);
                wrongPos += chunk.size();
            }
            port.write(chunk);
            port.waitForBytesWritten(1000);
            sent += chunk;
            waitFor([] { return false; }, 20);
        }
        port.close();
        QVERIFY(recorder.finish(15000));
        QCOMPARE(recorder.p.exitStatus(), QProcess::NormalExit);
        QCOMPARE(recorder.p.exitCode(), 0);
        qInfo("recorder said: %s", recorder.err.constData());
        QVERIFY(recorder.err.contains("bytes but no decodable epoch"));
        QVERIFY(recorder.err.contains("check the baud rate"));
        QVERIFY(recorder.out.isEmpty());
        QCOMPARE(test::fileSha256(QDir(rec).filePath(Journal::rawName())), test::sha256(sent));
    }

    void sigkillMidRunThenRecover()
    {
        BRAKELAB_REQUIRE_SOCAT();
        const QString d = dir(QStringLiteral("sigkill"));
        test::PtyPair pair(d);
        QVERIFY(pair.start());
        const QString rec = QDir(d).filePath(QStringLiteral("rec"));
        CliProcess recorder;
        recorder.start(QStringList { QStringLiteral("record"), QStringLiteral("--port"), pair.b(),
                           QStringLiteral("--out"), rec, QStringLiteral("--json"),
                           QStringLiteral("--seconds"), QStringLiteral("120") }
            + kConditions);
        QVERIFY(recorder.waitErr("status: connected", 10000));
        const Stream s = nmeaStream(50, 2);
        PacedWriter writer(s.bytes, s.chunks, s.times, 2.0);
        QVERIFY(writer.open(pair.a()));
        // Kill 0.5 s after the second pedal event: run 1 is done, run 2 is braking.
        const std::size_t killAt = firstEpochAfter(s, s.session.run.pedalEvents[1].timeS + 0.5);
        QVERIFY(writer.writeUntil(killAt));
        recorder.p.kill(); // SIGKILL
        const qsizetype written = writer.sent().size();
        QVERIFY(recorder.finish(10000));
        QCOMPARE(recorder.p.exitStatus(), QProcess::CrashExit);
        writer.close();
        const QByteArray journal = test::readAll(QDir(rec).filePath(Journal::rawName()));
        QVERIFY(journal.size() <= written);
        QCOMPARE(journal, s.bytes.left(journal.size())); // intact prefix of what was sent
        const qsizetype inFlight = written - journal.size();
        qInfo("SIGKILL: %lld bytes written to the pty, %lld in the journal, %lld in flight "
              "(pty/socat buffers, not yet read)",
            qlonglong(written), qlonglong(journal.size()), qlonglong(inFlight));
        QVERIFY(inFlight < 16384);
        QCOMPARE(jsonLines(recorder.out).size(), 1); // run 1 was printed before the kill
        QVERIFY(QFileInfo::exists(QDir(rec).filePath(Journal::openMarkerName())));

        // The next start offers the recovery instead of recording over it.
        const Run again = cli({ QStringLiteral("record"), QStringLiteral("--port"), pair.b(),
            QStringLiteral("--out"), rec, QStringLiteral("--seconds"), QStringLiteral("2") });
        QCOMPARE(again.code, 3);
        QVERIFY2(again.err.contains("not closed cleanly") && again.err.contains("--recover"),
            again.err.constData());

        const Run recovered = cli(QStringList { QStringLiteral("record"),
                                      QStringLiteral("--recover"), rec, QStringLiteral("--json") }
            + kConditions);
        QVERIFY2(recovered.code == 0, recovered.err.constData());
        qInfo("%s", recovered.err.trimmed().constData());
        const QList<QJsonObject> runs = jsonLines(recovered.out);
        const QJsonArray ref = analyzeRuns(QDir(rec).filePath(Journal::rawName()));
        QCOMPARE(runs.size(), 2); // run 1, and run 2 cut by the kill (not stopped)
        QCOMPARE(ref.size(), 2);
        for (int i = 0; i < 2; ++i)
            QCOMPARE(QJsonValue(runs[i]), ref[i]);
        QCOMPARE(runs[0].value(QLatin1String("valid")).toBool(), true);
        QVERIFY(!QFileInfo::exists(QDir(rec).filePath(Journal::openMarkerName())));
        QVERIFY(test::readAll(QDir(rec).filePath(Journal::indexName())).contains("\"recovered\""));
        // The run printed live before the kill is the recovered run 1.
        QStringList diffs;
        double maxDiff = 0;
        test::compareJson(
            ref[0], jsonLines(recorder.out).first(), QStringLiteral("run0"), 1e-4, diffs, maxDiff);
        QVERIFY2(diffs.isEmpty(), qPrintable(diffs.join(QStringLiteral("; "))));
    }
};

QTEST_GUILESS_MAIN(TestLivePty)
#include "tst_live_pty.moc"
