// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/analysis/run_result.h"

#include <QColor>
#include <QPixmap>
#include <QString>

namespace brakelab::ui {

/// How a verdict looks wherever a list shows one, the session's runs and the archive's tests: one
/// key, one colour and one round badge for each verdict, so that an amber conditional verdict of
/// the guarded decision rule (ILAC-G8:09/2019 4.2.2) reads the same in both.
class VerdictStyle
{
public:
    /// A run's verdict key: "invalid" (a validity check or test condition failed), "pass",
    /// "fail", "conditional_pass", "conditional_fail", else "not_judged".
    static QString key(const core::BrakeRunResult &r);
    /// The colour of a verdict key; a key not listed in key() (not judged) is grey.
    static QColor color(const QString &key);
    /// The colour of a void test's badge (the archive).
    static QColor voidColor();
    /// A 14-pixel round badge of colour `c` on a transparent ground, its rim a shade darker.
    static QPixmap badge(const QColor &c);
    static QPixmap badge(const QString &key) { return badge(color(key)); }
};

} // namespace brakelab::ui
