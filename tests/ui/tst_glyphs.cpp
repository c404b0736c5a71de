// SPDX-License-Identifier: GPL-3.0-or-later
// Every text of the main window renders with real glyphs, no missing-glyph boxes, in English and
// in Chinese: the bundled demo session (its plate number 粤A·D1234 is Chinese in both languages)
// is opened with the application's font set-up (ui::Fonts::install, as brakelab does at start),
// and each label, edit, button, combo box, tree and table cell, header, menu and chart text is
// shaped with its own font. Skips when the machine has no CJK font at all.
#include "ui/fonts.h"
#include "ui/language.h"
#include "ui/main_window.h"
#include "ui/plots/speed_chart.h"
#include "ui/plots/trajectory_chart.h"

#include <QAbstractButton>
#include <QAbstractItemView>
#include <QAbstractSpinBox>
#include <QBarCategoryAxis>
#include <QChart>
#include <QComboBox>
#include <QDir>
#include <QLabel>
#include <QLegend>
#include <QLegendMarker>
#include <QLineEdit>
#include <QMenuBar>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTreeWidget>
#include <QValueAxis>
#include <QtTest>

using namespace brakelab;

namespace {

QString demoSession()
{
    return QDir::cleanPath(QStringLiteral(BRAKELAB_TEST_DATA_DIR)
                           + QStringLiteral("/../../resources/samples/demo_session.brakelab"));
}

/// "text [font]: missing" for every text that has a character without a glyph.
class GlyphAudit
{
public:
    void check(const QString &where, const QString &text, const QFont &font)
    {
        if (text.trimmed().isEmpty())
            return;
        ++m_texts;
        const QString missing = ui::Fonts::missingGlyphs(text, font);
        if (!missing.isEmpty())
            m_failures << QStringLiteral("%1 \"%2\" [%3]: no glyph for \"%4\"")
                              .arg(where, text, font.families().join(u','), missing);
    }
    void chart(const QString &where, QChart *chart)
    {
        check(where + QStringLiteral(" title"), chart->title(), chart->titleFont());
        for (QLegendMarker *m : chart->legend()->markers())
            check(where + QStringLiteral(" legend"), m->label(), m->font());
        for (QAbstractAxis *axis : chart->axes()) {
            check(where + QStringLiteral(" axis title"), axis->titleText(), axis->titleFont());
            check(where + QStringLiteral(" axis labels"), QStringLiteral("-0123456789.,"),
                  axis->labelsFont());
        }
    }
    void window(QWidget &w)
    {
        for (QAction *a : w.findChildren<QMenuBar *>().value(0)->actions())
            check(QStringLiteral("menu"), QString(a->text()).remove(u'&'), w.font());
        for (QWidget *c : w.findChildren<QWidget *>()) {
            if (!c->isVisible())
                continue;
            const QString name = QString::fromLatin1(c->metaObject()->className());
            if (auto *l = qobject_cast<QLabel *>(c))
                check(name, l->text(), l->font());
            if (auto *e = qobject_cast<QLineEdit *>(c)) {
                check(name, e->text(), e->font());
                check(name + QStringLiteral(" placeholder"), e->placeholderText(), e->font());
            }
            if (auto *b = qobject_cast<QAbstractButton *>(c))
                check(name, QString(b->text()).remove(u'&'), b->font());
            if (auto *s = qobject_cast<QAbstractSpinBox *>(c))
                check(name, s->text(), s->font());
            if (auto *cb = qobject_cast<QComboBox *>(c))
                for (int i = 0; i < cb->count(); ++i)
                    check(name, cb->itemText(i), cb->font());
            if (auto *t = qobject_cast<QTreeWidget *>(c)) {
                QTreeWidgetItemIterator it(t);
                for (; *it; ++it)
                    for (int col = 0; col < t->columnCount(); ++col)
                        check(name, (*it)->text(col), (*it)->font(col));
                for (int col = 0; col < t->columnCount(); ++col)
                    check(name + QStringLiteral(" header"), t->headerItem()->text(col), t->font());
            } else if (auto *v = qobject_cast<QAbstractItemView *>(c); v && v->model()) {
                const QAbstractItemModel *m = v->model();
                for (int col = 0; col < m->columnCount(); ++col)
                    check(name + QStringLiteral(" header"),
                          m->headerData(col, Qt::Horizontal).toString(), v->font());
                for (int row = 0; row < m->rowCount(); ++row)
                    for (int col = 0; col < m->columnCount(); ++col)
                        check(name, m->index(row, col).data().toString(), v->font());
            }
        }
    }
    int texts() const { return m_texts; }
    QStringList failures() const { return m_failures; }

private:
    int m_texts = 0;
    QStringList m_failures;
};

} // namespace

class TstGlyphs : public QObject
{
    Q_OBJECT

    QStringList m_cjk;

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("BrakeLabTest"));
        QCoreApplication::setApplicationName(QStringLiteral("tst_glyphs"));
        QSettings().clear();
        m_cjk = ui::Fonts::install();
        QVERIFY(QFile::exists(demoSession()));
    }

    void cleanupTestCase()
    {
        QSettings().clear();
        ui::Language::set(QStringLiteral("en"));
    }

    // ---- The detector sees a box where there is one --------------------------------------------
    void detectorFindsMissingGlyphs()
    {
        const QFont f = QGuiApplication::font();
        QCOMPARE(ui::Fonts::missingGlyphs(QStringLiteral("Plate number 50.0 km/h ≤ Δψ"), f),
                 QString());
        // U+0378 is unassigned: no font has it.
        QCOMPARE(ui::Fonts::missingGlyphs(QStringLiteral("A\u0378B"), f), QStringLiteral("\u0378"));
    }

    // ---- A Chinese plate number in an English window, and a font built from a family name ------
    void chineseWithLatinFonts()
    {
        if (m_cjk.isEmpty())
            QSKIP("no CJK font installed (Debian: fonts-wqy-microhei or fonts-noto-cjk)");
        const QString plate = QString::fromUtf8("粤A·D1234 京 沪 检验记录");
        QCOMPARE(ui::Fonts::missingGlyphs(plate, QGuiApplication::font()), QString());
        for (const char *family : {"Sans Serif", "DejaVu Sans"}) {
            QFont f(QString::fromLatin1(family));
            f.setBold(true);
            QVERIFY2(ui::Fonts::missingGlyphs(plate, f).isEmpty(), family);
        }
    }

    // ---- Every visible text of the main window with the demo session ---------------------------
    void mainWindowHasNoBoxes_data()
    {
        QTest::addColumn<QString>("lang");
        QTest::newRow("en") << QStringLiteral("en");
        QTest::newRow("zh_CN") << QStringLiteral("zh_CN");
    }

    void mainWindowHasNoBoxes()
    {
        if (m_cjk.isEmpty())
            QSKIP("no CJK font installed (Debian: fonts-wqy-microhei or fonts-noto-cjk)");
        QFETCH(QString, lang);
        ui::Language::set(lang);
        ui::MainWindow w;
        w.resize(1600, 1000);
        w.show();
        QSignalSpy loaded(&w, &ui::MainWindow::loadingFinished);
        QVERIFY(w.openSession(demoSession()));
        QVERIFY(loaded.count() > 0 || loaded.wait(30000));
        QVERIFY(w.session().form.plate.startsWith(QString::fromUtf8("粤")));
        w.selectRun(0);
        QCoreApplication::processEvents();
        GlyphAudit audit;
        audit.window(w);
        audit.chart(QStringLiteral("speed chart"), w.speedChart()->chart());
        audit.chart(QStringLiteral("trajectory chart"), w.trajectoryChart()->chart());
        QVERIFY2(audit.texts() > 200, qPrintable(QString::number(audit.texts())));
        QVERIFY2(audit.failures().isEmpty(), qPrintable(audit.failures().join(u'\n')));
    }
};

QTEST_MAIN(TstGlyphs)
#include "tst_glyphs.moc"
