// SPDX-License-Identifier: GPL-3.0-or-later
// End-to-end throughput on a 1-hour 100 Hz NMEA (+#MARK1TIMEA) log with ~500 braking runs, made
// by the simulator: decode, segment and analyse every run. Goals: decode >= 500 MB/s, the whole
// file <= 0.5 s, peak memory <= 3x the file size. Debian's gpsdecode (gpsd-clients) decodes the
// same file in the same run as the peer, when installed.
//   build/bench/bench_decode [FILE]      (FILE is made if missing; default /tmp/brakelab-1h.nmea)
#include "core/analysis/brake_analysis.h"
#include "core/formats/log_reader.h"
#include "core/formats/stream_decoder.h"
#include "core/parallel.h"
#include "core/sim/braking_simulator.h"
#include "tests/bench/one_hour_log.h"
#include "core/sim/sim_writers.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QStandardPaths>

#include <cstdio>
#include <ctime>

using namespace brakelab::core;

namespace {

long rssKb(const char *field)
{
    QFile f(QStringLiteral("/proc/self/status"));
    if (!f.open(QIODevice::ReadOnly))
        return -1;
    for (const QByteArray &line : f.readAll().split('\n'))
        if (line.startsWith(field))
            return line.mid(int(qstrlen(field))).trimmed().split(' ').first().toLong();
    return -1;
}

/// CPU time of this thread, s: robust against other load on the machine (wall time is printed
/// too).
double cpuS()
{
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

} // namespace

int main(int argc, char *argv[])
{
    QCoreApplication app(argc, argv);
    QStringList args = app.arguments().mid(1);
    const bool decodeOnly = args.removeAll(QStringLiteral("--decode-only")) > 0; // for profiling
    const QString path = !args.isEmpty() ? args.first() : QStringLiteral("/tmp/brakelab-1h.nmea");
    if (!QFile::exists(path)) {
        std::printf("making %s ...\n", qPrintable(path));
        const sim::SimConfig cfg = brakelab::bench::oneHourLog();
        const sim::SimulatedSession s = sim::simulate(cfg);
        QFile f(path);
        if (!f.open(QIODevice::WriteOnly) || f.write(sim::writeNmea(s.run)) < 0)
            return 1;
    }
    const long rssBefore = rssKb("VmRSS:");
    TestConditions cond;
    cond.preset = LimitTable::builtin().find(QStringLiteral("passenger-unladen"));
    cond.vehicleLengthM = 4.6;
    cond.vehicleWidthM = 1.8;
    using formats::StreamDecoder;
    const StreamDecoder::Factory mixed = [] { return std::make_unique<formats::MixedStreamDecoder>(); };

    if (decodeOnly) { // for callgrind: one thread unless BRAKELAB_THREADS says otherwise
        QFile f(path);
        if (!f.open(QIODevice::ReadOnly))
            return 1;
        const QByteArray bytes = f.readAll();
        const double cpu0 = cpuS();
        formats::BufferDecodeOptions one;
        one.threads = qEnvironmentVariableIsSet("BRAKELAB_THREADS") ? workerThreads() : 1;
        const Result<RecordedRun> run = StreamDecoder::decodeBuffer(mixed, bytes, {}, one);
        std::printf("decode CPU %.3f s, %zu epochs\n", cpuS() - cpu0, run ? run->epochs.size() : 0);
        return run ? 0 : 1;
    }

    // 1. End to end as the application and the CLI do it: the file mapped, decoded on all
    //    cores, every run segmented and evaluated.
    QElapsedTimer total;
    total.start();
    const Result<RecordedRun> run = formats::readLogFile(path);
    const double readDecodeS = double(total.nsecsElapsed()) * 1e-9;
    if (!run) {
        std::printf("decode failed: %s\n", qPrintable(run.error().toString()));
        return 1;
    }
    QElapsedTimer t;
    t.start();
    const Result<LogAnalysis> a = analyzeLog(*run, cond);
    const double analyseS = double(t.nsecsElapsed()) * 1e-9;
    const double totalS = double(total.nsecsElapsed()) * 1e-9;
    const long peak = rssKb("VmHWM:");

    if (!a) {
        std::printf("analysis failed: %s\n", qPrintable(a.error().toString()));
        return 1;
    }
    const double mb = double(QFileInfo(path).size()) / 1e6;
    int valid = 0;
    for (const BrakeRunResult &r : a->runs)
        valid += r.valid ? 1 : 0;
    std::printf("file %.1f MB, %zu epochs, %zu pedal events, %zu runs (%d valid); %d threads\n", mb,
                run->epochs.size(), run->pedalEvents.size(), a->runs.size(), valid, workerThreads());
    std::printf("end to end: read+decode %.3f s, segment+analyse %.3f s, total %.3f s\n",
                readDecodeS, analyseS, totalS);
    std::printf("peak RSS %.0f MB (%.2f x file; %.0f MB before reading)\n", double(peak) / 1024,
                double(peak) / 1024 / mb, double(rssBefore) / 1024);

    // 2. Decode alone from memory, one thread against all, best of three each.
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return 1;
    const QByteArray bytes = f.readAll();
    double oneS = 0;
    for (const int threads : {1, workerThreads()}) {
        double best = 1e9, bestCpu = 0;
        formats::BufferDecodeStats stats;
        for (int rep = 0; rep < 3; ++rep) {
            formats::BufferDecodeOptions o;
            o.threads = threads;
            t.restart();
            const double cpu0 = cpuS();
            const Result<RecordedRun> r = StreamDecoder::decodeBuffer(mixed, bytes, {}, o, &stats);
            const double s = double(t.nsecsElapsed()) * 1e-9;
            if (!r || r->epochs.size() != run->epochs.size()) {
                std::printf("decode with %d threads differs\n", threads);
                return 1;
            }
            if (s < best) {
                best = s;
                bestCpu = cpuS() - cpu0;
            }
        }
        if (threads == 1)
            oneS = best;
        std::printf("decode, %d thread%s: %.3f s = %.0f MB/s (calling thread CPU %.3f s; %d "
                    "piece%s%s)%s\n",
                    threads, threads == 1 ? "" : "s", best, mb / best, bestCpu, stats.pieces,
                    stats.pieces == 1 ? "" : "s", stats.pieces > 1 ? (stats.joined ? ", joined" : ", redone in one pass") : "",
                    threads == 1 ? "" : qPrintable(QStringLiteral("; %1x one thread").arg(oneS / best, 0, 'f', 2)));
        if (threads == workerThreads())
            break;
    }
    const double decodeS = oneS;
    const QString gpsdecode = QStandardPaths::findExecutable(QStringLiteral("gpsdecode"));
    if (!gpsdecode.isEmpty()) {
        QProcess p;
        p.setStandardInputFile(path);
        p.setStandardOutputFile(QProcess::nullDevice());
        t.restart();
        p.start(gpsdecode, {});
        p.waitForFinished(-1);
        const double gS = double(t.nsecsElapsed()) * 1e-9;
        std::printf("peer: gpsdecode %.2f s = %.1f MB/s; BrakeLab decode on one thread is %.0fx "
                    "faster\n", gS, mb / gS, gS / decodeS);
    } else {
        std::printf("peer: gpsdecode not installed (Debian package gpsd-clients)\n");
    }
    return 0;
}
