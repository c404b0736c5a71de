// SPDX-License-Identifier: GPL-3.0-or-later
// One look for a verdict in every list: the session's run list and the Archive window's list show
// the same badge colour and text for the same verdict, the conditional verdicts of the guarded
// decision rule (ILAC-G8:09/2019 4.2.2) included.
#include "core/report/session.h"
#include "ui/archive/archive_list_model.h"
#include "ui/language.h"
#include "ui/run_list_model.h"
#include "ui/verdict_style.h"

#include <QPixmap>
#include <QtTest>

using namespace brakelab;

namespace {

/// The colour at the middle of a list's badge (its fill, away from the rim).
QColor badgeFill(const QVariant &decoration)
{
    const QPixmap pm = qvariant_cast<QPixmap>(decoration);
    return pm.isNull() ? QColor() : pm.toImage().pixelColor(7, 7);
}

/// A session of one log holding one run of this validity and overall status.
core::Session sessionWithRun(bool valid, core::CheckStatus overall)
{
    core::Session s;
    core::SessionSource src;
    src.path = QStringLiteral("/tmp/run.csv");
    s.addSource(src);
    core::LogAnalysis a;
    core::BrakeRunResult r;
    r.valid = valid;
    r.overall = overall;
    a.runs.push_back(r);
    s.setAnalysis(0, a);
    return s;
}

} // namespace

class TstVerdictStyle : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase() { ui::Language::set(QStringLiteral("en")); }

    /// The run list's badge, the archive list's badge for the run list's key, and the colour
    /// each verdict has (amber for the conditional ones: neither green nor the grey of not
    /// judged), with the same text.
    void archiveListLooksLikeRunList_data()
    {
        QTest::addColumn<bool>("valid");
        QTest::addColumn<int>("overall");
        QTest::addColumn<QString>("key");
        QTest::addColumn<QColor>("colour");
        QTest::addColumn<QString>("text");
        using S = core::CheckStatus;
        QTest::newRow("conditional pass") << true << int(S::ConditionalPass) << "conditional_pass"
                                          << QColor(0x8a, 0x6d, 0x00) << "Conditional pass";
        QTest::newRow("conditional fail") << true << int(S::ConditionalFail) << "conditional_fail"
                                          << QColor(0xb3, 0x4d, 0x00) << "Conditional fail";
        QTest::newRow("pass") << true << int(S::Pass) << "pass" << QColor(0x2e, 0x9d, 0x4a)
                              << "Pass";
        QTest::newRow("fail") << true << int(S::Fail) << "fail" << QColor(0xd6, 0x27, 0x28)
                              << "Fail";
        QTest::newRow("invalid") << false << int(S::Pass) << "invalid" << QColor(0xe6, 0x9b, 0x00)
                                 << "Invalid";
        QTest::newRow("not judged") << true << int(S::NotEvaluable) << "not_judged"
                                    << QColor(0x88, 0x88, 0x88) << "Not judged";
    }
    void archiveListLooksLikeRunList()
    {
        QFETCH(bool, valid);
        QFETCH(int, overall);
        QFETCH(QString, key);
        QFETCH(QColor, colour);
        QFETCH(QString, text);
        const core::Session session = sessionWithRun(valid, core::CheckStatus(overall));
        ui::RunListModel runs;
        runs.setSession(&session);
        QCOMPARE(runs.rowCount(), 1);
        const QModelIndex run = runs.index(0, ui::RunListModel::ColStatus);
        QCOMPARE(runs.data(run, ui::RunListModel::StatusKeyRole).toString(), key);

        ui::ArchiveListModel archive;
        archive::TestSummary t;
        t.id = 1;
        t.verdict = key;
        archive.setTests({t});
        const QModelIndex test = archive.index(0, ui::ArchiveListModel::ColVerdict);

        const QColor runColour = badgeFill(runs.data(run, Qt::DecorationRole));
        const QColor testColour = badgeFill(archive.data(test, Qt::DecorationRole));
        QCOMPARE(runColour.name(), colour.name());
        QCOMPARE(testColour.name(), runColour.name());
        QCOMPARE(runs.data(run, Qt::DisplayRole).toString(), text);
        QCOMPARE(archive.data(test, Qt::DisplayRole).toString(), text);
    }

    /// A void test's badge is light grey whatever its verdict was.
    void voidTestIsGrey()
    {
        ui::ArchiveListModel archive;
        archive::TestSummary t;
        t.id = 1;
        t.verdict = QStringLiteral("conditional_pass");
        t.voided = true;
        archive.setTests({t});
        const QModelIndex test = archive.index(0, ui::ArchiveListModel::ColVerdict);
        QCOMPARE(badgeFill(archive.data(test, Qt::DecorationRole)).name(),
                 QColor(0xbb, 0xbb, 0xbb).name());
    }

    /// In Chinese the two lists name a conditional verdict alike too.
    void conditionalTextInChinese()
    {
        ui::Language::set(QStringLiteral("zh_CN"));
        const core::Session session = sessionWithRun(true, core::CheckStatus::ConditionalFail);
        ui::RunListModel runs;
        runs.setSession(&session);
        const QString runText
            = runs.data(runs.index(0, ui::RunListModel::ColStatus), Qt::DisplayRole).toString();
        QCOMPARE(runText, QStringLiteral("有条件不合格"));
        QCOMPARE(ui::ArchiveListModel::verdictText(QStringLiteral("conditional_fail")), runText);
        ui::Language::set(QStringLiteral("en"));
    }
};

QTEST_MAIN(TstVerdictStyle)
#include "tst_verdict_style.moc"
