// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The limits of what BrakeLab takes as text (docs/archive.md, "Limits"): the most characters of
// every text field of a test (the form, META.json, the session file's form, the archive), the
// largest META.json, and UTF-8 without NUL. ISO/IEC 17025 7.5 and 7.11.2: a record holds what
// was entered, whole and unchanged; a text that cannot be kept so (too long to print or index,
// not text, a NUL that PostgreSQL's text cannot hold) is refused, naming the field, rather than
// cut or turned into replacement characters.

#include "core/result.h"

#include <QByteArray>
#include <QByteArrayView>
#include <QJsonObject>
#include <QLatin1StringView>
#include <QString>

#include <optional>
#include <vector>

namespace brakelab::core {

struct InspectionForm;

/// The largest META.json taken (`--meta`): 1 MiB, far above any form (a few kB).
inline constexpr qint64 kMaxMetaJsonBytes = 1024 * 1024;
/// A text of the vehicle's Annex A/B data (heavy_vehicle) or of a preparation note.
inline constexpr int kMaxNestedTextLength = 500;
/// The reason of an amendment or a void.
inline constexpr int kMaxReasonLength = 1000;
/// A search text of the archive (longer matches no test: no field is longer).
inline constexpr int kMaxSearchLength = 200;

/// One text field of a test, by its META.json key, and its most characters (UTF-16 units, as Qt
/// and QLineEdit::maxLength count them: a character beyond U+FFFF, an emoji, counts two).
struct TextFieldLimit {
    QLatin1StringView key;
    int maxLength;
};

/// plate 20, vin 17 (ISO 3779), make_model 100, test_site 200, operator 100, station 200,
/// reviewer 100.
const std::vector<TextFieldLimit> &textFieldLimits();
/// The limit of a META.json key; 0 when the key is no limited text field.
int textFieldLimit(QLatin1StringView key);

/// The byte offset of the first byte of `bytes` that does not begin a well-formed UTF-8 sequence
/// (overlong forms, surrogates and code points above U+10FFFF are not), or -1 when all is UTF-8.
qsizetype firstInvalidUtf8(QByteArrayView bytes);

/// `text` named `field`: FieldTooLong ([0] field, [1] max, [2] length) when longer than
/// `maxLength` (0: no limit); NotUtf8 ([0] field, [1] byte offset of the NUL in its UTF-8) when
/// it holds a NUL character.
std::optional<Error> checkText(const QString &field, const QString &text, int maxLength);

/// Every text of a META object (the form and station keys of META.json, of a session file's form
/// and of an archived test's meta): the keys of textFieldLimits() against their limits, every
/// other text (heavy_vehicle, preparation notes, nested at any depth) against
/// kMaxNestedTextLength, and none may hold a NUL. Nested texts are named by their path
/// ("heavy_vehicle.axles[1].tyre"), after `prefix` ("form." in a session file).
std::optional<Error> checkTextFields(const QJsonObject &meta, const QString &prefix = {});

/// The texts of a form (a session file's, the desktop application's) by their META.json keys,
/// as checkTextFields: a session file is refused rather than cut by the form's line edits.
std::optional<Error> checkFormTexts(const InspectionForm &form, const QString &prefix = {});

/// A text file of at most `maxBytes`, whole, checked to be UTF-8: FileNotOpened ([0] path,
/// [1] the system's words), FileTooLarge ([0] path, [1] max, [2] its bytes; a file larger than
/// `maxBytes` is refused by its size, before it is read), NotUtf8 ([0] path, [1] the byte offset of
/// the first byte that is not UTF-8).
Result<QByteArray> readTextFile(const QString &path, qint64 maxBytes);

} // namespace brakelab::core
