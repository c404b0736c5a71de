// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/formats/unicore_messages.h"

#include "core/formats/le_reader.h"

#include <QList>

#include <cmath>

namespace brakelab::core::formats {

namespace {

    /// NUL-padded text field of `n` bytes at `at`, trimmed; non-printable bytes end it.
    QString textField(QByteArrayView body, qsizetype at, qsizetype n)
    {
        QByteArrayView f = body.sliced(at, n);
        qsizetype len = 0;
        while (len < f.size() && quint8(f[len]) >= 0x20 && quint8(f[len]) < 0x7F)
            ++len;
        return QString::fromLatin1(f.first(len)).trimmed();
    }

    QString unquoted(QByteArrayView f)
    {
        f = f.trimmed();
        if (f.size() >= 2 && f.front() == '"' && f.back() == '"')
            f = f.sliced(1, f.size() - 2);
        return QString::fromLatin1(f).trimmed();
    }

    struct Device {
        quint32 code;
        const char *name;
    };

    // Hardware device codes of VERSION (N4 reference manual, as tabulated by pyunigps).
    constexpr Device kDevices[] = {
        { 1, "UB4B0" },
        { 2, "UM4B0" },
        { 3, "UM480" },
        { 4, "UM440" },
        { 5, "UM482" },
        { 6, "UM442" },
        { 7, "UB482" },
        { 8, "UT4B0" },
        { 10, "UB362L" },
        { 11, "UB4B0M" },
        { 12, "UB4B0J" },
        { 13, "UM482L" },
        { 14, "UM4B0L" },
        { 16, "CLAP-B" },
        { 17, "UM982" },
        { 18, "UM980" },
        { 19, "UM960" },
        { 21, "UM980A" },
        { 23, "CLAP-C" },
        { 24, "UM960L" },
        { 26, "UM981" },
        { 52, "UB9A0" },
    };

} // namespace

std::optional<UnicoreBestNav> parseUnicoreBestNavBinary(QByteArrayView body)
{
    if (body.size() < unicore::kBestNavBytes)
        return std::nullopt;
    const auto pos = parseNovatelBestPosBinary(body.first(unicore::kBestNavVelAt));
    const auto vel = parseNovatelBestVelBinary(body.sliced(unicore::kBestNavVelAt));
    if (!pos || !vel)
        return std::nullopt;
    return UnicoreBestNav { *pos, *vel };
}

QString unicoreDeviceName(quint32 code)
{
    for (const Device &d : kDevices)
        if (d.code == code)
            return QLatin1String(d.name);
    return {};
}

std::optional<UnicoreVersion> parseUnicoreVersionBinary(QByteArrayView body)
{
    if (body.size() < unicore::kVersionBytes)
        return std::nullopt;
    UnicoreVersion v;
    v.model = unicoreDeviceName(LeReader(body).u4(0));
    v.firmware = textField(body, 4, 33);
    v.authType = textField(body, 37, 129);
    v.serial = textField(body, 166, 66);
    v.compileTime = textField(body, 265, 43);
    return v;
}

std::optional<UnicoreVersion> parseUnicoreVersionAscii(QByteArrayView body)
{
    QList<QByteArrayView> f;
    qsizetype start = 0;
    bool quoted = false;
    for (qsizetype i = 0; i <= body.size(); ++i) {
        if (i < body.size() && body[i] == '"')
            quoted = !quoted;
        if (i == body.size() || (body[i] == ',' && !quoted)) {
            f.append(body.sliced(start, i - start));
            start = i + 1;
        }
    }
    if (f.size() < 2)
        return std::nullopt;
    UnicoreVersion v;
    v.model = unquoted(f[0]);
    bool numeric = false;
    const uint code = v.model.toUInt(&numeric);
    if (numeric)
        v.model = unicoreDeviceName(code);
    v.firmware = unquoted(f[1]);
    if (f.size() > 2)
        v.authType = unquoted(f[2]);
    if (f.size() > 3)
        v.serial = unquoted(f[3]);
    if (f.size() > 5)
        v.compileTime = unquoted(f[5]);
    return v;
}

bool unicoreIsVersion(const NovatelHeader &h)
{
    if (h.dialect != NovatelDialect::Unicore)
        return false;
    if (h.binary)
        return h.messageId == unicore::kIdVersion;
    return h.name == QByteArrayView("VERSIONA") || h.name == QByteArrayView("VERSION");
}

} // namespace brakelab::core::formats
