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

namespace {
QString withEngine(const QString &firmware, const QString &engine)
{
    if (engine.isEmpty())
        return firmware;
    if (firmware.isEmpty())
        return QStringLiteral("GNSS %1").arg(engine);
    return QStringLiteral("%1 / GNSS %2").arg(firmware, engine);
}
} // namespace

ReceiverIdentity identityFromVboComments(const QStringList &comments)
{
    ReceiverIdentity id;
    QString firmware, engine;
    bool inGnss = false;
    for (const QString &line : comments) {
        const QString t = line.trimmed();
        if (t.startsWith(QLatin1Char('<'))) { // "<Unit Info>", "<GNSS>", "<SYNC>"
            inGnss = t.compare(QLatin1String("<GNSS>"), Qt::CaseInsensitive) == 0;
            continue;
        }
        if (t.contains(QLatin1String("Racelogic"), Qt::CaseInsensitive) && t.size() <= 20)
            id.vendor = QStringLiteral("Racelogic"); // "Racelogic", "(c) Racelogic"
        const qsizetype colon = t.indexOf(QLatin1Char(':'));
        if (colon <= 0)
            continue;
        const QString label = t.left(colon).trimmed().toLower();
        const QString value = t.mid(colon + 1).trimmed();
        if (value.isEmpty())
            continue;
        if (label == QLatin1String("type") && id.model.isEmpty()) {
            id.model = value;
        } else if ((label == QLatin1String("serial") || label == QLatin1String("serial number"))
                   && id.serial.isEmpty()) {
            if (value.count(QLatin1Char('#')) != value.size())
                id.serial = value;
        } else if (label == QLatin1String("firmware") && firmware.isEmpty()) {
            firmware = value.section(QLatin1Char(' '), 0, 0);
        } else if (inGnss && label == QLatin1String("engine") && engine.isEmpty()) {
            // "uBlox fw:4.040 hw:190000.000 protocol:32.010 ...": the maker and its firmware
            const qsizetype hw = value.indexOf(QLatin1String(" hw:"));
            engine = (hw > 0 ? value.left(hw) : value).trimmed();
        }
    }
    id.firmware = withEngine(firmware, engine);
    if (id.vendor.isEmpty() && !id.isEmpty())
        id.vendor = QStringLiteral("Racelogic"); // a VBOX's own header lines
    return id;
}

ReceiverIdentity identityFromVbbHeader(const QString &unitType, const QString &serialNumber,
                                       const QList<QPair<QString, QString>> &versions)
{
    ReceiverIdentity id;
    id.vendor = QStringLiteral("Racelogic");
    if (!unitType.trimmed().isEmpty())
        id.model = QStringLiteral("VBOX %1").arg(unitType.trimmed()); // a name in every language
    id.serial = serialNumber.trimmed();
    QString firmware, engine;
    for (const auto &[name, value] : versions) {
        if (name == QLatin1String("PPC Version") && firmware.isEmpty())
            firmware = value.trimmed();
        else if (name == QLatin1String("GNSS Version") && engine.isEmpty())
            engine = value.trimmed();
    }
    id.firmware = withEngine(firmware, engine);
    return id;
}

} // namespace brakelab::core::formats::vbox
