// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/formats/log_reader.h"

#include "core/formats/format_table.h"
#include "core/formats/stream_decoder.h"
#include "core/memory_advice.h"

#include <QFile>
#include <QFileInfo>

#include <cmath>

namespace brakelab::core::formats {

std::optional<LogFormat> parseLogFormat(QStringView name)
{
    const QString n = name.trimmed().toString().toLower();
    for (const LogFormatRow &row : logFormatTable()) {
        if (n == QLatin1String(row.name))
            return row.format;
        for (const QString &alias : QString::fromLatin1(row.aliases).split(QLatin1Char(' '), Qt::SkipEmptyParts))
            if (n == alias)
                return row.format;
    }
    return std::nullopt;
}

QString logFormatName(LogFormat format)
{
    if (int(format) >= kLogFormatCount)
        return QString();
    return QLatin1String(logFormatRow(format).name);
}

LogFormat detectLogFormat(QByteArrayView head)
{
    head = head.first(std::min<qsizetype>(head.size(), 8192));
    for (const LogFormatRow &row : logFormatTable())
        if (row.sniff && row.sniff(head))
            return row.format;
    return LogFormat::Mixed;
}

std::unique_ptr<Decoder> makeDecoder(LogFormat format, const DecoderOptions &options)
{
    if (int(format) >= kLogFormatCount || !logFormatRow(format).make)
        return nullptr;
    return logFormatRow(format).make(options);
}

Result<RecordedRun> readLogData(QByteArrayView data, const QString &sourcePath,
                                const ReadOptions &options)
{
    LogFormat format = options.format;
    if (format == LogFormat::Auto)
        format = detectLogFormat(data);
    if (int(format) < kLogFormatCount && logFormatRow(format).readWhole)
        return logFormatRow(format).readWhole(data, sourcePath, options);
    DecoderOptions dopts;
    dopts.base = options.base;
    dopts.acceptNmeaWithoutChecksum = options.acceptNmeaWithoutChecksum;
    dopts.receiverProfile = options.receiverProfile;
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
