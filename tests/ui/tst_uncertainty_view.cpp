// SPDX-License-Identifier: GPL-3.0-or-later
// Measurement uncertainty in the desktop application (docs/uncertainty.md, "Where it shows"):
// the results show value ± U and open onto each figure's budget, the guard band's conditional
// verdicts are never a plain pass, Preferences keep the receiver's certificate values, in both
// languages.
#include "core/analysis/brake_analysis.h"
#include "core/analysis/limits.h"
#include "core/sim/braking_simulator.h"
#include "ui/app_settings.h"
#include "ui/labels.h"
#include "ui/language.h"
#include "ui/results_view.h"
#include "ui/settings_dialog.h"

#include <QCoreApplication>
#include <QJsonDocument>
#include <QSpinBox>
#include <QJsonObject>
#include <QSettings>
#include <QStandardPaths>
#include <QTreeWidget>
#include <QtTest>

#include <algorithm>
#include <cmath>

using namespace brakelab;
using namespace brakelab::core;
using brakelab::ui::Labels;

namespace {

TestConditions conditions(DecisionRule rule)
{
    TestConditions c;
    c.preset = LimitTable::builtin().find(QStringLiteral("passenger-unladen"));
    c.vehicleLengthM = 4.6;
    c.vehicleWidthM = 1.8;
    c.uncertainty.method = UncertaintyMethod::Gum;
    c.uncertainty.rule = rule;
    return c;
}

QTreeWidgetItem *findItem(QTreeWidget *tree, const QString &key)
{
    QList<QTreeWidgetItem *> stack;
    for (int i = 0; i < tree->topLevelItemCount(); ++i)
        stack << tree->topLevelItem(i);
    while (!stack.isEmpty()) {
        QTreeWidgetItem *it = stack.takeFirst();
        if (it->data(0, Qt::UserRole + 1).toString() == key)
            return it;
        for (int i = 0; i < it->childCount(); ++i)
            stack << it->child(i);
    }
    return nullptr;
}

} // namespace

class TstUncertaintyView : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("BrakeLabTest"));
        QCoreApplication::setApplicationName(QStringLiteral("tst_uncertainty_view"));
        QSettings().clear();
    }
    void cleanupTestCase()
    {
        QSettings().clear();
        ui::Language::set(QStringLiteral("en"));
    }

    void valuesWithTheirUncertaintyAndBudget_data()
    {
        QTest::addColumn<QString>("lang");
        QTest::newRow("en") << QStringLiteral("en");
        QTest::newRow("zh_CN") << QStringLiteral("zh_CN");
    }
    void valuesWithTheirUncertaintyAndBudget()
    {
        QFETCH(QString, lang);
        ui::Language::set(lang);
        sim::SimConfig cfg;
        cfg.rateHz = 50;
        cfg.seed = 21;
        const sim::SimulatedSession s = sim::simulate(cfg);
        const TestConditions cond = conditions(DecisionRule::Simple);
        const Result<LogAnalysis> a = analyzeLog(s.run, cond);
        QVERIFY(a);
        const BrakeRunResult &r = a->runs.front();
        ui::ResultsView view;
        view.resize(900, 700);
        view.setRun(s.run, r, cond.preset, QStringLiteral("M1"), 1);
        // "16.34 ± 0.05 m": U (k = 2) at the value's last digit, rounded up.
        const FigureUncertainty &fu = r.uncertainty.figures[std::size_t(UncertainFigure::BrakingDistance)];
        const QString expected = QLocale().toString(r.brakingDistanceM, 'f', 2) + QStringLiteral(" ± ")
            + QLocale().toString(std::ceil(fu.U * 100.0 - 1e-6) / 100.0, 'f', 2) + QStringLiteral(" m");
        QCOMPARE(view.valueText(QStringLiteral("braking_distance")), expected);
        // The budget under the figure: u, the interval and the pedal delay, in the language.
        QTreeWidgetItem *pedal = findItem(view.tree(), QStringLiteral("braking_distance:pedal_delay"));
        QVERIFY(pedal);
        QCOMPARE(pedal->text(0), Labels::uncertaintyInput(QStringLiteral("pedal_delay")));
        QVERIFY(lang == QLatin1String("en") ? pedal->text(0).contains(QStringLiteral("Pedal"))
                                            : pedal->text(0).contains(QStringLiteral("踏板")));
        QVERIFY(findItem(view.tree(), QStringLiteral("braking_distance:u")));
        QTreeWidgetItem *linear = findItem(view.tree(), QStringLiteral("braking_distance:interval"));
        QVERIFY(linear);
        QCOMPARE(linear->text(0).contains(QStringLiteral("k = 2")), !fu.monteCarlo);
        // d's interval comes from its distribution (folded: sampled, or in closed form), which
        // the GUM row says; "Monte Carlo" is said only of the Monte Carlo method.
        const FigureUncertainty &du = r.uncertainty.figures[std::size_t(UncertainFigure::StopOffset)];
        QTreeWidgetItem *folded = findItem(view.tree(), QStringLiteral("stop_offset:interval"));
        QVERIFY(folded);
        QVERIFY(du.monteCarlo);
        QVERIFY2(!folded->text(0).contains(QStringLiteral("k = 2")), qPrintable(folded->text(0)));
        QVERIFY2(!folded->text(0).contains(lang == QLatin1String("en") ? QStringLiteral("Monte Carlo")
                                                                       : QStringLiteral("蒙特卡洛")),
                 qPrintable(folded->text(0)));
        QVERIFY2(folded->text(0).contains(lang == QLatin1String("en") ? QStringLiteral("distribution")
                                                                      : QStringLiteral("分布")),
                 qPrintable(folded->text(0)));
        // The probability of conformance under the braking verdict and the rule.
        QTreeWidgetItem *p = findItem(view.tree(), QStringLiteral("probability:braking"));
        QVERIFY(p);
        QVERIFY(p->text(1).endsWith(QStringLiteral(" %")));
        QCOMPARE(view.valueText(QStringLiteral("decision_rule")), Labels::decisionRule(DecisionRule::Simple));
    }

    void guardBandIsNeverAPlainPass_data()
    {
        QTest::addColumn<QString>("lang");
        QTest::newRow("en") << QStringLiteral("en");
        QTest::newRow("zh_CN") << QStringLiteral("zh_CN");
    }
    void guardBandIsNeverAPlainPass()
    {
        // A run whose S_norm lies within U of its limit: the preset's limit moved onto the value.
        QFETCH(QString, lang);
        ui::Language::set(lang);
        sim::SimConfig cfg;
        cfg.rateHz = 50;
        cfg.seed = 22;
        const sim::SimulatedSession s = sim::simulate(cfg);
        TestConditions cond = conditions(DecisionRule::Guarded);
        const Result<LogAnalysis> first = analyzeLog(s.run, cond);
        QVERIFY(first);
        LimitPreset tight = *cond.preset;
        const BrakeRunResult &r0 = first->runs.front();
        const double U = r0.uncertainty.figures[std::size_t(UncertainFigure::CorrectedDistance)].U;
        tight.maxDistanceM = r0.correctedDistanceM + 0.3 * U; // inside, by less than U
        tight.minMfddMps2 = 20.0;                             // the MFDD cannot save it
        cond.preset = &tight;
        const Result<LogAnalysis> a = analyzeLog(s.run, cond);
        QVERIFY(a);
        const BrakeRunResult &r = a->runs.front();
        QCOMPARE(r.overall, CheckStatus::ConditionalPass);
        ui::ResultsView view;
        view.resize(900, 700);
        view.setRun(s.run, r, &tight, QStringLiteral("tight"), 1);
        QCOMPARE(view.verdictText(QStringLiteral("overall")), Labels::status(CheckStatus::ConditionalPass));
        QCOMPARE(view.verdictText(QStringLiteral("overall")),
                 lang == QLatin1String("en") ? QStringLiteral("Conditional pass") : QStringLiteral("有条件合格"));
        QVERIFY(!view.bannerText().contains(lang == QLatin1String("en") ? QStringLiteral(": PASS —")
                                                                        : QStringLiteral("制动：合格 —")));
        QVERIFY(view.bannerText().contains(lang == QLatin1String("en") ? QStringLiteral("CONDITIONAL PASS")
                                                                       : QStringLiteral("有条件合格")));
        // The same run with simple acceptance passes.
        cond.uncertainty.rule = DecisionRule::Simple;
        const Result<LogAnalysis> simple = analyzeLog(s.run, cond);
        QVERIFY(simple);
        QCOMPARE(simple->runs.front().overall, CheckStatus::Pass);
    }

    void everyInputHasItsName()
    {
        // The budget's input names as the operator reads them, never the JSON key.
        for (const char *lang : { "en", "zh_CN" }) {
            ui::Language::set(QLatin1String(lang));
            for (const QString &key : uncertaintyInputNames()) {
                const QString name = Labels::uncertaintyInput(key);
                QVERIFY2(name != key && !name.contains(u'_'), qPrintable(key));
                if (qstrcmp(lang, "zh_CN") == 0)
                    QVERIFY2(std::any_of(name.begin(), name.end(), [](QChar c) { return c.unicode() >= 0x4E00 && c.unicode() <= 0x9FFF; }),
                             qPrintable(name));
            }
        }
        ui::Language::set(QStringLiteral("en"));
    }

    void preferencesKeepTheCertificate_data()
    {
        QTest::addColumn<QString>("lang");
        QTest::newRow("en") << QStringLiteral("en");
        QTest::newRow("zh_CN") << QStringLiteral("zh_CN");
    }
    void preferencesKeepTheCertificate()
    {
        QFETCH(QString, lang);
        ui::Language::set(lang);
        QSettings().clear();
        ui::AppSettings s = ui::AppSettings::load();
        QCOMPARE(s.uncertainty.method, UncertaintyMethod::Gum); // the default
        s.uncertainty.method = UncertaintyMethod::MonteCarlo;
        s.uncertainty.rule = DecisionRule::Guarded;
        s.uncertainty.trials = 50000;
        s.uncertainty.budget.speedMpeMps = 0.1 / 3.6;
        s.uncertainty.budget.positionMpeM = 0.02;
        s.uncertainty.budget.pedalDelayMaxS = 0.003;
        s.uncertainty.budget.noiseFromData = false;
        s.uncertainty.budget.noisePositionM = 0.012;
        // Through the dialog unchanged, then saved and loaded.
        ui::SettingsDialog dlg(s);
        dlg.showUncertaintyPage();
        const ui::AppSettings back = dlg.settings();
        QCOMPARE(back.uncertainty.method, UncertaintyMethod::MonteCarlo);
        QCOMPARE(back.uncertainty.rule, DecisionRule::Guarded);
        QCOMPARE(back.uncertainty.trials, qint64(50000));
        QCOMPARE(back.uncertainty.budget.speedMpeMps, 0.1 / 3.6);
        QCOMPARE(back.uncertainty.budget.positionMpeM, 0.02);
        QCOMPARE(back.uncertainty.budget.pedalDelayMaxS, 0.003);
        QVERIFY(!back.uncertainty.budget.noiseFromData);
        QCOMPARE(back.uncertainty.budget.noisePositionM, 0.012);
        back.save();
        // The settings file keeps its keys and their text (written by earlier versions too).
        {
            QSettings raw;
            QCOMPARE(raw.value(QStringLiteral("uncertainty/method")).toString(),
                     QStringLiteral("mc"));
            QCOMPARE(raw.value(QStringLiteral("uncertainty/decision_rule")).toString(),
                     QStringLiteral("guarded"));
            QCOMPARE(raw.value(QStringLiteral("uncertainty/trials")).toLongLong(), qint64(50000));
            QCOMPARE(raw.value(QStringLiteral("evaluation/filter")).toString(),
                     QStringLiteral("iso15037"));
            const QJsonObject budget = QJsonDocument::fromJson(
                raw.value(QStringLiteral("uncertainty/budget")).toByteArray()).object();
            QCOMPARE(budget.value(QStringLiteral("position_mpe_m")).toDouble(), 0.02);
        }
        const ui::AppSettings loaded = ui::AppSettings::load();
        QCOMPARE(loaded.uncertainty.method, UncertaintyMethod::MonteCarlo);
        QCOMPARE(loaded.uncertainty.rule, DecisionRule::Guarded);
        QCOMPARE(loaded.uncertainty.trials, qint64(50000));
        QCOMPARE(loaded.uncertainty.budget.positionMpeM, 0.02);
        QCOMPARE(loaded.uncertainty.budget.noisePositionM, 0.012);
        // A value edited by hand that no longer reads falls back to the default.
        QSettings().setValue(QStringLiteral("uncertainty/method"), QStringLiteral("MC"));
        QSettings().setValue(QStringLiteral("evaluation/filter"), QStringLiteral("butterworth"));
        QSettings().setValue(QStringLiteral("uncertainty/trials"), 10);
        const ui::AppSettings edited = ui::AppSettings::load();
        QCOMPARE(edited.uncertainty.method, UncertaintyMethod::Gum);
        QCOMPARE(edited.filter, FilterMode::Iso15037);
        QCOMPARE(edited.uncertainty.trials, qint64(0)); // too few: the adaptive procedure
        // Typed in the Preferences, too few trials become the least fixed number.
        {
            ui::AppSettings mc = ui::AppSettings::load();
            mc.uncertainty.method = UncertaintyMethod::MonteCarlo;
            ui::SettingsDialog few(mc);
            few.showUncertaintyPage();
            auto *trials = few.findChild<QSpinBox *>(QStringLiteral("trials"));
            QVERIFY(trials);
            QCOMPARE(trials->maximum(), 100'000'000);
            trials->setValue(10);
            QCOMPARE(few.settings().uncertainty.trials, qint64(100));
            trials->setValue(0);
            QCOMPARE(few.settings().uncertainty.trials, qint64(0));
            trials->setValue(20'000'000); // above the old limit of 10 000 000
            QCOMPARE(few.settings().uncertainty.trials, qint64(20'000'000));
        }
        QSettings().clear();
    }
};

QTEST_MAIN(TstUncertaintyView)
#include "tst_uncertainty_view.moc"
