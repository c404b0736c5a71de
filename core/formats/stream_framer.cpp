// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/formats/stream_framer.h"

#include "core/formats/receiver_profile.h"

#include "core/formats/checksums.h"
#include "core/formats/frame_protocol.h"

#include <algorithm>
#include <cstring>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace brakelab::core::formats {

using bytes::hexValue;
using bytes::le_u2;
using bytes::le_u4;

namespace {

const char *findByte(const char *p, qint64 n, char c)
{
    return n > 0 ? static_cast<const char *>(std::memchr(p, c, size_t(n))) : nullptr;
}

qint64 countLf(const char *p, qint64 n)
{
    qint64 lines = 0;
    const char *end = p + n;
    while (p < end) {
        const char *q = findByte(p, end - p, '\n');
        if (!q)
            break;
        ++lines;
        p = q + 1;
    }
    return lines;
}

/// XOR checksum of [b, e) and whether the text holds only printable ASCII other than the
/// sentence starters `$` and `!`: a checksum-valid candidate that spans binary garbage or a
/// restarted sentence (1 in 256 XOR collisions) is not a sentence. One pass, eight bytes at a
/// time (haszero/hasless of "Bit Twiddling Hacks").
int nmeaXorClean(const char *b, const char *e, bool &clean)
{
    constexpr quint64 k01 = 0x0101010101010101ull, k80 = 0x8080808080808080ull;
    auto hasZero = [](quint64 v) { return (v - k01) & ~v & k80; };
    auto badBytes = [&](quint64 w) {
        return (w & k80) | ((w - 0x20 * k01) & ~w & k80) | hasZero(w ^ (0x24 * k01))
            | hasZero(w ^ (0x21 * k01)) | hasZero(w ^ (0x7F * k01));
    };
    const char *p = b;
    if (e - p < 8) {
        quint8 x = 0;
        clean = true;
        for (; p < e; ++p) {
            const quint8 c = quint8(*p);
            x ^= c;
            if (c < 0x20 || c >= 0x7F || c == '$' || c == '!')
                clean = false;
        }
        return x;
    }
    quint64 acc = 0, bad = 0;
#if defined(__SSE2__)
    // 16 bytes per step. Signed compare: bytes >= 0x80 are negative, so "< 0x20" covers them.
    // The last partial block is a load ending at `e`: checked whole (re-checking bytes is
    // harmless), XORed only in its new bytes.
    if (e - p >= 16) {
        alignas(16) static constexpr quint8 kTailMask[32] = {
            0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,
            0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF};
        const __m128i lo = _mm_set1_epi8(0x20), del = _mm_set1_epi8(0x7F);
        const __m128i dollar = _mm_set1_epi8('$'), bang = _mm_set1_epi8('!');
        auto badVec = [&](__m128i v) {
            return _mm_or_si128(_mm_or_si128(_mm_cmplt_epi8(v, lo), _mm_cmpeq_epi8(v, del)),
                                _mm_or_si128(_mm_cmpeq_epi8(v, dollar), _mm_cmpeq_epi8(v, bang)));
        };
        __m128i vacc = _mm_setzero_si128(), vbad = _mm_setzero_si128();
        for (; e - p >= 16; p += 16) {
            const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i *>(p));
            vacc = _mm_xor_si128(vacc, v);
            vbad = _mm_or_si128(vbad, badVec(v));
        }
        if (const qsizetype rem = e - p; rem > 0) {
            const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i *>(e - 16));
            vbad = _mm_or_si128(vbad, badVec(v));
            vacc = _mm_xor_si128(
                vacc, _mm_and_si128(v, _mm_loadu_si128(reinterpret_cast<const __m128i *>(kTailMask + rem))));
        }
        vacc = _mm_xor_si128(vacc, _mm_unpackhi_epi64(vacc, vacc));
        acc = quint64(_mm_cvtsi128_si64(vacc));
        clean = _mm_movemask_epi8(vbad) == 0;
        acc ^= acc >> 32;
        acc ^= acc >> 16;
        acc ^= acc >> 8;
        return quint8(acc);
    }
#endif
    for (; e - p >= 8; p += 8) {
        quint64 w;
        std::memcpy(&w, p, 8);
        acc ^= w;
        bad |= badBytes(w);
    }
    if (const qsizetype rem = e - p; rem > 0) {
        // The last 8 bytes (overlapping): all checked, only the `rem` new (high) ones XORed.
        quint64 w;
        std::memcpy(&w, e - 8, 8);
        bad |= badBytes(w);
        acc ^= w >> (8 * (8 - rem));
    }
    acc ^= acc >> 32;
    acc ^= acc >> 16;
    acc ^= acc >> 8;
    clean = bad == 0;
    return quint8(acc);
}

bool nmeaTextClean(const char *b, const char *e)
{
    bool clean = false;
    nmeaXorClean(b, e, clean);
    return clean;
}

bool isUpper(char c) { return c >= 'A' && c <= 'Z'; }
bool isNameChar(char c) { return isUpper(c) || (c >= '0' && c <= '9') || c == '_'; }

} // namespace

const char *frameKindName(FrameKind kind) { return frameProtocol(kind).name; }

const char *rejectReasonName(RejectReason reason)
{
    switch (reason) {
    case RejectReason::BadChecksum: return "bad checksum";
    case RejectReason::MissingChecksum: return "no checksum";
    case RejectReason::Truncated: return "truncated";
    case RejectReason::TooLong: return "too long";
    case RejectReason::Malformed: return "malformed";
    }
    return "?";
}

StreamFramer::StreamFramer(FrameSink &sink, FramerOptions options)
    : m_sink(sink), m_options(options), m_sync(&frameSyncIndex())
{
}

qint64 StreamFramer::totalFrames() const
{
    qint64 n = 0;
    for (qint64 f : m_frames)
        n += f;
    return n;
}

void StreamFramer::feed(QByteArrayView bytes)
{
    if (bytes.isEmpty())
        return;
    if (m_buf.isEmpty()) {
        // Frame in place; keep only the unconsumed tail.
        const qint64 used = process(bytes.data(), bytes.size(), false);
        m_streamOffset += used;
        if (used < bytes.size())
            m_buf.append(bytes.data() + used, bytes.size() - used);
        return;
    }
    // Complete the kept partial frame with the first bytes of the new chunk, then frame the
    // rest in place: a frame kept back is shorter than kJoinBytes, so once the joined window is
    // framed past the old tail, the rest of the chunk need not be copied.
    constexpr qint64 kJoinBytes = 64 * 1024;
    static_assert(kJoinBytes > 2 * (kMaxNovatelBody + 64) && kJoinBytes > 2 * (kMaxUbxPayload + 8));
    const qint64 old = m_buf.size();
    const qint64 take = std::min<qint64>(bytes.size(), kJoinBytes);
    m_buf.append(bytes.data(), take);
    const qint64 used = process(m_buf.constData(), m_buf.size(), false);
    m_streamOffset += used;
    if (take == bytes.size() || used < old) {
        m_buf.remove(0, used);
        if (take < bytes.size()) // cannot happen with the limits above; kept for safety
            feed(bytes.sliced(take));
        return;
    }
    m_buf.clear();
    const QByteArrayView rest = bytes.sliced(used - old);
    const qint64 used2 = process(rest.data(), rest.size(), false);
    m_streamOffset += used2;
    if (used2 < rest.size())
        m_buf.append(rest.data() + used2, rest.size() - used2);
}

void StreamFramer::finish()
{
    if (!m_buf.isEmpty()) {
        const qint64 used = process(m_buf.constData(), m_buf.size(), true);
        m_streamOffset += used;
        m_buf.clear();
    }
    flushSkipped();
}

void StreamFramer::flushSkipped()
{
    if (m_skipLen > 0) {
        m_skippedBytes += m_skipLen;
        if (!m_skipAfterReject)
            m_sink.onSkipped(m_skipStart, m_skipLine, m_skipLen);
    }
    m_skipStart = -1;
    m_skipLen = 0;
    m_skipAfterReject = false;
}

void StreamFramer::advanceLines(const char *p, qint64 n) { m_line += countLf(p, n); }

qint64 StreamFramer::process(const char *data, qint64 size, bool final)
{
    using Step = FrameStep;
    qint64 p = 0;
    auto skip = [&](qint64 n, bool afterReject) {
        if (m_skipLen == 0) {
            m_skipStart = m_streamOffset + p;
            m_skipLine = m_line;
            m_skipAfterReject = afterReject;
        }
        m_skipLen += n;
        advanceLines(data + p, n);
        p += n;
    };

    while (p < size) {
        const char *cur = data + p;
        const quint8 c = quint8(*cur);
        if (!m_sync->bySync[c]) {
            qint64 q = p + 1;
            while (q < size && !m_sync->bySync[quint8(data[q])])
                ++q;
            skip(q - p, false);
            continue;
        }
        const qint64 avail = size - p;
        const FrameProtocol &proto = *m_sync->bySync[c];
        FrameMatch match;
        match.kind = proto.kind;
        match.rej.offset = m_streamOffset + p;
        match.rej.line = m_line;
        const FrameProbe probe{cur, avail, final, p > 0 ? data[p - 1] == '\n' : m_atLineStart,
                               m_options};
        const Step step = proto.probe(probe, match);
        const qint64 len = match.len;
        const qint64 frameBytes = match.frameBytes; // the frame proper (without the line end)
        FrameReject &rej = match.rej;
        Frame frame;
        frame.kind = match.kind;
        frame.checksumPresent = match.checksumPresent;

        switch (step) {
        case Step::Frame:
            flushSkipped();
            frame.bytes = QByteArrayView(cur, frameBytes);
            frame.offset = m_streamOffset + p;
            frame.line = m_line;
            ++m_frames[int(frame.kind)];
            m_sink.onFrame(frame);
            // Text frames end at their first line end: at most one LF, the last byte.
            if (frameProtocol(frame.kind).textLine)
                m_line += cur[len - 1] == '\n' ? 1 : 0;
            else
                advanceLines(cur, len);
            p += len;
            break;
        case Step::Comment:
            flushSkipped();
            m_sink.onComment(QByteArrayView(cur, frameBytes), m_streamOffset + p, m_line);
            advanceLines(cur, len);
            p += len;
            break;
        case Step::Reject:
            flushSkipped();
            ++m_rejects;
            m_sink.onReject(rej);
            skip(1, true);
            break;
        case Step::NeedMore:
            if (!final) {
                m_atLineStart = p > 0 ? data[p - 1] == '\n' : m_atLineStart;
                return p;
            }
            if (!m_truncReported) {
                m_truncReported = true;
                flushSkipped();
                rej.kind = frame.kind;
                rej.reason = RejectReason::Truncated;
                rej.length = avail;
                ++m_rejects;
                m_sink.onReject(rej);
                skip(1, true);
            } else {
                skip(1, m_skipLen == 0 ? true : m_skipAfterReject);
            }
            break;
        case Step::NotSync:
            skip(1, false);
            break;
        case Step::Doubled:
            ++p;
            break;
        }
    }
    m_atLineStart = p > 0 ? data[p - 1] == '\n' : m_atLineStart;
    return p;
}

/// A line of the receiver profile's sentences (FramerOptions::profile): delivered whole as a
/// comment line. False when the line is not one.
bool probeProfileLine(const FrameProbe &in, FrameMatch &out, FrameStep &step)
{
    const ReceiverProfile *profile = in.options.profile.get();
    if (!profile)
        return false;
    // Most lines start with no tag of the profile: tell them by their first bytes alone.
    bool prefix = false;
    for (const ProfileSentence &s : profile->sentences) {
        const qint64 k = std::min<qint64>(in.avail, s.tagBytes.size());
        if (std::memcmp(in.p, s.tagBytes.constData(), std::size_t(k)) == 0) {
            prefix = true;
            break;
        }
    }
    if (!prefix)
        return false;
    constexpr qint64 kMaxLine = StreamFramer::kMaxAsciiLogBytes;
    const qint64 window = std::min<qint64>(in.avail, kMaxLine);
    const char *lf = findByte(in.p, window, '\n');
    if (!lf && !in.final && in.avail < kMaxLine) {
        step = FrameStep::NeedMore; // decide once the line is complete
        return true;
    }
    const qint64 n = lf ? lf - in.p : window;
    qint64 body = n;
    if (body > 0 && in.p[body - 1] == '\r')
        --body;
    if (!profile->match(QByteArrayView(in.p, body)))
        return false;
    out.len = lf ? n + 1 : n;
    out.frameBytes = body;
    step = FrameStep::Comment;
    return true;
}

FrameStep probeNmea(const FrameProbe &in, FrameMatch &out)
{
    if (FrameStep step; probeProfileLine(in, out, step))
        return step;
    using Step = FrameStep;
    const char *p = in.p;
    const qint64 avail = in.avail;
    const bool final = in.final;
    qint64 &len = out.len;
    qint64 &frameBytes = out.frameBytes;
    FrameReject &rej = out.rej;
    bool &hasCk = out.checksumPresent;
    constexpr qint64 kMaxNmeaBytes = StreamFramer::kMaxNmeaBytes;
    rej.kind = FrameKind::Nmea;
    // `$@` starts a Septentrio SBF block, not a sentence (frame_protocol.cpp).
    if (avail >= 2 && p[0] == '$' && p[1] == '@')
        return probeSbf(in, out);
    // "$$GPTXT..." (ST Teseo) and other doubled start characters: the first is dropped silently.
    if (avail >= 2 && (p[1] == '$' || p[1] == '!'))
        return Step::Doubled;
    const qint64 window = std::min<qint64>(avail, kMaxNmeaBytes);
    const char *lf = findByte(p, window, '\n');
    const char *e = nullptr; // end of the sentence text (exclusive)
    bool atEof = false;
    if (lf) {
        e = lf;
        len = lf - p + 1;
        if (e > p && e[-1] == '\r')
            --e;
    } else {
        // CR-only line ends, or an unterminated sentence.
        const char *cr = findByte(p, window, '\r');
        if (cr && cr == p + avail - 1 && !final && avail < kMaxNmeaBytes) {
            // A CR as the last byte of the data so far: its LF may be the first of the next
            // chunk. Framed now, the LF would start the next chunk as an unrecognised byte.
            return Step::NeedMore;
        }
        if (cr) {
            e = cr;
            len = cr - p + 1;
        } else if (avail >= kMaxNmeaBytes) {
            rej.reason = RejectReason::TooLong;
            rej.length = kMaxNmeaBytes;
            return Step::Reject;
        } else if (final) {
            // Last sentence of the stream without line end: complete if its checksum is.
            e = p + avail;
            len = avail;
            atEof = true;
        } else {
            return Step::NeedMore;
        }
    }
    auto checksumAt = [&](const char *end, const char *&star) -> int {
        if (end - p < 4 || end[-3] != '*')
            return -1;
        const int hi = hexValue(end[-2]), lo = hexValue(end[-1]);
        if (hi < 0 || lo < 0)
            return -1;
        star = end - 3;
        return hi << 4 | lo;
    };
    const char *star = nullptr;
    int ck = checksumAt(e, star);
    bool clean = false;
    const bool ckOk = ck >= 0 && nmeaXorClean(p + 1, star, clean) == ck;
    if (ckOk && !clean) {
        rej.length = e - p;
        rej.reason = findByte(p + 1, e - p - 1, '$') || findByte(p + 1, e - p - 1, '!')
            ? RejectReason::Truncated
            : RejectReason::Malformed;
        return Step::Reject;
    }
    if (!ckOk) {
        // A CR inside the line: CR-only line ends before an LF-terminated line.
        const char *cr = findByte(p, e - p, '\r');
        if (cr) {
            const char *star2 = nullptr;
            const int ck2 = checksumAt(cr, star2);
            if (ck2 >= 0 && nmeaXor(p + 1, star2) == quint8(ck2) && nmeaTextClean(p + 1, star2)) {
                len = cr - p + 1;
                frameBytes = cr - p;
                hasCk = true;
                return Step::Frame;
            }
        }
        // Trailing blanks after *hh (seen on some receivers).
        const char *t = e;
        while (t > p && (t[-1] == ' ' || t[-1] == '\t' || t[-1] == '\0'))
            --t;
        if (t != e) {
            const char *star3 = nullptr;
            const int ck3 = checksumAt(t, star3);
            if (ck3 >= 0 && nmeaXor(p + 1, star3) == quint8(ck3) && nmeaTextClean(p + 1, star3)) {
                frameBytes = t - p;
                hasCk = true;
                return Step::Frame;
            }
        }
        rej.length = e - p;
        const bool restarted = findByte(p + 1, e - p - 1, '$') || findByte(p + 1, e - p - 1, '!');
        if (restarted || atEof) {
            rej.reason = RejectReason::Truncated;
            return Step::Reject;
        }
        if (ck >= 0) {
            rej.reason = RejectReason::BadChecksum;
            return Step::Reject;
        }
        if (findByte(p, e - p, '*')) {
            rej.reason = RejectReason::Malformed;
            return Step::Reject;
        }
        if (!in.options.acceptNmeaWithoutChecksum || e - p < 6 || !nmeaTextClean(p + 1, e)) {
            rej.reason = RejectReason::MissingChecksum;
            return Step::Reject;
        }
        hasCk = false;
        frameBytes = e - p;
        return Step::Frame;
    }
    hasCk = true;
    frameBytes = e - p;
    return Step::Frame;
}

FrameStep probeNovatelAscii(const FrameProbe &in, FrameMatch &out)
{
    if (FrameStep step; probeProfileLine(in, out, step))
        return step;
    using Step = FrameStep;
    const char *p = in.p;
    const qint64 avail = in.avail;
    const bool final = in.final;
    const bool lineStart = in.lineStart && p[0] == '#'; // `%` never starts a comment
    qint64 &len = out.len;
    qint64 &frameBytes = out.frameBytes;
    FrameReject &rej = out.rej;
    constexpr qint64 kMaxAsciiLogBytes = StreamFramer::kMaxAsciiLogBytes;
    rej.kind = FrameKind::NovatelAscii;
    // Header: `#` NAME `,` with NAME = upper-case letter then [A-Z0-9_]; otherwise a comment
    // line (at a line start) or no sync at all.
    bool logHeader = false;
    bool undecided = false;
    {
        const qint64 n = std::min<qint64>(avail, 48);
        if (n < 2) {
            undecided = true;
        } else if (isUpper(p[1])) {
            qint64 i = 2;
            while (i < n && isNameChar(p[i]))
                ++i;
            if (i < n)
                logHeader = p[i] == ',' || p[i] == ';';
            else
                undecided = avail < 48;
        }
    }
    if (undecided && !final)
        return Step::NeedMore;
    if (!logHeader) {
        if (!lineStart)
            return Step::NotSync;
        const char *lf = findByte(p, std::min<qint64>(avail, kMaxAsciiLogBytes), '\n');
        if (!lf) {
            if (avail >= kMaxAsciiLogBytes)
                return Step::NotSync;
            if (!final)
                return Step::NeedMore;
            len = avail;
            frameBytes = avail;
            return Step::Comment;
        }
        // Only a printable line is a comment, so binary garbage after a line end never
        // swallows the frames behind it.
        for (const char *q = p + 1; q < lf; ++q) {
            const quint8 b = quint8(*q);
            if ((b < 0x20 && b != '\t' && b != '\r') || b > 0x7E)
                return Step::NotSync;
        }
        len = lf - p + 1;
        frameBytes = lf - p;
        if (frameBytes > 0 && p[frameBytes - 1] == '\r')
            --frameBytes;
        return Step::Comment;
    }
    const qint64 window = std::min<qint64>(avail, kMaxAsciiLogBytes);
    const char *lf = findByte(p, window, '\n');
    const char *e = nullptr;
    if (lf) {
        e = lf;
        len = lf - p + 1;
        if (e > p && e[-1] == '\r')
            --e;
    } else {
        if (avail >= kMaxAsciiLogBytes) {
            rej.reason = RejectReason::TooLong;
            rej.length = kMaxAsciiLogBytes;
            return Step::Reject;
        }
        if (!final)
            return Step::NeedMore;
        // Last log of the stream without line end.
        e = p + avail;
        len = avail;
    }
    rej.length = e - p;
    if (e - p < 11 || e[-9] != '*') {
        const bool restarted = findByte(p + 1, e - p - 1, '#') || findByte(p + 1, e - p - 1, '$');
        rej.reason = restarted ? RejectReason::Truncated : RejectReason::Malformed;
        return Step::Reject;
    }
    quint32 crc = 0;
    for (int i = 0; i < 8; ++i) {
        const int v = hexValue(e[-8 + i]);
        if (v < 0) {
            rej.reason = RejectReason::Malformed;
            return Step::Reject;
        }
        crc = crc << 4 | quint32(v);
    }
    if (novatelCrc32Range(p + 1, e - 9) != crc) {
        const bool restarted = findByte(p + 1, e - p - 1, '#') || findByte(p + 1, e - p - 1, '$');
        rej.reason = restarted ? RejectReason::Truncated : RejectReason::BadChecksum;
        return Step::Reject;
    }
    frameBytes = e - p;
    return Step::Frame;
}

FrameStep probeUbx(const FrameProbe &in, FrameMatch &out)
{
    using Step = FrameStep;
    const char *p = in.p;
    const qint64 avail = in.avail;
    qint64 &len = out.len;
    FrameReject &rej = out.rej;
    constexpr qint64 kMaxUbxPayload = StreamFramer::kMaxUbxPayload;
    rej.kind = FrameKind::Ubx;
    if (avail < 2)
        return Step::NeedMore;
    if (quint8(p[1]) != 0x62)
        return Step::NotSync;
    if (avail < 6)
        return Step::NeedMore;
    const qint64 payload = le_u2(p + 4);
    if (payload > kMaxUbxPayload) {
        rej.reason = RejectReason::TooLong;
        rej.length = 6;
        return Step::Reject;
    }
    const qint64 total = payload + 8;
    if (avail < total)
        return Step::NeedMore;
    const quint16 ck = ubxFletcherRange(p + 2, p + 6 + payload);
    if (quint8(p[6 + payload]) != (ck & 0xFF) || quint8(p[7 + payload]) != (ck >> 8)) {
        rej.reason = RejectReason::BadChecksum;
        rej.length = total;
        return Step::Reject;
    }
    len = total;
    out.frameBytes = total;
    return Step::Frame;
}

FrameStep probeRtcm3(const FrameProbe &in, FrameMatch &out)
{
    using Step = FrameStep;
    const char *p = in.p;
    const qint64 avail = in.avail;
    qint64 &len = out.len;
    FrameReject &rej = out.rej;
    rej.kind = FrameKind::Rtcm3;
    if (avail < 3)
        return Step::NeedMore;
    if ((quint8(p[1]) & 0xFC) != 0) // 6 reserved bits are zero
        return Step::NotSync;
    const qint64 payload = (qint64(quint8(p[1]) & 0x03) << 8) | quint8(p[2]);
    const qint64 total = payload + 6;
    if (avail < total)
        return Step::NeedMore;
    const quint32 crc = quint32(quint8(p[3 + payload])) << 16 | quint32(quint8(p[4 + payload])) << 8
        | quint8(p[5 + payload]);
    if (crc24q(p, p + 3 + payload) != crc) {
        rej.reason = RejectReason::BadChecksum;
        rej.length = total;
        return Step::Reject;
    }
    len = total;
    out.frameBytes = total;
    return Step::Frame;
}

FrameStep probeNovatelBinary(const FrameProbe &in, FrameMatch &out)
{
    using Step = FrameStep;
    const char *p = in.p;
    const qint64 avail = in.avail;
    qint64 &len = out.len;
    FrameReject &rej = out.rej;
    FrameKind &kind = out.kind;
    constexpr qint64 kMaxNovatelBody = StreamFramer::kMaxNovatelBody;
    rej.kind = FrameKind::NovatelBinary;
    if (avail < 3)
        return Step::NeedMore;
    if (quint8(p[1]) != 0x44)
        return Step::NotSync;
    qint64 header = 0, body = 0;
    switch (quint8(p[2])) {
    case 0x12: // OEM long header: header length @3, message length u2 @8
        if (avail < 10)
            return Step::NeedMore;
        header = quint8(p[3]);
        if (header < 28 || header > 64) {
            rej.reason = RejectReason::Malformed;
            rej.length = 4;
            return Step::Reject;
        }
        body = le_u2(p + 8);
        kind = FrameKind::NovatelBinary;
        break;
    case 0x13: // OEM short header (12 bytes): message length u1 @3
        if (avail < 4)
            return Step::NeedMore;
        header = 12;
        body = quint8(p[3]);
        kind = FrameKind::NovatelBinary;
        break;
    case 0xB5: // Unicore: 24-byte header, message length u2 @6
        if (avail < 8)
            return Step::NeedMore;
        header = 24;
        body = le_u2(p + 6);
        kind = FrameKind::UnicoreBinary;
        break;
    default:
        return Step::NotSync;
    }
    rej.kind = kind;
    if (body > kMaxNovatelBody) {
        rej.reason = RejectReason::TooLong;
        rej.length = header;
        return Step::Reject;
    }
    const qint64 total = header + body + 4;
    if (avail < total)
        return Step::NeedMore;
    if (novatelCrc32Range(p, p + header + body) != le_u4(p + header + body)) {
        rej.reason = RejectReason::BadChecksum;
        rej.length = total;
        return Step::Reject;
    }
    len = total;
    out.frameBytes = total;
    return Step::Frame;
}

} // namespace brakelab::core::formats
