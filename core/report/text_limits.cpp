// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/report/text_limits.h"

#include "core/report/session.h"

#include <QFile>
#include <QJsonArray>

namespace brakelab::core {

const std::vector<TextFieldLimit> &textFieldLimits()
{
    // Table A.1 of GB/T 44415-2024 (the form) and the station data of the record.
    static const std::vector<TextFieldLimit> limits {
        { QLatin1StringView("plate"), 20 },       // 号牌号码: "粤B·D12345" is 9
        { QLatin1StringView("vin"), 17 },         // 车辆识别代号: ISO 3779, GB 16735
        { QLatin1StringView("make_model"), 100 }, // 厂牌型号
        { QLatin1StringView("test_site"), 200 },  // 试验地点
        { QLatin1StringView("operator"), 100 },   // 检验员
        { QLatin1StringView("station"), 200 },
        { QLatin1StringView("reviewer"), 100 },
    };
    return limits;
}

int textFieldLimit(QLatin1StringView key)
{
    for (const TextFieldLimit &l : textFieldLimits())
        if (l.key == key)
            return l.maxLength;
    return 0;
}

qsizetype firstInvalidUtf8(QByteArrayView bytes)
{
    const auto *p = reinterpret_cast<const unsigned char *>(bytes.data());
    const qsizetype n = bytes.size();
    qsizetype i = 0;
    while (i < n) {
        const unsigned char c = p[i];
        if (c < 0x80) {
            ++i;
            continue;
        }
        int len = 0;
        char32_t cp = 0;
        if (c >= 0xc2 && c <= 0xdf) {
            len = 2;
            cp = c & 0x1f;
        } else if (c >= 0xe0 && c <= 0xef) {
            len = 3;
            cp = c & 0x0f;
        } else if (c >= 0xf0 && c <= 0xf4) {
            len = 4;
            cp = c & 0x07;
        } else {
            return i; // a continuation byte, an overlong lead (C0, C1) or F5..FF
        }
        if (n - i < len)
            return i;
        for (int k = 1; k < len; ++k) {
            if ((p[i + k] & 0xc0) != 0x80)
                return i;
            cp = (cp << 6) | (p[i + k] & 0x3f);
        }
        if ((len == 3 && cp < 0x800) || (len == 4 && cp < 0x10000) || cp > 0x10ffff
            || (cp >= 0xd800 && cp <= 0xdfff))
            return i; // overlong, beyond Unicode, or a surrogate
        i += len;
    }
    return -1;
}

std::optional<Error> checkText(const QString &field, const QString &text, int maxLength)
{
    if (maxLength > 0 && text.size() > maxLength)
        return Error::coded(ErrorCode::Format, MessageCode::FieldTooLong,
            { field, QString::number(maxLength), QString::number(text.size()) });
    const qsizetype nul = text.indexOf(QChar(u'\0'));
    if (nul >= 0) {
        const qsizetype offset = text.left(nul).toUtf8().size();
        return Error::coded(ErrorCode::Format, MessageCode::NotUtf8,
            { field, QString::number(offset) });
    }
    return std::nullopt;
}

namespace {

    std::optional<Error> checkNested(const QString &path, const QJsonValue &v)
    {
        if (v.isString())
            return checkText(path, v.toString(), kMaxNestedTextLength);
        if (v.isArray()) {
            const QJsonArray a = v.toArray();
            for (qsizetype i = 0; i < a.size(); ++i)
                if (auto e = checkNested(path + QStringLiteral("[%1]").arg(i), a.at(i)))
                    return e;
        } else if (v.isObject()) {
            const QJsonObject o = v.toObject();
            for (auto it = o.begin(); it != o.end(); ++it) {
                const QString name = path + u'.' + it.key();
                if (auto e = checkText(name, it.key(), kMaxNestedTextLength))
                    return e;
                if (auto e = checkNested(name, it.value()))
                    return e;
            }
        }
        return std::nullopt;
    }

} // namespace

std::optional<Error> checkTextFields(const QJsonObject &meta, const QString &prefix)
{
    for (auto it = meta.begin(); it != meta.end(); ++it) {
        const QString name = prefix + it.key();
        if (auto e = checkText(name, it.key(), kMaxNestedTextLength))
            return e;
        const QByteArray key = it.key().toLatin1();
        const int limit = textFieldLimit(QLatin1StringView(key));
        if (limit > 0 && it.value().isString()) {
            if (auto e = checkText(name, it.value().toString(), limit))
                return e;
        } else if (auto e = checkNested(name, it.value())) {
            return e;
        }
    }
    return std::nullopt;
}

std::optional<Error> checkFormTexts(const InspectionForm &form, const QString &prefix)
{
    QJsonObject o;
    o[QLatin1String("plate")] = form.plate;
    o[QLatin1String("vin")] = form.vin;
    o[QLatin1String("make_model")] = form.makeModel;
    o[QLatin1String("test_site")] = form.testSite;
    o[QLatin1String("operator")] = form.operatorName;
    if (!form.heavyVehicle.isEmpty())
        o[QLatin1String("heavy_vehicle")] = form.heavyVehicle.toJson();
    if (!form.preparation.isEmpty())
        o[QLatin1String("preparation")] = form.preparation.toJson();
    return checkTextFields(o, prefix);
}

Result<QByteArray> readTextFile(const QString &path, qint64 maxBytes)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return Error::coded(ErrorCode::Io, MessageCode::FileNotOpened, { path, f.errorString() });
    // A file is refused by its size, before anything is read; a pipe by its first maxBytes + 1.
    if (!f.isSequential() && f.size() > maxBytes)
        return Error::coded(ErrorCode::Format, MessageCode::FileTooLarge,
            { path, QString::number(maxBytes), QString::number(f.size()) });
    QByteArray bytes = f.read(maxBytes + 1);
    if (bytes.size() > maxBytes)
        return Error::coded(ErrorCode::Format, MessageCode::FileTooLarge,
            { path, QString::number(maxBytes), QString::number(bytes.size()) });
    if (f.error() != QFileDevice::NoError)
        return Error::coded(ErrorCode::Io, MessageCode::FileNotRead, { path, f.errorString() });
    const qsizetype bad = firstInvalidUtf8(bytes);
    if (bad >= 0)
        return Error::coded(ErrorCode::Format, MessageCode::NotUtf8,
            { path, QString::number(bad) });
    return bytes;
}

} // namespace brakelab::core
