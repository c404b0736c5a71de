// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/formats/log_reader.h"

#include <QStringList>

#include <span>

/// The log formats as one table (STYLE 5, GPXSee's parser list): each row names a format, how
/// its content is recognised and its decoder. parseLogFormat, logFormatName, detectLogFormat,
/// makeDecoder, readLogData and the open dialog's patterns all read these rows; nothing else
/// switches on LogFormat. Adding a format: docs/decoding.md, "Adding a format".
namespace brakelab::core::formats {

struct LogFormatRow {
    LogFormat format;
    const char *name;    ///< "vbo": the --format value, RecordedRun/session "format" names
    const char *aliases; ///< other accepted names, space-separated ("unicore"), or ""
    /// File name patterns for the open dialog, space-separated ("*.vbo"), or "".
    const char *patterns;
    /// Recognises the format from the first bytes of a log (at most 8 KB, as read: a BOM or
    /// leading blank lines included); nullptr: never recognised from content. Rows are asked
    /// in table order; a log no row recognises is read as Mixed.
    bool (*sniff)(QByteArrayView head);
    /// The incremental decoder; nullptr: no incremental decoder (readWhole reads it).
    std::unique_ptr<Decoder> (*make)(const DecoderOptions &options);
    /// Reads a whole log in memory; nullptr: through make() (readLogData).
    Result<RecordedRun> (*readWhole)(QByteArrayView data, const QString &sourcePath,
                                     const ReadOptions &options);
};

/// Every row, in LogFormat's order.
std::span<const LogFormatRow> logFormatTable();
inline const LogFormatRow &logFormatRow(LogFormat format) { return logFormatTable()[int(format)]; }

/// The formats' names for help and error texts, ", "-separated in table order ("auto, csv,
/// nmea, ..."); `streamsOnly`: only those with an incremental decoder (csv left out).
QString logFormatNameList(bool streamsOnly = false);

/// The rows' file name patterns ("*.csv", "*.nmea", ...), each once, in table order.
QStringList logFilePatterns();

} // namespace brakelab::core::formats
