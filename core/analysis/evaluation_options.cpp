// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/analysis/evaluation_options.h"

#include <cmath>
#include <initializer_list>

namespace brakelab::core {

namespace {

/// The value among `all` whose key is `key`.
template <typename T>
std::optional<T> parseByKey(QStringView key, std::initializer_list<T> all, QString (*keyOf)(T))
{
    for (T v : all)
        if (key == keyOf(v))
            return v;
    return std::nullopt;
}

} // namespace

QString filterModeKey(FilterMode m)
{
    return m == FilterMode::Iso15037 ? QStringLiteral("iso15037") : QStringLiteral("none");
}

std::optional<FilterMode> parseFilterMode(QStringView key)
{
    return parseByKey(key, {FilterMode::Iso15037, FilterMode::None}, filterModeKey);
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
    return parseByKey(key,
                      {UncertaintyMethod::Gum, UncertaintyMethod::MonteCarlo,
                       UncertaintyMethod::None},
                      uncertaintyMethodKey);
}

QString decisionRuleKey(DecisionRule r)
{
    return r == DecisionRule::Guarded ? QStringLiteral("guarded") : QStringLiteral("simple");
}

std::optional<DecisionRule> parseDecisionRule(QStringView key)
{
    return parseByKey(key, {DecisionRule::Simple, DecisionRule::Guarded}, decisionRuleKey);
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
