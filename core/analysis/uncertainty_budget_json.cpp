// SPDX-License-Identifier: GPL-3.0-or-later
// BUDGET.json (docs/cli.md, docs/uncertainty.md U2): the receiver's calibration certificate and
// the noise of the run as the uncertainty budget's type B inputs, read and written in their
// printed units (km/h, m, deg, s).
#include "core/analysis/uncertainty.h"

#include <QJsonArray>
#include <QJsonDocument>

#include <cmath>

namespace brakelab::core {

Result<UncertaintyBudget> UncertaintyBudget::fromJson(const QByteArray &json)
{
    QJsonParseError pe;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &pe);
    if (pe.error != QJsonParseError::NoError)
        return Error{ErrorCode::Format, -1, pe.offset,
                     QStringLiteral("BUDGET.json is not JSON: %1").arg(pe.errorString())};
    if (!doc.isObject())
        return Error{ErrorCode::Format, -1, -1, QStringLiteral("BUDGET.json must hold one object")};
    return fromJsonObject(doc.object());
}

Result<UncertaintyBudget> UncertaintyBudget::fromJsonObject(const QJsonObject &o)
{
    UncertaintyBudget b;
    auto bad = [](const QString &what) {
        return Error{ErrorCode::Format, -1, -1, QStringLiteral("BUDGET.json: %1").arg(what)};
    };
    static const QStringList known{QStringLiteral("speed_mpe_kmh"), QStringLiteral("position_mpe_m"),
                                   QStringLiteral("heading_mpe_deg"), QStringLiteral("time_mpe_s"),
                                   QStringLiteral("pedal_delay_s"), QStringLiteral("noise")};
    for (const QString &k : o.keys())
        if (!known.contains(k))
            return bad(QStringLiteral("unknown key '%1'").arg(k));
    auto number = [&](const char *key, double &out, double scale) -> bool {
        const QJsonValue v = o.value(QLatin1String(key));
        if (v.isUndefined())
            return true;
        if (!v.isDouble() || !std::isfinite(v.toDouble()) || v.toDouble() < 0)
            return false;
        out = v.toDouble() * scale;
        return true;
    };
    if (!number("speed_mpe_kmh", b.speedMpeMps, 1.0 / 3.6))
        return bad(QStringLiteral("speed_mpe_kmh must be a number >= 0"));
    if (!number("position_mpe_m", b.positionMpeM, 1.0))
        return bad(QStringLiteral("position_mpe_m must be a number >= 0"));
    if (!number("heading_mpe_deg", b.headingMpeDeg, 1.0))
        return bad(QStringLiteral("heading_mpe_deg must be a number >= 0"));
    if (!number("time_mpe_s", b.timeMpeS, 1.0))
        return bad(QStringLiteral("time_mpe_s must be a number >= 0"));
    const QJsonValue pedal = o.value(QLatin1String("pedal_delay_s"));
    if (!pedal.isUndefined()) {
        const QJsonArray a = pedal.toArray();
        if (pedal.isDouble() && pedal.toDouble() == 0.0) {
            b.pedalDelayMinS = b.pedalDelayMaxS = 0.0;
        } else if (a.size() == 2 && a[0].isDouble() && a[1].isDouble()
                   && a[0].toDouble() <= a[1].toDouble() && std::isfinite(a[0].toDouble())
                   && std::isfinite(a[1].toDouble())) {
            b.pedalDelayMinS = a[0].toDouble();
            b.pedalDelayMaxS = a[1].toDouble();
        } else {
            return bad(QStringLiteral("pedal_delay_s must be [min, max] in seconds (or 0)"));
        }
    }
    const QJsonValue noise = o.value(QLatin1String("noise"));
    if (noise.isString()) {
        if (noise.toString() != QLatin1String("from_data"))
            return bad(QStringLiteral("noise must be \"from_data\" or an object"));
    } else if (noise.isObject()) {
        const QJsonObject n = noise.toObject();
        static const QStringList nk{QStringLiteral("position_m"), QStringLiteral("up_m"),
                                    QStringLiteral("speed_kmh"), QStringLiteral("heading_deg")};
        for (const QString &k : n.keys())
            if (!nk.contains(k))
                return bad(QStringLiteral("unknown key 'noise.%1'").arg(k));
        b.noiseFromData = false;
        auto sigma = [&](const char *key, double &out, double scale) {
            const QJsonValue v = n.value(QLatin1String(key));
            if (v.isUndefined())
                return true;
            if (!v.isDouble() || v.toDouble() < 0 || !std::isfinite(v.toDouble()))
                return false;
            out = v.toDouble() * scale;
            return true;
        };
        if (!sigma("position_m", b.noisePositionM, 1.0) || !sigma("up_m", b.noiseUpM, 1.0)
            || !sigma("speed_kmh", b.noiseSpeedMps, 1.0 / 3.6)
            || !sigma("heading_deg", b.noiseHeadingDeg, 1.0))
            return bad(QStringLiteral("noise.* must be standard deviations >= 0"));
    } else if (!noise.isUndefined()) {
        return bad(QStringLiteral("noise must be \"from_data\" or an object"));
    }
    return b;
}

QJsonObject UncertaintyBudget::toJson() const
{
    QJsonObject o;
    o[QLatin1String("speed_mpe_kmh")] = speedMpeMps * 3.6;
    o[QLatin1String("position_mpe_m")] = positionMpeM;
    o[QLatin1String("heading_mpe_deg")] = headingMpeDeg;
    o[QLatin1String("time_mpe_s")] = timeMpeS;
    o[QLatin1String("pedal_delay_s")] = QJsonArray{QJsonValue(pedalDelayMinS), QJsonValue(pedalDelayMaxS)};
    if (noiseFromData) {
        o[QLatin1String("noise")] = QStringLiteral("from_data");
    } else {
        QJsonObject n;
        n[QLatin1String("position_m")] = noisePositionM;
        n[QLatin1String("up_m")] = noiseUpM;
        n[QLatin1String("speed_kmh")] = noiseSpeedMps * 3.6;
        n[QLatin1String("heading_deg")] = noiseHeadingDeg;
        o[QLatin1String("noise")] = n;
    }
    return o;
}

} // namespace brakelab::core
