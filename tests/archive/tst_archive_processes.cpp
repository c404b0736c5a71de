// SPDX-License-Identifier: GPL-3.0-or-later
// The archive under other programs (docs/archive.md, "Guarantees"): a writer killed with SIGKILL
// at random moments of its saves leaves the archive as before or with the whole test; two
// writers at once keep one unbroken chain; a full and a read-only file system give a clear error
// and leave the archive intact. The writers are tests/archive/archive_writer, a program of its
// own, as the desktop application and brakelab-cli are.
#include "core/archive/archive.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRandomGenerator>
#include <QSet>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QThread>
#include <QtTest>

#include <algorithm>
#include <csignal>
#include <unistd.h>

using namespace brakelab::archive;

namespace {

const QString kWriter = QStringLiteral(BRAKELAB_ARCHIVE_WRITER);

QStringList outputLines(QProcess &p)
{
    QStringList out;
    for (const QByteArray &l : p.readAllStandardOutput().split('\n'))
        if (!l.isEmpty())
            out << QString::fromUtf8(l);
    return out;
}

// Reads the program's output into seen until it holds text (a whole line "ready\n", or the start
// of one, "begin "); waitForReadyRead returns as soon as output arrives, so the moment is exact.
bool waitForOutput(QProcess &p, const QByteArray &text, QByteArray &seen, int timeoutMs)
{
    QElapsedTimer t;
    t.start();
    while (!seen.contains(text)) {
        if (t.elapsed() > timeoutMs || p.state() == QProcess::NotRunning)
            return false;
        p.waitForReadyRead(50);
        seen += p.readAllStandardOutput();
    }
    return true;
}

QString problems(const VerifyReport &r)
{
    QStringList out;
    for (const VerifyProblem &p : r.problems)
        out << p.kind + QStringLiteral(": ") + p.detail;
    return out.join(u'\n');
}

} // namespace

class TstArchiveProcesses : public QObject
{
    Q_OBJECT
    QTemporaryDir m_tmp;

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QVERIFY(m_tmp.isValid());
        QVERIFY2(QFileInfo(kWriter).isExecutable(), qPrintable(kWriter));
    }

    void killedAtRandomMomentsOfSaves()
    {
        // How long one save takes here (from "begin" to "saved" as this process sees them): the
        // sanitizers make it ten times slower, and a writer spends most of its time preparing
        // the next test, so kills at moments unrelated to the saves would rarely land in one.
        qint64 saveUs = 0;
        {
            QProcess p;
            p.start(kWriter, { QStringLiteral("save-loop"), m_tmp.filePath(QStringLiteral("timed")),
                               QStringLiteral("7"), QStringLiteral("T") });
            QVector<qint64> durations;
            QElapsedTimer clock;
            clock.start();
            qint64 begun = -1;
            QByteArray pending;
            for (bool running = true; running;) {
                running = p.state() != QProcess::NotRunning && clock.elapsed() < 120000;
                p.waitForReadyRead(5);
                pending += p.readAllStandardOutput();
                const qint64 now = clock.nsecsElapsed() / 1000;
                for (int nl; (nl = int(pending.indexOf('\n'))) >= 0; pending.remove(0, nl + 1)) {
                    if (pending.startsWith("begin "))
                        begun = now;
                    else if (pending.startsWith("saved ") && begun >= 0)
                        durations << now - begun;
                }
            }
            QCOMPARE(p.exitCode(), 0);
            QCOMPARE(durations.size(), 7);
            std::sort(durations.begin(), durations.end());
            saveUs = std::max<qint64>(durations[3], 200);
        }
        const QString folder = m_tmp.filePath(QStringLiteral("killed"));
        QRandomGenerator rng(20251216); // reproducible moments
        constexpr int kKills = 60;
        qint64 saved = 0;
        int midSave = 0, committedUnreported = 0;
        for (int k = 0; k < kKills; ++k) {
            QProcess p;
            p.start(kWriter, { QStringLiteral("save-loop"), folder, QStringLiteral("100000"),
                               QStringLiteral("K%1").arg(k) });
            QByteArray seen;
            QVERIFY2(waitForOutput(p, "ready\n", seen, 20000), seen.constData());
            // A third of the programs is killed at any moment after it starts, a third inside a
            // save (after a "begin": storing the files, in the transaction, at the commit, or
            // just after it), a third after a save is reported (between two saves). However
            // slow the build, some saves complete and some kills land in one.
            const int mode = k % 3;
            if (mode > 0)
                QVERIFY2(waitForOutput(p, mode == 1 ? "begin " : "saved ", seen, 20000), seen.constData());
            if (mode == 1)
                QThread::usleep(rng.bounded(qint64(0), saveUs * 3 / 2));
            else
                QThread::usleep(rng.bounded(500, 40000));
            QCOMPARE(::kill(pid_t(p.processId()), SIGKILL), 0);
            QVERIFY(p.waitForFinished(10000));
            seen += p.readAllStandardOutput();
            QStringList lines;
            for (const QByteArray &l : seen.split('\n'))
                if (!l.isEmpty())
                    lines << QString::fromUtf8(l);
            qint64 reported = 0;
            for (const QString &l : lines) {
                QVERIFY2(!l.startsWith(QLatin1String("error")), qPrintable(l));
                if (l.startsWith(QLatin1String("saved ")))
                    ++reported;
            }
            if (lines.last().startsWith(QLatin1String("begin ")))
                ++midSave;
            // Opened and checked at once after each kill, as the next program would.
            auto a = Archive::open(folder);
            QVERIFY2(a, qPrintable(a ? QString() : a.error().detail));
            const VerifyReport r = (*a)->verify();
            QVERIFY2(r.intact(), qPrintable(QStringLiteral("after kill %1: ").arg(k + 1) + problems(r)));
            // Every reported save is there, whole; the one in flight is there whole or not at
            // all (it may have committed just before the kill, unreported).
            QVERIFY2(r.versions == saved + reported || r.versions == saved + reported + 1,
                     qPrintable(QStringLiteral("after kill %1: %2 tests, %3 reported")
                                    .arg(k + 1).arg(r.versions).arg(saved + reported)));
            if (r.versions == saved + reported + 1)
                ++committedUnreported;
            QCOMPARE(r.entries, r.versions);
            saved = r.versions;
        }
        qInfo("%d kills: %d in the middle of a save (%d of those after its commit), %lld tests "
              "saved whole; a save takes %lld us here",
              kKills, midSave, committedUnreported, saved, saveUs);
        QVERIFY(midSave > 0);
        QVERIFY(saved > 0);
    }

    void twoWritersAtOnceKeepOneChain()
    {
        const QString folder = m_tmp.filePath(QStringLiteral("two"));
        QVERIFY(Archive::open(folder)); // created once, before both start
        QProcess a, b;
        a.start(kWriter, { QStringLiteral("save-loop"), folder, QStringLiteral("200"), QStringLiteral("A") });
        b.start(kWriter, { QStringLiteral("save-loop"), folder, QStringLiteral("200"), QStringLiteral("B") });
        QVERIFY(a.waitForFinished(300000));
        QVERIFY(b.waitForFinished(300000));
        QCOMPARE(a.exitCode(), 0);
        QCOMPARE(b.exitCode(), 0);
        QSet<qint64> ids;
        for (QProcess *p : { &a, &b }) {
            int n = 0;
            for (const QString &l : outputLines(*p))
                if (l.startsWith(QLatin1String("saved "))) {
                    ids.insert(l.mid(6).toLongLong());
                    ++n;
                }
            QCOMPARE(n, 200);
        }
        QCOMPARE(ids.size(), 400);
        auto archive = Archive::open(folder);
        QVERIFY(archive);
        const VerifyReport r = (*archive)->verify();
        QVERIFY2(r.intact(), qPrintable(problems(r)));
        QCOMPARE(r.entries, qint64(400));
        QCOMPARE(r.versions, qint64(400));
        ListQuery q;
        q.limit = 1000;
        QCOMPARE(int((*archive)->list(q)->size()), 400);
        q.text = QStringLiteral("Writer A");
        QCOMPARE(int((*archive)->list(q)->size()), 200);
    }

    void fullAndReadOnlyFileSystem()
    {
        const QString unshare = QStandardPaths::findExecutable(QStringLiteral("unshare"));
        if (unshare.isEmpty())
            QSKIP("unshare (util-linux) not found: no private file system to fill; skipped");
        const QString mountPoint = m_tmp.filePath(QStringLiteral("disk"));
        QVERIFY(QDir().mkpath(mountPoint));
        // A mount namespace of its own: the tmpfs exists only for the writer and goes with it.
        QJsonObject o;
        QStringList tried;
        for (const QStringList &flags : { QStringList { QStringLiteral("-Urm") },
                                          QStringList { QStringLiteral("-m") } }) {
            QProcess p;
            p.start(unshare, flags + QStringList { kWriter, QStringLiteral("disk"), mountPoint });
            QVERIFY(p.waitForFinished(120000));
            const QByteArray out = p.readAllStandardOutput();
            tried << QString::fromUtf8(flags.join(u' ').toUtf8() + ": " + p.readAllStandardError().trimmed());
            o = QJsonDocument::fromJson(out).object();
            if (p.exitCode() == 0 && !o.isEmpty() && !o.contains(QLatin1String("skip")))
                break;
        }
        if (o.isEmpty() || o.contains(QLatin1String("skip")))
            QSKIP(qPrintable(QStringLiteral("no private tmpfs could be mounted (%1); skipped")
                                 .arg(o.value(QLatin1String("skip")).toString() + tried.join(QStringLiteral("; ")))));
        qInfo("%s", QJsonDocument(o).toJson(QJsonDocument::Compact).constData());
        // Full: a clear error, the saved tests intact, the failed one absent.
        const int saved = o.value(QLatin1String("saved")).toInt();
        QVERIFY(saved > 0);
        const QJsonObject full = o.value(QLatin1String("full")).toObject();
        QCOMPARE(full.value(QLatin1String("code")).toString(), QStringLiteral("disk_full"));
        QVERIFY2(full.value(QLatin1String("detail")).toString().contains(QStringLiteral("is full; nothing was saved")),
                 qPrintable(full.value(QLatin1String("detail")).toString()));
        const QJsonValue again = o.value(QLatin1String("again"));
        QVERIFY(again.toString() == QLatin1String("saved")
                || again.toObject().value(QLatin1String("code")).toString() == QLatin1String("disk_full"));
        QVERIFY2(o.value(QLatin1String("intact_after_full")).toBool(),
                 QJsonDocument(o.value(QLatin1String("problems")).toArray()).toJson().constData());
        QCOMPARE(o.value(QLatin1String("versions_after_full")).toInt(), saved);
        // Read-only: refused for writing with a clear error, readable and intact.
        if (o.contains(QLatin1String("readonly_skip")))
            QSKIP(qPrintable(QStringLiteral("the tmpfs could not be made read-only: ")
                             + o.value(QLatin1String("readonly_skip")).toString()));
        const QJsonObject w = o.value(QLatin1String("readonly_write_open")).toObject();
        QCOMPARE(w.value(QLatin1String("code")).toString(), QStringLiteral("read_only"));
        QVERIFY(w.value(QLatin1String("detail")).toString().contains(QStringLiteral("read-only")));
        QCOMPARE(o.value(QLatin1String("readonly_access")).toString(), QStringLiteral("read-only"));
        QCOMPARE(o.value(QLatin1String("readonly_listed")).toInt(), std::min(saved, 100));
        QCOMPARE(o.value(QLatin1String("readonly_save")).toObject().value(QLatin1String("code")).toString(),
                 QStringLiteral("read_only"));
        QCOMPARE(o.value(QLatin1String("readonly_void")).toObject().value(QLatin1String("code")).toString(),
                 QStringLiteral("read_only"));
        QVERIFY(o.value(QLatin1String("readonly_intact")).toBool());
    }

    void readOnlyFolder()
    {
        if (::geteuid() == 0)
            QSKIP("running as root, which folder permissions do not stop; the read-only file "
                  "system case of fullAndReadOnlyFileSystem covers it");
        const QString folder = m_tmp.filePath(QStringLiteral("ro"));
        {
            auto a = Archive::open(folder);
            QVERIFY(a);
        }
        QVERIFY(QFile::setPermissions(folder, QFileDevice::ReadOwner | QFileDevice::ExeOwner));
        auto w = Archive::open(folder);
        QVERIFY(!w);
        QCOMPARE(w.error().code, ArchiveErrorCode::ReadOnly);
        auto r = Archive::openExisting(folder);
        QVERIFY2(r, qPrintable(r ? QString() : r.error().detail));
        QCOMPARE((*r)->access(), Archive::Access::ReadOnly);
        QVERIFY((*r)->verify().intact());
        QVERIFY(QFile::setPermissions(folder, QFileDevice::ReadOwner | QFileDevice::WriteOwner
                                                  | QFileDevice::ExeOwner));
    }
};

QTEST_GUILESS_MAIN(TstArchiveProcesses)
#include "tst_archive_processes.moc"
