// SPDX-License-Identifier: GPL-3.0-or-later
// The live-recording panel, headless (QT_QPA_PLATFORM=offscreen): the main window's panel records
// from a paced replay device (SerialReader::setDeviceFactory, the live API's test hook) fed with
// sim::simulate + sim::writeNmea bytes, epoch by epoch as `simulate --serial` sends them. Checked:
// the status items (RTK fixed, update rate, satellites), the warnings of a 10 Hz float-fix stream,
// the stop-without-pedal notice (no guessed run), completed runs in the session's run list with
// the core's numbers, and the start-up recovery offer of an unclosed journal.
// BRAKELAB_LIVE_SCREENSHOT=PNG also renders the window while recording (docs/images/live_en.png).
#include "../live/live_test_support.h"
#include "core/analysis/brake_analysis.h"
#include "core/formats/log_reader.h"
#include "core/live/journal.h"
#include "core/live/live_session.h"
#include "core/live/serial_ports.h"
#include "core/report/session.h"
#include "core/sim/braking_simulator.h"
#include "core/sim/sim_writers.h"
#include "ui/fonts.h"
#include "ui/language.h"
#include "ui/live/journal_recovery.h"
#include "ui/live/live_panel.h"
#include "ui/live/live_speed_chart.h"
#include "ui/main_window.h"
#include "ui/run_list_model.h"

#include <QDockWidget>
#include <QLabel>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTableView>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>

#include <atomic>
#include <cmath>
#include <memory>

using namespace brakelab;
using namespace brakelab::core;
using brakelab::ui::LivePanel;
using brakelab::ui::MainWindow;

namespace {

/// A sequential device that releases `epochsPerTick` epochs' bytes every `tickMs` (a receiver at
/// a multiple of real time). Lives in the recorder's worker thread (made by the factory there).
class PacedDevice : public QIODevice
{
public:
    PacedDevice(QByteArray bytes, std::vector<qsizetype> chunks, int epochsPerTick, int tickMs)
        : m_bytes(std::move(bytes)), m_chunks(std::move(chunks)), m_perTick(epochsPerTick)
    {
        m_timer.setInterval(tickMs);
        QObject::connect(&m_timer, &QTimer::timeout, this, [this] { tick(); });
    }
    bool isSequential() const override { return true; }
    bool open(OpenMode mode) override
    {
        const bool ok = QIODevice::open(mode);
        m_timer.start();
        return ok;
    }
    qint64 bytesAvailable() const override
    {
        return qint64(m_buffer.size()) + QIODevice::bytesAvailable();
    }

protected:
    qint64 readData(char *data, qint64 maxSize) override
    {
        const qint64 n = std::min<qint64>(maxSize, m_buffer.size());
        std::memcpy(data, m_buffer.constData(), size_t(n));
        m_buffer.remove(0, n);
        return n;
    }
    qint64 writeData(const char *, qint64) override { return -1; }

private:
    void tick()
    {
        qsizetype n = 0;
        for (int i = 0; i < m_perTick && m_next < m_chunks.size(); ++i)
            n += m_chunks[m_next++];
        if (n == 0) {
            m_timer.stop(); // the receiver goes quiet; the recorder's idle flush ends the run
            return;
        }
        m_buffer += m_bytes.mid(m_pos, n);
        m_pos += n;
        emit readyRead();
    }

    QByteArray m_bytes;
    std::vector<qsizetype> m_chunks;
    int m_perTick;
    QTimer m_timer;
    QByteArray m_buffer;
    qsizetype m_pos = 0;
    std::size_t m_next = 0;
};

/// The factory of the panel: the paced device once (a reconnect finds no device).
live::SerialReader::DeviceFactory pacedFactory(const RecordedRun &run, int epochsPerTick,
                                               int tickMs)
{
    const QByteArray bytes = sim::writeNmea(run);
    const std::vector<qsizetype> chunks = test::epochChunks(run, &sim::writeNmea);
    auto used = std::make_shared<std::atomic_bool>(false);
    return [=]() -> std::unique_ptr<QIODevice> {
        if (used->exchange(true))
            return nullptr;
        auto d = std::make_unique<PacedDevice>(bytes, chunks, epochsPerTick, tickMs);
        d->open(QIODevice::ReadOnly);
        return d;
    };
}

sim::SimConfig simConfig(double rateHz, int runs)
{
    sim::SimConfig cfg;
    cfg.rateHz = rateHz;
    cfg.runs = runs;
    cfg.seed = 11;
    return cfg;
}

/// A machine without serial ports.
class NoPorts : public live::PortEnumerator
{
public:
    QList<live::PortDescription> ports() const override { return {}; }
};

bool near(double a, double b, double tol)
{
    return std::abs(a - b) <= tol * std::max(1.0, std::abs(b));
}

} // namespace

class TstLivePanel : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        ui::Fonts::install(); // as the application does at start
        QCoreApplication::setOrganizationName(QStringLiteral("BrakeLabTest"));
        QCoreApplication::setApplicationName(QStringLiteral("tst_live_panel"));
        QSettings().clear();
        ui::Language::set(QStringLiteral("en"));
        QVERIFY(m_dir.isValid());
    }

    void recordsRunsIntoTheSession()
    {
        // Two runs at 50 Hz; the second stop has no pedal event (switch not pressed).
        sim::SimConfig cfg = simConfig(50, 2);
        cfg.missingPedalRuns = {1};
        const sim::SimulatedSession s = sim::simulate(cfg);

        MainWindow w;
        w.resize(1600, 1000);
        w.liveDock()->show();
        w.show();
        LivePanel *panel = w.livePanel();
        panel->setRecordingFolder(m_dir.filePath(QStringLiteral("rec")));
        panel->setDeviceFactory(pacedFactory(s.run, 5, 20)); // 250 epochs/s: 5x real time
        QSignalSpy runs(panel, &LivePanel::runCompleted);
        QSignalSpy notices(panel, &LivePanel::noticeRaised);
        QVERIFY(panel->start());
        QVERIFY(panel->isRecording());
        QVERIFY(!panel->startButton()->isEnabled() && panel->stopButton()->isEnabled());

        // Status items while recording.
        QVERIFY(test::waitFor(
            [&] { return panel->itemText(LivePanel::Item::Fix) == QStringLiteral("RTK fixed"); },
            10000));
        QVERIFY(test::waitFor([&] {
            return panel->itemText(LivePanel::Item::Rate) == QStringLiteral("50.0 Hz");
        }, 10000));
        QCOMPARE(panel->itemText(LivePanel::Item::Satellites), QStringLiteral("24"));
        QVERIFY(panel->itemText(LivePanel::Item::Connection).startsWith(QStringLiteral("Recording")));
        QVERIFY(panel->itemText(LivePanel::Item::Heading).contains(QStringLiteral("Dual antenna")));
        QVERIFY(panel->itemText(LivePanel::Item::CorrectionAge).contains(QStringLiteral("1.0")));
        QVERIFY(panel->itemText(LivePanel::Item::Speed).contains(QStringLiteral("km/h")));
        QVERIFY(!(panel->shownWarnings() & live::warning::kLowRate));
        QVERIFY(!(panel->shownWarnings() & live::warning::kNotRtkFixed));

        // The first run is in the session at once, selected, with the core's numbers.
        QVERIFY(runs.wait(20000));
        const live::LiveRun liveRun = runs.at(0).at(0).value<live::LiveRun>();
        QCOMPARE(w.session().runs().size(), std::size_t(1));
        QCOMPARE(w.runModel()->rowCount(), 1);
        QCOMPARE(w.currentRun(), (RunRef{0, 0}));
        QCOMPARE(w.runView()->currentIndex().row(), 0);
        const BrakeRunResult *r = w.session().run({0, 0});
        QVERIFY(r);
        QVERIFY(near(r->vA0Mps, liveRun.result.vA0Mps, 1e-4));
        QVERIFY(near(r->brakingDistanceM, liveRun.result.brakingDistanceM, 1e-3));
        QVERIFY(near(r->mfddMps2, liveRun.result.mfddMps2, 1e-3));
        QVERIFY(near(r->yawDeg, liveRun.result.yawDeg, 1e-2));
        QCOMPARE(r->valid, liveRun.result.valid);
        QVERIFY(w.session().sources()[0].path.endsWith(QStringLiteral("run-001.csv"))
                || w.session().sources()[0].path.endsWith(QStringLiteral("run-000.csv")));
        QVERIFY(panel->speedChart()->pointCount() > 50);
        // Redraws are batched: far fewer than the epoch batches (one per ~40 ms at most).
        QVERIFY(panel->speedChart()->redrawCount() > 0);

        // The stop without a pedal event is a notice, never a run.
        QVERIFY(notices.count() > 0 || notices.wait(20000));
        const live::LiveNotice n = notices.at(0).at(0).value<live::LiveNotice>();
        QCOMPARE(n.kind, live::LiveNotice::Kind::StopWithoutPedal);
        QVERIFY(panel->noticeTexts().join(u'\n').contains(
            QStringLiteral("Stop without pedal event")));
        QVERIFY(panel->noticeTexts().join(u'\n').contains(
            QStringLiteral("Was the brake pedal switch pressed?")));

        panel->stop();
        QVERIFY(test::waitFor([&] { return !panel->isRecording(); }, 10000));
        QVERIFY(panel->startButton()->isEnabled());
        QCOMPARE(w.session().runs().size(), std::size_t(1));
        QVERIFY(!live::findUnclosedJournal(panel->currentRecordingDir()));
    }

    void lowRateAndFloatFixWarn()
    {
        // 10 Hz (below the 20 Hz of 5.4.1.3) with RTK float from 2 s before the pedal on.
        sim::SimConfig cfg = simConfig(10, 1);
        cfg.floatWindows = {{0, -2.0, 1.0}};
        const sim::SimulatedSession s = sim::simulate(cfg);

        MainWindow w;
        w.liveDock()->show();
        w.show();
        LivePanel *panel = w.livePanel();
        panel->setRecordingFolder(m_dir.filePath(QStringLiteral("rec")));
        panel->setDeviceFactory(pacedFactory(s.run, 1, 20));
        QVERIFY(panel->start());
        QString floatFix, floatWarning, lowRateWarning, pedalWarning;
        connect(panel->liveSession(), &live::LiveSession::statusChanged, this,
                [&](const live::LiveStatus &st) { // after the panel's own slot
                    if (panel->warningLabel()->isHidden())
                        return;
                    if (st.warnings & live::warning::kNotRtkFixed) {
                        floatFix = panel->itemText(LivePanel::Item::Fix);
                        floatWarning = panel->warningLabel()->text();
                    }
                    if (st.warnings & live::warning::kLowRate)
                        lowRateWarning = panel->warningLabel()->text();
                    if (st.warnings & live::warning::kNoPedalInput)
                        pedalWarning = panel->warningLabel()->text();
                });
        QSignalSpy runs(panel, &LivePanel::runCompleted);
        QVERIFY(runs.wait(20000));
        QCOMPARE(floatFix, QStringLiteral("RTK float"));
        QVERIFY2(floatWarning.contains(QStringLiteral("not RTK fixed")), qPrintable(floatWarning));
        QVERIFY2(lowRateWarning.contains(QStringLiteral("below 20 Hz")),
                 qPrintable(lowRateWarning));
        QVERIFY2(pedalWarning.contains(QStringLiteral("No brake pedal event")),
                 qPrintable(pedalWarning));
        QVERIFY(panel->noticeTexts().join(u'\n').contains(QStringLiteral("left RTK fixed")));
        // The run is there, evaluated as the core does: invalid (rate, fix).
        QCOMPARE(w.runModel()->rowCount(), 1);
        QVERIFY(!w.session().run({0, 0})->valid);
        panel->stop();
        QVERIFY(test::waitFor([&] { return !panel->isRecording(); }, 10000));
    }

    void recoveryOffer()
    {
        const QString root = m_dir.filePath(QStringLiteral("recover"));
        const sim::SimulatedSession s = sim::simulate(simConfig(50, 2));
        const QByteArray bytes = sim::writeNmea(s.run);
        for (const QString &name : {QStringLiteral("a"), QStringLiteral("b")}) {
            live::Journal j;
            QVERIFY(j.open(QDir(root).filePath(name)).ok());
            QVERIFY(j.append(bytes));
            // destroyed without close(): a crash
        }
        QCOMPARE(ui::findUnclosedJournals(root).size(), 2);

        MainWindow w;
        w.livePanel()->setRecordingFolder(root);
        QStringList asked;
        w.setQuestionAsker([&](const QString &, const QString &text) {
            asked << text;
            return text.contains(QDir::toNativeSeparators(QDir(root).filePath(QStringLiteral("a"))));
        });
        QSignalSpy done(&w, &MainWindow::loadingFinished);
        QCOMPARE(w.offerJournalRecovery(), 1);
        QCOMPARE(asked.size(), 2);
        QVERIFY(asked[0].contains(QStringLiteral("not closed cleanly")));
        QVERIFY(done.count() > 0 || done.wait(20000));

        // Its runs are in the session, as the core evaluates the journal.
        const Result<RecordedRun> log = formats::readLogData(bytes, QStringLiteral("journal"));
        QVERIFY(log.ok());
        const Result<LogAnalysis> ref = analyzeLog(*log, w.session().conditions());
        QVERIFY(ref.ok());
        QCOMPARE(ref->runs.size(), std::size_t(2));
        QCOMPARE(w.runModel()->rowCount(), 2);
        for (int i = 0; i < 2; ++i) {
            const BrakeRunResult *r = w.session().run({0, i});
            QVERIFY(r);
            QCOMPARE(r->brakingDistanceM, ref->runs[std::size_t(i)].brakingDistanceM);
            QCOMPARE(r->mfddMps2, ref->runs[std::size_t(i)].mfddMps2);
        }
        // Marked recovered; the one answered "no" is still offered next time.
        QVERIFY(!live::findUnclosedJournal(QDir(root).filePath(QStringLiteral("a"))));
        QVERIFY(test::readAll(QDir(root).filePath(QStringLiteral("a/journal.idx")))
                    .contains("\"recovered\""));
        QCOMPARE(test::readAll(QDir(root).filePath(QStringLiteral("a/journal.raw"))), bytes);
        QCOMPARE(ui::findUnclosedJournals(root).size(), 1);
    }

    void receiverGoneShowsNoFixRateOrSpeed()
    {
        // After a pulled cable the last epoch (RTK fixed, 50 Hz, 46.7 km/h) describes a receiver
        // that is gone: the panel shows it disconnected, not its last values.
        ui::Language::set(QStringLiteral("en"));
        LivePanel panel;
        live::LiveStatus st;
        st.connection = live::ConnectionState::Connected;
        st.hasEpoch = true;
        st.last.fixQuality = fix::kRtkFixed;
        st.last.satellites = 18;
        st.last.speedMps = 46.7 / 3.6;
        st.updateRateHz = 50.0;
        panel.showStatus(st);
        QCOMPARE(panel.itemText(LivePanel::Item::Fix), QStringLiteral("RTK fixed"));
        QCOMPARE(panel.itemText(LivePanel::Item::Rate), QStringLiteral("50.0 Hz"));
        QCOMPARE(panel.itemText(LivePanel::Item::Speed), QStringLiteral("46.70 km/h"));
        st.connection = live::ConnectionState::Reconnecting;
        st.warnings |= live::warning::kDisconnected;
        panel.showStatus(st);
        for (LivePanel::Item i : {LivePanel::Item::Fix, LivePanel::Item::Rate,
                                  LivePanel::Item::Speed, LivePanel::Item::Satellites})
            QCOMPARE(panel.itemText(i), ui::Units::missing());
        QVERIFY(panel.itemText(LivePanel::Item::Connection).contains(QStringLiteral("Link lost")));
        if (const QString png = qEnvironmentVariable("BRAKELAB_LIVE_GONE_SCREENSHOT"); !png.isEmpty()) {
            panel.resize(420, 760);
            panel.grab().save(png);
        }
        // The interrupted run's notice, translated, with its time.
        live::LiveNotice n;
        n.kind = live::LiveNotice::Kind::RunInterrupted;
        n.runIndex = 2;
        n.timeS = 45296.5;
        // GPS seconds of day 45296.5 is 12:34:56.5 GPS, 12:34:38.5 UTC (GPS - UTC = 18 s).
        QCOMPARE(LivePanel::noticeText(n, ui::Units()),
                 QStringLiteral("Run 3: recording interrupted at 12:34:38.5 UTC "
                                "(receiver disconnected); not judged."));
        // With a date: GPS week 2400, 200003.016 s is 2026-01-06 07:33:05.016 UTC.
        live::LiveNotice dated = n;
        dated.absoluteTime = true;
        dated.timeS = 2400.0 * 604800.0 + 200003.016;
        QCOMPARE(LivePanel::noticeText(dated, ui::Units()),
                 QStringLiteral("Run 3: recording interrupted at 2026-01-06 07:33:05.0 UTC "
                                "(receiver disconnected); not judged."));
        ui::Language::set(QStringLiteral("zh_CN"));
        const QString zh = LivePanel::noticeText(n, ui::Units());
        QVERIFY2(zh.contains(QStringLiteral("接收机断开")) && zh.contains(QStringLiteral("12:34:38.5"))
                     && !zh.contains(QStringLiteral("GPS")) && !zh.contains(QStringLiteral("45296")),
                 qPrintable(zh));
        ui::Language::set(QStringLiteral("en"));
    }

    // ---- Quit while recording: asked first, Cancel leaves the recording running ---------------
    void quitWhileRecordingAsksFirst()
    {
        const sim::SimulatedSession s = sim::simulate(simConfig(50, 3));
        MainWindow w;
        w.liveDock()->show();
        w.show();
        LivePanel *panel = w.livePanel();
        panel->setRecordingFolder(m_dir.filePath(QStringLiteral("quit")));
        panel->setDeviceFactory(pacedFactory(s.run, 5, 20));
        QSignalSpy runs(panel, &LivePanel::runCompleted);
        QVERIFY(panel->start());
        QVERIFY(runs.wait(20000)); // a live run: the session has unsaved changes
        QStringList asked;
        bool recordingWhenAsked = false;
        MainWindow::UnsavedAnswer answer = MainWindow::UnsavedAnswer::Cancel;
        w.setUnsavedAsker([&](const QString &, const QString &text, bool canSave) {
            asked << text;
            recordingWhenAsked = panel->isRecording();
            return canSave ? answer : MainWindow::UnsavedAnswer::Cancel;
        });
        QVERIFY(!w.close());
        QCOMPARE(asked.size(), 1);
        QVERIFY2(recordingWhenAsked, "the recording was stopped before the question");
        QVERIFY(asked.front().contains(QStringLiteral("recording is running")));
        // Cancelled: the window stays, the recording goes on and still adds its runs.
        QVERIFY(w.isVisible());
        QVERIFY(panel->isRecording());
        const int before = int(runs.count());
        QVERIFY(runs.wait(20000));
        QVERIFY(runs.count() > before);
        QVERIFY(panel->isRecording());
        // Discarded: the recording ends cleanly (journal closed), the window closes.
        answer = MainWindow::UnsavedAnswer::Discard;
        QVERIFY(w.close());
        QCOMPARE(asked.size(), 2);
        QVERIFY(!panel->isRecording());
        QVERIFY(!live::findUnclosedJournal(panel->currentRecordingDir()));
    }

    // ---- The hint under the port box follows the language -------------------------------------
    void portHintFollowsTheLanguage()
    {
        ui::Language::set(QStringLiteral("zh_CN"));
        LivePanel panel;
        panel.setPortEnumerator(std::make_shared<const NoPorts>());
        panel.refreshPorts();
        panel.setPort(QStringLiteral("/dev/ttyGNSS"));
        const QString zh = panel.portDetailsText();
        QVERIFY2(zh.contains(QStringLiteral("串口")), qPrintable(zh));
        ui::Language::set(QStringLiteral("en"));
        QCoreApplication::processEvents();
        QCOMPARE(panel.portDetailsText(),
                 QStringLiteral("Not in the list of ports: the name is used as typed."));
    }

    void chineseTerms()
    {
        // The standard's terms, through the same translation the application installs.
        ui::Language::set(QStringLiteral("zh_CN"));
        LivePanel panel;
        QCOMPARE(LivePanel::fixName(fix::kRtkFixed), QStringLiteral("RTK 固定解"));
        QCOMPARE(LivePanel::fixName(fix::kRtkFloat), QStringLiteral("RTK 浮点解"));
        live::LiveStatus st;
        st.warnings = live::warning::kNoPedalInput;
        panel.showStatus(st);
        QVERIFY(panel.findChildren<QLabel *>().size() > 10);
        bool satellites = false, age = false;
        for (QLabel *l : panel.findChildren<QLabel *>()) {
            satellites = satellites || l->text() == QStringLiteral("卫星数");
            age = age || l->text() == QStringLiteral("差分龄期");
        }
        QVERIFY(satellites && age);
        ui::Language::set(QStringLiteral("en"));
        QCOMPARE(LivePanel::fixName(fix::kRtkFixed), QStringLiteral("RTK fixed"));
    }

    void screenshot()
    {
        const QString png = qEnvironmentVariable("BRAKELAB_LIVE_SCREENSHOT");
        if (png.isEmpty())
            QSKIP("BRAKELAB_LIVE_SCREENSHOT not set");
        ui::Language::set(qEnvironmentVariable("BRAKELAB_LIVE_SCREENSHOT_LANG", QStringLiteral("en")));
        sim::SimConfig cfg = simConfig(50, 3);
        const sim::SimulatedSession s = sim::simulate(cfg);
        MainWindow w;
        w.resize(1366, 768); // a laptop screen (docs/gui.md, "Small screens")
        w.liveDock()->show();
        w.show();
        LivePanel *panel = w.livePanel();
        panel->setRecordingFolder(m_dir.filePath(QStringLiteral("shot")));
        panel->setPort(QStringLiteral("/dev/ttyUSB0"));
        panel->setDeviceFactory(pacedFactory(s.run, 2, 20)); // 2x real time
        QSignalSpy runs(panel, &LivePanel::runCompleted);
        QVERIFY(panel->start());
        QVERIFY(test::waitFor([&] { return runs.count() == 2; }, 60000));
        // Mid-way through the third approach.
        QTest::qWait(2500);
        QVERIFY(w.grab().save(png, "PNG"));
        panel->stop();
        QVERIFY(test::waitFor([&] { return !panel->isRecording(); }, 10000));
        ui::Language::set(QStringLiteral("en"));
    }
};

QTEST_MAIN(TstLivePanel)
#include "tst_live_panel.moc"
