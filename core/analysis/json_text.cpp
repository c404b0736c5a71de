// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/analysis/json_text.h"

#include <charconv>
#include <cmath>

namespace brakelab::core {

namespace {

/// QJsonValue keeps an integral double of magnitude up to 2^53 (where every integer is a double)
/// as an integer (Qt 6), and QJsonDocument prints it as one: 1e6 is "1000000", not "1e+06",
/// while 1e16 stays the double "1e+16".
bool integralInRange(double v, qint64 &out)
{
    constexpr double kExact = 9007199254740992.0; // 2^53
    if (!(std::abs(v) <= kExact) || std::trunc(v) != v)
        return false;
    out = qint64(v);
    return true;
}

/// The shortest text of a finite, non-integral-in-range double in the form of
/// QByteArray::number(v, 'g', QLocale::FloatingPointShortest): the shortest round-trip digits
/// (std::to_chars, as double-conversion's shortest), then decimal or exponent form, whichever
/// is shorter, decimal on a tie; an exponent has a sign and at least two digits.
void appendShortest(std::string &out, double v)
{
    if (v == 0.0) { // -0 too: Qt prints "0"
        out += '0';
        return;
    }
    char buf[40];
    const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, v,
                                                 std::chars_format::scientific);
    const char *p = buf;
    const char *const end = r.ptr;
    if (*p == '-') {
        out += '-';
        ++p;
    }
    char digits[24];
    int n = 0;
    while (p < end && *p != 'e') {
        if (*p != '.')
            digits[n++] = *p;
        ++p;
    }
    int x = 0;
    bool negative = false;
    if (p < end) { // 'e'
        ++p;
        if (p < end && (*p == '-' || *p == '+'))
            negative = *p++ == '-';
        for (; p < end; ++p)
            x = x * 10 + (*p - '0');
    }
    if (negative)
        x = -x;
    const int decpt = x + 1; // digits d1 d2 ... = 0.d1d2... * 10^decpt
    const int ax = x < 0 ? -x : x;
    const int decimalWidth = decpt <= 0 ? 2 - decpt + n : (decpt < n ? n + 1 : decpt);
    const int exponentWidth = n + (n > 1 ? 1 : 0) + 2 + (ax >= 100 ? 3 : 2);
    if (decimalWidth <= exponentWidth) {
        if (decpt <= 0) {
            out += "0.";
            out.append(std::size_t(-decpt), '0');
            out.append(digits, std::size_t(n));
        } else if (decpt < n) {
            out.append(digits, std::size_t(decpt));
            out += '.';
            out.append(digits + decpt, std::size_t(n - decpt));
        } else {
            out.append(digits, std::size_t(n));
            out.append(std::size_t(decpt - n), '0');
        }
        return;
    }
    out += digits[0];
    if (n > 1) {
        out += '.';
        out.append(digits + 1, std::size_t(n - 1));
    }
    out += 'e';
    out += x < 0 ? '-' : '+';
    if (ax >= 100)
        out += char('0' + ax / 100);
    out += char('0' + ax / 10 % 10);
    out += char('0' + ax % 10);
}

void appendInteger(std::string &out, qint64 v)
{
    char buf[24];
    const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, std::size_t(r.ptr - buf));
}

char hexDigit(unsigned u) { return char(u < 10 ? '0' + u : 'a' + u - 10); }

void appendEscapedUnit(std::string &out, char16_t u)
{
    out += "\\u";
    out += hexDigit((u >> 12) & 0xf);
    out += hexDigit((u >> 8) & 0xf);
    out += hexDigit((u >> 4) & 0xf);
    out += hexDigit(u & 0xf);
}

/// QJsonDocument's escaping (qjsonwriter.cpp escapedString): '"', '\\' and the control
/// characters escaped (\b \f \n \r \t, others \u00XX), the rest as UTF-8; a surrogate without
/// its partner as \uXXXX.
void appendEscaped(std::string &out, QStringView s)
{
    const char16_t *src = s.utf16();
    const char16_t *const end = src + s.size();
    while (src != end) {
        const char16_t u = *src++;
        if (u < 0x80) {
            if (u >= 0x20 && u != 0x22 && u != 0x5c) {
                out += char(u);
                continue;
            }
            out += '\\';
            switch (u) {
            case 0x22: out += '"'; break;
            case 0x5c: out += '\\'; break;
            case 0x08: out += 'b'; break;
            case 0x0c: out += 'f'; break;
            case 0x0a: out += 'n'; break;
            case 0x0d: out += 'r'; break;
            case 0x09: out += 't'; break;
            default:
                out += "u00";
                out += hexDigit(u >> 4);
                out += hexDigit(u & 0xf);
            }
        } else if (u < 0x800) {
            out += char(0xc0 | (u >> 6));
            out += char(0x80 | (u & 0x3f));
        } else if (u < 0xd800 || u > 0xdfff) {
            out += char(0xe0 | (u >> 12));
            out += char(0x80 | ((u >> 6) & 0x3f));
            out += char(0x80 | (u & 0x3f));
        } else if (u < 0xdc00 && src != end && *src >= 0xdc00 && *src <= 0xdfff) {
            const char32_t c = 0x10000 + ((char32_t(u) - 0xd800) << 10) + (char32_t(*src++) - 0xdc00);
            out += char(0xf0 | (c >> 18));
            out += char(0x80 | ((c >> 12) & 0x3f));
            out += char(0x80 | ((c >> 6) & 0x3f));
            out += char(0x80 | (c & 0x3f));
        } else {
            appendEscapedUnit(out, u);
        }
    }
}

} // namespace

JsonTextWriter::JsonTextWriter(std::function<void(std::string_view)> sink, std::size_t chunkBytes)
    : m_sink(std::move(sink)), m_chunk(chunkBytes)
{
    m_buf.reserve(m_sink ? m_chunk + 4096 : m_chunk);
}

void JsonTextWriter::indent(std::size_t depth) { m_buf.append(4 * depth, ' '); }

void JsonTextWriter::valuePrefix()
{
    if (m_afterKey) {
        m_afterKey = false;
        return;
    }
    if (m_counts.empty())
        return; // the outermost value
    if (m_counts.back()++ > 0)
        m_buf += ",\n";
    indent(m_counts.size());
}

JsonTextWriter &JsonTextWriter::key(std::string_view name)
{
    if (m_counts.back()++ > 0)
        m_buf += ",\n";
    indent(m_counts.size());
    m_buf += '"';
    m_buf += name;
    m_buf += "\": ";
    m_afterKey = true;
    return *this;
}

void JsonTextWriter::open(char bracket)
{
    valuePrefix();
    m_buf += bracket;
    m_buf += '\n';
    m_counts.push_back(0);
}

void JsonTextWriter::close(char bracket)
{
    if (m_counts.back() > 0)
        m_buf += '\n';
    m_counts.pop_back();
    indent(m_counts.size());
    m_buf += bracket;
    if (m_counts.empty())
        m_buf += '\n';
    maybeFlush();
}

void JsonTextWriter::beginObject() { open('{'); }
void JsonTextWriter::endObject() { close('}'); }
void JsonTextWriter::beginArray() { open('['); }
void JsonTextWriter::endArray() { close(']'); }

void JsonTextWriter::null()
{
    valuePrefix();
    m_buf += "null";
}

void JsonTextWriter::boolean(bool v)
{
    valuePrefix();
    m_buf += v ? "true" : "false";
}

void JsonTextWriter::integer(qint64 v)
{
    valuePrefix();
    appendInteger(m_buf, v);
}

void JsonTextWriter::number(double v)
{
    valuePrefix();
    qint64 i = 0;
    if (!std::isfinite(v))
        m_buf += "null";
    else if (integralInRange(v, i))
        appendInteger(m_buf, i);
    else
        appendShortest(m_buf, v);
}

void JsonTextWriter::string(QStringView v)
{
    valuePrefix();
    m_buf += '"';
    appendEscaped(m_buf, v);
    m_buf += '"';
}

void JsonTextWriter::ascii(std::string_view v)
{
    valuePrefix();
    m_buf += '"';
    m_buf += v;
    m_buf += '"';
}

void JsonTextWriter::maybeFlush()
{
    if (m_sink && m_buf.size() >= m_chunk)
        flush();
}

void JsonTextWriter::flush()
{
    if (m_sink && !m_buf.empty()) {
        m_sink(m_buf);
        m_buf.clear();
    }
}

QByteArray JsonTextWriter::take()
{
    QByteArray out(m_buf.data(), qsizetype(m_buf.size()));
    m_buf.clear();
    return out;
}

std::string JsonTextWriter::numberText(double v)
{
    JsonTextWriter w;
    w.number(v);
    return w.m_buf;
}

} // namespace brakelab::core
