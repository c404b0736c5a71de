// SPDX-License-Identifier: GPL-3.0-or-later
// brakelab-cli as the operator runs it, against Debian's gpsdecode (gpsd-clients) on the same
// one-hour 100 Hz log: `brakelab-cli analyze --json FILE` with the default uncertainty (GUM),
// the same with `--uncertainty none`, and `gpsdecode -j < FILE`, each output to /dev/null, as
// child processes interleaved pass by pass; medians of wall time and of the child's CPU time
// (user + system, from wait4: robust against the rest of the machine), and their ratios.
// Each pass: gpsdecode, one untimed `--uncertainty none` (the first process after a pause of
// some seconds pays for memory the virtual machine's host took back: 0.3-0.4 s of system time
// on the VM of docs/benchmarks.md, in either mode), then the two modes in alternating order, so
// that neither is always the one after gpsdecode. The first run's own time is printed apart.
// Then the process' fixed cost: `brakelab-cli --version` and analyze --json of a one-run log.
//   build/bench/bench_cli [PASSES] [FILE]  (default 7 passes, /tmp/brakelab-1h.nmea; FILE is
//                                           made if missing, as bench_decode makes it)
#include "core/sim/braking_simulator.h"
#include "core/sim/sim_writers.h"
#include "tests/bench/one_hour_log.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QStandardPaths>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

extern char **environ;

namespace {

struct Timing {
    double wall = 0; ///< s
    double cpu = 0;  ///< user + system of the child, s
};

double now()
{
    timespec ts{};
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

/// Runs argv with stdin from `input` (or /dev/null) and stdout and stderr to /dev/null.
bool run(const std::vector<std::string> &argv, const char *input, Timing &t)
{
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 0, input ? input : "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
    std::vector<char *> args;
    for (const std::string &a : argv)
        args.push_back(const_cast<char *>(a.c_str()));
    args.push_back(nullptr);
    const double t0 = now();
    pid_t pid = 0;
    const int rc = posix_spawn(&pid, args[0], &fa, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0)
        return false;
    int status = 0;
    rusage ru{};
    if (wait4(pid, &status, 0, &ru) != pid)
        return false;
    t.wall = now() - t0;
    t.cpu = double(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec)
        + 1e-6 * double(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
    return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

double median(std::vector<double> v)
{
    if (v.empty())
        return 0;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

} // namespace

int main(int argc, char *argv[])
{
    QCoreApplication app(argc, argv);
    const QStringList args = app.arguments().mid(1);
    const int passes = !args.isEmpty() ? std::max(1, args[0].toInt()) : 7;
    const QString path = args.size() > 1 ? args[1] : QStringLiteral("/tmp/brakelab-1h.nmea");
    if (!QFile::exists(path)) {
        std::printf("making %s ...\n", qPrintable(path));
        const brakelab::core::sim::SimulatedSession s =
            brakelab::core::sim::simulate(brakelab::bench::oneHourLog());
        QFile f(path);
        if (!f.open(QIODevice::WriteOnly) || f.write(brakelab::core::sim::writeNmea(s.run)) <= 0)
            return 1;
    }
    const std::string cli =
        (QCoreApplication::applicationDirPath() + QStringLiteral("/../app/brakelab-cli"))
            .toStdString();
    const std::string file = path.toStdString();
    const QString peer = QStandardPaths::findExecutable(QStringLiteral("gpsdecode"));
    if (peer.isEmpty())
        std::printf("gpsdecode not installed (Debian gpsd-clients): no peer\n");

    // Warm the page cache and the binaries once.
    Timing t;
    if (!run({cli, "analyze", "--json", "--uncertainty", "none", file}, nullptr, t)) {
        std::printf("%s analyze failed\n", cli.c_str());
        return 1;
    }
    const std::vector<std::string> gum{cli, "analyze", "--json", file},
        none{cli, "analyze", "--json", "--uncertainty", "none", file};
    std::vector<double> wall[3], cpu[3], firstWall, firstCpu;
    std::vector<double> pairGum, pairNone, pairRatio; // per pass: gpsdecode / each, GUM / none
    for (int pass = 0; pass < passes; ++pass) {
        Timing g, n, d, first;
        if (!peer.isEmpty()) {
            if (!run({peer.toStdString(), "-j"}, file.c_str(), d))
                return 1;
            wall[2].push_back(d.wall);
            cpu[2].push_back(d.cpu);
        }
        // The first after the pause, untimed in the ratios; then GUM first on even passes.
        if (!run(none, nullptr, first))
            return 1;
        firstWall.push_back(first.wall);
        firstCpu.push_back(first.cpu);
        const bool gumFirst = pass % 2 == 0;
        if (!run(gumFirst ? gum : none, nullptr, gumFirst ? g : n)
            || !run(gumFirst ? none : gum, nullptr, gumFirst ? n : g))
            return 1;
        wall[0].push_back(g.wall);
        cpu[0].push_back(g.cpu);
        wall[1].push_back(n.wall);
        cpu[1].push_back(n.cpu);
        pairRatio.push_back(g.wall / n.wall);
        if (!peer.isEmpty()) {
            pairGum.push_back(d.wall / g.wall);
            pairNone.push_back(d.wall / n.wall);
        }
        std::printf("pass %d: first after the pause %.3f s (CPU %.3f s); analyze --json %.3f s "
                    "(CPU %.3f s), --uncertainty none %.3f s (CPU %.3f s)%s",
                    pass + 1, first.wall, first.cpu, g.wall, g.cpu, n.wall, n.cpu,
                    gumFirst ? "" : " (none first)");
        if (!peer.isEmpty())
            std::printf(", gpsdecode -j %.3f s (CPU %.3f s): %.1fx", d.wall, d.cpu,
                        d.wall / g.wall);
        std::printf("\n");
    }
    const double mg = median(wall[0]), mn = median(wall[1]);
    std::printf("medians of %d passes: analyze --json %.3f s wall / %.3f s CPU; --uncertainty "
                "none %.3f s / %.3f s; GUM / none %.2fx wall, %.2fx CPU (median of the passes' "
                "own ratios %.2fx)\n",
                passes, mg, median(cpu[0]), mn, median(cpu[1]), mg / mn,
                median(cpu[0]) / median(cpu[1]), median(pairRatio));
    std::printf("the first run after the pause (--uncertainty none): %.3f s wall / %.3f s CPU, "
                "%.2fx the same command's median after it\n",
                median(firstWall), median(firstCpu), median(firstWall) / mn);
    if (!peer.isEmpty()) {
        const double md = median(wall[2]);
        std::printf("gpsdecode -j %.3f s wall / %.3f s CPU: analyze --json %.1fx faster by the "
                    "medians (%.1fx by CPU; median of the passes' own ratios %.1fx), "
                    "--uncertainty none %.1fx (%.1fx by CPU)\n",
                    md, median(cpu[2]), md / mg, median(cpu[2]) / median(cpu[0]),
                    median(pairGum), md / mn, median(cpu[2]) / median(cpu[1]));
    }

    // The fixed cost of a process: no log at all, and a one-run log.
    const QString tiny = QDir::tempPath() + QStringLiteral("/brakelab-bench-cli-one-run.nmea");
    {
        brakelab::core::sim::SimConfig cfg;
        cfg.runs = 1;
        QFile f(tiny);
        if (!f.open(QIODevice::WriteOnly)
            || f.write(brakelab::core::sim::writeNmea(brakelab::core::sim::simulate(cfg).run)) <= 0)
            return 1;
    }
    std::vector<double> version, small, smallCpu;
    for (int i = 0; i < 9; ++i) {
        Timing v, s;
        if (!run({cli, "--version"}, nullptr, v)
            || !run({cli, "analyze", "--json", tiny.toStdString()}, nullptr, s))
            return 1;
        version.push_back(v.wall);
        small.push_back(s.wall);
        smallCpu.push_back(s.cpu);
    }
    std::printf("fixed cost, medians of 9: brakelab-cli --version %.1f ms; analyze --json of a "
                "one-run log (%lld bytes) %.1f ms wall, %.1f ms CPU\n",
                1e3 * median(version), qlonglong(QFile(tiny).size()), 1e3 * median(small),
                1e3 * median(smallCpu));
    QFile::remove(tiny);
    return 0;
}
