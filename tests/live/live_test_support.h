// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Helpers of the live tests (header only): socat pseudo-terminal pairs, a paced in-process
// writer, the per-epoch cut of a simulated stream, JSON comparison with a tolerance.

#include "core/model/recorded_run.h"
#include "core/sim/sim_writers.h"

#include <QCoreApplication>
#include <QCryptographicHash>
#include <QDeadlineTimer>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonObject>
#include <QProcess>
#include <QSerialPort>
#include <QStandardPaths>
#include <QThread>
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

namespace brakelab::test {

/// Spins the event loop until pred() or the timeout; returns pred().
inline bool waitFor(const std::function<bool()> &pred, int timeoutMs)
{
    const QDeadlineTimer deadline(timeoutMs);
    while (!pred()) {
        if (deadline.hasExpired())
            return false;
        QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
        QThread::msleep(2);
    }
    return true;
}

inline QString socatPath()
{
    return QStandardPaths::findExecutable(QStringLiteral("socat"));
}

/// `socat pty,raw,echo=0,link=DIR/a pty,raw,echo=0,link=DIR/b`: two linked pseudo-terminals.
class PtyPair
{
public:
    explicit PtyPair(const QString &dir)
        : m_dir(dir)
    {
    }
    ~PtyPair() { stop(); }

    QString a() const { return QDir(m_dir).filePath(QStringLiteral("a")); }
    QString b() const { return QDir(m_dir).filePath(QStringLiteral("b")); }

    bool start()
    {
        stop();
        QFile::remove(a());
        QFile::remove(b());
        m_proc = new QProcess;
        m_proc->setStandardOutputFile(QProcess::nullDevice());
        m_proc->setStandardErrorFile(QProcess::nullDevice());
        m_proc->start(socatPath(),
            { QStringLiteral("-d"), QStringLiteral("-d"),
                QStringLiteral("pty,raw,echo=0,link=%1").arg(a()),
                QStringLiteral("pty,raw,echo=0,link=%1").arg(b()) });
        if (!m_proc->waitForStarted(5000))
            return false;
        return waitFor([this] { return QFileInfo::exists(a()) && QFileInfo::exists(b()); }, 5000);
    }

    /// Kills socat: both pseudo-terminals go away, as a pulled cable.
    void stop()
    {
        if (!m_proc)
            return;
        m_proc->kill();
        m_proc->waitForFinished(5000);
        delete m_proc;
        m_proc = nullptr;
    }

private:
    QString m_dir;
    QProcess *m_proc = nullptr;
};

/// Lengths of the per-epoch chunks of `bytes` = writer(run): epoch i's messages and the events
/// that follow it (the same cut as `simulate --serial`).
inline std::vector<qsizetype> epochChunks(const core::RecordedRun &run,
    QByteArray (*writer)(const core::RecordedRun &, const core::sim::WriterOptions &))
{
    std::vector<core::EventMark> events = run.pedalEvents;
    std::sort(events.begin(), events.end(),
        [](const core::EventMark &x, const core::EventMark &y) { return x.timeS < y.timeS; });
    std::vector<qsizetype> out;
    core::RecordedRun one;
    one.origin = run.origin;
    one.absoluteTime = run.absoluteTime;
    std::size_t next = 0;
    for (std::size_t i = 0; i < run.epochs.size(); ++i) {
        one.epochs.assign(1, run.epochs[i]);
        one.pedalEvents.clear();
        const double until = i + 1 < run.epochs.size() ? run.epochs[i + 1].timeS : INFINITY;
        while (next < events.size() && (events[next].timeS < until || i + 1 == run.epochs.size()))
            one.pedalEvents.push_back(events[next++]);
        out.push_back(writer(one, {}).size());
    }
    return out;
}

inline QByteArray sha256(const QByteArray &data)
{
    return QCryptographicHash::hash(data, QCryptographicHash::Sha256).toHex();
}

inline QByteArray fileSha256(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    QCryptographicHash h(QCryptographicHash::Sha256);
    h.addData(&f);
    return h.result().toHex();
}

inline QByteArray readAll(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

/// Compares two JSON values: strings, bools, nulls and integers exactly, other numbers within
/// `tol` (absolute, or relative for large values). Differences are appended to `diffs`; the
/// largest numeric difference goes to maxDiff. A run's `uncertainty` is compared by method and
/// by each figure's U within a factor 1.5: a run evaluated live knows the receiver noise of the
/// runs recorded so far, `analyze` of the whole log pools all of them (docs/uncertainty.md U3).
inline void compareJson(const QJsonValue &x, const QJsonValue &y, const QString &path, double tol,
    QStringList &diffs, double &maxDiff)
{
    if (x.type() != y.type()) {
        diffs << QStringLiteral("%1: type differs").arg(path);
        return;
    }
    if (path.endsWith(QLatin1String("/uncertainty")) && x.isObject()) {
        const QJsonObject a = x.toObject(), b = y.toObject();
        if (a.value(QLatin1String("method")) != b.value(QLatin1String("method")))
            diffs << QStringLiteral("%1: method differs").arg(path);
        const QJsonObject fa = a.value(QLatin1String("figures")).toObject(),
                          fb = b.value(QLatin1String("figures")).toObject();
        if (fa.keys() != fb.keys())
            diffs << QStringLiteral("%1: figures differ").arg(path);
        for (const QString &k : fa.keys()) {
            const QJsonValue ua = fa.value(k)[QLatin1String("U")], ub = fb.value(k)[QLatin1String("U")];
            if (ua.isNull() != ub.isNull()) {
                diffs << QStringLiteral("%1/%2: U given in one only").arg(path, k);
            } else if (!ua.isNull()) {
                const double r = ua.toDouble() / std::max(ub.toDouble(), 1e-12);
                if (r < 1.0 / 1.5 || r > 1.5)
                    diffs << QStringLiteral("%1/%2/U: %3 vs %4").arg(path, k).arg(ua.toDouble()).arg(ub.toDouble());
            }
        }
        return;
    }
    if (x.isObject()) {
        const QJsonObject a = x.toObject(), b = y.toObject();
        if (a.keys() != b.keys())
            diffs << QStringLiteral("%1: keys differ").arg(path);
        for (const QString &k : a.keys())
            compareJson(a.value(k), b.value(k), path + u'/' + k, tol, diffs, maxDiff);
    } else if (x.isArray()) {
        const QJsonArray a = x.toArray(), b = y.toArray();
        if (a.size() != b.size()) {
            diffs << QStringLiteral("%1: length differs").arg(path);
            return;
        }
        for (qsizetype i = 0; i < a.size(); ++i)
            compareJson(a[i], b[i], QStringLiteral("%1[%2]").arg(path).arg(i), tol, diffs, maxDiff);
    } else if (x.isDouble()) {
        const double a = x.toDouble(), b = y.toDouble();
        const double d = std::abs(a - b);
        const bool integral = a == std::floor(a) && b == std::floor(b) && std::abs(a) < 1e9;
        if (integral && a != b && path.contains(QLatin1String("epochs")))
            diffs << QStringLiteral("%1: %2 != %3").arg(path).arg(a).arg(b);
        maxDiff = std::max(maxDiff, d / std::max(1.0, std::abs(a)));
        if (d > tol * std::max(1.0, std::abs(a)))
            diffs << QStringLiteral("%1: %2 vs %3").arg(path).arg(a, 0, 'g', 17).arg(b, 0, 'g', 17);
    } else if (x != y) {
        diffs << QStringLiteral("%1: %2 vs %3")
                     .arg(path, x.toVariant().toString(), y.toVariant().toString());
    }
}

/// VmRSS of this process, kB.
inline qint64 rssKb(qint64 pid = -1)
{
    QFile f(
        pid < 0 ? QStringLiteral("/proc/self/status") : QStringLiteral("/proc/%1/status").arg(pid));
    if (!f.open(QIODevice::ReadOnly))
        return -1;
    for (const QByteArray &line : f.readAll().split('\n'))
        if (line.startsWith("VmRSS:"))
            return line.mid(6).trimmed().split(' ').first().toLongLong();
    return -1;
}

} // namespace brakelab::test

#define BRAKELAB_REQUIRE_SOCAT()                                                                   \
    if (brakelab::test::socatPath().isEmpty())                                                     \
        QSKIP("socat not found: the pseudo-terminal tests need it (apt-get install socat); "       \
              "skipped");
