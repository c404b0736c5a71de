// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/formats/decoder.h"
#include "core/model/recorded_run.h"
#include "core/result.h"

#include <QByteArrayView>
#include <QString>
#include <QStringView>

#include <functional>
#include <memory>
#include <optional>

/// Reader registry: format detection, decoder factory, whole-file reading, all from the format
/// table (format_table.h).
namespace brakelab::core::formats {

enum class LogFormat : quint8 {
    Auto,    ///< detect from content (detectLogFormat)
    Csv,     ///< BrakeLab run CSV ("# brakelab-run"), core/formats/csv_run.h
    Nmea,    ///< NMEA 0183 only
    Ubx,     ///< u-blox UBX (+ RTCM3 for the base position)
    Novatel, ///< NovAtel/Unicore ASCII + binary (+ RTCM3)
    Vbo,     ///< Racelogic VBOX .vbo
    Mixed,   ///< NMEA + NovAtel/Unicore + UBX + RTCM3 interleaved (what Auto uses for streams)
    Vbb,     ///< Racelogic VBOX .vbb binary (vbb_decoder.h)
    Sbf,     ///< Septentrio SBF (+ RTCM3), sbf_decoder.h
    Unicore, ///< Unicore binary AA 44 B5 and ASCII (+ RTCM3), novatel_decoder.h UnicoreDecoder
    // A new format's enumerator goes here, its row in format_table.cpp (docs/decoding.md).
    Count ///< not a format: the number of formats
};
inline constexpr int kLogFormatCount = int(LogFormat::Count);

/// "auto", "csv", "nmea", "ubx", "novatel", "vbo", "mixed", "vbb", "sbf", "unicore" (case-insensitive; the rows of
/// format_table.cpp); nullopt otherwise.
std::optional<LogFormat> parseLogFormat(QStringView name);
QString logFormatName(LogFormat format);

/// Content sniffing of the first few KB: "# brakelab-run" -> Csv; "File created on" or
/// "[header]" -> Vbo; "VBB" + version 1 or 2 -> Vbb; anything else -> Mixed (never Auto).
LogFormat detectLogFormat(QByteArrayView head);

/// Incremental decoder for a stream format (Nmea, Ubx, Novatel, Vbo, Mixed, Vbb, Sbf, Unicore; Auto = Mixed).
/// Csv has no incremental decoder: returns nullptr.
std::unique_ptr<Decoder> makeDecoder(LogFormat format, const DecoderOptions &options = {});

struct ReadOptions {
    LogFormat format = LogFormat::Auto;
    std::optional<GeodeticOrigin> base; ///< CLI --base: user ENU origin
    bool acceptNmeaWithoutChecksum = false;
    /// A receiver described as data (receiver_profile.h): its sentences are read beside the
    /// stream formats (not from a run CSV or a VBOX file).
    std::shared_ptr<const ReceiverProfile> receiverProfile;
    /// Called while a stream format decodes, with the bytes decoded so far and the total
    /// (about every kProgressChunkBytes); returning false cancels: readLogData then returns
    /// ErrorCode::Cancelled. Called on the reading thread.
    std::function<bool(qint64 done, qint64 total)> progress;
};

/// Granularity of ReadOptions::progress.
inline constexpr qint64 kProgressChunkBytes = qint64(4) << 20;

/// The Io error of a file that cannot be opened: not found, not readable or another reason (the
/// system's words in args[1]), each its own MessageCode, one English detail.
Error openError(const QString &path, const QString &systemText);

/// Read and decode a whole log file. Io error if unreadable; Format/NoData error if nothing
/// decodable; otherwise the run with warnings and rejectedMessages. run.sourcePath = path.
Result<RecordedRun> readLogFile(const QString &path, const ReadOptions &options = {});
/// Same for bytes already in memory.
Result<RecordedRun> readLogData(QByteArrayView data, const QString &sourcePath,
                                const ReadOptions &options = {});

/// Parse "--base lat,lon,h" (degrees, degrees, ellipsoidal metres); nullopt when malformed.
std::optional<GeodeticOrigin> parseGeodeticOrigin(QStringView text);

} // namespace brakelab::core::formats
