// SPDX-License-Identifier: GPL-3.0-or-later
// brakelab-cli: the command-line face of the core (docs/cli.md). It only wires the core together:
// parsing, physics and formatting of results all live in core/.
#include "cli.h"
#include "cli_archive.h"
#include "cli_common.h"
#include "cli_instruments.h"
#include "cli_live.h"
#ifdef BRAKELAB_CLI_REPORT
#include "cli_report.h"
#endif

#include "core/analysis/brake_analysis.h"
#include "core/analysis/json_text.h"
#include "core/analysis/limits.h"
#include "core/analysis/result_json.h"
#include "core/formats/csv_run.h"
#include "core/formats/log_reader.h"
#include "core/live/journal.h"
#include "core/report/session.h"
#include "core/report/text_report.h"
#include "core/sim/braking_simulator.h"
#include "core/sim/sim_writers.h"

#include <QCommandLineParser>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>

#include <cmath>
#include <cstdio>

namespace brakelab::app {

namespace {

using namespace brakelab::core;

using namespace brakelab::app::cli;

const char *kUsage =
    "usage: brakelab-cli <command> [options]\n"
    "\n"
    "commands:\n"
    "  analyze FILE    evaluate every braking run of a log (GB/T 44415-2024 clause 7)\n"
    "  simulate        write a simulated braking session (and its truth)\n"
    "  convert FILE    decode a receiver log into the BrakeLab run CSV\n"
    "  presets         list the GB 7258-2017 limit presets\n"
    "  record          record a receiver on a serial port, evaluating runs as they end\n"
    "  report FILE...  write the inspection record (GB/T 44415 Table A.1) as PDF\n"
    "  verify PDF RAW... confirm that a record PDF matches its raw logs\n"
    "  archive CMD     the station archive: add, list, show, export, amend, void, verify\n"
    "  instruments CMD the station's instrument register: list, show, add, retire\n"
    "  keygen          make the station's signing key (Ed25519) for the archive\n"
    "\n"
    "Run 'brakelab-cli <command> --help' for the options of a command.\n"
    "Exit status: 0 success, 2 bad arguments, 3 unreadable or invalid input (verify: 1 when\n"
    "the record does not match its raw logs).\n";

/// Reads the input log as `ro` says (--format, --base, --receiver-profile). Returns false (with
/// the exit code set) on failure.
bool readInput(const formats::ReadOptions &ro, const QString &path, RecordedRun &run,
               int &exitCode)
{
    Result<RecordedRun> r = formats::readLogFile(path, ro);
    if (!r) {
        err(QStringLiteral("brakelab-cli: %1: %2").arg(path, r.error().toString()));
        exitCode = kExitInput;
        return false;
    }
    run = std::move(r).value();
    // A live journal: its cuts of the receiver link end the runs they cut, as live.
    live::readJournalCuts(run, path);
    return true;
}

int analyze(const QStringList &args)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral("Evaluate the braking runs of a log."));
    p.addHelpOption();
    p.addPositionalArgument(QStringLiteral("FILE"), QStringLiteral("Log file."));
    p.addOption({QStringLiteral("json"), QStringLiteral("Print one JSON object {\"runs\": [...]}.")});
    addEvaluationOptions(p);
    int code = kExitOk;
    if (!parseOrFail(p, args, code))
        return code;
    if (p.positionalArguments().size() != 1) {
        err(QStringLiteral("brakelab-cli analyze: exactly one FILE expected"));
        return kExitUsage;
    }
    // META.json gives the conditions as the record reads them (the form's vehicle, preset and
    // the test conditions of 5.1 and 5.2.2); the options of analyze take precedence.
    Session session;
    RecordMetadata meta;
    formats::LogFormat format = formats::LogFormat::Auto;
    if (!readEvaluationOptions(p, session, meta, format, code))
        return code;
    RecordedRun run;
    if (!readInput(session.readOptions(format), p.positionalArguments().first(), run, code))
        return code;
    const TestConditions cond = session.conditions(); // its preset points into session
    if (p.isSet(QStringLiteral("json"))) {
        // Written as it is made, in 64 kB pieces: the text of logAnalysisToJson() without its
        // tree (a one-hour log's document is some 14 MB), each run as soon as its uncertainty is
        // evaluated (the other runs' meanwhile on the other threads).
        JsonTextWriter w([](std::string_view text) {
            std::fwrite(text.data(), 1, text.size(), stdout);
        });
        const Result<LogAnalysis> res
            = analyzeLog(run, cond, [&](const LogAnalysis &a, const RunReady &ready) {
                  writeLogAnalysisJson(w, a, run, ready);
                  w.flush();
                  std::fflush(stdout);
              });
        if (!res) {
            err(QStringLiteral("brakelab-cli: %1: %2")
                    .arg(p.positionalArguments().first(), res.error().toString()));
            return kExitInput;
        }
        return kExitOk;
    }
    const Result<LogAnalysis> res = analyzeLog(run, cond);
    if (!res) {
        err(QStringLiteral("brakelab-cli: %1: %2")
                .arg(p.positionalArguments().first(), res.error().toString()));
        return kExitInput;
    }
    out(analysisToText(run, *res, cond).toUtf8());
    return kExitOk;
}

int simulateCommand(const QStringList &args)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Write a simulated braking session: a braking model with dead time, deceleration rise, "
        "ABS ripple, yaw and slip, coasting before the pedal and RTK-like noise."));
    p.addHelpOption();
    p.addOption({{QStringLiteral("o"), QStringLiteral("output")},
                 QStringLiteral("Output file (default: standard output)."), QStringLiteral("FILE")});
    p.addOption({QStringLiteral("format"),
                 QStringLiteral("csv (default), nmea (NMEA + #MARK1TIMEA), novatel, ubx, sbf (Septentrio), "
                                "unicore (BESTNAVB + UNIHEADINGB + #MARK1TIMEA)."),
                 QStringLiteral("NAME"), QStringLiteral("csv")});
    p.addOption({QStringLiteral("truth"), QStringLiteral("Write the ground truth as JSON here."),
                 QStringLiteral("FILE")});
    p.addOption({QStringLiteral("rate"), QStringLiteral("Epoch rate, Hz (default 100)."),
                 QStringLiteral("HZ"), QStringLiteral("100")});
    p.addOption({QStringLiteral("runs"), QStringLiteral("Braking runs (default 1)."),
                 QStringLiteral("N"), QStringLiteral("1")});
    p.addOption({QStringLiteral("speed"), QStringLiteral("Nominal pedal speed, km/h (default 50)."),
                 QStringLiteral("KMH"), QStringLiteral("50")});
    p.addOption({QStringLiteral("decel"), QStringLiteral("Full deceleration, m/s^2 (default 7.5)."),
                 QStringLiteral("MS2"), QStringLiteral("7.5")});
    p.addOption({QStringLiteral("seed"), QStringLiteral("Random seed (default 1)."),
                 QStringLiteral("N"), QStringLiteral("1")});
    p.addOption({QStringLiteral("no-noise"), QStringLiteral("Exact samples of the truth.")});
    p.addOption({QStringLiteral("cog"),
                 QStringLiteral("No dual antenna: heading is course over ground.")});
    p.addOption({QStringLiteral("mfdd-spec"),
                 QStringLiteral("Prescribed MFDD for the truth's coordination time, m/s^2."),
                 QStringLiteral("MS2")});
    p.addOption({QStringLiteral("vehicle-length"), QStringLiteral("For the truth's lane departure."),
                 QStringLiteral("M"), QStringLiteral("4.6")});
    p.addOption({QStringLiteral("vehicle-width"), QStringLiteral("For the truth's lane departure."),
                 QStringLiteral("M"), QStringLiteral("1.8")});
    p.addOption({QStringLiteral("lane-width"), QStringLiteral("For the truth's lane departure."),
                 QStringLiteral("M"), QStringLiteral("2.5")});
    p.addOption({QStringLiteral("grade"),
                 QStringLiteral("Longitudinal road grade, % (default 0.5; negative downhill)."),
                 QStringLiteral("PERCENT")});
    p.addOption({QStringLiteral("antenna-position"),
                 QStringLiteral("Main antenna from the vehicle centre, m: X forward, Y left "
                                "(default 0,0; the truth is the centre's)."),
                 QStringLiteral("X,Y")});
    addSerialStreamOptions(p);
    int code = kExitOk;
    if (!parseOrFail(p, args, code))
        return code;
    sim::SimConfig cfg;
    if (p.isSet(QStringLiteral("grade"))) {
        bool ok = false;
        cfg.gradePercent = p.value(QStringLiteral("grade")).toDouble(&ok);
        if (!ok || !std::isfinite(cfg.gradePercent) || std::abs(cfg.gradePercent) > 20.0) {
            err(QStringLiteral("brakelab-cli simulate: --grade must be a percentage within +-20"));
            return kExitUsage;
        }
    }
    if (!readAntenna(p, cfg.antennaForwardM, cfg.antennaLeftM))
        return kExitUsage;
    double runs = 1, seed = 1, mfddSpec = kNaN, len = 4.6, wid = 1.8, lane = 2.5;
    if (!numberOption(p, QStringLiteral("rate"), cfg.rateHz)
        || !numberOption(p, QStringLiteral("runs"), runs)
        || !numberOption(p, QStringLiteral("speed"), cfg.nominalSpeedKmh)
        || !numberOption(p, QStringLiteral("decel"), cfg.fullDecelMps2)
        || !numberOption(p, QStringLiteral("seed"), seed, true)
        || !numberOption(p, QStringLiteral("mfdd-spec"), mfddSpec)
        || !numberOption(p, QStringLiteral("vehicle-length"), len)
        || !numberOption(p, QStringLiteral("vehicle-width"), wid)
        || !numberOption(p, QStringLiteral("lane-width"), lane))
        return kExitUsage;
    if (runs != std::floor(runs) || runs > 100000 || cfg.rateHz > 1000) {
        err(QStringLiteral("brakelab-cli simulate: --runs must be a whole number <= 100000 and "
                           "--rate <= 1000 Hz"));
        return kExitUsage;
    }
    cfg.runs = int(runs);
    cfg.seed = quint64(seed);
    if (p.isSet(QStringLiteral("no-noise"))) {
        cfg.sigmaHorizM = cfg.sigmaVertM = cfg.sigmaSpeedMps = cfg.sigmaHeadingDeg = 0;
    }
    cfg.dualAntennaHeading = !p.isSet(QStringLiteral("cog"));
    const QString format = p.value(QStringLiteral("format"));
    if (format != QLatin1String("csv") && format != QLatin1String("nmea")
        && format != QLatin1String("novatel") && format != QLatin1String("ubx")
        && format != QLatin1String("sbf") && format != QLatin1String("unicore")) {
        err(QStringLiteral("brakelab-cli simulate: --format must be csv, nmea, novatel, ubx, sbf or "
                           "unicore"));
        return kExitUsage;
    }
    const sim::SimulatedSession session = sim::simulate(cfg);
    QByteArray bytes;
    if (format == QLatin1String("csv"))
        bytes = formats::writeRunCsv(session.run, true);
    else if (format == QLatin1String("nmea"))
        bytes = sim::writeNmea(session.run);
    else if (format == QLatin1String("novatel"))
        bytes = sim::writeNovatelAscii(session.run);
    else if (format == QLatin1String("sbf"))
        bytes = sim::writeSbf(session.run);
    else if (format == QLatin1String("unicore"))
        bytes = sim::writeUnicore(session.run);
    else
        bytes = sim::writeUbx(session.run);

    auto save = [](const QString &path, const QByteArray &data) {
        QSaveFile f(path);
        if (!f.open(QIODevice::WriteOnly) || f.write(data) != data.size() || !f.commit()) {
            err(QStringLiteral("brakelab-cli: cannot write %1: %2").arg(path, f.errorString()));
            return false;
        }
        return true;
    };
    if (p.isSet(QStringLiteral("output"))) {
        if (!save(p.value(QStringLiteral("output")), bytes))
            return kExitInput;
    } else if (!serialStreamRequested(p)) {
        out(bytes);
    }
    if (p.isSet(QStringLiteral("truth"))) {
        QJsonArray list;
        for (const sim::RunTruth &t : session.truths) {
            const double thr = 0.75 * (std::isfinite(mfddSpec) ? mfddSpec : t.mfddMps2);
            const double tr = t.coordinationTimeS(thr);
            QJsonObject o;
            o[QLatin1String("pedal_time_s")] = t.pedalTimeS;
            o[QLatin1String("v_a0_kmh")] = t.vA0Mps * 3.6;
            o[QLatin1String("braking_distance_m")] = t.brakingDistanceM;
            o[QLatin1String("mfdd_ms2")] = t.mfddMps2;
            o[QLatin1String("coordination_time_s")] = tr;
            o[QLatin1String("coordination_threshold_ms2")] = thr;
            o[QLatin1String("yaw_deg")] = t.yawDeg;
            o[QLatin1String("stop_offset_m")] = t.stopOffsetM;
            o[QLatin1String("lateral_deviation_m")] = t.lateralDeviationM;
            o[QLatin1String("lane_departure_m")] = t.laneDepartureM(wid, len, lane);
            list.append(o);
        }
        QJsonObject root;
        root[QLatin1String("runs")] = list;
        if (!save(p.value(QStringLiteral("truth")), QJsonDocument(root).toJson()))
            return kExitInput;
    }
    if (serialStreamRequested(p))
        return streamSimulation(p, session.run, format, bytes);
    return kExitOk;
}

int convert(const QStringList &args)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral("Decode a receiver log into the BrakeLab run CSV "
                                               "v1 (with lat_deg, lon_deg, height_m)."));
    p.addHelpOption();
    p.addPositionalArgument(QStringLiteral("FILE"), QStringLiteral("Log file."));
    p.addOption({{QStringLiteral("o"), QStringLiteral("output")}, QStringLiteral("Output CSV."),
                 QStringLiteral("OUT.csv")});
    addReadOptions(p);
    int code = kExitOk;
    if (!parseOrFail(p, args, code))
        return code;
    if (p.positionalArguments().size() != 1 || !p.isSet(QStringLiteral("output"))) {
        err(QStringLiteral("brakelab-cli convert: FILE and -o OUT.csv expected"));
        return kExitUsage;
    }
    formats::ReadOptions ro;
    if (!readReadOptions(p, ro))
        return kExitUsage;
    RecordedRun run;
    if (!readInput(ro, p.positionalArguments().first(), run, code))
        return code;
    QSaveFile f(p.value(QStringLiteral("output")));
    const QByteArray bytes = formats::writeRunCsv(run, true);
    if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size() || !f.commit()) {
        err(QStringLiteral("brakelab-cli: cannot write %1: %2")
                .arg(p.value(QStringLiteral("output")), f.errorString()));
        return kExitInput;
    }
    for (const Warning &w : run.warnings)
        err(QStringLiteral("warning: ") + Error{ErrorCode::Format, w.line, w.offset, w.detail}.toString());
    return kExitOk;
}

int presets()
{
    QByteArray text;
    for (const LimitPreset &p : LimitTable::builtin().presets()) {
        text += QStringLiteral("%1  %2 (%3), %4 km/h: S <= %5 m or MFDD >= %6 m/s^2, lane %7 m, "
                               "t_r <= %8 s%9\n")
                    .arg(p.id, -24)
                    .arg(p.categoryEn, p.load)
                    .arg(p.initialSpeedMps * 3.6, 0, 'f', 0)
                    .arg(p.maxDistanceM, 0, 'f', 1)
                    .arg(p.minMfddMps2, 0, 'f', 1)
                    .arg(p.laneWidthM, 0, 'f', 1)
                    .arg(p.maxCoordinationTimeS, 0, 'f', 2)
                    .arg(p.uncertain ? QStringLiteral("  [uncertain]") : QString())
                    .toUtf8();
    }
    out(text);
    return kExitOk;
}

} // namespace

int runCli(const QStringList &args)
{
    if (args.isEmpty()) {
        err(QString::fromLatin1(kUsage));
        return kExitUsage;
    }
    const QString command = args.first();
    QStringList rest = args;
    rest.first() = QStringLiteral("brakelab-cli ") + command; // QCommandLineParser skips argv[0]
    if (command == QLatin1String("analyze"))
        return analyze(rest);
    if (command == QLatin1String("simulate"))
        return simulateCommand(rest);
    if (command == QLatin1String("convert"))
        return convert(rest);
    if (command == QLatin1String("presets"))
        return presets();
    if (command == QLatin1String("record"))
        return recordCommand(rest);
    if (command == QLatin1String("archive"))
        return archiveCommand(rest);
    if (command == QLatin1String("instruments"))
        return instrumentsCommand(rest);
    if (command == QLatin1String("keygen"))
        return keygenCommand(rest);
#ifdef BRAKELAB_CLI_REPORT
    if (command == QLatin1String("report"))
        return reportCommand(rest);
    if (command == QLatin1String("verify"))
        return verifyCommand(rest);
#endif
    if (command == QLatin1String("--help") || command == QLatin1String("-h")
        || command == QLatin1String("help")) {
        out(kUsage);
        return kExitOk;
    }
    if (command == QLatin1String("--version")) {
        out("brakelab-cli " BRAKELAB_VERSION "\n");
        return kExitOk;
    }
    err(QStringLiteral("brakelab-cli: unknown command '%1'\n").arg(command) + QString::fromLatin1(kUsage));
    return kExitUsage;
}

} // namespace brakelab::app
