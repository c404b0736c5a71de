// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/formats/log_reader.h"

#include "core/formats/csv_run.h"
#include "core/formats/local_frame.h"
#include "core/formats/nmea_decoder.h"
#include "core/formats/novatel_decoder.h"
#include "core/formats/stream_decoder.h"
#include "core/formats/ubx_decoder.h"
#include "core/formats/vbo_decoder.h"
#include "core/memory_advice.h"

#include <QFile>
#include <QFileInfo>

#include <cmath>

namespace brakelab::core::formats {

std::optional<LogFormat> parseLogFormat(QStringView name)
{
    const QString n = name.trimmed().toString().toLower();
    if (n == QLatin1String("auto"))
        return LogFormat::Auto;
    if (n == QLatin1String("csv"))
        return LogFormat::Csv;
    if (n == QLatin1String("nmea"))
        return LogFormat::Nmea;
    if (n == QLatin1String("ubx"))
        return LogFormat::Ubx;
    if (n == QLatin1String("novatel") || n == QLatin1String("unicore"))
        return LogFormat::Novatel;
    if (n == QLatin1String("vbo"))
        return LogFormat::Vbo;
    if (n == QLatin1String("mixed"))
        return LogFormat::Mixed;
    return std::nullopt;
}

QString logFormatName(LogFormat format)
{
    switch (format) {
    case LogFormat::Auto: return QStringLiteral("auto");
    case LogFormat::Csv: return QStringLiteral("csv");
    case LogFormat::Nmea: return QStringLiteral("nmea");
    case LogFormat::Ubx: return QStringLiteral("ubx");
    case LogFormat::Novatel: return QStringLiteral("novatel");
    case LogFormat::Vbo: return QStringLiteral("vbo");
    case LogFormat::Mixed: return QStringLiteral("mixed");
    }
    return QString();
}

LogFormat detectLogFormat(QByteArrayView head)
{
    head = head.first(std::min<qsizetype>(head.size(), 8192));
    // Skip a UTF-8 BOM and leading blank lines.
    qsizetype i = 0;
    if (head.size() >= 3 && quint8(head[0]) == 0xEF && quint8(head[1]) == 0xBB
        && quint8(head[2]) == 0xBF)
        i = 3;
    while (i < head.size() && (head[i] == '\r' || head[i] == '\n' || head[i] == ' '))
        ++i;
    const QByteArrayView rest = head.sliced(i);
    if (rest.startsWith("# brakelab-run"))
        return LogFormat::Csv;
    if (rest.startsWith("File created on") || head.indexOf("\n[header]") >= 0
        || rest.startsWith("[header]"))
        return LogFormat::Vbo;
    return LogFormat::Mixed;
}

std::unique_ptr<Decoder> makeDecoder(LogFormat format, const DecoderOptions &options)
{
    switch (format) {
    case LogFormat::Nmea:
        return std::make_unique<NmeaDecoder>(options);
    case LogFormat::Ubx:
        return std::make_unique<UbxDecoder>(options);
    case LogFormat::Novatel:
        return std::make_unique<NovatelDecoder>(options);
    case LogFormat::Vbo:
        return std::make_unique<VboDecoder>(options);
    case LogFormat::Auto:
    case LogFormat::Mixed:
        return std::make_unique<MixedStreamDecoder>(options);
    case LogFormat::Csv:
        return nullptr;
    }
    return nullptr;
}

Result<RecordedRun> readLogData(QByteArrayView data, const QString &sourcePath,
                                const ReadOptions &options)
{
    LogFormat format = options.format;
    if (format == LogFormat::Auto)
        format = detectLogFormat(data);
    if (format == LogFormat::Csv) {
        Result<RecordedRun> run = readRunCsv(data, sourcePath);
        if (run && options.base && options.base->valid()) {
            // A CSV carries ENU already; a user base only re-bases runs that kept lat/lon.
            const bool geodetic = !run->epochs.empty() && std::isfinite(run->epochs.front().latDeg);
            if (geodetic)
                applyLocalFrame(run.value(), options.base);
        }
        return run;
    }
    DecoderOptions dopts;
    dopts.base = options.base;
    dopts.acceptNmeaWithoutChecksum = options.acceptNmeaWithoutChecksum;
    std::unique_ptr<Decoder> decoder = makeDecoder(format, dopts);
    if (!decoder)
        return Error{ErrorCode::InvalidArgument, -1, -1, QStringLiteral("no decoder for this format")};
    Result<RecordedRun> run = Error{};
    if (dynamic_cast<StreamDecoder *>(decoder.get())) {
        // Framed protocols: on all cores when the log is large (StreamDecoder::decodeBuffer).
        run = StreamDecoder::decodeBuffer(
            [&] {
                return std::unique_ptr<StreamDecoder>(
                    static_cast<StreamDecoder *>(makeDecoder(format, dopts).release()));
            },
            data, options.progress);
    } else {
        // Chunks are any-boundary safe (the decoder contract), so progress costs only the calls.
        for (qint64 at = 0; at < data.size(); at += kProgressChunkBytes) {
            const qint64 n = std::min<qint64>(kProgressChunkBytes, data.size() - at);
            decoder->feed(data.sliced(at, n));
            if (options.progress && !options.progress(at + n, data.size()))
                return Error{ErrorCode::Cancelled, -1, -1, QStringLiteral("cancelled")};
        }
        run = decoder->finish();
    }
    if (run)
        run->sourcePath = sourcePath;
    return run;
}

Error openError(const QString &path, const QString &systemText)
{
    // The system's words are English (strerror); the code lets the ui say it in its language.
    const QFileInfo info(path);
    const MessageCode what = !info.exists()       ? MessageCode::FileNotFound
                             : !info.isReadable() ? MessageCode::FileNotReadable
                                                  : MessageCode::FileNotOpened;
    return Error::coded(ErrorCode::Io, what, {path, systemText});
}

Result<RecordedRun> readLogFile(const QString &path, const ReadOptions &options)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return openError(path, file.errorString());
    const qint64 size = file.size();
    if (size == 0)
        return Error::coded(ErrorCode::NoData, MessageCode::FileEmpty, {path});
    // Map the file (no copy), all pages at once; fall back to reading it.
    if (uchar *mapped = file.map(0, size)) {
        advisePopulateRead(mapped, std::size_t(size));
        Result<RecordedRun> run = readLogData(
            QByteArrayView(reinterpret_cast<const char *>(mapped), size), path, options);
        file.unmap(mapped);
        return run;
    }
    const QByteArray all = file.readAll();
    if (all.size() != size)
        return Error::coded(ErrorCode::Io, MessageCode::FileNotRead, {path, file.errorString()});
    return readLogData(all, path, options);
}

std::optional<GeodeticOrigin> parseGeodeticOrigin(QStringView text)
{
    const QList<QStringView> parts = text.split(QLatin1Char(','));
    if (parts.size() != 3)
        return std::nullopt;
    bool ok1 = false, ok2 = false, ok3 = false;
    GeodeticOrigin o;
    o.latDeg = parts[0].trimmed().toDouble(&ok1);
    o.lonDeg = parts[1].trimmed().toDouble(&ok2);
    o.heightM = parts[2].trimmed().toDouble(&ok3);
    if (!ok1 || !ok2 || !ok3 || std::abs(o.latDeg) > 90 || std::abs(o.lonDeg) > 180
        || !std::isfinite(o.heightM))
        return std::nullopt;
    return o;
}

} // namespace brakelab::core::formats
