// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/formats/format_table.h"
#include "core/formats/frame_protocol.h"

#include <QtTest>

#include <set>

using namespace brakelab::core;
using namespace brakelab::core::formats;

/// The two format tables hold together: every row is reachable by its name and its sync bytes,
/// and what the rest of the program derives from them (names, patterns, decoders) is the rows'.
class TstFormatTable : public QObject
{
    Q_OBJECT

private slots:
    void everyLogFormatRowIsReachable()
    {
        QCOMPARE(int(logFormatTable().size()), kLogFormatCount);
        std::set<QString> names;
        for (const LogFormatRow &row : logFormatTable()) {
            const QString name = QLatin1String(row.name);
            QVERIFY2(names.insert(name).second, row.name); // each name once
            QCOMPARE(parseLogFormat(name), std::optional<LogFormat>(row.format));
            QCOMPARE(parseLogFormat(name.toUpper()), std::optional<LogFormat>(row.format));
            QCOMPARE(logFormatName(row.format), name);
            QVERIFY2(logFormatNameList().contains(name), row.name);
            // A format is read either by its decoder or as a whole.
            QVERIFY2(row.make || row.readWhole, row.name);
            QCOMPARE(bool(makeDecoder(row.format)), row.make != nullptr);
            for (const QString &p :
                 QString::fromLatin1(row.patterns).split(QLatin1Char(' '), Qt::SkipEmptyParts)) {
                QVERIFY2(p.startsWith(QLatin1String("*.")), qPrintable(p));
                QVERIFY(logFilePatterns().contains(p));
            }
        }
        QCOMPARE(parseLogFormat(u"unicore"), std::optional<LogFormat>(LogFormat::Unicore));
        QVERIFY(logFilePatterns().contains(QLatin1String("*.sbf")));
        QVERIFY(!logFormatNameList(true).contains(QLatin1String("csv")));
        // The Open dialog offers what it offered before the table.
        for (const char *p : {"*.csv", "*.nmea", "*.txt", "*.log", "*.ubx", "*.gps", "*.vbo",
                              "*.ascii", "*.bin", "*.dat"})
            QVERIFY2(logFilePatterns().contains(QLatin1String(p)), p);
    }

    void everyFrameProtocolRowIsReachable()
    {
        QCOMPARE(int(frameProtocols().size()), kFrameKindCount);
        const FrameSyncIndex &index = frameSyncIndex();
        int listed = 0;
        for (const FrameProtocol &row : frameProtocols()) {
            QVERIFY(row.handle);
            QCOMPARE(frameKindName(row.kind), row.name);
            for (const char *b = row.syncBytes; *b; ++b, ++listed)
                QCOMPARE(index.bySync[quint8(*b)], &row);
            // A row without a probe is framed by another row's probe (Unicore behind AA).
            QCOMPARE(row.probe != nullptr, *row.syncBytes != 0);
        }
        // No byte starts two rows, and the index holds nothing the rows do not list.
        int indexed = 0;
        for (const FrameProtocol *p : index.bySync)
            indexed += p ? 1 : 0;
        QCOMPARE(indexed, listed);
        for (const char c : {'$', '!', '#', '%', '\xB5', '\xD3', '\xAA'})
            QVERIFY(index.bySync[quint8(c)]);
    }
};

QTEST_GUILESS_MAIN(TstFormatTable)
#include "tst_format_table.moc"
