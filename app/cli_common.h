// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// What every brakelab-cli command shares: exit codes, output, option parsing, and the evaluation
// and input options of `analyze`, so that `record` and `report` print the same numbers for the
// same options (docs/cli.md).

#include "core/analysis/brake_analysis.h"
#include "core/formats/log_reader.h"

#include <QByteArray>
#include <QCommandLineParser>
#include <QString>
#include <QStringList>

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
/// --filter, as `analyze` has them.
void addConditionOptions(QCommandLineParser &p);
/// Reads those options into conditions (SI); false with the message printed.
bool readConditions(const QCommandLineParser &p, core::TestConditions &conditions);

/// --antenna-position X,Y (GB/T 44415 6.2.3) and its reading into the conditions.
void addAntennaOption(QCommandLineParser &p);
bool readAntenna(const QCommandLineParser &p, core::TestConditions &conditions);
/// --uncertainty, --budget, --trials, --decision (docs/uncertainty.md) and their reading.
void addUncertaintyOptions(QCommandLineParser &p);
bool readUncertainty(const QCommandLineParser &p, core::UncertaintyOptions &options);

/// --format and --base.
void addReadOptions(QCommandLineParser &p);
/// Reads them; false with the message printed.
bool readReadOptions(const QCommandLineParser &p, core::formats::ReadOptions &options);

} // namespace brakelab::app::cli
