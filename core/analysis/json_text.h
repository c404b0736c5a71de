// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QByteArray>
#include <QStringView>

#include <functional>
#include <string>
#include <string_view>
#include <vector>

/// JSON written straight to text, without a document tree: byte for byte the text
/// QJsonDocument::toJson(QJsonDocument::Indented) gives for the same values (4-space indent,
/// "key": value, numbers and strings as Qt 6 writes them), so that the documents the CLI prints
/// stay what they were while a one-hour log's 14 MB no longer pass through QJsonObject.
/// The writer does not sort: the caller writes each object's keys in ascending order of their
/// UTF-16 code units, as QJsonObject keeps them (tests/core/tst_json_text.cpp holds the writer
/// to QJsonDocument's text).
namespace brakelab::core {

class JsonTextWriter
{
public:
    /// Text goes to `sink` in pieces of about `chunkBytes` (then take() returns what is left),
    /// or, without a sink, is kept for take().
    explicit JsonTextWriter(std::function<void(std::string_view)> sink = {},
                            std::size_t chunkBytes = std::size_t(1) << 16);

    void beginObject();
    void endObject();
    void beginArray();
    void endArray();
    /// The next member's key (ASCII, no character that needs escaping).
    JsonTextWriter &key(std::string_view name);

    void null();
    void boolean(bool v);
    /// An integer as QJsonValue(qint64) prints it.
    void integer(qint64 v);
    /// A double as QJsonValue(double) prints it: null when not finite; an integral value of
    /// magnitude up to 2^53 as that integer (QJsonValue stores it so); otherwise the shortest
    /// text that reads back the same double, in QByteArray::number(v, 'g',
    /// QLocale::FloatingPointShortest) form.
    void number(double v);
    void string(QStringView v);
    /// An ASCII string that needs no escaping (keys of enumerations).
    void ascii(std::string_view v);

    /// The text not yet given to the sink; the document's last line ends with '\n' once the
    /// outermost value is closed.
    QByteArray take();
    /// Hands the rest to the sink.
    void flush();

    /// The text of one double as number() writes it (for tests).
    static std::string numberText(double v);

private:
    void valuePrefix();
    void open(char bracket);
    void close(char bracket);
    void maybeFlush();
    void indent(std::size_t depth);

    std::function<void(std::string_view)> m_sink;
    std::size_t m_chunk;
    std::string m_buf;
    /// Per open container: its members or elements so far.
    std::vector<qint64> m_counts;
    bool m_afterKey = false;
};

} // namespace brakelab::core
