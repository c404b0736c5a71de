// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/formats/vbox_common.h"

#include <cmath>

namespace brakelab::core::formats::vbox {

std::optional<int> fixOfSolutionType(double sol)
{
    if (!std::isfinite(sol) || std::fabs(sol) >= 1e6) // a solution type, not any number
        return std::nullopt;
    switch (int(sol)) {
    case 0: return fix::kNone;
    case 1: return fix::kAutonomous;
    case 2: return fix::kDifferential;
    case 3: return fix::kRtkFloat;
    case 4: return fix::kRtkFixed;
    case 5: return fix::kManual;
    case 6: return fix::kDeadReckoning;
    default: return fix::kAutonomous;
    }
}

EventTime eventTime(double sampleTimeS, double eventS)
{
    EventTime t;
    t.timeS = sampleTimeS;
    if (!std::isfinite(eventS) || eventS == 0.0) { // VBOX writes 0 without a capture
        t.why = MessageCode::WarnVboxNoEventTime;
    } else if (eventS <= 0.0 || eventS > kMaxEventTimeS) {
        t.why = MessageCode::WarnVboxEventTimeUnfit;
        t.args = {QString::number(eventS, 'g', 6), argNumber(kMaxEventTimeS)};
    } else {
        t.timeS = sampleTimeS - eventS;
        t.fits = true;
    }
    return t;
}

} // namespace brakelab::core::formats::vbox
