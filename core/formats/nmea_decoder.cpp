// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/formats/nmea_decoder.h"

#include "core/formats/checksums.h"
#include "core/formats/gnss_time.h"

#include <algorithm>
#include <charconv>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

namespace brakelab::core::formats {

namespace {

constexpr double kKnotToMps = 1852.0 / 3600.0;
constexpr double kKmhToMps = 1.0 / 3.6;
constexpr int kMaxFields = 40;

struct Field {
    const char *b; // no initialisers: a Fields array is filled by split(), not zeroed per call
    const char *e;
    bool empty() const { return b == e; }
    qsizetype size() const { return e - b; }
    bool is(const char *s) const
    {
        const size_t n = std::strlen(s);
        return size_t(e - b) == n && std::memcmp(b, s, n) == 0;
    }
    char c0() const { return b != e ? *b : '\0'; }
};

constexpr Field kEmptyField{nullptr, nullptr};

struct Fields {
    Field f[kMaxFields + 16]; // slack: split() stores a whole 16-byte block before clamping
    int n = 0;
    const char *readLimit = nullptr; ///< end of the bytes a number parser may load words from
    const Field &operator[](int i) const { return i < n ? f[i] : kEmptyField; }
};

void split(const char *b, const char *e, Fields &out)
{
    int n = 0;
    const char *s = b;
    const char *p = b;
#if defined(__SSE2__)
    // 16 bytes per step: the commas of a block as a bit mask, one field per set bit. The last
    // partial block is a load ending at `e` with the bytes already seen masked off. At most
    // kMaxFields fields are kept (a block may overshoot into the slack; n is clamped after).
    if (e - b >= 16) {
        const __m128i comma = _mm_set1_epi8(',');
        auto fieldsOf = [&](const char *base, unsigned mask) {
            while (mask) {
                const char *c = base + __builtin_ctz(mask);
                mask &= mask - 1;
                out.f[n++] = Field{s, c};
                s = c + 1;
            }
        };
        for (; e - p >= 16 && n < kMaxFields; p += 16)
            fieldsOf(p, unsigned(_mm_movemask_epi8(_mm_cmpeq_epi8(
                            _mm_loadu_si128(reinterpret_cast<const __m128i *>(p)), comma))));
        if (n < kMaxFields && p != e) {
            const int seen = int(16 - (e - p));
            fieldsOf(e - 16, unsigned(_mm_movemask_epi8(_mm_cmpeq_epi8(
                                 _mm_loadu_si128(reinterpret_cast<const __m128i *>(e - 16)), comma)))
                                 >> seen << seen);
        }
        p = e;
    }
#endif
    for (; p != e && n < kMaxFields; ++p) {
        if (*p == ',') {
            out.f[n++] = Field{s, p};
            s = p + 1;
        }
    }
    if (n < kMaxFields)
        out.f[n++] = Field{s, e};
    out.n = n < kMaxFields ? n : kMaxFields;
}

} // namespace

namespace nmea_detail {

namespace {

[[gnu::noinline]] double fromCharsOrNaN(const char *b, const char *e)
{
    double v = kNaN;
    const auto r = std::from_chars(b, e, v);
    if (r.ec != std::errc() || r.ptr != e)
        return kNaN;
    return v;
}

/// Eight ASCII digits (first digit in the lowest byte) -> their value.
[[gnu::always_inline]] inline quint64 eightDigitsValue(quint64 v)
{
    v = (v & 0x0F0F0F0F0F0F0F0Full) * 2561 >> 8;
    v = (v & 0x00FF00FF00FF00FFull) * 6553601 >> 16;
    return (v & 0x0000FFFF0000FFFFull) * 42949672960001ull >> 32;
}

[[gnu::always_inline]] inline bool eightDigits(const char *p, quint64 &value)
{
    quint64 v;
    std::memcpy(&v, p, 8);
    // All eight bytes in '0'..'9' (Lemire, "Fast number parsing")?
    if (((v & 0xF0F0F0F0F0F0F0F0ull) | (((v + 0x0606060606060606ull) & 0xF0F0F0F0F0F0F0F0ull) >> 4))
        != 0x3333333333333333ull)
        return false;
    value = eightDigitsValue(v);
    return true;
}

[[gnu::always_inline]] inline const char *digitsInline(const char *p, const char *e, quint64 &m)
{
    quint64 eight = 0;
    while (e - p >= 8 && eightDigits(p, eight)) {
        m = m * 100000000u + eight;
        p += 8;
    }
    for (; p != e; ++p) {
        const unsigned d = unsigned(*p - '0');
        if (d > 9)
            break;
        m = m * 10 + d;
    }
    return p;
}

} // namespace

const char *digits(const char *p, const char *e, quint64 &m) { return digitsInline(p, e, m); }

namespace {

/// [+|-]digits with at most one '.' in 1..8 bytes at p, read as one word (bytes up to p + 8 must
/// be readable): true and the digits' value, their count after the point, when it is one.
[[gnu::always_inline]] inline bool shortDecimal(const char *p, const char *e, quint64 &m, int &decimals)
{
    constexpr quint64 k01 = 0x0101010101010101ull, k80 = 0x8080808080808080ull;
    const int len = int(e - p);
    quint64 v;
    std::memcpy(&v, p, 8);
    const quint64 keep = len == 8 ? ~0ull : (quint64(1) << (8 * len)) - 1;
    const quint64 x = v ^ (0x2E * k01); // '.' -> 0
    const quint64 dots = (x - k01) & ~x & k80 & keep; // lowest set bit exact (haszero)
    int nd = len;
    decimals = 0;
    if (dots) {
        const int dot = __builtin_ctzll(dots) / 8;
        const quint64 low = dot == 0 ? 0 : (quint64(1) << (8 * dot)) - 1;
        v = (v & low) | ((v >> 8) & ~low); // digits after the point move down over it
        nd = len - 1;
        decimals = nd - dot;
    }
    if (nd == 0)
        return false;
    // Right-align the nd digits in front of '0' padding, then check all eight are digits (a
    // second point or any other byte fails here).
    if (nd < 8)
        v = v << (8 * (8 - nd)) | 0x3030303030303030ull >> (8 * nd);
    if (((v & 0xF0F0F0F0F0F0F0F0ull) | (((v + 0x0606060606060606ull) & 0xF0F0F0F0F0F0F0F0ull) >> 4))
        != 0x3333333333333333ull)
        return false;
    m = eightDigitsValue(v);
    return true;
}

[[gnu::always_inline]] inline double parseDecimalInline(const char *b, const char *e,
                                                        const char *readLimit)
{
    if (b != e && *b == '+')
        ++b;
    if (b == e)
        return kNaN;
    static constexpr double kPow10s[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8};
    {
        // The common NMEA number ("16.0145", "-10.0000") in one word.
        const char *p = b + (*b == '-' ? 1 : 0);
        quint64 m = 0;
        int decimals = 0;
        if (e - p >= 1 && e - p <= 8 && readLimit && readLimit - p >= 8
            && shortDecimal(p, e, m, decimals)) {
            const double v = double(m) / kPow10s[decimals];
            return *b == '-' ? -v : v;
        }
    }
    // Fast path for plain decimals ([-]digits[.digits], <= 15 significant digits): mantissa and
    // power of ten are exact doubles, so one IEEE division is correctly rounded, i.e. the same
    // value std::from_chars returns. Anything else (exponents, long digit strings) falls back.
    static constexpr double kPow10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8,
                                        1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
    const char *p = b;
    const bool neg = *p == '-';
    if (neg)
        ++p;
    quint64 m = 0;
    const char *intStart = p;
    for (; p != e; ++p) { // integer part: few digits
        const unsigned d = unsigned(*p - '0');
        if (d > 9)
            break;
        m = m * 10 + d;
    }
    qsizetype n = p - intStart;
    qsizetype decimals = 0;
    if (p != e && *p == '.') {
        ++p;
        const char *fracStart = p;
        p = digitsInline(p, e, m);
        decimals = p - fracStart;
        n += decimals;
    }
    if (p == e && n > 0 && n <= 15) {
        const double v = decimals > 0 ? double(m) / kPow10[decimals] : double(m);
        return neg ? -v : v;
    }
    return fromCharsOrNaN(b, e);
}

} // namespace

double parseDecimal(const char *b, const char *e, const char *readLimit)
{
    return parseDecimalInline(b, e, readLimit);
}

} // namespace nmea_detail

namespace {

inline double num(const Fields &f, int i)
{
    const Field &x = f[i];
    return nmea_detail::parseDecimalInline(x.b, x.e, f.readLimit);
}

int integer(const Field &f, int fallback = -1)
{
    const char *b = f.b;
    if (b != f.e && *b == '+')
        ++b;
    // Fast path: 1..9 plain digits cannot overflow an int.
    if (f.e - b > 0 && f.e - b <= 9) {
        int v = 0;
        const char *p = b;
        for (; p != f.e; ++p) {
            const unsigned d = unsigned(*p - '0');
            if (d > 9)
                break;
            v = v * 10 + int(d);
        }
        if (p == f.e)
            return v;
    }
    int v = fallback;
    const auto r = std::from_chars(b, f.e, v);
    if (r.ec != std::errc() || r.ptr != f.e)
        return fallback;
    return v;
}

/// ddmm.mmmm / dddmm.mmmm + hemisphere -> degrees; NaN if malformed. `decimals` = digits after
/// the point (the position's resolution, used as its rank).
double latLon(const Field &value, const Field &hemi, bool isLon, int &decimals)
{
    decimals = 0;
    // Integer and fraction digits parsed exactly, then degrees + minutes / 60 (the gpsd
    // do_lat_lon() formula, minutes without the rounding of the full ddmm value).
    const char *p = value.b;
    quint64 whole = 0, frac = 0;
    int wholeDigits = 0;
    if (value.e - p >= 8) {
        // ddmm / dddmm in one word: the leading digits (a carry of the +6 only moves towards
        // later bytes, so the first non-digit is found exactly), shifted to the top with '0'
        // padding in front, converted at once.
        quint64 v;
        std::memcpy(&v, p, 8);
        const quint64 nonDigit = ((v & 0xF0F0F0F0F0F0F0F0ull)
                                  | (((v + 0x0606060606060606ull) & 0xF0F0F0F0F0F0F0F0ull) >> 4))
            ^ 0x3333333333333333ull;
        const int k = nonDigit ? __builtin_ctzll(nonDigit) / 8 : 8;
        if (k >= 3 && k <= 5) {
            v = v << (8 * (8 - k)) | 0x3030303030303030ull >> (8 * k);
            whole = nmea_detail::eightDigitsValue(v);
            wholeDigits = k;
            p += k;
        }
    }
    for (; p != value.e && unsigned(*p - '0') <= 9; ++p, ++wholeDigits)
        whole = whole * 10 + unsigned(*p - '0');
    if (p != value.e) {
        if (*p != '.')
            return kNaN;
        ++p;
        // The first 15 fraction digits count, further ones are only checked.
        const char *cut = value.e - p > 15 ? p + 15 : value.e;
        const char *q = nmea_detail::digitsInline(p, cut, frac);
        decimals = int(q - p);
        if (q == cut)
            for (; q != value.e && unsigned(*q - '0') <= 9; ++q) {
            }
        if (q != value.e)
            return kNaN;
    }
    if (wholeDigits < 3 || wholeDigits > 5)
        return kNaN;
    static constexpr double kPow10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8,
                                        1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
    const quint64 deg = whole / 100;
    const double minutes = double(whole % 100) + double(frac) / kPow10[decimals];
    if (minutes >= 60.0 || deg > (isLon ? 180u : 90u))
        return kNaN;
    double out = double(deg) + minutes / 60.0;
    const char h = hemi.c0();
    if (isLon) {
        if (h == 'W')
            out = -out;
        else if (h != 'E')
            return kNaN;
    } else {
        if (h == 'S')
            out = -out;
        else if (h != 'N')
            return kNaN;
    }
    if (decimals > rank::kNmeaMax)
        decimals = rank::kNmeaMax;
    return out;
}

/// Mode indicator letter (RMC/VTG/GNS) -> GGA quality; -1 unknown.
int modeToQuality(char m)
{
    switch (m) {
    case 'N': return fix::kNone;
    case 'A': return fix::kAutonomous;
    case 'D': return fix::kDifferential;
    case 'P': return fix::kPps;
    case 'R': return fix::kRtkFixed;
    case 'F': return fix::kRtkFloat;
    case 'E': return fix::kDeadReckoning;
    case 'M': return fix::kManual;
    case 'S': return fix::kSimulated;
    default: return -1;
    }
}

/// GNS mode string (one letter per constellation): the best solution among them.
int gnsModeQuality(const Field &f)
{
    static constexpr char kOrder[] = "RFDPAEMS"; // best first
    if (f.empty())
        return -1;
    for (const char *o = kOrder; *o; ++o)
        if (std::memchr(f.b, *o, size_t(f.size())))
            return modeToQuality(*o);
    return f.empty() ? -1 : fix::kNone;
}

double normDeg(double d)
{
    if (d >= 0.0 && d < 360.0)
        return d; // fmod would return it unchanged
    if (!std::isfinite(d))
        return d;
    d = std::fmod(d, 360.0);
    return d < 0 ? d + 360.0 : d;
}

/// ddmmyy -> date (yy < 80: 20yy).
CalendarDate ddmmyy(const Field &f)
{
    if (f.size() != 6)
        return {};
    int d[6];
    for (int i = 0; i < 6; ++i) {
        const unsigned v = unsigned(f.b[i] - '0');
        if (v > 9)
            return {};
        d[i] = int(v);
    }
    const int yy = d[4] * 10 + d[5];
    return CalendarDate{yy < 80 ? 2000 + yy : 1900 + yy, d[2] * 10 + d[3], d[0] * 10 + d[1]};
}

struct NmeaState {
    DayWrapTracker wrap;
    bool haveKey = false;
    qint64 lastKeyNs = 0; ///< stream-local UTC key: ns since 00:00 of the stream's first day
    bool anchored = false;
    qint64 baseDay = 0;   ///< days since 1970 of the stream's first day
    bool todMode = false;
    std::vector<EpochPart> held;
    int heldEpochs = 0;
    qint64 lastHeldKey = -1;
    qint64 cachedDayIdx = std::numeric_limits<qint64>::min(); ///< toGps() cache
    int cachedLeap = 0;
    qint64 cachedDayStartGpsNs = 0;
    /// The sentences of one epoch repeat its time and date fields: the last ones read, parsed.
    char lastTimeText[16] = {};
    int lastTimeLen = -1;
    qint64 lastTod = -1;
    char lastDateText[6] = {};
    qint64 lastDateDayIdx = std::numeric_limits<qint64>::min();
};

qint64 floorDivDay(qint64 ns)
{
    qint64 q = ns / kNsPerDay;
    if (ns % kNsPerDay < 0)
        --q;
    return q;
}

qint64 toGps(NmeaState &st, const DecodeContext &ctx, qint64 key)
{
    const qint64 dayIdx = floorDivDay(key);
    const int leap = ctx.leapSeconds.value_or(-1000);
    if (dayIdx != st.cachedDayIdx || leap != st.cachedLeap) {
        st.cachedDayIdx = dayIdx;
        st.cachedLeap = leap;
        st.cachedDayStartGpsNs = gpsNsFromUtc(civilFromDays(st.baseDay + dayIdx), 0, ctx.leapSeconds);
    }
    return st.cachedDayStartGpsNs + (key - dayIdx * kNsPerDay);
}

/// `part` is converted to GPS time in place (callers hand over a part they no longer need).
void submitNow(NmeaState &st, DecodeContext &ctx, EpochPart &part)
{
    if (st.anchored) {
        part.timeNs = toGps(st, ctx, part.timeNs);
        ctx.noteAbsoluteGpsTime(part.timeNs);
    } else {
        // GPS seconds of day: UTC of day + GPS-UTC.
        part.timeNs += qint64(ctx.leapSeconds.value_or(kCurrentLeapSeconds)) * kNsPerS;
    }
    ctx.assembler.add(part);
}

void releaseHeld(NmeaState &st, DecodeContext &ctx)
{
    for (EpochPart &p : st.held)
        submitNow(st, ctx, p);
    st.held.clear();
    st.heldEpochs = 0;
    st.lastHeldKey = -1;
}

/// Date the stream from another protocol's absolute GPS time (same receiver, same clock).
bool anchorFromHint(NmeaState &st, DecodeContext &ctx, qint64 key)
{
    if (ctx.lastAbsoluteGpsNs < 0 || ctx.timeMode != TimeMode::Absolute)
        return false;
    CalendarDate hintDate;
    qint64 hintNsOfDay = 0;
    utcFromGpsNs(ctx.lastAbsoluteGpsNs, hintDate, hintNsOfDay, ctx.leapSeconds);
    const qint64 hintDay = daysFromCivil(hintDate.year, hintDate.month, hintDate.day);
    const qint64 dayIdx = floorDivDay(key);
    const qint64 tod = key - dayIdx * kNsPerDay;
    // The sentence's day is the one that puts it nearest the hint.
    qint64 best = hintDay;
    qint64 bestDiff = -1;
    for (qint64 d = hintDay - 1; d <= hintDay + 1; ++d) {
        const qint64 diff = std::abs((d - hintDay) * kNsPerDay + tod - hintNsOfDay);
        if (bestDiff < 0 || diff < bestDiff) {
            bestDiff = diff;
            best = d;
        }
    }
    st.anchored = true;
    st.baseDay = best - dayIdx;
    st.cachedDayIdx = std::numeric_limits<qint64>::min();
    return true;
}

void anchorDate(NmeaState &st, DecodeContext &ctx, const CalendarDate &date, qint64 key,
                const Frame &frame)
{
    if (!date.valid() || date.year < 1980)
        return;
    const qint64 day = daysFromCivil(date.year, date.month, date.day) - floorDivDay(key);
    if (st.anchored) {
        if (day != st.baseDay && ctx.firstTime(OnceTag::NmeaDateJump)) {
            ctx.warn(frame.line, frame.offset, MessageCode::WarnNmeaDateJump,
                     {QStringLiteral("%1-%2-%3")
                          .arg(date.year)
                          .arg(date.month, 2, 10, QLatin1Char('0'))
                          .arg(date.day, 2, 10, QLatin1Char('0'))},
                     OnceTag::NmeaDateJump);
        }
        return;
    }
    if (st.todMode)
        return; // already committed to seconds of day
    st.anchored = true;
    st.baseDay = day;
    st.cachedDayIdx = std::numeric_limits<qint64>::min();
    if (ctx.timeMode == TimeMode::Unknown)
        ctx.timeMode = TimeMode::Absolute;
    releaseHeld(st, ctx);
}

/// RMC's ddmmyy: anchorDate() unless it repeats the date and day of the last one after the
/// stream was dated (then anchorDate() would change nothing).
void anchorDateOf(NmeaState &st, DecodeContext &ctx, const Field &date, qint64 key,
                  const Frame &frame)
{
    const qint64 dayIdx = floorDivDay(key);
    if (st.anchored && date.size() == 6 && dayIdx == st.lastDateDayIdx
        && std::memcmp(date.b, st.lastDateText, 6) == 0)
        return;
    anchorDate(st, ctx, ddmmyy(date), key, frame);
    if (st.anchored && date.size() == 6) {
        std::memcpy(st.lastDateText, date.b, 6);
        st.lastDateDayIdx = dayIdx;
    }
}

void submit(NmeaState &st, DecodeContext &ctx, EpochPart &part)
{
    if (st.anchored || st.todMode) {
        submitNow(st, ctx, part);
        return;
    }
    if (anchorFromHint(st, ctx, part.timeNs)) {
        releaseHeld(st, ctx);
        submitNow(st, ctx, part);
        return;
    }
    st.held.push_back(part);
    if (part.timeNs != st.lastHeldKey) {
        st.lastHeldKey = part.timeNs;
        ++st.heldEpochs;
    }
    if (st.heldEpochs > kMaxUndatedEpochs) {
        st.todMode = true;
        if (ctx.timeMode == TimeMode::Unknown)
            ctx.timeMode = TimeMode::SecondsOfDay;
        releaseHeld(st, ctx);
    }
}

void finishNmea(DecodeContext &ctx)
{
    auto *st = ctx.stateIf<NmeaState>();
    if (!st || st->held.empty())
        return;
    if (!st->anchored && !anchorFromHint(*st, ctx, st->held.front().timeNs)) {
        st->todMode = true;
        if (ctx.timeMode == TimeMode::Unknown)
            ctx.timeMode = TimeMode::SecondsOfDay;
        ctx.warn(-1, -1, MessageCode::WarnNmeaNoDate);
    }
    releaseHeld(*st, ctx);
}

NmeaState &state(DecodeContext &ctx)
{
    std::shared_ptr<void> &slot = ctx.stateSlot<NmeaState>();
    if (!slot) {
        slot = std::make_shared<NmeaState>();
        ctx.finishHooks.push_back(&finishNmea);
    }
    return *static_cast<NmeaState *>(slot.get());
}

/// Time field -> stream key; false when empty or malformed.
bool timeKey(NmeaState &st, const Field &f, qint64 &key)
{
    const int len = int(f.size());
    if (len == 0)
        return false; // an empty field views no bytes (nullptr): nothing to compare or copy
    qint64 tod = -1;
    if (len == st.lastTimeLen && std::memcmp(f.b, st.lastTimeText, size_t(len)) == 0) {
        tod = st.lastTod;
    } else {
        tod = parseHhmmssNs(f.b, f.e);
        if (len <= int(sizeof st.lastTimeText)) {
            std::memcpy(st.lastTimeText, f.b, size_t(len));
            st.lastTimeLen = len;
            st.lastTod = tod;
        }
    }
    if (tod < 0)
        return false;
    key = st.wrap.unwrap(tod);
    st.lastKeyNs = key;
    st.haveKey = true;
    return true;
}

EpochPart newPart(const Frame &frame, qint64 key)
{
    EpochPart p;
    p.timeNs = key;
    p.sourceLine = frame.line;
    p.sourceOffset = frame.offset;
    return p;
}

void ellipsoidalHeight(DecodeContext &ctx, const Frame &frame, EpochPart &p, const Fields &f,
                       int alt, int sep)
{
    const double a = num(f, alt);
    const double s = num(f, sep);
    if (std::isfinite(a) && std::isfinite(s)) {
        p.heightM = a + s;
    } else if (std::isfinite(a)) {
        ctx.warnOnce(OnceTag::NmeaNoSeparation, frame.line, frame.offset,
                     MessageCode::WarnNmeaNoSeparation);
    }
}

/// lat, N/S, lon, E/W at fields first..first+3 into `p` (rank = decimals of the minutes); false,
/// and `p` untouched, when either is empty or malformed.
bool position(EpochPart &p, const Fields &f, int first)
{
    int dec = 0;
    const double lat = latLon(f[first], f[first + 1], false, dec);
    const double lon = latLon(f[first + 2], f[first + 3], true, dec);
    if (!std::isfinite(lat) || !std::isfinite(lon))
        return false;
    p.latDeg = lat;
    p.lonDeg = lon;
    p.positionRank = dec;
    return true;
}

/// GGA and GNS share fields 2-9 (lat, N/S, lon, E/W, quality/mode, #SV, HDOP, altitude); the
/// geoid separation and the correction age follow at `sep` and `age`.
void fixedPosition(DecodeContext &ctx, const Frame &frame, EpochPart &p, const Fields &f, int sep,
                   int age)
{
    if (position(p, f, 2))
        ellipsoidalHeight(ctx, frame, p, f, 9, sep);
    p.satellites = integer(f[7], -1);
    const double ageS = num(f, age);
    if (std::isfinite(ageS))
        p.correctionAgeS = float(ageS);
}

void heading(NmeaState &st, DecodeContext &ctx, const Frame &frame, const Field &timeField,
             double headingDeg, bool timed)
{
    if (!std::isfinite(headingDeg))
        return;
    qint64 key = 0;
    if (timed) {
        if (!timeKey(st, timeField, key))
            return;
    } else {
        if (!st.haveKey)
            return;
        key = st.lastKeyNs;
    }
    EpochPart p = newPart(frame, key);
    p.trueHeadingDeg = normDeg(headingDeg);
    submit(st, ctx, p);
    ctx.used(frame);
}

/// The constellation a talker id names (GP GPS, GL GLONASS, GA Galileo, GB/BD BeiDou, GQ/QZ
/// QZSS, GI NavIC); nullopt for GN and others.
std::optional<Gnss> talkerGnss(const Field &tag)
{
    const char a = tag.b[0], b = tag.b[1];
    if (a == 'G' && b == 'P') return Gnss::Gps;
    if (a == 'G' && b == 'L') return Gnss::Glo;
    if (a == 'G' && b == 'A') return Gnss::Gal;
    if ((a == 'G' && b == 'B') || (a == 'B' && b == 'D')) return Gnss::Bds;
    if ((a == 'G' && b == 'Q') || (a == 'Q' && b == 'Z')) return Gnss::Qzss;
    if (a == 'G' && b == 'I') return Gnss::NavIc;
    return std::nullopt;
}

/// NMEA 4.10 GNSS System ID: 1 GPS, 2 GLONASS, 3 Galileo, 4 BeiDou, 5 QZSS, 6 NavIC.
std::optional<Gnss> systemIdGnss(int id)
{
    switch (id) {
    case 1: return Gnss::Gps;
    case 2: return Gnss::Glo;
    case 3: return Gnss::Gal;
    case 4: return Gnss::Bds;
    case 5: return Gnss::Qzss;
    case 6: return Gnss::NavIc;
    default: return std::nullopt;
    }
}

/// NMEA 4.11 Signal ID of a constellation (hex digit; 0 = all signals): its band.
std::optional<Band> signalIdBand(Gnss g, int sig)
{
    switch (g) {
    case Gnss::Gps: // 1 L1 C/A, 2 L1 P(Y), 3 L1 M, 4 L2 P(Y), 5 L2C-M, 6 L2C-L, 7 L5-I, 8 L5-Q
        if (sig >= 1 && sig <= 3) return Band::L1;
        if (sig >= 4 && sig <= 6) return Band::L2;
        if (sig == 7 || sig == 8) return Band::L5;
        break;
    case Gnss::Glo: // 1 G1 C/A, 2 G1 P, 3 G2 C/A, 4 G2 P
        if (sig == 1 || sig == 2) return Band::G1;
        if (sig == 3 || sig == 4) return Band::G2;
        break;
    case Gnss::Gal: // 1 E5a, 2 E5b, 3 E5 a+b, 4 E6-A, 5 E6-BC, 6 L1-A, 7 L1-BC
        if (sig == 1) return Band::E5a;
        if (sig == 2) return Band::E5b;
        if (sig == 3) return Band::E5AltBoc;
        if (sig == 4 || sig == 5) return Band::E6;
        if (sig == 6 || sig == 7) return Band::E1;
        break;
    case Gnss::Bds: // 1 B1I, 2 B1Q, 3 B1C, 4 B1A, 5 B2a, 6 B2b, 8 B3I, 9 B3Q, 10 B3A, 11 B2I, 12 B2Q
        if (sig == 1 || sig == 2) return Band::B1I;
        if (sig == 3 || sig == 4) return Band::B1C;
        if (sig == 5) return Band::B2a;
        if (sig == 6) return Band::B2b;
        if (sig >= 8 && sig <= 10) return Band::B3I;
        if (sig == 11 || sig == 12) return Band::B2I;
        break;
    case Gnss::Qzss: // 1 L1 C/A, 2 L1C(D), 3 L1C(P), 4 L1S, 5 L2C-M, 6 L2C-L, 7 L5-I, 8 L5-Q, 9/10 L6
        if (sig >= 1 && sig <= 4) return Band::L1;
        if (sig == 5 || sig == 6) return Band::L2;
        if (sig == 7 || sig == 8) return Band::L5;
        if (sig == 9 || sig == 10) return Band::L6;
        break;
    case Gnss::NavIc: // 1 L5-SPS, 3 L5-RS (2, 4 are S band)
        if (sig == 1 || sig == 3) return Band::L5;
        break;
    default:
        break;
    }
    return std::nullopt;
}

int hexDigit(const Field &f)
{
    return f.size() == 1 ? bytes::hexValue(f.c0()) : -1;
}

/// GSA: the satellites used in the solution. Their constellation is the NMEA 4.10 system id
/// (field 18), else a single-constellation talker (GL, GA, GB/BD, GQ/QZ, GI); for GPS, GP and
/// GN (receivers list SBAS, and before NMEA 4.10 GLONASS, satellites there too) the satellite
/// number: 1-32 GPS, 33-64 SBAS, 65-96 GLONASS.
void gsa(DecodeContext &ctx, const Field &tag, const Fields &f)
{
    const int fixType = integer(f[2], -1);
    if (fixType < 2) { // 1 = no fix: nothing used
        ++ctx.ignoredMessages;
        return;
    }
    std::optional<Gnss> sys = systemIdGnss(integer(f[18], -1));
    if (!sys)
        sys = talkerGnss(tag);
    // By number for GPS too: SBAS (33-64) comes under GPS.
    const Gnss named = sys.value_or(Gnss::Gps);
    const bool byNumber = named == Gnss::Gps;
    for (int i = 3; i <= 14; ++i) {
        const int prn = integer(f[i], -1);
        if (prn <= 0)
            continue;
        if (!byNumber)
            ctx.signalsUsed.add(named);
        else if (prn <= 32)
            ctx.signalsUsed.add(Gnss::Gps);
        else if (prn <= 64)
            ctx.signalsUsed.add(Gnss::Sbas);
        else if (prn <= 96)
            ctx.signalsUsed.add(Gnss::Glo);
    }
    ++ctx.ignoredMessages; // read for the receiver, no epoch data: counted as before
}

/// GSV: the satellites in view. Only the NMEA 4.10 signal id (the field after the last
/// satellite) is taken, as a band tracked on the talker's constellation when at least one
/// satellite of the sentence has a C/N0.
void gsv(DecodeContext &ctx, const Field &tag, const Fields &f)
{
    const std::optional<Gnss> sys = talkerGnss(tag);
    const int after = f.n - 4; // fields after "total, number, in view"
    if (!sys || after < 1 || after % 4 != 1) {
        ++ctx.ignoredMessages;
        return;
    }
    bool heard = false;
    for (int i = 4; i + 3 < f.n; i += 4)
        heard = heard || integer(f[i + 3], 0) > 0;
    const int sig = hexDigit(f[f.n - 1]);
    if (heard && sig > 0)
        if (const auto band = signalIdBand(*sys, sig))
            ctx.bandsTracked[std::size_t(*sys)] |= quint32(1) << int(*band);
    ++ctx.ignoredMessages; // read for the receiver, no epoch data: counted as before
}

} // namespace

void handleNmeaFrame(const Frame &frame, DecodeContext &ctx)
{
    NmeaState &st = state(ctx);
    const char *b = frame.bytes.data() + 1;
    const char *e = frame.bytes.data() + frame.bytes.size() - (frame.checksumPresent ? 3 : 0);
    if (!frame.checksumPresent)
        ctx.warnOnce(OnceTag::NmeaNoChecksum, frame.line, frame.offset,
                     MessageCode::WarnNmeaNoChecksum);
    if (e <= b)
        return;
    Fields f;
    split(b, e, f);
    // Past the text come "*hh" (checked by the framer) or, without a checksum, nothing.
    f.readLimit = frame.bytes.data() + frame.bytes.size();
    const Field &tag = f[0];
    qint64 key = 0;

    if (tag.c0() == 'P') {
        if (tag.is("PSAT") && f[1].is("HPR")) {
            // $PSAT,HPR,time,heading,pitch,roll,type (Hemisphere)
            heading(st, ctx, frame, f[2], num(f, 3), true);
        } else if (tag.is("PTNL") && f[1].is("AVR")) {
            // $PTNL,AVR,time,yaw,Yaw,tilt,Tilt,,,range,quality(0 none,1 auto,2 float,3 fix,4 DGPS)
            const int q = integer(f[10], -1);
            if (q > 0)
                heading(st, ctx, frame, f[2], num(f, 3), true);
            else
                ++ctx.ignoredMessages;
        } else if (tag.is("PSSN") && f[1].is("HRP")) {
            // $PSSN,HRP,time,date,heading,roll,pitch,...
            qint64 k = 0;
            if (!f[4].empty() && timeKey(st, f[2], k)) {
                anchorDate(st, ctx, ddmmyy(f[3]), k, frame);
                heading(st, ctx, frame, f[2], num(f, 4), true);
            } else {
                ++ctx.ignoredMessages;
            }
        } else if (tag.is("PASHR")) {
            // $PASHR,time,heading,T,roll,pitch,... (true heading of an INS/attitude sensor)
            if (f[3].c0() == 'T' || f[3].empty())
                heading(st, ctx, frame, f[1], num(f, 2), true);
        } else {
            ++ctx.ignoredMessages;
        }
        return;
    }
    if (tag.size() != 5) {
        ++ctx.ignoredMessages;
        return;
    }
    const char *type = tag.b + 2;
    auto isType = [type](const char *t) { return type[0] == t[0] && type[1] == t[1] && type[2] == t[2]; };

    if (isType("GGA")) {
        // GGA: time, lat, N/S, lon, E/W, quality, #SV, HDOP, alt, M, sep, M, age, station
        if (!timeKey(st, f[1], key))
            return;
        EpochPart p = newPart(frame, key);
        const int q = integer(f[6], -1);
        if (q >= 0) {
            p.fixQuality = q;
            p.fixRank = rank::kFixFromQuality;
        }
        if (q > 0)
            fixedPosition(ctx, frame, p, f, 11, 13);
        submit(st, ctx, p);
        ctx.used(frame);
    } else if (isType("RMC")) {
        // RMC: time, status, lat, N/S, lon, E/W, SOG kn, COG, ddmmyy, magvar, E/W, mode, nav
        if (!timeKey(st, f[1], key))
            return;
        EpochPart p = newPart(frame, key);
        const bool valid = f[2].c0() == 'A';
        if (valid) {
            position(p, f, 3);
            const double sog = num(f, 7);
            if (std::isfinite(sog)) {
                p.speedMps = sog * kKnotToMps;
                p.speedRank = rank::kSpeedNmea;
            }
            p.courseDeg = normDeg(num(f, 8));
        }
        const int q = modeToQuality(f[12].c0());
        if (q >= 0) {
            p.fixQuality = valid ? q : fix::kNone;
            p.fixRank = rank::kFixFromModeChar;
        }
        if (valid)
            anchorDateOf(st, ctx, f[9], key, frame);
        submit(st, ctx, p);
        ctx.used(frame);
    } else if (isType("VTG")) {
        // VTG: COG T, T, COG M, M, SOG kn, N, SOG km/h, K, mode; pre-2.0: COG T, COG M, kn, km/h
        if (!st.haveKey)
            return;
        EpochPart p = newPart(frame, st.lastKeyNs);
        const bool v2 = f[2].c0() == 'T' || f[4].c0() == 'M' || f[6].c0() == 'N';
        const char mode = v2 ? f[9].c0() : '\0';
        if (mode == 'N')
            return;
        p.courseDeg = normDeg(num(f, 1));
        // Knots first; km/h only when the knots field is empty.
        const double sogKn = num(f, v2 ? 5 : 3);
        if (std::isfinite(sogKn)) {
            p.speedMps = sogKn * kKnotToMps;
        } else {
            const double sogKmh = num(f, v2 ? 7 : 4);
            if (std::isfinite(sogKmh))
                p.speedMps = sogKmh * kKmhToMps;
        }
        if (std::isfinite(p.speedMps))
            p.speedRank = rank::kSpeedNmea;
        const int q = modeToQuality(mode);
        if (q >= 0) {
            p.fixQuality = q;
            p.fixRank = rank::kFixFromModeChar;
        }
        submit(st, ctx, p);
        ctx.used(frame);
    } else if (isType("HDT")) {
        heading(st, ctx, frame, kEmptyField, num(f, 1), false);
    } else if (isType("THS")) {
        // THS: heading, mode (A autonomous, E estimated, M manual, S simulator, V invalid)
        if (f[2].c0() != 'V')
            heading(st, ctx, frame, kEmptyField, num(f, 1), false);
    } else if (isType("HPR")) {
        // ComNav/Unicore GNHPR: time, heading, pitch, roll, QF, #SV, age, station
        if (integer(f[5], -1) != 0)
            heading(st, ctx, frame, f[1], num(f, 2), true);
    } else if (isType("GST")) {
        // GST: time, RMS, sigma major, sigma minor, orientation, sigma lat, sigma lon, sigma alt
        if (!timeKey(st, f[1], key))
            return;
        const double sLat = num(f, 6), sLon = num(f, 7), sAlt = num(f, 8);
        EpochPart p = newPart(frame, key);
        if (std::isfinite(sLat) && std::isfinite(sLon))
            p.hAccM = float(std::sqrt(sLat * sLat + sLon * sLon));
        if (std::isfinite(sAlt))
            p.vAccM = float(sAlt);
        submit(st, ctx, p);
        ctx.used(frame);
    } else if (isType("ZDA")) {
        // ZDA: time, day, month, year, zone h, zone min
        if (!timeKey(st, f[1], key))
            return;
        const CalendarDate date{integer(f[4], 0), integer(f[3], 0), integer(f[2], 0)};
        anchorDate(st, ctx, date, key, frame);
        ctx.used(frame);
    } else if (isType("GLL")) {
        // GLL: lat, N/S, lon, E/W, time, status A/V, mode (2.3+)
        if (!timeKey(st, f[5], key))
            return;
        if (f[6].c0() != 'A' || f[7].c0() == 'N')
            return;
        EpochPart p = newPart(frame, key);
        position(p, f, 1);
        const int q = modeToQuality(f[7].c0());
        if (q >= 0) {
            p.fixQuality = q;
            p.fixRank = rank::kFixFromModeChar;
        }
        submit(st, ctx, p);
        ctx.used(frame);
    } else if (isType("GNS")) {
        // GNS: time, lat, N/S, lon, E/W, mode string, #SV, HDOP, alt, sep, age, station, nav
        if (!timeKey(st, f[1], key))
            return;
        EpochPart p = newPart(frame, key);
        const int q = gnsModeQuality(f[6]);
        if (q >= 0) {
            p.fixQuality = q;
            p.fixRank = rank::kFixFromModeChar;
        }
        if (q != fix::kNone)
            fixedPosition(ctx, frame, p, f, 10, 11);
        submit(st, ctx, p);
        ctx.used(frame);
    } else if (isType("GSA")) {
        gsa(ctx, tag, f);
    } else if (isType("GSV")) {
        gsv(ctx, tag, f);
    } else {
        ++ctx.ignoredMessages;
    }
}

namespace {

/// [b, e) is "$...*hh" with a matching checksum and only printable bytes: a sentence the framer
/// delivers whole.
bool completeSentence(const char *b, const char *e)
{
    if (e - b < 5 || e[-3] != '*')
        return false;
    const int hi = bytes::hexValue(e[-2]), lo = bytes::hexValue(e[-1]);
    if (hi < 0 || lo < 0)
        return false;
    quint8 x = 0;
    for (const char *p = b + 1; p < e - 3; ++p) {
        const quint8 c = quint8(*p);
        if (c < 0x20 || c >= 0x7F || c == '$' || c == '!')
            return false;
        x ^= c;
    }
    return x == (hi << 4 | lo);
}

} // namespace

qint64 findNmeaEpochStart(QByteArrayView data, qint64 from, qint64 limit)
{
    limit = std::min<qint64>(limit, data.size());
    const char *base = data.data();
    QByteArrayView lastTime;
    bool haveLast = false;
    for (qint64 p = std::max<qint64>(from, 1); p < limit;) {
        const void *lf = std::memchr(base + p - 1, '\n', size_t(limit - p + 1));
        if (!lf)
            return -1;
        const qint64 s = static_cast<const char *>(lf) - base + 1; // line start
        p = s + 1;
        if (s + 8 > limit || base[s] != '$' || base[s + 6] != ',')
            continue;
        const char *type = base + s + 3;
        const bool timed = std::memcmp(type, "GGA", 3) == 0 || std::memcmp(type, "RMC", 3) == 0
            || std::memcmp(type, "GNS", 3) == 0 || std::memcmp(type, "GST", 3) == 0
            || std::memcmp(type, "ZDA", 3) == 0;
        if (!timed)
            continue;
        // Only sentences the decoder takes count: whole line, checksum right, time readable
        // (a rejected one would leave the VTG/HDT after it to the epoch before).
        const void *eol = std::memchr(base + s, '\n', size_t(limit - s));
        if (!eol)
            return -1;
        const char *e = static_cast<const char *>(eol);
        if (e[-1] == '\r')
            --e;
        if (!completeSentence(base + s, e))
            continue;
        const char *t = base + s + 7;
        const char *q = static_cast<const char *>(std::memchr(t, ',', size_t(e - t)));
        if (!q || parseHhmmssNs(t, q) < 0)
            continue;
        const QByteArrayView time(t, q - t);
        if (haveLast && time != lastTime)
            return s;
        lastTime = time;
        haveLast = true;
    }
    return -1;
}

} // namespace brakelab::core::formats
