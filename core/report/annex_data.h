// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The heavy-vehicle report data of the ISO 15037-2 draft (GB/T 重型汽车操纵稳定性试验通用条件):
// Annex A Table A.1 "general data" (vehicle, brake system and ABS, drive, axles with suspension,
// tyres, track and rated load, wheel loads at kerb and test mass, couplings, centre of gravity,
// dimensions) and Annex B "test conditions" (road surface and material, weather, tyre pressures,
// tread depths). An optional part of the inspection data: the schema is data (annexSections()),
// so that the form, META.json, the session file and the printed record read one table. Labels
// follow the draft's Chinese wording.

#include "core/result.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QString>

#include <vector>

namespace brakelab::core {

enum class AnnexFieldKind { Text, Number, YesNo };

/// One field: its key (in META.json and the session file), its labels and its unit.
struct AnnexField {
    const char *key;
    const char *labelZh; ///< the draft's wording
    const char *labelEn;
    const char *unit;    ///< as printed: "m", "kg", "kPa", "mm", "N", "kg·m²"; "" for none
    AnnexFieldKind kind = AnnexFieldKind::Text;
};

/// A group of fields. Per-axle sections repeat for every axle of the vehicle.
struct AnnexSection {
    const char *key;
    const char *titleZh;
    const char *titleEn;
    bool perAxle = false;
    bool testConditions = false; ///< Annex B (test conditions), else Annex A (general data)
    std::vector<AnnexField> fields;
};

/// The schema, in the order the draft prints it.
const std::vector<AnnexSection> &annexSections();
/// The field of a key (vehicle or axle), or nullptr.
const AnnexField *annexField(const QString &key, bool perAxle);

inline constexpr int kMaxAnnexAxles = 10;

/// The values filled in: vehicle-level keys in `values`, one object per axle in `axles`
/// (numbers as JSON numbers, yes/no as booleans, text as strings; an absent key is not given).
struct AnnexData {
    QJsonObject values;
    QJsonArray axles; ///< of QJsonObject, axle 1 first

    bool isEmpty() const;
    /// Any field of Annex A (general data) / Annex B (test conditions) given.
    bool hasGeneralData() const;
    bool hasTestConditions() const;
    /// {"<key>": value, ..., "axles": [{...}, ...]}; empty keys left out.
    QJsonObject toJson() const;
    bool operator==(const AnnexData &o) const { return toJson() == o.toJson(); }
};

/// Parses the "heavy_vehicle" object of META.json or of the session file's form. Unknown keys,
/// wrong types (a number field given as text, ...) and more than kMaxAnnexAxles axles are an
/// error naming the key. Empty strings and nulls are "not given".
Result<AnnexData> parseAnnexData(const QJsonValue &json);

/// A value as printed: numbers in C locale without trailing zeros, yes/no in the language.
QString annexValueText(const QJsonValue &v, const AnnexField &f, bool zh);

} // namespace brakelab::core
