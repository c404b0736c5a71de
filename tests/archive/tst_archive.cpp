// SPDX-License-Identifier: GPL-3.0-or-later
// The station archive (core/archive, docs/archive.md): saving keeps the results exactly; search,
// filters and order; amendments and voids never change or delete what was saved; verify names
// every kind of tampering; an archive of the previous schema version opens and is upgraded.
// Every archive lives in a temporary folder.
#include "archive_test_support.h"

#include "core/analysis/result_json.h"
#include "core/archive/archive.h"
#include "core/archive/station_key.h"
#include "core/archive/archive_location.h"
#include "core/archive/sql_dialect.h"

#include <QFileInfo>
#include <QJsonDocument>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include <sys/stat.h>

using namespace brakelab;
using namespace brakelab::archive;
using brakelab::test::formFor;
using brakelab::test::sessionOf;
using brakelab::test::simulatedCsv;

namespace {

QByteArray compact(const QJsonArray &a)
{
    return QJsonDocument(a).toJson(QJsonDocument::Compact);
}

QDateTime local(int day, int hour, int minute = 0)
{
    return QDateTime(QDate(2025, 3, day), QTime(hour, minute));
}

std::unique_ptr<Archive> openOrFail(const QString &folder)
{
    auto a = Archive::open(folder);
    if (!a)
        qWarning("open failed: %s", qPrintable(a.error().detail));
    return a ? std::move(*a) : nullptr;
}

QString upperAscii(QString t)
{
    for (QChar &c : t)
        if (c.unicode() < 128)
            c = c.toUpper();
    return t;
}

QString fromCodePoints(const QList<uint> &cp)
{
    return QString::fromUcs4(reinterpret_cast<const char32_t *>(cp.constData()), cp.size());
}

/// The text search by a plain scan: the tests (newest first) whose plate, plate key, VIN, make
/// and model, operator or site, joined as search_key joins them, hold the text (upper case in
/// ASCII) or its plate key as a substring.
QList<qint64> scanFor(const std::vector<TestSummary> &all, const QString &query)
{
    const QString text = upperAscii(query.trimmed());
    const QString key = plateKey(query.trimmed());
    const QChar us(0x1f);
    QList<qint64> out;
    for (const TestSummary &t : all) {
        const QString k = upperAscii(t.plate + us + plateKey(t.plate) + us + t.vin + us
                                     + t.makeModel + us + t.operatorName + us + t.site);
        if (k.contains(text) || (!key.isEmpty() && k.contains(key)))
            out << t.id;
    }
    return out;
}

/// Every search of `texts` gives what the plain scan of every current test gives.
QStringList searchesDisagreeingWithAScan(Archive &a, const QStringList &texts)
{
    ListQuery every;
    every.limit = 1000000;
    const std::vector<TestSummary> all = *a.list(every);
    QStringList wrong;
    for (const QString &t : texts) {
        ListQuery q;
        q.limit = 1000000;
        q.text = t;
        QList<qint64> found;
        const std::vector<TestSummary> listed = *a.list(q);
        for (const TestSummary &s : listed)
            found << s.id;
        if (found != scanFor(all, t)) {
            QStringList f, w;
            for (qint64 i : found) f << QString::number(i);
            for (qint64 i : scanFor(all, t)) w << QString::number(i);
            wrong << t + QStringLiteral(" found ") + f.join(u',') + QStringLiteral(" scan ") + w.join(u',');
        }
    }
    return wrong;
}

/// The problems of a report as "kind: detail" lines.
QStringList lines(const VerifyReport &r)
{
    QStringList out;
    for (const VerifyProblem &p : r.problems)
        out << p.kind + QStringLiteral(": ") + p.detail;
    return out;
}

} // namespace

class TstArchive : public QObject
{
    Q_OBJECT

    QTemporaryDir m_tmp;
    QByteArray m_logA, m_logB, m_logFail;
    NewTest m_testA, m_testB, m_testFail;
    core::Session m_sessionA;
    int m_serial = 0;

    QString freshFolder() { return m_tmp.filePath(QStringLiteral("a%1").arg(++m_serial)); }

    NewTest testOf(const core::InspectionForm &form, const QByteArray &log, const QString &name)
    {
        const core::Session s = sessionOf({ { name, log } }, form);
        core::RecordMetadata meta;
        meta.stationName = QStringLiteral("测试检验站");
        meta.reviewer = QStringLiteral("李娜");
        // A stand-in for the printed record: the archive keeps any bytes under their hash.
        return newTestFromSession(s, meta, QByteArray("%PDF-1.4 record of ") + name.toUtf8(),
                                  QStringLiteral("zh_CN"));
    }

    /// Three tests, the first amended, the second voided: five chain entries.
    std::unique_ptr<Archive> populated(const QString &folder)
    {
        auto a = openOrFail(folder);
        if (!a)
            return nullptr;
        auto s1 = a->add(m_testA);
        auto s2 = a->add(m_testB);
        auto s3 = a->add(m_testFail);
        NewTest fixed = m_testA;
        fixed.meta[QLatin1String("plate")] = QStringLiteral("粤B·12354");
        auto s4 = a->amend(s1 ? s1->id : 0, fixed, QStringLiteral("plate misread"),
                           QStringLiteral("李娜"));
        auto v = a->voidTest(s2 ? s2->id : 0, QStringLiteral("pedal switch loose"),
                             QStringLiteral("李娜"));
        if (!s1 || !s2 || !s3 || !s4 || !v)
            return nullptr;
        return a;
    }

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QVERIFY(m_tmp.isValid());
        m_logA = simulatedCsv(2, 11);
        m_logB = simulatedCsv(1, 12);
        m_logFail = simulatedCsv(1, 13, 20, 5.0); // MFDD about 5 m/s^2: below the 6.2 limit
        m_sessionA = sessionOf({ { QStringLiteral("lane2-0915.csv"), m_logA } },
                               formFor(QStringLiteral("粤B·12345"), QStringLiteral("LSVAB4187E2012345"),
                                       QStringLiteral("张伟"), local(14, 9, 15)));
        m_testA = testOf(m_sessionA.form, m_logA, QStringLiteral("lane2-0915.csv"));
        m_testB = testOf(formFor(QStringLiteral("鄂A·D6789"), QStringLiteral("LFV2A21K6A3000001"),
                                 QStringLiteral("王芳"), local(14, 10, 2), QStringLiteral("Demo van"),
                                 QStringLiteral("Lane 1")),
                         m_logB, QStringLiteral("lane1-1002.csv"));
        m_testFail = testOf(formFor(QStringLiteral("川C 00077"), QStringLiteral("LGBH52E05KY000777"),
                                    QStringLiteral("张伟"), local(20, 16, 40)),
                            m_logFail, QStringLiteral("lane2-1640.csv"));
        QCOMPARE(testVerdict(m_testA.analysis), QStringLiteral("pass"));
        QCOMPARE(testVerdict(m_testFail.analysis), QStringLiteral("fail"));
    }

    // ---- Saving keeps the results exactly -------------------------------------------------
    void savedTestReadsBackIdentically()
    {
        const QString folder = freshFolder();
        auto a = openOrFail(folder);
        QVERIFY(a);
        QCOMPARE(a->schemaVersion(), currentSchemaVersion());
        auto saved = a->add(m_testA);
        QVERIFY2(saved, qPrintable(saved ? QString() : saved.error().detail));
        QCOMPARE(saved->id, qint64(1));
        QCOMPARE(saved->version, 1);

        auto v = a->version(saved->id);
        QVERIFY(v);
        // The runs exactly as analyze --json gives them for this log and form.
        QJsonArray expected;
        for (const core::SessionSource &s : m_sessionA.sources())
            for (const QJsonValue &r : core::analysisToJson(s.analysis).value(QLatin1String("runs")).toArray())
                expected.append(r);
        QCOMPARE(expected.size(), 2);
        QCOMPARE(compact(v->runs()), compact(expected));
        QCOMPARE(v->meta().value(QLatin1String("plate")).toString(), QStringLiteral("粤B·12345"));
        QCOMPARE(v->meta().value(QLatin1String("station")).toString(), QStringLiteral("测试检验站"));
        QCOMPARE(v->meta().value(QLatin1String("operator")).toString(), QStringLiteral("张伟"));
        QCOMPARE(v->settings().value(QLatin1String("filter")).toString(), QStringLiteral("iso15037"));
        QCOMPARE(v->settings().value(QLatin1String("limits")).toObject().value(QLatin1String("id")).toString(),
                 QStringLiteral("passenger-unladen"));
        // The receiver's certificate values the uncertainty was evaluated with (Table 1 here).
        QCOMPARE(v->settings().value(QLatin1String("uncertainty")).toObject().value(QLatin1String("budget"))
                     .toObject().value(QLatin1String("position_mpe_m")).toDouble(),
                 0.025);
        QCOMPARE(v->verdict(), QStringLiteral("pass"));
        // The content is kept as hashed.
        QCOMPARE(core::sha256Hex(v->content), v->sha256Hex);
        QCOMPARE(v->sha256Hex, saved->sha256Hex);

        // The log and the record in the store, byte for byte, read-only.
        QCOMPARE(int(v->files.size()), 2);
        QCOMPARE(v->files[0].role, QStringLiteral("log"));
        QCOMPARE(v->files[0].name, QStringLiteral("lane2-0915.csv"));
        auto bytes = a->fileBytes(v->files[0]);
        QVERIFY(bytes);
        QCOMPARE(*bytes, m_logA);
        QCOMPARE(v->files[1].role, QStringLiteral("record"));
        QVERIFY(a->fileBytes(v->files[1])->startsWith("%PDF"));
        const QString stored = a->store().pathOf(v->files[0].sha256Hex);
        struct stat st {};
        QCOMPARE(::stat(QFile::encodeName(stored).constData(), &st), 0);
        QCOMPARE(int(st.st_mode & 0777), 0400); // a new archive is the owner's alone

        // The same log in a second test is stored once.
        NewTest again = m_testA;
        again.meta[QLatin1String("plate")] = QStringLiteral("粤B·99999");
        again.files.pop_back(); // no record
        QVERIFY(a->add(again));
        QDir store(folder + QStringLiteral("/store"));
        int storedFiles = 0;
        for (const QString &d1 : store.entryList(QDir::Dirs | QDir::NoDotAndDotDot))
            if (d1 != QLatin1String("tmp"))
                for (const QString &d2 : QDir(store.filePath(d1)).entryList(QDir::Dirs | QDir::NoDotAndDotDot))
                    storedFiles += int(QDir(store.filePath(d1 + u'/' + d2)).entryList(QDir::Files).size());
        QCOMPARE(storedFiles, 2);
        QVERIFY(a->verify().intact());
    }

    void logReadFromItsPathMustStillMatchItsHash()
    {
        auto a = openOrFail(freshFolder());
        QVERIFY(a);
        const QString path = m_tmp.filePath(QStringLiteral("big.csv"));
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(m_logB);
        f.close();
        NewTest t = m_testB;
        t.files[0].bytes.clear();
        t.files[0].path = path;
        QVERIFY(a->add(t));
        // The file changed on disk after it was evaluated: refused, nothing saved.
        QVERIFY(f.open(QIODevice::Append));
        f.write("# appended\n");
        f.close();
        NewTest changed = t;
        changed.files[0].sha256Hex = core::sha256Hex(m_logA); // a hash of other bytes
        auto r = a->add(changed);
        QVERIFY(!r);
        QCOMPARE(r.error().code, ArchiveErrorCode::StoreMismatch);
        QVERIFY(r.error().detail.contains(QStringLiteral("changed since it was read")));
        QCOMPARE(a->list({})->size(), std::size_t(1));
    }

    void refusesATestWithoutLogs()
    {
        auto a = openOrFail(freshFolder());
        QVERIFY(a);
        NewTest t = m_testA;
        t.files.erase(t.files.begin());
        auto r = a->add(t);
        QVERIFY(!r);
        QCOMPARE(r.error().code, ArchiveErrorCode::InvalidInput);
        // brakelab-cli's English as before; the code for the desktop application's words.
        QCOMPARE(r.error().detail, QStringLiteral("a test needs at least one log"));
        QCOMPARE(r.error().message, core::MessageCode::ArchiveNoLog);
    }

    // ---- Finding tests ---------------------------------------------------------------------
    void listIsNewestFirstWithSearchAndFilters()
    {
        auto a = populated(freshFolder());
        QVERIFY(a);
        // Ids: 1 A (replaced by 4), 2 B (void), 3 fail, 4 A amended.
        auto all = a->list({});
        QVERIFY(all);
        QCOMPARE(int(all->size()), 3);
        QCOMPARE(all->at(0).id, qint64(3)); // 20 March
        QCOMPARE(all->at(1).id, qint64(2)); // 14 March 10:02
        QCOMPARE(all->at(2).id, qint64(4)); // 14 March 09:15, version 2 of test 1
        QCOMPARE(all->at(2).version, 2);
        QCOMPARE(all->at(2).testId, qint64(1));
        QCOMPARE(all->at(2).plate, QStringLiteral("粤B·12354"));
        QVERIFY(all->at(1).voided);
        QVERIFY(!all->at(0).voided);
        QCOMPARE(all->at(0).verdict, QStringLiteral("fail"));
        QCOMPARE(all->at(0).runs, 1);
        QCOMPARE(all->at(2).runs, 2);

        auto ids = [&a](ListQuery q) {
            QList<qint64> out;
            auto r = a->list(q);
            if (r)
                for (const TestSummary &t : *r)
                    out << t.id;
            return out;
        };
        ListQuery q;
        // Plate prefix, without the dot and in any case: the current plate only.
        q.plate = QStringLiteral("粤b1235");
        QCOMPARE(ids(q), QList<qint64>({ 4 }));
        q.plate = QStringLiteral("粤B·12345"); // the corrected plate replaced it
        QCOMPARE(ids(q), QList<qint64>());
        q.plate = QStringLiteral("川C0");
        QCOMPARE(ids(q), QList<qint64>({ 3 }));
        // VIN substring (index and short form).
        q = {};
        q.vin = QStringLiteral("a3000");
        QCOMPARE(ids(q), QList<qint64>({ 2 }));
        q.vin = QStringLiteral("77");
        QCOMPARE(ids(q), QList<qint64>({ 3 }));
        // Text over plate, VIN, make, operator and site.
        q = {};
        q.text = QStringLiteral("张伟"); // two characters: below the trigram index
        QCOMPARE(ids(q), QList<qint64>({ 3, 4 }));
        q.text = QStringLiteral("demo van");
        QCOMPARE(ids(q), QList<qint64>({ 2 }));
        q.text = QStringLiteral("lane 1");
        QCOMPARE(ids(q), QList<qint64>({ 2 }));
        q.text = QStringLiteral("B·123");
        QCOMPARE(ids(q), QList<qint64>({ 4 }));
        q.text = QStringLiteral("100%"); // LIKE wildcards are text
        QCOMPARE(ids(q), QList<qint64>());
        // Dates (inclusive) and verdicts.
        q = {};
        q.from = QDate(2025, 3, 14);
        q.to = QDate(2025, 3, 14);
        QCOMPARE(ids(q), QList<qint64>({ 2, 4 }));
        q.to = QDate(2025, 3, 13);
        QCOMPARE(ids(q), QList<qint64>());
        q = {};
        q.from = QDate(2025, 3, 15);
        QCOMPARE(ids(q), QList<qint64>({ 3 }));
        q = {};
        q.verdict = QStringLiteral("fail");
        QCOMPARE(ids(q), QList<qint64>({ 3 }));
        q.verdict = QStringLiteral("pass");
        QCOMPARE(ids(q), QList<qint64>({ 2, 4 }));
        q = {};
        q.limit = 2;
        QCOMPARE(ids(q), QList<qint64>({ 3, 2 }));
        // Earlier tests of the same vehicle (same plate or VIN), other than test 3's own.
        q = {};
        q.samePlate = QStringLiteral("粤B12354");
        QCOMPARE(ids(q), QList<qint64>({ 4 }));
        q.excludeTestId = 1;
        QCOMPARE(ids(q), QList<qint64>());
        q = {};
        q.sameVin = QStringLiteral("lgbh52e05ky000777");
        QCOMPARE(ids(q), QList<qint64>({ 3 }));
        q.samePlate = QString(); // an empty plate matches no test without plate
        q.sameVin = QStringLiteral("X");
        QCOMPARE(ids(q), QList<qint64>());
    }

    // ---- Texts of one or two characters (schema 6) ------------------------------------------
    void shortTextsAreFoundAsAScanFindsThem()
    {
        auto a = openOrFail(freshFolder());
        QVERIFY(a);
        const char *const provinces[] = { "京", "粤", "沪", "鄂" };
        const char *const operators[] = { "张伟", "王芳", "李娜" };
        const char *const sites[] = { "1 号试验道", "Lane 4", "East track" };
        const char *const makes[] = { "大众 SVW7183", "Demo van", "比亚迪 BYD7005" };
        for (int i = 0; i < 36; ++i) {
            NewTest t = m_testA;
            t.meta[QLatin1String("plate")] = QStringLiteral("%1%2·%3")
                                                 .arg(QString::fromUtf8(provinces[i % 4]))
                                                 .arg(QChar(u'A' + i % 5))
                                                 .arg(10000 + 37 * i);
            t.meta[QLatin1String("vin")] = QStringLiteral("LSV%1E2%2").arg(QChar(u'A' + i % 7)).arg(1000000 + i);
            t.meta[QLatin1String("operator")] = QString::fromUtf8(operators[i % 3]);
            t.meta[QLatin1String("test_site")] = QString::fromUtf8(sites[i % 3]);
            t.meta[QLatin1String("make_model")] = QString::fromUtf8(makes[(i / 3) % 3]);
            t.meta[QLatin1String("test_time")] = local(1 + i % 28, 8 + i % 9).toString(Qt::ISODate);
            auto saved = a->add(t);
            QVERIFY2(saved, qPrintable(saved ? QString() : saved.error().detail));
        }
        // Amended and voided tests too: the current version only, a void one listed.
        NewTest fixed = m_testA;
        fixed.meta[QLatin1String("plate")] = QStringLiteral("京Q·88888");
        fixed.meta[QLatin1String("operator")] = QStringLiteral("赵敏");
        QVERIFY(a->amend(5, fixed, QStringLiteral("plate misread"), QStringLiteral("李娜")));
        QVERIFY(a->voidTest(7, QStringLiteral("pedal switch loose"), QStringLiteral("李娜")));
        const QStringList texts {
            QStringLiteral("京A"), QStringLiteral("京a"), QStringLiteral("京"), QStringLiteral("粤"),
            QStringLiteral("张伟"), QStringLiteral("张"), QStringLiteral("赵敏"), QStringLiteral("李"),
            QStringLiteral("号试"), QStringLiteral("验道"), QStringLiteral("比"), QStringLiteral("大众"),
            QStringLiteral("A"), QStringLiteral("a"), QStringLiteral("q"), QStringLiteral("Q8"),
            QStringLiteral("4"), QStringLiteral("10"), QStringLiteral("·1"), QStringLiteral("A·"),
            QStringLiteral("·"), QStringLiteral(" 号"), QStringLiteral("an"), QStringLiteral("LS"),
            // Held by no test: characters, a pair across two fields, an astral character.
            QStringLiteral("无"), QStringLiteral("无人"), QStringLiteral("京Z"), QStringLiteral("伟1"),
            QStringLiteral("Z9"), QStringLiteral("检"), QString::fromUcs4(U"𠀀"),
            QString::fromUcs4(U"𠀀京"), QStringLiteral("%"), QStringLiteral("_"),
        };
        const QStringList wrong = searchesDisagreeingWithAScan(*a, texts);
        QVERIFY2(wrong.isEmpty(), qPrintable(wrong.join(u'\n')));
        // A few by hand: 京A is the plates 京A·… (i = 0, 20): tests 1 and 21 …
        ListQuery q;
        q.text = QStringLiteral("京A");
        QList<qint64> ids;
        const std::vector<TestSummary> listed = *a->list(q);
        for (const TestSummary &t : listed)
            ids << t.id;
        std::sort(ids.begin(), ids.end());
        QCOMPARE(ids, QList<qint64>({ 1, 21 }));
        // … and none holds 无 or 京Z; 赵敏 is the amendment alone (test 5's version 2, id 37).
        q.text = QStringLiteral("无");
        QVERIFY(a->list(q)->empty());
        q.text = QStringLiteral("京Z");
        QVERIFY(a->list(q)->empty());
        q.text = QStringLiteral("赵敏");
        QCOMPARE(int(a->list(q)->size()), 1);
        QCOMPARE(a->list(q)->front().id, qint64(37));

        // The index holds each version's characters and character pairs: those of test 1,
        // counted here from its plate, VIN, make, operator and site, each find it.
        const auto v1 = a->version(1);
        QVERIFY(v1);
        const QJsonObject m = v1->json.value(QLatin1String("meta")).toObject();
        const QChar us(0x1f);
        const QString plate = m.value(QLatin1String("plate")).toString();
        const QString key = upperAscii(plate + us + plateKey(plate) + us
                                       + m.value(QLatin1String("vin")).toString() + us
                                       + m.value(QLatin1String("make_model")).toString() + us
                                       + m.value(QLatin1String("operator")).toString() + us
                                       + m.value(QLatin1String("test_site")).toString());
        const QList<uint> cp = key.toUcs4();
        QStringList grams;
        for (qsizetype i = 0; i < cp.size(); ++i) {
            grams << fromCodePoints(cp.mid(i, 1));
            if (i + 1 < cp.size())
                grams << fromCodePoints(cp.mid(i, 2));
        }
        QVERIFY(grams.contains(QStringLiteral("京A")) && grams.contains(QString(us) + u'1'));
        const QString path = a->databasePath();
        a.reset();
        const QString name = QStringLiteral("grams");
        {
            QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), name);
            db.setDatabaseName(path);
            QVERIFY(db.open());
            QSqlQuery g(db);
            QVERIFY(g.prepare(QStringLiteral("SELECT count(*) FROM version_grams WHERE "
                                             "version_grams MATCH '\"' || hex(?) || '\"' AND rowid = 1")));
            QStringList missing;
            for (const QString &t : grams + QStringList { QStringLiteral("京B"), QStringLiteral("无") }) {
                g.addBindValue(t);
                QVERIFY(g.exec() && g.next());
                if (g.value(0).toInt() != (grams.contains(t) ? 1 : 0))
                    missing << t;
            }
            QVERIFY2(missing.isEmpty(), qPrintable(missing.join(u' ')));
            g.finish();
            db.close();
        }
        QSqlDatabase::removeDatabase(name);
    }

    void shortTextsAreFoundInAnUpgradedArchive()
    {
        const QString folder = freshFolder();
        const QString fixture = QStringLiteral(BRAKELAB_TEST_DATA_DIR "/archive-v1");
        QVERIFY(QDir().mkpath(folder));
        QCOMPARE(test::loadDump(fixture + QStringLiteral("/archive.sql"),
                                folder + QStringLiteral("/archive.sqlite")),
                 QString());
        QVERIFY(test::copyTree(fixture + QStringLiteral("/store"), folder + QStringLiteral("/store")));
        auto a = openOrFail(folder);
        QVERIFY(a);
        QCOMPARE(a->openedSchemaVersion(), 1);
        ListQuery every;
        const std::vector<TestSummary> all = *a->list(every);
        QCOMPARE(int(all.size()), 2);
        // The old rows' characters went into the table by the upgrade: each character and pair
        // of their texts is found, and only there.
        QStringList texts { QStringLiteral("无"), QStringLiteral("Q9"), QStringLiteral("·") };
        for (const TestSummary &t : all)
            for (const QString &f : { t.plate, t.vin, t.makeModel, t.operatorName, t.site }) {
                const QList<uint> cp = f.toUcs4();
                for (qsizetype i = 0; i < cp.size(); ++i) {
                    texts << fromCodePoints(cp.mid(i, 1));
                    if (i + 1 < cp.size())
                        texts << fromCodePoints(cp.mid(i, 2));
                }
            }
        const QStringList wrong = searchesDisagreeingWithAScan(*a, texts);
        QVERIFY2(wrong.isEmpty(), qPrintable(wrong.join(u'\n')));
        ListQuery q;
        q.text = QStringLiteral("粤b");
        QCOMPARE(int(a->list(q)->size()), 1);
        QVERIFY(a->verify().intact());
    }

    // ---- Size: the large parts compressed (schema 6) ----------------------------------------
    void largePartsAreKeptCompressedAndGiveTheContentBack()
    {
        const QString folder = freshFolder();
        auto a = openOrFail(folder);
        QVERIFY(a);
        auto saved = a->add(m_testA);
        QVERIFY(saved);
        const auto v = a->version(saved->id);
        QVERIFY(v);
        // Read back: the bytes hashed at the save, with every figure, check and budget.
        QCOMPARE(core::sha256Hex(v->content), saved->sha256Hex);
        QCOMPARE(compact(v->runs()), compact(flattenRuns(m_testA.analysis)));
        const QString path = a->databasePath();
        a.reset();
        QByteArray stored, parts;
        const QString name = QStringLiteral("parts");
        {
            QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), name);
            db.setDatabaseName(path);
            QVERIFY(db.open());
            QSqlQuery g(db);
            QVERIFY(g.exec(QStringLiteral("SELECT v.content, p.parts FROM versions v JOIN "
                                          "version_parts p ON p.id = v.id WHERE v.id = 1")));
            QVERIFY(g.next());
            stored = g.value(0).toString().toUtf8();
            parts = g.value(1).toByteArray();
            g.finish();
            db.close();
        }
        QSqlDatabase::removeDatabase(name);
        // Less than half of the content's bytes in all (the checks and budgets are most of it).
        QVERIFY2(stored.size() + parts.size() < v->content.size() / 2,
                 qPrintable(QStringLiteral("%1 + %2 of %3").arg(stored.size()).arg(parts.size()).arg(v->content.size())));
        QCOMPARE(Archive::wholeContent(stored, parts), v->content);
        // The stored content is JSON with the figures; each run's checks and uncertainty are 0.
        const QJsonObject json = QJsonDocument::fromJson(stored).object();
        const QJsonObject run = json.value(QLatin1String("analysis")).toArray().at(0).toObject()
                                    .value(QLatin1String("runs")).toArray().at(0).toObject();
        const QJsonObject whole = flattenRuns(v->json.value(QLatin1String("analysis")).toArray()).at(0).toObject();
        QCOMPARE(run.value(QLatin1String("checks")), QJsonValue(0));
        QCOMPARE(run.value(QLatin1String("uncertainty")), QJsonValue(0));
        QVERIFY(whole.value(QLatin1String("checks")).toArray().size() > 3);
        QCOMPARE(run.value(QLatin1String("braking_distance_m")), whole.value(QLatin1String("braking_distance_m")));
        QVERIFY(openOrFail(folder)->verify().intact());

        // A budget edited inside the compressed parts: verify names the test.
        QByteArray joined = qUncompress(parts);
        const qsizetype at = joined.indexOf("\"u\":0.");
        QVERIFY(at > 0);
        joined[at + 6] = joined.at(at + 6) == '9' ? '8' : '9';
        QCOMPARE(test::tamper(folder, { QStringLiteral("DROP TRIGGER version_parts_no_update"),
                                        QStringLiteral("UPDATE version_parts SET parts = X'%1' WHERE id = 1")
                                            .arg(QString::fromLatin1(qCompress(joined).toHex())) }),
                 QString());
        const VerifyReport r = openOrFail(folder)->verify();
        QVERIFY(lines(r).contains(QStringLiteral("content: test 1: its content does not match its SHA-256 (edited)")));
        QVERIFY(lines(r).contains(QStringLiteral("guard: the protection version_parts_no_update was removed from the database (the tables were opened for changes by hand)")));
    }

    void contentSplitsOnlyWhereItsPartsGiveItBack()
    {
        // Nothing to compress: kept whole.
        QVERIFY(!Archive::splitContent("{\"a\":1,\"b\":[2]}"));
        // A key inside a string is text, not a key; a bracket in a string is no bracket.
        const QByteArray c = "{\"a\":\"\\\"checks\\\":[1]\",\"checks\":[2,\"]\\\\\"],\"x\":{\"uncertainty\":{\"u\":3}}}";
        const auto s = Archive::splitContent(c);
        QVERIFY(s);
        QCOMPARE(s->first, QByteArray("{\"a\":\"\\\"checks\\\":[1]\",\"checks\":0,\"x\":{\"uncertainty\":0}}"));
        QCOMPARE(qUncompress(s->second), QByteArray("[2,\"]\\\\\"]\n{\"u\":3}"));
        QCOMPARE(Archive::wholeContent(s->first, s->second), c);
        // A content that holds "checks":0 itself would take a part in the wrong place: whole.
        QVERIFY(!Archive::splitContent("{\"checks\":0,\"y\":{\"checks\":[1]}}"));
        // Parts that do not fit the stored content: the stored content as it is.
        QCOMPARE(Archive::wholeContent(s->first, qCompress("[1]")), s->first);
        QCOMPARE(Archive::wholeContent(s->first, QByteArray("not zlib")), s->first);
        QCOMPARE(Archive::wholeContent(s->first, QVariant()), s->first);
    }

    void aDuplicateIsTheSameLogsWithTheSameForm()
    {
        auto a = openOrFail(freshFolder());
        QVERIFY(a);
        QVERIFY(a->add(m_testA));
        auto again = a->add(m_testA);
        QVERIFY(!again);
        QCOMPARE(again.error().code, ArchiveErrorCode::Duplicate);
        // The same logs with another form are another test, whichever text of the form differs.
        for (const char *k : { "plate", "vin", "make_model", "operator", "test_site", "station",
                               "reviewer" }) {
            NewTest other = m_testA;
            QString t = other.meta.value(QLatin1String(k)).toString();
            t.back() = t.back() == u'2' ? u'3' : u'2';
            other.meta[QLatin1String(k)] = t;
            auto s = a->add(other);
            QVERIFY2(s, qPrintable(QLatin1String(k) + u' ' + (s ? QString() : s.error().detail)));
        }
    }

    // ---- Nothing changed, nothing lost ----------------------------------------------------
    void amendmentsAndVoidsKeepEverything()
    {
        const QString folder = freshFolder();
        auto a = populated(folder);
        QVERIFY(a);
        auto v1 = a->version(1);
        auto v4 = a->version(4);
        QVERIFY(v1 && v4);
        QCOMPARE(v1->replacedBy, std::optional<qint64>(4));
        QCOMPARE(v4->previousId, std::optional<qint64>(1));
        QCOMPARE(v4->version, 2);
        QCOMPARE(v4->testId, qint64(1));
        QCOMPARE(v4->testUuid, v1->uuid);
        const QJsonObject prev = v4->json.value(QLatin1String("previous")).toObject();
        QCOMPARE(prev.value(QLatin1String("sha256")).toString().toLatin1(), v1->sha256Hex);
        QCOMPARE(v4->json.value(QLatin1String("amendment")).toObject().value(QLatin1String("reason")).toString(),
                 QStringLiteral("plate misread"));
        // The original is unchanged.
        QCOMPARE(v1->meta().value(QLatin1String("plate")).toString(), QStringLiteral("粤B·12345"));
        auto history = a->history(1);
        QVERIFY(history);
        QCOMPARE(int(history->size()), 2);
        auto v2 = a->version(2);
        QVERIFY(v2 && v2->voided);
        QCOMPARE(v2->voided->reason, QStringLiteral("pedal switch loose"));
        QCOMPARE(v2->voided->operatorName, QStringLiteral("李娜"));
        QVERIFY(v2->voided->created.isValid());

        // Refused: amending or voiding a replaced version, amending a void test, voiding twice,
        // voiding without reason, unknown ids.
        auto r1 = a->amend(1, m_testA, QString(), QString());
        QVERIFY(!r1);
        QCOMPARE(r1.error().code, ArchiveErrorCode::Conflict);
        QCOMPARE(r1.error().detail, QStringLiteral("test 1 was replaced by 4: amend 4"));
        QCOMPARE(r1.error().message, core::MessageCode::ArchiveReplacedAmend);
        QCOMPARE(r1.error().args, QStringList({ QStringLiteral("1"), QStringLiteral("4") }));
        auto r2 = a->voidTest(1, QStringLiteral("x"), QString());
        QVERIFY(!r2);
        QCOMPARE(r2.error().code, ArchiveErrorCode::Conflict);
        auto r3 = a->amend(2, m_testB, QString(), QString());
        QVERIFY(!r3);
        QCOMPARE(r3.error().code, ArchiveErrorCode::Conflict);
        auto r4 = a->voidTest(2, QStringLiteral("again"), QString());
        QVERIFY(!r4);
        QCOMPARE(r4.error().code, ArchiveErrorCode::Conflict);
        auto r5 = a->voidTest(3, QStringLiteral("  "), QString());
        QVERIFY(!r5);
        QCOMPARE(r5.error().code, ArchiveErrorCode::InvalidInput);
        QCOMPARE(a->version(99).error().code, ArchiveErrorCode::NotFound);
        QCOMPARE(a->voidTest(99, QStringLiteral("x"), QString()).error().code,
                 ArchiveErrorCode::NotFound);

        // The database itself refuses changes and deletions of saved rows.
        for (const QString &sql : { QStringLiteral("DELETE FROM versions WHERE id = 3"),
                                    QStringLiteral("UPDATE versions SET plate = 'X' WHERE id = 3"),
                                    QStringLiteral("DELETE FROM chain"),
                                    QStringLiteral("UPDATE voids SET reason = 'none'"),
                                    QStringLiteral("DELETE FROM version_files") }) {
            const QString e = test::tamper(folder, { sql });
            QVERIFY2(e.contains(QStringLiteral("never")) || e.contains(QStringLiteral("append-only")),
                     qPrintable(sql + QStringLiteral(" -> ") + e));
        }
        const VerifyReport report = a->verify();
        QVERIFY2(report.intact(), qPrintable(lines(report).join(u'\n')));
        QCOMPARE(report.entries, qint64(5));
        QCOMPARE(report.versions, qint64(4));
        QCOMPARE(report.voids, qint64(1));
        QCOMPARE(report.headHash.size(), 64);
    }

    // ---- verify names every kind of damage ------------------------------------------------
    void verifyFindsEachKindOfTampering_data()
    {
        QTest::addColumn<QStringList>("sql");
        QTest::addColumn<QString>("file");   // store file to damage: "change" / "remove" (of test 3's log)
        QTest::addColumn<QString>("kind");
        QTest::addColumn<QString>("detail"); // regular expression
        const QString off = QStringLiteral("DROP TRIGGER IF EXISTS %1");
        auto drops = [&](std::initializer_list<const char *> t) {
            QStringList s { QStringLiteral("PRAGMA foreign_keys = OFF") };
            for (const char *n : t)
                s << off.arg(QLatin1String(n));
            return s;
        };
        QTest::newRow("edited figure")
            << (drops({ "versions_no_update" })
                << QStringLiteral("UPDATE versions SET content = json_set(content, "
                                  "'$.analysis[0].runs[0].braking_distance_m', 1.5 + json_extract(content, "
                                  "'$.analysis[0].runs[0].braking_distance_m')) WHERE id = 3"))
            << QString() << "content" << "test 3: its content does not match its SHA-256 \\(edited\\)";
        QTest::newRow("content cut short (malformed JSON)")
            << (drops({ "versions_no_update" })
                << QStringLiteral("UPDATE versions SET content = substr(content, 1, length(content) - 1) "
                                  "WHERE id = 3"))
            << QString() << "content" << "test 3: its content does not match its SHA-256 \\(edited\\)";
        QTest::newRow("edited figure with its hash")
            << (drops({ "versions_no_update" })
                << QStringLiteral("UPDATE versions SET content = json_set(content, "
                                  "'$.analysis[0].runs[0].braking_distance_m', 1.5 + json_extract(content, "
                                  "'$.analysis[0].runs[0].braking_distance_m')) WHERE id = 3")
                << QStringLiteral("UPDATE versions SET sha256 = 'x' WHERE id = 3"))
            << QString() << "content" << "test 3: its content does not match its SHA-256";
        QTest::newRow("edited column")
            << (drops({ "versions_no_update" })
                << QStringLiteral("UPDATE versions SET plate = '川C 00078' WHERE id = 3"))
            << QString() << "row" << "test 3: plate '川C 00078' in the table differs from '川C 00077'";
        QTest::newRow("deleted row in the middle")
            << (drops({ "versions_no_delete", "version_files_no_delete", "chain_no_delete" })
                << QStringLiteral("DELETE FROM version_files WHERE version_id = 3")
                << QStringLiteral("DELETE FROM versions WHERE id = 3")
                << QStringLiteral("DELETE FROM chain WHERE seq = 3"))
            << QString() << "chain" << "chain entry 3 is missing \\(deleted\\)";
        QTest::newRow("deleted version, chain entry kept")
            << (drops({ "versions_no_delete", "version_files_no_delete" })
                << QStringLiteral("DELETE FROM version_files WHERE version_id = 3")
                << QStringLiteral("DELETE FROM versions WHERE id = 3"))
            << QString() << "missing_row" << "test 3 \\(chain entry 3\\) is missing \\(deleted\\)";
        QTest::newRow("deleted newest entries")
            << (drops({ "voids_no_delete", "chain_no_delete" })
                << QStringLiteral("DELETE FROM voids")
                << QStringLiteral("DELETE FROM chain WHERE seq = 5"))
            << QString() << "chain" << "chain entry 5, the newest, is missing \\(deleted\\)";
        QTest::newRow("reordered chain")
            << (drops({ "chain_no_update" })
                << QStringLiteral("UPDATE chain SET seq = -1 WHERE seq = 2")
                << QStringLiteral("UPDATE chain SET seq = 2 WHERE seq = 3")
                << QStringLiteral("UPDATE chain SET seq = 3 WHERE seq = -1"))
            << QString() << "chain"
            << "chain entry 2 does not follow the entry before it: entries were deleted, inserted or reordered";
        QTest::newRow("swapped versions")
            << (drops({ "versions_no_update" })
                << QStringLiteral("UPDATE versions SET id = -3, test_id = -3 WHERE id = 3")
                << QStringLiteral("UPDATE versions SET id = 3, test_id = 3 WHERE id = 2")
                << QStringLiteral("UPDATE versions SET id = 2, test_id = 2 WHERE id = -3"))
            << QString() << "content" << "test 2 is not the version chain entry 2 holds";
        QTest::newRow("row added by hand")
            << (drops({})
                << QStringLiteral("INSERT INTO versions SELECT 9, 'u9', 9, 'u9', 1, NULL, created_utc, "
                                  "test_date, plate, vin, make_model, operator, site, station, "
                                  "verdict, runs, content, sha256 FROM versions WHERE id = 3"))
            << QString() << "unchained" << "test 9 is in no chain entry \\(added by hand\\)";
        QTest::newRow("guard removed") << drops({ "chain_no_delete" }) << QString() << "guard"
                                       << "the protection chain_no_delete was removed";
        QTest::newRow("changed store file") << QStringList() << QStringLiteral("change")
                                            << "store_changed"
                                            << "\\(lane2-1640.csv of test 3\\) was changed: it does not match its SHA-256";
        QTest::newRow("missing store file") << QStringList() << QStringLiteral("remove")
                                            << "store_missing" << "\\(lane2-1640.csv of test 3\\) is missing";
        QTest::newRow("database corruption") << QStringList() << QStringLiteral("corrupt")
                                             << "integrity" << "^database corruption \\(SQLite integrity check\\): .*([Pp]age|[Tt]ree|index)";
    }
    void verifyFindsEachKindOfTampering()
    {
        QFETCH(QStringList, sql);
        QFETCH(QString, file);
        QFETCH(QString, kind);
        QFETCH(QString, detail);
        const QString folder = freshFolder();
        QByteArray logSha;
        {
            auto a = populated(folder);
            QVERIFY(a);
            QVERIFY(a->verify().intact());
            logSha = a->version(3)->files[0].sha256Hex;
        }
        if (!sql.isEmpty())
            QCOMPARE(test::tamper(folder, sql), QString());
        const QString stored = ContentStore(folder + QStringLiteral("/store")).pathOf(logSha);
        if (file == QLatin1String("change")) {
            QVERIFY(QFile::setPermissions(stored, QFileDevice::ReadOwner | QFileDevice::WriteOwner));
            QFile f(stored);
            QVERIFY(f.open(QIODevice::ReadWrite));
            f.seek(200);
            f.write("9"); // one digit of one epoch
            f.close();
        } else if (file == QLatin1String("remove")) {
            QVERIFY(QFile::remove(stored));
        } else if (file == QLatin1String("corrupt")) {
            // Scramble the b-tree page of an index: the file still opens, the index no longer
            // agrees with its table.
            const QString name = QStringLiteral("pages");
            int page = 0;
            {
                QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), name);
                db.setDatabaseName(folder + QStringLiteral("/archive.sqlite"));
                QVERIFY(db.open());
                QSqlQuery q(db);
                QVERIFY(q.exec(QStringLiteral("SELECT rootpage FROM sqlite_master WHERE name = "
                                              "'versions_newest'")));
                QVERIFY(q.next());
                page = q.value(0).toInt();
                q.finish();
                QVERIFY(q.exec(QStringLiteral("PRAGMA wal_checkpoint(TRUNCATE)")));
                q.finish();
                db.close();
            }
            QSqlDatabase::removeDatabase(name);
            QVERIFY(page > 1);
            QFile f(folder + QStringLiteral("/archive.sqlite"));
            QVERIFY(f.open(QIODevice::ReadWrite));
            QVERIFY(f.seek(qint64(page - 1) * 4096 + 8));
            f.write(QByteArray(4000, '\x5a'));
            f.close();
        }
        auto a = Archive::open(folder);
        QStringList found;
        if (!a) {
            // Damage that keeps the database from opening is itself reported as corruption.
            QCOMPARE(kind, QStringLiteral("integrity"));
            QCOMPARE(a.error().code, ArchiveErrorCode::Corrupt);
            return;
        }
        const VerifyReport r = (*a)->verify();
        QVERIFY2(!r.intact(), "the damage went unnoticed");
        found = lines(r);
        bool hit = false;
        for (const VerifyProblem &p : r.problems)
            hit = hit || (p.kind == kind && QRegularExpression(detail).match(p.detail).hasMatch());
        QVERIFY2(hit, qPrintable(found.join(u'\n')));
    }

    // ---- The station key -------------------------------------------------------------------
    void theStationKeyIsOwnerOnly()
    {
        const QString path = m_tmp.filePath(QStringLiteral("station.key"));
        auto k = StationKey::generate();
        QVERIFY(k);
        const QByteArray phrase = "owner only, eight+";
        QVERIFY(!k->save(path, phrase, KeyDerivationLimits::leastForTests()));
        QCOMPARE(QFileInfo(path).permissions() & (QFileDevice::ReadGroup | QFileDevice::ReadOther),
                 QFileDevice::Permissions());
        auto again = k->save(path, phrase, KeyDerivationLimits::leastForTests());
        QVERIFY(again); // never overwritten
        auto loaded = StationKey::load(path, phrase);
        QVERIFY2(loaded, loaded ? "" : qPrintable(loaded.error().detail));
        QCOMPARE(loaded->fingerprint(), k->fingerprint());
        QVERIFY(k->fingerprint().startsWith(QLatin1String("SHA256:")));
        QCOMPARE(k->fingerprint().size(), 7 + 16 * 3 - 1);
        // An Ed25519 signature checks against its message and no other.
        const QByteArray sig = loaded->sign("abc");
        QVERIFY(StationKey::verify(k->publicKey(), "abc", sig));
        QVERIFY(!StationKey::verify(k->publicKey(), "abd", sig));
        QFile::setPermissions(path, QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ReadGroup);
        auto open = StationKey::load(path, phrase);
        QVERIFY(!open);
        QCOMPARE(open.error().code, ArchiveErrorCode::PermissionDenied);
        QVERIFY(open.error().detail.contains(QLatin1String("chmod 600")));
    }

    void signedTestsAreVerifiedAndAChangedOneRefuted()
    {
        const QString folder = freshFolder();
        auto k = StationKey::generate();
        QVERIFY(k);
        auto a = openOrFail(folder);
        a->setSigningKey(*k);
        auto s1 = a->add(m_testA);
        QVERIFY(s1);
        QVERIFY(a->voidTest(s1->id, QStringLiteral("wrong car"), QStringLiteral("A")));
        auto v = a->version(s1->id);
        QVERIFY(v && v->signature);
        QVERIFY(v->signature->valid);
        QCOMPARE(v->signature->fingerprint, k->fingerprint());
        QCOMPARE(v->signature->signedUtc, v->json.value(QLatin1String("created_utc")).toString());
        VerifyReport r = a->verify();
        QVERIFY(r.intact());
        QCOMPARE(r.signatures, 2);
        QCOMPARE(int(r.signers.size()), 1);
        QCOMPARE(r.signers.begin()->first, k->fingerprint());
        QCOMPARE(r.signers.begin()->second.count, 2);
        // A test changed, its SHA-256 and its chain entry computed again, but not signed again:
        // only the signature tells.
        const QString content = QString::fromUtf8(v->content).replace(QStringLiteral("\"plate\":\""),
                                                                   QStringLiteral("\"plate\":\"X"));
        QVERIFY(content != QString::fromUtf8(v->content));
        const QByteArray sha = core::sha256Hex(content.toUtf8());
        const QByteArray hash = Archive::chainHash(Archive::genesisHash(), 1, QStringLiteral("version"), sha);
        a.reset();
        auto q = [](const QString &t) { return QString(t).replace(u'\'', QStringLiteral("''")); };
        QCOMPARE(test::tamper(folder, { QStringLiteral("DROP TRIGGER versions_no_update"),
                                        QStringLiteral("DROP TRIGGER chain_no_update"),
                                        QStringLiteral("DROP TRIGGER voids_no_update"),
                                        QStringLiteral("UPDATE versions SET content = '%1', sha256 = '%2', plate = 'X' || plate WHERE id = 1")
                                            .arg(q(content), QString::fromLatin1(sha)),
                                        QStringLiteral("UPDATE chain SET entry_sha256 = '%1', hash = '%2' WHERE seq = 1")
                                            .arg(QString::fromLatin1(sha), QString::fromLatin1(hash)) }),
                 QString());
        auto b = Archive::open(folder);
        QVERIFY(b);
        r = (*b)->verify();
        QStringList found;
        for (const VerifyProblem &p : r.problems)
            found << p.kind + QStringLiteral(": ") + p.detail;
        QVERIFY2(found.join(u'\n').contains(QStringLiteral("signature: test 1: its signature by %1").arg(k->fingerprint())),
                 qPrintable(found.join(u'\n')));
        auto changed = (*b)->version(1);
        QVERIFY(changed && changed->signature && !changed->signature->valid);
    }

    // ---- Schema versions -------------------------------------------------------------------
    void opensAndUpgradesAnArchiveOfSchemaVersion1()
    {
        const QString folder = freshFolder();
        const QString fixture = QStringLiteral(BRAKELAB_TEST_DATA_DIR "/archive-v1");
        QVERIFY(QDir().mkpath(folder));
        QCOMPARE(test::loadDump(fixture + QStringLiteral("/archive.sql"),
                                folder + QStringLiteral("/archive.sqlite")),
                 QString());
        QVERIFY(test::copyTree(fixture + QStringLiteral("/store"), folder + QStringLiteral("/store")));
        // The figures of test 3 as version 1 wrote them, straight from the dump's text.
        QFile dump(fixture + QStringLiteral("/archive.sql"));
        QVERIFY(dump.open(QIODevice::ReadOnly));
        const QString text = QString::fromUtf8(dump.readAll());
        const QRegularExpression row(QStringLiteral("INSERT INTO versions VALUES\\(3,[^\n]*'(\\{[^\n]*\\})','([0-9a-f]{64})'\\);"));
        const QRegularExpressionMatch m = row.match(text);
        QVERIFY(m.hasMatch());
        const QByteArray v1Content = m.captured(1).replace(QStringLiteral("''"), QStringLiteral("'")).toUtf8();
        const QJsonArray v1Runs = flattenRuns(QJsonDocument::fromJson(v1Content).object().value(QLatin1String("analysis")).toArray());
        QCOMPARE(v1Runs.size(), 2);
        QCOMPARE(core::sha256Hex(v1Content), m.captured(2).toLatin1());

        auto a = Archive::open(folder);
        QVERIFY2(a, qPrintable(a ? QString() : a.error().detail));
        QCOMPARE((*a)->openedSchemaVersion(), 1);
        QCOMPARE((*a)->schemaVersion(), currentSchemaVersion());
        const VerifyReport r = (*a)->verify();
        QVERIFY2(r.intact(), qPrintable(lines(r).join(u'\n')));
        QCOMPARE(r.entries, qint64(4));
        QCOMPARE(r.headHash, QByteArray("2479537a9e80817b7e97e0b0451370d5e9d830fe7ae8a0357594c63b2c900188"));
        // Read back exactly as version 1 saved it.
        auto v3 = (*a)->version(3);
        QVERIFY(v3);
        QCOMPARE(v3->content, v1Content);
        QCOMPARE(compact(v3->runs()), compact(v1Runs));
        QCOMPARE(v3->previousId, std::optional<qint64>(1));
        QVERIFY((*a)->version(2)->voided);
        // The search of version 2 works on the old rows.
        ListQuery q;
        q.plate = QStringLiteral("粤b 12354");
        auto found = (*a)->list(q);
        QVERIFY(found);
        QCOMPARE(int(found->size()), 1);
        QCOMPARE(found->front().id, qint64(3));
        q = {};
        q.text = QStringLiteral("demo van");
        QCOMPARE((*a)->list(q)->front().id, qint64(2));
        // A new save continues the old chain.
        auto s = (*a)->add(m_testB);
        QVERIFY(s);
        QCOMPARE(s->id, qint64(4));
        const VerifyReport after = (*a)->verify();
        QVERIFY2(after.intact(), qPrintable(lines(after).join(u'\n')));
        QCOMPARE(after.entries, qint64(5));
        (*a).reset();
        // Opened again: already at the current version, nothing to upgrade.
        auto again = Archive::open(folder);
        QVERIFY(again);
        QCOMPARE((*again)->openedSchemaVersion(), currentSchemaVersion());
    }

    void refusesANewerSchema()
    {
        const QString folder = freshFolder();
        QVERIFY(openOrFail(folder));
        QCOMPARE(test::tamper(folder, { QStringLiteral("UPDATE archive_meta SET value = '99' WHERE "
                                                       "key = 'schema_version'") }),
                 QString());
        auto a = Archive::open(folder);
        QVERIFY(!a);
        QCOMPARE(a.error().code, ArchiveErrorCode::NewerSchema);
        QCOMPARE(a.error().detail,
            QStringLiteral("the archive %1 was made by a newer BrakeLab (schema version 99; "
                           "this BrakeLab " BRAKELAB_VERSION " knows up to %2)")
                .arg(QDir::toNativeSeparators(folder))
                .arg(sqliteDialect().schemaVersion()));
        QCOMPARE(a.error().message, core::MessageCode::ArchiveNewerSchema);
        QCOMPARE(a.error().args.value(1), QStringLiteral("99"));
    }

    void refusesWhatIsNoArchive()
    {
        const QString folder = freshFolder();
        QVERIFY(QDir().mkpath(folder));
        QFile f(folder + QStringLiteral("/archive.sqlite"));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(QByteArray(8192, 'x'));
        f.close();
        auto a = Archive::open(folder);
        QVERIFY(!a);
        QCOMPARE(a.error().code, ArchiveErrorCode::NotAnArchive);
        // Another program's SQLite database.
        const QString other = freshFolder();
        QVERIFY(QDir().mkpath(other));
        {
            QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("other"));
            db.setDatabaseName(other + QStringLiteral("/archive.sqlite"));
            QVERIFY(db.open());
            QSqlQuery q(db);
            QVERIFY(q.exec(QStringLiteral("CREATE TABLE photos (id INTEGER)")));
            db.close();
        }
        QSqlDatabase::removeDatabase(QStringLiteral("other"));
        auto b = Archive::open(other);
        QVERIFY(!b);
        QCOMPARE(b.error().code, ArchiveErrorCode::NotAnArchive);
        QCOMPARE(b.error().detail,
            QStringLiteral("%1/archive.sqlite is a database but not a "
                           "BrakeLab archive")
                .arg(QDir::toNativeSeparators(QFileInfo(other).absoluteFilePath())));
        QCOMPARE(b.error().message, core::MessageCode::ArchiveForeignDatabase);
        // A file given as the archive.
        auto c = Archive::open(m_tmp.filePath(QStringLiteral("big.csv")));
        QVERIFY(!c);
        QCOMPARE(c.error().code, ArchiveErrorCode::NotAnArchive);
        QCOMPARE(c.error().detail,
            QStringLiteral("%1 is a file; an archive is a folder holding archive.sqlite")
                .arg(QDir::toNativeSeparators(m_tmp.filePath(QStringLiteral("big.csv")))));
    }

    // ---- Where the archive is ------------------------------------------------------------
    void locationPrecedence()
    {
        qunsetenv(ArchiveLocation::kEnvironment);
        const QString def = ArchiveLocation::defaultFolder();
        QVERIFY(def.endsWith(QStringLiteral("/archive")));
        QCOMPARE(ArchiveLocation::resolve(QString(), QString()), def);
        QCOMPARE(ArchiveLocation::resolve(QString(), QStringLiteral("/srv/a")), QStringLiteral("/srv/a"));
        qputenv(ArchiveLocation::kEnvironment, "/env/archive");
        QCOMPARE(ArchiveLocation::resolve(QString(), QStringLiteral("/srv/a")), QStringLiteral("/env/archive"));
        QCOMPARE(ArchiveLocation::resolve(QStringLiteral("/cli/db"), QStringLiteral("/srv/a")),
                 QStringLiteral("/cli/db"));
        qunsetenv(ArchiveLocation::kEnvironment);
        // A program without organisation name finds the desktop application's folder.
        QCoreApplication::setOrganizationName(QString());
        const QString cli = ArchiveLocation::defaultFolder();
        QVERIFY2(cli.endsWith(QStringLiteral("/BrakeLab/BrakeLab/archive")), qPrintable(cli));
        QCOMPARE(QCoreApplication::organizationName(), QString());
    }
};

QTEST_GUILESS_MAIN(TstArchive)
#include "tst_archive.moc"
