// SPDX-License-Identifier: GPL-3.0-or-later
// The limits of what BrakeLab takes as text (core/report/text_limits.h, docs/archive.md,
// "Limits"): UTF-8 checked byte by byte (RFC 3629), the field limits, a META.json refused by its
// size before it is read.
#include "core/report/inspection_record.h"
#include "core/report/text_limits.h"

#include <QFile>
#include <QJsonArray>
#include <QTemporaryDir>
#include <QtTest>

using namespace brakelab::core;

class TstTextLimits : public QObject
{
    Q_OBJECT

private slots:
    void utf8IsCheckedByteByByte_data()
    {
        QTest::addColumn<QByteArray>("bytes");
        QTest::addColumn<int>("offset");
        QTest::newRow("ascii") << QByteArray("plate") << -1;
        QTest::newRow("empty") << QByteArray() << -1;
        QTest::newRow("chinese") << QByteArray("\xE7\xB2\xA4" "B") << -1;           // 粤B
        QTest::newRow("emoji") << QByteArray("a\xF0\x9F\x9A\x97") << -1;           // U+1F697
        QTest::newRow("last code point") << QByteArray("\xF4\x8F\xBF\xBF") << -1;  // U+10FFFF
        QTest::newRow("rtl mark") << QByteArray("\xE2\x80\x8F") << -1;             // U+200F
        QTest::newRow("nul byte is UTF-8") << QByteArray("a\0b", 3) << -1;
        QTest::newRow("lone continuation") << QByteArray("ab\x80") << 2;
        QTest::newRow("latin-1 e acute") << QByteArray("caf\xE9") << 3;
        QTest::newRow("overlong slash C0 AF") << QByteArray("x\xC0\xAF") << 1;
        QTest::newRow("overlong 3-byte") << QByteArray("\xE0\x80\xAF") << 0;
        QTest::newRow("overlong 4-byte") << QByteArray("\xF0\x8F\xBF\xBF") << 0;
        QTest::newRow("surrogate D800") << QByteArray("ok\xED\xA0\x80") << 2;
        QTest::newRow("above U+10FFFF") << QByteArray("\xF4\x90\x80\x80") << 0;
        QTest::newRow("F5 lead") << QByteArray("\xF5\x80\x80\x80") << 0;
        QTest::newRow("cut at the end") << QByteArray("\xE7\xB2\xA4\xE7\xB2") << 3;
        QTest::newRow("second byte not continuation") << QByteArray("\xE7" "A\xA4") << 0;
    }
    void utf8IsCheckedByteByByte()
    {
        QFETCH(QByteArray, bytes);
        QFETCH(int, offset);
        QCOMPARE(int(firstInvalidUtf8(bytes)), offset);
        // Qt's own decoder agrees: where these bytes are not UTF-8 it would read them as
        // replacement characters (the mojibake refused), and only there.
        QCOMPARE(QString::fromUtf8(bytes).contains(QChar::ReplacementCharacter), offset >= 0);
    }

    void fieldsHaveTheirLimits()
    {
        QCOMPARE(textFieldLimit(QLatin1StringView("plate")), 20);
        QCOMPARE(textFieldLimit(QLatin1StringView("vin")), 17);
        QCOMPARE(textFieldLimit(QLatin1StringView("operator")), 100);
        QCOMPARE(textFieldLimit(QLatin1StringView("nominal_speed_kmh")), 0);
        QJsonObject meta { { QLatin1String("plate"), QString(20, u'粤') },
                           { QLatin1String("station"), QString(200, u'S') } };
        QVERIFY(!checkTextFields(meta));
        meta[QLatin1String("plate")] = QString(21, u'粤');
        std::optional<Error> e = checkTextFields(meta);
        QVERIFY(e);
        QCOMPARE(e->message, MessageCode::FieldTooLong);
        QCOMPARE(e->args, QStringList({ QStringLiteral("plate"), QStringLiteral("20"), QStringLiteral("21") }));
        // An emoji counts two (UTF-16 units, as QLineEdit::maxLength counts): 10 of them fill a plate.
        meta[QLatin1String("plate")] = QString::fromUtf8("\xF0\x9F\x9A\x97").repeated(10);
        QVERIFY(!checkTextFields(meta));
        meta[QLatin1String("plate")] = QString::fromUtf8("\xF0\x9F\x9A\x97").repeated(10) + u'x';
        QCOMPARE(checkTextFields(meta)->args.at(2), QStringLiteral("21"));
        // Nested texts (the Annex A data of a heavy vehicle) have 500, named by their path.
        meta[QLatin1String("plate")] = QStringLiteral("粤B");
        meta[QLatin1String("heavy_vehicle")] = QJsonObject {
            { QLatin1String("axles"), QJsonArray { QJsonObject {}, QJsonObject { { QLatin1String("tyre"), QString(501, u't') } } } }
        };
        e = checkTextFields(meta);
        QVERIFY(e);
        QCOMPARE(e->args, QStringList({ QStringLiteral("heavy_vehicle.axles[1].tyre"), QStringLiteral("500"), QStringLiteral("501") }));
        // A NUL: the field and the byte offset of the NUL in its UTF-8.
        e = checkText(QStringLiteral("operator"), QStringLiteral("张伟") + QChar(u'\0'), 100);
        QVERIFY(e);
        QCOMPARE(e->message, MessageCode::NotUtf8);
        QCOMPARE(e->args, QStringList({ QStringLiteral("operator"), QStringLiteral("6") }));
    }

    void metaJsonIsReadWithinItsLimits()
    {
        QTemporaryDir dir;
        const QString big = dir.filePath(QStringLiteral("big.json"));
        {
            QFile f(big);
            QVERIFY(f.open(QIODevice::WriteOnly));
            QVERIFY(f.resize(kMaxMetaJsonBytes + 1)); // sparse
        }
        Result<QByteArray> r = readTextFile(big, kMaxMetaJsonBytes);
        QVERIFY(!r);
        QCOMPARE(r.error().message, MessageCode::FileTooLarge);
        QCOMPARE(r.error().args, QStringList({ big, QStringLiteral("1048576"), QStringLiteral("1048577") }));
        const QString exact = dir.filePath(QStringLiteral("exact.json"));
        {
            QFile f(exact);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(QByteArray(kMaxMetaJsonBytes, ' '));
        }
        QVERIFY(readTextFile(exact, kMaxMetaJsonBytes));
        QCOMPARE(readTextFile(dir.filePath(QStringLiteral("none.json")), kMaxMetaJsonBytes).error().message,
                 MessageCode::FileNotOpened);
        // parseRecordMeta refuses invalid UTF-8 itself too (bytes from anywhere), and long fields.
        auto m = parseRecordMeta(QByteArray("{\"operator\": \"\xD5\"}"));
        QVERIFY(!m);
        QCOMPARE(m.error().args, QStringList({ QStringLiteral("META.json"), QStringLiteral("14") }));
        m = parseRecordMeta("{\"vin\": \"LSVAB4187E20123456\"}");
        QVERIFY(!m);
        QCOMPARE(m.error().detail, QStringLiteral("vin has 18 characters: the most taken is 17"));
        m = parseRecordMeta("{\"vin\": \"LSVAB4187E2012345\", \"plate\": \"\\u202Eabc\"}");
        QVERIFY(m);
        QCOMPARE(m->first.plate, QStringLiteral("\u202Eabc"));
    }
};

QTEST_GUILESS_MAIN(TstTextLimits)
#include "tst_text_limits.moc"
