// SPDX-License-Identifier: GPL-3.0-or-later
// The archive at the scale of a busy station: 100 000 tests (two years at about 140 a day), each
// with three evaluated runs (the JSON of real evaluations of simulated 50 Hz runs), its form,
// settings and file list. Measured on that archive: a save (without the copy of the logs: their
// bytes are in the store already), search by plate prefix, by VIN substring and by text
// substring (the FTS5 trigram index, against a LIKE scan of the same columns as a peer), the
// newest 100, the size per test without logs and PDFs, and verify of everything.
// docs/benchmarks.md quotes the figures.
//
//   build/bench/bench_archive [FOLDER] [TESTS]
//   (default /tmp/brakelab-bench-archive, 100000; an archive already there is reused and
//   topped up)
#include "../archive/archive_test_support.h"

#include "core/archive/archive.h"
#include "core/archive/sql_dialect.h"

#include <QCoreApplication>
#include <QDirIterator>
#include <QElapsedTimer>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QStorageInfo>

#include <algorithm>
#include <cstdio>
#include <ctime>

using namespace brakelab;
using namespace brakelab::archive;

namespace {

struct Stats {
    double median = 0, p95 = 0, max = 0;
};

Stats stats(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    if (v.empty())
        return {};
    return { v[v.size() / 2], v[std::min(v.size() - 1, v.size() * 95 / 100)], v.back() };
}

const char *const kProvinces[] = { "粤", "鄂", "川", "京", "沪", "浙", "苏", "鲁" };
const char *const kOperators[] = { "张伟", "王芳", "李娜", "刘洋", "陈静", "杨磊", "赵敏",
                                   "黄勇", "周杰", "吴霞", "徐涛", "孙丽" };
const char *const kSites[] = { "1 号试验道", "2 号试验道", "3 号试验道", "Lane 4", "Lane 5",
                               "East track" };
const char *const kMakes[] = { "大众 SVW7183", "丰田 GTM7250", "比亚迪 BYD7005", "Demo van",
                               "五菱 LZW6470", "Demo sedan 1.5T" };

QString plateOf(int i)
{
    return QStringLiteral("%1%2·%3")
        .arg(QString::fromUtf8(kProvinces[i % 8]))
        .arg(QChar(u'A' + (i / 8) % 20))
        .arg(i % 100000, 5, 10, QLatin1Char('0'));
}

QString vinOf(int i)
{
    return QStringLiteral("LSV%1%2").arg(QChar(u'A' + i % 26)).arg(qint64(i) * 7919 % 10000000000000LL, 13, 10,
                                                                 QLatin1Char('0'));
}

/// Evaluated tests to vary: three runs each, real figures.
std::vector<NewTest> templates()
{
    std::vector<NewTest> out;
    for (int k = 0; k < 16; ++k) {
        // One in four fails (a weak brake: MFDD about 5 m/s^2 against the 6.2 limit).
        const QByteArray log = test::simulatedCsv(3, 1000 + quint64(k), 50, k % 4 == 3 ? 5.0 : 7.5);
        const core::Session s = test::sessionOf(
            { { QStringLiteral("run-%1.csv").arg(k), log } },
            test::formFor(QStringLiteral("X"), QStringLiteral("X"), QStringLiteral("X"), QDateTime()));
        core::RecordMetadata meta;
        meta.stationName = QStringLiteral("武汉市机动车安全技术检验中心");
        meta.reviewer = QStringLiteral("李娜");
        out.push_back(newTestFromSession(s, meta, QByteArray("%PDF-1.4 stand-in record ") + QByteArray::number(k),
                                         QStringLiteral("zh_CN")));
    }
    return out;
}

NewTest testOf(const std::vector<NewTest> &t, int i)
{
    NewTest n = t[std::size_t(i) % t.size()];
    n.meta[QLatin1String("plate")] = plateOf(i);
    n.meta[QLatin1String("vin")] = vinOf(i);
    n.meta[QLatin1String("operator")] = QString::fromUtf8(kOperators[i % 12]);
    n.meta[QLatin1String("test_site")] = QString::fromUtf8(kSites[i % 6]);
    n.meta[QLatin1String("make_model")] = QString::fromUtf8(kMakes[i % 6]);
    // Two years, about 140 tests a day, in order.
    const QDateTime t0(QDate(2024, 1, 1), QTime(8, 0));
    n.meta[QLatin1String("test_time")] = t0.addSecs(qint64(i) * 630).toString(Qt::ISODate);
    return n;
}

qint64 folderBytes(const QString &folder, const QString &nameFilter)
{
    qint64 n = 0;
    QDirIterator it(folder, { nameFilter }, QDir::Files);
    while (it.hasNext()) {
        it.next();
        n += it.fileInfo().size();
    }
    return n;
}

double ms(const QElapsedTimer &t)
{
    return double(t.nsecsElapsed()) / 1e6;
}

/// CPU time of this thread in ms: robust against other programs on a shared machine.
double threadCpuMs()
{
    timespec t {};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return double(t.tv_sec) * 1e3 + double(t.tv_nsec) / 1e6;
}

} // namespace

int main(int argc, char *argv[])
{
    QCoreApplication app(argc, argv);
    const QStringList args = app.arguments();
    const QString folder = args.size() > 1 ? args.at(1) : QStringLiteral("/tmp/brakelab-bench-archive");
    const int target = args.size() > 2 ? args.at(2).toInt() : 100000;
    const std::vector<NewTest> tmpl = templates();

    QElapsedTimer openTimer;
    openTimer.start();
    auto opened = Archive::open(folder);
    const double openMs = ms(openTimer);
    if (!opened) {
        std::fprintf(stderr, "cannot open %s: %s\n", qPrintable(folder), qPrintable(opened.error().detail));
        return 1;
    }
    Archive &a = **opened;
    std::printf("archive %s on %s (%s)\n", qPrintable(folder),
                QStorageInfo(folder).device().constData(), QStorageInfo(folder).fileSystemType().constData());
    std::printf("opened in %.1f s (schema %d, now %d)\n", openMs / 1000, a.openedSchemaVersion(),
                a.schemaVersion());
    std::fflush(stdout);

    // ---- Build (top up) ----------------------------------------------------------------------
    auto count = [&a] {
        ListQuery q;
        q.limit = 1;
        auto r = a.list(q);
        return r && !r->empty() ? int(r->front().id) : 0;
    };
    int have = count();
    QElapsedTimer build;
    build.start();
    const int built0 = have;
    while (have < target) {
        auto s = a.add(testOf(tmpl, have));
        if (!s) {
            std::fprintf(stderr, "save %d failed: %s\n", have, qPrintable(s.error().detail));
            return 1;
        }
        ++have;
        if (have % 5000 == 0) {
            std::printf("  built %d tests (%.1f ms per save)\n", have, ms(build) / (have - built0));
            std::fflush(stdout);
        }
    }
    std::printf("tests: %d\n", have);

    // ---- Size per test ---------------------------------------------------------------------
    {
        // Checkpoint first, so that the database file holds everything.
        const QString name = QStringLiteral("bench-size");
        {
            QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), name);
            db.setDatabaseName(a.databasePath());
            db.open();
            QSqlQuery q(db);
            q.exec(QStringLiteral("PRAGMA wal_checkpoint(TRUNCATE)"));
            q.finish();
            db.close();
        }
        QSqlDatabase::removeDatabase(name);
        const qint64 db = QFileInfo(a.databasePath()).size();
        std::printf("size: database %.1f MB = %.1f kB per test (without logs and PDFs; goal <= 30 kB); "
                    "store %.1f MB\n",
                    db / 1e6, db / 1e3 / have, folderBytes(folder + QStringLiteral("/store"), QStringLiteral("*")) / 1e6);
    }

    // ---- Save on the full archive ------------------------------------------------------------
    {
        std::vector<double> t, cpu;
        for (int i = 0; i < 200; ++i) {
            const NewTest n = testOf(tmpl, have + i);
            QElapsedTimer e;
            e.start();
            const double c0 = threadCpuMs();
            auto s = a.add(n);
            cpu.push_back(threadCpuMs() - c0);
            t.push_back(ms(e));
            if (!s)
                return 1;
        }
        have += 200;
        // The slowest saves, by CPU: a merge of the full-text indexes shows here.
        std::vector<int> order(t.size());
        for (int i = 0; i < int(order.size()); ++i)
            order[std::size_t(i)] = i;
        std::sort(order.begin(), order.end(), [&cpu](int x, int y) { return cpu[std::size_t(x)] > cpu[std::size_t(y)]; });
        std::printf("slowest saves by CPU:");
        for (int k = 0; k < 5; ++k)
            std::printf(" #%d %.1f ms (wall %.1f)", order[std::size_t(k)], cpu[std::size_t(order[std::size_t(k)])],
                        t[std::size_t(order[std::size_t(k)])]);
        std::printf("\n");
        const Stats st = stats(t), sc = stats(cpu);
        std::printf("save (logs already stored): median %.2f ms, p95 %.2f ms, max %.2f ms over 200 saves "
                    "(goal <= 20 ms); CPU median %.2f ms, p95 %.2f ms, max %.2f ms\n",
                    st.median, st.p95, st.max, sc.median, sc.p95, sc.max);
    }

    // ---- Queries ---------------------------------------------------------------------------
    auto query = [&a](const char *what, const ListQuery &q) {
        std::vector<double> t, cpu;
        std::size_t n = 0;
        for (int i = 0; i < 21; ++i) {
            QElapsedTimer e;
            e.start();
            const double c0 = threadCpuMs();
            auto r = a.list(q);
            cpu.push_back(threadCpuMs() - c0);
            t.push_back(ms(e));
            n = r ? r->size() : 0;
        }
        const Stats st = stats(t), sc = stats(cpu);
        std::printf("%-52s %6.2f ms median, %6.2f ms max (CPU %.2f / %.2f ms), %zu found\n", what,
                    st.median, st.max, sc.median, sc.max, n);
        return st.median;
    };
    // Tests that exist whatever the size: picked at fractions of it.
    const int some = have * 7 / 10, other = have * 3 / 10, third = have / 7;
    ListQuery q;
    query("newest 100 (goal <= 20 ms)", q);
    q = {};
    q.plate = plateOf(some).left(5); // "粤B·77" → normalised prefix, a handful of tests
    query("plate prefix, 4 characters", q);
    q.plate = plateOf(some);
    query("plate prefix, whole plate", q);
    q = {};
    q.vin = vinOf(other).mid(6, 8);
    const double vinFts = query("VIN substring, 8 characters (rare: index)", q);
    q.vin = QStringLiteral("LSVQ");
    query("VIN substring 'LSVQ' (1 in 26 tests: scan)", q);
    q = {};
    q.text = QStringLiteral("Demo van");
    query("text 'Demo van' (1 in 6 tests: scan)", q);
    q.text = QStringLiteral("2 号试验道");
    query("text '2 号试验道' (1 in 6 tests: scan)", q);
    q.text = plateOf(third).mid(1);
    const double textFts = query("text: a plate without province (rare: index)", q);
    q.text = QStringLiteral("Lane 9");
    query("text 'Lane 9' (in no test: index)", q);
    q.text = QStringLiteral("李娜");
    query("text '李娜' (2 characters, 1 in 12 tests: scan)", q);
    q.text = QStringLiteral("无人");
    query("text '无人' (2 characters, in no test)", q);
    q.text = QStringLiteral("无");
    query("text '无' (1 character, in no test)", q);
    q.text = QStringLiteral("京A");
    query("text '京A' (plate fragment, 1 in 160 tests)", q);
    q.text = QStringLiteral("京Z");
    query("text '京Z' (plate fragment, in no test)", q);
    q.text = QStringLiteral("张伟");
    q.from = QDate(2025, 3, 1);
    q.to = QDate(2025, 3, 31);
    query("operator '张伟' in March 2025", q);
    q = {};
    q.verdict = QStringLiteral("fail");
    query("verdict fail", q);

    // The peer: the same substring searches as a LIKE scan over the columns (no index).
    {
        const QString name = QStringLiteral("bench-peer");
        double likeVin = 0, likeText = 0;
        {
            QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), name);
            db.setDatabaseName(a.databasePath());
            db.setConnectOptions(QStringLiteral("QSQLITE_OPEN_READONLY"));
            db.open();
            auto peer = [&db](const QString &sql, const QString &pattern) {
                std::vector<double> t;
                for (int i = 0; i < 5; ++i) {
                    QSqlQuery pq(db);
                    pq.prepare(sql);
                    for (qsizetype k = 0; k < sql.count(u'?'); ++k)
                        pq.addBindValue(k + 1 == sql.count(u'?') && sql.endsWith(u'?') ? QVariant(100) : QVariant(pattern));
                    QElapsedTimer e;
                    e.start();
                    pq.exec();
                    while (pq.next()) {
                    }
                    t.push_back(ms(e));
                }
                return stats(t).median;
            };
            const QString base = sqliteDialect().list.select + QStringLiteral(" WHERE ")
                + sqliteDialect().list.current + QStringLiteral(" AND %1 ")
                + QString(sqliteDialect().list.order).replace(QStringLiteral("LIMIT ?"), QStringLiteral("LIMIT 100"));
            likeVin = peer(base.arg(QStringLiteral("v.vin LIKE ?")), u'%' + vinOf(other).mid(6, 8) + u'%');
            likeText = peer(base.arg(QStringLiteral("(v.plate LIKE ? OR v.vin LIKE ? OR v.make_model LIKE ? "
                                                    "OR v.operator LIKE ? OR v.site LIKE ?)")),
                            u'%' + plateOf(third).mid(1) + u'%');
            db.close();
        }
        QSqlDatabase::removeDatabase(name);
        std::printf("peer LIKE scan: VIN %.1f ms (index %.1fx faster), text %.1f ms (index %.1fx faster)\n",
                    likeVin, likeVin / std::max(vinFts, 0.001), likeText, likeText / std::max(textFts, 0.001));
    }

    // ---- Verify ------------------------------------------------------------------------------
    if (qEnvironmentVariableIsSet("BRAKELAB_BENCH_NO_VERIFY"))
        return 0;
    {
        QElapsedTimer e;
        e.start();
        const VerifyReport r = a.verify();
        std::printf("verify: %s, %lld entries, %lld store files, %.1f s (goal <= 60 s)\n",
                    r.intact() ? "intact" : "NOT INTACT", r.entries, r.files, ms(e) / 1000);
        for (const VerifyProblem &p : r.problems)
            std::printf("  %s: %s\n", qPrintable(p.kind), qPrintable(p.detail));
    }
    return 0;
}
