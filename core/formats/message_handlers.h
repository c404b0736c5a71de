// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/formats/decoder.h"
#include "core/formats/epoch_assembler.h"
#include "core/formats/stream_framer.h"
#include "core/model/recorded_run.h"
#include "core/result.h"

#include <QString>
#include <QStringList>

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

/// CONTRACT between the stream decoder (framework) and the per-protocol message handlers.
///
/// StreamDecoder (stream_decoder.h) runs the StreamFramer and calls, for every frame with a valid
/// checksum and an enabled kind, exactly one handler below with the frame and the stream's one
/// DecodeContext. A handler:
///  1. decodes the messages it knows and describes each as an EpochPart with `timeNs` on the
///     GPS timeline (gnss_time.h), then calls `ctx.assembler.add(part)`. Absolute GPS time
///     (week/TOW, UTC date+time) is preferred: call `ctx.noteAbsoluteGpsTime(ns)` for every
///     absolute epoch time so the NMEA handler can date time-of-day-only sentences of the same
///     stream and TOW-only messages can be resolved (resolveTowNear). Never differentiate
///     positions for speed; put dual-antenna heading in trueHeadingDeg, motion direction in
///     courseDeg; set positionRank/fixRank/speedRank from epoch_assembler.h rank::.
///  2. reports a pedal event with `ctx.assembler.event(EventMark{gpsSeconds, channel, line,
///     offset})` (UBX TIM-TM2 rising edge, NovAtel MARKxTIME, ...).
///  3. stores GPS-UTC it learns (UBX NAV-TIMEGPS/TIMELS, NovAtel TIME, Unicore header) in
///     `ctx.leapSeconds`, and a base-station position in `ctx.stationOrigin`
///     (ellipsoidal height).
///  4. counts a frame it recognises but does not use (e.g. MON-VER, RANGEA) with
///     `ctx.ignoredMessages++` (silently), a frame it cannot decode (wrong length for its id,
///     invalid fields) with `ctx.reject(frame, reason)`, and a frame type it has no decoder
///     for at all with `ctx.unsupported(frame)`.
///  5. keeps protocol state between frames in its own struct behind
///     `ctx.stateSlot<YourState>()` (std::shared_ptr<void>, created on first use with
///     std::make_shared<YourState>()), and registers a flush in `ctx.finishHooks` if it holds
///     parts back. Never throws, never reads outside frame.bytes (length-check each message).
///  6. must be fast: no heap allocation per frame on the hot path (QByteArrayView, std::from_chars).
///
/// The handlers are free functions so each protocol lives in its own file; each is named in its
/// row of the protocol table (frame_protocol.cpp):
///  - handleNmeaFrame           nmea_decoder.cpp     (framework engineer)
///  - handleRtcm3Frame          rtcm3.cpp            (framework engineer; 1005/1006 base)
///  - handleUbxFrame            ubx_decoder.cpp      (UBX engineer)
///  - handleNovatelAsciiFrame   novatel_decoder.cpp  (NovAtel/Unicore engineer; also Unicore ASCII,
///                              distinguished by header field 2 = GPS|BDS)
///  - handleNovatelBinaryFrame  novatel_decoder.cpp  (frame.kind NovatelBinary or UnicoreBinary)
///  - handleSbfFrame            sbf_decoder.cpp      (Septentrio SBF)
/// Each handler must be defined exactly once in the library. (During the parallel development a
/// handler_stubs.cpp held weak no-op definitions counting frames as unsupported; it was deleted
/// when ubx_decoder.cpp / novatel_decoder.cpp landed. A new protocol gets the same treatment.)
///
/// Time keys: EpochPart::timeNs is rounded to the millisecond to find its epoch, so messages of
/// one epoch (NMEA UTC + leap, UBX iTOW, NovAtel week/seconds) merge when they name the same
/// instant; an epoch is complete once the stream is more than 0.5 s away from it.
namespace brakelab::core::formats {

/// What the run's timeline is. Set by the first handler that produces a time.
enum class TimeMode : quint8 {
    Unknown,
    Absolute,     ///< ns since the GPS epoch (RecordedRun::absoluteTime = true)
    SecondsOfDay, ///< GPS ns of day: no date anywhere in the stream (NMEA GGA-only, ...)
};

/// Warnings a stream gives once. A parallel decode (stream_decoder.h) keeps the first of each tag
/// over all pieces, so the merged run lists what one sequential pass would.
enum class OnceTag : quint8 {
    None = 0,
    NmeaNoSeparation,
    NmeaNoChecksum,
    NmeaDateJump,
    NovatelUnknownTime,
    StationMoved,
    Unsupported, ///< + FrameKind: one per protocol kind
    Count = Unsupported + kFrameKindCount,
};
static_assert(int(OnceTag::Count) <= 64);

/// Shared state of one decoded stream, passed to every handler.
struct DecodeContext {
    explicit DecodeContext(DecoderOptions opts = {}) : options(std::move(opts)) {}

    DecoderOptions options;
    EpochAssembler assembler;
    TimeMode timeMode = TimeMode::Unknown;
    /// GPS - UTC, s, as told by the stream (else gnss_time.h's table is used).
    std::optional<int> leapSeconds;
    /// Latest absolute GPS time any handler saw, ns; -1 none yet.
    qint64 lastAbsoluteGpsNs = -1;
    /// Base-station position from the stream (RTCM 1005/1006 ARP, ...).
    std::optional<GeodeticOrigin> stationOrigin;
    /// What the stream says of its receiver (Unicore VERSION, ...): RecordedRun::receiver.
    ReceiverIdentity receiver;

    std::vector<Warning> warnings;
    std::vector<OnceTag> warningTags; ///< parallel to warnings: the OnceTag of each, or None
    qint64 suppressedWarnings = 0;
    /// Set by a handler when the meaning of a frame depends on earlier frames in a way a stream
    /// cut into pieces cannot reproduce (UBX/binary protocol state, MARKxPOS pairing, ...): a
    /// parallel decode is then redone in one pass (StreamDecoder::decodeParallel).
    bool cutSensitive = false;
    qint64 rejected = 0;          ///< checksum/framing rejects + undecodable messages
    qint64 unsupportedFrames = 0; ///< valid frames of a protocol/message without a decoder
    qint64 ignoredMessages = 0;   ///< valid, known, deliberately unused messages
    std::array<qint64, kFrameKindCount> usedFrames{}; ///< frames that contributed to epochs
    QStringList comments;

    /// A protocol's state kept between frames, one slot per state type (NmeaState, UbxState,
    /// ...): empty until the handler fills it with std::make_shared<T>() on first use.
    template <class T>
    std::shared_ptr<void> &stateSlot()
    {
        for (auto &[key, slot] : m_states)
            if (key == &kStateKey<T>)
                return slot;
        return m_states.emplace_back(&kStateKey<T>, nullptr).second;
    }
    /// The state of type T, nullptr when the stream has none yet.
    template <class T>
    T *stateIf()
    {
        return static_cast<T *>(stateSlot<T>().get());
    }
    /// Called once by StreamDecoder::finish() before the assembler is flushed.
    std::vector<std::function<void(DecodeContext &)>> finishHooks;

    /// Store a warning (capped at options.maxWarnings).
    void warn(qint64 line, qint64 offset, const QString &detail, OnceTag tag = OnceTag::None);
    /// True the first time `tag` is asked for in this stream.
    bool firstTime(OnceTag tag)
    {
        const quint64 bit = quint64(1) << int(tag);
        const bool first = !(m_once & bit);
        m_once |= bit;
        return first;
    }
    /// warn() the first time `tag` occurs in this stream.
    void warnOnce(OnceTag tag, qint64 line, qint64 offset, const QString &detail)
    {
        if (firstTime(tag))
            warn(line, offset, detail, tag);
    }
    /// Count a reject and warn: "<KIND> at offset N: detail".
    void reject(const Frame &frame, const QString &detail);
    /// Count a recognised frame without a decoder (one warning per protocol kind).
    void unsupported(const Frame &frame);
    /// Note a frame that contributed data (for the run's format name and the summary).
    void used(const Frame &frame) { ++usedFrames[int(frame.kind)]; }
    /// Note an absolute GPS epoch time (ns); sets timeMode to Absolute if still Unknown.
    void noteAbsoluteGpsTime(qint64 gpsNs);

private:
    template <class T>
    static constexpr char kStateKey = 0; ///< its address names T's slot
    quint64 m_once = 0; ///< bit per OnceTag
    std::vector<std::pair<const void *, std::shared_ptr<void>>> m_states;
};

/// NMEA 0183 sentence (nmea_decoder.cpp).
void handleNmeaFrame(const Frame &frame, DecodeContext &ctx);
/// RTCM3: counted, 1005/1006 give ctx.stationOrigin (rtcm3.cpp).
void handleRtcm3Frame(const Frame &frame, DecodeContext &ctx);
/// u-blox UBX frame, checksum verified, bytes = B5 62 .. CK_B (ubx_decoder.cpp).
void handleUbxFrame(const Frame &frame, DecodeContext &ctx);
/// NovAtel OEM or Unicore ASCII log, CRC verified, bytes = `#`.. `*xxxxxxxx` (novatel_decoder.cpp).
void handleNovatelAsciiFrame(const Frame &frame, DecodeContext &ctx);
/// NovAtel (AA 44 12 / AA 44 13) or Unicore (AA 44 B5) binary log, CRC verified, bytes = sync ..
/// CRC (novatel_decoder.cpp).
void handleNovatelBinaryFrame(const Frame &frame, DecodeContext &ctx);
/// Septentrio SBF block, CRC verified, bytes = `$@` .. end of block (sbf_decoder.cpp).
void handleSbfFrame(const Frame &frame, DecodeContext &ctx);

} // namespace brakelab::core::formats
