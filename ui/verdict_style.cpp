// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/verdict_style.h"

#include <QPainter>

namespace brakelab::ui {

QString VerdictStyle::key(const core::BrakeRunResult &r)
{
    if (!r.valid)
        return QStringLiteral("invalid");
    switch (r.overall) {
    case core::CheckStatus::Pass:
        return QStringLiteral("pass");
    case core::CheckStatus::Fail:
        return QStringLiteral("fail");
    case core::CheckStatus::ConditionalPass:
        return QStringLiteral("conditional_pass");
    case core::CheckStatus::ConditionalFail:
        return QStringLiteral("conditional_fail");
    case core::CheckStatus::NotEvaluable:
    case core::CheckStatus::Deviation: // a check's status, never a run's
    case core::CheckStatus::NotRecorded:
        break;
    }
    return QStringLiteral("not_judged");
}

QColor VerdictStyle::color(const QString &key)
{
    if (key == QLatin1String("pass"))
        return QColor(0x2e, 0x9d, 0x4a);
    if (key == QLatin1String("fail"))
        return QColor(0xd6, 0x27, 0x28);
    if (key == QLatin1String("invalid"))
        return QColor(0xe6, 0x9b, 0x00);
    // Amber: within (or beyond) the limit, but not by the guard band.
    if (key == QLatin1String("conditional_pass"))
        return QColor(0x8a, 0x6d, 0x00);
    if (key == QLatin1String("conditional_fail"))
        return QColor(0xb3, 0x4d, 0x00);
    return QColor(0x88, 0x88, 0x88);
}

QColor VerdictStyle::voidColor()
{
    return QColor(0xbb, 0xbb, 0xbb);
}

QPixmap VerdictStyle::badge(const QColor &c)
{
    QPixmap pm(14, 14);
    pm.fill(Qt::transparent);
    QPainter p(&pm);
    p.setRenderHint(QPainter::Antialiasing);
    p.setBrush(c);
    p.setPen(c.darker(130));
    p.drawEllipse(QRectF(1.5, 1.5, 11, 11));
    return pm;
}

} // namespace brakelab::ui
