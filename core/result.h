// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/message.h"

#include <QString>
#include <QStringList>

#include <optional>
#include <utility>
#include <variant>

namespace brakelab::core {

/// What went wrong, in terms the UI can map to translated text (STYLE 4).
enum class ErrorCode {
    Io,              ///< file could not be opened or read
    Format,          ///< the bytes are not a log BrakeLab understands
    NoData,          ///< the file decoded, but holds no usable epoch
    InvalidArgument, ///< a caller passed a value outside its domain
    NotEvaluable,    ///< the run lacks what a clause needs (pedal event, stop, ...)
    Cancelled,       ///< the caller's progress callback asked to stop
};

/// A fatal error with its location in the input: 1-based line for text formats, byte offset for
/// every format (-1 when not applicable).
struct Error {
    ErrorCode code = ErrorCode::Format;
    qint64 line = -1;
    qint64 offset = -1;
    QString detail; ///< English, for the CLI, logs and JSON: messageText(message, args) if coded
    MessageCode message = MessageCode::None; ///< what the ui words in its language (STYLE 4)
    QStringList args = {};                   ///< the message's names and numbers (message.h)

    /// An error whose detail is the English text of `message` with `args`.
    static Error coded(ErrorCode code, MessageCode message, QStringList args = {},
                       qint64 line = -1, qint64 offset = -1)
    {
        Error e{code, line, offset, messageText(message, args), message, std::move(args)};
        return e;
    }

    /// One line for stderr and logs: "line 12: detail" / "offset 4711: detail".
    QString toString() const
    {
        QString where;
        if (line >= 0)
            where = QStringLiteral("line %1: ").arg(line);
        else if (offset >= 0)
            where = QStringLiteral("offset %1: ").arg(offset);
        return where + detail;
    }
};

/// A non-fatal finding (checksum reject, time gap, fix change) kept with the data it concerns.
struct Warning {
    qint64 line = -1;
    qint64 offset = -1;
    QString detail; ///< English, for the CLI, logs and JSON: messageText(message, args) if coded
    MessageCode message = MessageCode::None; ///< what the ui words in its language (STYLE 4)
    QStringList args = {};                   ///< the message's names and numbers (message.h)

    /// A warning whose detail is the English text of `message` with `args`.
    static Warning coded(qint64 line, qint64 offset, MessageCode message, QStringList args = {})
    {
        Warning w{line, offset, messageText(message, args), message, std::move(args)};
        return w;
    }
};

/// A value or an Error (another error type where a module has its own, e.g. the archive's).
/// Replace with std::expected when the project moves to C++23.
template<typename T, typename E = Error>
class Result
{
public:
    Result(T value) : m_v(std::move(value)) {}
    Result(E error) : m_v(std::move(error)) {}

    bool ok() const { return std::holds_alternative<T>(m_v); }
    explicit operator bool() const { return ok(); }

    const T &value() const & { return std::get<T>(m_v); }
    T &value() & { return std::get<T>(m_v); }
    T &&value() && { return std::get<T>(std::move(m_v)); }
    const T &operator*() const & { return value(); }
    T &operator*() & { return value(); }
    const T *operator->() const { return &value(); }
    T *operator->() { return &value(); }

    const E &error() const { return std::get<E>(m_v); }

private:
    std::variant<T, E> m_v;
};

} // namespace brakelab::core
