// SPDX-License-Identifier: GPL-3.0-or-later
// The messages of loading a log and of the live recorder as the operator reads them (STYLE 4: the
// core returns codes and details, the ui words them): each kind of bad file is opened in the
// main window in English and in Chinese, and its error dialog is read. In Chinese no English
// word may be left in it but format names, units and standard names.
#include "core/formats/csv_run.h"
#include "core/message.h"
#include "core/sim/braking_simulator.h"
#include "core/sim/sim_writers.h"
#include "ui/fonts.h"
#include "ui/labels.h"
#include "ui/language.h"
#include "ui/live/live_panel.h"
#include "ui/main_window.h"
#include "ui/units.h"

#include <QApplication>
#include <QDir>
#include <QLabel>
#include <QListWidget>
#include <QMessageBox>
#include <QRegularExpression>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

using namespace brakelab;
using namespace brakelab::core;
using brakelab::ui::MainWindow;

namespace {

/// The Latin words a Chinese message may keep: format and protocol names, units, standards.
const QStringList kAllowed = {
    QStringLiteral("BrakeLab"), QStringLiteral("CSV"),     QStringLiteral("NMEA"),
    QStringLiteral("UBX"),      QStringLiteral("RTCM3"),   QStringLiteral("NovAtel"),
    QStringLiteral("Unicore"),  QStringLiteral("ASCII"),   QStringLiteral("binary"),
    QStringLiteral("VBO"),      QStringLiteral("GNSS"),    QStringLiteral("RTK"),
    QStringLiteral("GB"),       QStringLiteral("T"),       QStringLiteral("s"),
    QStringLiteral("ms"),       QStringLiteral("Hz"),      QStringLiteral("data"),
    QStringLiteral("brakelab"), QStringLiteral("run"),
    // Sentence and message names, and the command that still converts a log without speed.
    QStringLiteral("GGA"),      QStringLiteral("RMC"),     QStringLiteral("VTG"),
    QStringLiteral("BESTVEL"),  QStringLiteral("NAV"),     QStringLiteral("PVT"),
    QStringLiteral("cli"),      QStringLiteral("convert"),
};

/// The Latin words of `text` that a Chinese message should not hold, after the names of the
/// files and folders it rightly names.
QStringList foreignWords(QString text, const QStringList &names)
{
    for (const QString &n : names)
        text.remove(n);
    QStringList words;
    static const QRegularExpression word(QStringLiteral("[A-Za-z]+"));
    for (auto it = word.globalMatch(text); it.hasNext();) {
        const QString w = it.next().captured();
        if (!kAllowed.contains(w))
            words << w;
    }
    return words;
}

QString writeFile(const QString &path, const QByteArray &bytes)
{
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size())
        return {};
    return path;
}

/// Opens one file in a fresh window and returns the text of the error dialog it raised.
QString loadError(const QString &path)
{
    MainWindow w;
    QStringList errors;
    w.setErrorReporter([&](const QString &, const QString &text) { errors << text; });
    QSignalSpy spy(&w, &MainWindow::loadingFinished);
    w.openFiles({path});
    if (spy.count() == 0 && !spy.wait(30000))
        return QStringLiteral("(no end of loading)");
    return errors.join(QStringLiteral("\n--\n"));
}

RecordedRun simulatedRun()
{
    sim::SimConfig cfg;
    cfg.rateHz = 20;
    cfg.runs = 1;
    cfg.seed = 3;
    return sim::simulate(cfg).run;
}

} // namespace

class TstErrorMessages : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        ui::Fonts::install();
        QCoreApplication::setOrganizationName(QStringLiteral("BrakeLabTest"));
        QCoreApplication::setApplicationName(QStringLiteral("tst_error_messages"));
        QSettings().clear();
        QVERIFY(m_dir.isValid());
    }

    void cleanupTestCase()
    {
        QSettings().clear();
        ui::Language::set(QStringLiteral("en"));
    }

    // ---- Each kind of file that cannot be loaded, in both languages -------------------------
    void loadErrors_data()
    {
        QTest::addColumn<QString>("name");
        QTest::addColumn<QByteArray>("bytes");
        QTest::addColumn<QString>("english"); ///< the English dialog holds this
        QTest::addColumn<QString>("chinese"); ///< the Chinese dialog holds this

        RecordedRun noPedal = simulatedRun();
        noPedal.pedalEvents.clear();
        const QByteArray csv = formats::writeRunCsv(simulatedRun(), true);
        const QByteArray ubx = sim::writeUbx(simulatedRun());

        QTest::newRow("empty file")
            << "empty.nmea" << QByteArray() << "The file is empty (0 bytes)." << "文件是空的";
        QTest::newRow("not a log")
            << "notes.txt" << QByteArray("Shopping list\nmilk, bread and some coffee\n").repeated(20)
            << "No receiver message BrakeLab can decode was found" << "未找到 BrakeLab 能解码的接收机报文";
        QTest::newRow("binary noise")
            << "noise.bin" << QByteArray(5000, '\xA5')
            << "5000 bytes: no receiver message" << "5000 字节：没有接收机报文";
        QTest::newRow("no pedal event")
            << "no_pedal.csv" << formats::writeRunCsv(noPedal, true)
            << "The log holds no brake-pedal event: connect the pedal switch"
            << "记录中没有制动踏板促动信号";
        QTest::newRow("truncated csv")
            << "cut.csv" << csv.left(csv.indexOf('\n') + 1)
            << "The run CSV has no column header line: the file is cut short."
            << "文件不完整";
        QTest::newRow("truncated ubx")
            << "cut.ubx" << ubx.left(60)
            << "3 messages rejected, 60 bytes unrecognised" << "3 条报文被拒收，60 字节无法识别";
        QTest::newRow("csv version")
            << "v2.csv" << QByteArray("# brakelab-run 2\ntime_s,east_m\n")
            << "The run CSV is of version 2" << "版本 2";
        QTest::newRow("vbo without data")
            << "head.vbo" << QByteArray("File created on 01/02/2024 @ 10:00:00\n[header]\nsatellites\ntime\n")
            << "no [data] section" << "[data]";
        QTest::newRow("nmea without position")
            << "gsv.nmea" << sim::nmeaSentence("GPGSV,1,1,01,05,40,083,46").repeated(30)
            << "No epoch with a position or speed was decoded" << "没有解码出带位置或速度的测量点";
        // RMC gives time, position and speed; the fix quality and the height come from GGA.
        QByteArray rmcOnly;
        for (const QByteArray &l : sim::writeNmea(simulatedRun()).split('\n'))
            if (!l.contains("GGA,"))
                rmcOnly += l + '\n';
        QTest::newRow("nmea without gga")
            << "rmc.nmea" << rmcOnly
            << "No GGA sentence: " << "没有 GGA 语句";
    }

    void loadErrors()
    {
        QFETCH(QString, name);
        QFETCH(QByteArray, bytes);
        QFETCH(QString, english);
        QFETCH(QString, chinese);
        const QString path = m_dir.filePath(name);
        QFile::remove(path);
        QVERIFY(bytes.isEmpty() ? writeFile(path, QByteArray("x")) == path && QFile(path).resize(0)
                                : writeFile(path, bytes) == path);

        ui::Language::set(QStringLiteral("en"));
        const QString en = loadError(path);
        QVERIFY2(en.startsWith(name + QStringLiteral(": ")), qPrintable(en));
        QVERIFY2(en.contains(english), qPrintable(en));

        ui::Language::set(QStringLiteral("zh_CN"));
        const QString zh = loadError(path);
        QVERIFY2(zh.contains(chinese), qPrintable(zh));
        const QStringList foreign = foreignWords(zh, {path, name});
        QVERIFY2(foreign.isEmpty(),
                 qPrintable(QStringLiteral("%1\nEnglish words: %2")
                                .arg(zh, foreign.join(QStringLiteral(", ")))));
        ui::Language::set(QStringLiteral("en"));
    }

    /// The dialog itself (the default reporter: a QMessageBox), several bad files at once, as the
    /// operator sees it; with BRAKELAB_SHOT_DIR set, grabbed to PNG in both languages.
    void dialogAsShown()
    {
        RecordedRun noPedal = simulatedRun();
        noPedal.pedalEvents.clear();
        const QStringList paths{
            writeFile(m_dir.filePath(QStringLiteral("no_pedal_event.csv")),
                      formats::writeRunCsv(noPedal, true)),
            writeFile(m_dir.filePath(QStringLiteral("photo.jpg")), QByteArray(3000, '\xA5')),
            writeFile(m_dir.filePath(QStringLiteral("cut_short.csv")),
                      QByteArrayLiteral("# brakelab-run 1\n")),
        };
        for (const QString &lang : {QStringLiteral("en"), QStringLiteral("zh_CN")}) {
            ui::Language::set(lang);
            MainWindow w;
            w.resize(1366, 768);
            w.show();
            QSignalSpy spy(&w, &MainWindow::loadingFinished);
            w.openFiles(paths);
            QVERIFY(spy.count() > 0 || spy.wait(30000));
            QMessageBox *box = nullptr;
            for (int i = 0; i < 50 && !box; ++i) {
                for (QWidget *tw : QApplication::topLevelWidgets())
                    if (auto *b = qobject_cast<QMessageBox *>(tw); b && b->isVisible())
                        box = b;
                if (!box)
                    QTest::qWait(20);
            }
            QVERIFY(box);
            const QString text = box->text();
            if (lang == QLatin1String("en")) {
                QVERIFY2(text.contains(QStringLiteral("no brake-pedal event")), qPrintable(text));
            } else {
                QVERIFY2(text.contains(QStringLiteral("制动踏板促动信号")), qPrintable(text));
                const QStringList foreign = foreignWords(
                    text + box->windowTitle(),
                    {QStringLiteral("no_pedal_event.csv"), QStringLiteral("photo.jpg"),
                     QStringLiteral("cut_short.csv")});
                QVERIFY2(foreign.isEmpty(), qPrintable(text + u'\n' + foreign.join(u' ')));
            }
            const QString shots = qEnvironmentVariable("BRAKELAB_SHOT_DIR");
            if (!shots.isEmpty()) {
                QCoreApplication::processEvents();
                box->grab().save(QDir(shots).filePath(QStringLiteral("load_error_%1.png").arg(lang)));
                w.grab().save(QDir(shots).filePath(QStringLiteral("load_window_%1.png").arg(lang)));
            }
            box->close();
        }
        ui::Language::set(QStringLiteral("en"));
    }

    void missingFile()
    {
        const QString path = m_dir.filePath(QStringLiteral("gone.ubx"));
        ui::Language::set(QStringLiteral("en"));
        QVERIFY2(loadError(path).contains(QStringLiteral("The file does not exist")),
                 qPrintable(loadError(path)));
        ui::Language::set(QStringLiteral("zh_CN"));
        const QString zh = loadError(path);
        QVERIFY2(zh.contains(QStringLiteral("文件不存在")), qPrintable(zh));
        QVERIFY2(foreignWords(zh, {path, QStringLiteral("gone.ubx")}).isEmpty(), qPrintable(zh));
        ui::Language::set(QStringLiteral("en"));
    }

    /// Every code has its words in both languages, Chinese ones without English words.
    void everyCodeTranslated()
    {
        const QStringList args{QStringLiteral("/tmp/x"), QStringLiteral("7")};
        for (int c = 1; c < kMessageCodeCount; ++c) {
            const auto code = MessageCode(c);
            ui::Language::set(QStringLiteral("en"));
            const QString en = ui::Labels::message(code, args);
            ui::Language::set(QStringLiteral("zh_CN"));
            const QString zh = ui::Labels::message(code, args);
            QVERIFY2(!en.isEmpty() && !messageText(code, args).isEmpty(), qPrintable(QString::number(c)));
            QVERIFY2(zh != en, qPrintable(en));
            QVERIFY2(foreignWords(zh, {args[0]}).isEmpty(), qPrintable(zh));
        }
        ui::Language::set(QStringLiteral("en"));
    }

    /// The CLI and the JSON keep the core's English: the same words as before.
    void coreKeepsItsEnglish()
    {
        const Error e = Error::coded(ErrorCode::NotEvaluable, MessageCode::NoPedalEvent);
        QCOMPARE(e.detail, QStringLiteral("the log holds no brake-pedal event: connect the pedal "
                                          "switch to the receiver's event input (GB/T 44415-2024 "
                                          "5.4.2.4)"));
        StreamSummary s;
        s.bytes = 100;
        s.rejected = 1;
        s.unrecognisedBytes = 4;
        s.frames = {{QStringLiteral("NMEA"), 3}};
        QCOMPARE(Error::coded(ErrorCode::Format, MessageCode::StreamNotALog, s.toArgs()).detail,
                 QStringLiteral("not a receiver log BrakeLab understands (100 bytes: 3 NMEA; 1 "
                                "rejected, 4 bytes unrecognised)"));
    }

    // ---- The live recorder's messages ------------------------------------------------------
    void liveRunNotEvaluable()
    {
        live::LiveNotice n;
        n.kind = live::LiveNotice::Kind::RunNotEvaluable;
        n.run = 3;
        n.error = Error::coded(ErrorCode::NoData, MessageCode::TooFewUsableEpochs);
        n.detail = QStringLiteral("run 3 (pedal at 12.000 s) could not be evaluated: ")
            + n.error.toString();
        ui::Language::set(QStringLiteral("en"));
        const ui::Units units;
        QCOMPARE(ui::LivePanel::noticeText(n, units),
                 QStringLiteral("Run 3 could not be evaluated: The log holds fewer than two epochs "
                                "with time, position and speed."));
        ui::Language::set(QStringLiteral("zh_CN"));
        const QString zh = ui::LivePanel::noticeText(n, units);
        QVERIFY2(zh.contains(QStringLiteral("第 3 次制动")), qPrintable(zh));
        QVERIFY2(foreignWords(zh, {}).isEmpty(), qPrintable(zh));
        ui::Language::set(QStringLiteral("en"));
    }

    void liveJournalError()
    {
        const QString dir = m_dir.filePath(QStringLiteral("rec-1"));
        live::LiveStatus st;
        st.connection = live::ConnectionState::Failed;
        st.portName = QStringLiteral("/dev/ttyS9");
        st.fault = Error::coded(ErrorCode::Io, MessageCode::JournalExists, {dir});
        st.detail = st.fault.detail;
        for (const QString &lang : {QStringLiteral("en"), QStringLiteral("zh_CN")}) {
            ui::Language::set(lang);
            ui::LivePanel panel;
            panel.showStatus(st);
            const QString row = panel.itemText(ui::LivePanel::Item::Connection);
            if (lang == QLatin1String("en")) {
                QVERIFY2(row.contains(QStringLiteral("already holds a recording")), qPrintable(row));
            } else {
                QVERIFY2(row.contains(QStringLiteral("已有一次记录")), qPrintable(row));
                QVERIFY2(foreignWords(row, {dir, st.portName}).isEmpty(), qPrintable(row));
            }
        }
        ui::Language::set(QStringLiteral("en"));
    }
};

QTEST_MAIN(TstErrorMessages)
#include "tst_error_messages.moc"
