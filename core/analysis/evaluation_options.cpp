// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/analysis/evaluation_options.h"

#include <cmath>

namespace brakelab::core {

QString filterModeKey(FilterMode m)
{
    return m == FilterMode::Iso15037 ? QStringLiteral("iso15037") : QStringLiteral("none");
}

std::optional<FilterMode> parseFilterMode(QStringView key)
{
    for (FilterMode m : {FilterMode::Iso15037, FilterMode::None})
        if (key == filterModeKey(m))
            return m;
    return std::nullopt;
}

QString uncertaintyMethodKey(UncertaintyMethod m)
{
    switch (m) {
    case UncertaintyMethod::Gum: return QStringLiteral("gum");
    case UncertaintyMethod::MonteCarlo: return QStringLiteral("mc");
    case UncertaintyMethod::None: break;
    }
    return QStringLiteral("none");
}

std::optional<UncertaintyMethod> parseUncertaintyMethod(QStringView key)
{
    for (UncertaintyMethod m :
         {UncertaintyMethod::Gum, UncertaintyMethod::MonteCarlo, UncertaintyMethod::None})
        if (key == uncertaintyMethodKey(m))
            return m;
    return std::nullopt;
}

QString decisionRuleKey(DecisionRule r)
{
    return r == DecisionRule::Guarded ? QStringLiteral("guarded") : QStringLiteral("simple");
}

std::optional<DecisionRule> parseDecisionRule(QStringView key)
{
    for (DecisionRule r : {DecisionRule::Simple, DecisionRule::Guarded})
        if (key == decisionRuleKey(r))
            return r;
    return std::nullopt;
}

std::optional<AntennaPosition> parseAntennaPosition(QStringView text)
{
    const QList<QStringView> xy = text.split(u',');
    if (xy.size() != 2)
        return std::nullopt;
    bool okX = false, okY = false;
    AntennaPosition a;
    a.forwardM = xy[0].trimmed().toDouble(&okX);
    a.leftM = xy[1].trimmed().toDouble(&okY);
    if (!okX || !okY || !std::isfinite(a.forwardM) || !std::isfinite(a.leftM)
        || std::abs(a.forwardM) > kMaxAntennaForwardM || std::abs(a.leftM) > kMaxAntennaLeftM)
        return std::nullopt;
    return a;
}

} // namespace brakelab::core
