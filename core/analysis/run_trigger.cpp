// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/analysis/run_trigger.h"

#include "core/message.h"

#include <cmath>

namespace brakelab::core {

namespace {

QString number(double v)
{
    return QString::number(v, 'g', 10);
}

} // namespace

Result<RunTrigger> parseTrigger(const QString &text)
{
    const QString t = text.trimmed();
    RunTrigger out;
    if (t.isEmpty() || t.compare(QLatin1String("pedal"), Qt::CaseInsensitive) == 0)
        return out;
    const qsizetype gt = t.indexOf(QLatin1Char('>'));
    if (gt < 0 || t.indexOf(QLatin1Char('>'), gt + 1) >= 0)
        return Error::coded(ErrorCode::InvalidArgument, MessageCode::TriggerSyntax, {t});
    const QString name = t.left(gt).trimmed();
    const QString value = t.mid(gt + 1).trimmed();
    if (name.isEmpty() || value.isEmpty())
        return Error::coded(ErrorCode::InvalidArgument, MessageCode::TriggerSyntax, {t});
    bool ok = false;
    const double threshold = value.toDouble(&ok);
    if (!ok || !std::isfinite(threshold))
        return Error::coded(ErrorCode::InvalidArgument, MessageCode::TriggerThreshold,
                            {t, value});
    if (name.compare(QLatin1String("decel"), Qt::CaseInsensitive) == 0) {
        if (!(threshold > 0))
            return Error::coded(ErrorCode::InvalidArgument, MessageCode::TriggerThreshold,
                                {t, value});
        out.source = TriggerSource::Deceleration;
    } else {
        out.source = TriggerSource::Channel;
        out.channel = name;
    }
    out.threshold = threshold;
    return out;
}

std::vector<double> risingCrossings(std::span<const double> timesS, std::span<const double> values,
                                    double threshold, std::span<const int> block)
{
    std::vector<double> out;
    const std::size_t n = std::min(timesS.size(), values.size());
    bool armed = false;
    for (std::size_t k = 0; k < n; ++k) {
        const double v = values[k];
        if (!std::isfinite(v) || !std::isfinite(timesS[k])
            || (k > 0 && !block.empty() && block[k] != block[k - 1])) {
            armed = false;
            if (std::isfinite(v) && std::isfinite(timesS[k]))
                armed = v <= threshold;
            continue;
        }
        if (v <= threshold) {
            armed = true;
            continue;
        }
        if (!armed)
            continue;
        armed = false;
        // values[k-1] <= threshold < values[k]: both finite, same block.
        const double t0 = timesS[k - 1], t1 = timesS[k];
        const double v0 = values[k - 1];
        const double f = (threshold - v0) / (v - v0);
        out.push_back(t1 > t0 ? t0 + f * (t1 - t0) : t1);
    }
    return out;
}

QString triggerText(const RunTrigger &trigger)
{
    switch (trigger.source) {
    case TriggerSource::PedalEvent:
        break;
    case TriggerSource::Channel:
        return trigger.channel + QLatin1Char('>') + number(trigger.threshold);
    case TriggerSource::Deceleration:
        return QStringLiteral("decel>") + number(trigger.threshold);
    }
    return QStringLiteral("pedal");
}

QString triggerSourceKey(TriggerSource source)
{
    switch (source) {
    case TriggerSource::PedalEvent:
        break;
    case TriggerSource::Channel:
        return QStringLiteral("channel");
    case TriggerSource::Deceleration:
        return QStringLiteral("deceleration");
    }
    return QStringLiteral("pedal_event");
}

} // namespace brakelab::core
