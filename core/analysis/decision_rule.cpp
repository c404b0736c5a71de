// SPDX-License-Identifier: GPL-3.0-or-later
// The decision rule of every verdict (ILAC-G8:09/2019 4.2, CNAS-GL015; docs/uncertainty.md U9):
// the probability of conformance beside each verdict, and with the guard band w = U the
// non-binary statements conditional pass / conditional fail (ISO/IEC 17025 7.8.6).
#include "core/analysis/uncertainty_internal.h"

#include "core/analysis/run_result.h"

#include <cmath>

namespace brakelab::core {

namespace uncertainty_internal {

Limits limitsOf(const BrakeRunResult &r)
{
    Limits l;
    for (const VerdictResult &v : r.verdicts) {
        if (v.id == QLatin1String("distance"))
            l.distance = v.limit;
        else if (v.id == QLatin1String("mfdd"))
            l.mfdd = v.limit;
        else if (v.id == QLatin1String("coordination_time"))
            l.tr = v.limit;
    }
    return l;
}

} // namespace uncertainty_internal

namespace {

/// The coverage interval of the figure a verdict judges.
void verdictInterval(const RunUncertainty &un, const QString &id, double &low, double &high)
{
    UncertainFigure f = UncertainFigure::CorrectedDistance;
    if (id == QLatin1String("mfdd"))
        f = UncertainFigure::Mfdd;
    else if (id == QLatin1String("lane"))
        f = UncertainFigure::LaneDeparture;
    else if (id == QLatin1String("coordination_time"))
        f = UncertainFigure::CoordinationTime;
    const FigureUncertainty &fu = un.figures[std::size_t(f)];
    low = fu.low;
    high = fu.high;
}

/// Every verdict's rule and probability of conformance. Where the distance is not judged
/// (S_norm at another speed than the limit's), braking is the MFDD's alone, and so is its
/// probability of conformance.
void setConformance(BrakeRunResult &r, DecisionRule rule)
{
    const RunUncertainty &un = r.uncertainty;
    double pMfdd = kNaN;
    bool distanceNotJudged = false;
    for (VerdictResult &v : r.verdicts) {
        v.rule = rule;
        v.conformanceProbability = kNaN;
        for (const auto &[id, p] : un.conformance)
            if (id == v.id)
                v.conformanceProbability = p;
        if (v.id == QLatin1String("mfdd"))
            pMfdd = v.conformanceProbability;
        if (v.id == QLatin1String("distance") && v.status == CheckStatus::NotEvaluable
            && v.reason.code == NoteCode::DistanceLimitAtOtherSpeed)
            distanceNotJudged = true;
    }
    if (!distanceNotJudged)
        return;
    for (VerdictResult &v : r.verdicts) {
        if (v.id == QLatin1String("distance"))
            v.conformanceProbability = kNaN;
        else if (v.id == QLatin1String("braking"))
            v.conformanceProbability = pMfdd;
    }
}

/// Guard band w = U: pass when the whole interval conforms, fail when none of it does,
/// otherwise conditional (ILAC-G8 4.2.2, non-binary statement). Braking is judged after.
void applyGuardBand(BrakeRunResult &r)
{
    for (VerdictResult &v : r.verdicts) {
        if (v.id == QLatin1String("braking") || v.status == CheckStatus::NotEvaluable)
            continue;
        double low = kNaN, high = kNaN;
        verdictInterval(r.uncertainty, v.id, low, high);
        if (!std::isfinite(low) || !std::isfinite(high))
            continue;
        const bool upper = v.id != QLatin1String("mfdd");
        const bool inside = upper ? high <= v.limit : low >= v.limit;
        const bool outside = upper ? low > v.limit : high < v.limit;
        const bool measuredOk = v.status == CheckStatus::Pass;
        v.status = inside ? CheckStatus::Pass
            : outside     ? CheckStatus::Fail
            : measuredOk  ? CheckStatus::ConditionalPass
                          : CheckStatus::ConditionalFail;
    }
}

/// Braking: the distance or the MFDD (GB 7258 7.10.2): the better of the two statements.
void judgeBrakingAsTheBetter(BrakeRunResult &r)
{
    VerdictResult *braking = nullptr, *dist = nullptr, *mfdd = nullptr;
    for (VerdictResult &v : r.verdicts) {
        if (v.id == QLatin1String("braking"))
            braking = &v;
        else if (v.id == QLatin1String("distance"))
            dist = &v;
        else if (v.id == QLatin1String("mfdd"))
            mfdd = &v;
    }
    if (!(braking && dist && mfdd))
        return;
    auto rank = [](CheckStatus s) {
        switch (s) {
        case CheckStatus::Pass: return 4;
        case CheckStatus::ConditionalPass: return 3;
        case CheckStatus::ConditionalFail: return 2;
        case CheckStatus::Fail: return 1;
        case CheckStatus::NotEvaluable:
        case CheckStatus::Deviation:
        case CheckStatus::NotRecorded: break;
        }
        return 0;
    };
    braking->status = rank(dist->status) >= rank(mfdd->status) ? dist->status : mfdd->status;
}

/// The overall verdict: any fail fails; otherwise any conditional statement makes it
/// conditional, never a plain pass.
void judgeOverall(BrakeRunResult &r)
{
    if (!r.valid || r.verdicts.empty())
        return;
    bool anyFail = false, anyCondFail = false, anyCond = false, anyNone = false;
    for (const VerdictResult &v : r.verdicts) {
        if (v.id == QLatin1String("distance") || v.id == QLatin1String("mfdd"))
            continue;
        anyFail = anyFail || v.status == CheckStatus::Fail;
        anyCondFail = anyCondFail || v.status == CheckStatus::ConditionalFail;
        anyCond = anyCond || v.status == CheckStatus::ConditionalPass;
        anyNone = anyNone || v.status == CheckStatus::NotEvaluable;
    }
    r.overall = anyFail ? CheckStatus::Fail
        : anyCondFail   ? CheckStatus::ConditionalFail
        : anyNone       ? CheckStatus::NotEvaluable
        : anyCond       ? CheckStatus::ConditionalPass
                        : CheckStatus::Pass;
}

} // namespace

void applyDecisionRule(BrakeRunResult &r, DecisionRule rule)
{
    setConformance(r, rule);
    if (rule != DecisionRule::Guarded || r.uncertainty.method == UncertaintyMethod::None)
        return;
    applyGuardBand(r);
    judgeBrakingAsTheBetter(r);
    judgeOverall(r);
}

} // namespace brakelab::core
