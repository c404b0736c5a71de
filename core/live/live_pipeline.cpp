// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/live/live_pipeline.h"

#include "core/formats/local_frame.h"
#include "core/formats/stream_decoder.h"

#include <QElapsedTimer>

#include <algorithm>
#include <cmath>

namespace brakelab::live {

namespace {

    using namespace brakelab::core;

    constexpr double kKmh = 1.0 / 3.6;
    constexpr double kStopSpeedMps = 0.5 * kKmh; // GB/T 44415 7.2.2: standstill below 0.5 km/h
    constexpr double kHardStopFromMps = 20.0 * kKmh; // flag stops from above 20 km/h ...
    constexpr double kHardStopDecelMps2 = 3.0; // ... with more than 3 m/s^2 mean decel
    constexpr double kMinRateHz = 20.0 * 0.995; // 5.4.1.3, with the analysis' clock tolerance
    constexpr double kRateWindowS = 2.0;
    constexpr std::size_t kMaxDisplayEpochs = 20000;
    constexpr qsizetype kDetectBytes = 512; // enough for detectLogFormat's magic strings
    constexpr qsizetype kTailKeep = 1 << 20; // bytes kept for decoder rotation
    // Absolute GPS times are > 2 weeks; GPS seconds of day are < 1 day (csv_run.cpp uses the same).
    constexpr double kAbsoluteTimeThresholdS = 2.0 * 604800.0;

} // namespace

double LiveStatus::secondsSinceLastEpoch() const
{
    if (lastEpochMonotonicMs < 0)
        return kNaN;
    return double(monotonicMs() - lastEpochMonotonicMs) / 1000.0;
}

LivePipeline::LivePipeline(LiveConfig config)
    : m_config(std::move(config))
{
    m_format = m_config.format;
    m_status.warnings = warning::kNoPedalInput;
    if (m_config.decoderOptions.base && m_config.decoderOptions.base->valid()) {
        m_origin = m_config.decoderOptions.base;
        m_originSource = OriginSource::UserSetting;
    }
    m_feedTimer.start();
}

LivePipeline::~LivePipeline() = default;

qint64 LivePipeline::rejectedMessages() const
{
    qint64 n = m_rejectedBefore;
    if (const auto *sd = dynamic_cast<const formats::StreamDecoder *>(m_decoder.get()))
        n += sd->context().rejected;
    return n;
}

qint64 LivePipeline::skippedBytes() const
{
    qint64 n = m_skippedBefore;
    if (const auto *sd = dynamic_cast<const formats::StreamDecoder *>(m_decoder.get()))
        n += sd->framer().skippedBytes();
    return n;
}

core::ReceiverIdentity LivePipeline::receiverSoFar() const
{
    core::ReceiverIdentity id = m_receiverBefore;
    if (const auto *sd = dynamic_cast<const formats::StreamDecoder *>(m_decoder.get()))
        id.merge(sd->context().receiverWithSignals());
    return id;
}

void LivePipeline::ensureDecoder(bool force)
{
    if (m_decoder || (!force && m_head.size() < kDetectBytes))
        return;
    if (m_format == formats::LogFormat::Auto)
        m_format = formats::detectLogFormat(m_head);
    // The run CSV is a file format, never a receiver stream: decode such bytes as a mixed
    // stream (nothing will decode, and the status says so).
    if (m_format == formats::LogFormat::Csv)
        m_format = formats::LogFormat::Mixed;
    m_decoder = formats::makeDecoder(m_format, m_config.decoderOptions);
    m_decoderBase = m_bytesFed - m_head.size();
    const QByteArray head = std::move(m_head);
    m_head.clear();
    m_decoder->feed(head);
}

void LivePipeline::feed(QByteArrayView bytes)
{
    if (m_finished || bytes.isEmpty())
        return;
    m_feedTimer.start();
    m_tail.append(bytes.data(), bytes.size());
    if (m_tail.size() > 2 * kTailKeep) {
        const qsizetype drop = m_tail.size() - kTailKeep;
        m_tail.remove(0, drop);
        m_tailBase += drop;
    }
    m_bytesFed += bytes.size();
    m_fedSinceFlush = true;
    m_status.bytesReceived = m_bytesFed;
    if (!m_decoder) {
        m_head.append(bytes.data(), bytes.size());
        ensureDecoder(false);
    } else {
        m_decoder->feed(bytes);
    }
    if (!m_decoder)
        return;
    collect();
    maybeRotateDecoder();
}

void LivePipeline::markGap()
{
    ++m_status.reconnects;
    LiveNotice n;
    n.kind = LiveNotice::Kind::Gap;
    n.timeS = std::isfinite(m_lastEpochTimeS) ? m_lastEpochTimeS : kNaN;
    n.journalOffset = m_bytesFed;
    n.detail = QStringLiteral("the link to the receiver was lost and reopened at journal offset %1")
                   .arg(m_bytesFed);
    m_notices.push_back(n);
    ++m_status.noticesRaised;
}

void LivePipeline::collect()
{
    for (const EventMark &ev : m_decoder->takeEvents())
        acceptEvent(ev);
    std::vector<GnssEpoch> epochs = m_decoder->takeEpochs();
    for (GnssEpoch &e : epochs)
        acceptEpoch(std::move(e));
    m_status.format = m_decoder->formatName();
}

void LivePipeline::acceptEvent(const EventMark &ev)
{
    if (!std::isfinite(ev.timeS) || ev.timeS <= m_lastEventTimeS)
        return; // re-read after a decoder rotation, or a duplicate
    m_lastEventTimeS = ev.timeS;
    ++m_status.eventsSeen;
    m_status.warnings &= ~warning::kNoPedalInput;
    EventMark mark = ev;
    if (mark.sourceOffset >= 0)
        mark.sourceOffset += m_decoderBase;
    const auto pos = std::upper_bound(m_pendingEvents.begin(), m_pendingEvents.end(), mark.timeS,
        [](double t, const EventMark &m) { return t < m.timeS; });
    m_pendingEvents.insert(pos, mark);
}

void LivePipeline::noteOrigin(const GnssEpoch &e)
{
    if (m_origin || !std::isfinite(e.latDeg) || !std::isfinite(e.lonDeg))
        return;
    // The decoder fixed its live origin at first use. The first epoch is the origin when its ENU
    // is zero; otherwise it is a base-station position the decoder saw.
    if (std::abs(e.eastM) < 1e-6 && std::abs(e.northM) < 1e-6
        && (!std::isfinite(e.upM) || std::abs(e.upM) < 1e-6)) {
        m_origin
            = GeodeticOrigin { e.latDeg, e.lonDeg, std::isfinite(e.heightM) ? e.heightM : 0.0 };
        m_originSource = OriginSource::FirstEpoch;
    } else if (const auto *sd = dynamic_cast<const formats::StreamDecoder *>(m_decoder.get());
               sd && sd->context().stationOrigin) {
        m_origin = *sd->context().stationOrigin;
        m_originSource = OriginSource::BaseStationMessage;
    }
}

void LivePipeline::applyEventsUpTo(double timeS)
{
    // An event belongs before the first epoch at or after its time (epoch a of 7.1).
    while (!m_pendingEvents.empty() && m_pendingEvents.front().timeS <= timeS) {
        const EventMark ev = m_pendingEvents.front();
        m_pendingEvents.erase(m_pendingEvents.begin());
        switch (m_status.phase) {
        case RunPhase::Idle:
            arm(ev);
            break;
        case RunPhase::Braking:
            break; // switch bounce or a second press while braking: the run in progress
        case RunPhase::Standstill:
            if (ev.timeS > m_status.standstillSinceS) {
                finalizeRun(); // a new run starts before the hold ended
                arm(ev);
            }
            break;
        }
    }
}

void LivePipeline::arm(const EventMark &ev)
{
    m_pedal = ev;
    m_status.phase = RunPhase::Braking;
    m_status.armedPedalTimeS = ev.timeS;
    m_status.standstillSinceS = kNaN;
    m_fastTimeS = kNaN;
    m_peakSpeedMps = 0;
}

void LivePipeline::acceptEpoch(GnssEpoch e)
{
    if (!std::isfinite(e.timeS))
        return;
    if (e.timeS <= m_lastEpochTimeS) {
        if (e.timeS > m_overlapUntilS) {
            ++m_status.epochsOutOfOrder; // not a re-read after rotation: the stream went back
            m_status.droppedEpochTimeS = e.timeS;
            m_status.droppedEpochAbsolute = e.timeS > kAbsoluteTimeThresholdS;
        }
        return;
    }
    ++m_decoderEpochs;
    m_status.droppedEpochTimeS = kNaN;
    if (e.sourceOffset >= 0) {
        e.sourceOffset += m_decoderBase;
        m_lastEpochStreamOffset = e.sourceOffset;
    }
    noteOrigin(e);
    applyEventsUpTo(e.timeS);
    m_lastEpochTimeS = e.timeS;
    m_bytesAtLastEpoch = m_bytesFed;

    // Status.
    ++m_status.epochsDecoded;
    m_status.hasEpoch = true;
    m_status.last = e;
    m_status.lastEpochMonotonicMs = monotonicMs();
    m_rateTimes.push_back(e.timeS);
    while (m_rateTimes.size() > 2 && m_rateTimes.front() < e.timeS - kRateWindowS)
        m_rateTimes.pop_front();
    const double span = m_rateTimes.back() - m_rateTimes.front();
    m_status.updateRateHz
        = m_rateTimes.size() >= 3 && span > 0 ? double(m_rateTimes.size() - 1) / span : kNaN;
    auto setBit = [this](quint32 bit, bool on) {
        m_status.warnings = on ? (m_status.warnings | bit) : (m_status.warnings & ~bit);
    };
    setBit(warning::kLowRate,
        std::isfinite(m_status.updateRateHz) && m_status.updateRateHz < kMinRateHz);
    setBit(warning::kNotRtkFixed, e.fixQuality != fix::kRtkFixed);
    setBit(warning::kNoEpochs, false);
    if (m_prevFix == fix::kRtkFixed && e.fixQuality != fix::kRtkFixed) {
        LiveNotice n;
        n.kind = LiveNotice::Kind::LeftRtkFixed;
        n.timeS = e.timeS;
        n.journalOffset = e.sourceOffset;
        n.pedalInputEverSeen = m_status.eventsSeen > 0;
        n.detail = QStringLiteral("fix left RTK fixed at %1 s (quality %2)")
                       .arg(e.timeS, 0, 'f', 2)
                       .arg(int(e.fixQuality));
        m_notices.push_back(n);
        ++m_status.noticesRaised;
    }
    m_prevFix = e.fixQuality;

    if (std::isfinite(e.speedMps)) {
        m_speed.push_back({ e.timeS, e.speedMps });
        while (!m_speed.empty() && m_speed.front().timeS < e.timeS - m_config.speedWindowS)
            m_speed.pop_front();
    }
    m_display.push_back(e);
    if (m_display.size() > kMaxDisplayEpochs)
        m_display.erase(m_display.begin(),
            m_display.begin() + std::ptrdiff_t(m_display.size() - kMaxDisplayEpochs));

    m_history.push_back(e);
    const double v = e.speedMps;
    switch (m_status.phase) {
    case RunPhase::Idle:
        // Hard stops nobody armed: flagged, never evaluated (the pedal time would be a guess).
        if (std::isfinite(v)) {
            m_peakSpeedMps = std::max(m_peakSpeedMps, v);
            if (v >= kHardStopFromMps) {
                m_fastTimeS = e.timeS;
                m_fastSpeedMps = v;
            } else if (v < kStopSpeedMps && std::isfinite(m_fastTimeS)) {
                const double decel = m_fastSpeedMps / (e.timeS - m_fastTimeS);
                if (decel > kHardStopDecelMps2) {
                    LiveNotice n;
                    n.kind = LiveNotice::Kind::StopWithoutPedal;
                    n.timeS = e.timeS;
                    n.speedKmh = m_peakSpeedMps * 3.6;
                    n.decelMps2 = decel;
                    n.journalOffset = e.sourceOffset;
                    n.pedalInputEverSeen = m_status.eventsSeen > 0;
                    n.detail = n.pedalInputEverSeen
                        ? QStringLiteral("stop at %1 s from %2 km/h (%3 m/s^2) without a pedal "
                                         "event: not evaluated")
                        : QStringLiteral("stop at %1 s from %2 km/h (%3 m/s^2) without a pedal "
                                         "event: no pedal event input has been seen in this "
                                         "session (switch not connected?); not evaluated");
                    n.detail = n.detail.arg(e.timeS, 0, 'f', 2)
                                   .arg(n.speedKmh, 0, 'f', 1)
                                   .arg(decel, 0, 'f', 1);
                    m_notices.push_back(n);
                    ++m_status.noticesRaised;
                }
                m_fastTimeS = kNaN;
                m_peakSpeedMps = 0;
            } else if (v < kStopSpeedMps) {
                m_peakSpeedMps = 0;
            }
        }
        break;
    case RunPhase::Braking:
        if (std::isfinite(v) && v < kStopSpeedMps && e.timeS > m_pedal.timeS) {
            m_status.phase = RunPhase::Standstill;
            m_status.standstillSinceS = e.timeS;
        }
        break;
    case RunPhase::Standstill:
        if (std::isfinite(v) && v >= kStopSpeedMps) {
            m_status.phase = RunPhase::Braking; // crept on: wait for the next standstill
            m_status.standstillSinceS = kNaN;
        } else if (e.timeS - m_status.standstillSinceS >= m_config.standstillHoldS - 1e-6) {
            finalizeRun();
        }
        break;
    }
    if (m_status.phase != RunPhase::Idle && e.timeS - m_pedal.timeS > m_config.maxRunS)
        finalizeRun();
    if (m_status.phase == RunPhase::Idle)
        pruneHistory();
}

void LivePipeline::pruneHistory()
{
    if (m_history.empty())
        return;
    const double keepFrom = m_history.back().timeS - m_config.preRollS;
    while (m_history.size() > 1
        && (m_historyBase < m_prevStopIndex || m_history.front().timeS < keepFrom)) {
        m_history.pop_front();
        ++m_historyBase;
    }
}

void LivePipeline::finalizeRun()
{
    const double startTime = m_pedal.timeS - m_config.preRollS;
    std::size_t first = std::size_t(std::max<qint64>(0, m_prevStopIndex - m_historyBase));
    while (first + 1 < m_history.size() && m_history[first].timeS < startTime)
        ++first;
    RecordedRun slice;
    slice.epochs.assign(m_history.begin() + std::ptrdiff_t(first), m_history.end());
    slice.pedalEvents = { m_pedal };
    if (m_origin) {
        slice.origin = *m_origin;
        slice.originSource = m_originSource;
    }
    slice.absoluteTime
        = !slice.epochs.empty() && slice.epochs.front().timeS > kAbsoluteTimeThresholdS;
    slice.sourcePath = m_sourcePath;
    slice.format = m_decoder ? m_decoder->formatName() : QString();
    // The receiver as the whole log names it: its serial chooses the register's receiver, its
    // signals are what gnss_signals judges (as analyze of the journal does).
    slice.receiver = receiverSoFar();
    const qint64 sliceStart = m_historyBase + qint64(first);

    // The slice is cut at a pedal event: it is evaluated from it, whatever trigger the form
    // chose for logs without one (a live slice keeps no further channels).
    TestConditions cond = m_config.conditions;
    cond.trigger = {};
    const Result<LogAnalysis> r = analyzeLog(slice, cond);
    const int index = m_runIndex++;
    if (!r || r->runs.empty()) {
        LiveNotice n;
        n.kind = LiveNotice::Kind::RunNotEvaluable;
        n.timeS = m_pedal.timeS;
        n.journalOffset = m_bytesFed;
        n.pedalInputEverSeen = true;
        n.run = index + 1;
        if (!r)
            n.error = r.error();
        else
            n.error = core::Error{core::ErrorCode::NotEvaluable, -1, -1, QString()};
        n.detail = QStringLiteral("run %1 (pedal at %2 s) could not be evaluated: %3")
                       .arg(index + 1)
                       .arg(m_pedal.timeS, 0, 'f', 3)
                       .arg(r ? QStringLiteral("no run") : r.error().toString());
        m_notices.push_back(n);
        ++m_status.noticesRaised;
    } else {
        LiveRun run;
        run.index = index;
        run.result = r->runs.front();
        run.result.index = index;
        // Epoch indices into the session's epochs, as `analyze` on the journal counts them.
        for (int *idx : { &run.result.epochA, &run.result.epochB, &run.result.epochE,
                 &run.result.epochE0, &run.result.firstEpoch, &run.result.lastEpoch })
            if (*idx >= 0)
                *idx += int(sliceStart);
        run.firstSessionEpoch = sliceStart;
        run.journalOffsetEnd = m_bytesFed;
        if (run.result.epochE0 >= 0)
            m_prevStopIndex = run.result.epochE0; // the next run starts at this stop (analyzeLog)
        run.run = std::move(slice);
        run.evaluationMs = double(m_feedTimer.nsecsElapsed()) / 1e6;
        m_runs.push_back(std::move(run));
        ++m_status.runsCompleted;
    }
    endRun();
}

void LivePipeline::endRun()
{
    m_status.phase = RunPhase::Idle;
    m_status.armedPedalTimeS = kNaN;
    m_status.standstillSinceS = kNaN;
    m_fastTimeS = kNaN;
    m_peakSpeedMps = 0;
    pruneHistory();
}

void LivePipeline::linkLost()
{
    // What the receiver said last no longer describes it: no rate, no fix until it is back.
    m_rateTimes.clear();
    m_status.updateRateHz = kNaN;
    m_status.warnings &= ~(warning::kLowRate | warning::kNotRtkFixed);
    m_prevFix = -1;
    if (m_status.phase == RunPhase::Idle)
        return;
    if (m_status.phase == RunPhase::Standstill) {
        // The stop is recorded (e0 and the standstill after it): the run is complete but for
        // the rest of the hold, and is evaluated.
        finalizeRun();
        return;
    }
    // A run cut by the link is no measurement of the vehicle: its last epoch is where the cable
    // went, not where the vehicle stopped (GB/T 44415-2024 7.2.2 needs e0), and the recording
    // has no gap before the cut (6.3.5 would pass). It ends here, said so, and is not judged.
    LiveNotice n;
    n.kind = LiveNotice::Kind::RunInterrupted;
    n.runIndex = m_runIndex++;
    n.pedalTimeS = m_pedal.timeS;
    n.timeS = std::isfinite(m_lastEpochTimeS) ? m_lastEpochTimeS : kNaN;
    n.absoluteTime = std::isfinite(n.timeS) && n.timeS > kAbsoluteTimeThresholdS;
    n.journalOffset = m_bytesFed;
    n.pedalInputEverSeen = true;
    n.detail = QStringLiteral("run %1 (pedal at %2 s): recording interrupted at %3 s (receiver "
                              "disconnected); not evaluated")
                   .arg(n.runIndex + 1)
                   .arg(m_pedal.timeS, 0, 'f', 3)
                   .arg(n.timeS, 0, 'f', 3);
    m_notices.push_back(n);
    ++m_status.noticesRaised;
    // The next run starts after the cut, as after a stop.
    m_prevStopIndex = m_historyBase + qint64(m_history.size());
    endRun();
}

void LivePipeline::maybeRotateDecoder()
{
    // A decoder keeps all its epochs for finish(): between runs, once it holds many, replace it.
    if (m_status.phase == RunPhase::Idle && m_decoderEpochs >= m_config.decoderRotateEpochs
        && m_origin)
        restartDecoder(false);
}

void LivePipeline::takeFinishedEpochs()
{
    // finish() flushes the epochs still held in the decoder's assembler and returns every epoch
    // again (with the final origin): take the ones after the last delivered, in the session frame.
    Result<RecordedRun> rest = m_decoder->finish();
    if (!rest)
        return;
    formats::LocalFrame frame;
    if (m_origin)
        frame.setOrigin(*m_origin, m_originSource);
    for (const EventMark &ev : rest->pedalEvents)
        acceptEvent(ev);
    for (GnssEpoch &e : rest->epochs) {
        if (e.timeS <= m_lastEpochTimeS)
            continue;
        if (m_origin)
            frame.toEnu(e);
        acceptEpoch(e);
    }
}

bool LivePipeline::restartDecoder(bool flushOld)
{
    // The new decoder starts at the first byte of the last delivered epoch: it re-reads that epoch
    // (skipped by time), the epochs the old one still held and any partial message at the end,
    // so no epoch is lost or doubled. The session origin is passed on, so ENU stays one frame.
    if (!m_decoder)
        return false;
    if (!flushOld
        && (m_lastEpochStreamOffset < m_tailBase || m_lastEpochStreamOffset >= m_bytesFed))
        return false;
    formats::DecoderOptions options = m_config.decoderOptions;
    if (m_origin)
        options.base = m_origin;
    std::unique_ptr<formats::Decoder> next = formats::makeDecoder(m_format, options);
    if (!next)
        return false;
    if (flushOld)
        takeFinishedEpochs();
    m_rejectedBefore = rejectedMessages();
    m_skippedBefore = skippedBytes();
    m_receiverBefore = receiverSoFar();
    m_decoder = std::move(next);
    qint64 from = m_lastEpochStreamOffset;
    if (from < m_tailBase || from > m_bytesFed)
        from = m_bytesFed;
    m_decoderBase = from;
    m_overlapUntilS = m_lastEpochTimeS;
    m_decoderEpochs = 0;
    ++m_rotations;
    if (from < m_bytesFed) {
        m_decoder->feed(QByteArrayView(m_tail).sliced(from - m_tailBase));
        collect();
    }
    return true;
}

void LivePipeline::flushIdle()
{
    // No bytes for a while (receiver paused, cable pulled, end of a replay): deliver the epochs
    // the decoder holds back (it finishes an epoch only when a later one starts).
    if (m_finished || !m_fedSinceFlush)
        return;
    m_fedSinceFlush = false;
    m_feedTimer.start(); // latencies of what the flush releases count from here
    if (!m_decoder) {
        ensureDecoder(true); // fewer bytes than the format detection waits for
        if (!m_decoder)
            return;
        collect();
    }
    restartDecoder(true);
}

void LivePipeline::finish()
{
    if (m_finished)
        return;
    ensureDecoder(true);
    m_finished = true;
    m_feedTimer.start();
    if (m_decoder)
        takeFinishedEpochs();
    if (m_status.phase != RunPhase::Idle)
        finalizeRun();
    // Pedal events after the last epoch: runs `analyze` would report as not evaluable.
    while (!m_pendingEvents.empty()) {
        arm(m_pendingEvents.front());
        m_pendingEvents.erase(m_pendingEvents.begin());
        finalizeRun();
    }
}

std::vector<GnssEpoch> LivePipeline::takeEpochs()
{
    std::vector<GnssEpoch> out;
    out.swap(m_display);
    return out;
}

std::vector<LiveRun> LivePipeline::takeRuns()
{
    std::vector<LiveRun> out;
    out.swap(m_runs);
    return out;
}

std::vector<LiveNotice> LivePipeline::takeNotices()
{
    std::vector<LiveNotice> out;
    out.swap(m_notices);
    return out;
}

} // namespace brakelab::live
