// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/analysis/evaluation_options.h" // filterModeKey
#include "core/analysis/run_result.h"
#include "core/model/recorded_run.h"

#include <QJsonArray>
#include <QJsonObject>

#include <functional>

namespace brakelab::core {

/// The JSON object of one run, as `brakelab-cli analyze --json` prints it inside {"runs": [...]}
/// (docs/cli.md). Figures in the units of GB/T 44415 (km/h, m, m/s^2, s, degrees); a figure that
/// could not be evaluated is null.
QJsonObject runToJson(const BrakeRunResult &run);

/// {"method", "k", "trials", "figures": {KEY: {"u", "U", "interval", "budget"}}, "noise"}
/// (docs/cli.md), figures in their printed units.
QJsonObject uncertaintyToJson(const RunUncertainty &u);

/// {"runs": [...], "warnings": [...], "nominal_rate_hz": ...}
QJsonObject analysisToJson(const LogAnalysis &analysis);

/// The document `brakelab-cli analyze --json` prints: analysisToJson() with the log's "source",
/// "format", "receiver" and "rejected_messages".
QJsonObject logAnalysisToJson(const LogAnalysis &analysis, const RecordedRun &log);

class JsonTextWriter;
/// The same document written straight to text, without the QJsonObject tree of every run: byte
/// for byte QJsonDocument(logAnalysisToJson(analysis, log)).toJson(QJsonDocument::Indented)
/// (tests/core/tst_json_text.cpp). Every function here is this writer's text: the QJsonObject
/// forms read it back, so that a key is defined once.
/// `beforeRun(i)`, when given, is called before run i is written: a caller whose runs are still
/// being finished waits there (analyzeLog's `ready`).
void writeLogAnalysisJson(JsonTextWriter &out, const LogAnalysis &analysis, const RecordedRun &log,
                          const std::function<void(std::size_t)> &beforeRun = {});

/// {"vendor", "model", "serial", "firmware", "constellations": [...], "frequencies": [...]}:
/// what the log says of its receiver (RecordedRun::receiver); a key is absent when unknown.
QJsonObject receiverToJson(const ReceiverIdentity &receiver);

/// [{"role", "model", "serial", "certificate", "valid_until", "status"}]: the instruments of a
/// log (RunInstruments::all()), `status` the certificate's on the test date.
QJsonArray instrumentsToJson(const RunInstruments &instruments);

QString checkStatusKey(CheckStatus s);  ///< "pass", "fail", "not_evaluable", "conditional_pass", ...
QString headingSourceKey(HeadingSource s); ///< "dual_antenna", "course_over_ground", "none"

} // namespace brakelab::core
