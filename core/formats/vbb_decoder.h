// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/formats/channel_collector.h"
#include "core/formats/decoder.h"
#include "core/formats/gnss_time.h"
#include "core/formats/local_frame.h"

#include <QByteArray>
#include <QStringList>

#include <optional>
#include <vector>

/// Racelogic VBOX .vbb binary decoder (current VBOX loggers; docs/decoding.md, "VBOX .vbb").
///
/// Layout as documented by Racelogic's CC0 readers (RacelogicVBOX/VBB-to-Python,
/// VBB-to-MATLAB): "VBB", a format version byte (1 or 2), 4 flag bytes (bit 0: big-endian
/// fields), the file's creation and modification date-times, then records, each one type byte:
///  5 group name (u8 group, string), 6 dictionary item (u8 group, string name, u8 value type,
///  value: the logger's UnitType, SerialNumber, firmware versions, Date, GNSS Offset, ...),
///  7 channel definition (u16 id, u8 group, strings short name, long name, units, u8 value type,
///  f64 scale, f64 offset, string metadata), 8 channel group (u8 group, u16 n, n u16 channel
///  ids: the layout of its samples), 9 sample (u32 time stamp in 100 us, u8 channel group, the
///  group's channel values), 13 binary dump (u16 block type, string name, u8 value type, byte
///  array: EEPROM images). Strings and byte arrays carry a 7-bit encoded length.
///
/// A sample of a group holding "time", "latitude" and "longitude" is one epoch, read like a .vbo
/// row (vbo_decoder.h): time = UTC time of day (the dictionary's Date, else the file's creation
/// date, gives the day; GNSS Offset = UTC - GPS gives the leap seconds), latitude/longitude in
/// minutes, longitude positive East (the .vbo text is positive West), velocity in its channel's
/// unit (km/h, knots, m/s, mph), heading, height, satellites (a plain count), Solution Type.
/// Every channel value is raw * scale + offset; a scale stored as a 32-bit float is read as the
/// decimal it stands for (0.001, not 0.0010000000475). "Event 1 time" > 0 marks a brake trigger:
/// pedal event at the sample time - event time (vbox_common.h).
///
/// A damaged file decodes up to the damage: the run keeps the epochs before it and a warning
/// ("VBB decoding stopped: ...") carries the damage's byte offset; without any epoch the Error
/// does.
namespace brakelab::core::formats {

/// What the .vbb header tells about the logger (dictionary items of group 0).
struct VbbInfo {
    int formatVersion = 0;
    QString unitType;     ///< "27490"
    QString serialNumber; ///< "12411"
    /// Firmware and module versions as named in the file ("PPC Version" -> "00.00 build 0543",
    /// "GNSS Version" -> "5.5.2+2306270006", ...), in file order.
    QList<QPair<QString, QString>> versions;
    std::optional<int> gnssOffsetS; ///< "GNSS Offset": UTC - GPS, s (-18)
};

class VbbDecoder : public Decoder
{
public:
    explicit VbbDecoder(DecoderOptions options = {});
    ~VbbDecoder() override;

    QString formatName() const override { return QStringLiteral("vbb"); }
    void feed(QByteArrayView bytes) override;
    std::vector<GnssEpoch> takeEpochs() override;
    std::vector<EventMark> takeEvents() override;
    Result<RecordedRun> finish() override;

    /// The header's logger information as far as read.
    const VbbInfo &info() const { return m_info; }

    struct Channel;
    struct Group;

private:
    enum class Step : quint8 { Done, NeedMore, Failed };
    void parse();
    Step parseHeader();
    Step parseRecord();
    void dictionaryItem(const QString &name, const QString &value, std::optional<double> number);
    bool resolve(Group &group, int id, qint64 at);
    void sample(const Group &group, const char *p, qint64 offset);
    void fail(qint64 offset, MessageCode why, QStringList args = {});

    DecoderOptions m_options;
    QByteArray m_buf;        ///< unparsed bytes
    qint64 m_bufOffset = 0;  ///< file offset of m_buf[0]
    qsizetype m_pos = 0;     ///< parse position in m_buf
    bool m_headerDone = false;
    bool m_bigEndian = true;
    bool m_failed = false;
    qint64 m_failOffset = -1;
    MessageCode m_failCode = MessageCode::None;
    QStringList m_failArgs;
    VbbInfo m_info;
    std::optional<CalendarDate> m_date;
    bool m_dateFromDictionary = false;
    std::vector<Channel> m_channels;
    std::vector<Group> m_groups; ///< index: group id (0..255)
    int m_loggedGroup = -1;      ///< the group whose further channels are kept
    ChannelCollector m_logged;   ///< its channels not read into epochs
    qint64 m_records = 0;
    qint64 m_samples = 0;
    qint64 m_otherSamples = 0;
    qint64 m_lastTodNs = -1;
    int m_dayWraps = 0;
    std::vector<GnssEpoch> m_epochs;
    std::size_t m_taken = 0;
    std::vector<EventMark> m_events;
    std::size_t m_eventsTaken = 0;
    std::vector<Warning> m_warnings;
    QStringList m_comments;
    qint64 m_rejected = 0;
    LocalFrame m_liveFrame;
};

} // namespace brakelab::core::formats
