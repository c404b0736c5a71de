// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// What every brakelab-cli command shares: exit codes, output, option parsing, and the evaluation
// and input options of `analyze`, so that `record` and `report` print the same numbers for the
// same options (docs/cli.md).

#include "core/analysis/brake_analysis.h"
#include "core/archive/station_key.h"
#include "core/formats/log_reader.h"
#include "core/report/inspection_record.h"
#include "core/report/session.h"

#include <QByteArray>
#include <QCommandLineParser>
#include <QString>
#include <QStringList>

#include <optional>

namespace brakelab::app::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitUsage = 2; ///< bad arguments
inline constexpr int kExitInput = 3; ///< unreadable or invalid input

/// One line on standard error.
void err(const QString &text);
/// Bytes on standard output, flushed (line-by-line readers may be waiting).
void out(const QByteArray &bytes);

/// QCommandLineParser::parse plus --help. False when the caller should return exitCode.
bool parseOrFail(QCommandLineParser &p, const QStringList &args, int &exitCode);

/// A positive (allowZero: non-negative) finite number option into value; false, with the message
/// printed, when malformed; value unchanged when the option is absent.
bool numberOption(const QCommandLineParser &p, const QString &name, double &value,
                  bool allowZero = false);

/// --nominal-speed, --lane-width, --vehicle-length, --vehicle-width, --mfdd-spec, --preset,
/// --antenna-position, --uncertainty, --budget, --trials, --decision, --trigger and --filter, as
/// `analyze` has them.
void addConditionOptions(QCommandLineParser &p);
/// Reads those options into the session (SI): the form's vehicle size, nominal speed, lane width,
/// preset, antenna position and trigger, the settings' MFDD, filter and uncertainty; an option
/// not given leaves its value (META.json's, the default). The preset is taken at once
/// (Session::updatePreset), so that conditions() follows. False with the message printed.
bool readConditions(const QCommandLineParser &p, core::Session &session);

/// The options of `analyze` that set the evaluation: --meta (addMetaOption), addConditionOptions,
/// addInstrumentOptions and addReadOptions, all that readEvaluationOptions reads.
void addEvaluationOptions(QCommandLineParser &p);
/// The reader of the evaluation options of every command that evaluates logs (`analyze`,
/// `report`, `archive add`): META.json (--meta) into the form and meta, then the options of
/// addEvaluationOptions, which take precedence, into the session; the log format asked for into
/// format. The session's conditions() are then what the logs are evaluated with. False, the
/// message printed and exitCode set (3: META.json cannot be read; 2: an option).
bool readEvaluationOptions(const QCommandLineParser &p, core::Session &session,
                           core::RecordMetadata &meta, core::formats::LogFormat &format,
                           int &exitCode);

/// Evaluates the session's logs with its conditions (`report`, `archive add`); the test date
/// defaults to the first epoch of the first log, in the station's local time. False (exit code
/// 3), the reason printed, when a log gives no result or the logs no braking run (`command`
/// names the command in that message).
bool evaluateSession(core::Session &session, const char *command);

/// --antenna-position X,Y (GB/T 44415 6.2.3).
void addAntennaOption(QCommandLineParser &p);
/// Reads --antenna-position into forwardM and leftM when given (core::parseAntennaPosition:
/// within 50 m forward, 10 m to the side); false (message printed) when it does not parse.
bool readAntenna(const QCommandLineParser &p, double &forwardM, double &leftM);
/// `--trigger pedal|CHANNEL>VALUE|decel>VALUE` (core/analysis/run_trigger.h).
void addTriggerOption(QCommandLineParser &p);
/// Reads --trigger into `trigger` when given; false (message printed) when it does not parse.
bool readTrigger(const QCommandLineParser &p, core::RunTrigger &trigger);
/// --uncertainty, --budget, --trials, --decision (docs/uncertainty.md) and their reading.
void addUncertaintyOptions(QCommandLineParser &p);
bool readUncertainty(const QCommandLineParser &p, core::UncertaintyOptions &options);

/// --instruments FILE (the station's instrument register, docs/report.md "Instruments and
/// preparation"), --receiver-serial SERIAL and --pedal-serial SERIAL: `analyze`, `report` and
/// `archive add`.
void addInstrumentOptions(QCommandLineParser &p);
/// Reads them into the session (register, serials; unchanged when absent); false, with the
/// message naming the file and the key printed, when the register cannot be read.
bool readInstrumentOptions(const QCommandLineParser &p, core::Session &session);

/// --meta META.json: the form fields and station data of the record (docs/report.md).
void addMetaOption(QCommandLineParser &p);
/// Reads the file of --meta into form and meta (unchanged when the option is absent); false,
/// message written and exitCode 3, when it cannot be read or parsed.
bool readMeta(const QCommandLineParser &p, core::InspectionForm &form, core::RecordMetadata &meta,
              int &exitCode);
/// The bytes of META.json at `path`: at most core::kMaxMetaJsonBytes (a larger file is refused by
/// its size, unread), UTF-8 (docs/archive.md, "Limits"); nullopt, message written, when not.
std::optional<QByteArray> readMetaFile(const QString &path);

/// --format and --base.
void addReadOptions(QCommandLineParser &p);
/// --receiver-profile FILE (part of addReadOptions; `report` adds it alone).
void addReceiverProfileOption(QCommandLineParser &p);
/// Reads the --receiver-profile file when given; false (message printed) when it is malformed.
bool readReceiverProfileOption(const QCommandLineParser &p,
                               std::shared_ptr<const core::formats::ReceiverProfile> &profile);
/// Reads them; false with the message printed.
bool readReadOptions(const QCommandLineParser &p, core::formats::ReadOptions &options);
/// Reads them into the session (base station, receiver profile) and the log format asked for
/// into format; false with the message printed.
bool readReadOptions(const QCommandLineParser &p, core::Session &session,
                     core::formats::LogFormat &format);

/// --key KEYFILE: the station key that seals records and archived tests.
void addStationKeyOption(QCommandLineParser &p);
/// The key of --key, else $BRAKELAB_STATION_KEY, else the desktop application's Preferences;
/// none when all three are empty. A protected key (docs/archive.md, "The station key at rest")
/// takes $BRAKELAB_KEY_PASSPHRASE, else asks for its passphrase on the terminal, once per process
/// (the key stays unlocked for the rest of it). A key of the earlier, unencrypted kind is used and
/// a notice on standard error says, once, to protect it. False (message written, exit code 3)
/// when the file given cannot be used, or its passphrase is missing or wrong: a record is never
/// left unsealed because its key could not be opened.
bool readStationKey(const QCommandLineParser &p, std::optional<archive::StationKey> &key,
                    int &exitCode);

/// A passphrase: the value of the environment variable `variable` when it is set, else asked on
/// the terminal with `prompt` (standard error), not echoed. None when it is not set and standard
/// input is no terminal.
std::optional<QByteArray> passphrase(const char *variable, const QString &prompt);
/// Overwrites the bytes of a passphrase before they are released.
void wipe(QByteArray &bytes);

} // namespace brakelab::app::cli
