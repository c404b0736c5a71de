// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/units.h"

#include <QCoreApplication>
#include <QLocale>

#include <cmath>

namespace brakelab::ui {

namespace {
constexpr double kKmhPerMps = 3.6;
}

double Units::speed(double mps) const
{
    return speedUnit == SpeedUnit::Kmh ? mps * kKmhPerMps : mps;
}

double Units::speedToMps(double value) const
{
    return speedUnit == SpeedUnit::Kmh ? value / kKmhPerMps : value;
}

QString Units::speedSymbol() const
{
    return speedUnit == SpeedUnit::Kmh ? QStringLiteral("km/h") : QStringLiteral("m/s");
}

QString Units::missing()
{
    return QStringLiteral("—");
}

QString Units::formatNumber(double v, int decimals) const
{
    if (!std::isfinite(v))
        return missing();
    return QLocale().toString(v, 'f', decimals);
}

QString Units::formatSpeed(double mps) const
{
    if (!std::isfinite(mps))
        return missing();
    return formatNumber(speed(mps), 2) + u' ' + speedSymbol();
}

QString Units::formatDistance(double m, int decimals) const
{
    if (!std::isfinite(m))
        return missing();
    return formatNumber(m, decimals) + QStringLiteral(" m");
}

QString Units::formatDecel(double mps2) const
{
    if (!std::isfinite(mps2))
        return missing();
    return formatNumber(mps2, 2) + QStringLiteral(" m/s²");
}

QString Units::formatTime(double s, int decimals) const
{
    if (!std::isfinite(s))
        return missing();
    return formatNumber(s, decimals) + QStringLiteral(" s");
}

QString Units::formatAngle(double deg) const
{
    if (!std::isfinite(deg))
        return missing();
    return formatNumber(deg, 2) + QStringLiteral("°");
}

QString Units::unitSymbol(const QString &unitKey) const
{
    if (unitKey == QLatin1String("m/s^2"))
        return QStringLiteral("m/s²");
    if (unitKey == QLatin1String("ratio") || unitKey == QLatin1String("%"))
        return QStringLiteral("%");
    if (unitKey == QLatin1String("deg/s"))
        return QStringLiteral("°/s");
    if (unitKey == QLatin1String("degC"))
        return QStringLiteral("°C");
    if (unitKey == QLatin1String("m/s"))
        return QStringLiteral("m/s");
    return unitKey;
}

QString Units::formatWithUnit(double value, const QString &unitKey) const
{
    if (!std::isfinite(value))
        return missing();
    if (unitKey == QLatin1String("ratio"))
        return formatNumber(value * 100.0, 1) + QStringLiteral(" %");
    if (unitKey == QLatin1String("%"))
        return formatNumber(value, 0) + QStringLiteral(" %");
    if (unitKey == QLatin1String("Hz"))
        return formatNumber(value, 1) + QStringLiteral(" Hz");
    if (unitKey == QLatin1String("m/s^2"))
        return formatDecel(value);
    if (unitKey == QLatin1String("deg/s"))
        return formatNumber(value, 2) + QStringLiteral(" °/s");
    if (unitKey == QLatin1String("degC"))
        return formatNumber(value, 1) + QStringLiteral(" °C");
    if (unitKey == QLatin1String("s"))
        return formatTime(value);
    if (unitKey == QLatin1String("m"))
        return formatDistance(value, 3);
    if (unitKey == QLatin1String("m/s"))
        return formatSpeed(value); // speeds follow the display unit
    // The counts of the instrument and preparation checks (core/analysis/station_checks.h).
    if (unitKey == QLatin1String("d"))
        return QCoreApplication::translate("brakelab::ui::Units", "%1 days")
            .arg(formatNumber(value, 0));
    if (unitKey == QLatin1String("bands"))
        return QCoreApplication::translate("brakelab::ui::Units", "%1 frequency bands")
            .arg(formatNumber(value, 0));
    if (unitKey == QLatin1String("items"))
        return QCoreApplication::translate("brakelab::ui::Units", "%1 items")
            .arg(formatNumber(value, 0));
    return formatNumber(value, 3) + (unitKey.isEmpty() ? QString() : u' ' + unitKey);
}

} // namespace brakelab::ui
