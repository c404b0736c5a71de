// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/formats/decoder.h"
#include "core/formats/channel_collector.h"
#include "core/formats/local_frame.h"

#include <QByteArray>
#include <QStringList>

#include <vector>

/// Racelogic VBOX .vbo decoder (receiver-formats.md section 5).
///
/// Sections `File created on DD/MM/YYYY @ HH:MM[:SS]`, [header], [channel units], [comments],
/// [column names], [data] (others skipped). Columns are mapped by name (first occurrence of a
/// duplicated name wins): sats, time (UTC HHMMSS.SS), lat/long (MINUTES, +N / +W), velocity
/// (km/h; knots when [header] says "velocity knots"), heading, height, event-1/event1 (time from
/// the trigger edge back to this sample, s; vbox_common.h), Solution_Type (VBOX 3i: 0 none,
/// 1 GNSS, 2 DGPS, 3 RTK float, 4 RTK fixed, 5 fixed position, 6 IMU coast). sats: +64
/// brake-trigger input active (a rising edge = pedal event at the sample time - event-1; at the
/// sample time, with a warning naming the line, when event-1 is absent or does not fit),
/// +128 DGPS. Numbers may use scientific notation.
///
/// Time: UTC of the header date + time of day (+1 day per midnight wrap) -> GPS with the leap
/// second table, or with a "GPS Time offset by -N seconds" comment (leap = N, VBOX firmware
/// writes it). Without a date, GPS seconds of day. height is taken as the ellipsoidal height
/// [verify: VBOX manuals call it "height above sea level"].
namespace brakelab::core::formats {

class VboDecoder : public Decoder
{
public:
    explicit VboDecoder(DecoderOptions options = {});

    QString formatName() const override { return QStringLiteral("vbo"); }
    void feed(QByteArrayView bytes) override;
    std::vector<GnssEpoch> takeEpochs() override;
    std::vector<EventMark> takeEvents() override;
    Result<RecordedRun> finish() override;

private:
    enum class Section : quint8 { Preamble, Header, Units, Comments, ColumnNames, Data, Other };
    void line(QByteArrayView text, qint64 lineNo, qint64 offset);
    void dataLine(QByteArrayView text, qint64 lineNo, qint64 offset);
    void setColumns(QByteArrayView text);

    DecoderOptions m_options;
    QByteArray m_partial;     ///< incomplete last line
    qint64 m_offset = 0;      ///< stream offset of m_partial[0]
    qint64 m_lineNo = 0;
    Section m_section = Section::Preamble;
    bool m_haveDate = false;
    qint64 m_dayStartGpsNs = 0; ///< GPS ns of 00:00 UTC of the header date (+ leap)
    std::optional<int> m_leapSeconds;
    int m_year = 0, m_month = 0, m_day = 0;
    QStringList m_headerNames;
    QStringList m_units; ///< [channel units], blank lines included
    ChannelCollector m_channels; ///< the columns not read into epochs
    QStringList m_comments;
    // column indexes, -1 absent
    int m_cSats = -1, m_cTime = -1, m_cLat = -1, m_cLon = -1, m_cVel = -1, m_cHead = -1,
        m_cHeight = -1, m_cEvent = -1, m_cSolution = -1;
    int m_columnCount = 0;
    bool m_velocityKnots = false;
    qint64 m_lastTodNs = -1;
    int m_dayWraps = 0;
    bool m_prevTrigger = false;
    std::vector<GnssEpoch> m_epochs;
    std::size_t m_taken = 0;
    std::vector<EventMark> m_events;
    std::size_t m_eventsTaken = 0;
    std::vector<Warning> m_warnings;
    qint64 m_rejected = 0;
    qint64 m_dataRows = 0;
    LocalFrame m_liveFrame;
};

} // namespace brakelab::core::formats
