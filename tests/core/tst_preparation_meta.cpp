// SPDX-License-Identifier: GPL-3.0-or-later
// The preparation of GB/T 44415-2024 clause 6 and the site of 5.2.1 / 5.2.3 in META.json
// ("preparation", docs/report.md "Preparation items") and in the session file's form
// (docs/session-file.md): read, kept through a save, and refused with the key named when an item
// or an answer is not one of the table's; a file without it reads as before.
#include "core/model/instruments.h"
#include "core/report/inspection_record.h"
#include "core/report/session.h"

#include <QJsonDocument>
#include <QtTest>

using namespace brakelab::core;

class TestPreparationMeta : public QObject
{
    Q_OBJECT

private slots:
    void metaReadsTheAnswers()
    {
        const auto m = parseRecordMeta(R"({"plate": "粤B12345", "preparation": {
            "tyres": "yes", "air_reservoir": "na", "road_surface": "",
            "coast_gear": {"answer": "no", "note": "  D gear only  "},
            "open_site": {"note": "高压线 80 m"}}})");
        QVERIFY2(m, m ? "" : qPrintable(m.error().detail));
        const PreparationRecord &p = m->first.preparation;
        QCOMPARE(p.answer(QStringLiteral("tyres")), PreparationAnswer::Yes);
        QCOMPARE(p.answer(QStringLiteral("air_reservoir")), PreparationAnswer::NotApplicable);
        QCOMPARE(p.answer(QStringLiteral("coast_gear")), PreparationAnswer::No);
        // An empty answer and a note without an answer are unanswered items.
        QCOMPARE(p.answer(QStringLiteral("road_surface")), PreparationAnswer::Unanswered);
        QCOMPARE(p.answer(QStringLiteral("open_site")), PreparationAnswer::Unanswered);
        QCOMPARE(int(p.answers.size()), 3);
        QCOMPARE(p.notes.at(QStringLiteral("coast_gear")), QStringLiteral("D gear only"));
        QCOMPARE(p.notes.at(QStringLiteral("open_site")), QStringLiteral("高压线 80 m"));
        QCOMPARE(m->first.plate, QStringLiteral("粤B12345"));

        // Through a session file and back, and into the test conditions.
        Session s;
        s.form = m->first;
        const QJsonObject json = s.toJson(QString(), 0);
        const QJsonObject saved = json.value(QLatin1String("form")).toObject()
                                      .value(QLatin1String("preparation")).toObject();
        QCOMPARE(saved.value(QLatin1String("tyres")).toString(), QStringLiteral("yes"));
        QCOMPARE(saved.value(QLatin1String("coast_gear")).toObject()
                     .value(QLatin1String("answer")).toString(),
                 QStringLiteral("no"));
        QVERIFY(!saved.contains(QLatin1String("road_surface")));
        const Result<SessionFileContent> back = parseSessionJson(QJsonDocument(json).toJson());
        QVERIFY(back);
        QVERIFY(back->form.preparation == p);
        QVERIFY(back->form == s.form);
        QVERIFY(s.conditions().station.preparation == p);
    }

    void withoutPreparationAsBefore()
    {
        // A form with nothing answered writes no "preparation" (files stay as they were) and a
        // file without it reads as an empty record.
        Session s;
        s.form.plate = QStringLiteral("粤A00001");
        const QJsonObject json = s.toJson(QString(), 0);
        QVERIFY(!json.value(QLatin1String("form")).toObject().contains(QLatin1String("preparation")));
        const Result<SessionFileContent> back = parseSessionJson(QJsonDocument(json).toJson());
        QVERIFY(back);
        QVERIFY(back->form.preparation.isEmpty());
        QVERIFY(back->form == s.form);
        const auto m = parseRecordMeta(R"({"plate": "粤A00001"})");
        QVERIFY(m);
        QVERIFY(m->first.preparation.isEmpty());
    }

    void badPreparationNamesTheKey_data()
    {
        QTest::addColumn<QByteArray>("meta");
        QTest::addColumn<int>("code");
        QTest::addColumn<QString>("detail");
        QTest::newRow("unknown item")
            << QByteArray(R"({"preparation": {"tyres": "yes", "brakes_hot": "yes"}})")
            << int(MessageCode::KeyUnknown)
            << QStringLiteral("form.preparation: unknown key 'brakes_hot'");
        QTest::newRow("unknown answer")
            << QByteArray(R"({"preparation": {"tyres": "maybe"}})") << int(MessageCode::KeyNotOneOf)
            << QStringLiteral("form.preparation.tyres must be yes, no or na");
        QTest::newRow("answer not text")
            << QByteArray(R"({"preparation": {"open_site": true}})") << int(MessageCode::KeyNotOneOf)
            << QStringLiteral("form.preparation.open_site must be yes, no or na");
        // 6.1.1 applies to every vehicle: "na" is not an answer of it.
        QTest::newRow("na where not allowed")
            << QByteArray(R"({"preparation": {"tyres": "na"}})") << int(MessageCode::KeyNotOneOf)
            << QStringLiteral("form.preparation.tyres must be yes or no");
        QTest::newRow("unknown key in an answer")
            << QByteArray(R"({"preparation": {"tyres": {"answer": "yes", "by": "Li"}}})")
            << int(MessageCode::KeyUnknown)
            << QStringLiteral("form.preparation.tyres: unknown key 'by'");
        QTest::newRow("note not text")
            << QByteArray(R"({"preparation": {"tyres": {"answer": "yes", "note": 3}}})")
            << int(MessageCode::KeyNotText) << QStringLiteral("form.preparation.tyres.note must be text");
        QTest::newRow("not an object")
            << QByteArray(R"({"preparation": ["tyres"]})") << int(MessageCode::KeyNotObject)
            << QStringLiteral("form.preparation must be an object");
    }

    void badPreparationNamesTheKey()
    {
        QFETCH(QByteArray, meta);
        QFETCH(int, code);
        QFETCH(QString, detail);
        const auto m = parseRecordMeta(meta);
        QVERIFY(!m);
        QCOMPARE(m.error().detail, detail);
        QCOMPARE(int(m.error().message), code);
        QVERIFY2(m.error().args.value(0).startsWith(QLatin1String("form.preparation")),
                 qPrintable(m.error().args.join(u'|')));
        // The session file refuses it the same way.
        QJsonObject root{{QStringLiteral("format"), QStringLiteral("brakelab-session")},
                         {QStringLiteral("version"), kSessionFileVersion},
                         {QStringLiteral("form"), QJsonDocument::fromJson(meta).object()}};
        const Result<SessionFileContent> s = parseSessionJson(QJsonDocument(root).toJson());
        QVERIFY(!s);
        QCOMPARE(s.error().detail, detail);
    }
};

QTEST_GUILESS_MAIN(TestPreparationMeta)
#include "tst_preparation_meta.moc"
