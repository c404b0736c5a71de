// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>
#include <QStringList>

namespace brakelab::ui {

/// Installs the application's translation (compiled into the ui library under :/i18n) and Qt's
/// own, replacing the previous ones; every widget then gets QEvent::LanguageChange and
/// retranslates itself.
class Language
{
public:
    /// "zh_CN" or "en"; anything else falls back to "en". Returns the code installed.
    static QString set(const QString &code);
    /// The code last installed (empty before the first set()).
    static QString current();
    /// The codes shipped.
    static QStringList available();
    /// The shipped language closest to the system locale.
    static QString systemDefault();
    /// The language a stored choice means: empty (none chosen) is the system's, systemDefault().
    static QString resolve(const QString &choice);
    /// The language's name in its own words ("English", "中文").
    static QString nativeName(const QString &code);
};

} // namespace brakelab::ui
