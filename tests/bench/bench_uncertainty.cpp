// SPDX-License-Identifier: GPL-3.0-or-later
// Speed of the measurement uncertainty (docs/uncertainty.md, docs/benchmarks.md). Goals: GUM on
// one 100 Hz run <= 5 ms; Monte Carlo with 10 000 trials <= 2 s on one core; `analyze` of the
// one-hour log of bench_decode with the default (GUM) within 1.5x of its time without.
//   build/bench/bench_uncertainty [ONE-HOUR-LOG]   (default /tmp/brakelab-1h.nmea, made if missing)
#include "core/analysis/brake_analysis.h"
#include "core/formats/log_reader.h"
#include "core/sim/braking_simulator.h"
#include "core/sim/sim_writers.h"
#include "tests/bench/one_hour_log.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>

#include <algorithm>
#include <vector>

#include <cstdio>
#include <ctime>

using namespace brakelab::core;

namespace {

double cpuS()
{
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

struct Timing {
    double wall = 0, cpu = 0;
};

template<class Fn>
Timing timed(Fn &&fn)
{
    QElapsedTimer t;
    const double c0 = cpuS();
    t.start();
    fn();
    return {double(t.nsecsElapsed()) * 1e-9, cpuS() - c0};
}

} // namespace

int main(int argc, char *argv[])
{
    QCoreApplication app(argc, argv);
    const QStringList args = app.arguments().mid(1);

    // One run at 100 Hz (the simulator's defaults, 50 km/h).
    sim::SimConfig cfg;
    cfg.rateHz = 100;
    cfg.runs = 1;
    cfg.seed = 3;
    const RecordedRun run = sim::simulate(cfg).run;
    TestConditions cond;
    cond.preset = LimitTable::builtin().find(QStringLiteral("passenger-unladen"));
    cond.vehicleLengthM = 4.6;
    cond.vehicleWidthM = 1.8;
    constexpr int kRepeat = 200;
    Timing none = timed([&] {
        for (int i = 0; i < kRepeat; ++i)
            (void)analyzeLog(run, cond);
    });
    cond.uncertainty.method = UncertaintyMethod::Gum;
    Timing gum = timed([&] {
        for (int i = 0; i < kRepeat; ++i)
            (void)analyzeLog(run, cond);
    });
    std::printf("one 100 Hz run (%zu epochs): evaluation %.3f ms, with GUM %.3f ms, GUM itself "
                "%.3f ms (CPU, mean of %d)\n",
                run.epochs.size(), 1e3 * none.cpu / kRepeat, 1e3 * gum.cpu / kRepeat,
                1e3 * (gum.cpu - none.cpu) / kRepeat, kRepeat);

    cond.uncertainty.method = UncertaintyMethod::MonteCarlo;
    cond.uncertainty.trials = 10000;
    qputenv("BRAKELAB_THREADS", "1");
    Timing mc1 = timed([&] { (void)analyzeLog(run, cond); });
    qunsetenv("BRAKELAB_THREADS");
    Timing mcAll = timed([&] { (void)analyzeLog(run, cond); });
    std::printf("Monte Carlo, 10 000 trials: %.2f s on one core; %.2f s wall on all cores (%.2f s "
                "CPU)\n",
                mc1.wall, mcAll.wall, mcAll.cpu);

    // The one-hour log: analyze as brakelab-cli does, with and without the default GUM.
    const QString path = !args.isEmpty() ? args.first() : QStringLiteral("/tmp/brakelab-1h.nmea");
    if (!QFile::exists(path)) {
        std::printf("making %s ...\n", qPrintable(path));
        const sim::SimulatedSession s = sim::simulate(brakelab::bench::oneHourLog());
        QFile f(path);
        if (!f.open(QIODevice::WriteOnly) || f.write(sim::writeNmea(s.run)) <= 0)
            return 1;
    }
    // The analysis alone on the decoded log: where the difference lies.
    if (Result<RecordedRun> log = formats::readLogFile(path, {})) {
        Timing t[2];
        for (int k = 0; k < 2; ++k) {
            TestConditions c = cond;
            c.uncertainty = UncertaintyOptions::none();
            if (k == 1)
                c.uncertainty.method = UncertaintyMethod::Gum;
            t[k] = timed([&] { (void)analyzeLog(*log, c); });
        }
        std::printf("one-hour log, analyse only: %.3f s wall / %.3f s CPU without uncertainty, "
                    "%.3f s wall / %.3f s CPU with GUM\n",
                    t[0].wall, t[0].cpu, t[1].wall, t[1].cpu);
    }
    // Five interleaved passes; the ratio of the best of each (the least disturbed by the rest of
    // the machine) besides every pass's own.
    double best[2] = {1e300, 1e300};
    for (int pass = 0; pass < 5; ++pass) {
        double total[2] = {0, 0};
        std::size_t runs = 0;
        for (int k = 0; k < 2; ++k) {
            TestConditions c = cond;
            c.uncertainty = UncertaintyOptions::none();
            if (k == 1)
                c.uncertainty.method = UncertaintyMethod::Gum;
            const Timing t = timed([&] {
                Result<RecordedRun> log = formats::readLogFile(path, {});
                if (!log)
                    return;
                Result<LogAnalysis> a = analyzeLog(*log, c);
                if (a)
                    runs = a->runs.size();
            });
            total[k] = t.wall;
            best[k] = std::min(best[k], t.wall);
        }
        std::printf("one-hour log (%zu runs), read + decode + analyse: %.3f s without uncertainty, "
                    "%.3f s with GUM (%.2fx)\n",
                    runs, total[0], total[1], total[1] / total[0]);
    }
    std::printf("best of five: %.3f s without uncertainty, %.3f s with GUM (%.2fx)\n", best[0],
                best[1], best[1] / best[0]);

    // The goal's own command: brakelab-cli analyze of the log (the build's, beside this bench),
    // five interleaved pairs, the text table on standard output as an operator gets it.
    const QString cli = QCoreApplication::applicationDirPath() + QStringLiteral("/../app/brakelab-cli");
    if (QFile::exists(cli)) {
        std::vector<double> times[2];
        for (int pass = 0; pass < 5; ++pass)
            for (int k = 0; k < 2; ++k) {
                QProcess p;
                p.setStandardOutputFile(QProcess::nullDevice());
                QElapsedTimer t;
                t.start();
                p.start(cli, {QStringLiteral("analyze"), path, QStringLiteral("--uncertainty"),
                              k == 0 ? QStringLiteral("none") : QStringLiteral("gum")});
                if (!p.waitForFinished(120000) || p.exitCode() != 0)
                    return 1;
                times[k].push_back(double(t.nsecsElapsed()) * 1e-9);
            }
        for (auto &v : times)
            std::sort(v.begin(), v.end());
        std::printf("brakelab-cli analyze, five pairs: best %.3f s without uncertainty, %.3f s with "
                    "GUM (%.2fx); median %.3f s, %.3f s (%.2fx)\n",
                    times[0][0], times[1][0], times[1][0] / times[0][0], times[0][2], times[1][2],
                    times[1][2] / times[0][2]);
    }
    return 0;
}
