// SPDX-License-Identifier: GPL-3.0-or-later
// The desktop application from process start to the window rendered with the first run of a log
// (`brakelab LOG --screenshot PNG --size 1366x768`, offscreen, a fresh configuration folder each
// time), for the one-hour 100 Hz log of bench_decode and for its first 86 s (the same log cut at
// a line boundary: same receiver, same sentences, 11 runs). Goal (issue 23): the one-hour log
// within 1.5 × the small log's time. The two are run as child processes in interleaved pairs
// (the order alternating from pair to pair) after one pair that warms the file cache; each pair,
// the medians and their ratio are printed, with the children's CPU time (user + sys).
//   build/bench/bench_ui_startup [--pairs N] [--app BRAKELAB] [LOG]
//     (default 5 pairs, this build's brakelab, /tmp/brakelab-1h.nmea; LOG is made if missing)
#include "core/sim/braking_simulator.h"
#include "core/sim/sim_writers.h"
#include "tests/bench/one_hour_log.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QTemporaryDir>

#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <vector>

using namespace brakelab;
using namespace brakelab::core;

namespace {

constexpr double kSmallLogS = 86.0;

/// Seconds of the day of an NMEA GGA sentence's time field, or -1.
double ggaSeconds(QByteArrayView line)
{
    if (!line.startsWith("$GNGGA,") && !line.startsWith("$GPGGA,"))
        return -1;
    const QByteArrayView t = line.sliced(7, std::min<qsizetype>(9, line.size() - 7));
    if (t.size() < 6)
        return -1;
    bool ok = false;
    const double hh = t.sliced(0, 2).toDouble(&ok);
    const double mm = t.sliced(2, 2).toDouble(&ok);
    const double ss = t.sliced(4).toDouble(&ok);
    return ok ? hh * 3600 + mm * 60 + ss : -1;
}

/// The lines of `big` before the first GGA kSmallLogS after the first one: the first 86 s.
bool cutSmallLog(const QString &big, const QString &small)
{
    QFile in(big), out(small);
    if (!in.open(QIODevice::ReadOnly) || !out.open(QIODevice::WriteOnly))
        return false;
    double t0 = -1;
    while (!in.atEnd()) {
        const QByteArray line = in.readLine();
        const double t = ggaSeconds(line);
        if (t >= 0 && t0 < 0)
            t0 = t;
        if (t >= 0 && t - t0 >= kSmallLogS - 1e-6)
            break;
        out.write(line);
    }
    return t0 >= 0;
}

double cpuOfChildrenS()
{
    rusage u{};
    getrusage(RUSAGE_CHILDREN, &u);
    return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec)
        + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

struct Run {
    double wallS = -1;
    double cpuS = -1;
};

QString g_app = QStringLiteral(BRAKELAB_APP);

/// One `brakelab LOG --screenshot`; wall and CPU time, or wallS < 0 on failure.
Run runApp(const QString &log)
{
    QTemporaryDir config, out;
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    env.insert(QStringLiteral("XDG_CONFIG_HOME"), config.path());
    env.insert(QStringLiteral("XDG_RUNTIME_DIR"), out.path()); // private (0700), as Qt wants
    p.setProcessEnvironment(env);
    p.setProcessChannelMode(QProcess::SeparateChannels); // its messages only when it fails
    const QString png = out.filePath(QStringLiteral("out.png"));
    const double cpu0 = cpuOfChildrenS();
    QElapsedTimer t;
    t.start();
    p.start(g_app,
            {log, QStringLiteral("--screenshot"), png, QStringLiteral("--size"),
             QStringLiteral("1366x768")});
    if (!p.waitForFinished(120000) || p.exitStatus() != QProcess::NormalExit || p.exitCode() != 0
        || !QFileInfo(png).size()) {
        std::fprintf(stderr, "brakelab %s failed (exit %d)\n%s\n", qPrintable(log), p.exitCode(),
                     p.readAllStandardError().constData());
        return {};
    }
    Run r;
    r.wallS = double(t.nsecsElapsed()) * 1e-9;
    r.cpuS = cpuOfChildrenS() - cpu0;
    return r;
}

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n == 0 ? 0.0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

} // namespace

int main(int argc, char *argv[])
{
    QCoreApplication app(argc, argv);
    QStringList args = app.arguments().mid(1);
    int pairs = 5;
    if (const qsizetype at = args.indexOf(QStringLiteral("--pairs")); at >= 0 && at + 1 < args.size()) {
        pairs = std::max(1, args[at + 1].toInt());
        args.remove(at, 2);
    }
    if (const qsizetype at = args.indexOf(QStringLiteral("--app")); at >= 0 && at + 1 < args.size()) {
        g_app = args[at + 1];
        args.remove(at, 2);
    }
    const QString big = !args.isEmpty() ? args.first() : QStringLiteral("/tmp/brakelab-1h.nmea");
    if (!QFile::exists(big)) {
        std::printf("making %s ...\n", qPrintable(big));
        const sim::SimulatedSession s = sim::simulate(brakelab::bench::oneHourLog());
        QFile f(big);
        if (!f.open(QIODevice::WriteOnly) || f.write(sim::writeNmea(s.run)) < 0)
            return 1;
    }
    QTemporaryDir dir;
    const QString small = dir.filePath(QStringLiteral("first-86s.nmea"));
    if (!cutSmallLog(big, small)) {
        std::fprintf(stderr, "no GGA sentence in %s\n", qPrintable(big));
        return 1;
    }
    std::printf("app %s\nlarge %s (%.1f MB), small: its first %.0f s (%.2f MB)\n", qPrintable(g_app),
                qPrintable(big), double(QFileInfo(big).size()) / 1e6, kSmallLogS,
                double(QFileInfo(small).size()) / 1e6);

    // Warm-up: both files in the page cache, the libraries and fonts loaded once.
    if (runApp(small).wallS < 0 || runApp(big).wallS < 0)
        return 1;
    std::vector<double> smallWall, bigWall, ratios, smallCpu, bigCpu;
    for (int i = 0; i < pairs; ++i) {
        Run s, b;
        if (i % 2 == 0) {
            s = runApp(small);
            b = runApp(big);
        } else {
            b = runApp(big);
            s = runApp(small);
        }
        if (s.wallS < 0 || b.wallS < 0)
            return 1;
        smallWall.push_back(s.wallS);
        bigWall.push_back(b.wallS);
        smallCpu.push_back(s.cpuS);
        bigCpu.push_back(b.cpuS);
        ratios.push_back(b.wallS / s.wallS);
        std::printf("pair %d (%s first): small %.3f s (cpu %.3f s)  one-hour %.3f s (cpu %.3f s)  "
                    "ratio %.2f\n",
                    i + 1, i % 2 == 0 ? "small" : "one-hour", s.wallS, s.cpuS, b.wallS, b.cpuS,
                    b.wallS / s.wallS);
        std::fflush(stdout);
    }
    const double ms = median(smallWall), mb = median(bigWall);
    std::printf("median: small %.3f s (cpu %.3f s), one-hour %.3f s (cpu %.3f s); ratio of the "
                "medians %.2f, median of the pair ratios %.2f (goal <= 1.5)\n",
                ms, median(smallCpu), mb, median(bigCpu), mb / ms, median(ratios));
    return 0;
}
