// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>
#include <QStringList>

class QFont;

namespace brakelab::ui {

/// The application's fonts, set once at start-up by every program that shows or prints the
/// screen's widgets (brakelab, brakelab-cli report, the GUI tests): Chinese text (a plate number
/// such as 粤A·D1234 in an English session, the zh_CN screen, the printed record) must never fall
/// back to a missing-glyph box, whatever the platform plugin (offscreen included) and the locale.
class Fonts
{
public:
    /// The installed CJK families, best first: WenQuanYi Micro Hei, Noto Sans CJK SC, Source Han
    /// Sans SC, Noto Sans SC, Droid Sans Fallback, else the first family the font database lists
    /// for Simplified Chinese. Empty when there is none (then Chinese cannot render).
    static QStringList cjkFamilies();

    /// Gives the application font the family list [its family, CJK families…] and makes the CJK
    /// families substitutes of its family, of the family that one resolves to and of the generic
    /// sans-serif names, so that widgets and charts that build their own QFont from a family name
    /// fall back to a CJK face too. Call after the QApplication is constructed; returns the CJK
    /// families used.
    static QStringList install();

    /// Characters of `text` that `font` (with its fallbacks) draws as the missing-glyph box.
    static QString missingGlyphs(const QString &text, const QFont &font);
};

} // namespace brakelab::ui
