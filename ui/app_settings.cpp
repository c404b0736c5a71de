// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/app_settings.h"

#include "core/analysis/evaluation_options.h"
#include "core/formats/log_reader.h"
#include "core/formats/receiver_profile.h"

#include <QJsonDocument>
#include <QSettings>

namespace brakelab::ui {

namespace {
const QString kLanguage = QStringLiteral("ui/language");
const QString kPreset = QStringLiteral("evaluation/default_preset");
const QString kFilter = QStringLiteral("evaluation/filter");
const QString kSpeedUnit = QStringLiteral("display/speed_unit");
const QString kBase = QStringLiteral("evaluation/base_station");
const QString kEmbed = QStringLiteral("session/embed_limit_mb");
const QString kRecent = QStringLiteral("files/recent");
const QString kArchive = QStringLiteral("archive/location"); // archive::ArchiveLocation::settingsKey()
const QString kUMethod = QStringLiteral("uncertainty/method");
const QString kURule = QStringLiteral("uncertainty/decision_rule");
const QString kUTrials = QStringLiteral("uncertainty/trials");
const QString kUBudget = QStringLiteral("uncertainty/budget"); // BUDGET.json's form
const QString kArchiveServer = QStringLiteral("archive/server"); // ArchiveLocation::serverSettingsKey()
const QString kArchiveKey = QStringLiteral("archive/key"); // ArchiveLocation::keySettingsKey()
const QString kReceiverProfiles = QStringLiteral("receivers/profiles"); // the JSON texts
const QString kInstruments = QStringLiteral("instruments/register"); // the register file's JSON
const QString kInstrumentsPending = QStringLiteral("instruments/pending"); // not yet in the archive
} // namespace

AppSettings AppSettings::load()
{
    QSettings s;
    AppSettings a;
    a.language = s.value(kLanguage, a.language).toString();
    a.defaultPreset = s.value(kPreset, a.defaultPreset).toString();
    // A value the program cannot read (edited by hand) falls back to the default.
    a.filter = core::parseFilterMode(s.value(kFilter).toString()).value_or(a.filter);
    a.speedUnit = s.value(kSpeedUnit).toString() == QLatin1String("m/s") ? SpeedUnit::Mps
                                                                         : SpeedUnit::Kmh;
    a.base = core::formats::parseGeodeticOrigin(s.value(kBase).toString());
    a.embedLimitMb = std::clamp(s.value(kEmbed, a.embedLimitMb).toInt(), 0, 4096);
    a.recentFiles = s.value(kRecent).toStringList();
    a.archiveLocation = s.value(kArchive).toString();
    core::UncertaintyOptions &u = a.uncertainty;
    u.method = core::parseUncertaintyMethod(s.value(kUMethod).toString()).value_or(u.method);
    u.rule = core::parseDecisionRule(s.value(kURule).toString()).value_or(u.rule);
    // A stored number outside the bounds (an edited settings file) is the adaptive procedure.
    u.trials = s.value(kUTrials, 0).toLongLong();
    if (!core::validMonteCarloTrials(u.trials))
        u.trials = 0;
    // A budget the program cannot read (edited by hand) falls back to Table 1.
    if (auto b = core::UncertaintyBudget::fromJson(s.value(kUBudget).toByteArray()); b)
        u.budget = *b;
    a.archiveServer = s.value(kArchiveServer).toString();
    a.archiveKey = s.value(kArchiveKey).toString();
    a.receiverProfiles = s.value(kReceiverProfiles).toStringList();
    a.instrumentRegister = s.value(kInstruments).toByteArray();
    a.instrumentsPending = s.value(kInstrumentsPending, false).toBool();
    return a;
}

void AppSettings::save() const
{
    QSettings s;
    s.setValue(kLanguage, language);
    s.setValue(kPreset, defaultPreset);
    s.setValue(kFilter, core::filterModeKey(filter));
    s.setValue(kSpeedUnit, speedUnit == SpeedUnit::Mps ? QStringLiteral("m/s")
                                                       : QStringLiteral("km/h"));
    s.setValue(kBase, base ? QStringLiteral("%1,%2,%3")
                                 .arg(base->latDeg, 0, 'f', 9)
                                 .arg(base->lonDeg, 0, 'f', 9)
                                 .arg(base->heightM, 0, 'f', 4)
                           : QString());
    s.setValue(kEmbed, embedLimitMb);
    s.setValue(kRecent, recentFiles);
    s.setValue(kArchive, archiveLocation);
    s.setValue(kUMethod, core::uncertaintyMethodKey(uncertainty.method));
    s.setValue(kURule, core::decisionRuleKey(uncertainty.rule));
    s.setValue(kUTrials, uncertainty.trials);
    s.setValue(kUBudget, QJsonDocument(uncertainty.budget.toJson()).toJson(QJsonDocument::Compact));
    s.setValue(kArchiveServer, archiveServer);
    s.setValue(kArchiveKey, archiveKey);
    s.setValue(kReceiverProfiles, receiverProfiles);
    s.setValue(kInstruments, instrumentRegister);
    s.setValue(kInstrumentsPending, instrumentsPending);
}

std::shared_ptr<const core::formats::ReceiverProfile> AppSettings::receiverProfile() const
{
    std::vector<core::formats::ReceiverProfile> list;
    for (const QString &json : receiverProfiles)
        if (auto p = core::formats::parseReceiverProfile(json.toUtf8()))
            list.push_back(std::move(p).value());
    return core::formats::combineProfiles(list);
}

std::optional<core::InstrumentRegister> AppSettings::instruments() const
{
    if (instrumentRegister.trimmed().isEmpty())
        return std::nullopt;
    core::Result<core::InstrumentRegister> reg = core::InstrumentRegister::fromJson(instrumentRegister);
    if (!reg || reg->isEmpty())
        return std::nullopt;
    return std::move(reg).value();
}

QStringList AppSettings::addRecent(const QString &path)
{
    QSettings s;
    QStringList list = s.value(kRecent).toStringList();
    list.removeAll(path);
    list.prepend(path);
    while (list.size() > kMaxRecent)
        list.removeLast();
    s.setValue(kRecent, list);
    return list;
}

} // namespace brakelab::ui
