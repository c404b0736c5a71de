// SPDX-License-Identifier: GPL-3.0-or-later
// The text keys of the evaluation options (core/analysis/evaluation_options.h): each parser reads
// exactly what its writer writes and nothing else, and the antenna position keeps the bounds the
// command line has always checked. The session file round trip of the uncertainty settings.
#include "core/analysis/evaluation_options.h"
#include "core/report/session.h"

#include <QJsonDocument>
#include <QtTest>

#include <cmath>

using namespace brakelab::core;

class TestEvaluationOptions : public QObject
{
    Q_OBJECT

private slots:
    void keysRoundTrip()
    {
        for (FilterMode m : {FilterMode::Iso15037, FilterMode::None})
            QCOMPARE(parseFilterMode(filterModeKey(m)), std::optional<FilterMode>(m));
        for (UncertaintyMethod m :
             {UncertaintyMethod::Gum, UncertaintyMethod::MonteCarlo, UncertaintyMethod::None})
            QCOMPARE(parseUncertaintyMethod(uncertaintyMethodKey(m)),
                     std::optional<UncertaintyMethod>(m));
        for (DecisionRule r : {DecisionRule::Simple, DecisionRule::Guarded})
            QCOMPARE(parseDecisionRule(decisionRuleKey(r)), std::optional<DecisionRule>(r));
        // The keys as docs/cli.md and the settings file spell them.
        QCOMPARE(parseUncertaintyMethod(u"mc"), std::optional(UncertaintyMethod::MonteCarlo));
        QCOMPARE(parseFilterMode(u"none"), std::optional(FilterMode::None));
        QCOMPARE(parseDecisionRule(u"guarded"), std::optional(DecisionRule::Guarded));
    }

    void otherTextIsNoKey()
    {
        // Exact and case-sensitive, as every reader has had them; the empty text is no key
        // (a reader that has a default for it says so itself).
        for (const char *t : {"", "MC", "monte-carlo", " gum", "gum "})
            QVERIFY2(!parseUncertaintyMethod(QString::fromLatin1(t)), t);
        for (const char *t : {"", "ISO15037", "iso", "off"})
            QVERIFY2(!parseFilterMode(QString::fromLatin1(t)), t);
        for (const char *t : {"", "Simple", "guard", "guard-band"})
            QVERIFY2(!parseDecisionRule(QString::fromLatin1(t)), t);
    }

    void antennaPosition()
    {
        const std::optional<AntennaPosition> a = parseAntennaPosition(u" 1.25 , -0.4");
        QVERIFY(a);
        QCOMPARE(a->forwardM, 1.25);
        QCOMPARE(a->leftM, -0.4);
        // The bounds are inclusive: 50 m forward and 10 m to the side (GB/T 44415 6.2.3 puts
        // it at the centre; farther is a typing error).
        QVERIFY(parseAntennaPosition(u"-50,10"));
        QVERIFY(parseAntennaPosition(u"50,-10"));
        for (const char *t : {"50.001,0", "0,10.01", "60,0", "front", "1", "1,2,3", "1,", ",1",
                              "inf,0", "0,nan", ""})
            QVERIFY2(!parseAntennaPosition(QString::fromLatin1(t)), t);
    }

    void sessionFileUncertainty()
    {
        // The settings round trip through the session file with every uncertainty field.
        Session s;
        s.settings.filter = FilterMode::None;
        s.settings.uncertainty.method = UncertaintyMethod::MonteCarlo;
        s.settings.uncertainty.rule = DecisionRule::Guarded;
        s.settings.uncertainty.trials = 20000;
        s.settings.uncertainty.model = 2;
        s.settings.uncertainty.budget.positionMpeM = 0.01;
        s.settings.uncertainty.budgetGiven = true;
        const QJsonObject json = s.toJson(QString(), 0);
        const QJsonObject u = json.value(QStringLiteral("settings")).toObject()
                                  .value(QStringLiteral("uncertainty")).toObject();
        QCOMPARE(u.value(QStringLiteral("method")).toString(), QStringLiteral("mc"));
        QCOMPARE(u.value(QStringLiteral("decision_rule")).toString(), QStringLiteral("guarded"));
        QCOMPARE(u.value(QStringLiteral("model")).toInt(), 2);
        QVERIFY(u.value(QStringLiteral("budget_given")).toBool());
        const Result<SessionFileContent> back
            = parseSessionJson(QJsonDocument(json).toJson(QJsonDocument::Compact));
        QVERIFY(back);
        const UncertaintyOptions &b = back->settings.uncertainty;
        QCOMPARE(back->settings.filter, FilterMode::None);
        QCOMPARE(b.method, UncertaintyMethod::MonteCarlo);
        QCOMPARE(b.rule, DecisionRule::Guarded);
        QCOMPARE(b.trials, qint64(20000));
        QCOMPARE(b.model, 2);
        QCOMPARE(b.budget.positionMpeM, 0.01);
        QVERIFY(b.budgetGiven);
        // What the evaluation takes: the settings, the budget given.
        const TestConditions c = s.conditions();
        QCOMPARE(c.uncertainty.method, UncertaintyMethod::MonteCarlo);
        QCOMPARE(c.uncertainty.trials, qint64(20000));
        QCOMPARE(c.uncertainty.model, 2);
        QVERIFY(c.uncertainty.budgetGiven);
    }

    void sessionFileKeysRefused()
    {
        // A key no parser reads is named in the error; an absent key is the default.
        const auto parse = [](const char *settings) {
            return parseSessionJson(QByteArray(R"({"format":"brakelab-session","version":1,)"
                                               R"("form":{},"sources":[],"settings":)")
                                    + settings + "}");
        };
        QVERIFY(!parse(R"({"filter":"butterworth"})"));
        QVERIFY(parse(R"({"filter":"butterworth"})").error().toString().contains(
            QStringLiteral("settings.filter")));
        QVERIFY(!parse(R"({"uncertainty":{"method":"MC"}})"));
        QVERIFY(!parse(R"({"uncertainty":{"decision_rule":"guard"}})"));
        // Monte Carlo trials: 0 (adaptive) or 100 to 100 000 000, as on the command line.
        QVERIFY(parse(R"({"uncertainty":{"trials":0}})"));
        QVERIFY(!parse(R"({"uncertainty":{"trials":99}})"));
        QCOMPARE(parse(R"({"uncertainty":{"trials":99}})").error().message,
                 MessageCode::KeyNotTrials);
        QCOMPARE(parse(R"({"uncertainty":{"trials":100}})")->settings.uncertainty.trials,
                 qint64(100));
        QCOMPARE(parse(R"({"uncertainty":{"trials":100000000}})")->settings.uncertainty.trials,
                 qint64(100'000'000));
        QVERIFY(!parse(R"({"uncertainty":{"trials":100000001}})"));
        // The model's error names every model this version knows.
        const QString model = parse(R"({"uncertainty":{"model":9}})").error().toString();
        for (int k = 1; k <= kUncertaintyModel; ++k)
            QVERIFY2(model.contains(QString::number(k)), qPrintable(model));
        const Result<SessionFileContent> defaults = parse(R"({"uncertainty":{}})");
        QVERIFY(defaults);
        QCOMPARE(defaults->settings.filter, FilterMode::Iso15037);
        QCOMPARE(defaults->settings.uncertainty.method, UncertaintyMethod::Gum);
        QCOMPARE(defaults->settings.uncertainty.rule, DecisionRule::Simple);
        QCOMPARE(defaults->settings.uncertainty.model, 1); // a file without the key: model 1
    }
};

QTEST_GUILESS_MAIN(TestEvaluationOptions)
#include "tst_evaluation_options.moc"
