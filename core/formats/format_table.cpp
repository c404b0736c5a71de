// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/formats/format_table.h"

#include "core/formats/csv_run.h"
#include "core/formats/local_frame.h"
#include "core/formats/novatel_decoder.h"
#include "core/formats/nmea_decoder.h"
#include "core/formats/sbf_decoder.h"
#include "core/formats/stream_decoder.h"
#include "core/formats/ubx_decoder.h"
#include "core/formats/vbb_decoder.h"
#include "core/formats/vbo_decoder.h"

#include <array>
#include <cmath>

namespace brakelab::core::formats {

namespace {

template <class D>
std::unique_ptr<Decoder> make(const DecoderOptions &options)
{
    return std::make_unique<D>(options);
}

/// The text after a UTF-8 BOM and leading blank lines.
QByteArrayView textStart(QByteArrayView head)
{
    qsizetype i = 0;
    if (head.size() >= 3 && quint8(head[0]) == 0xEF && quint8(head[1]) == 0xBB
        && quint8(head[2]) == 0xBF)
        i = 3;
    while (i < head.size() && (head[i] == '\r' || head[i] == '\n' || head[i] == ' '))
        ++i;
    return head.sliced(i);
}

bool isRunCsv(QByteArrayView head) { return textStart(head).startsWith("# brakelab-run"); }

bool isVbo(QByteArrayView head)
{
    const QByteArrayView rest = textStart(head);
    return rest.startsWith("File created on") || head.indexOf("\n[header]") >= 0
        || rest.startsWith("[header]");
}

/// "VBB" and a format version Racelogic's readers know (vbb_decoder.h).
bool isVbb(QByteArrayView head)
{
    return head.size() >= 4 && head.startsWith("VBB") && (head[3] == 1 || head[3] == 2);
}

Result<RecordedRun> readCsv(QByteArrayView data, const QString &sourcePath, const ReadOptions &options)
{
    Result<RecordedRun> run = readRunCsv(data, sourcePath);
    if (run && options.base && options.base->valid()) {
        // A CSV carries ENU already; a user base only re-bases runs that kept lat/lon.
        const bool geodetic = !run->epochs.empty() && std::isfinite(run->epochs.front().latDeg);
        if (geodetic)
            applyLocalFrame(run.value(), options.base);
    }
    return run;
}

// One row per LogFormat, in the enum's order.
constexpr std::array<LogFormatRow, kLogFormatCount> kRows{{
    {LogFormat::Auto, "auto", "", "", nullptr, &make<MixedStreamDecoder>, nullptr},
    {LogFormat::Csv, "csv", "", "*.csv", &isRunCsv, nullptr, &readCsv},
    {LogFormat::Nmea, "nmea", "", "*.nmea *.txt *.log *.gps", nullptr, &make<NmeaDecoder>, nullptr},
    {LogFormat::Ubx, "ubx", "", "*.ubx", nullptr, &make<UbxDecoder>, nullptr},
    {LogFormat::Novatel, "novatel", "", "*.ascii", nullptr, &make<NovatelDecoder>, nullptr},
    {LogFormat::Vbo, "vbo", "", "*.vbo", &isVbo, &make<VboDecoder>, nullptr},
    {LogFormat::Mixed, "mixed", "", "*.bin *.dat", nullptr, &make<MixedStreamDecoder>, nullptr},
    {LogFormat::Vbb, "vbb", "", "*.vbb", &isVbb, &make<VbbDecoder>, nullptr},
    {LogFormat::Sbf, "sbf", "", "*.sbf", nullptr, &make<SbfDecoder>, nullptr},
    // Unicore binary has no content sniff (AA 44 is NovAtel's too): read as mixed, named unicore
    // when Unicore binary contributed most (frame_protocol.cpp's family).
    {LogFormat::Unicore, "unicore", "", "", nullptr, &make<UnicoreDecoder>,
     nullptr},
}};

constexpr bool rowsInFormatOrder()
{
    for (std::size_t i = 0; i < kRows.size(); ++i)
        if (int(kRows[i].format) != int(i))
            return false;
    return true;
}
static_assert(rowsInFormatOrder(), "format rows must follow LogFormat's order");

} // namespace

std::span<const LogFormatRow> logFormatTable() { return kRows; }

QString logFormatNameList(bool streamsOnly)
{
    QStringList names;
    for (const LogFormatRow &row : kRows)
        if (!streamsOnly || row.make)
            names.append(QLatin1String(row.name));
    return names.join(QStringLiteral(", "));
}

QStringList logFilePatterns()
{
    QStringList out;
    for (const LogFormatRow &row : kRows)
        for (const QString &p : QString::fromLatin1(row.patterns).split(QLatin1Char(' '), Qt::SkipEmptyParts))
            if (!out.contains(p))
                out.append(p);
    return out;
}

} // namespace brakelab::core::formats
