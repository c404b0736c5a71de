// SPDX-License-Identifier: GPL-3.0-or-later
// Each decoder's throughput next to the NMEA decoder's in the same run: one simulated session
// (100 Hz, 60 braking runs) written by the simulator in every format it writes, and the real VBOX
// recordings of ../shared/testdata/real (.vbo, .vbb) when present. Every file is read as the
// application reads it (readLogData, format detected from the content, decoded on
// workerThreads() cores; BRAKELAB_THREADS=1 for one core), seven passes interleaved across the
// formats, median of each. MB/s depends on how many bytes a format spends per epoch, so the
// epochs per second and their ratio to NMEA's are printed too.
//   build/bench/bench_formats [PASSES]
#include "core/formats/log_reader.h"
#include "core/parallel.h"
#include "core/sim/braking_simulator.h"
#include "core/sim/sim_writers.h"
#include "tests/bench/one_hour_log.h"

#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>

#include <algorithm>
#include <cstdio>
#include <vector>

using namespace brakelab::core;

namespace {

struct Sample {
    QString name;
    QByteArray bytes;
    std::size_t epochs = 0;
    std::vector<double> seconds;
};

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

QString sharedReal(const char *file)
{
    // The build tree is <repo>/build; the captures are in <repo>/../shared (tests' convention).
    QDir d(QCoreApplication::applicationDirPath());
    for (int up = 0; up < 5; ++up) {
        const QString p = d.absoluteFilePath(QStringLiteral("../shared/testdata/real/") + QLatin1String(file));
        if (QFile::exists(p))
            return p;
        if (!d.cdUp())
            break;
    }
    return {};
}

} // namespace

int main(int argc, char *argv[])
{
    QCoreApplication app(argc, argv);
    const int passes = argc > 1 ? std::max(1, atoi(argv[1])) : 7;

    sim::SimConfig cfg = brakelab::bench::oneHourLog();
    cfg.runs = 60;
    const sim::SimulatedSession s = sim::simulate(cfg);
    std::vector<Sample> samples;
    const auto add = [&](const QString &name, QByteArray bytes) {
        Sample x;
        x.name = name;
        x.bytes = std::move(bytes);
        samples.push_back(std::move(x));
    };
    add(QStringLiteral("nmea"), sim::writeNmea(s.run));
    add(QStringLiteral("novatel ascii"), sim::writeNovatelAscii(s.run));
    add(QStringLiteral("ubx"), sim::writeUbx(s.run));
    add(QStringLiteral("sbf"), sim::writeSbf(s.run));
    add(QStringLiteral("unicore binary"), sim::writeUnicore(s.run));
    for (const char *real : {"racelogic-brakestop-100hz.vbo", "racelogic-brakestop-100hz.vbb",
                             "vbox-hd2-racecar-25hz.vbo"}) {
        const QString p = sharedReal(real);
        QFile f(p);
        if (p.isEmpty() || !f.open(QIODevice::ReadOnly)) {
            std::printf("%s: not found (../shared/testdata/real), skipped\n", real);
            continue;
        }
        add(QString::fromLatin1(real), f.readAll());
    }

    for (int pass = 0; pass < passes; ++pass)
        for (Sample &x : samples) {
            QElapsedTimer t;
            t.start();
            const Result<RecordedRun> r = formats::readLogData(x.bytes, x.name);
            const double sec = double(t.nsecsElapsed()) * 1e-9;
            if (!r) {
                std::printf("%s: %s\n", qPrintable(x.name), qPrintable(r.error().toString()));
                return 1;
            }
            x.epochs = r->epochs.size();
            x.seconds.push_back(sec);
        }

    std::printf("%d threads, %d passes, medians; simulated session: %d runs at %.0f Hz\n",
                workerThreads(), passes, cfg.runs, cfg.rateHz);
    std::printf("%-32s %9s %9s %8s %9s %12s %10s\n", "format", "MB", "epochs", "ms", "MB/s",
                "Mepochs/s", "vs NMEA");
    const double nmeaRate = double(samples.front().epochs) / median(samples.front().seconds);
    const double nmeaMbs = double(samples.front().bytes.size()) / 1e6 / median(samples.front().seconds);
    for (const Sample &x : samples) {
        const double sec = median(x.seconds);
        const double mb = double(x.bytes.size()) / 1e6;
        const double rate = double(x.epochs) / sec;
        std::printf("%-32s %9.2f %9zu %8.1f %9.0f %12.2f %5.2fx/%4.2fx\n", qPrintable(x.name), mb,
                    x.epochs, sec * 1e3, mb / sec, rate / 1e6, rate / nmeaRate,
                    mb / sec / nmeaMbs);
    }
    std::printf("(vs NMEA: epochs per second / MB per second, each against the NMEA decoder's)\n");
    return 0;
}
