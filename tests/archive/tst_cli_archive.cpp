// SPDX-License-Identifier: GPL-3.0-or-later
// The contract of `brakelab-cli archive` (docs/cli.md, docs/archive.md): the commands, their JSON
// keys and exit codes, the runs exactly as `analyze --json` prints them, byte-identical exports,
// where the archive is. Runs the real executable on archives in a temporary folder.
#include "core/archive/station_key.h"

#include <QCryptographicHash>
#include <QDirIterator>
#include <QElapsedTimer>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QtTest>

#include <sys/stat.h>

using namespace brakelab;

namespace {

struct Run {
    int code = -1;
    QByteArray out, err;
};

QByteArray sha256(const QByteArray &b)
{
    return QCryptographicHash::hash(b, QCryptographicHash::Sha256).toHex();
}

QByteArray readAll(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

int modeOf(const QString &path)
{
    struct stat st {};
    return ::stat(QFile::encodeName(path).constData(), &st) == 0 ? int(st.st_mode & 0777) : -1;
}

/// The files of a folder archive's store (not store/tmp), by path.
QStringList storeFiles(const QString &archive)
{
    QStringList out;
    QDirIterator it(archive + QStringLiteral("/store"), QDir::Files, QDirIterator::Subdirectories);
    while (it.hasNext()) {
        const QString f = it.next();
        if (!f.contains(QLatin1String("/store/tmp/")))
            out << f;
    }
    out.sort();
    return out;
}

QSet<QString> keys(const QJsonObject &o)
{
    const QStringList k = o.keys();
    return QSet<QString>(k.begin(), k.end());
}

} // namespace

class TstCliArchive : public QObject
{
    Q_OBJECT
    QTemporaryDir m_dir;
    QProcessEnvironment m_env;

    QString path(const QString &name) const { return m_dir.filePath(name); }

    Run cli(const QStringList &args, const QProcessEnvironment *env = nullptr) const
    {
        QProcess p;
        p.setProcessEnvironment(env ? *env : m_env);
        p.start(QStringLiteral(BRAKELAB_CLI), args);
        p.waitForFinished(120000);
        return { p.exitCode(), p.readAllStandardOutput(), p.readAllStandardError() };
    }

    void writeJson(const QString &name, const QByteArray &json)
    {
        QFile f(path(name));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(json);
    }

    QString db() const { return path(QStringLiteral("archive")); }

    QStringList evaluation() const
    {
        return { QStringLiteral("--preset"), QStringLiteral("passenger-unladen"),
                 QStringLiteral("--vehicle-length"), QStringLiteral("4.6"),
                 QStringLiteral("--vehicle-width"), QStringLiteral("1.8") };
    }

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_env = QProcessEnvironment::systemEnvironment();
        m_env.remove(QStringLiteral("BRAKELAB_ARCHIVE"));
        // Never the user's folders: a home of the test's own.
        m_env.insert(QStringLiteral("HOME"), path(QStringLiteral("home")));
        m_env.insert(QStringLiteral("XDG_DATA_HOME"), path(QStringLiteral("home/.local/share")));
        m_env.insert(QStringLiteral("XDG_CONFIG_HOME"), path(QStringLiteral("home/.config")));
        QDir().mkpath(path(QStringLiteral("runtime")));
        QFile::setPermissions(path(QStringLiteral("runtime")),
                              QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner);
        m_env.insert(QStringLiteral("XDG_RUNTIME_DIR"), path(QStringLiteral("runtime")));
        m_env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
        for (const auto &[name, seed] : { std::pair { "two.csv", "5" }, std::pair { "one.csv", "6" } })
            QCOMPARE(cli({ QStringLiteral("simulate"), QStringLiteral("--runs"),
                           QLatin1String(name) == QLatin1String("two.csv") ? QStringLiteral("2") : QStringLiteral("1"),
                           QStringLiteral("--rate"), QStringLiteral("20"), QStringLiteral("--seed"),
                           QLatin1String(seed), QStringLiteral("-o"), path(QLatin1String(name)) })
                         .code,
                     0);
        writeJson(QStringLiteral("meta.json"),
                  R"({"plate": "粤B·12345", "vin": "LSVAB4187E2012345", "make_model": "Demo sedan",
                      "test_site": "Lane 2", "test_time": "2025-03-14T09:15:00",
                      "operator": "张伟", "station": "Demo station", "reviewer": "李娜"})");
        writeJson(QStringLiteral("meta2.json"),
                  R"({"plate": "鄂A·D6789", "vin": "LFV2A21K6A3000001", "test_time": "2025-04-02T10:00:00",
                      "operator": "王芳"})");
        writeJson(QStringLiteral("fix.json"), R"({"plate": "粤B·12354"})");
    }

    void addPrintsTheNewId()
    {
        Run r = cli(QStringList { QStringLiteral("archive"), QStringLiteral("add"), path(QStringLiteral("two.csv")),
                                  QStringLiteral("--meta"), path(QStringLiteral("meta.json")),
                                  QStringLiteral("--lang"), QStringLiteral("en"), QStringLiteral("--db"), db(),
                                  QStringLiteral("--json") }
                    + evaluation());
        QVERIFY2(r.code == 0, r.err.constData());
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(keys(o), QSet<QString>({ QStringLiteral("id"), QStringLiteral("version"), QStringLiteral("sha256") }));
        QCOMPARE(o.value(QLatin1String("id")).toInt(), 1);
        QCOMPARE(o.value(QLatin1String("version")).toInt(), 1);
        QCOMPARE(o.value(QLatin1String("sha256")).toString().size(), 64);
        r = cli(QStringList { QStringLiteral("archive"), QStringLiteral("add"), path(QStringLiteral("one.csv")),
                              QStringLiteral("--meta"), path(QStringLiteral("meta2.json")), QStringLiteral("--db"), db() }
                + evaluation());
        QVERIFY2(r.code == 0, r.err.constData());
        QCOMPARE(r.out, QByteArray("2\n"));
    }

    void showGivesTheRunsExactlyAsAnalyze()
    {
        const Run analyze = cli(QStringList { QStringLiteral("analyze"), path(QStringLiteral("two.csv")),
                                              QStringLiteral("--json") }
                                + evaluation());
        QCOMPARE(analyze.code, 0);
        const QJsonArray expected = QJsonDocument::fromJson(analyze.out).object().value(QLatin1String("runs")).toArray();
        QCOMPARE(expected.size(), 2);
        const Run r = cli({ QStringLiteral("archive"), QStringLiteral("show"), QStringLiteral("1"),
                            QStringLiteral("--db"), db(), QStringLiteral("--json") });
        QVERIFY2(r.code == 0, r.err.constData());
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        for (const char *k : { "id", "version", "previous", "created", "meta", "files", "runs" })
            QVERIFY2(o.contains(QLatin1String(k)), k);
        QCOMPARE(o.value(QLatin1String("id")).toInt(), 1);
        QVERIFY(o.value(QLatin1String("previous")).isNull());
        QVERIFY(QDateTime::fromString(o.value(QLatin1String("created")).toString(), Qt::ISODateWithMs).isValid());
        QCOMPARE(QJsonDocument(o.value(QLatin1String("runs")).toArray()).toJson(QJsonDocument::Compact),
                 QJsonDocument(expected).toJson(QJsonDocument::Compact));
        const QJsonObject meta = o.value(QLatin1String("meta")).toObject();
        QCOMPARE(meta.value(QLatin1String("plate")).toString(), QStringLiteral("粤B·12345"));
        QCOMPARE(meta.value(QLatin1String("operator")).toString(), QStringLiteral("张伟"));
        QCOMPARE(meta.value(QLatin1String("station")).toString(), QStringLiteral("Demo station"));
        QCOMPARE(meta.value(QLatin1String("preset")).toString(), QStringLiteral("passenger-unladen"));
        const QJsonArray files = o.value(QLatin1String("files")).toArray();
        QCOMPARE(files.at(0).toObject().value(QLatin1String("name")).toString(), QStringLiteral("two.csv"));
        QCOMPARE(files.at(0).toObject().value(QLatin1String("sha256")).toString().toLatin1(),
                 sha256(readAll(path(QStringLiteral("two.csv")))));
#ifdef BRAKELAB_CLI_PRINTS_RECORD
        QCOMPARE(files.size(), 2);
        QCOMPARE(files.at(1).toObject().value(QLatin1String("name")).toString(), QStringLiteral("record.pdf"));
#else
        QCOMPARE(files.size(), 1);
#endif
        const Run text = cli({ QStringLiteral("archive"), QStringLiteral("show"), QStringLiteral("1"),
                               QStringLiteral("--db"), db() });
        QCOMPARE(text.code, 0);
        QVERIFY(text.out.contains("Plate 粤B·12345"));
        QVERIFY(text.out.contains("Run 2: v_a0"));
    }

    void exportIsByteIdentical()
    {
        const QString out = path(QStringLiteral("export"));
        const Run r = cli({ QStringLiteral("archive"), QStringLiteral("export"), QStringLiteral("1"),
                            QStringLiteral("-o"), out, QStringLiteral("--db"), db() });
        QVERIFY2(r.code == 0, r.err.constData());
        QCOMPARE(readAll(out + QStringLiteral("/two.csv")), readAll(path(QStringLiteral("two.csv"))));
        const QJsonObject results = QJsonDocument::fromJson(readAll(out + QStringLiteral("/results.json"))).object();
        QCOMPARE(results.value(QLatin1String("runs")).toArray().size(), 2);
#ifdef BRAKELAB_CLI_PRINTS_RECORD
        const QByteArray pdf = readAll(out + QStringLiteral("/record.pdf"));
        QVERIFY(pdf.startsWith("%PDF"));
        QCOMPARE(sha256(pdf), results.value(QLatin1String("files")).toArray().at(1).toObject()
                                  .value(QLatin1String("sha256")).toString().toLatin1());
        // The archived record is the one `report` prints: its embedded record names the log.
        QVERIFY(pdf.contains("<brakelab:record>"));
#endif
    }

    void listIsNewestFirstWithFilters()
    {
        auto list = [this](const QStringList &extra) {
            const Run r = cli(QStringList { QStringLiteral("archive"), QStringLiteral("list"),
                                            QStringLiteral("--db"), db(), QStringLiteral("--json") }
                              + extra);
            QList<int> ids;
            for (const QJsonValue &v : QJsonDocument::fromJson(r.out).object().value(QLatin1String("tests")).toArray())
                ids << v.toObject().value(QLatin1String("id")).toInt();
            return std::make_pair(r, ids);
        };
        auto [r, ids] = list({});
        QCOMPARE(r.code, 0);
        QCOMPARE(ids, QList<int>({ 2, 1 })); // 2 April, then 14 March
        const QJsonObject first = QJsonDocument::fromJson(r.out).object().value(QLatin1String("tests")).toArray().at(1).toObject();
        for (const char *k : { "id", "version", "plate", "vin", "date", "verdict", "runs", "voided" })
            QVERIFY2(first.contains(QLatin1String(k)), k);
        QCOMPARE(first.value(QLatin1String("plate")).toString(), QStringLiteral("粤B·12345"));
        QCOMPARE(first.value(QLatin1String("date")).toString(), QStringLiteral("2025-03-14T09:15:00"));
        QCOMPARE(first.value(QLatin1String("runs")).toInt(), 2);
        QCOMPARE(first.value(QLatin1String("voided")).toBool(), false);
        QCOMPARE(list({ QStringLiteral("--plate"), QStringLiteral("粤B12") }).second, QList<int>({ 1 }));
        QCOMPARE(list({ QStringLiteral("--vin"), QStringLiteral("3000001") }).second, QList<int>({ 2 }));
        QCOMPARE(list({ QStringLiteral("--text"), QStringLiteral("王芳") }).second, QList<int>({ 2 }));
        QCOMPARE(list({ QStringLiteral("--text"), QStringLiteral("lane 2") }).second, QList<int>({ 1 }));
        QCOMPARE(list({ QStringLiteral("--from"), QStringLiteral("2025-03-14"), QStringLiteral("--to"),
                        QStringLiteral("2025-03-14") }).second,
                 QList<int>({ 1 }));
        QCOMPARE(list({ QStringLiteral("--limit"), QStringLiteral("1") }).second, QList<int>({ 2 }));
        const QString verdict = first.value(QLatin1String("verdict")).toString();
        QVERIFY(QStringList({ QStringLiteral("pass"), QStringLiteral("fail"), QStringLiteral("invalid"),
                              QStringLiteral("not_judged") }).contains(verdict));
        QVERIFY(list({ QStringLiteral("--verdict"), verdict }).second.contains(1));
        // The readable table.
        const Run text = cli({ QStringLiteral("archive"), QStringLiteral("list"), QStringLiteral("--db"), db() });
        QCOMPARE(text.code, 0);
        QVERIFY(text.out.contains("粤B·12345"));
        QCOMPARE(text.out.count('\n'), 3);
    }

    void amendAndVoid()
    {
        Run r = cli({ QStringLiteral("archive"), QStringLiteral("amend"), QStringLiteral("1"),
                      QStringLiteral("--meta"), path(QStringLiteral("fix.json")), QStringLiteral("--reason"),
                      QStringLiteral("plate misread"), QStringLiteral("--db"), db() });
        QVERIFY2(r.code == 0, r.err.constData());
        QCOMPARE(r.out, QByteArray("3\n"));
        r = cli({ QStringLiteral("archive"), QStringLiteral("show"), QStringLiteral("3"), QStringLiteral("--db"),
                  db(), QStringLiteral("--json") });
        const QJsonObject v = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(v.value(QLatin1String("previous")).toInt(), 1);
        QCOMPARE(v.value(QLatin1String("version")).toInt(), 2);
        QCOMPARE(v.value(QLatin1String("meta")).toObject().value(QLatin1String("plate")).toString(), QStringLiteral("粤B·12354"));
        // The other fields are kept; the figures are those of the same logs and form.
        QCOMPARE(v.value(QLatin1String("meta")).toObject().value(QLatin1String("operator")).toString(), QStringLiteral("张伟"));
        const Run original = cli({ QStringLiteral("archive"), QStringLiteral("show"), QStringLiteral("1"),
                                   QStringLiteral("--db"), db(), QStringLiteral("--json") });
        QCOMPARE(QJsonDocument(v.value(QLatin1String("runs")).toArray()).toJson(),
                 QJsonDocument(QJsonDocument::fromJson(original.out).object().value(QLatin1String("runs")).toArray()).toJson());
        QCOMPARE(QJsonDocument::fromJson(original.out).object().value(QLatin1String("replaced_by")).toInt(), 3);
        // The replaced version cannot be amended again: one line, exit 3.
        r = cli({ QStringLiteral("archive"), QStringLiteral("amend"), QStringLiteral("1"), QStringLiteral("--meta"),
                  path(QStringLiteral("fix.json")), QStringLiteral("--db"), db() });
        QCOMPARE(r.code, 3);
        QCOMPARE(r.err.count('\n'), 1);
        QVERIFY(r.err.contains("replaced by 3"));
        // Void.
        r = cli({ QStringLiteral("archive"), QStringLiteral("void"), QStringLiteral("2"), QStringLiteral("--db"), db() });
        QCOMPARE(r.code, 2);
        r = cli({ QStringLiteral("archive"), QStringLiteral("void"), QStringLiteral("2"), QStringLiteral("--reason"),
                  QStringLiteral("pedal switch loose"), QStringLiteral("--operator"), QStringLiteral("李娜"),
                  QStringLiteral("--db"), db() });
        QVERIFY2(r.code == 0, r.err.constData());
        r = cli({ QStringLiteral("archive"), QStringLiteral("list"), QStringLiteral("--db"), db(), QStringLiteral("--json") });
        const QJsonArray tests = QJsonDocument::fromJson(r.out).object().value(QLatin1String("tests")).toArray();
        QCOMPARE(tests.size(), 2);
        QCOMPARE(tests.at(0).toObject().value(QLatin1String("id")).toInt(), 2);
        QCOMPARE(tests.at(0).toObject().value(QLatin1String("voided")).toBool(), true);
        QCOMPARE(tests.at(1).toObject().value(QLatin1String("id")).toInt(), 3);
        QCOMPARE(tests.at(1).toObject().value(QLatin1String("version")).toInt(), 2);
        r = cli({ QStringLiteral("archive"), QStringLiteral("show"), QStringLiteral("2"), QStringLiteral("--db"), db(),
                  QStringLiteral("--json") });
        const QJsonObject voided = QJsonDocument::fromJson(r.out).object().value(QLatin1String("voided")).toObject();
        QCOMPARE(voided.value(QLatin1String("reason")).toString(), QStringLiteral("pedal switch loose"));
        QCOMPARE(voided.value(QLatin1String("operator")).toString(), QStringLiteral("李娜"));
    }

    void verifyExitCodes()
    {
        Run r = cli({ QStringLiteral("archive"), QStringLiteral("verify"), QStringLiteral("--db"), db() });
        QVERIFY2(r.code == 0, r.out.constData());
        QVERIFY(r.out.startsWith("intact: 4 chain entries"));
        r = cli({ QStringLiteral("archive"), QStringLiteral("verify"), QStringLiteral("--db"), db(), QStringLiteral("--json") });
        QCOMPARE(r.code, 0);
        QCOMPARE(QJsonDocument::fromJson(r.out).object().value(QLatin1String("intact")).toBool(), true);
        // A copy, edited: exit 1, one line per problem.
        const QString copy = path(QStringLiteral("edited"));
        QVERIFY(QDir().mkpath(copy));
        QVERIFY(QFile::copy(db() + QStringLiteral("/archive.sqlite"), copy + QStringLiteral("/archive.sqlite")));
        {
            QSqlDatabase d = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("edit"));
            d.setDatabaseName(copy + QStringLiteral("/archive.sqlite"));
            QVERIFY(d.open());
            QSqlQuery q(d);
            QVERIFY(q.exec(QStringLiteral("DROP TRIGGER versions_no_update")));
            QVERIFY(q.exec(QStringLiteral("UPDATE versions SET content = replace(content, '\"v_a0_kmh\":', "
                                          "'\"v_a0_kmh\":1') WHERE id = 2")));
            d.close();
        }
        QSqlDatabase::removeDatabase(QStringLiteral("edit"));
        r = cli({ QStringLiteral("archive"), QStringLiteral("verify"), QStringLiteral("--db"), copy });
        QCOMPARE(r.code, 1);
        const QList<QByteArray> lines = r.out.trimmed().split('\n');
        QVERIFY(lines.contains("guard: the protection versions_no_update was removed from the database (the tables were opened for changes by hand)"));
        QVERIFY(lines.contains("content: test 2: its content does not match its SHA-256 (edited)"));
        // (the store of the copy is missing altogether: every file is reported)
        QVERIFY(r.out.contains("store_missing: "));
    }

    void whereTheArchiveIs()
    {
        // BRAKELAB_ARCHIVE, when --db is not given.
        QProcessEnvironment env = m_env;
        env.insert(QStringLiteral("BRAKELAB_ARCHIVE"), db());
        Run r = cli({ QStringLiteral("archive"), QStringLiteral("list"), QStringLiteral("--json") }, &env);
        QCOMPARE(r.code, 0);
        QCOMPARE(QJsonDocument::fromJson(r.out).object().value(QLatin1String("tests")).toArray().size(), 2);
        // Neither: the desktop application's data folder.
        r = cli(QStringList { QStringLiteral("archive"), QStringLiteral("add"), path(QStringLiteral("one.csv")) }
                + evaluation());
        QVERIFY2(r.code == 0, r.err.constData());
        QVERIFY(QFileInfo::exists(path(QStringLiteral("home/.local/share/BrakeLab/BrakeLab/archive/archive.sqlite"))));
        // An archive that does not exist is not created by reading commands.
        r = cli({ QStringLiteral("archive"), QStringLiteral("list"), QStringLiteral("--db"), path(QStringLiteral("none")) });
        QCOMPARE(r.code, 3);
        QVERIFY(r.err.startsWith("brakelab-cli: archive: no archive in"));
        QVERIFY(!QFileInfo::exists(path(QStringLiteral("none"))));
    }

    void sameTestTwiceIsRefused()
    {
        const QString d = path(QStringLiteral("twice"));
        const QStringList add = QStringList { QStringLiteral("archive"), QStringLiteral("add"),
                                              path(QStringLiteral("one.csv")), QStringLiteral("--meta"),
                                              path(QStringLiteral("meta.json")), QStringLiteral("--db"), d }
            + evaluation();
        Run r = cli(add);
        QVERIFY2(r.code == 0, r.err.constData());
        QCOMPARE(r.out, QByteArray("1\n"));
        // The same logs with the same form: one test, not two.
        r = cli(add);
        QCOMPARE(r.code, 3);
        // One message: a brakelab-cli built without the desktop application's painter says
        // first, on a line of its own, that it saves no record.
        QList<QByteArray> lines = r.err.trimmed().split('\n');
        lines.removeIf([](const QByteArray &l) {
            return l.startsWith("brakelab-cli: warning: built without the desktop application");
        });
        QCOMPARE(lines.size(), 1);
        QVERIFY2(r.err.contains("already archived as test 1"), r.err.constData());
        // Unless a second test is what is wanted.
        r = cli(add + QStringList { QStringLiteral("--duplicate") });
        QVERIFY2(r.code == 0, r.err.constData());
        QCOMPARE(r.out, QByteArray("2\n"));
        // Another form with the same logs is another test.
        r = cli(QStringList { QStringLiteral("archive"), QStringLiteral("add"), path(QStringLiteral("one.csv")),
                              QStringLiteral("--meta"), path(QStringLiteral("meta2.json")), QStringLiteral("--db"), d }
                + evaluation());
        QVERIFY2(r.code == 0, r.err.constData());
        QCOMPARE(r.out, QByteArray("3\n"));
        // A void test no longer holds its logs: they may be archived again.
        QCOMPARE(cli({ QStringLiteral("archive"), QStringLiteral("void"), QStringLiteral("3"), QStringLiteral("--reason"),
                       QStringLiteral("wrong vehicle"), QStringLiteral("--db"), d }).code, 0);
        r = cli(QStringList { QStringLiteral("archive"), QStringLiteral("add"), path(QStringLiteral("one.csv")),
                              QStringLiteral("--meta"), path(QStringLiteral("meta2.json")), QStringLiteral("--db"), d }
                + evaluation());
        QVERIFY2(r.code == 0, r.err.constData());
    }

#ifdef BRAKELAB_CLI_PRINTS_RECORD
    QStringList pdfPages(const QString &pdf) const
    {
        QProcess p;
        p.start(QStandardPaths::findExecutable(QStringLiteral("pdftotext")),
                { QStringLiteral("-enc"), QStringLiteral("UTF-8"), pdf, QStringLiteral("-") });
        p.waitForFinished(60000);
        QStringList pages = QString::fromUtf8(p.readAllStandardOutput()).split(u'\f');
        if (!pages.isEmpty() && pages.last().trimmed().isEmpty())
            pages.removeLast();
        for (QString &page : pages)
            page.remove(QRegularExpression(QStringLiteral("\\s+")));
        return pages;
    }

    /// The record number printed in the footer of the first page (after the version).
    static QString numberOf(const QStringList &pages)
    {
        const auto m = QRegularExpression(QStringLiteral("BrakeLab[0-9.]+·(?:record|记录编号)([0-9a-f]{16})·"))
                           .match(pages.value(0));
        return m.captured(1);
    }
#endif

    void recordsIdentifyThemselves()
    {
#ifndef BRAKELAB_CLI_PRINTS_RECORD
        QSKIP("brakelab-cli built without the record painter");
#else
        if (QStandardPaths::findExecutable(QStringLiteral("pdftotext")).isEmpty())
            QSKIP("pdftotext (poppler-utils) not installed");
        const QString d = path(QStringLiteral("records"));
        auto archive = [&](const QStringList &args) {
            return cli(QStringList { QStringLiteral("archive") } + args + QStringList { QStringLiteral("--db"), d });
        };
        auto exported = [&](int id) {
            const QString out = path(QStringLiteral("records-export-%1").arg(id));
            const Run r = archive({ QStringLiteral("export"), QString::number(id), QStringLiteral("-o"), out });
            return r.code == 0 ? out + QStringLiteral("/record.pdf") : QString();
        };
        QCOMPARE(archive(QStringList { QStringLiteral("add"), path(QStringLiteral("two.csv")), QStringLiteral("--meta"),
                                       path(QStringLiteral("meta.json")), QStringLiteral("--lang"), QStringLiteral("en") }
                         + evaluation()).out,
                 QByteArray("1\n"));
        // The same log and results, another VIN: another record, another number.
        QCOMPARE(archive(QStringList { QStringLiteral("add"), path(QStringLiteral("two.csv")), QStringLiteral("--meta"),
                                       path(QStringLiteral("meta2.json")), QStringLiteral("--lang"), QStringLiteral("en") }
                         + evaluation()).out,
                 QByteArray("2\n"));
        const QString first = exported(1), second = exported(2);
        QVERIFY(!first.isEmpty() && !second.isEmpty());
        const QStringList pages1 = pdfPages(first);
        const QString n1 = numberOf(pages1), n2 = numberOf(pdfPages(second));
        QVERIFY2(!n1.isEmpty() && !n2.isEmpty(), qPrintable(pages1.value(0)));
        QVERIFY(n1 != n2);
        // On every page.
        for (const QString &page : pages1)
            QVERIFY2(page.contains(n1), qPrintable(page.left(200)));
        // Kept with the version.
        Run r = archive({ QStringLiteral("show"), QStringLiteral("1"), QStringLiteral("--json") });
        QCOMPARE(QJsonDocument::fromJson(r.out).object().value(QLatin1String("record_number")).toString(), n1);
        // The record reprinted as issued is the archived one, byte for byte.
        r = archive({ QStringLiteral("reprint"), QStringLiteral("1"), QStringLiteral("-o"), path(QStringLiteral("again.pdf")) });
        QVERIFY2(r.code == 0, r.err.constData());
        QCOMPARE(readAll(path(QStringLiteral("again.pdf"))), readAll(first));
        // The Chinese print of the same test is another record.
        r = archive({ QStringLiteral("reprint"), QStringLiteral("1"), QStringLiteral("--lang"), QStringLiteral("zh_CN"),
                      QStringLiteral("-o"), path(QStringLiteral("zh.pdf")) });
        QVERIFY2(r.code == 0, r.err.constData());
        const QStringList zh = pdfPages(path(QStringLiteral("zh.pdf")));
        QVERIFY(zh.value(0).contains(QStringLiteral("记录编号")));
        const QString n3 = numberOf(zh);
        QVERIFY(!n3.isEmpty() && n3 != n1 && n3 != n2);

        // The amendment says what it replaces, on its first page.
        r = archive({ QStringLiteral("amend"), QStringLiteral("1"), QStringLiteral("--meta"), path(QStringLiteral("fix.json")),
                      QStringLiteral("--reason"), QStringLiteral("plate misread") });
        QVERIFY2(r.code == 0, r.err.constData());
        QCOMPARE(r.out, QByteArray("3\n"));
        const QString amended = exported(3);
        const QStringList pages3 = pdfPages(amended);
        const QString n4 = numberOf(pages3);
        QVERIFY(!n4.isEmpty() && n4 != n1);
        const QString issued1 = QJsonDocument::fromJson(archive({ QStringLiteral("show"), QStringLiteral("1"),
                                                                   QStringLiteral("--json") }).out)
                                    .object().value(QLatin1String("created")).toString().left(10);
        QVERIFY2(pages3.value(0).contains(QStringLiteral("Amended:replacesrecord%1of%2").arg(n1, issued1)),
                 qPrintable(pages3.value(0).left(400)));
        QVERIFY(pages3.value(0).contains(QStringLiteral("reason:platemisread")));
        QVERIFY(!pages3.value(1).contains(QStringLiteral("Amended")));
        const QByteArray amendedBytes = readAll(amended);

        // A void test reprints marked void on every page, with the reason, when and who.
        QCOMPARE(archive({ QStringLiteral("void"), QStringLiteral("3"), QStringLiteral("--reason"),
                           QStringLiteral("pedal switch loose"), QStringLiteral("--operator"), QStringLiteral("李娜") }).code,
                 0);
        r = archive({ QStringLiteral("reprint"), QStringLiteral("3"), QStringLiteral("-o"), path(QStringLiteral("void.pdf")) });
        QVERIFY2(r.code == 0, r.err.constData());
        QVERIFY(r.out.contains("VOID"));
        const QStringList voided = pdfPages(path(QStringLiteral("void.pdf")));
        QCOMPARE(voided.size(), pages3.size());
        for (const QString &page : voided) {
            QVERIFY2(page.contains(QStringLiteral("VOID:record%1").arg(n4)), qPrintable(page.left(300)));
            QVERIFY(page.contains(QStringLiteral("李娜")));
            QVERIFY(page.contains(QStringLiteral("Reason:pedalswitchloose")));
        }
        // It still says what it replaced, and has its own number.
        QVERIFY(voided.value(0).contains(QStringLiteral("replacesrecord%1").arg(n1)));
        QVERIFY(numberOf(voided) != n4);
        // The export keeps the record as it was issued.
        QCOMPARE(readAll(exported(3)), amendedBytes);
        // The void reprint is a record `verify` confirms against the logs.
        r = cli({ QStringLiteral("verify"), path(QStringLiteral("void.pdf")), path(QStringLiteral("two.csv")) });
        QVERIFY2(r.code == 0, (r.out + r.err).constData());
        // In Chinese: 作废.
        r = archive({ QStringLiteral("reprint"), QStringLiteral("3"), QStringLiteral("--lang"), QStringLiteral("zh_CN"),
                      QStringLiteral("-o"), path(QStringLiteral("void-zh.pdf")) });
        QVERIFY2(r.code == 0, r.err.constData());
        for (const QString &page : pdfPages(path(QStringLiteral("void-zh.pdf"))))
            QVERIFY2(page.contains(QStringLiteral("作废：记录%1").arg(n4)) && page.contains(QStringLiteral("李娜")),
                     qPrintable(page.left(300)));
#endif
    }

    /// A void test's reprint is evaluated again with the instruments its record was issued
    /// with (record layout 3), not with today's register: the reprint names the same receiver
    /// and certificate, and verify confirms it without a register.
    void voidReprintKeepsTheIssuedInstruments()
    {
#ifndef BRAKELAB_CLI_PRINTS_RECORD
        QSKIP("brakelab-cli built without the record painter");
#else
        if (QStandardPaths::findExecutable(QStringLiteral("pdftotext")).isEmpty())
            QSKIP("pdftotext (poppler-utils) not installed");
        const QString d = path(QStringLiteral("issued-instruments"));
        writeJson(QStringLiteral("register.json"),
                  R"({"instruments": [{"role": "receiver", "model": "RX-9", "serial": "SN-4711",
                      "certificate": "CERT-2025-77", "valid_until": "2026-01-31",
                      "constellations": ["GPS", "BDS"], "frequencies": ["L1", "L5", "B1I", "B2a"]}]})");
        auto archive = [&](const QStringList &args) {
            return cli(QStringList { QStringLiteral("archive") } + args + QStringList { QStringLiteral("--db"), d });
        };
        Run r = archive(QStringList { QStringLiteral("add"), path(QStringLiteral("one.csv")), QStringLiteral("--meta"),
                                      path(QStringLiteral("meta.json")), QStringLiteral("--lang"), QStringLiteral("en"),
                                      QStringLiteral("--instruments"), path(QStringLiteral("register.json")) }
                        + evaluation());
        QVERIFY2(r.code == 0, r.err.constData());
        QCOMPARE(r.out, QByteArray("1\n"));
        QCOMPARE(archive({ QStringLiteral("void"), QStringLiteral("1"), QStringLiteral("--reason"),
                           QStringLiteral("wrong vehicle"), QStringLiteral("--operator"), QStringLiteral("李娜") }).code,
                 0);
        r = archive({ QStringLiteral("reprint"), QStringLiteral("1"), QStringLiteral("-o"), path(QStringLiteral("void-instr.pdf")) });
        QVERIFY2(r.code == 0, r.err.constData());
        const QString all = pdfPages(path(QStringLiteral("void-instr.pdf"))).join(QString());
        QVERIFY2(all.contains(QStringLiteral("SN-4711")) && all.contains(QStringLiteral("CERT-2025-77")),
                 "the reprint does not name the issued receiver");
        QVERIFY(!all.contains(QStringLiteral("Noinstrumentregisterwasgiven")));
        r = cli({ QStringLiteral("verify"), path(QStringLiteral("void-instr.pdf")), path(QStringLiteral("one.csv")) });
        QVERIFY2(r.code == 0, (r.out + r.err).constData());
#endif
    }

    void metaJsonAboveItsLimitsIsRefused()
    {
        // docs/archive.md, "Limits": nothing is saved, nothing created.
        const QString d = path(QStringLiteral("limits"));
        auto add = [&](const QString &meta) {
            return cli(QStringList { QStringLiteral("archive"), QStringLiteral("add"), path(QStringLiteral("one.csv")),
                                     QStringLiteral("--meta"), meta, QStringLiteral("--db"), d }
                       + evaluation());
        };
        // A plate of 1 MB: 1,000,000 characters (the file, 1,000,014 bytes, is under 1 MiB).
        {
            QFile f(path(QStringLiteral("plate-1mb.json")));
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("{\"plate\": \"");
            f.write(QByteArray(1000000, 'A'));
            f.write("\", \"vin\": \"LSVAB4187E2012345\"}");
        }
        Run r = add(path(QStringLiteral("plate-1mb.json")));
        QCOMPARE(r.code, 3);
        QVERIFY2(r.err.contains("plate has 1000000 characters: the most taken is 20"), r.err.constData());
        QCOMPARE(r.err.count('\n'), 1);
        QVERIFY(!QFileInfo::exists(d));

        // A META.json of 100 MB (sparse: no 100 MB on the disk or in this test's memory) is refused
        // by its size, unread: the message gives its exact size (reading it would find NUL bytes,
        // not JSON). `analyze --meta` reads it the same way.
        const QString big = path(QStringLiteral("meta-100mb.json"));
        {
            QFile f(big);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("{\"plate\": \"");
            QVERIFY(f.resize(100 * 1024 * 1024));
        }
        QCOMPARE(QFileInfo(big).size(), qint64(104857600));
        QElapsedTimer t;
        t.start();
        r = add(big);
        const qint64 ms = t.elapsed();
        QCOMPARE(r.code, 3);
        QVERIFY2(r.err.contains(big.toUtf8() + " is 104857600 bytes: the most taken is 1048576 bytes"),
                 r.err.constData());
        QVERIFY2(ms < 20000, QByteArray::number(ms).constData());
        r = cli({ QStringLiteral("analyze"), path(QStringLiteral("one.csv")), QStringLiteral("--meta"), big });
        QCOMPARE(r.code, 3);
        QVERIFY2(r.err.contains("is 104857600 bytes: the most taken is 1048576 bytes"), r.err.constData());

        // Invalid UTF-8, at its byte: 0xFF after `{"plate": "粤B` (11 + 3 + 1 bytes), an overlong
        // '/' (C0 AF), a surrogate (ED A0 80), a sequence cut off at the end.
        const std::vector<std::pair<QByteArray, int>> bad {
            { QByteArray("{\"plate\": \"\xE7\xB2\xA4" "B\xFF" "12345\"}"), 15 },
            { QByteArray("{\"plate\": \"a\xC0\xAF\"}"), 12 },
            { QByteArray("{\"make_model\": \"\xED\xA0\x80\"}"), 16 },
            { QByteArray("{\"plate\": \"\xE7\xB2"), 11 },
        };
        for (const auto &[bytes, offset] : bad) {
            writeJson(QStringLiteral("bad-utf8.json"), bytes);
            r = add(path(QStringLiteral("bad-utf8.json")));
            QCOMPARE(r.code, 3);
            QVERIFY2(r.err.contains(path(QStringLiteral("bad-utf8.json")).toUtf8() + " is not UTF-8 text")
                         && r.err.contains(QByteArray("(at byte ") + QByteArray::number(offset) + ')'),
                     r.err.constData());
        }
        // A NUL (\u0000 in JSON) in a text: refused naming the field and where.
        writeJson(QStringLiteral("nul.json"), R"({"plate": "粤B\u000012345"})");
        r = add(path(QStringLiteral("nul.json")));
        QCOMPARE(r.code, 3);
        QVERIFY2(r.err.contains("plate is not UTF-8 text without NUL characters (at byte 4)"), r.err.constData());
        // A station name of 201 characters (the most is 200), in the record's station data.
        writeJson(QStringLiteral("station.json"), "{\"station\": \"" + QByteArray(201, 'S') + "\"}");
        r = add(path(QStringLiteral("station.json")));
        QCOMPARE(r.code, 3);
        QVERIFY2(r.err.contains("station has 201 characters: the most taken is 200"), r.err.constData());
        QVERIFY(!QFileInfo::exists(d));
    }

    void aNewFolderArchiveIsTheOwnersAlone()
    {
        // --db DIR/archive.sqlite of a new archive: that file in DIR (docs/archive.md).
        const QString dir = path(QStringLiteral("bydb"));
        const QString file = dir + QStringLiteral("/archive.sqlite");
        Run r = cli(QStringList { QStringLiteral("archive"), QStringLiteral("add"), path(QStringLiteral("one.csv")),
                                  QStringLiteral("--db"), file }
                    + evaluation());
        QVERIFY2(r.code == 0, r.err.constData());
        QVERIFY(QFileInfo(file).isFile());
        QVERIFY(!QFileInfo::exists(file + QStringLiteral("/archive.sqlite")));
        // Folder 0700, database (and its journal files) 0600, the store's files 0400.
        QCOMPARE(modeOf(dir), 0700);
        QCOMPARE(modeOf(file), 0600);
        for (const char *journal : { "-wal", "-shm" })
            if (QFileInfo::exists(file + QLatin1String(journal)))
                QCOMPARE(modeOf(file + QLatin1String(journal)), 0600);
        const QStringList first = storeFiles(dir);
#ifdef BRAKELAB_CLI_PRINTS_RECORD
        QCOMPARE(first.size(), 2); // the log and the record
#else
        QCOMPARE(first.size(), 1); // the log (this brakelab-cli prints no record)
#endif
        for (const QString &f : first)
            QCOMPARE(modeOf(f), 0400);
        QCOMPARE(modeOf(QFileInfo(first.front()).absolutePath()), 0700);
        // The folder and the file name one archive.
        for (const QString &db : { dir, file }) {
            r = cli({ QStringLiteral("archive"), QStringLiteral("list"), QStringLiteral("--json"), QStringLiteral("--db"), db });
            QCOMPARE(r.code, 0);
            QCOMPARE(QJsonDocument::fromJson(r.out).object().value(QLatin1String("tests")).toArray().size(), 1);
        }
        r = cli({ QStringLiteral("archive"), QStringLiteral("verify"), QStringLiteral("--db"), dir });
        QCOMPARE(r.code, 0);
        QCOMPARE(r.err, QByteArray()); // owner-only: no notice

        // An existing archive that its station opened to others keeps its mode, and the new files
        // of its store are readable where the archive is; verify gives a notice (exit 0).
        QVERIFY(QFile::setPermissions(dir, QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner
                                               | QFileDevice::ReadGroup | QFileDevice::ExeGroup
                                               | QFileDevice::ReadOther | QFileDevice::ExeOther));
        r = cli(QStringList { QStringLiteral("archive"), QStringLiteral("add"), path(QStringLiteral("two.csv")),
                              QStringLiteral("--db"), dir }
                + evaluation());
        QVERIFY2(r.code == 0, r.err.constData());
        QCOMPARE(modeOf(dir), 0755);
        QCOMPARE(modeOf(file), 0600);
        QStringList added = storeFiles(dir);
        for (const QString &f : first)
            added.removeAll(f);
        QCOMPARE(added.size(), first.size()); // as for the first test
        for (const QString &f : added)
            QCOMPARE(modeOf(f), 0444);
        for (const QString &f : first)
            QCOMPARE(modeOf(f), 0400);
        r = cli({ QStringLiteral("archive"), QStringLiteral("verify"), QStringLiteral("--db"), dir });
        QCOMPARE(r.code, 0);
        QVERIFY2(r.err.contains("notice: other users of this computer may read " + QDir::toNativeSeparators(dir).toUtf8()
                                + " (mode 755); `chmod 700 "),
                 r.err.constData());
        QCOMPARE(r.err.count('\n'), 1); // the database is 0600
    }

    // ---- The station key at rest (docs/archive.md) ------------------------------------------
    void keygenProtectsTheKeyAndEveryUseAsksForIt()
    {
        const QString key = path(QStringLiteral("station.key"));
        const QString keyArg = QStringLiteral("--key");
        QProcessEnvironment env = m_env;
        env.remove(QStringLiteral("BRAKELAB_KEY_PASSPHRASE"));
        env.remove(QStringLiteral("BRAKELAB_STATION_KEY"));
        // No terminal (standard input is a pipe here) and no variable: a clear error, no file.
        Run r = cli({ QStringLiteral("keygen"), QStringLiteral("-o"), key }, &env);
        QCOMPARE(r.code, 3);
        QVERIFY2(r.err.contains("BRAKELAB_KEY_PASSPHRASE") && r.err.contains("terminal"),
                 r.err.constData());
        QVERIFY(!QFileInfo::exists(key));
        // Seven characters: too short.
        env.insert(QStringLiteral("BRAKELAB_KEY_PASSPHRASE"), QStringLiteral("seven77"));
        r = cli({ QStringLiteral("keygen"), QStringLiteral("-o"), key }, &env);
        QCOMPARE(r.code, 3);
        QVERIFY2(r.err.contains("at least 8 characters"), r.err.constData());
        QVERIFY(!QFileInfo::exists(key));
        // The variable: written encrypted, at the moderate limits; the fingerprint printed.
        env.insert(QStringLiteral("BRAKELAB_KEY_PASSPHRASE"), QStringLiteral("Teststrecke 2024"));
        r = cli({ QStringLiteral("keygen"), QStringLiteral("-o"), key }, &env);
        QVERIFY2(r.code == 0, r.err.constData());
        const QString fp = QRegularExpression(QStringLiteral("SHA256(:[0-9a-f]{2}){16}"))
                               .match(QString::fromUtf8(r.out))
                               .captured(0);
        QVERIFY2(!fp.isEmpty(), r.out.constData());
        const QByteArray text = readAll(key);
        QVERIFY(text.contains("\nformat: 2\n"));
        QVERIFY(text.contains("\nopslimit: 3\nmemlimit: 268435456\n"));
        QVERIFY(!text.contains("\nsecret: "));
        QVERIFY(text.contains("\nfingerprint: " + fp.toLatin1() + '\n'));
        QVERIFY(readAll(key + QStringLiteral(".pub")).contains(fp.toLatin1()));

#ifdef BRAKELAB_CLI_PRINTS_RECORD
        // report sealed with the passphrase of the variable: the PDF carries the seal.
        const QString sealed = path(QStringLiteral("key_sealed.pdf"));
        QStringList report { QStringLiteral("report"), path(QStringLiteral("one.csv")),
                             QStringLiteral("--meta"), path(QStringLiteral("meta.json")),
                             QStringLiteral("--lang"), QStringLiteral("en"), keyArg, key,
                             QStringLiteral("-o") };
        report += evaluation();
        report.insert(report.indexOf(QStringLiteral("-o")) + 1, sealed);
        r = cli(report, &env);
        QVERIFY2(r.code == 0, r.err.constData());
        QVERIFY(QFileInfo(sealed).size() > 1000);
        QVERIFY2(!r.err.contains("notice"), r.err.constData()); // protected: no notice
        r = cli({ QStringLiteral("verify"), sealed, path(QStringLiteral("one.csv")),
                  QStringLiteral("--seal"), fp },
                &env);
        QVERIFY2(r.code == 0, (r.out + r.err).constData());

        // A wrong passphrase: exit code 3 as for the other key errors, and no PDF at all (not an
        // unsealed one).
        const QString refused = path(QStringLiteral("key_refused.pdf"));
        report.replace(report.indexOf(sealed), refused);
        env.insert(QStringLiteral("BRAKELAB_KEY_PASSPHRASE"), QStringLiteral("Teststrecke 2025"));
        r = cli(report, &env);
        QCOMPARE(r.code, 3);
        QVERIFY2(r.err.contains("wrong passphrase for the station key " + key.toUtf8()),
                 r.err.constData());
        QVERIFY(!QFileInfo::exists(refused));
        // No passphrase at all (no terminal, no variable): the same.
        env.remove(QStringLiteral("BRAKELAB_KEY_PASSPHRASE"));
        r = cli(report, &env);
        QCOMPARE(r.code, 3);
        QVERIFY2(r.err.contains("is protected by a passphrase"), r.err.constData());
        QVERIFY(!QFileInfo::exists(refused));
#endif
        // archive add with the wrong one: nothing archived unsigned.
        env.insert(QStringLiteral("BRAKELAB_KEY_PASSPHRASE"), QStringLiteral("Teststrecke 2025"));
        const QString keyDb = path(QStringLiteral("keyed_archive"));
        r = cli(QStringList { QStringLiteral("archive"), QStringLiteral("add"),
                              path(QStringLiteral("one.csv")), QStringLiteral("--db"), keyDb,
                              keyArg, key }
                    + evaluation(),
                &env);
        QCOMPARE(r.code, 3);
        QVERIFY(!QFileInfo::exists(keyDb + QStringLiteral("/archive.sqlite")));

        // --change-passphrase: the current one from BRAKELAB_KEY_PASSPHRASE, the new from
        // BRAKELAB_KEY_NEW_PASSPHRASE; a wrong current one changes nothing.
        env.insert(QStringLiteral("BRAKELAB_KEY_NEW_PASSPHRASE"), QStringLiteral("Bremsweg neu 1"));
        r = cli({ QStringLiteral("keygen"), QStringLiteral("--change-passphrase"), key }, &env);
        QCOMPARE(r.code, 3);
        QCOMPARE(readAll(key), text);
        env.insert(QStringLiteral("BRAKELAB_KEY_PASSPHRASE"), QStringLiteral("Teststrecke 2024"));
        r = cli({ QStringLiteral("keygen"), QStringLiteral("--change-passphrase"), key }, &env);
        QVERIFY2(r.code == 0, r.err.constData());
        QVERIFY(readAll(key) != text);
        auto changed = archive::StationKey::load(key, QByteArray("Bremsweg neu 1"));
        QVERIFY2(changed, changed ? "" : qPrintable(changed.error().detail));
        QCOMPARE(changed->fingerprint(), fp);
        // --protect on a protected key: refused.
        r = cli({ QStringLiteral("keygen"), QStringLiteral("--protect"), key }, &env);
        QCOMPARE(r.code, 3);
        QVERIFY2(r.err.contains("is protected already"), r.err.constData());
    }

    void anEarlierKeyStillSealsAndSaysOnceToProtectIt()
    {
        auto k = archive::StationKey::generate();
        QVERIFY(k);
        const QString key = path(QStringLiteral("plain.key"));
        QVERIFY(!k->saveUnprotected(key));
        QProcessEnvironment env = m_env;
        env.remove(QStringLiteral("BRAKELAB_KEY_PASSPHRASE"));
        const QString plainDb = path(QStringLiteral("plain_key_archive"));
        Run r = cli(QStringList { QStringLiteral("archive"), QStringLiteral("add"),
                                  path(QStringLiteral("one.csv")), QStringLiteral("--db"), plainDb,
                                  QStringLiteral("--key"), key }
                        + evaluation(),
                    &env);
        QVERIFY2(r.code == 0, r.err.constData());
        QCOMPARE(r.err.count("notice: the station key " + key.toUtf8()
                             + " is stored without a passphrase: protect it with brakelab-cli "
                               "keygen --protect "
                             + key.toUtf8()),
                 1);
        r = cli({ QStringLiteral("archive"), QStringLiteral("verify"), QStringLiteral("--db"),
                  plainDb },
                &env);
        QVERIFY2(r.code == 0 && r.out.contains(k->fingerprint().toLatin1()),
                 (r.out + r.err).constData());
        // --protect: encrypted under the variable's passphrase; the key stays the same.
        env.insert(QStringLiteral("BRAKELAB_KEY_PASSPHRASE"), QStringLiteral("protect me now"));
        r = cli({ QStringLiteral("keygen"), QStringLiteral("--protect"), key }, &env);
        QVERIFY2(r.code == 0, r.err.constData());
        QVERIFY(archive::StationKey::isProtected(key));
        QVERIFY(!readAll(key).contains("\nsecret: "));
        auto opened = archive::StationKey::load(key, QByteArray("protect me now"));
        QVERIFY(opened);
        QCOMPARE(opened->sign("m"), k->sign("m"));
    }

    void badArgumentsAndUnknownTests_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<int>("code");
        const QString d = db();
        QTest::newRow("no command") << QStringList { QStringLiteral("archive") } << 2;
        QTest::newRow("unknown command") << QStringList { QStringLiteral("archive"), QStringLiteral("burn") } << 2;
        QTest::newRow("show without id") << QStringList { QStringLiteral("archive"), QStringLiteral("show"), QStringLiteral("--db"), d } << 2;
        QTest::newRow("show bad id") << QStringList { QStringLiteral("archive"), QStringLiteral("show"), QStringLiteral("x1"), QStringLiteral("--db"), d } << 2;
        QTest::newRow("bad verdict") << QStringList { QStringLiteral("archive"), QStringLiteral("list"), QStringLiteral("--verdict"), QStringLiteral("ok"), QStringLiteral("--db"), d } << 2;
        QTest::newRow("bad date") << QStringList { QStringLiteral("archive"), QStringLiteral("list"), QStringLiteral("--from"), QStringLiteral("14.3.2025"), QStringLiteral("--db"), d } << 2;
        QTest::newRow("export without -o") << QStringList { QStringLiteral("archive"), QStringLiteral("export"), QStringLiteral("1"), QStringLiteral("--db"), d } << 2;
        QTest::newRow("add without file") << QStringList { QStringLiteral("archive"), QStringLiteral("add"), QStringLiteral("--db"), d } << 2;
        QTest::newRow("add bad preset") << QStringList { QStringLiteral("archive"), QStringLiteral("add"), QStringLiteral("x.csv"), QStringLiteral("--preset"), QStringLiteral("tank"), QStringLiteral("--db"), d } << 2;
        QTest::newRow("unknown test") << QStringList { QStringLiteral("archive"), QStringLiteral("show"), QStringLiteral("99"), QStringLiteral("--db"), d } << 3;
        QTest::newRow("unreadable log") << QStringList { QStringLiteral("archive"), QStringLiteral("add"), QStringLiteral("/nonexistent.csv"), QStringLiteral("--db"), d } << 3;
        QTest::newRow("meta not JSON") << QStringList { QStringLiteral("archive"), QStringLiteral("amend"), QStringLiteral("3"), QStringLiteral("--meta"), path(QStringLiteral("two.csv")), QStringLiteral("--db"), d } << 3;
    }
    void badArgumentsAndUnknownTests()
    {
        QFETCH(QStringList, args);
        QFETCH(int, code);
        const Run r = cli(args);
        QCOMPARE(r.code, code);
        QVERIFY(!r.err.isEmpty());
        if (code == 3)
            QCOMPARE(r.err.count('\n'), 1);
    }
};

QTEST_GUILESS_MAIN(TstCliArchive)
#include "tst_cli_archive.moc"
