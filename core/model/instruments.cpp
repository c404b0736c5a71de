// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/model/instruments.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonParseError>

#include <cmath>

namespace brakelab::core {

namespace {

Error formatError(MessageCode message, QStringList args = {})
{
    return Error::coded(ErrorCode::Format, message, std::move(args));
}

constexpr const char *kRoleKeys[] = {"receiver", "pedal_switch", "force_meter", "base_station"};

QJsonValue dateJson(const QDate &d)
{
    return d.isValid() ? QJsonValue(d.toString(Qt::ISODate)) : QJsonValue();
}

/// A number converted back to the file's unit (km/h, ms) at 12 significant digits, so that a
/// register read and written again is byte-identical (0.1 km/h stays 0.1, not 0.10000000000000001).
double fileUnit(double v)
{
    return QString::number(v, 'g', 12).toDouble();
}

QJsonValue numberJson(double v)
{
    return std::isfinite(v) ? QJsonValue(fileUnit(v)) : QJsonValue();
}

/// Reads one key of an instrument object, checking its type. The reader keeps the first error.
class Reader
{
public:
    Reader(const QJsonObject &o, const QString &where) : m_o(o), m_where(where) {}

    std::optional<Error> error;

    QString text(const char *key)
    {
        const QJsonValue v = m_o.value(QLatin1String(key));
        if (v.isUndefined() || v.isNull())
            return {};
        if (!v.isString()) {
            fail(MessageCode::KeyNotText, {name(key)});
            return {};
        }
        const QString s = v.toString().trimmed();
        if (s.size() > kMaxInstrumentTextLength)
            fail(MessageCode::KeyTooLong, {name(key), QString::number(kMaxInstrumentTextLength)});
        return s;
    }
    QStringList list(const char *key)
    {
        const QJsonValue v = m_o.value(QLatin1String(key));
        if (v.isUndefined() || v.isNull())
            return {};
        if (!v.isArray()) {
            fail(MessageCode::KeyNotArray, {name(key)});
            return {};
        }
        QStringList out;
        const QJsonArray a = v.toArray();
        for (qsizetype i = 0; i < a.size(); ++i) {
            const QString item = name(key) + QStringLiteral("[%1]").arg(i);
            if (!a.at(i).isString()) {
                fail(MessageCode::KeyNotText, {item});
                return {};
            }
            const QString s = a.at(i).toString().trimmed();
            if (s.size() > 40)
                fail(MessageCode::KeyTooLong, {item, QStringLiteral("40")});
            if (!s.isEmpty() && !out.contains(s))
                out << s;
        }
        return out;
    }
    QDate date(const char *key)
    {
        const QString s = text(key);
        if (s.isEmpty())
            return {};
        const QDate d = QDate::fromString(s, Qt::ISODate);
        if (!d.isValid() || s.size() != 10)
            fail(MessageCode::KeyNotDate, {name(key)});
        return d;
    }
    /// A number >= 0 of the file, times `scale` (0 allowed: an MPE of 0 is "no error" as in
    /// BUDGET.json).
    double number(const QJsonObject &o, const char *key, const QString &prefix, double scale = 1.0)
    {
        const QJsonValue v = o.value(QLatin1String(key));
        if (v.isUndefined() || v.isNull())
            return kNaN;
        if (!v.isDouble() || !std::isfinite(v.toDouble()) || v.toDouble() < 0) {
            fail(MessageCode::KeyNotNumber, {prefix + QLatin1String(key)});
            return kNaN;
        }
        return v.toDouble() * scale;
    }
    double number(const char *key, double scale = 1.0)
    {
        return number(m_o, key, m_where + u'.', scale);
    }
    QString name(const char *key) const { return m_where + u'.' + QLatin1String(key); }
    void fail(MessageCode c, QStringList args)
    {
        if (!error)
            error = formatError(c, std::move(args));
    }

private:
    const QJsonObject &m_o;
    QString m_where;
};

} // namespace

QString instrumentRoleKey(InstrumentRole r)
{
    return QString::fromLatin1(kRoleKeys[int(r)]);
}

std::optional<InstrumentRole> instrumentRoleFromKey(const QString &key)
{
    for (int i = 0; i < 4; ++i)
        if (key == QLatin1String(kRoleKeys[i]))
            return InstrumentRole(i);
    return std::nullopt;
}

bool InstrumentMpe::isEmpty() const
{
    return !std::isfinite(timeS) && !std::isfinite(speedMps) && !std::isfinite(positionM)
        && !std::isfinite(headingDeg) && !std::isfinite(forceN);
}

bool InstrumentMpe::operator==(const InstrumentMpe &o) const
{
    const auto same = [](double a, double b) {
        return (std::isnan(a) && std::isnan(b)) || a == b;
    };
    return same(timeS, o.timeS) && same(speedMps, o.speedMps) && same(positionM, o.positionM)
        && same(headingDeg, o.headingDeg) && same(forceN, o.forceN);
}

QJsonObject Instrument::toJson() const
{
    QJsonObject o;
    o.insert(QStringLiteral("role"), instrumentRoleKey(role));
    const auto put = [&o](const char *key, const QJsonValue &v) {
        if (v.isUndefined() || v.isNull() || (v.isString() && v.toString().isEmpty())
            || (v.isArray() && v.toArray().isEmpty()))
            return;
        o.insert(QLatin1String(key), v);
    };
    put("vendor", vendor);
    put("model", model);
    put("serial", serial);
    put("firmware", firmware);
    put("constellations", QJsonArray::fromStringList(constellations));
    put("frequencies", QJsonArray::fromStringList(frequencies));
    put("certificate", certificate);
    put("laboratory", laboratory);
    put("calibrated", dateJson(calibrated));
    put("valid_until", dateJson(validUntil));
    if (!mpe.isEmpty()) {
        QJsonObject m;
        const auto putM = [&m](const char *key, double v) {
            if (std::isfinite(v))
                m.insert(QLatin1String(key), v);
        };
        putM("time_s", mpe.timeS);
        putM("speed_kmh", fileUnit(mpe.speedMps * 3.6));
        putM("position_m", mpe.positionM);
        putM("heading_deg", mpe.headingDeg);
        putM("force_n", mpe.forceN);
        o.insert(QStringLiteral("mpe"), m);
    }
    put("trigger_force_n", numberJson(triggerForceN));
    put("delay_ms", numberJson(delayS * 1000.0));
    put("notes", notes);
    put("retired", dateJson(retired));
    return o;
}

Result<Instrument> Instrument::fromJson(const QJsonValue &json, const QString &where)
{
    if (!json.isObject())
        return formatError(MessageCode::KeyNotObject, {where});
    const QJsonObject o = json.toObject();
    static const QStringList known = {
        QStringLiteral("role"), QStringLiteral("vendor"), QStringLiteral("model"),
        QStringLiteral("serial"), QStringLiteral("firmware"), QStringLiteral("constellations"),
        QStringLiteral("frequencies"), QStringLiteral("certificate"),
        QStringLiteral("laboratory"), QStringLiteral("calibrated"),
        QStringLiteral("valid_until"), QStringLiteral("mpe"), QStringLiteral("trigger_force_n"),
        QStringLiteral("delay_ms"), QStringLiteral("notes"), QStringLiteral("retired")};
    for (auto it = o.begin(); it != o.end(); ++it)
        if (!known.contains(it.key()))
            return formatError(MessageCode::KeyUnknown, {where, it.key()});
    Instrument i;
    Reader r(o, where);
    const QString role = r.text("role");
    if (r.error)
        return *r.error;
    if (role.isEmpty())
        return formatError(MessageCode::KeyMissing, {where, QStringLiteral("role")});
    const std::optional<InstrumentRole> parsedRole = instrumentRoleFromKey(role);
    if (!parsedRole)
        return formatError(MessageCode::KeyNotOneOf,
                           {r.name("role"), QStringLiteral("receiver"),
                            QStringLiteral("pedal_switch"), QStringLiteral("force_meter"),
                            QStringLiteral("base_station")});
    i.role = *parsedRole;
    i.vendor = r.text("vendor");
    i.model = r.text("model");
    i.serial = r.text("serial");
    i.firmware = r.text("firmware");
    i.constellations = r.list("constellations");
    i.frequencies = r.list("frequencies");
    i.certificate = r.text("certificate");
    i.laboratory = r.text("laboratory");
    i.calibrated = r.date("calibrated");
    i.validUntil = r.date("valid_until");
    i.triggerForceN = r.number("trigger_force_n");
    i.delayS = r.number("delay_ms", 1e-3);
    i.notes = r.text("notes");
    i.retired = r.date("retired");
    const QJsonValue mpe = o.value(QLatin1String("mpe"));
    if (!mpe.isUndefined() && !mpe.isNull()) {
        if (!mpe.isObject())
            return formatError(MessageCode::KeyNotObject, {r.name("mpe")});
        const QJsonObject m = mpe.toObject();
        static const QStringList mpeKeys = {QStringLiteral("time_s"), QStringLiteral("speed_kmh"),
                                            QStringLiteral("position_m"),
                                            QStringLiteral("heading_deg"),
                                            QStringLiteral("force_n")};
        for (auto it = m.begin(); it != m.end(); ++it)
            if (!mpeKeys.contains(it.key()))
                return formatError(MessageCode::KeyUnknown, {r.name("mpe"), it.key()});
        const QString p = r.name("mpe") + u'.';
        i.mpe.timeS = r.number(m, "time_s", p);
        i.mpe.speedMps = r.number(m, "speed_kmh", p, 1.0 / 3.6);
        i.mpe.positionM = r.number(m, "position_m", p);
        i.mpe.headingDeg = r.number(m, "heading_deg", p);
        i.mpe.forceN = r.number(m, "force_n", p);
    }
    if (r.error)
        return *r.error;
    if (i.serial.isEmpty())
        return formatError(MessageCode::KeyMissing, {where, QStringLiteral("serial")});
    return i;
}

Result<InstrumentRegister> InstrumentRegister::fromJson(const QByteArray &json)
{
    QJsonParseError pe;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &pe);
    if (pe.error != QJsonParseError::NoError) {
        Error e = formatError(MessageCode::RegisterNotJson, {pe.errorString()});
        e.offset = pe.offset;
        return e;
    }
    if (!doc.isObject() || !doc.object().value(QLatin1String("instruments")).isArray())
        return formatError(MessageCode::RegisterNoList);
    const QJsonObject top = doc.object();
    for (auto it = top.begin(); it != top.end(); ++it)
        if (it.key() != QLatin1String("instruments"))
            return formatError(MessageCode::KeyUnknown, {QStringLiteral("register"), it.key()});
    const QJsonArray list = top.value(QLatin1String("instruments")).toArray();
    if (list.size() > kMaxInstruments)
        return formatError(MessageCode::RegisterTooMany, {QString::number(kMaxInstruments)});
    InstrumentRegister reg;
    for (qsizetype k = 0; k < list.size(); ++k) {
        Result<Instrument> i = Instrument::fromJson(list.at(k),
                                                    QStringLiteral("instruments[%1]").arg(k));
        if (!i)
            return i.error();
        if (!i->retired.isValid() && reg.inService(i->serial))
            return formatError(MessageCode::RegisterDuplicateSerial, {i->serial});
        reg.instruments.push_back(std::move(*i));
    }
    return reg;
}

QJsonObject InstrumentRegister::toJson() const
{
    QJsonArray list;
    for (const Instrument &i : instruments)
        list.append(i.toJson());
    return QJsonObject{{QStringLiteral("instruments"), list}};
}

QByteArray InstrumentRegister::toJsonBytes() const
{
    return QJsonDocument(toJson()).toJson(QJsonDocument::Indented);
}

const Instrument *InstrumentRegister::inService(const QString &serial) const
{
    for (const Instrument &i : instruments)
        if (!i.retired.isValid() && i.serial == serial)
            return &i;
    return nullptr;
}

std::vector<const Instrument *> InstrumentRegister::inService(InstrumentRole role) const
{
    std::vector<const Instrument *> out;
    for (const Instrument &i : instruments)
        if (!i.retired.isValid() && i.role == role)
            out.push_back(&i);
    return out;
}

QString calibrationStatusKey(CalibrationStatus s)
{
    switch (s) {
    case CalibrationStatus::Valid: return QStringLiteral("valid");
    case CalibrationStatus::ExpiresSoon: return QStringLiteral("expires_soon");
    case CalibrationStatus::Expired: return QStringLiteral("expired");
    case CalibrationStatus::NoCertificate: break;
    }
    return QStringLiteral("no_certificate");
}

CalibrationStatus calibrationStatus(const Instrument &i, const QDate &onDate)
{
    if (i.certificate.isEmpty() || !i.validUntil.isValid())
        return CalibrationStatus::NoCertificate;
    if (!onDate.isValid())
        return CalibrationStatus::Valid; // judged by the caller, who knows no date
    // A certificate issued after the test date was no certificate on it.
    if (i.calibrated.isValid() && onDate < i.calibrated)
        return CalibrationStatus::NoCertificate;
    if (onDate > i.validUntil)
        return CalibrationStatus::Expired;
    if (onDate.daysTo(i.validUntil) <= kExpiresSoonDays)
        return CalibrationStatus::ExpiresSoon;
    return CalibrationStatus::Valid;
}

std::vector<Instrument> RunInstruments::all() const
{
    std::vector<Instrument> out;
    for (const std::optional<Instrument> *i : {&receiver, &pedalDevice, &baseStation})
        if (*i)
            out.push_back(**i);
    return out;
}

RunInstruments resolveRunInstruments(const InstrumentRegister &reg,
                                     const ReceiverIdentity &recorded,
                                     const QString &receiverSerial, const QString &pedalSerial,
                                     const QDate &testDate)
{
    RunInstruments ri;
    ri.registerGiven = true;
    ri.testDate = testDate;
    const auto byRole = [&reg](const QString &serial, auto accept) -> const Instrument * {
        const Instrument *i = reg.inService(serial);
        return i && accept(*i) ? i : nullptr;
    };
    const auto isReceiver = [](const Instrument &i) { return i.role == InstrumentRole::Receiver; };
    const auto isPedal = [](const Instrument &i) { return i.isPedalDevice(); };
    // The receiver: the log's serial, else the option's, else the only one in service.
    const Instrument *rx = nullptr;
    if (!recorded.serial.isEmpty())
        rx = byRole(recorded.serial, isReceiver);
    if (!rx && !receiverSerial.isEmpty()) {
        rx = byRole(receiverSerial, isReceiver);
        if (!rx)
            ri.unknownReceiverSerial = receiverSerial;
    } else if (!rx && !recorded.serial.isEmpty()) {
        ri.unknownReceiverSerial = recorded.serial;
    }
    if (!rx && ri.unknownReceiverSerial.isEmpty()) {
        const std::vector<const Instrument *> all = reg.inService(InstrumentRole::Receiver);
        if (all.size() == 1)
            rx = all.front();
    }
    if (rx)
        ri.receiver = *rx;
    // The pedal device: the option's serial, else the only one in service.
    if (!pedalSerial.isEmpty()) {
        if (const Instrument *p = byRole(pedalSerial, isPedal))
            ri.pedalDevice = *p;
        else
            ri.unknownPedalSerial = pedalSerial;
    } else {
        std::vector<const Instrument *> pedals = reg.inService(InstrumentRole::PedalSwitch);
        for (const Instrument *f : reg.inService(InstrumentRole::ForceMeter))
            pedals.push_back(f);
        if (pedals.size() == 1)
            ri.pedalDevice = *pedals.front();
    }
    const std::vector<const Instrument *> bases = reg.inService(InstrumentRole::BaseStation);
    if (bases.size() == 1)
        ri.baseStation = *bases.front();
    return ri;
}

// ---- Preparation ------------------------------------------------------------------------------

QString preparationAnswerKey(PreparationAnswer a)
{
    switch (a) {
    case PreparationAnswer::Yes: return QStringLiteral("yes");
    case PreparationAnswer::No: return QStringLiteral("no");
    case PreparationAnswer::NotApplicable: return QStringLiteral("na");
    case PreparationAnswer::Unanswered: break;
    }
    return {};
}

const std::vector<PreparationItem> &preparationItems()
{
    // GB/T 44415-2024 5.2.1, 5.2.3, 6.1.1-6.1.5, 6.2.1, 6.2.2, 6.2.4, 6.2.5, 6.3.1, 6.3.3. 6.2.3
    // (antenna at the centre) and 6.2.6 (RTK fixed) are measured: the lever arm and the check
    // rtk_fixed say them.
    static const std::vector<PreparationItem> items = {
        {"road_surface", "5.2.1",
         "Test road level, clean, dry and uniform concrete or asphalt with good adhesion",
         "试验道路平整、清洁、干燥，为附着性能良好的均质混凝土或沥青路面", false},
        {"open_site", "5.2.3", "Test road in open ground without strong electromagnetic interference",
         "试验道路处于开阔地带，附近无强电磁干扰", false},
        {"tyres", "6.1.1",
         "Tyres of one axle alike, pressure normal, wheel and half-shaft bolts complete and tight, "
         "no cuts or defects",
         "同轴轮胎型号规格相同、花纹深度基本一致、胎压正常，螺栓齐全紧固，无破裂割伤等缺陷", false},
        {"air_reservoir", "6.1.2", "Air brakes: reservoir pressure as GB 7258-2017 7.8.1 requires",
         "气压制动车辆贮气筒压力符合 GB 7258—2017 中 7.8.1 的要求", true},
        {"vacuum_assist", "6.1.3", "Vacuum servo: vacuum sufficient when braking starts",
         "真空助力伺服系统开始制动时真空度充足", true},
        {"steering_gears_brakes", "6.1.4",
         "Steering free, gear changes normal, no wheel binding, brake pedal acts normally",
         "转向盘转动灵活，换挡正常，无车轮卡滞、抱死，制动踏板动作正常、响应迅速", false},
        {"pedal_device_fitted", "6.1.5, 6.2.5",
         "Pedal switch or pedal force meter fitted on the brake pedal (force meter if the pedal "
         "is stiff)",
         "踏板触发开关或踏板作用力计已安装在制动踏板上（踏板偏硬时用作用力计）", false},
        {"base_station_site", "6.2.1",
         "Local base station: antenna in open, high, firm ground without reflectors or "
         "interference",
         "本地基准站天线架设在空旷、地势较高、无反射物、地面稳固、远离电磁干扰的位置", true},
        {"base_station_warm", "6.2.2",
         "Local base station: switched on and warmed up, its own position precise",
         "本地基准站已开机预热，已获取自身精确位置", true},
        {"antennas_clear_rigid", "6.2.4",
         "Main and heading antennas unobstructed and without movement against the body",
         "主天线和定向天线位于开阔无遮挡位置，与车身无相对位移", false},
        {"regeneration_mode", "6.3.1",
         "Lowest energy-recovery mode; standard drive mode of an automatic",
         "选择最低能量回收模式；自动变速器车辆选择标准驾驶模式", true},
        {"coast_gear", "6.3.3", "Coasted in neutral (manual) or in D (other transmissions)",
         "手动变速器空挡滑行，其他类型车辆 D 挡滑行", false},
    };
    return items;
}

const PreparationItem *preparationItem(const QString &id)
{
    for (const PreparationItem &i : preparationItems())
        if (id == QLatin1String(i.id))
            return &i;
    return nullptr;
}

PreparationAnswer PreparationRecord::answer(const QString &id) const
{
    const auto it = answers.find(id);
    return it == answers.end() ? PreparationAnswer::Unanswered : it->second;
}

QJsonObject PreparationRecord::toJson() const
{
    QJsonObject o;
    for (const PreparationItem &item : preparationItems()) {
        const QString id = QString::fromLatin1(item.id);
        const PreparationAnswer a = answer(id);
        const auto n = notes.find(id);
        const QString note = n == notes.end() ? QString() : n->second;
        if (a == PreparationAnswer::Unanswered && note.isEmpty())
            continue;
        if (note.isEmpty())
            o.insert(id, preparationAnswerKey(a));
        else
            o.insert(id, QJsonObject{{QStringLiteral("answer"), preparationAnswerKey(a)},
                                     {QStringLiteral("note"), note}});
    }
    return o;
}

Result<PreparationRecord> PreparationRecord::fromJson(const QJsonValue &json)
{
    PreparationRecord p;
    if (json.isUndefined() || json.isNull())
        return p;
    const QString where = QStringLiteral("preparation");
    if (!json.isObject())
        return formatError(MessageCode::KeyNotObject, {where});
    const QJsonObject o = json.toObject();
    const auto parseAnswer = [](const QJsonValue &v, const QString &key)
        -> Result<PreparationAnswer> {
        if (v.isUndefined() || v.isNull() || (v.isString() && v.toString().isEmpty()))
            return PreparationAnswer::Unanswered;
        const QString s = v.toString();
        if (v.isString() && s == QLatin1String("yes"))
            return PreparationAnswer::Yes;
        if (v.isString() && s == QLatin1String("no"))
            return PreparationAnswer::No;
        if (v.isString() && s == QLatin1String("na"))
            return PreparationAnswer::NotApplicable;
        return formatError(MessageCode::KeyNotOneOf, {key, QStringLiteral("yes"),
                                                      QStringLiteral("no"), QStringLiteral("na")});
    };
    for (auto it = o.begin(); it != o.end(); ++it) {
        if (!preparationItem(it.key()))
            return formatError(MessageCode::KeyUnknown, {where, it.key()});
        const QString key = where + u'.' + it.key();
        QJsonValue answer = it.value();
        if (answer.isObject()) {
            const QJsonObject a = answer.toObject();
            for (auto k = a.begin(); k != a.end(); ++k)
                if (k.key() != QLatin1String("answer") && k.key() != QLatin1String("note"))
                    return formatError(MessageCode::KeyUnknown, {key, k.key()});
            const QJsonValue note = a.value(QLatin1String("note"));
            if (!note.isUndefined() && !note.isNull()) {
                if (!note.isString())
                    return formatError(MessageCode::KeyNotText, {key + QStringLiteral(".note")});
                const QString text = note.toString().trimmed();
                if (text.size() > kMaxInstrumentTextLength)
                    return formatError(MessageCode::KeyTooLong,
                                       {key + QStringLiteral(".note"),
                                        QString::number(kMaxInstrumentTextLength)});
                if (!text.isEmpty())
                    p.notes[it.key()] = text;
            }
            answer = a.value(QLatin1String("answer"));
        }
        Result<PreparationAnswer> parsed = parseAnswer(answer, answer.isObject() ? key : key);
        if (!parsed)
            return parsed.error();
        if (*parsed == PreparationAnswer::NotApplicable
            && !preparationItem(it.key())->mayBeNotApplicable)
            return formatError(MessageCode::KeyNotOneOf,
                               {key, QStringLiteral("yes"), QStringLiteral("no")});
        if (*parsed != PreparationAnswer::Unanswered)
            p.answers[it.key()] = *parsed;
    }
    return p;
}

} // namespace brakelab::core
