// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/language.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QTranslator>

namespace brakelab::ui {

namespace {
QTranslator *g_app = nullptr;
QTranslator *g_qt = nullptr;
QString g_current;
} // namespace

QStringList Language::available()
{
    return {QStringLiteral("en"), QStringLiteral("zh_CN")};
}

QString Language::systemDefault()
{
    return QLocale::system().language() == QLocale::Chinese ? QStringLiteral("zh_CN")
                                                            : QStringLiteral("en");
}

QString Language::resolve(const QString &choice)
{
    return choice.isEmpty() ? systemDefault() : choice;
}

QString Language::nativeName(const QString &code)
{
    return code == QLatin1String("zh_CN") ? QStringLiteral("中文") : QStringLiteral("English");
}

QString Language::current()
{
    return g_current;
}

QString Language::set(const QString &requested)
{
    const QString code = available().contains(requested) ? requested : QStringLiteral("en");
    auto *app = QCoreApplication::instance();
    if (g_app) {
        QCoreApplication::removeTranslator(g_app);
        delete g_app;
        g_app = nullptr;
    }
    if (g_qt) {
        QCoreApplication::removeTranslator(g_qt);
        delete g_qt;
        g_qt = nullptr;
    }
    g_qt = new QTranslator(app);
    if (g_qt->load(QStringLiteral("qtbase_") + code,
                   QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
        QCoreApplication::installTranslator(g_qt);
    g_app = new QTranslator(app);
    if (g_app->load(QStringLiteral(":/i18n/brakelab_") + code + QStringLiteral(".qm")))
        QCoreApplication::installTranslator(g_app);
    else
        qWarning("translation %s not found in :/i18n", qPrintable(code));
    QLocale::setDefault(QLocale(code == QLatin1String("zh_CN") ? QLocale::Chinese
                                                               : QLocale::English,
                                code == QLatin1String("zh_CN") ? QLocale::China
                                                               : QLocale::UnitedStates));
    g_current = code;
    return code;
}

} // namespace brakelab::ui
