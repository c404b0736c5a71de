// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/formats/stream_decoder.h"

#include "core/formats/receiver_profile.h"

#include "core/formats/frame_protocol.h"
#include "core/formats/nmea_decoder.h"
#include "core/parallel.h"

#include <algorithm>
#include <atomic>
#include <mutex>
#include <thread>
#include <cmath>

namespace brakelab::core::formats {

// ---- DecodeContext -----------------------------------------------------------------------------

void DecodeContext::warn(Warning w, OnceTag tag)
{
    if (int(warnings.size()) >= options.maxWarnings) {
        ++suppressedWarnings;
        return;
    }
    warnings.push_back(std::move(w));
    warningTags.push_back(tag);
}

namespace {
/// The line a warning names: a binary frame has none (its LF bytes are data), so its warning
/// names the byte offset ("offset N: ..."), a text frame its line.
qint64 warningLine(FrameKind kind, qint64 line) { return frameProtocol(kind).textLine ? line : -1; }
} // namespace

void DecodeContext::reject(const Frame &frame, MessageCode why, QStringList args)
{
    ++rejected;
    args.prepend(QLatin1String(frameKindName(frame.kind)));
    warn(warningLine(frame.kind, frame.line), frame.offset, why, std::move(args));
}

void DecodeContext::reject(const Frame &frame, const QString &detail)
{
    ++rejected;
    warn(warningLine(frame.kind, frame.line), frame.offset,
         QStringLiteral("%1 message rejected: %2").arg(QLatin1String(frameKindName(frame.kind)), detail));
}

void DecodeContext::unsupported(const Frame &frame)
{
    ++unsupportedFrames;
    const auto tag = OnceTag(int(OnceTag::Unsupported) + int(frame.kind));
    if (firstTime(tag))
        warn(frame.line, frame.offset, MessageCode::WarnProtocolNotDecoded,
             {QLatin1String(frameKindName(frame.kind))}, tag);
}

void DecodeContext::noteAbsoluteGpsTime(qint64 gpsNs)
{
    lastAbsoluteGpsNs = gpsNs;
    if (timeMode == TimeMode::Unknown)
        timeMode = TimeMode::Absolute;
}

// ---- StreamDecoder -----------------------------------------------------------------------------

StreamDecoder::StreamDecoder(QString formatName, FrameKindMask kinds, DecoderOptions options)
    : m_formatName(std::move(formatName)),
      m_kinds(kinds),
      m_ctx(options),
      m_framer(*this, FramerOptions{options.acceptNmeaWithoutChecksum, options.receiverProfile})
{
}

StreamDecoder::~StreamDecoder() = default;

QString StreamDecoder::formatName() const
{
    if (!m_formatName.isEmpty())
        return m_formatName;
    // The family (protocol table) whose frames contributed most; a tie goes to the family whose
    // first row comes later (ubx over novatel over nmea).
    const char *best = nullptr;
    qint64 bestFrames = 0;
    const auto rows = frameProtocols();
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const char *family = rows[i].family;
        bool seen = !*family;
        for (std::size_t j = 0; j < i && !seen; ++j)
            seen = qstrcmp(rows[j].family, family) == 0;
        if (seen) // no family, or counted at its first row
            continue;
        qint64 n = 0;
        for (const FrameProtocol &other : rows)
            if (qstrcmp(other.family, family) == 0)
                n += m_ctx.usedFrames[int(other.kind)];
        if (n > 0 && n >= bestFrames) {
            best = family;
            bestFrames = n;
        }
    }
    return best ? QLatin1String(best) : QStringLiteral("mixed");
}

void StreamDecoder::feed(QByteArrayView bytes)
{
    if (m_finished)
        return;
    // A whole file at once: reserve generously (untouched capacity costs address space only).
    // The densest stream (a bare 60-byte GGA per epoch) has fewer than size/48 epochs.
    const bool first = m_all.empty();
    m_ctx.assembler.appendTo(std::move(m_all));
    if (bytes.size() > (1 << 20) && first)
        m_ctx.assembler.reserve(std::size_t(bytes.size() / 48));
    m_framer.feed(bytes);
    collectReady();
}

void StreamDecoder::onFrame(const Frame &frame)
{
    if (!(m_kinds & frameKindBit(frame.kind))) {
        ++m_disabledFrames[int(frame.kind)];
        return;
    }
    frameProtocol(frame.kind).handle(frame, m_ctx);
}

void StreamDecoder::onReject(const FrameReject &reject)
{
    if (!(m_kinds & frameKindBit(reject.kind)) && reject.reason != RejectReason::Truncated)
        return; // a protocol this decoder does not read: its damage is not our reject
    ++m_ctx.rejected;
    m_ctx.warn(warningLine(reject.kind, reject.line), reject.offset,
               MessageCode::WarnFrameRejected,
               {QLatin1String(frameKindName(reject.kind)),
                QLatin1String(rejectReasonName(reject.reason)), QString::number(reject.length)});
}

void StreamDecoder::onSkipped(qint64 offset, qint64 line, qint64 length)
{
    ++m_skippedRuns;
    m_ctx.warn(line, offset, MessageCode::WarnBytesSkipped, {QString::number(length)});
}

void StreamDecoder::onComment(QByteArrayView text, qint64 offset, qint64 line)
{
    if (const ReceiverProfile *profile = m_ctx.options.receiverProfile.get()) {
        if (const ProfileSentence *s = profile->match(text)) {
            Frame frame;
            frame.kind = FrameKind::Nmea;
            frame.bytes = text;
            frame.offset = offset;
            frame.line = line;
            handleProfileFrame(frame, *s, m_ctx);
            return;
        }
    }
    if (m_ctx.comments.size() < 1000)
        m_ctx.comments.append(QString::fromUtf8(text.data(), text.size()));
}

void StreamDecoder::collectReady()
{
    if (m_all.empty()) {
        m_all = m_ctx.assembler.takeEpochs(); // holds m_all's earlier epochs too (appendTo)
    } else {
        const std::vector<GnssEpoch> ready = m_ctx.assembler.takeEpochs();
        m_all.insert(m_all.end(), ready.begin(), ready.end());
    }
    for (EventMark &m : m_ctx.assembler.takeEvents())
        m_allEvents.push_back(m);
}

std::vector<GnssEpoch> StreamDecoder::takeEpochs()
{
    std::vector<GnssEpoch> out = takeSince(m_all, m_taken);
    toEnuLive(m_liveFrame, out, m_ctx.options.base, m_ctx.stationOrigin);
    return out;
}

std::vector<EventMark> StreamDecoder::takeEvents()
{
    return takeSince(m_allEvents, m_eventsTaken);
}

StreamSummary StreamDecoder::summary() const
{
    StreamSummary s;
    for (int k = 0; k < kFrameKindCount; ++k) {
        const qint64 n = m_framer.frames(FrameKind(k)) + m_absorbedFrames[k];
        if (n > 0)
            s.frames.append({QLatin1String(frameKindName(FrameKind(k))), n});
    }
    s.bytes = m_bytesTotal >= 0 ? m_bytesTotal : m_framer.bytesFed();
    s.rejected = m_ctx.rejected;
    s.unrecognisedBytes = m_framer.skippedBytes() + m_absorbedSkipped;
    s.unsupportedFrames = m_ctx.unsupportedFrames;
    for (qint64 d : m_disabledFrames)
        s.ignoredFrames += d;
    if (s.ignoredFrames > 0)
        s.format = m_formatName;
    return s;
}

Result<RecordedRun> StreamDecoder::finish()
{
    if (m_finished)
        return Error{ErrorCode::InvalidArgument, -1, -1, QStringLiteral("decoder already finished")};
    finishPiece(true);
    return buildRun();
}

bool StreamDecoder::finishPiece(bool last)
{
    m_finished = true;
    if (!last && m_framer.pendingBytes() > 0)
        return false;
    m_framer.finish();
    for (auto &hook : m_ctx.finishHooks)
        hook(m_ctx);
    m_ctx.assembler.flush();
    collectReady();
    return true;
}

Result<RecordedRun> StreamDecoder::buildRun()
{
    for (int k = 0; k < kFrameKindCount; ++k) {
        if (m_disabledFrames[k] > 0)
            m_ctx.warn(-1, -1, MessageCode::WarnFramesIgnored,
                       {QString::number(m_disabledFrames[k]),
                        QLatin1String(frameKindName(FrameKind(k))), m_formatName});
    }

    if (const ReceiverProfile *profile = m_ctx.options.receiverProfile.get()) {
        if (std::optional<Error> e = profileVerdict(*profile, m_ctx))
            return *e; // a profile that fits no line of the log names what did not fit
    }
    RecordedRun run;
    run.epochs = std::move(m_all);
    EpochAssembler::sortAndMergeEpochs(run.epochs);
    run.pedalEvents = std::move(m_allEvents);
    std::stable_sort(run.pedalEvents.begin(), run.pedalEvents.end(),
                     [](const EventMark &a, const EventMark &b) { return a.timeS < b.timeS; });
    run.absoluteTime = m_ctx.timeMode == TimeMode::Absolute;
    run.format = formatName();
    run.comments = m_ctx.comments;
    run.rejectedMessages = m_ctx.rejected;
    run.receiver = m_ctx.receiverWithSignals();
    if (const ReceiverProfile *profile = m_ctx.options.receiverProfile.get();
        profile && !profileVerdict(*profile, m_ctx) && (profile->required || profileFitted(m_ctx))) {
        ReceiverIdentity id;
        id.vendor = profile->vendor;
        id.model = profile->model;
        run.receiver.merge(id); // what the log says comes first
    }

    const bool usable = std::any_of(run.epochs.begin(), run.epochs.end(), [](const GnssEpoch &e) {
        return std::isfinite(e.latDeg) || std::isfinite(e.speedMps);
    });
    if (run.epochs.empty() || !usable) {
        qint64 frames = m_framer.totalFrames();
        for (qint64 n : m_absorbedFrames)
            frames += n;
        if (frames == 0)
            return Error::coded(ErrorCode::Format, MessageCode::StreamNotALog, summary().toArgs());
        return Error::coded(ErrorCode::NoData, MessageCode::StreamNoPosition,
                            QStringList{QString::number(run.epochs.size())} + summary().toArgs());
    }
    applyLocalFrame(run, m_ctx.options.base, m_ctx.stationOrigin);
    run.warnings = std::move(m_ctx.warnings);
    if (m_ctx.suppressedWarnings > 0)
        run.warnings.push_back(Warning::coded(-1, -1, MessageCode::WarnFurtherWarnings,
                                              {QString::number(m_ctx.suppressedWarnings)}));
    return run;
}

// ---- Parallel decode of a whole buffer ------------------------------------------------------

namespace {

/// Bytes fed per call, so progress and cancellation are seen.
constexpr qint64 kFeedSliceBytes = qint64(4) << 20;

void shiftLine(qint64 &line, qint64 base)
{
    if (line >= 0)
        line += base;
}

} // namespace

bool StreamDecoder::absorb(StreamDecoder &next, qint64 lineBase)
{
    DecodeContext &a = m_ctx;
    DecodeContext &b = next.m_ctx;
    if (a.cutSensitive || b.cutSensitive || a.timeMode != b.timeMode || a.leapSeconds != b.leapSeconds)
        return false;
    if (a.stationOrigin && b.stationOrigin
        && (a.stationOrigin->latDeg != b.stationOrigin->latDeg
            || a.stationOrigin->lonDeg != b.stationOrigin->lonDeg
            || a.stationOrigin->heightM != b.stationOrigin->heightM))
        return false; // one pass would warn about a moving base: let it
    // The assembler joins the parts of an epoch: a piece must begin after the last epoch before
    // it (an epoch split by the cut would show up here as an equal or earlier time), and close
    // enough that no date was guessed differently.
    if (m_all.empty() || next.m_all.empty())
        return false;
    auto byTime = [](const GnssEpoch &x, const GnssEpoch &y) { return x.timeS < y.timeS; };
    const double lastBefore = std::max_element(m_all.begin(), m_all.end(), byTime)->timeS;
    const double firstAfter = std::min_element(next.m_all.begin(), next.m_all.end(), byTime)->timeS;
    const double gap = firstAfter - lastBefore;
    if (!(gap > 0.0 && gap < 3600.0))
        return false;

    for (GnssEpoch &e : next.m_all)
        shiftLine(e.sourceLine, lineBase);
    m_all.insert(m_all.end(), next.m_all.begin(), next.m_all.end());
    std::vector<GnssEpoch>().swap(next.m_all); // its pages back before the run is built
    for (EventMark &m : next.m_allEvents) {
        shiftLine(m.sourceLine, lineBase);
        m_allEvents.push_back(m);
    }
    for (std::size_t i = 0; i < b.warnings.size(); ++i) {
        Warning w = b.warnings[i];
        const OnceTag tag = i < b.warningTags.size() ? b.warningTags[i] : OnceTag::None;
        if (tag != OnceTag::None && !a.firstTime(tag))
            continue;
        shiftLine(w.line, lineBase);
        a.warn(std::move(w), tag);
    }
    a.suppressedWarnings += b.suppressedWarnings;
    a.rejected += b.rejected;
    a.unsupportedFrames += b.unsupportedFrames;
    a.ignoredMessages += b.ignoredMessages;
    for (int k = 0; k < kFrameKindCount; ++k) {
        a.usedFrames[k] += b.usedFrames[k];
        m_disabledFrames[k] += next.m_disabledFrames[k];
        m_absorbedFrames[k] += next.m_framer.frames(FrameKind(k)) + next.m_absorbedFrames[k];
    }
    for (const QString &c : b.comments)
        if (a.comments.size() < 1000)
            a.comments.append(c);
    if (!a.stationOrigin)
        a.stationOrigin = b.stationOrigin;
    a.receiver.merge(b.receiver); // the earlier piece's fields first, as one pass keeps them
    a.signalsUsed.add(b.signalsUsed);
    for (std::size_t g = 0; g < a.bandsTracked.size(); ++g)
        a.bandsTracked[g] |= b.bandsTracked[g];
    m_skippedRuns += next.m_skippedRuns;
    m_absorbedSkipped += next.m_framer.skippedBytes() + next.m_absorbedSkipped;
    return true;
}

Result<RecordedRun> StreamDecoder::decodeBuffer(const Factory &make, QByteArrayView data,
                                                const Progress &progress,
                                                const BufferDecodeOptions &options,
                                                BufferDecodeStats *stats)
{
    BufferDecodeStats localStats;
    BufferDecodeStats &st = stats ? *stats : localStats;
    st = BufferDecodeStats{};
    const qint64 size = data.size();
    std::atomic<qint64> done{0};
    std::atomic<bool> cancel{false};
    auto onePass = [&]() -> Result<RecordedRun> {
        done.store(0);
        std::unique_ptr<StreamDecoder> d = make();
        d->m_ctx.assembler.reserve(std::size_t(size / 48));
        for (qint64 at = 0; at < size && !cancel.load(std::memory_order_relaxed); at += kFeedSliceBytes) {
            const qint64 n = std::min(kFeedSliceBytes, size - at);
            d->feed(data.sliced(at, n));
            if (progress && !progress(done.fetch_add(n, std::memory_order_relaxed) + n, size))
                cancel.store(true);
        }
        if (cancel.load())
            return Error{ErrorCode::Cancelled, -1, -1, QStringLiteral("cancelled")};
        return d->finish();
    };

    // Cuts at NMEA epoch starts near even splits.
    const int threads = options.threads > 0 ? options.threads : workerThreads();
    const int want = int(std::min<qint64>(threads, size / std::max<qint64>(options.minPieceBytes, 1)));
    std::vector<qint64> cuts{0};
    for (int k = 1; k < want; ++k) {
        const qint64 target = size * k / want;
        const qint64 c = findNmeaEpochStart(data, target, target + options.cutSearchBytes);
        if (c > cuts.back())
            cuts.push_back(c);
    }
    cuts.push_back(size);
    if (cuts.size() < 3)
        return onePass();

    // One piece per thread to start with. A thread done with its piece takes the back half of
    // the piece with the most bytes still to feed, cut at an NMEA epoch start as the first cuts
    // are: the cores finish together although one of them is shared (the window being built
    // while a log decodes ahead, a virtual machine's host taking time) or a piece is denser.
    struct Piece {
        qint64 begin = 0;
        qint64 end = 0;   ///< shrinks when its back is taken (under `lock`)
        qint64 fedTo = 0; ///< the end of the slice being fed (under `lock`)
        bool done = false;
        char clean = 1;
        std::unique_ptr<StreamDecoder> dec;
    };
    std::mutex lock;
    std::vector<std::unique_ptr<Piece>> pieces; // stable addresses; in order of creation
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
        auto p = std::make_unique<Piece>();
        p->begin = p->fedTo = cuts[k];
        p->end = cuts[k + 1];
        p->dec = make();
        pieces.push_back(std::move(p));
    }
    const qint64 minSteal = std::max<qint64>(options.minPieceBytes, 2 * options.cutSearchBytes);
    // The back half of the piece with the most left to feed, as a new piece; nullptr when no
    // piece has enough left (or it is cancelled).
    auto steal = [&]() -> Piece * {
        for (int attempt = 0; attempt < 4 && !cancel.load(std::memory_order_relaxed); ++attempt) {
            Piece *victim = nullptr;
            qint64 from = 0, to = 0;
            {
                const std::lock_guard<std::mutex> g(lock);
                for (const auto &p : pieces)
                    if (!p->done && p->end - p->fedTo > to - from) {
                        victim = p.get();
                        from = p->fedTo;
                        to = p->end;
                    }
            }
            if (!victim || to - from < minSteal)
                return nullptr;
            const qint64 mid = from + (to - from) / 2;
            const qint64 c = findNmeaEpochStart(data, mid, std::min(to, mid + options.cutSearchBytes));
            auto p = std::make_unique<Piece>();
            p->begin = p->fedTo = c;
            p->end = to;
            p->dec = make();
            Piece *taken = p.get();
            {
                const std::lock_guard<std::mutex> g(lock);
                // Taken only if the victim has not fed up to it meanwhile nor been cut elsewhere.
                if (c <= 0 || victim->done || victim->end != to || c <= victim->fedTo || c >= to)
                    continue;
                victim->end = c;
                pieces.push_back(std::move(p));
            }
            if (options.afterSteal)
                options.afterSteal();
            return taken;
        }
        return nullptr;
    };
    // Decodes `p`, then what it steals, until nothing is left worth taking.
    auto work = [&](Piece *p, bool reporter) {
        for (; p; p = steal()) {
            StreamDecoder &d = *p->dec;
            if (p->begin > 0)
                d.m_framer.setStart(p->begin, 1);
            // The first piece's list takes every later piece's epochs (absorb), reserved for
            // the whole buffer: it then grows into pages never touched instead of being copied
            // to a new one (a one-hour log's 42 MB of epochs; untouched capacity costs address
            // space only).
            d.m_ctx.assembler.reserve(std::size_t((p->begin == 0 ? size : p->end - p->begin) / 48));
            bool last = false;
            for (qint64 at = p->begin; !cancel.load(std::memory_order_relaxed);) {
                qint64 n = 0;
                {
                    const std::lock_guard<std::mutex> g(lock);
                    if (at >= p->end) {
                        p->done = true;
                        last = p->end == size;
                        break;
                    }
                    n = std::min(kFeedSliceBytes, p->end - at);
                    p->fedTo = at + n;
                }
                d.feed(data.sliced(at, n));
                at += n;
                const qint64 sum = done.fetch_add(n, std::memory_order_relaxed) + n;
                // The calling thread reports progress for all.
                if (reporter && progress && !progress(sum, size))
                    cancel.store(true);
            }
            if (cancel.load())
                return;
            p->clean = d.finishPiece(last) ? 1 : 0;
        }
    };
    {
        std::vector<std::thread> workers;
        const std::size_t first = pieces.size();
        for (std::size_t k = 1; k < first; ++k)
            workers.emplace_back([&, p = pieces[k].get()] { work(p, false); });
        if (options.beforeFirstPiece)
            options.beforeFirstPiece();
        work(pieces[0].get(), true);
        for (std::thread &t : workers)
            t.join();
    }
    std::sort(pieces.begin(), pieces.end(),
              [](const auto &x, const auto &y) { return x->begin < y->begin; });
    st.pieces = int(pieces.size());
    st.stolen = int(pieces.size() - (cuts.size() - 1));
    if (cancel.load())
        return Error{ErrorCode::Cancelled, -1, -1, QStringLiteral("cancelled")};

    bool joined = std::all_of(pieces.begin(), pieces.end(), [](const auto &p) { return p->clean != 0; });
    qint64 lineBase = 0;
    StreamDecoder &whole = *pieces[0]->dec;
    for (std::size_t k = 1; joined && k < pieces.size(); ++k) {
        lineBase += pieces[k - 1]->dec->m_framer.line() - 1;
        joined = whole.absorb(*pieces[k]->dec, lineBase);
    }
    if (!joined)
        return onePass();
    st.joined = true;
    whole.m_bytesTotal = size;
    return whole.buildRun();
}

} // namespace brakelab::core::formats
