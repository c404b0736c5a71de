// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/live/live_types.h"

#include <QByteArray>
#include <QByteArrayView>
#include <QElapsedTimer>

#include <deque>
#include <memory>
#include <vector>

namespace brakelab::live {

/// One point of the live speed chart.
struct SpeedPoint {
    double timeS = core::kNaN; ///< GNSS time
    double speedMps = core::kNaN;
};

/// The thread-free heart of the recorder: receiver bytes in (exactly as journalled), decoded
/// epochs, live status, completed runs and notices out. SerialReader drives it from its worker
/// thread; tests and the latency benchmark drive it directly. Not thread-safe.
///
/// Run detection (docs/live-recording.md): a pedal event arms a run; the run ends once the speed
/// has stayed below 0.5 km/h (GB/T 44415 7.2.2) for LiveConfig::standstillHoldS. Its epochs, from
/// the previous run's stop (at most preRollS before the pedal) to that epoch, are evaluated with
/// analyzeLog at once. A hard stop without a pedal event is a notice, never a result.
///
/// Memory is bounded: the history holds at most preRollS + maxRunS of epochs, the speed series
/// speedWindowS, and the decoder is replaced every decoderRotateEpochs epochs between runs.
class LivePipeline
{
public:
    explicit LivePipeline(LiveConfig config = {});
    ~LivePipeline();
    LivePipeline(const LivePipeline &) = delete;
    LivePipeline &operator=(const LivePipeline &) = delete;

    /// Next bytes of the stream, in journal order; chunk boundaries may fall anywhere.
    void feed(QByteArrayView bytes);
    /// The link was lost and reopened: the bytes that follow may start mid-message.
    void markGap();
    /// The link to the receiver was lost (cable pulled, receiver off): call after flushIdle().
    /// A run in progress ends as interrupted at the last epoch (LiveNotice::RunInterrupted), not
    /// evaluated; the update rate and the fix are no longer known (status).
    void linkLost();
    /// No bytes for a while: deliver the epochs the decoder still holds (it finishes an epoch
    /// only when the next one starts, 0.5 s later). SerialReader calls it after 0.5 s of silence
    /// and when the link is lost. Harmless at any time.
    void flushIdle();
    /// End of the recording: flush the decoder, evaluate a run in progress. Call once.
    void finish();

    /// Epochs accepted since the last call (time order), for display. At most 20000 are kept.
    std::vector<GnssEpoch> takeEpochs();
    std::vector<LiveRun> takeRuns();
    std::vector<LiveNotice> takeNotices();

    /// Decoding part of the status (connection fields are SerialReader's).
    const LiveStatus &status() const { return m_status; }
    /// Speed over the last speedWindowS of GNSS time.
    const std::deque<SpeedPoint> &speedSeries() const { return m_speed; }

    /// RecordedRun::sourcePath of the run slices (the journal path).
    void setSourcePath(const QString &path) { m_sourcePath = path; }
    const LiveConfig &config() const { return m_config; }

    qint64 bytesFed() const { return m_bytesFed; }
    /// Bytes fed since the last accepted epoch (garbage / wrong baud rate detection).
    qint64 bytesSinceLastEpoch() const { return m_bytesFed - m_bytesAtLastEpoch; }
    /// Host ms since the last feed() began (latency of results produced by that feed).
    double msSinceFeed() const { return double(m_feedTimer.nsecsElapsed()) / 1e6; }
    qint64 decoderRotations() const { return m_rotations; }
    std::size_t historyEpochs() const { return m_history.size(); }
    /// Messages rejected by the decoders (checksum, malformed) and unrecognised bytes, where the
    /// decoder reports them.
    qint64 rejectedMessages() const;
    qint64 skippedBytes() const;

private:
    void ensureDecoder(bool force);
    void collect();
    void acceptEvent(const core::EventMark &ev);
    void acceptEpoch(GnssEpoch e);
    void applyEventsUpTo(double timeS);
    void arm(const core::EventMark &ev);
    void finalizeRun();
    void endRun();
    void noteOrigin(const GnssEpoch &e);
    void maybeRotateDecoder();
    bool restartDecoder(bool flushOld);
    void takeFinishedEpochs();
    void pruneHistory();
    /// What the stream said of its receiver so far, as RecordedRun::receiver of the whole log
    /// (the checks of the signals used, GB/T 44415-2024 5.4.1.1, read it).
    core::ReceiverIdentity receiverSoFar() const;

    LiveConfig m_config;
    QString m_sourcePath;
    std::unique_ptr<core::formats::Decoder> m_decoder;
    core::formats::LogFormat m_format = core::formats::LogFormat::Auto;
    QByteArray m_head; ///< bytes before the format is chosen
    QByteArray m_tail; ///< recent bytes, for decoder rotation
    qint64 m_tailBase = 0; ///< stream offset of m_tail[0]
    qint64 m_decoderBase = 0; ///< stream offset of the current decoder's byte 0
    qint64 m_bytesFed = 0;
    qint64 m_bytesAtLastEpoch = 0;
    qint64 m_decoderEpochs = 0;
    qint64 m_rotations = 0;
    qint64 m_rejectedBefore = 0, m_skippedBefore = 0; ///< of replaced decoders
    /// What the replaced decoders learnt of the receiver (its identity and the signals used).
    core::ReceiverIdentity m_receiverBefore;
    double m_overlapUntilS = -std::numeric_limits<double>::infinity();
    qint64 m_lastEpochStreamOffset = -1;
    bool m_finished = false;
    bool m_fedSinceFlush = false;

    std::optional<core::GeodeticOrigin> m_origin;
    core::OriginSource m_originSource = core::OriginSource::Unknown;

    LiveStatus m_status;
    double m_lastEpochTimeS = -std::numeric_limits<double>::infinity();
    double m_lastEventTimeS = -std::numeric_limits<double>::infinity();
    std::deque<double> m_rateTimes;
    std::deque<SpeedPoint> m_speed;
    std::vector<GnssEpoch> m_display;
    std::vector<core::EventMark> m_pendingEvents; ///< sorted, not yet reached by the epochs

    // Run detection.
    std::deque<GnssEpoch> m_history;
    qint64 m_historyBase = 0; ///< session index of m_history.front()
    qint64 m_prevStopIndex = 0; ///< session index of the previous run's e0
    core::EventMark m_pedal;
    int m_runIndex = 0;
    double m_fastTimeS = core::kNaN, m_fastSpeedMps = core::kNaN, m_peakSpeedMps = 0;
    int m_prevFix = -1;
    std::vector<LiveRun> m_runs;
    std::vector<LiveNotice> m_notices;
    QElapsedTimer m_feedTimer; ///< started when the bytes being decoded arrived
};

} // namespace brakelab::live
