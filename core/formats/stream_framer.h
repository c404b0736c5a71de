// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <memory>

#include <QByteArray>
#include <QByteArrayView>

#include <array>

/// Splits an arbitrary receiver byte stream into checksummed frames.
///
/// Recognised (the rows of frame_protocol.cpp; receiver-formats.md sections 1-3; RTCM 10403.x):
///  - NMEA 0183      `$`/`!` ... `*hh` CR/LF, up to kMaxNmeaBytes, XOR checksum (hex any case)
///  - NovAtel/Unicore ASCII `#`/`%` NAME ... `;` ... `*xxxxxxxx` CR/LF, CRC-32 between # and *
///  - UBX            B5 62 class id len16 payload CK_A CK_B (8-bit Fletcher)
///  - RTCM3          D3 (6 zero bits) len10 payload CRC-24Q
///  - NovAtel binary AA 44 12 (28-byte header) / AA 44 13 (12-byte short header), CRC-32
///  - Unicore binary AA 44 B5 (24-byte header), CRC-32
///  - Septentrio SBF `$@` CRC16 ID len16 (whole block, multiple of 4), CRC-16-CCITT
///
/// The stream may be fed in chunks of any size, may start mid-message and may hold garbage. A
/// candidate that fails its checksum or framing is reported to FrameSink::onReject and scanning
/// resumes one byte after its sync byte, so a real frame hidden behind a false sync is never
/// lost. Everything is bounded: no candidate is longer than its kMax*, every read is checked
/// against the buffered length, and every byte is consumed at most a bounded number of times.
/// A whole file fed in one chunk is framed in place (no copy); only a partial frame at the end of
/// a chunk is kept back.
///
/// `#` lines that do not look like a NovAtel log header (`#` + upper-case letter, e.g. gpsd's
/// `# Name: ...` capture headers) are reported as comments, not rejects. An NMEA candidate whose
/// checksum matches but which holds a non-printable byte or a second `$`/`!` is rejected (an XOR
/// collides once in 256 when a stray `$` in garbage spans a real sentence); a doubled start
/// (`$$GPTXT`) drops the first `$` silently.
namespace brakelab::core::formats {

enum class FrameKind : quint8 {
    Nmea,          ///< NMEA 0183 sentence incl. proprietary `$P...`
    NovatelAscii,  ///< NovAtel OEM or Unicore ASCII log (`#NAMEA,...`, `%NAMEA,...`)
    Ubx,           ///< u-blox UBX
    Rtcm3,         ///< RTCM 3.x
    NovatelBinary, ///< NovAtel OEM binary (AA 44 12 long or AA 44 13 short header)
    UnicoreBinary, ///< Unicore binary (AA 44 B5)
    Sbf,           ///< Septentrio SBF (`$@`, framed by the NMEA probe)
    // A new protocol's kind goes here, its row in frame_protocol.cpp (docs/decoding.md).
    Count ///< not a kind: the number of kinds
};
inline constexpr int kFrameKindCount = int(FrameKind::Count);
/// Short name for messages and statistics ("NMEA", "UBX", ...).
const char *frameKindName(FrameKind kind);

/// One complete frame. `bytes` views the framer's buffer and is valid only during the callback.
struct Frame {
    FrameKind kind = FrameKind::Nmea;
    /// The whole frame: sync .. checksum. NMEA/ASCII: `$`..`*hh` without the CR/LF.
    QByteArrayView bytes;
    qint64 offset = 0; ///< byte offset of the sync byte in the stream
    qint64 line = 1;   ///< 1-based line number at the sync byte (1 + LFs seen before it)
    /// False only for an NMEA sentence without `*hh`, delivered when
    /// FramerOptions::acceptNmeaWithoutChecksum is set.
    bool checksumPresent = true;
};

enum class RejectReason : quint8 {
    BadChecksum,     ///< complete frame, checksum/CRC mismatch
    MissingChecksum, ///< NMEA sentence without `*hh` (rejected by default)
    Truncated,       ///< stream ended, or the next sentence began, before the frame was complete
    TooLong,         ///< no terminator within the maximum length / implausible length field
    Malformed,       ///< illegal bytes or header fields
};
const char *rejectReasonName(RejectReason reason);

struct FrameReject {
    FrameKind kind = FrameKind::Nmea;
    RejectReason reason = RejectReason::Malformed;
    qint64 offset = 0;
    qint64 line = 1;
    qint64 length = 0; ///< bytes the candidate spanned (as far as known)
};

/// Receives the framer's output. onFrame/onReject are called in stream order.
class FrameSink
{
public:
    virtual ~FrameSink() = default;
    virtual void onFrame(const Frame &frame) = 0;
    virtual void onReject(const FrameReject &reject) = 0;
    /// A run of `length` bytes that belongs to no frame (garbage, unknown protocol), reported
    /// once per run when the next frame starts or at finish().
    virtual void onSkipped(qint64 offset, qint64 line, qint64 length)
    {
        Q_UNUSED(offset) Q_UNUSED(line) Q_UNUSED(length)
    }
    /// A `#` comment line (without its line end).
    virtual void onComment(QByteArrayView text, qint64 offset, qint64 line)
    {
        Q_UNUSED(text) Q_UNUSED(offset) Q_UNUSED(line)
    }
};

struct ReceiverProfile; // receiver_profile.h

struct FramerOptions {
    bool acceptNmeaWithoutChecksum = false; ///< NMEA without `*hh`: deliver instead of reject
    /// A receiver profile: a `$` or `#` line that starts with one of its tags is delivered whole
    /// as a comment line (onComment), whatever its checksum; the stream decoder hands it to the
    /// profile's handler.
    std::shared_ptr<const ReceiverProfile> profile;
};

struct FrameSyncIndex; // frame_protocol.h

/// Incremental framer; see the namespace brief. Not thread-safe; one per stream.
class StreamFramer
{
public:
    static constexpr int kMaxNmeaBytes = 1024;       ///< `$` .. LF
    static constexpr int kMaxAsciiLogBytes = 16384;  ///< `#` .. LF
    static constexpr int kMaxUbxPayload = 8192;
    static constexpr int kMaxNovatelBody = 16384;

    explicit StreamFramer(FrameSink &sink, FramerOptions options = {});

    /// Frame as much of `bytes` as possible; a trailing partial frame is kept for the next call.
    void feed(QByteArrayView bytes);
    /// End of stream: a kept partial frame is rejected as Truncated, trailing garbage reported.
    void finish();

    /// Start framing at stream `offset` on 1-based `line` (a piece of a larger stream, cut at a
    /// line start; see StreamDecoder's parallel decode). Call before the first feed().
    void setStart(qint64 offset, qint64 line)
    {
        m_streamOffset = offset;
        m_line = line;
    }
    /// Bytes of an incomplete frame kept back for the next feed() (0: every byte fed so far is
    /// framed, skipped or rejected).
    qint64 pendingBytes() const { return m_buf.size(); }
    qint64 line() const { return m_line; }

    qint64 bytesFed() const { return m_streamOffset + m_buf.size(); }
    qint64 frames(FrameKind kind) const { return m_frames[int(kind)]; }
    qint64 totalFrames() const;
    qint64 rejects() const { return m_rejects; }
    qint64 skippedBytes() const { return m_skippedBytes; }

private:
    qint64 process(const char *data, qint64 size, bool final);
    void flushSkipped();
    void advanceLines(const char *p, qint64 n);

    FrameSink &m_sink;
    FramerOptions m_options;
    const FrameSyncIndex *m_sync; ///< sync byte -> protocol row (frame_protocol.h)
    QByteArray m_buf;          ///< unconsumed tail of previous chunks
    qint64 m_streamOffset = 0; ///< stream offset of m_buf[0] / of the chunk being framed
    qint64 m_line = 1;         ///< line number at the framing position
    bool m_atLineStart = true;
    qint64 m_skipStart = -1;   ///< start of the current garbage run, -1 none
    qint64 m_skipLine = 1;
    qint64 m_skipLen = 0;
    bool m_skipAfterReject = false; ///< run began with a rejected candidate (already reported)
    bool m_truncReported = false;
    std::array<qint64, kFrameKindCount> m_frames{};
    qint64 m_rejects = 0;
    qint64 m_skippedBytes = 0;
};

} // namespace brakelab::core::formats
