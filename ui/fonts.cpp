// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/fonts.h"

#include <QFontDatabase>
#include <QFontInfo>
#include <QGlyphRun>
#include <QGuiApplication>
#include <QTextLayout>

#include <algorithm>

namespace brakelab::ui {

QStringList Fonts::cjkFamilies()
{
    const QStringList installed = QFontDatabase::families();
    QStringList out;
    for (const char *name : {"WenQuanYi Micro Hei", "Noto Sans CJK SC", "Source Han Sans SC",
                             "Noto Sans SC", "Droid Sans Fallback"})
        if (installed.contains(QString::fromLatin1(name)))
            out << QString::fromLatin1(name);
    if (out.isEmpty()) {
        // Other systems, or names in another language: whatever family the font database says
        // covers Simplified Chinese (Microsoft YaHei, PingFang SC, 文泉驿微米黑 …).
        const QStringList zh = QFontDatabase::families(QFontDatabase::SimplifiedChinese);
        if (!zh.isEmpty())
            out << zh.first();
    }
    return out;
}

QStringList Fonts::install()
{
    const QStringList cjk = cjkFamilies();
    if (cjk.isEmpty())
        return cjk;
    QFont f = QGuiApplication::font();
    const QString family = f.family();
    QStringList chain{family};
    chain << cjk;
    f.setFamilies(chain);
    QGuiApplication::setFont(f);
    // A QFont made from a family name (a chart's label font, a painter's font) does not carry
    // the application's list: substitutions give it the same fallback. Without both, a Han
    // character in an English window depends on fontconfig's fallback order for the UI
    // language, i.e. on the machine's fontconfig set-up.
    QStringList names{family, QFontInfo(f).family(), QStringLiteral("Sans Serif"),
                      QStringLiteral("sans-serif"), QStringLiteral("DejaVu Sans")};
    names.removeDuplicates();
    for (const QString &name : names)
        if (!cjk.contains(name))
            QFont::insertSubstitutions(name, cjk);
    return cjk;
}

QString Fonts::missingGlyphs(const QString &text, const QFont &font)
{
    // Shape each character as a widget would (the font, then its fallbacks for the character's
    // script); one that no family has comes out as glyph 0, the box.
    QString missing;
    const QList<uint> chars = text.toUcs4();
    for (const uint ucs4 : chars) {
        const QString one = QString::fromUcs4(reinterpret_cast<const char32_t *>(&ucs4), 1);
        if (one.trimmed().isEmpty() || missing.contains(one)
            || QChar::category(char32_t(ucs4)) == QChar::Other_Format)
            continue;
        QTextLayout layout(one, font);
        layout.beginLayout();
        layout.createLine();
        layout.endLayout();
        const QList<QGlyphRun> runs = layout.glyphRuns();
        const bool box = runs.isEmpty() || std::any_of(runs.begin(), runs.end(), [](const QGlyphRun &r) {
            const QList<quint32> g = r.glyphIndexes();
            return std::find(g.begin(), g.end(), 0u) != g.end();
        });
        if (box)
            missing += one;
    }
    return missing;
}

} // namespace brakelab::ui
