// SPDX-License-Identifier: GPL-3.0-or-later
// Hostile input into the archive (docs/archive.md, "Limits"), on both backends: the folder
// archive (SQLite) and the station server (the throwaway PostgreSQL of pg_test_server.h; skipped,
// saying why, without it). Texts that SQL, LIKE or the search index could take for syntax are
// saved and read back verbatim and found by their own search only; a NUL and a field above its
// limit are refused naming the field.
#include "archive_test_support.h"
#include "pg_test_server.h"

#include "core/archive/archive.h"
#include "core/report/text_limits.h"

#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <memory>

using namespace brakelab;
using namespace brakelab::archive;

namespace {

/// The texts, each in the plate (its first 20 characters), the make and model, the operator and
/// the site of a test of its own.
const QStringList &hostileTexts()
{
    static const QStringList texts {
        QStringLiteral("'; DROP TABLE tests; --"),
        QStringLiteral("%"),
        QStringLiteral("_"),
        QStringLiteral("\\"),
        QStringLiteral("粤B\u200F12345"),           // RIGHT-TO-LEFT MARK
        QStringLiteral("abc\u202Edcba"),            // RIGHT-TO-LEFT OVERRIDE
        QString::fromUtf8("\xF0\x9F\x9A\x97\xF0\x9F\x94\xA5"), // U+1F697 U+1F525: 4 bytes each
        QStringLiteral("\"x\" OR vin : \"y*\""), // the search index's query syntax
    };
    return texts;
}

NewTest makeTest(const QString &text, int seed)
{
    const core::InspectionForm form = test::formFor(
        text.left(20), QStringLiteral("LSVAB4187E20%1").arg(seed, 5, 10, QLatin1Char('0')), text,
        QDateTime(QDate(2025, 6, 1), QTime(9, seed)), text, text);
    const core::Session s = test::sessionOf(
        { { QStringLiteral("run-%1.csv").arg(seed), test::simulatedCsv(1, quint64(seed)) } }, form);
    return newTestFromSession(s, {}, QByteArray("%PDF-1.4 record ") + QByteArray::number(seed),
                              QStringLiteral("en"));
}

} // namespace

class TstArchiveHostile : public QObject
{
    Q_OBJECT

    QTemporaryDir m_tmp;
    std::unique_ptr<test::PgTestServer> m_pg;
    int m_serial = 0;

    /// A new, empty archive of the backend: "folder" or "server".
    std::unique_ptr<Archive> fresh(const QString &backend)
    {
        const QString name = QStringLiteral("hostile%1").arg(++m_serial);
        if (backend == QLatin1String("folder")) {
            auto a = Archive::open(m_tmp.filePath(name));
            return a ? std::move(*a) : nullptr;
        }
        if (!m_pg || !m_pg->available() || !m_pg->createDatabase(name))
            return nullptr;
        if (!Archive::initServer(m_pg->url(test::PgTestServer::admin(), name)))
            return nullptr;
        auto a = Archive::open(m_pg->url(test::PgTestServer::admin(), name));
        return a ? std::move(*a) : nullptr;
    }

    void backends()
    {
        QTest::addColumn<QString>("backend");
        QTest::newRow("folder") << QStringLiteral("folder");
        QTest::newRow("server") << QStringLiteral("server");
    }

    bool skipServer(const QString &backend)
    {
        return backend == QLatin1String("server") && (!m_pg || !m_pg->available());
    }

private slots:
    void initTestCase()
    {
        QVERIFY(m_tmp.isValid());
        QStandardPaths::setTestModeEnabled(true);
        m_pg = std::make_unique<test::PgTestServer>();
        if (!m_pg->available())
            qWarning("the server rows skip: %s", qPrintable(m_pg->why()));
    }

    void cleanupTestCase() { m_pg.reset(); }

    void hostileTextsAreKeptVerbatimAndFoundLiterally_data() { backends(); }
    void hostileTextsAreKeptVerbatimAndFoundLiterally()
    {
        QFETCH(QString, backend);
        if (skipServer(backend))
            QSKIP(qPrintable(QStringLiteral("no throwaway PostgreSQL server: ") + m_pg->why()));
        std::unique_ptr<Archive> a = fresh(backend);
        QVERIFY(a);
        // A plain test first: a LIKE pattern '%' or '_' taken as a wildcard would find it too.
        auto plain = a->add(makeTest(QStringLiteral("Lane 2 sedan"), 1));
        QVERIFY2(plain, plain ? "" : qPrintable(plain.error().detail));
        QMap<QString, qint64> ids;
        int seed = 10;
        for (const QString &t : hostileTexts()) {
            auto s = a->add(makeTest(t, ++seed));
            QVERIFY2(s, s ? "" : qPrintable(t + QStringLiteral(": ") + s.error().detail));
            ids[t] = s->id;
        }
        // Every table is still there, and the archive intact.
        const VerifyReport r = a->verify();
        QVERIFY2(r.intact(), r.problems.empty() ? "" : qPrintable(r.problems.front().detail));
        QCOMPARE(r.versions, qint64(hostileTexts().size() + 1));
        for (const QString &t : hostileTexts()) {
            auto v = a->version(ids[t]);
            QVERIFY(v);
            const QJsonObject meta = v->meta();
            QCOMPARE(meta.value(QLatin1String("plate")).toString(), t.left(20));
            QCOMPARE(meta.value(QLatin1String("make_model")).toString(), t);
            QCOMPARE(meta.value(QLatin1String("operator")).toString(), t);
            QCOMPARE(meta.value(QLatin1String("test_site")).toString(), t);
            // Found by its own text over every column, and by its plate: that test alone.
            ListQuery q;
            q.text = t;
            auto found = a->list(q);
            QVERIFY2(found, found ? "" : qPrintable(found.error().detail));
            QCOMPARE(int(found->size()), 1);
            QCOMPARE(found->front().id, ids[t]);
            QCOMPARE(found->front().plate, t.left(20));
            QCOMPARE(found->front().makeModel, t);
            QCOMPARE(found->front().operatorName, t);
            q = {};
            q.plate = t.left(20);
            found = a->list(q);
            QVERIFY(found);
            QCOMPARE(int(found->size()), 1);
            QCOMPARE(found->front().id, ids[t]);
        }
        // One character of a text: '\u200F' alone finds the one test that holds it.
        ListQuery q;
        q.text = QStringLiteral("\u200F");
        auto rtl = a->list(q);
        QVERIFY(rtl);
        QCOMPARE(int(rtl->size()), 1);
        QCOMPARE(rtl->front().id, ids[hostileTexts().at(4)]);
        // A NUL in a search matches nothing (no test holds one) and is no error.
        q.text = QStringLiteral("a") + QChar(u'\0') + QStringLiteral("b");
        auto nul = a->list(q);
        QVERIFY2(nul, nul ? "" : qPrintable(nul.error().detail));
        QCOMPARE(int(nul->size()), 0);
    }

    void aNulOrATooLongFieldIsRefusedNamingTheField_data() { backends(); }
    void aNulOrATooLongFieldIsRefusedNamingTheField()
    {
        QFETCH(QString, backend);
        if (skipServer(backend))
            QSKIP(qPrintable(QStringLiteral("no throwaway PostgreSQL server: ") + m_pg->why()));
        std::unique_ptr<Archive> a = fresh(backend);
        QVERIFY(a);
        // A NUL: PostgreSQL's text cannot hold it, so neither backend takes it.
        NewTest t = makeTest(QStringLiteral("ok"), 40);
        t.meta[QLatin1String("make_model")] = QStringLiteral("Demo") + QChar(u'\0') + QStringLiteral("x");
        auto s = a->add(t);
        QVERIFY(!s);
        QCOMPARE(s.error().code, ArchiveErrorCode::InvalidInput);
        QCOMPARE(s.error().message, core::MessageCode::NotUtf8);
        QCOMPARE(s.error().args, QStringList({ QStringLiteral("make_model"), QStringLiteral("4") }));
        // Nested: a note of the preparation.
        t = makeTest(QStringLiteral("ok"), 41);
        QJsonObject prep;
        prep[QLatin1String("tyres")] = QJsonObject { { QLatin1String("answer"), QStringLiteral("yes") },
                                                     { QLatin1String("note"), QStringLiteral("粤") + QChar(u'\0') } };
        t.meta[QLatin1String("preparation")] = prep;
        s = a->add(t);
        QVERIFY(!s);
        QCOMPARE(s.error().args, QStringList({ QStringLiteral("preparation.tyres.note"), QStringLiteral("3") }));
        // A plate of 21 characters (the most is 20), a VIN of 18 (17), a reason of 1001 (1000).
        t = makeTest(QStringLiteral("ok"), 42);
        t.meta[QLatin1String("plate")] = QString(21, u'粤');
        s = a->add(t);
        QVERIFY(!s);
        QCOMPARE(s.error().message, core::MessageCode::FieldTooLong);
        QCOMPARE(s.error().args, QStringList({ QStringLiteral("plate"), QStringLiteral("20"), QStringLiteral("21") }));
        QCOMPARE(s.error().detail, QStringLiteral("plate has 21 characters: the most taken is 20"));
        t.meta[QLatin1String("plate")] = QString(20, u'粤');
        t.meta[QLatin1String("vin")] = QStringLiteral("LSVAB4187E20123456");
        s = a->add(t);
        QVERIFY(!s);
        QCOMPARE(s.error().args, QStringList({ QStringLiteral("vin"), QStringLiteral("17"), QStringLiteral("18") }));
        t.meta[QLatin1String("vin")] = QStringLiteral("LSVAB4187E2012345");
        s = a->add(t);
        QVERIFY2(s, s ? "" : qPrintable(s.error().detail)); // at the limits: kept
        QCOMPARE(a->version(s->id)->meta().value(QLatin1String("plate")).toString(), QString(20, u'粤'));
        auto amended = a->amend(s->id, t, QString(1001, u'x'), QStringLiteral("张伟"));
        QVERIFY(!amended);
        QCOMPARE(amended.error().args, QStringList({ QStringLiteral("reason"), QStringLiteral("1000"), QStringLiteral("1001") }));
        auto voided = a->voidTest(s->id, QStringLiteral("wrong vehicle"), QString(101, u'x'));
        QVERIFY(!voided);
        QCOMPARE(voided.error().args, QStringList({ QStringLiteral("operator"), QStringLiteral("100"), QStringLiteral("101") }));
        // Nothing of it was saved: one test, intact.
        const VerifyReport r = a->verify();
        QVERIFY(r.intact());
        QCOMPARE(r.versions, qint64(1));
        QCOMPARE(r.voids, qint64(0));
    }

    void syncRefusesAVersionWithANulSavedBefore()
    {
        // A laptop's archive whose version holds a NUL in its table row (an earlier BrakeLab
        // took it; here written by hand): the server's text cannot hold it, so sync refuses that
        // test, naming the field, uploads the others and keeps the server's archive intact.
        if (!m_pg || !m_pg->available())
            QSKIP(qPrintable(QStringLiteral("no throwaway PostgreSQL server: ") + m_pg->why()));
        const QString folder = m_tmp.filePath(QStringLiteral("laptop-nul"));
        std::unique_ptr<Archive> server = fresh(QStringLiteral("server"));
        QVERIFY(server);
        {
            auto laptop = Archive::open(folder);
            QVERIFY(laptop);
            QVERIFY((*laptop)->add(makeTest(QStringLiteral("粤B·00001"), 50)));
            QVERIFY((*laptop)->add(makeTest(QStringLiteral("粤B·00002"), 51)));
        }
        QCOMPARE(test::tamper(folder, { QStringLiteral("DROP TRIGGER versions_no_update"),
                                        QStringLiteral("UPDATE versions SET make_model = 'Demo' || "
                                                       "char(0) || 'x' WHERE id = 1") }),
                 QString());
        auto laptop = Archive::open(folder);
        QVERIFY(laptop);
        auto report = (*laptop)->uploadTo(*server);
        QVERIFY2(report, report ? "" : qPrintable(report.error().detail));
        QCOMPARE(report->versionsUploaded, 1);
        QCOMPARE(report->refused.size(), 1);
        QVERIFY2(report->refused.front().contains(QLatin1String("test 1 (version 1) was not uploaded: make_model is not UTF-8 text without NUL characters (at byte 4)")),
                 qPrintable(report->refused.front()));
        const VerifyReport r = server->verify();
        QVERIFY2(r.intact(), r.problems.empty() ? "" : qPrintable(r.problems.front().detail));
        QCOMPARE(r.versions, qint64(1));
        auto listed = server->list({});
        QVERIFY(listed);
        QCOMPARE(int(listed->size()), 1);
        QCOMPARE(listed->front().plate, QStringLiteral("粤B·00002"));
    }
};

QTEST_GUILESS_MAIN(TstArchiveHostile)
#include "tst_archive_hostile.moc"
