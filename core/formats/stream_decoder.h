// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/formats/decoder.h"
#include "core/formats/local_frame.h"
#include "core/formats/message_handlers.h"
#include "core/formats/stream_framer.h"

#include <QString>

#include <functional>
#include <memory>

/// The framed-stream decoder: StreamFramer -> handler per frame kind (message_handlers.h) ->
/// EpochAssembler -> RecordedRun. Accepts NMEA, NovAtel/Unicore ASCII and binary, UBX and RTCM3
/// interleaved; a kind mask restricts it to one protocol family (format nmea/ubx/novatel).
namespace brakelab::core::formats {

/// Bit mask of FrameKind values.
using FrameKindMask = quint32;
inline constexpr FrameKindMask frameKindBit(FrameKind kind) { return 1u << int(kind); }
inline constexpr FrameKindMask kAllFrameKinds = (1u << kFrameKindCount) - 1;

/// How StreamDecoder::decodeBuffer cuts a buffer.
struct BufferDecodeOptions {
    int threads = 0;                           ///< 0: workerThreads()
    qint64 minPieceBytes = qint64(8) << 20;    ///< smaller pieces are not worth a thread
    qint64 cutSearchBytes = qint64(256) << 10; ///< how far past an even split to look for a cut
    /// Tests: called on the calling thread before it feeds the first piece, and after each back
    /// half a thread took (on that thread), so that a test can make one thread late.
    std::function<void()> beforeFirstPiece;
    std::function<void()> afterSteal;
};
/// What StreamDecoder::decodeBuffer did (for tests and benchmarks).
struct BufferDecodeStats {
    int pieces = 1;      ///< pieces decoded in parallel (1: one pass only)
    int stolen = 0;      ///< of them, the back halves a thread done early took from another
    bool joined = false; ///< the joined pieces were taken (false: decoded again in one pass)
};

class StreamDecoder : public Decoder, private FrameSink
{
public:
    /// `formatName` "" = name the run after the protocol that contributed most ("nmea", "ubx",
    /// "novatel"); frames whose kind is not in `kinds` are counted and ignored (one warning).
    StreamDecoder(QString formatName, FrameKindMask kinds, DecoderOptions options = {});
    ~StreamDecoder() override;

    QString formatName() const override;
    void feed(QByteArrayView bytes) override;
    std::vector<GnssEpoch> takeEpochs() override;
    std::vector<EventMark> takeEvents() override;
    Result<RecordedRun> finish() override;

    const DecodeContext &context() const { return m_ctx; }
    const StreamFramer &framer() const { return m_framer; }

    /// Progress of decodeBuffer: bytes done, total; false cancels (ErrorCode::Cancelled).
    using Progress = std::function<bool(qint64 done, qint64 total)>;
    using Factory = std::function<std::unique_ptr<StreamDecoder>()>;
    /// Decode a whole log held in memory, the same run finish() gives after one feed(data), on
    /// up to workerThreads() threads. The data are cut into pieces at NMEA epoch starts
    /// (findNmeaEpochStart), one per thread, and a thread done early takes the back half of the
    /// piece with the most left to feed (cut the same way, if at least minPieceBytes are left);
    /// one decoder from `make` per piece; the pieces' epochs, events,
    /// warnings and counts are joined in stream order with lines and offsets of the whole file.
    /// The joined run is taken only when a single pass provably gives the same: each cut falls on
    /// a frame boundary, no handler kept state a cut would change (DecodeContext::cutSensitive),
    /// every piece has the same time mode and leap seconds and its first epoch follows the
    /// previous piece's last by less than an hour; otherwise the data are decoded again in one
    /// pass. Streams without NMEA epochs, and short ones, are decoded in one pass.
    static Result<RecordedRun> decodeBuffer(const Factory &make, QByteArrayView data,
                                            const Progress &progress = {},
                                            const BufferDecodeOptions &options = {},
                                            BufferDecodeStats *stats = nullptr);

private:
    /// End of the stream piece: flush framer, handler hooks and assembler. Not the last piece:
    /// false when a frame is left incomplete at its end (the cut was not a frame boundary).
    bool finishPiece(bool last);
    /// The run from what finishPiece() left (sort, checks, ENU, warnings).
    Result<RecordedRun> buildRun();
    /// Append a later piece (decodeBuffer); false when the join would differ from one pass.
    bool absorb(StreamDecoder &next, qint64 lineBase);
    void onFrame(const Frame &frame) override;
    void onReject(const FrameReject &reject) override;
    void onSkipped(qint64 offset, qint64 line, qint64 length) override;
    void onComment(QByteArrayView text, qint64 offset, qint64 line) override;
    void collectReady();
    StreamSummary summary() const;

    QString m_formatName;
    FrameKindMask m_kinds;
    DecodeContext m_ctx;
    StreamFramer m_framer;
    std::vector<GnssEpoch> m_all;      ///< every finished epoch (finish() returns them)
    std::size_t m_taken = 0;           ///< m_all[0..m_taken) went out through takeEpochs()
    std::vector<EventMark> m_allEvents;
    std::size_t m_eventsTaken = 0;
    LocalFrame m_liveFrame;
    std::array<qint64, kFrameKindCount> m_disabledFrames{};
    qint64 m_skippedRuns = 0;
    bool m_finished = false;
    /// Framer statistics of absorbed pieces (decodeBuffer), added to m_framer's in summaries.
    std::array<qint64, kFrameKindCount> m_absorbedFrames{};
    qint64 m_absorbedSkipped = 0;
    qint64 m_bytesTotal = -1; ///< the whole buffer's size after absorb(), else from the framer
};

/// Mixed-stream decoder used by format auto: every protocol enabled.
class MixedStreamDecoder : public StreamDecoder
{
public:
    explicit MixedStreamDecoder(DecoderOptions options = {})
        : StreamDecoder(QString(), kAllFrameKinds, std::move(options))
    {
    }
};

} // namespace brakelab::core::formats
