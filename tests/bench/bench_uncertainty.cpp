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
    for (int pass = 0; pass < 2; ++pass) {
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
        }
        std::printf("one-hour log (%zu runs), read + decode + analyse: %.3f s without uncertainty, "
                    "%.3f s with GUM (%.2fx)\n",
                    runs, total[0], total[1], total[1] / total[0]);
    }
    return 0;
}
