// SPDX-License-Identifier: GPL-3.0-or-later
// brakelab-cli's output for a fixed set of inputs against the baselines in tests/data/cli-baselines:
// the text and the JSON of `analyze` (the GUM, and Monte Carlo with its fixed seed), the text of
// the printed record (`report`, read back with poppler's pdftotext) in both languages, and the
// exit code and message of the errors an operator meets. A change meant to change no result (a
// reorganisation of the code) must leave every byte of them as it was. The inputs: every log in
// resources/samples/ and simulated sessions in every receiver format the simulator writes, made
// by `brakelab-cli simulate` with fixed seeds. A change meant to change an output writes the
// baselines anew with BRAKELAB_WRITE_BASELINES=1 and shows the change in the diff.
#include "tests/test_support.h"

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

namespace {

QString baselineDir()
{
    return QStringLiteral(BRAKELAB_TEST_DATA_DIR "/cli-baselines");
}

QString samplesDir()
{
    return QStringLiteral(BRAKELAB_TEST_DATA_DIR "/../../resources/samples");
}

struct Run {
    int code = -1;
    QByteArray out, err;
};

/// brakelab-cli in `dir`, so that the file names it prints are the relative names given.
Run cli(const QString &dir, const QStringList &args)
{
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("XDG_RUNTIME_DIR"), dir);
    env.insert(QStringLiteral("LC_ALL"), QStringLiteral("C.UTF-8"));
    env.remove(QStringLiteral("LANGUAGE"));
    p.setProcessEnvironment(env);
    p.setWorkingDirectory(dir);
    p.start(QStringLiteral(BRAKELAB_CLI), args);
    if (!p.waitForFinished(300000))
        qFatal("brakelab-cli %s did not finish", qPrintable(args.join(u' ')));
    return {p.exitCode(), p.readAllStandardOutput(), p.readAllStandardError()};
}

QByteArray transcript(const Run &r)
{
    return "exit " + QByteArray::number(r.code) + "\n--- stdout\n" + r.out + "\n--- stderr\n" + r.err;
}

/// "line N: before | now" of the first line that differs, or empty when equal.
QString firstDifferentLine(const QByteArray &before, const QByteArray &now)
{
    if (before == now)
        return {};
    const QList<QByteArray> a = before.split('\n'), b = now.split('\n');
    for (qsizetype i = 0; i < qMax(a.size(), b.size()); ++i) {
        const QByteArray x = i < a.size() ? a[i] : QByteArray("(none)");
        const QByteArray y = i < b.size() ? b[i] : QByteArray("(none)");
        if (x != y)
            return QStringLiteral("line %1:\n  before: %2\n  now:    %3")
                .arg(i + 1)
                .arg(QString::fromUtf8(x), QString::fromUtf8(y));
    }
    return QStringLiteral("differs");
}

/// The simulated sessions: name, then the arguments of `brakelab-cli simulate` after -o.
struct Simulated {
    const char *name;
    QStringList args;
};

QList<Simulated> simulatedSessions()
{
    const auto l = [](std::initializer_list<const char *> a) {
        QStringList s;
        for (const char *x : a)
            s << QString::fromLatin1(x);
        return s;
    };
    return {
        {"sim-nmea.nmea", l({"--format", "nmea", "--runs", "2", "--rate", "20", "--seed", "3"})},
        {"sim-ubx.ubx", l({"--format", "ubx", "--runs", "2", "--rate", "25", "--seed", "5",
                           "--cog"})},
        {"sim-sbf.sbf", l({"--format", "sbf", "--runs", "2", "--rate", "20", "--seed", "7",
                           "--speed", "80", "--decel", "6.2"})},
        {"sim-unicore.bin", l({"--format", "unicore", "--runs", "2", "--rate", "20", "--seed", "9",
                               "--grade", "-1.5"})},
        {"sim-novatel.gps", l({"--format", "novatel", "--runs", "1", "--rate", "20", "--seed", "11",
                               "--antenna-position", "1.2,0.3"})},
        {"sim-weak.csv", l({"--format", "csv", "--runs", "2", "--rate", "50", "--seed", "13",
                            "--decel", "4.2", "--speed", "60"})},
    };
}

const QStringList kConditions = {
    QStringLiteral("--preset"),         QStringLiteral("passenger-unladen"),
    QStringLiteral("--vehicle-length"), QStringLiteral("4.6"),
    QStringLiteral("--vehicle-width"),  QStringLiteral("1.8"),
    QStringLiteral("--lane-width"),     QStringLiteral("2.5"),
};

} // namespace

class TestCliBaselines : public QObject
{
    Q_OBJECT
    QTemporaryDir m_dir;

    void compare(const QString &name, const QByteArray &now)
    {
        const QString path = QDir(baselineDir()).filePath(name);
        if (qEnvironmentVariableIsSet("BRAKELAB_WRITE_BASELINES")) {
            QDir().mkpath(baselineDir());
            QFile f(path);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(now);
            qInfo("wrote %s", qPrintable(path));
            return;
        }
        QFile f(path);
        QVERIFY2(f.open(QIODevice::ReadOnly), qPrintable(path + QStringLiteral(" missing")));
        const QString d = firstDifferentLine(f.readAll(), now);
        QVERIFY2(d.isEmpty(), qPrintable(name + QStringLiteral(": ") + d));
    }

    void compareRun(const QString &name, const QStringList &args)
    {
        compare(name + QStringLiteral(".txt"), transcript(cli(m_dir.path(), args)));
    }

    /// The record's text, page by page as pdftotext lays it out.
    void compareRecord(const QString &name, const QStringList &args)
    {
#ifndef BRAKELAB_CLI_PRINTS_RECORD
        Q_UNUSED(name);
        Q_UNUSED(args);
        QSKIP("brakelab-cli was built without the desktop application: it prints no record");
#else
        const QString pdftotext = QStandardPaths::findExecutable(QStringLiteral("pdftotext"));
        if (pdftotext.isEmpty())
            QSKIP("pdftotext (Debian poppler-utils) is not installed");
        const QString pdf = name + QStringLiteral(".pdf");
        const Run r = cli(m_dir.path(), QStringList{QStringLiteral("report")} + args
                                            + QStringList{QStringLiteral("-o"), pdf,
                                                          QStringLiteral("--created"),
                                                          QStringLiteral("2026-01-06T09:00:00Z")});
        QProcess p;
        p.setWorkingDirectory(m_dir.path());
        p.start(pdftotext, {QStringLiteral("-layout"), pdf, QStringLiteral("-")});
        QVERIFY(p.waitForFinished(60000));
        compare(name + QStringLiteral(".record.txt"), transcript(r) + "\n--- record\n"
                                                          + p.readAllStandardOutput());
#endif
    }

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        for (const QString &f : QDir(samplesDir()).entryList({QStringLiteral("*.csv")}, QDir::Files))
            QVERIFY(QFile::copy(QDir(samplesDir()).filePath(f), m_dir.filePath(f)));
        QVERIFY(QFile::copy(QDir(baselineDir()).filePath(QStringLiteral("meta.json")),
                            m_dir.filePath(QStringLiteral("meta.json"))));
        for (const Simulated &s : simulatedSessions()) {
            const Run r = cli(m_dir.path(), QStringList{QStringLiteral("simulate"), QStringLiteral("-o"),
                                                        QString::fromLatin1(s.name)}
                                                + s.args);
            QVERIFY2(r.code == 0, r.err.constData());
        }
    }

    void bundledSample()
    {
        const QString log = QStringLiteral("demo_session.csv");
        compareRun(QStringLiteral("demo-text"), {QStringLiteral("analyze"), log});
        compareRun(QStringLiteral("demo-gum"), {QStringLiteral("analyze"), log, QStringLiteral("--json")});
        compareRun(QStringLiteral("demo-gum-meta"),
                   {QStringLiteral("analyze"), log, QStringLiteral("--json"), QStringLiteral("--meta"),
                    QStringLiteral("meta.json")});
        compareRun(QStringLiteral("demo-mc"), {QStringLiteral("analyze"), log, QStringLiteral("--json"),
                                               QStringLiteral("--uncertainty"), QStringLiteral("mc")});
        compareRun(QStringLiteral("demo-guarded-text"),
                   QStringList{QStringLiteral("analyze"), log, QStringLiteral("--decision"),
                               QStringLiteral("guarded"), QStringLiteral("--nominal-speed"),
                               QStringLiteral("50")}
                       + kConditions);
        compareRecord(QStringLiteral("demo-zh"),
                      {log, QStringLiteral("--meta"), QStringLiteral("meta.json"), QStringLiteral("--lang"),
                       QStringLiteral("zh_CN"), QStringLiteral("--csv"), QStringLiteral("demo.csv")});
        compareRecord(QStringLiteral("demo-en"),
                      {log, QStringLiteral("--meta"), QStringLiteral("meta.json"), QStringLiteral("--lang"),
                       QStringLiteral("en")});
        QFile csv(m_dir.filePath(QStringLiteral("demo.csv")));
#ifdef BRAKELAB_CLI_PRINTS_RECORD
        if (csv.open(QIODevice::ReadOnly))
            compare(QStringLiteral("demo-results.csv"), csv.readAll());
#endif
    }

    void simulatedFormats_data()
    {
        QTest::addColumn<QString>("log");
        for (const Simulated &s : simulatedSessions())
            QTest::newRow(s.name) << QString::fromLatin1(s.name);
    }
    void simulatedFormats()
    {
        QFETCH(QString, log);
        const QString stem = log.section(u'.', 0, 0);
        compareRun(stem + QStringLiteral("-gum"),
                   QStringList{QStringLiteral("analyze"), log, QStringLiteral("--json"),
                               QStringLiteral("--nominal-speed"), QStringLiteral("50")}
                       + kConditions);
        compareRun(stem + QStringLiteral("-mc"),
                   QStringList{QStringLiteral("analyze"), log, QStringLiteral("--json"),
                               QStringLiteral("--uncertainty"), QStringLiteral("mc"),
                               QStringLiteral("--trials"), QStringLiteral("4000")}
                       + kConditions);
        compareRun(stem + QStringLiteral("-text"),
                   QStringList{QStringLiteral("analyze"), log, QStringLiteral("--decision"),
                               QStringLiteral("guarded"), QStringLiteral("--mfdd-spec"),
                               QStringLiteral("6.2")}
                       + kConditions);
        compareRecord(stem + QStringLiteral("-en"),
                      QStringList{log, QStringLiteral("--lang"), QStringLiteral("en")});
    }

    /// The errors an operator meets: the exit code and the one-line message stay as they are.
    void errors_data()
    {
        QTest::addColumn<QStringList>("args");
        const QString log = QStringLiteral("demo_session.csv");
        QTest::newRow("no-file") << QStringList{QStringLiteral("analyze"), QStringLiteral("absent.csv")};
        QTest::newRow("bad-method") << QStringList{QStringLiteral("analyze"), log, QStringLiteral("--uncertainty"),
                                                   QStringLiteral("bayes")};
        QTest::newRow("bad-antenna") << QStringList{QStringLiteral("analyze"), log,
                                                    QStringLiteral("--antenna-position"),
                                                    QStringLiteral("60,0")};
        QTest::newRow("bad-antenna-text") << QStringList{QStringLiteral("analyze"), log,
                                                         QStringLiteral("--antenna-position"),
                                                         QStringLiteral("front")};
        QTest::newRow("bad-speed") << QStringList{QStringLiteral("analyze"), log, QStringLiteral("--nominal-speed"),
                                                  QStringLiteral("-5")};
        QTest::newRow("bad-lane") << QStringList{QStringLiteral("analyze"), log, QStringLiteral("--lane-width"),
                                                 QStringLiteral("wide")};
        QTest::newRow("bad-preset") << QStringList{QStringLiteral("analyze"), log, QStringLiteral("--preset"),
                                                   QStringLiteral("bus-xl")};
        QTest::newRow("bad-decision") << QStringList{QStringLiteral("analyze"), log, QStringLiteral("--decision"),
                                                     QStringLiteral("strict")};
        QTest::newRow("bad-trials") << QStringList{QStringLiteral("analyze"), log, QStringLiteral("--trials"),
                                                   QStringLiteral("7")};
        QTest::newRow("bad-trigger") << QStringList{QStringLiteral("analyze"), log, QStringLiteral("--trigger"),
                                                    QStringLiteral("pressure")};
        QTest::newRow("bad-filter") << QStringList{QStringLiteral("analyze"), log, QStringLiteral("--filter"),
                                                   QStringLiteral("kalman")};
        QTest::newRow("bad-base") << QStringList{QStringLiteral("analyze"), log, QStringLiteral("--base"),
                                                 QStringLiteral("91,0,0")};
        QTest::newRow("bad-format") << QStringList{QStringLiteral("analyze"), log, QStringLiteral("--format"),
                                                   QStringLiteral("rinex")};
        QTest::newRow("wrong-format") << QStringList{QStringLiteral("analyze"), log, QStringLiteral("--format"),
                                                     QStringLiteral("ubx")};
        QTest::newRow("bad-meta") << QStringList{QStringLiteral("analyze"), log, QStringLiteral("--meta"),
                                                 QStringLiteral("absent.json")};
#ifdef BRAKELAB_CLI_PRINTS_RECORD // without the desktop application there is no report command
        QTest::newRow("report-no-output") << QStringList{QStringLiteral("report"), log};
#endif
        QTest::newRow("unknown-command") << QStringList{QStringLiteral("evaluate"), log};
    }
    void errors()
    {
        QFETCH(QStringList, args);
        compareRun(QStringLiteral("error-") + QString::fromLatin1(QTest::currentDataTag()), args);
    }
};

QTEST_MAIN(TestCliBaselines)
#include "tst_cli_baselines.moc"
