// SPDX-License-Identifier: GPL-3.0-or-later
// StreamDecoder::decodeBuffer, the parallel decode of a whole log, against the one-pass decoder:
// the runs must be identical (every epoch field, event, warning with its line and offset, count),
// and the join must be taken where it is safe and refused where a cut changes the meaning.
#include "core/analysis/brake_analysis.h"
#include "core/formats/log_reader.h"
#include "core/formats/nmea_decoder.h"
#include "core/formats/stream_decoder.h"
#include "core/sim/braking_simulator.h"
#include "core/sim/sim_writers.h"
#include "tests/test_support.h"

#include <QtTest>

#include <atomic>
#include <chrono>
#include <future>

#include <cstring>

using namespace brakelab::core;
using namespace brakelab::core::formats;

namespace {

Result<RecordedRun> onePass(QByteArrayView data)
{
    MixedStreamDecoder d;
    d.feed(data);
    return d.finish();
}

Result<RecordedRun> inPieces(QByteArrayView data, int threads, qint64 minPiece, qint64 search,
                             BufferDecodeStats *stats)
{
    BufferDecodeOptions o;
    o.threads = threads;
    o.minPieceBytes = minPiece;
    o.cutSearchBytes = search;
    return StreamDecoder::decodeBuffer([] { return std::make_unique<MixedStreamDecoder>(); }, data,
                                       {}, o, stats);
}

bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

/// Empty when equal, else the first difference.
QString difference(const Result<RecordedRun> &a, const Result<RecordedRun> &b)
{
    if (bool(a) != bool(b))
        return QStringLiteral("one failed: %1 / %2")
            .arg(a ? QString() : a.error().toString(), b ? QString() : b.error().toString());
    if (!a)
        return a.error().toString() == b.error().toString() ? QString()
                                                            : QStringLiteral("errors differ: %1 / %2")
                                                                  .arg(a.error().toString(), b.error().toString());
    const RecordedRun &x = *a, &y = *b;
    if (x.epochs.size() != y.epochs.size())
        return QStringLiteral("%1 vs %2 epochs").arg(x.epochs.size()).arg(y.epochs.size());
    for (std::size_t i = 0; i < x.epochs.size(); ++i) {
        const GnssEpoch &p = x.epochs[i], &q = y.epochs[i];
        const bool eq = same(p.timeS, q.timeS) && same(p.eastM, q.eastM) && same(p.northM, q.northM)
            && same(p.upM, q.upM) && same(p.speedMps, q.speedMps) && same(p.headingDeg, q.headingDeg)
            && p.headingSource == q.headingSource && p.fixQuality == q.fixQuality
            && p.satellites == q.satellites && same(p.hAccM, q.hAccM) && same(p.vAccM, q.vAccM)
            && same(p.correctionAgeS, q.correctionAgeS) && same(p.latDeg, q.latDeg)
            && same(p.lonDeg, q.lonDeg) && same(p.heightM, q.heightM)
            && p.sourceLine == q.sourceLine && p.sourceOffset == q.sourceOffset;
        if (!eq)
            return QStringLiteral("epoch %1 differs (t %2 / %3, line %4 / %5, offset %6 / %7)")
                .arg(i)
                .arg(p.timeS, 0, 'f', 3)
                .arg(q.timeS, 0, 'f', 3)
                .arg(p.sourceLine)
                .arg(q.sourceLine)
                .arg(p.sourceOffset)
                .arg(q.sourceOffset);
    }
    if (x.pedalEvents.size() != y.pedalEvents.size())
        return QStringLiteral("%1 vs %2 events").arg(x.pedalEvents.size()).arg(y.pedalEvents.size());
    for (std::size_t i = 0; i < x.pedalEvents.size(); ++i) {
        const EventMark &p = x.pedalEvents[i], &q = y.pedalEvents[i];
        if (!same(p.timeS, q.timeS) || p.channel != q.channel || p.sourceLine != q.sourceLine
            || p.sourceOffset != q.sourceOffset)
            return QStringLiteral("event %1 differs").arg(i);
    }
    if (x.warnings.size() != y.warnings.size())
        return QStringLiteral("%1 vs %2 warnings (first: %3)")
            .arg(x.warnings.size())
            .arg(y.warnings.size())
            .arg((x.warnings.empty() ? y : x).warnings.empty()
                     ? QString()
                     : QStringLiteral("line %1: %2")
                           .arg((x.warnings.empty() ? y : x).warnings.front().line)
                           .arg((x.warnings.empty() ? y : x).warnings.front().detail));
    for (std::size_t i = 0; i < x.warnings.size(); ++i) {
        const Warning &p = x.warnings[i], &q = y.warnings[i];
        if (p.line != q.line || p.offset != q.offset || p.detail != q.detail)
            return QStringLiteral("warning %1: %2:%3 %4 / %5:%6 %7")
                .arg(i)
                .arg(p.line)
                .arg(p.offset)
                .arg(p.detail)
                .arg(q.line)
                .arg(q.offset)
                .arg(q.detail);
    }
    if (x.rejectedMessages != y.rejectedMessages || x.absoluteTime != y.absoluteTime
        || x.format != y.format || x.comments != y.comments || x.originSource != y.originSource
        || !same(x.origin.latDeg, y.origin.latDeg) || !same(x.origin.lonDeg, y.origin.lonDeg)
        || !same(x.origin.heightM, y.origin.heightM))
        return QStringLiteral("run fields differ (rejected %1/%2, format %3/%4)")
            .arg(x.rejectedMessages)
            .arg(y.rejectedMessages)
            .arg(x.format, y.format);
    return QString();
}

QByteArray simulatedNmea(int runs, double rateHz = 100)
{
    sim::SimConfig cfg;
    cfg.rateHz = rateHz;
    cfg.runs = runs;
    cfg.nominalSpeedKmh = 30;
    cfg.coastS = 2.0;
    cfg.standstillS = 1.2;
    return sim::writeNmea(sim::simulate(cfg).run);
}

/// Decodes `data` in `threads` pieces (16 KB at least) and compares with one pass: empty when
/// the pieces were made, joined as `expectJoined` says, and the runs are identical.
QString checkPieces(const QByteArray &data, int threads, bool expectJoined)
{
    BufferDecodeStats stats;
    const Result<RecordedRun> par = inPieces(data, threads, 16 * 1024, 8 * 1024, &stats);
    // Besides the back halves a thread done early took (when a thread starts late).
    if (stats.pieces - stats.stolen != threads)
        return QStringLiteral("%1 pieces (%2 taken by a thread done early), not %3")
            .arg(stats.pieces)
            .arg(stats.stolen)
            .arg(threads);
    if (stats.joined != expectJoined)
        return expectJoined ? QStringLiteral("join refused") : QStringLiteral("joined");
    return difference(onePass(data), par);
}

} // namespace

class TstParallelDecode : public QObject
{
    Q_OBJECT

private slots:
    void cutsFallBetweenEpochs();
    void cleanLogIsJoined();
    void damageNearTheCuts();
    void binaryStreamIsOnePass();
    void undatedSecondHalfIsRedone();
    void dateJumpIsRedone();
    void cancel();
    void lateThreadLosesHalfItsPiece();
    void everySharedCapture();
    void longLogSameOnAllCores();
};

void TstParallelDecode::cutsFallBetweenEpochs()
{
    const QByteArray nmea = simulatedNmea(1);
    // The first timed sentence at/after `from` opens an epoch only if its time differs from the
    // one before; the cut is the next GGA (time changes), never the RMC of the same epoch.
    const qint64 from = nmea.indexOf("$GNRMC", 2000);
    const qint64 cut = findNmeaEpochStart(nmea, from, nmea.size());
    QVERIFY(cut > from);
    QVERIFY(QByteArrayView(nmea).sliced(cut).startsWith("$GNGGA"));
    const QByteArray prevLine = nmea.left(cut - 2).mid(nmea.left(cut - 2).lastIndexOf('\n') + 1);
    QVERIFY2(prevLine.startsWith("$GNHDT") || prevLine.startsWith("#MARK"), prevLine.constData());
    const QByteArray ggaBefore = nmea.mid(nmea.lastIndexOf("$GNGGA", cut - 1), 16);
    QVERIFY(ggaBefore.mid(7, 9) != nmea.mid(cut + 7, 9)); // a new UTC time
    QCOMPARE(findNmeaEpochStart("no nmea here\n at all\n", 0, 20), qint64(-1));
    QCOMPARE(findNmeaEpochStart(nmea, from, from + 40), qint64(-1)); // not within the window
}

void TstParallelDecode::cleanLogIsJoined()
{
    const QByteArray nmea = simulatedNmea(3);
    QVERIFY(nmea.size() > 300'000);
    const Result<RecordedRun> ref = onePass(nmea);
    QVERIFY(ref);
    QCOMPARE(ref->pedalEvents.size(), std::size_t(3));
    for (const int threads : {2, 3, 7}) {
        const QString d = checkPieces(nmea, threads, true);
        QVERIFY2(d.isEmpty(), qPrintable(d));
    }
}

void TstParallelDecode::damageNearTheCuts()
{
    QByteArray nmea = simulatedNmea(2);
    const qint64 n = nmea.size();
    // Damage at each of the even splits of 4 pieces: a flipped byte (bad checksum), garbage
    // inserted, a sentence cut short, a stray '$'.
    for (int k = 1; k < 4; ++k) {
        const qint64 at = n * k / 4;
        const qint64 line = nmea.indexOf('\n', at) + 1;
        nmea[line + 20] = char(nmea[line + 20] ^ 0x01);
        const qint64 next = nmea.indexOf('\n', line) + 1;
        nmea.insert(next, QByteArrayLiteral("\x01\x02garbage$GP\xff\r\n"));
        const qint64 third = nmea.indexOf('\n', nmea.indexOf('\n', next) + 1) + 1;
        const qint64 thirdEnd = nmea.indexOf('\n', third);
        nmea.remove(third + 10, thirdEnd - third - 10); // keeps "\n": truncated sentence
    }
    const Result<RecordedRun> ref = onePass(nmea);
    QVERIFY(ref);
    QVERIFY(ref->rejectedMessages >= 6);
    for (const int threads : {2, 4, 5}) {
        const QString d = checkPieces(nmea, threads, true);
        QVERIFY2(d.isEmpty(), qPrintable(d));
    }
}

void TstParallelDecode::binaryStreamIsOnePass()
{
    sim::SimConfig cfg;
    cfg.rateHz = 50;
    cfg.runs = 2;
    const RecordedRun truth = sim::simulate(cfg).run;
    const QByteArray ubx = sim::writeUbx(truth);
    BufferDecodeStats stats;
    Result<RecordedRun> par = inPieces(ubx, 4, 4096, 4096, &stats);
    QCOMPARE(stats.pieces, 1); // no NMEA epoch to cut at
    QString d = difference(onePass(ubx), par);
    QVERIFY2(d.isEmpty(), qPrintable(d));

    // NMEA with UBX frames between its sentences: cut at NMEA epochs, but UBX state (TIM-TM2
    // counts, held parts) makes the join unsafe: decoded again in one pass.
    const QByteArray nmea = sim::writeNmea(truth);
    QByteArray mixed;
    const QList<QByteArray> lines = nmea.split('\n');
    const qint64 ubxStep = 2 * ubx.size() / std::max<qint64>(1, lines.size() / 4);
    qint64 u = 0;
    int epochs = 0;
    for (const QByteArray &l : lines) {
        mixed += l + '\n';
        // Whole UBX frames after every other epoch's HDT (a GGA after them starts no line).
        if (!l.startsWith("$GNHDT") || ++epochs % 2)
            continue;
        qint64 next = ubx.indexOf("\xb5\x62", u + ubxStep);
        if (next < 0)
            next = ubx.size();
        mixed += ubx.mid(u, next - u);
        u = next;
    }
    stats = {};
    par = inPieces(mixed, 3, 16 * 1024, 16 * 1024, &stats);
    QVERIFY(stats.pieces > 1);
    QVERIFY(!stats.joined);
    d = difference(onePass(mixed), par);
    QVERIFY2(d.isEmpty(), qPrintable(d));
}

void TstParallelDecode::undatedSecondHalfIsRedone()
{
    // RMC (the date) only in the first half: one pass dates the second half from it, a piece
    // starting there could not; the join must be refused.
    const QByteArray nmea = simulatedNmea(2);
    QByteArray cut;
    const QList<QByteArray> lines = nmea.split('\n');
    for (int i = 0; i < lines.size(); ++i)
        if (!(i > lines.size() / 3 && lines[i].startsWith("$GNRMC")))
            cut += lines[i] + (i + 1 < lines.size() ? "\n" : "");
    const Result<RecordedRun> ref = onePass(cut);
    QVERIFY(ref && ref->absoluteTime);
    const QString d = checkPieces(cut, 2, false);
    QVERIFY2(d.isEmpty(), qPrintable(d));
}

void TstParallelDecode::dateJumpIsRedone()
{
    // The RMC date changes by a day in the second half (a receiver fault): one pass keeps the
    // first date and warns; a piece would take the new one. Refused, same run as one pass.
    QByteArray nmea = simulatedNmea(2);
    const QList<QByteArray> lines = nmea.split('\n');
    QByteArray out;
    for (int i = 0; i < lines.size(); ++i) {
        QByteArray l = lines[i];
        if (i > lines.size() / 2 && l.startsWith("$GNRMC")) {
            l = l.left(l.indexOf('*'));
            l.replace(",060126,", ",070126,");
            l = sim::nmeaSentence(l.mid(1)).trimmed();
        }
        out += l + (i + 1 < lines.size() ? "\n" : "");
    }
    const Result<RecordedRun> ref = onePass(out);
    QVERIFY(ref);
    QVERIFY(std::any_of(ref->warnings.begin(), ref->warnings.end(),
                        [](const Warning &w) { return w.detail.contains(QStringLiteral("disagrees")); }));
    const QString d = checkPieces(out, 2, false);
    QVERIFY2(d.isEmpty(), qPrintable(d));
}

void TstParallelDecode::cancel()
{
    const QByteArray nmea = simulatedNmea(2);
    int calls = 0;
    BufferDecodeOptions o;
    o.threads = 2;
    o.minPieceBytes = 16 * 1024;
    const Result<RecordedRun> r = StreamDecoder::decodeBuffer(
        [] { return std::make_unique<MixedStreamDecoder>(); }, nmea,
        [&](qint64, qint64) {
            ++calls;
            return false;
        },
        o);
    QVERIFY(!r);
    QCOMPARE(r.error().code, ErrorCode::Cancelled);
    QVERIFY(calls >= 1);
}

void TstParallelDecode::lateThreadLosesHalfItsPiece()
{
    // The calling thread is held before its first piece until the other thread, done with its
    // own, has taken the back half of it: three pieces (or more, when the first thread takes a
    // part back), joined, the same run as one pass.
    const QByteArray nmea = simulatedNmea(4);
    QVERIFY(nmea.size() > 400'000);
    const Result<RecordedRun> ref = onePass(nmea);
    QVERIFY(ref);
    std::promise<void> stolen;
    std::future<void> took = stolen.get_future();
    std::atomic<int> steals{0};
    BufferDecodeOptions o;
    o.threads = 2;
    o.minPieceBytes = 16 * 1024;
    o.cutSearchBytes = 8 * 1024;
    // At most 20 s: a thread that did not steal fails the test below, it does not hang it.
    o.beforeFirstPiece = [&] { (void)took.wait_for(std::chrono::seconds(20)); };
    o.afterSteal = [&] {
        if (steals++ == 0)
            stolen.set_value();
    };
    BufferDecodeStats stats;
    const Result<RecordedRun> par = StreamDecoder::decodeBuffer(
        [] { return std::make_unique<MixedStreamDecoder>(); }, nmea, {}, o, &stats);
    QVERIFY(steals.load() >= 1);
    QCOMPARE(stats.stolen, steals.load());
    QCOMPARE(stats.pieces, 2 + stats.stolen);
    QVERIFY(stats.joined);
    QString d = difference(ref, par);
    QVERIFY2(d.isEmpty(), qPrintable(d));
    QCOMPARE(par->pedalEvents.size(), std::size_t(4));
}

void TstParallelDecode::everySharedCapture()
{
    QStringList paths;
    for (const char *sub : {"gpsd", "novatel", "pyubx2", "vbo"}) {
        const QString dir = brakelab::test::sharedTestData(QString::fromLatin1(sub));
        if (dir.isEmpty())
            continue;
        for (const QString &name : QDir(dir).entryList(QDir::Files, QDir::Name))
            if (!name.startsWith(QStringLiteral("LICENSE")) && !name.endsWith(QStringLiteral(".md"))
                && !name.endsWith(QStringLiteral(".chk")))
                paths << QDir(dir).filePath(name);
    }
    if (paths.isEmpty())
        QSKIP("shared test data not found (set BRAKELAB_SHARED_DIR); skipped");
    int joined = 0, cut = 0;
    for (const QString &path : paths) {
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray data = f.readAll();
        // Tiny pieces, so that even the short captures are cut several times.
        BufferDecodeStats stats;
        const Result<RecordedRun> par = inPieces(data, 4, 256, 4096, &stats);
        const QString d = difference(onePass(data), par);
        QVERIFY2(d.isEmpty(), qPrintable(QFileInfo(path).fileName() + QStringLiteral(": ") + d));
        cut += stats.pieces > 1 ? 1 : 0;
        joined += stats.joined ? 1 : 0;
    }
    qInfo("%lld captures, %d cut into pieces, %d of them joined", qlonglong(paths.size()), cut, joined);
    QVERIFY(cut > 10);
    QVERIFY(joined > 5);
}

void TstParallelDecode::longLogSameOnAllCores()
{
    // A log long enough (> 8 MB, > 100 000 epochs) for readLogData's pieces, the parallel ENU
    // conversion and the analysis' parallel channel filtering; one thread is the reference.
    const QByteArray nmea = simulatedNmea(130);
    QVERIFY(nmea.size() > 16 * 1024 * 1024);
    TestConditions cond;
    cond.preset = LimitTable::builtin().find(QStringLiteral("passenger-unladen"));
    auto evaluate = [&](const char *threads, Result<RecordedRun> &run) {
        qputenv("BRAKELAB_THREADS", threads);
        run = readLogData(nmea, QStringLiteral("long.nmea"));
        Result<LogAnalysis> a = run ? analyzeLog(*run, cond) : Result<LogAnalysis>(run.error());
        qunsetenv("BRAKELAB_THREADS");
        return a;
    };
    Result<RecordedRun> one = Error{}, all = Error{};
    const Result<LogAnalysis> a1 = evaluate("1", one);
    const Result<LogAnalysis> a4 = evaluate("4", all);
    QVERIFY(one && all);
    QVERIFY(one->epochs.size() > 100'000);
    QString d = difference(one, all);
    QVERIFY2(d.isEmpty(), qPrintable(d));
    // readLogData feeds 4 MB slices; one feed of the whole buffer must give the same.
    d = difference(onePass(nmea), one);
    QVERIFY2(d.isEmpty(), qPrintable(d));
    QVERIFY(a1 && a4);
    QCOMPARE(a1->runs.size(), std::size_t(130));
    QCOMPARE(a4->runs.size(), a1->runs.size());
    for (std::size_t i = 0; i < a1->runs.size(); ++i) {
        const BrakeRunResult &x = a1->runs[i], &y = a4->runs[i];
        QVERIFY(x.valid);
        QCOMPARE(y.valid, x.valid);
        QVERIFY(same(x.vA0Mps, y.vA0Mps) && same(x.brakingDistanceM, y.brakingDistanceM)
                && same(x.mfddMps2, y.mfddMps2) && same(x.coordinationTimeS, y.coordinationTimeS)
                && same(x.correctedDistanceM, y.correctedDistanceM) && same(x.yawDeg, y.yawDeg)
                && same(x.stopOffsetM, y.stopOffsetM) && same(x.laneDepartureM, y.laneDepartureM)
                && x.epochE0 == y.epochE0);
    }
}

QTEST_GUILESS_MAIN(TstParallelDecode)
#include "tst_parallel_decode.moc"
