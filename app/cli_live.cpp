// SPDX-License-Identifier: GPL-3.0-or-later
// brakelab-cli record and simulate --serial: wiring of core/live (docs/live-recording.md).
#include "cli_live.h"
#include "cli_common.h"

#include "core/analysis/brake_analysis.h"
#include "core/analysis/limits.h"
#include "core/analysis/result_json.h"
#include "core/formats/format_table.h"
#include "core/formats/log_reader.h"
#include "core/live/journal.h"
#include "core/live/live_session.h"
#include "core/sim/sim_writers.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QRegularExpression>
#include <QSaveFile>
#include <QSerialPort>
#include <QTimer>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <thread>

namespace brakelab::app {

namespace {

    using namespace brakelab::core;
    using namespace brakelab::live;

    using namespace brakelab::app::cli;

    std::atomic_bool g_stopRequested { false };

    void onSignal(int)
    {
        g_stopRequested = true;
    }

    /// The evaluation and input options of `analyze` (cli_common.h) into `options` (whose
    /// conditions() the runs are evaluated with: it outlives the recording) and the live
    /// configuration; a live stream cannot be a run CSV. False with the message printed.
    bool readLiveEvaluation(const QCommandLineParser &p, Session &options, LiveConfig &live)
    {
        formats::LogFormat format = formats::LogFormat::Auto;
        if (!readConditions(p, options) || !readReadOptions(p, options, format))
            return false;
        if (format == formats::LogFormat::Csv) {
            err(QStringLiteral("brakelab-cli: --format csv is a file format, not a receiver "
                               "stream (%1)")
                    .arg(formats::logFormatNameList(true)));
            return false;
        }
        live.conditions = options.conditions();
        live.format = format;
        live.decoderOptions.base = options.settings.base;
        live.decoderOptions.receiverProfile = options.receiverProfile;
        return true;
    }

    QString figure(double v, int decimals, const char *unit)
    {
        return std::isfinite(v)
            ? QStringLiteral("%1 %2").arg(v, 0, 'f', decimals).arg(QLatin1String(unit))
            : QStringLiteral("n/a");
    }

    /// One line per run for the terminal.
    QByteArray runLine(const BrakeRunResult &r)
    {
        return QStringLiteral("run %1: pedal %2 s, v_a0 %3, S %4, MFDD %5, t_r %6, yaw %7, "
                              "valid %8, overall %9\n")
            .arg(r.index + 1)
            .arg(r.pedalTimeS, 0, 'f', 3)
            .arg(figure(r.vA0Mps * 3.6, 2, "km/h"), figure(r.brakingDistanceM, 2, "m"),
                figure(r.mfddMps2, 2, "m/s^2"), figure(r.coordinationTimeS, 3, "s"),
                figure(r.yawDeg, 2, "deg"), r.valid ? QStringLiteral("yes") : QStringLiteral("no"),
                checkStatusKey(r.overall))
            .toUtf8();
    }

    QByteArray jsonLine(const BrakeRunResult &r)
    {
        return QJsonDocument(runToJson(r)).toJson(QJsonDocument::Compact) + '\n';
    }

    QString connectionName(ConnectionState s)
    {
        switch (s) {
        case ConnectionState::Closed:
            return QStringLiteral("closed");
        case ConnectionState::Opening:
            return QStringLiteral("opening");
        case ConnectionState::Connected:
            return QStringLiteral("connected");
        case ConnectionState::Reconnecting:
            return QStringLiteral("reconnecting");
        case ConnectionState::Failed:
            return QStringLiteral("failed");
        }
        return {};
    }

    QString warningText(quint32 w)
    {
        QStringList parts;
        if (w & warning::kLowRate)
            parts << QStringLiteral("update rate below 20 Hz");
        if (w & warning::kNotRtkFixed)
            parts << QStringLiteral("not RTK fixed");
        if (w & warning::kNoPedalInput)
            parts << QStringLiteral("no pedal event input seen");
        if (w & warning::kNoEpochs)
            parts << QStringLiteral("bytes but no decodable epoch");
        if (w & warning::kTimeWentBack)
            parts << QStringLiteral("epochs not advancing in time, not used");
        if (w & warning::kStale)
            parts << QStringLiteral("no epoch for more than 1 s");
        return parts.join(QStringLiteral(", "));
    }

    int listPorts()
    {
        QByteArray text;
        for (const PortDescription &d : availableSerialPorts())
            text += d.displayText().toUtf8() + '\n';
        out(text);
        return kExitOk;
    }

    int recoverJournal(const QCommandLineParser &p, const QString &dir, const LiveConfig &live)
    {
        const QString raw = QDir(dir).filePath(Journal::rawName());
        if (!QFileInfo::exists(raw)) {
            err(QStringLiteral("brakelab-cli record: %1 holds no journal (%2)")
                    .arg(dir, Journal::rawName()));
            return kExitInput;
        }
        const std::optional<UnclosedJournal> open = findUnclosedJournal(dir);
        if (open && open->processAlive) {
            err(QStringLiteral(
                "brakelab-cli record: the journal in %1 is being written by process %2")
                    .arg(dir)
                    .arg(open->pid));
            return kExitInput;
        }
        formats::ReadOptions ro;
        ro.format = live.format;
        ro.base = live.decoderOptions.base;
        ro.receiverProfile = live.decoderOptions.receiverProfile;
        Result<RecordedRun> run = formats::readLogFile(raw, ro);
        if (!run) {
            err(QStringLiteral("brakelab-cli: %1: %2").arg(raw, run.error().toString()));
            return kExitInput;
        }
        // The journal's cuts of the receiver link end the runs they cut, as they did live.
        readJournalCuts(*run, raw);
        const Result<LogAnalysis> res = analyzeLog(*run, live.conditions);
        if (!res) {
            err(QStringLiteral("brakelab-cli: %1: %2").arg(raw, res.error().toString()));
            return kExitInput;
        }
        const bool json = p.isSet(QStringLiteral("json"));
        for (const InterruptedRun &r : res->interrupted)
            err(QStringLiteral("notice: ") + r.detail);
        for (const BrakeRunResult &r : res->runs)
            out(json ? jsonLine(r) : runLine(r));
        QJsonObject all = analysisToJson(*res);
        all[QLatin1String("source")] = raw;
        all[QLatin1String("format")] = run->format;
        all[QLatin1String("receiver")] = receiverToJson(run->receiver);
        all[QLatin1String("rejected_messages")] = double(run->rejectedMessages);
        QSaveFile f(QDir(dir).filePath(QStringLiteral("recovered.json")));
        if (f.open(QIODevice::WriteOnly)) {
            f.write(QJsonDocument(all).toJson());
            f.commit();
        }
        if (open) {
            QJsonObject fields;
            fields[QLatin1String("runs")] = int(res->runs.size());
            fields[QLatin1String("interrupted")] = int(res->interrupted.size());
            fields[QLatin1String("epochs")] = double(run->epochs.size());
            markJournalRecovered(dir, fields);
        }
        err(QStringLiteral("recovered %1: %2 bytes, %3 epochs, %4 runs%5%6")
                .arg(raw)
                .arg(QFileInfo(raw).size())
                .arg(run->epochs.size())
                .arg(res->runs.size())
                .arg(res->interrupted.empty()
                        ? QString()
                        : QStringLiteral(", %1 interrupted (receiver disconnected)")
                              .arg(res->interrupted.size()))
                .arg(open ? QStringLiteral(" (journal had not been closed)") : QString()));
        return kExitOk;
    }

    /// The options of `record`: the port, the folder, when to stop, what to print, and the
    /// evaluation and input options of `analyze`.
    void addRecordOptions(QCommandLineParser &p)
    {
        p.setApplicationDescription(QStringLiteral(
            "Record a receiver on a serial port: every byte into DIR/journal.raw as it arrives, "
            "each braking run (pedal event ... standstill) evaluated as soon as the vehicle "
            "stands, into DIR/run-NNN.csv/.json, and printed."));
        p.addHelpOption();
        p.addOption({ QStringLiteral("port"), QStringLiteral("Serial device (e.g. /dev/ttyUSB0)."),
            QStringLiteral("DEV") });
        p.addOption({ QStringLiteral("baud"), QStringLiteral("Baud rate (default 115200)."),
            QStringLiteral("N"), QStringLiteral("115200") });
        p.addOption({ QStringLiteral("serial-number"),
            QStringLiteral("The receiver's USB serial number (see --list-ports): the port that "
                           "has it is recorded, whatever its name after a re-plug."),
            QStringLiteral("SN") });
        p.addOption({ QStringLiteral("wait"),
            QStringLiteral("Wait up to S seconds for a port that does not exist yet (default 10)."),
            QStringLiteral("S"), QStringLiteral("10") });
        p.addOption({ QStringLiteral("no-data"),
            QStringLiteral("Say so when the port is open but nothing arrives for S seconds "
                           "(default 5)."),
            QStringLiteral("S"), QStringLiteral("5") });
        p.addOption({ QStringLiteral("out"),
            QStringLiteral("Recording folder (must not hold one)."), QStringLiteral("DIR") });
        p.addOption({ QStringLiteral("runs"), QStringLiteral("Stop after N completed runs."),
            QStringLiteral("N") });
        p.addOption({ QStringLiteral("seconds"), QStringLiteral("Stop after S seconds."),
            QStringLiteral("S") });
        p.addOption({ QStringLiteral("json"),
            QStringLiteral("One line per completed run: the run object of 'analyze --json'.") });
        p.addOption({ QStringLiteral("hold"),
            QStringLiteral("Standstill time that ends a run, s (default 1.5)."),
            QStringLiteral("S") });
        p.addOption({ QStringLiteral("recover"),
            QStringLiteral("Re-evaluate the journal in DIR (after a crash) and mark it "
                           "recovered; no recording."),
            QStringLiteral("DIR") });
        p.addOption(
            { QStringLiteral("list-ports"), QStringLiteral("List the serial ports and exit.") });
        p.addOption(
            { QStringLiteral("quiet"), QStringLiteral("No status lines on standard error.") });
        addConditionOptions(p);
        addReadOptions(p);
    }

    /// When `record` stops by itself: after `runs` completed runs, after `seconds` (0: never).
    struct RecordLimits {
        double runs = 0;
        double seconds = 0;
    };

    /// The port (--port or --serial-number), --out, --wait, --no-data, --baud, --runs,
    /// --seconds and --hold into the recorder's settings and the limits; false (message printed)
    /// when one is missing or malformed.
    bool readRecorderSettings(const QCommandLineParser &p, RecorderSettings &settings,
        RecordLimits &limits)
    {
        if ((!p.isSet(QStringLiteral("port")) && !p.isSet(QStringLiteral("serial-number")))
            || !p.isSet(QStringLiteral("out"))) {
            err(QStringLiteral("brakelab-cli record: --port DEV (or --serial-number SN) and --out "
                               "DIR expected"));
            return false;
        }
        double baud = 115200, hold = settings.live.standstillHoldS, wait = 10, noData = 5;
        if (!numberOption(p, QStringLiteral("wait"), wait, true)
            || !numberOption(p, QStringLiteral("no-data"), noData)
            || !numberOption(p, QStringLiteral("baud"), baud)
            || !numberOption(p, QStringLiteral("runs"), limits.runs)
            || !numberOption(p, QStringLiteral("seconds"), limits.seconds)
            || !numberOption(p, QStringLiteral("hold"), hold))
            return false;
        if (baud != std::floor(baud) || limits.runs != std::floor(limits.runs)) {
            err(QStringLiteral("brakelab-cli record: --baud and --runs must be whole numbers"));
            return false;
        }
        settings.live.standstillHoldS = hold;
        settings.serial.portName = p.value(QStringLiteral("port"));
        settings.serial.serialNumber = p.value(QStringLiteral("serial-number"));
        settings.serial.baudRate = qint32(baud);
        // A missing device is waited for --wait seconds (then the reason is printed and the exit
        // code is 3); permission and busy end at once (docs/live-recording.md).
        settings.firstOpenTimeoutMs = int(std::max(1.0, std::min(wait * 1000.0, 2.0e9)));
        settings.noDataMs = int(std::min(noData * 1000.0, 2.0e9));
        settings.outDir = p.value(QStringLiteral("out"));
        return true;
    }

    /// The recording folder holds no recording yet: kExitOk, else the exit code with the reason
    /// printed (a journal not closed cleanly is offered for recovery).
    int checkRecordingFolder(const QString &dir)
    {
        if (const auto open = findUnclosedJournal(dir)) {
            err(QStringLiteral("brakelab-cli record: %1 holds a journal that was not closed "
                               "cleanly (%2 bytes, written by process %3%4). Recover it with "
                               "'brakelab-cli record --recover %1', or record into another "
                               "folder.")
                    .arg(dir)
                    .arg(open->rawBytes)
                    .arg(open->pid)
                    .arg(open->processAlive ? QStringLiteral(", still running") : QString()));
            return kExitInput;
        }
        if (QFileInfo::exists(QDir(dir).filePath(Journal::rawName()))) {
            err(QStringLiteral("brakelab-cli record: %1 already holds a recording; use another "
                               "--out")
                    .arg(dir));
            return kExitUsage;
        }
        return kExitOk;
    }

    /// What the terminal has been told of the recording so far, and how it ends.
    struct RecordingState {
        bool json = false;
        bool quiet = false;
        RecordLimits limits;
        int completed = 0;
        bool everConnected = false;
        int exitCode = kExitOk;
        ConnectionState lastState = ConnectionState::Closed;
        QString lastWarnings, lastDetail;
        PortProblem lastProblem = PortProblem::None;
        QString lastProblemText;
    };

    /// Each completed run on standard output (text or JSON line), its timing on standard error;
    /// the recording stops after --runs.
    void printCompletedRuns(LiveSession &session, RecordingState &st)
    {
        QObject::connect(&session, &LiveSession::runCompleted, [&](const LiveRun &run) {
            out(st.json ? jsonLine(run.result) : runLine(run.result));
            if (!st.quiet)
                err(QStringLiteral("run %1 evaluated %2 ms after its ending epoch arrived (files "
                                   "written and synced at %3 ms): %4")
                        .arg(run.index + 1)
                        .arg(run.evaluationMs, 0, 'f', 1)
                        .arg(run.writtenMs, 0, 'f', 1)
                        .arg(run.csvPath));
            ++st.completed;
            if (st.limits.runs > 0 && st.completed >= int(st.limits.runs))
                session.stop();
        });
        QObject::connect(&session, &LiveSession::noticeRaised,
            [](const LiveNotice &n) { err(QStringLiteral("notice: ") + n.detail); });
    }

    /// The port's problem whenever it changes (even with --quiet: it is why nothing is recorded),
    /// and, unless --quiet, the connection and the warnings when their words change.
    void printStatus(LiveSession &session, RecordingState &st)
    {
        QObject::connect(&session, &LiveSession::statusChanged, [&](const LiveStatus &s) {
            st.everConnected = st.everConnected || s.connection == ConnectionState::Connected;
            if (s.port.problem != st.lastProblem) {
                st.lastProblem = s.port.problem;
                st.lastProblemText = describePortProblem(s.port);
                if (!st.lastProblemText.isEmpty() && s.connection != ConnectionState::Failed)
                    err(QStringLiteral("brakelab-cli record: ") + st.lastProblemText);
            }
            if (st.quiet)
                return;
            const QString w = warningText(s.warnings);
            // Counts inside the detail change all the time: a new line only when its words change.
            QString words = s.detail;
            words.remove(QRegularExpression(QStringLiteral("[0-9.]+")));
            if (s.connection != st.lastState || words != st.lastDetail) {
                err(QStringLiteral("status: %1 %2%3")
                        .arg(connectionName(s.connection), s.portName,
                            s.detail.isEmpty() ? QString() : QStringLiteral(": ") + s.detail));
                st.lastState = s.connection;
                st.lastDetail = words;
            }
            if (w != st.lastWarnings) {
                err(QStringLiteral("warnings: %1").arg(w.isEmpty() ? QStringLiteral("none") : w));
                st.lastWarnings = w;
            }
        });
    }

    /// When the recording stops: why, if it failed or nothing was received (exit code 3), the
    /// summary unless --quiet, and the event loop left.
    void finishWhenStopped(LiveSession &session, RecordingState &st, const QString &dir)
    {
        QObject::connect(&session, &LiveSession::stopped, [&, dir](const QString &error) {
            if (!error.isEmpty()) {
                err(QStringLiteral("brakelab-cli record: ") + error);
                st.exitCode = kExitInput;
            }
            const LiveStatus &s = session.status();
            if (error.isEmpty() && st.everConnected && s.bytesReceived == 0) {
                // The port opened, but no receiver ever sent anything: nothing was recorded.
                PortDiagnosis d;
                d.problem = PortProblem::NoData;
                d.device = s.portName;
                err(QStringLiteral("brakelab-cli record: nothing was received: ")
                    + describePortProblem(d));
                st.exitCode = kExitInput;
            }
            if (!st.quiet)
                err(QStringLiteral("recorded %1 bytes into %2, %3 epochs, %4 runs")
                        .arg(s.bytesReceived)
                        .arg(QDir(dir).filePath(Journal::rawName()))
                        .arg(s.epochsDecoded)
                        .arg(s.runsCompleted));
            QCoreApplication::exit(st.exitCode);
        });
    }

    /// Records until Ctrl-C (SIGINT, SIGTERM), --runs or --seconds stops the session; a port
    /// never opened within --seconds is an error (exit code 3). Returns the exit code.
    int recordUntilStopped(LiveSession &session, const RecorderSettings &settings,
        RecordingState &st)
    {
        g_stopRequested = false;
        std::signal(SIGINT, onSignal);
        std::signal(SIGTERM, onSignal);
        QTimer poll;
        QObject::connect(&poll, &QTimer::timeout, [&] {
            if (g_stopRequested.exchange(false))
                session.stop();
        });
        poll.start(100);
        QTimer limit;
        limit.setSingleShot(true);
        if (st.limits.seconds > 0) {
            QObject::connect(&limit, &QTimer::timeout, [&] {
                if (!st.everConnected) {
                    err(QStringLiteral("brakelab-cli record: %1 could not be opened%2")
                            .arg(settings.serial.portName,
                                st.lastProblemText.isEmpty()
                                    ? QString()
                                    : QStringLiteral(": ") + st.lastProblemText));
                    st.exitCode = kExitInput;
                }
                session.stop();
            });
            limit.start(int(std::min(st.limits.seconds * 1000.0, 2.0e9)));
        }
        session.start(settings);
        const int rc = QCoreApplication::exec();
        std::signal(SIGINT, SIG_DFL);
        std::signal(SIGTERM, SIG_DFL);
        return rc;
    }

} // namespace

int recordCommand(const QStringList &args)
{
    QCommandLineParser p;
    addRecordOptions(p);
    int code = kExitOk;
    if (!parseOrFail(p, args, code))
        return code;
    if (p.isSet(QStringLiteral("list-ports")))
        return listPorts();
    Session options; // the evaluation options: live.conditions point into it
    RecorderSettings settings;
    if (!readLiveEvaluation(p, options, settings.live))
        return kExitUsage;
    if (p.isSet(QStringLiteral("recover")))
        return recoverJournal(p, p.value(QStringLiteral("recover")), settings.live);
    if (!settings.live.conditions.trigger.isPedalEvent()) {
        // Live, a run starts at the pedal event (the receiver's event input); a trigger evaluates
        // the recording afterwards (docs/cli.md).
        err(QStringLiteral("brakelab-cli record: --trigger applies to --recover DIR (the "
                           "recording's journal); live runs start at the pedal event"));
        return kExitUsage;
    }
    RecordingState st;
    if (!readRecorderSettings(p, settings, st.limits))
        return kExitUsage;
    if ((code = checkRecordingFolder(settings.outDir)) != kExitOk)
        return code;
    st.json = p.isSet(QStringLiteral("json"));
    st.quiet = p.isSet(QStringLiteral("quiet"));
    LiveSession session;
    printCompletedRuns(session, st);
    printStatus(session, st);
    finishWhenStopped(session, st, settings.outDir);
    return recordUntilStopped(session, settings, st);
}

void addSerialStreamOptions(QCommandLineParser &p)
{
    p.addOption({ QStringLiteral("serial"),
        QStringLiteral("Stream the session in real time to this serial device (with "
                       "-o, the file is written too)."),
        QStringLiteral("DEV") });
    p.addOption(
        { QStringLiteral("baud"), QStringLiteral("Baud rate for --serial (default 115200)."),
            QStringLiteral("N"), QStringLiteral("115200") });
    p.addOption({ QStringLiteral("speedup"),
        QStringLiteral("Stream K times faster than real time (default 1)."), QStringLiteral("K"),
        QStringLiteral("1") });
}

bool serialStreamRequested(const QCommandLineParser &p)
{
    return p.isSet(QStringLiteral("serial"));
}

int streamSimulation(const QCommandLineParser &p, const RecordedRun &run, const QString &format,
    const QByteArray &bytes)
{
    using Clock = std::chrono::steady_clock;
    double speedup = 1, baud = 115200;
    if (!numberOption(p, QStringLiteral("speedup"), speedup)
        || !numberOption(p, QStringLiteral("baud"), baud))
        return kExitUsage;
    QByteArray (*writer)(const RecordedRun &, const sim::WriterOptions &) = nullptr;
    if (format == QLatin1String("nmea"))
        writer = &sim::writeNmea;
    else if (format == QLatin1String("novatel"))
        writer = &sim::writeNovatelAscii;
    else if (format == QLatin1String("ubx"))
        writer = &sim::writeUbx;
    else if (format == QLatin1String("sbf"))
        writer = &sim::writeSbf;
    if (!writer) {
        err(QStringLiteral("brakelab-cli simulate: --serial needs a receiver format (--format "
                           "nmea, novatel, ubx or sbf)"));
        return kExitUsage;
    }
    // Cut the stream into one chunk per epoch: the epoch's messages and the pedal events that
    // follow it. Each chunk's length is what the writer makes of that epoch alone; the bytes sent
    // are the whole-session stream itself (identical to `simulate -o`).
    const std::size_t n = run.epochs.size();
    std::vector<qsizetype> lengths(n);
    std::vector<EventMark> events = run.pedalEvents;
    std::sort(events.begin(), events.end(),
        [](const EventMark &a, const EventMark &b) { return a.timeS < b.timeS; });
    std::size_t nextEvent = 0;
    RecordedRun one;
    one.origin = run.origin;
    one.originSource = run.originSource;
    one.absoluteTime = run.absoluteTime;
    qsizetype total = 0;
    for (std::size_t i = 0; i < n; ++i) {
        one.epochs.assign(1, run.epochs[i]);
        one.pedalEvents.clear();
        const double until = i + 1 < n ? run.epochs[i + 1].timeS : INFINITY;
        while (nextEvent < events.size() && (events[nextEvent].timeS < until || i + 1 == n))
            one.pedalEvents.push_back(events[nextEvent++]);
        lengths[i] = writer(one, {}).size();
        total += lengths[i];
    }
    if (n == 0 || total != bytes.size()) {
        err(QStringLiteral("brakelab-cli simulate: cannot cut the stream into epochs (%1 of %2 "
                           "bytes)")
                .arg(total)
                .arg(bytes.size()));
        return kExitInput;
    }

    QSerialPort port;
    port.setPortName(p.value(QStringLiteral("serial")));
    port.setBaudRate(qint32(baud));
    if (!port.open(QIODevice::WriteOnly)) {
        err(QStringLiteral("brakelab-cli simulate: cannot open %1: %2")
                .arg(port.portName(), port.errorString()));
        return kExitInput;
    }
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    const Clock::time_point start = Clock::now();
    const double t0 = run.epochs.front().timeS;
    qsizetype offset = 0;
    double maxLagMs = 0;
    int rc = kExitOk;
    for (std::size_t i = 0; i < n && !g_stopRequested; ++i) {
        const auto due = start
            + std::chrono::duration_cast<Clock::duration>(
                std::chrono::duration<double>((run.epochs[i].timeS - t0) / speedup));
        std::this_thread::sleep_until(due);
        maxLagMs = std::max(
            maxLagMs, std::chrono::duration<double, std::milli>(Clock::now() - due).count());
        if (lengths[i] > 0) {
            if (port.write(bytes.constData() + offset, lengths[i]) != lengths[i]) {
                err(QStringLiteral("brakelab-cli simulate: write to %1 failed: %2")
                        .arg(port.portName(), port.errorString()));
                rc = kExitInput;
                break;
            }
            // Blocking until the kernel took the bytes: a full pty/UART buffer slows us down
            // (flow control) instead of piling up in memory.
            while (port.bytesToWrite() > 0 && !g_stopRequested)
                if (!port.waitForBytesWritten(1000) && port.error() != QSerialPort::NoError
                    && port.error() != QSerialPort::TimeoutError) {
                    rc = kExitInput;
                    break;
                }
            if (rc != kExitOk)
                break;
        }
        offset += lengths[i];
    }
    port.flush();
    port.waitForBytesWritten(2000);
    std::this_thread::sleep_for(std::chrono::milliseconds(300)); // let the far end read the tail
    port.close();
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    const double elapsedS = std::chrono::duration<double>(Clock::now() - start).count();
    err(QStringLiteral("streamed %1 of %2 bytes (%3 epochs, %4 pedal events) to %5 in %6 s "
                       "(speedup %7), largest delay %8 ms")
            .arg(offset)
            .arg(bytes.size())
            .arg(n)
            .arg(events.size())
            .arg(port.portName())
            .arg(elapsedS, 0, 'f', 1)
            .arg(speedup)
            .arg(maxLagMs, 0, 'f', 1));
    return rc;
}

} // namespace brakelab::app
