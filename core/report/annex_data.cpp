// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/report/annex_data.h"

#include <cmath>

namespace brakelab::core {

namespace {

using K = AnnexFieldKind;

/// args[0] names the key from heavy_vehicle on; a session file prefixes "form." to it.
Error formatError(MessageCode message, QStringList args)
{
    return Error::coded(ErrorCode::Format, message, std::move(args));
}

bool given(const QJsonValue &v)
{
    if (v.isNull() || v.isUndefined())
        return false;
    if (v.isString())
        return !v.toString().trimmed().isEmpty();
    return true;
}

QJsonObject compact(const QJsonObject &o)
{
    QJsonObject out;
    for (auto it = o.begin(); it != o.end(); ++it)
        if (given(it.value()))
            out.insert(it.key(), it.value().isString() ? QJsonValue(it.value().toString().trimmed())
                                                       : it.value());
    return out;
}

Result<QJsonObject> checked(const QJsonObject &o, bool perAxle, const QString &where)
{
    QJsonObject out;
    for (auto it = o.begin(); it != o.end(); ++it) {
        const AnnexField *f = annexField(it.key(), perAxle);
        if (!f)
            return formatError(MessageCode::KeyUnknown, { where, it.key() });
        const QJsonValue v = it.value();
        if (!given(v))
            continue;
        const QString name = where + u'.' + it.key();
        switch (f->kind) {
        case K::Number:
            if (!v.isDouble() || !std::isfinite(v.toDouble()))
                return formatError(MessageCode::KeyNotNumber, { name });
            break;
        case K::YesNo:
            if (!v.isBool())
                return formatError(MessageCode::KeyNotBool, { name });
            break;
        case K::Text:
            if (!v.isString())
                return formatError(MessageCode::KeyNotText, { name });
            break;
        }
        out.insert(it.key(), v.isString() ? QJsonValue(v.toString().trimmed()) : v);
    }
    return out;
}

} // namespace

const std::vector<AnnexSection> &annexSections()
{
    // ISO 15037-2 (draft GB/T, 征求意见稿) Annex A Table A.1 "试验报告——一般数据" and Annex B
    // "试验条件" (5.1: roads, weather, tyres; 6.2.1: gear and driving mode).
    static const std::vector<AnnexSection> sections{
        {"vehicle", "车辆", "Vehicle", false, false,
         {{"manufacturer", "生产商", "Manufacturer", ""},
          {"model", "车型", "Model", ""},
          {"category", "车辆类别", "Category (M2, M3, N2, N3)", ""},
          {"units", "车辆单元数", "Number of vehicle units", "", K::Number},
          {"drive_type", "驱动类型", "Drive type", ""},
          {"steering_type", "转向 类型", "Steering type", ""},
          {"steering_ratio", "总转向比", "Overall steering ratio", "", K::Number}}},
        {"brakes", "制动系统", "Brake system", false, false,
         {{"brake_type", "制动", "Brakes", ""},
          {"brake_make", "生产商", "Make", ""},
          {"brake_kind", "类型", "Type", ""},
          {"brake_model", "型号", "Model", ""},
          {"abs", "ABS", "ABS", "", K::YesNo},
          {"abs_make", "ABS 生产商", "ABS make", ""},
          {"abs_kind", "ABS 类型", "ABS type", ""},
          {"abs_model", "ABS 型号", "ABS model", ""},
          {"abs_approval", "根据批准的类型", "Category according to type approval", ""},
          {"brake_performance", "制动性能（在静态试验载荷由滚筒式制动试验测得的）",
           "Braking performance (roller brake test at static test load)", ""},
          {"brake_force_ratio", "在静态试验载荷下轴的制动力与刹车踏板力或在连接头或第一轴的压力之比",
           "Axle braking force at static test load to pedal force or coupling pressure",
           "kN/daN"},
          {"brake_response", "制动执行器和各单元的反应时间", "Response time of the brake actuators",
           "s", K::Number}}},
        {"axle", "轴", "Axle", true, false,
         {{"suspension_type", "悬架类型", "Suspension type", ""},
          {"axle_type", "轴的类型", "Axle type", ""},
          {"axle_model", "型号", "Model", ""},
          {"rated_load_kg", "额定载荷", "Rated load", "kg", K::Number},
          {"anti_roll_bar", "稳定杆类型", "Anti-roll bar type", ""},
          {"wheels", "车轮数量", "Number of wheels", "", K::Number},
          {"track_m", "轮距", "Track", "m", K::Number},
          {"rim_size", "轮辋尺寸", "Rim size", ""},
          {"tyre_type", "轮胎 类型", "Tyre type", ""},
          {"tyre_make", "制作(翻新)", "Make (retreaded)", ""},
          {"tyre_date", "日期", "Date of manufacture", ""},
          {"tyre_size", "尺寸", "Size", ""},
          {"tyre_serial", "序列号", "Serial number", ""},
          {"damper_type", "减震器 类型", "Shock absorber type", ""},
          {"damper_id", "标识号", "Identification number", ""},
          {"damper_count", "数量", "Number of shock absorbers", "", K::Number},
          {"distance_m", "距离参考点的距离", "Distance from the reference point", "m", K::Number},
          {"kerb_left_kg", "整车整备质量 左轮", "Kerb mass, left wheel(s)", "kg", K::Number},
          {"kerb_right_kg", "整车整备质量 右轮", "Kerb mass, right wheel(s)", "kg", K::Number},
          {"test_left_kg", "测试条件下的车辆质量 左轮", "Test mass, left wheel(s)", "kg",
           K::Number},
          {"test_right_kg", "测试条件下的车辆质量 右轮", "Test mass, right wheel(s)", "kg",
           K::Number}}},
        {"dimensions", "车辆或单元尺寸", "Vehicle or unit dimensions", false, false,
         {{"rear_coupling_m", "后连接（距离参考点）", "Rear coupling from the reference point", "m",
           K::Number},
          {"front_coupling_m", "前连接（距离参考点）", "Front coupling from the reference point",
           "m", K::Number},
          {"overall_length_m", "总长度", "Overall length", "m", K::Number},
          {"overall_width_m", "总宽度", "Overall width", "m", K::Number},
          {"overall_height_m", "测试质量的总高度", "Overall height at test mass", "m", K::Number},
          {"front_coupling_height_m", "前连接距离地面的高度（在测试条件下）",
           "Height of the front coupling above ground (test condition)", "m", K::Number},
          {"rear_coupling_height_m", "后连接距离地面的高度（在测试条件下）",
           "Height of the rear coupling above ground (test condition)", "m", K::Number},
          {"coupling_front", "连接类型 前", "Coupling type, front", ""},
          {"coupling_rear", "连接类型 后", "Coupling type, rear", ""}}},
        {"loading", "车辆负荷状况", "Vehicle loading condition", false, false,
         {{"kerb_coupling_force_n", "车辆单元前连接的静态垂直力（整车整备质量）",
           "Static vertical force on the front coupling (kerb mass)", "N", K::Number},
          {"test_coupling_force_n", "车辆单元前连接的静态垂直力（测试条件下）",
           "Static vertical force on the front coupling (test mass)", "N", K::Number},
          {"cog_height_m", "重心相对于地面的高度", "Height of the centre of gravity above ground",
           "m", K::Number},
          {"yaw_inertia_kgm2", "横摆转动惯量", "Yaw moment of inertia", "kg·m²", K::Number},
          {"additional_load", "附加负载的描述", "Description of the additional load", ""},
          {"other", "其他数据（尤其是与悬架设定相关）", "Other data (suspension settings in particular)",
           ""}}},
        {"conditions", "试验条件", "Test conditions", false, true,
         {{"road_surface", "试验道路表面条件", "Road surface condition", ""},
          {"road_material", "道路材料", "Road surface material", ""},
          {"weather", "气候条件", "Weather", ""},
          {"gear", "换挡杆位置", "Gear lever position", ""},
          {"driving_mode", "驾驶模式", "Driving mode", ""}}},
        {"tyres", "轮胎", "Tyres", true, true,
         {{"tread_original_inner_mm", "原始花纹深度 内部", "Original tread depth, inner", "mm",
           K::Number},
          {"tread_original_outer_mm", "原始花纹深度 外部", "Original tread depth, outer", "mm",
           K::Number},
          {"tread_before_inner_mm", "测试之前胎面环纹深度 内部", "Tread depth before the test, inner",
           "mm", K::Number},
          {"tread_before_outer_mm", "测试之前胎面环纹深度 外部", "Tread depth before the test, outer",
           "mm", K::Number},
          {"tread_after_inner_mm", "测试之后胎面环纹深度 内部", "Tread depth after the test, inner",
           "mm", K::Number},
          {"tread_after_outer_mm", "测试之后胎面环纹深度 外部", "Tread depth after the test, outer",
           "mm", K::Number},
          {"pressure_cold_kpa", "轮胎充气压力 冷态", "Tyre pressure, cold", "kPa", K::Number},
          {"pressure_warm_kpa", "轮胎充气压力 热态，预热之后", "Tyre pressure, warm after warm-up",
           "kPa", K::Number},
          {"pressure_after_kpa", "轮胎充气压力 热态，测试之后", "Tyre pressure, warm after the test",
           "kPa", K::Number}}},
    };
    return sections;
}

const AnnexField *annexField(const QString &key, bool perAxle)
{
    for (const AnnexSection &s : annexSections())
        if (s.perAxle == perAxle)
            for (const AnnexField &f : s.fields)
                if (key == QLatin1String(f.key))
                    return &f;
    return nullptr;
}

bool AnnexData::isEmpty() const
{
    return !hasGeneralData() && !hasTestConditions();
}

namespace {
bool anyOf(const AnnexData &d, bool testConditions)
{
    for (const AnnexSection &s : annexSections()) {
        if (s.testConditions != testConditions)
            continue;
        for (const AnnexField &f : s.fields) {
            const QLatin1String key(f.key);
            if (!s.perAxle && given(d.values.value(key)))
                return true;
            if (s.perAxle)
                for (const QJsonValue &axle : d.axles)
                    if (given(axle.toObject().value(key)))
                        return true;
        }
    }
    return false;
}
} // namespace

bool AnnexData::hasGeneralData() const
{
    return anyOf(*this, false);
}

bool AnnexData::hasTestConditions() const
{
    return anyOf(*this, true);
}

QJsonObject AnnexData::toJson() const
{
    QJsonObject o = compact(values);
    QJsonArray a;
    for (const QJsonValue &axle : axles)
        a.append(compact(axle.toObject()));
    // Trailing empty axles carry nothing.
    while (!a.isEmpty() && a.last().toObject().isEmpty())
        a.removeLast();
    if (!a.isEmpty())
        o[QLatin1String("axles")] = a;
    return o;
}

Result<AnnexData> parseAnnexData(const QJsonValue &json)
{
    AnnexData d;
    if (json.isNull() || json.isUndefined())
        return d;
    if (!json.isObject())
        return formatError(MessageCode::KeyNotObject, { QStringLiteral("heavy_vehicle") });
    QJsonObject o = json.toObject();
    const QJsonValue axles = o.take(QLatin1String("axles"));
    Result<QJsonObject> v = checked(o, false, QStringLiteral("heavy_vehicle"));
    if (!v)
        return v.error();
    d.values = *v;
    if (!axles.isUndefined() && !axles.isNull()) {
        if (!axles.isArray())
            return formatError(MessageCode::KeyNotArray, { QStringLiteral("heavy_vehicle.axles") });
        const QJsonArray list = axles.toArray();
        if (list.size() > kMaxAnnexAxles)
            return formatError(MessageCode::KeyTooManyAxles,
                { QStringLiteral("heavy_vehicle.axles"), QString::number(kMaxAnnexAxles) });
        for (qsizetype i = 0; i < list.size(); ++i) {
            if (!list.at(i).isObject())
                return formatError(MessageCode::KeyNotObject,
                    { QStringLiteral("heavy_vehicle.axles[%1]").arg(i) });
            Result<QJsonObject> ax = checked(list.at(i).toObject(), true,
                                             QStringLiteral("heavy_vehicle.axles[%1]").arg(i));
            if (!ax)
                return ax.error();
            d.axles.append(*ax);
        }
    }
    return d;
}

QString annexValueText(const QJsonValue &v, const AnnexField &f, bool zh)
{
    if (!given(v))
        return {};
    switch (f.kind) {
    case AnnexFieldKind::Number:
        return QString::number(v.toDouble(), 'g', 10);
    case AnnexFieldKind::YesNo:
        return v.toBool() ? (zh ? QStringLiteral("是") : QStringLiteral("yes"))
                          : (zh ? QStringLiteral("否") : QStringLiteral("no"));
    case AnnexFieldKind::Text:
        break;
    }
    return v.toString();
}

} // namespace brakelab::core
