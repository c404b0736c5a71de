// SPDX-License-Identifier: GPL-3.0-or-later
// The archive in the desktop application (docs/archive.md): File > Save to archive (and the offer
// after a record is exported), the Archive window's list, search as you type and filters, a test
// opened into the session with the figures it was saved with, the archived record reprinted byte
// for byte, export, void, amend, earlier tests of the same vehicle; both languages rendered. The
// archive lives in a temporary folder (Preferences point there).
#include "../archive/archive_test_support.h"

#include "core/analysis/result_json.h"
#include "core/archive/archive.h"
#include "ui/archive/archive_actions.h"
#include "ui/archive/archive_list_model.h"
#include "ui/archive/archive_window.h"
#include "ui/archive/archive_worker.h"
#include "ui/fonts.h"
#include "ui/inspection_form.h"
#include "ui/language.h"
#include "ui/main_window.h"
#include "ui/report/report_actions.h"
#include "ui/run_list_model.h"
#include "ui/settings_dialog.h"
#include "core/archive/archive_location.h"
#include "core/report/inspection_record.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDateEdit>
#include <QDialog>
#include <QDialogButtonBox>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTableView>
#include <QTemporaryDir>
#include <QTextBrowser>
#include <QTimer>
#include <QtTest>

using namespace brakelab;
using namespace brakelab::archive;
using brakelab::ui::ArchiveActions;
using brakelab::ui::ArchiveWindow;
using brakelab::ui::MainWindow;

namespace {

QByteArray readAll(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

QString writeFile(const QString &path, const QByteArray &bytes)
{
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size())
        return {};
    return path;
}

bool openAndWait(MainWindow &w, const QStringList &paths)
{
    QSignalSpy spy(&w, &MainWindow::loadingFinished);
    w.openFiles(paths);
    return spy.count() > 0 || spy.wait(30000);
}

/// Types text as a keyboard (or an input method) sends it, one character after another.
void type(QWidget *w, const QString &text)
{
    for (QChar c : text) {
        QKeyEvent press(QEvent::KeyPress, Qt::Key_unknown, Qt::NoModifier, QString(c));
        QCoreApplication::sendEvent(w, &press);
        QKeyEvent release(QEvent::KeyRelease, Qt::Key_unknown, Qt::NoModifier, QString(c));
        QCoreApplication::sendEvent(w, &release);
    }
}

QList<qint64> listedIds(const ArchiveWindow &w)
{
    QList<qint64> ids;
    for (const TestSummary &t : w.model()->tests())
        ids << t.id;
    return ids;
}

} // namespace

class TstArchiveWindow : public QObject
{
    Q_OBJECT

    QTemporaryDir m_tmp;
    QString m_folder;
    QString m_logA, m_logB;
    int m_serial = 0;

    QString freshFolder() { return m_tmp.filePath(QStringLiteral("archive%1").arg(++m_serial)); }

    /// Points Preferences at a new archive folder.
    QString useFreshArchive()
    {
        const QString f = freshFolder();
        QSettings().setValue(QStringLiteral("archive/location"), f);
        return f;
    }

    /// Fills the form and saves the session through File > Save to archive; the new id.
    qint64 saveThroughMenu(MainWindow &w, const QString &plate, const QString &vin)
    {
        w.formWidget()->plateEdit()->setText(plate);
        core::InspectionForm f = w.session().form;
        f.plate = plate;
        f.vin = vin;
        f.operatorName = QStringLiteral("张伟");
        w.formWidget()->setForm(f);
        emit w.formWidget()->formChanged();
        QSignalSpy saved(w.archiveActions(), &ArchiveActions::saved);
        w.archiveActions()->saveAction()->trigger();
        if (!saved.wait(30000))
            return 0;
        return saved.first().first().toLongLong();
    }

    ArchiveWindow *openWindow(MainWindow &w)
    {
        ArchiveWindow *aw = w.archiveActions()->showArchive();
        QSignalSpy listed(aw, &ArchiveWindow::listed);
        listed.wait(10000);
        return aw;
    }

    bool select(ArchiveWindow *aw, qint64 id)
    {
        if (aw->currentVersion() && aw->currentVersion()->id == id && aw->currentId() == id)
            return true;
        QSignalSpy shown(aw, &ArchiveWindow::detailsShown);
        aw->selectTest(id);
        return aw->currentVersion() && aw->currentVersion()->id == id ? true : shown.wait(10000);
    }

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        ui::Fonts::install();
        QCoreApplication::setOrganizationName(QStringLiteral("BrakeLabTest"));
        QCoreApplication::setApplicationName(QStringLiteral("tst_archive_window"));
        QSettings().clear();
        qunsetenv("BRAKELAB_ARCHIVE");
        ui::Language::set(QStringLiteral("en"));
        QVERIFY(m_tmp.isValid());
        m_logA = writeFile(m_tmp.filePath(QStringLiteral("lane2-0915.csv")), test::simulatedCsv(2, 21));
        m_logB = writeFile(m_tmp.filePath(QStringLiteral("lane1-1002.csv")), test::simulatedCsv(1, 22, 20, 5.0));
        QVERIFY(!m_logA.isEmpty() && !m_logB.isEmpty());
    }

    void cleanupTestCase() { QSettings().clear(); }

    void init() { ui::Language::set(QStringLiteral("en")); }

    // ---- Save, reopen: the same figures ---------------------------------------------------
    void savedTestOpensWithTheFiguresItWasSavedWith()
    {
        m_folder = useFreshArchive();
        MainWindow w;
        w.setErrorReporter([](const QString &t, const QString &x) { QFAIL(qPrintable(t + u' ' + x)); });
        w.show();
        QVERIFY(!w.archiveActions()->saveAction()->isEnabled()); // nothing to save yet
        QVERIFY(openAndWait(w, { m_logA }));
        QVERIFY(w.archiveActions()->saveAction()->isEnabled());
        const qint64 id = saveThroughMenu(w, QStringLiteral("粤B·12345"), QStringLiteral("LSVAB4187E2012345"));
        QCOMPARE(id, qint64(1));
        QVERIFY(w.archiveActions()->sessionArchived());
        // What the session showed when it was saved.
        const QJsonObject before = core::analysisToJson(w.session().sources().front().analysis);

        // The archive holds it, with the record printed then.
        {
            auto a = Archive::open(m_folder);
            QVERIFY(a);
            auto v = (*a)->version(1);
            QVERIFY(v);
            QCOMPARE(v->meta().value(QLatin1String("plate")).toString(), QStringLiteral("粤B·12345"));
            QVERIFY(v->record());
            QVERIFY((*a)->fileBytes(*v->record())->startsWith("%PDF"));
            QCOMPARE((*a)->fileBytes(v->files[0]).value(), readAll(m_logA));
        }

        // A new session, then the test opened from the Archive window.
        w.newSession();
        QCOMPARE(w.session().sources().size(), std::size_t(0));
        ArchiveWindow *aw = openWindow(w);
        QCOMPARE(listedIds(*aw), QList<qint64>({ 1 }));
        QVERIFY(select(aw, 1));
        QSignalSpy loaded(&w, &MainWindow::loadingFinished);
        aw->openCurrent();
        QVERIFY(loaded.wait(30000));
        QCOMPARE(w.session().sources().size(), std::size_t(1));
        QVERIFY2(w.reopenFindings().isEmpty(), qPrintable(w.reopenFindings().join(u'\n')));
        const QJsonObject after = core::analysisToJson(w.session().sources().front().analysis);
        QCOMPARE(QJsonDocument(after).toJson(QJsonDocument::Compact),
                 QJsonDocument(before).toJson(QJsonDocument::Compact));
        // ... and those are the archived figures, to the last digit.
        QJsonObject archived = aw->currentVersion()->analysis().at(0).toObject();
        for (const char *k : { "source", "format", "rejected_messages" })
            archived.remove(QLatin1String(k));
        QCOMPARE(QJsonDocument(after).toJson(QJsonDocument::Compact),
                 QJsonDocument(archived).toJson(QJsonDocument::Compact));
        QCOMPARE(w.session().form.plate, QStringLiteral("粤B·12345"));
        QVERIFY(w.windowTitle().contains(QStringLiteral("Archived test 1")));
        QCOMPARE(w.runModel()->rowCount(), 2);
    }

    // ---- The list: newest first, search as you type, filters, off the GUI thread ---------
    void listSearchAndFilters()
    {
        const QString folder = freshFolder();
        {
            auto a = Archive::open(folder);
            QVERIFY(a);
            const QDateTime t0(QDate(2025, 3, 14), QTime(9, 15));
            const struct {
                const char *plate, *vin, *op, *make;
                int day;
                QString log;
            } tests[] = {
                { "粤B·12345", "LSVAB4187E2012345", "张伟", "Demo sedan", 14, m_logA },
                { "鄂A·D6789", "LFV2A21K6A3000001", "王芳", "Demo van", 20, m_logB },
                { "川C·00077", "LGBH52E05KY000777", "张伟", "Demo truck", 2, m_logA },
            };
            for (const auto &t : tests) {
                const core::Session s = test::sessionOf(
                    { { QFileInfo(t.log).fileName(), readAll(t.log) } },
                    test::formFor(QString::fromUtf8(t.plate), QString::fromLatin1(t.vin),
                                  QString::fromUtf8(t.op), QDateTime(QDate(2025, 3, t.day), QTime(9, 0)),
                                  QString::fromLatin1(t.make)));
                QVERIFY((*a)->add(newTestFromSession(s, {}, "%PDF-1.4 x", QStringLiteral("en"))));
            }
        }
        ArchiveWindow aw;
        QSignalSpy listed(&aw, &ArchiveWindow::listed);
        aw.setFolder(folder);
        // The query runs on the worker's thread: nothing is listed before the event loop runs.
        QCOMPARE(aw.model()->rowCount(), 0);
        QVERIFY(listed.wait(10000));
        QCOMPARE(listedIds(aw), QList<qint64>({ 2, 1, 3 })); // 20, 14, 2 March
        QThread *jobThread = nullptr;
        bool reported = false;
        aw.worker()->post<QThread *>(&aw, [](const ui::ArchiveWorker::Access &) { return QThread::currentThread(); },
                                     [&](QThread *t) { jobThread = t; reported = true; });
        QTRY_VERIFY(reported);
        QVERIFY(jobThread != QThread::currentThread());
        QCOMPARE(jobThread, aw.worker()->thread());

        aw.show();
        // Typed, as the operator types: the list follows.
        aw.searchEdit()->setFocus();
        listed.clear();
        type(aw.searchEdit(), QStringLiteral("张伟"));
        QTRY_COMPARE_WITH_TIMEOUT(listedIds(aw), QList<qint64>({ 1, 3 }), 10000);
        aw.searchEdit()->clear();
        QTest::keyClicks(aw.searchEdit(), QStringLiteral("van"));
        QTRY_COMPARE_WITH_TIMEOUT(listedIds(aw), QList<qint64>({ 2 }), 10000);
        aw.setSearchText(QStringLiteral("粤B 12345")); // a plate typed without its dot
        QTRY_COMPARE_WITH_TIMEOUT(listedIds(aw), QList<qint64>({ 1 }), 10000);
        aw.setSearchText(QStringLiteral("LGBH"));
        QTRY_COMPARE_WITH_TIMEOUT(listedIds(aw), QList<qint64>({ 3 }), 10000);
        aw.setSearchText(QString());
        QTRY_COMPARE_WITH_TIMEOUT(listedIds(aw), QList<qint64>({ 2, 1, 3 }), 10000);
        // Date range.
        aw.fromEdit()->setDate(QDate(2025, 3, 10));
        aw.toEdit()->setDate(QDate(2025, 3, 14));
        aw.fromCheck()->setChecked(true);
        aw.toCheck()->setChecked(true);
        QTRY_COMPARE_WITH_TIMEOUT(listedIds(aw), QList<qint64>({ 1 }), 10000);
        aw.fromCheck()->setChecked(false);
        aw.toCheck()->setChecked(false);
        QTRY_COMPARE_WITH_TIMEOUT(listedIds(aw), QList<qint64>({ 2, 1, 3 }), 10000);
        // Verdict: the second test fails (MFDD about 5 m/s^2).
        aw.verdictFilter()->setCurrentIndex(aw.verdictFilter()->findData(QStringLiteral("fail")));
        QTRY_COMPARE_WITH_TIMEOUT(listedIds(aw), QList<qint64>({ 2 }), 10000);
        aw.verdictFilter()->setCurrentIndex(aw.verdictFilter()->findData(QStringLiteral("pass")));
        QTRY_COMPARE_WITH_TIMEOUT(listedIds(aw), QList<qint64>({ 1, 3 }), 10000);
        QCOMPARE(aw.model()->data(aw.model()->index(0, ui::ArchiveListModel::ColVerdict), Qt::DisplayRole).toString(),
                 QStringLiteral("Pass"));
    }

    // ---- Reprint, export, void, amend ------------------------------------------------------
    void reprintExportVoidAndAmend()
    {
        QVERIFY(!m_folder.isEmpty()); // the archive of the first test
        QSettings().setValue(QStringLiteral("archive/location"), m_folder);
        MainWindow w;
        w.show();
        QVERIFY(openAndWait(w, { m_logB }));
        QCOMPARE(saveThroughMenu(w, QStringLiteral("鄂A·D6789"), QStringLiteral("LFV2A21K6A3000001")), qint64(2));
        ArchiveWindow *aw = openWindow(w);
        QStringList errors;
        aw->setErrorReporter([&](const QString &t, const QString &x) { errors << t + u' ' + x; });
        QVERIFY(select(aw, 1));
        QByteArray stored;
        {
            auto a = Archive::open(m_folder);
            stored = (*a)->fileBytes(*(*a)->version(1)->record()).value();
        }
        // Reprint: the archived PDF itself, to a file and through the print service (a stand-in
        // lp that keeps what it is given).
        QSignalSpy printed(aw, &ArchiveWindow::printed);
        const QString toFile = m_tmp.filePath(QStringLiteral("reprint.pdf"));
        aw->reprintCurrent(QString(), 1, toFile);
        QVERIFY(printed.wait(10000));
        QCOMPARE(readAll(toFile), stored);
        const QString bin = m_tmp.filePath(QStringLiteral("bin"));
        QVERIFY(QDir().mkpath(bin));
        const QString got = m_tmp.filePath(QStringLiteral("lp-got.pdf"));
        const QString args = m_tmp.filePath(QStringLiteral("lp-args.txt"));
        QVERIFY(!writeFile(bin + QStringLiteral("/lp"),
                           QStringLiteral("#!/bin/sh\necho \"$@\" > '%1'\nfor last; do :; done\ncp \"$last\" '%2'\n")
                               .arg(args, got).toUtf8()).isEmpty());
        QVERIFY(QFile::setPermissions(bin + QStringLiteral("/lp"), QFileDevice::ReadOwner | QFileDevice::ExeOwner));
        const QByteArray path = qgetenv("PATH");
        qputenv("PATH", QFile::encodeName(bin) + ':' + path);
        printed.clear();
        aw->reprintCurrent(QStringLiteral("lane-printer"), 2);
        const bool sent = printed.wait(10000);
        qputenv("PATH", path);
        QVERIFY(sent);
        QCOMPARE(readAll(got), stored);
        QVERIFY(readAll(args).startsWith("-d lane-printer -n 2 -t "));

        // Export: the logs byte for byte, record.pdf, results.json.
        QSignalSpy exported(aw, &ArchiveWindow::exported);
        const QString dir = m_tmp.filePath(QStringLiteral("export"));
        aw->exportCurrent(dir);
        QVERIFY(exported.wait(10000));
        QCOMPARE(readAll(dir + QStringLiteral("/lane2-0915.csv")), readAll(m_logA));
        QCOMPARE(readAll(dir + QStringLiteral("/record.pdf")), stored);
        QCOMPARE(QJsonDocument::fromJson(readAll(dir + QStringLiteral("/results.json"))).object()
                     .value(QLatin1String("runs")).toArray().size(), 2);

        // Void test 2, with a reason.
        QVERIFY(select(aw, 2));
        QSignalSpy changed(aw, &ArchiveWindow::changed);
        aw->voidCurrent(QStringLiteral("踏板开关线松动"), QStringLiteral("李娜"));
        QVERIFY(changed.wait(10000));
        QTRY_VERIFY_WITH_TIMEOUT(aw->currentVersion() && aw->currentVersion()->id == 2
                                     && aw->currentVersion()->voided, 10000);
        QCOMPARE(aw->currentVersion()->voided->reason, QStringLiteral("踏板开关线松动"));
        QVERIFY(aw->details()->toPlainText().contains(QStringLiteral("踏板开关线松动")));
        QVERIFY(aw->model()->testAt(aw->model()->rowOfId(2))->voided);

        // Amend test 1: a corrected plate; a new version replaces it, the old one stays.
        QVERIFY(select(aw, 1));
        auto form = archive::metaToForm(aw->currentVersion()->meta());
        QVERIFY(form);
        core::InspectionForm corrected = form->first;
        corrected.plate = QStringLiteral("粤B·12354");
        changed.clear();
        aw->amendCurrent(corrected, form->second, QStringLiteral("plate misread"), QStringLiteral("李娜"));
        QVERIFY(changed.wait(30000));
        QVERIFY2(errors.isEmpty(), qPrintable(errors.join(u'\n')));
        const qint64 amended = changed.first().first().toLongLong();
        QCOMPARE(amended, qint64(3));
        QTRY_VERIFY_WITH_TIMEOUT(aw->currentVersion() && aw->currentVersion()->id == 3, 10000);
        QCOMPARE(aw->currentVersion()->previousId, std::optional<qint64>(1));
        QCOMPARE(aw->currentVersion()->meta().value(QLatin1String("plate")).toString(), QStringLiteral("粤B·12354"));
        QVERIFY(!listedIds(*aw).contains(1)); // the list shows tests by their current version
        auto a = Archive::open(m_folder);
        QCOMPARE((*a)->version(1)->replacedBy, std::optional<qint64>(3));
        QCOMPARE((*a)->version(1)->meta().value(QLatin1String("plate")).toString(), QStringLiteral("粤B·12345"));
        // The amended figures: the same logs, the same conditions.
        QCOMPARE(QJsonDocument((*a)->version(3)->runs()).toJson(), QJsonDocument((*a)->version(1)->runs()).toJson());
        QVERIFY((*a)->version(3)->record()->sha256Hex != (*a)->version(1)->record()->sha256Hex);
        QVERIFY((*a)->verify().intact());
    }

    // ---- Earlier tests of the same vehicle; the offer after an export ----------------------
    void earlierTestsOfTheVehicleAreOffered()
    {
        useFreshArchive();
        MainWindow w;
        w.show();
        QVERIFY(openAndWait(w, { m_logA }));
        ArchiveActions *actions = w.archiveActions();
        QSignalSpy looked(actions, &ArchiveActions::earlierTestsLookedUp);
        QCOMPARE(saveThroughMenu(w, QStringLiteral("粤B·12345"), QString()), qint64(1));
        QVERIFY(looked.count() > 0 || looked.wait(10000));
        QCOMPARE(actions->earlierTests(), 0);
        QVERIFY(actions->vehicleHint()->isHidden());
        // The same vehicle tested again: its earlier test is offered on saving...
        w.newSession();
        QVERIFY(openAndWait(w, { m_logA }));
        looked.clear();
        // (The same logs as test 1 with another form: a new test, not its amendment.)
        actions->setChoiceAsker([](const QString &, const QString &, const QStringList &) { return 0; });
        QCOMPARE(saveThroughMenu(w, QStringLiteral("粤B12345"), QString()), qint64(2));
        QTRY_COMPARE_WITH_TIMEOUT(actions->earlierTests(), 1, 10000);
        QVERIFY(!actions->vehicleHint()->isHidden());
        QVERIFY(actions->vehicleHint()->text().contains(QStringLiteral("1 earlier test of this vehicle")));
        // ... and when its plate is typed into a new session's form.
        w.newSession();
        looked.clear();
        type(w.formWidget()->plateEdit(), QStringLiteral("粤b·12345"));
        QTRY_COMPARE_WITH_TIMEOUT(actions->earlierTests(), 2, 10000);
        // Following the note opens the Archive window on that vehicle.
        emit actions->vehicleHint()->linkActivated(QStringLiteral("#"));
        ArchiveWindow *aw = actions->archiveWindow();
        QVERIFY(aw && aw->isVisible());
        QTRY_COMPARE_WITH_TIMEOUT(listedIds(*aw), QList<qint64>({ 2, 1 }), 10000);
    }

    // ---- Saving twice: one test; a changed test: a new test or an amendment --------------
    void savingTheSameTestTwiceIsOneTest()
    {
        const QString folder = useFreshArchive();
        MainWindow w;
        w.setErrorReporter([](const QString &, const QString &) {});
        w.show();
        QVERIFY(openAndWait(w, { m_logB }));
        ArchiveActions *actions = w.archiveActions();
        QCOMPARE(saveThroughMenu(w, QStringLiteral("鄂A·D6789"), QStringLiteral("LFV2A21K6A3000001")), qint64(1));
        QStringList offered;
        int answer = -1;
        actions->setChoiceAsker([&](const QString &, const QString &text, const QStringList &choices) {
            offered = choices;
            offered.prepend(text);
            return answer;
        });
        actions->setTextAsker([](const QString &, const QString &) { return std::optional<QString>(QStringLiteral("VIN misread")); });
        // The same logs and form again: refused, saying which test holds them.
        QSignalSpy failed(actions, &ArchiveActions::failed);
        QSignalSpy saved(actions, &ArchiveActions::saved);
        actions->saveAction()->trigger();
        QVERIFY(failed.wait(30000));
        QVERIFY2(failed.first().at(1).toString().contains(QStringLiteral("already archived as test 1")),
                 qPrintable(failed.first().at(1).toString()));
        QVERIFY(offered.isEmpty());
        QCOMPARE(saved.count(), 0);

        // Changed since: offered as a new test or as the amendment of test 1; cancelled, nothing.
        core::InspectionForm f = w.session().form;
        f.vin = QStringLiteral("LFV2A21K6A3000002");
        w.formWidget()->setForm(f);
        emit w.formWidget()->formChanged();
        actions->saveAction()->trigger();
        QTRY_VERIFY_WITH_TIMEOUT(!offered.isEmpty(), 30000);
        QCOMPARE(offered.mid(1), QStringList({ QStringLiteral("Save as a new test"), QStringLiteral("Amend test 1") }));
        QVERIFY(offered.first().contains(QStringLiteral("archived as test 1")));
        QTest::qWait(200);
        QCOMPARE(saved.count(), 0);
        // The amendment: version 2 of the test, its record naming the record it replaces.
        answer = 1;
        offered.clear();
        actions->saveAction()->trigger();
        QVERIFY(saved.wait(30000));
        const qint64 amended = saved.first().first().toLongLong();
        QCOMPARE(amended, qint64(2));
        {
            auto a = Archive::open(folder);
            QVERIFY(a);
            auto v1 = (*a)->version(1);
            auto v2 = (*a)->version(2);
            QCOMPARE(v2->previousId, std::optional<qint64>(1));
            QCOMPARE(v2->json.value(QLatin1String("amendment")).toObject().value(QLatin1String("reason")).toString(),
                     QStringLiteral("VIN misread"));
            auto rec = core::parseRecordJson(core::extractRecordJson((*a)->fileBytes(*v2->record()).value()));
            QVERIFY(rec && rec->amendment);
            QVERIFY(!v1->recordNumber().isEmpty());
            QCOMPARE(rec->amendment->replacesNumber, v1->recordNumber());
            QCOMPARE(rec->amendment->reason, QStringLiteral("VIN misread"));
            QCOMPARE(rec->number, v2->recordNumber());
            QVERIFY(rec->number != v1->recordNumber());
        }
        // Changed again, saved as a new test: a test of its own.
        f.vin = QStringLiteral("LFV2A21K6A3000003");
        w.formWidget()->setForm(f);
        emit w.formWidget()->formChanged();
        answer = 0;
        saved.clear();
        actions->saveAction()->trigger();
        QVERIFY(saved.wait(30000));
        QCOMPARE(offered.mid(1).value(1), QStringLiteral("Amend test 2"));
        auto a = Archive::open(folder);
        auto v3 = (*a)->version(saved.first().first().toLongLong());
        QVERIFY(v3);
        QVERIFY(!v3->previousId);
        QCOMPARE(int((*a)->list({})->size()), 2);
    }

    // ---- A void test's reprint: said first, marked VOID ------------------------------------
    void reprintOfAVoidTestWarnsFirst()
    {
        const QString folder = useFreshArchive();
        MainWindow w;
        w.show();
        QVERIFY(openAndWait(w, { m_logB }));
        QCOMPARE(saveThroughMenu(w, QStringLiteral("鄂A·D6789"), QStringLiteral("LFV2A21K6A3000001")), qint64(1));
        ArchiveWindow *aw = openWindow(w);
        QStringList errors;
        aw->setErrorReporter([&](const QString &t, const QString &x) { errors << t + u' ' + x; });
        QStringList asked;
        bool goOn = false;
        aw->setQuestionAsker([&](const QString &t, const QString &text) {
            asked << t + u'\n' + text;
            return goOn;
        });
        QVERIFY(select(aw, 1));
        QByteArray stored;
        {
            auto a = Archive::open(folder);
            stored = (*a)->fileBytes(*(*a)->version(1)->record()).value();
        }
        // A valid test reprints without a question.
        QSignalSpy printed(aw, &ArchiveWindow::printed);
        const QString valid = m_tmp.filePath(QStringLiteral("valid-reprint.pdf"));
        aw->reprintCurrent(QString(), 1, valid);
        QVERIFY(printed.wait(10000));
        QVERIFY(asked.isEmpty());
        QCOMPARE(readAll(valid), stored);

        QSignalSpy changed(aw, &ArchiveWindow::changed);
        aw->voidCurrent(QStringLiteral("踏板开关线松动"), QStringLiteral("李娜"));
        QVERIFY(changed.wait(10000));
        QTRY_VERIFY_WITH_TIMEOUT(aw->currentVersion() && aw->currentVersion()->voided, 10000);
        // Said before printing; declined, nothing is printed.
        printed.clear();
        const QString toFile = m_tmp.filePath(QStringLiteral("void-reprint.pdf"));
        aw->reprintCurrent(QString(), 1, toFile);
        QCOMPARE(asked.size(), 1);
        QVERIFY(asked.first().contains(QStringLiteral("void")));
        QVERIFY(asked.first().contains(QStringLiteral("踏板开关线松动")));
        QVERIFY(asked.first().contains(QStringLiteral("李娜")));
        QTest::qWait(300);
        QCOMPARE(printed.count(), 0);
        QVERIFY(!QFileInfo::exists(toFile));
        // Accepted: printed anew, marked void, naming the record as issued.
        goOn = true;
        aw->reprintCurrent(QString(), 1, toFile);
        QVERIFY(printed.wait(30000));
        QVERIFY2(errors.isEmpty(), qPrintable(errors.join(u'\n')));
        const QByteArray reprint = readAll(toFile);
        QVERIFY(reprint != stored);
        auto rec = core::parseRecordJson(core::extractRecordJson(reprint));
        auto original = core::parseRecordJson(core::extractRecordJson(stored));
        QVERIFY(rec && original && rec->voided);
        QCOMPARE(rec->voided->reason, QStringLiteral("踏板开关线松动"));
        QCOMPARE(rec->voided->by, QStringLiteral("李娜"));
        QCOMPARE(rec->voided->recordNumber, original->number);
        QCOMPARE(rec->language, original->language);
        // The archive keeps the record as issued.
        auto a = Archive::open(folder);
        QCOMPARE((*a)->fileBytes(*(*a)->version(1)->record()).value(), stored);
        // In Chinese too.
        ui::Language::set(QStringLiteral("zh_CN"));
        asked.clear();
        goOn = false;
        aw->reprintCurrent(QString(), 1, toFile);
        QCOMPARE(asked.size(), 1);
        QVERIFY2(asked.first().contains(QStringLiteral("作废")), qPrintable(asked.first()));
        ui::Language::set(QStringLiteral("en"));
    }

    // A void test opened again in the session: it says so, and nothing printed from it passes
    // for a valid record.
    void aVoidTestOpenedInTheSessionPrintsMarkedVoid()
    {
        useFreshArchive();
        MainWindow w;
        w.show();
        QVERIFY(openAndWait(w, { m_logB }));
        QCOMPARE(saveThroughMenu(w, QStringLiteral("鄂A·V0001"), QStringLiteral("LFV2A21K6A3000002")), qint64(1));
        ArchiveWindow *aw = openWindow(w);
        QVERIFY(select(aw, 1));
        ui::ReportActions *report = w.findChild<ui::ReportActions *>();
        QVERIFY(report);
        // Before the void: the session opened from the test prints an ordinary record.
        w.newSession();
        QSignalSpy loaded(&w, &MainWindow::loadingFinished);
        aw->openCurrent();
        QVERIFY(loaded.wait(30000));
        QVERIFY(!w.windowTitle().contains(QStringLiteral("void")));
        QVERIFY(!report->record().voided);
        QVERIFY(!w.findChild<QMessageBox *>(QStringLiteral("brakelabVoidNotice")));

        QSignalSpy changed(aw, &ArchiveWindow::changed);
        aw->voidCurrent(QStringLiteral("车辆识别代号与行驶证不符"), QStringLiteral("李娜"));
        QVERIFY(changed.wait(10000));
        QTRY_VERIFY_WITH_TIMEOUT(aw->currentVersion() && aw->currentVersion()->voided, 10000);
        loaded.clear();
        aw->openCurrent();
        QVERIFY(loaded.wait(30000));
        QVERIFY2(w.windowTitle().contains(QStringLiteral("Archived test 1 (void)")), qPrintable(w.windowTitle()));
        auto *notice = w.findChild<QMessageBox *>(QStringLiteral("brakelabVoidNotice"));
        QVERIFY(notice);
        QVERIFY(notice->text().contains(QStringLiteral("车辆识别代号与行驶证不符")));
        QVERIFY(notice->text().contains(QStringLiteral("李娜")));
        notice->close();
        // The exported record carries the void mark of the record as it was issued.
        const QString pdf = m_tmp.filePath(QStringLiteral("void-from-session.pdf"));
        QString error;
        QVERIFY2(report->exportPdf(pdf, &error), qPrintable(error));
        auto rec = core::parseRecordJson(core::extractRecordJson(readAll(pdf)));
        QVERIFY(rec && rec->voided);
        QCOMPARE(rec->voided->reason, QStringLiteral("车辆识别代号与行驶证不符"));
        QCOMPARE(rec->voided->by, QStringLiteral("李娜"));
        auto a = Archive::open(QSettings().value(QStringLiteral("archive/location")).toString());
        QVERIFY(a);
        auto issued = core::parseRecordJson(core::extractRecordJson((*a)->fileBytes(*(*a)->version(1)->record()).value()));
        QVERIFY(issued);
        QCOMPARE(rec->voided->recordNumber, issued->number);
        // ... and is not offered to the archive as a new test.
        int offered = 0;
        w.archiveActions()->setQuestionAsker([&](const QString &, const QString &) {
            ++offered;
            return false;
        });
        // (changed since it was archived: the VIN corrected, as the void's reason asks)
        core::InspectionForm f = w.session().form;
        f.vin = QStringLiteral("LFV2A21K6A3000003");
        w.formWidget()->setForm(f);
        emit w.formWidget()->formChanged();
        QVERIFY(!w.archiveActions()->sessionArchived());
        emit report->exported(pdf);
        QCOMPARE(offered, 0);
        // A new session is an ordinary one again.
        w.newSession();
        QVERIFY(!w.windowTitle().contains(QStringLiteral("void")));
        QVERIFY(!report->record().voided);
    }

    void exportingTheRecordOffersToArchive()
    {
        const QString folder = useFreshArchive();
        MainWindow w;
        w.show();
        QVERIFY(openAndWait(w, { m_logB }));
        ui::ReportActions *report = w.findChild<ui::ReportActions *>();
        QVERIFY(report);
        report->setFileNameProvider([this](const QString &, const QString &, const QString &) {
            return m_tmp.filePath(QStringLiteral("exported.pdf"));
        });
        QStringList asked;
        w.archiveActions()->setQuestionAsker([&](const QString &t, const QString &) {
            asked << t;
            return true;
        });
        QSignalSpy saved(w.archiveActions(), &ArchiveActions::saved);
        report->exportPdfAction()->trigger();
        QCOMPARE(asked.size(), 1);
        QVERIFY(saved.wait(30000));
        // Exported again without a change: already archived, not offered again.
        report->exportPdfAction()->trigger();
        QCOMPARE(asked.size(), 1);
        auto a = Archive::open(folder);
        QCOMPARE(int((*a)->list({})->size()), 1);
    }

    void anArchiveFolderThatIsNoArchiveIsReported()
    {
        const QString bad = m_tmp.filePath(QStringLiteral("not-an-archive"));
        QVERIFY(QDir().mkpath(bad));
        QVERIFY(!writeFile(bad + QStringLiteral("/archive.sqlite"), QByteArray(4096, 'x')).isEmpty());
        QSettings().setValue(QStringLiteral("archive/location"), bad);
        MainWindow w;
        QStringList errors;
        w.setErrorReporter([&](const QString &t, const QString &x) { errors << t + u'\n' + x; });
        w.show();
        QVERIFY(openAndWait(w, { m_logB }));
        QSignalSpy failed(w.archiveActions(), &ArchiveActions::failed);
        w.archiveActions()->saveAction()->trigger();
        QVERIFY(failed.wait(10000));
        QCOMPARE(errors.size(), 1);
        QVERIFY2(errors.first().startsWith(QStringLiteral("Cannot save to the archive\nThe archive folder holds a file "
                                                          "that is not a BrakeLab archive")),
                 qPrintable(errors.first()));
        QVERIFY(w.archiveActions()->saveAction()->isEnabled()); // the operator may try again
    }

    /// The technical line of an archive error is worded in the interface's language: in Chinese
    /// it names the file and what is wrong without English words (the save dialog and the
    /// Archive window); with BRAKELAB_SHOT_DIR set, the save dialog is grabbed to PNG.
    void errorDetailsInTheInterfacesLanguage()
    {
        // Latin words left once the names are taken out (BrakeLab is a name too).
        auto foreign = [](QString text, const QStringList &names) {
            for (const QString &n : names)
                text.remove(n);
            text.remove(QStringLiteral("BrakeLab"));
            QStringList words;
            static const QRegularExpression word(QStringLiteral("[A-Za-z]{2,}"));
            for (auto it = word.globalMatch(text); it.hasNext();)
                words << it.next().captured();
            return words;
        };
        const QString bad = m_tmp.filePath(QStringLiteral("not-an-archive-zh"));
        QVERIFY(QDir().mkpath(bad));
        QVERIFY(
            !writeFile(bad + QStringLiteral("/archive.sqlite"), QByteArray(4096, 'x')).isEmpty());
        const QString db = QDir::toNativeSeparators(bad + QStringLiteral("/archive.sqlite"));
        QSettings().setValue(QStringLiteral("archive/location"), bad);
        for (const QString &lang : { QStringLiteral("en"), QStringLiteral("zh_CN") }) {
            ui::Language::set(lang);
            MainWindow w;
            w.resize(1366, 768);
            w.show();
            QVERIFY(openAndWait(w, { m_logB }));
            QSignalSpy failed(w.archiveActions(), &ArchiveActions::failed);
            w.archiveActions()->saveAction()->trigger(); // the default reporter: a message box
            QVERIFY(failed.wait(10000));
            QMessageBox *box = nullptr;
            for (int i = 0; i < 50 && !box; ++i) {
                for (QWidget *tw : QApplication::topLevelWidgets())
                    if (auto *b = qobject_cast<QMessageBox *>(tw); b && b->isVisible())
                        box = b;
                if (!box)
                    QTest::qWait(20);
            }
            QVERIFY(box);
            const QString text = box->windowTitle() + u'\n' + box->text();
            QVERIFY2(text.contains(db), qPrintable(text));
            if (lang == QLatin1String("en")) {
                QVERIFY2(text.contains(db + QStringLiteral(" is not a BrakeLab archive (")),
                    qPrintable(text));
            } else {
                QVERIFY2(
                    text.contains(db + QStringLiteral(" 不是 BrakeLab 档案。")), qPrintable(text));
                QVERIFY2(foreign(text, { db }).isEmpty(), qPrintable(text));
            }
            const QString shots = qEnvironmentVariable("BRAKELAB_SHOT_DIR");
            if (!shots.isEmpty()) {
                QCoreApplication::processEvents();
                box->grab().save(
                    QDir(shots).filePath(QStringLiteral("archive_save_error_%1.png").arg(lang)));
            }
            box->close();
        }

        // The Archive window: an export into a folder that cannot be created.
        ui::Language::set(QStringLiteral("en"));
        useFreshArchive();
        MainWindow w;
        w.show();
        QVERIFY(openAndWait(w, { m_logB }));
        QCOMPARE(
            saveThroughMenu(w, QStringLiteral("鄂A·D6790"), QStringLiteral("LFV2A21K6A3000002")),
            qint64(1));
        ArchiveWindow *aw = openWindow(w);
        QStringList errors;
        aw->setErrorReporter([&](const QString &t, const QString &x) { errors << t + u'\n' + x; });
        QVERIFY(select(aw, 1));
        const QString blocker = writeFile(m_tmp.filePath(QStringLiteral("a-file")), "x");
        QVERIFY(!blocker.isEmpty());
        const QString target = QDir::toNativeSeparators(blocker + QStringLiteral("/export"));
        for (const QString &lang : { QStringLiteral("en"), QStringLiteral("zh_CN") }) {
            ui::Language::set(lang);
            errors.clear();
            aw->exportCurrent(target);
            QTRY_COMPARE_WITH_TIMEOUT(errors.size(), 1, 10000);
            const QString text = errors.first();
            QVERIFY2(text.contains(target), qPrintable(text));
            if (lang == QLatin1String("en")) {
                QVERIFY2(
                    text.contains(QStringLiteral("cannot create ") + target), qPrintable(text));
            } else {
                QVERIFY2(
                    text.contains(QStringLiteral("无法创建文件夹 ") + target), qPrintable(text));
                QVERIFY2(foreign(text, { target }).isEmpty(), qPrintable(text));
            }
        }
        ui::Language::set(QStringLiteral("en"));
    }

    /// An archived test whose form cannot be read (changed behind the archive's back) is refused
    /// with the key that is wrong, in the interface's language.
    void anUnreadableArchivedFormIsNamed()
    {
        const QString folder = useFreshArchive();
        {
            MainWindow w;
            w.show();
            QVERIFY(openAndWait(w, { m_logB }));
            QCOMPARE(saveThroughMenu(
                         w, QStringLiteral("鄂A·D6791"), QStringLiteral("LFV2A21K6A3000003")),
                qint64(1));
        }
        QCOMPARE(test::tamper(folder,
                     { QStringLiteral("DROP TRIGGER versions_no_update"),
                         QStringLiteral("UPDATE versions SET content = json_set(content, "
                                        "'$.meta.wind_speed_ms', 'calm') WHERE id = 1") }),
            QString());
        MainWindow w;
        w.show();
        ArchiveWindow *aw = openWindow(w);
        QStringList errors;
        aw->setErrorReporter([&](const QString &t, const QString &x) { errors << t + u'\n' + x; });
        QVERIFY(select(aw, 1));
        for (const QString &lang : { QStringLiteral("en"), QStringLiteral("zh_CN") }) {
            ui::Language::set(lang);
            errors.clear();
            aw->openCurrent();
            QTRY_COMPARE_WITH_TIMEOUT(errors.size(), 1, 10000);
            const QString text = errors.first();
            if (lang == QLatin1String("en")) {
                QVERIFY2(
                    text.contains(QStringLiteral("form.wind_speed_ms must be a number or empty.")),
                    qPrintable(text));
            } else {
                QVERIFY2(text.contains(QStringLiteral("无法读取这项检验存档的检验记录表或设置。")),
                    qPrintable(text));
                QVERIFY2(text.contains(QStringLiteral("form.wind_speed_ms 必须是数值或空值。")),
                    qPrintable(text));
                QString rest = text;
                rest.remove(QStringLiteral("form.wind_speed_ms"));
                QVERIFY2(!rest.contains(QRegularExpression(QStringLiteral("[A-Za-z]{2,}"))),
                    qPrintable(text));
            }
        }
        ui::Language::set(QStringLiteral("en"));
    }

    // ---- The dialogs: a void needs a reason, so does an amendment ----------------------------
    void voidAndAmendDialogs()
    {
        QVERIFY(!m_folder.isEmpty());
        ArchiveWindow aw;
        QSignalSpy listed(&aw, &ArchiveWindow::listed);
        aw.setFolder(m_folder);
        QVERIFY(listed.wait(10000));
        aw.show();
        QTRY_VERIFY_WITH_TIMEOUT(aw.currentVersion().has_value(), 10000);
        const qint64 id = aw.currentId();
        QVERIFY(!aw.currentVersion()->voided && !aw.currentVersion()->replacedBy);
        aw.setQuestionAsker([](const QString &, const QString &) { return true; });
        auto button = [&aw](const QString &text) -> QPushButton * {
            for (QPushButton *b : aw.findChildren<QPushButton *>())
                if (b->text() == text)
                    return b;
            return nullptr;
        };
        for (const QString &which : { QStringLiteral("&Void…"), QStringLiteral("&Amend…") }) {
            QPushButton *open = button(which);
            QVERIFY(open && open->isEnabled());
            bool seen = false, okBefore = true, okAfter = false;
            QTimer::singleShot(200, &aw, [&] {
                auto *dlg = qobject_cast<QDialog *>(QApplication::activeModalWidget());
                if (!dlg)
                    return;
                seen = true;
                QPushButton *ok = nullptr;
                for (QDialogButtonBox *box : dlg->findChildren<QDialogButtonBox *>())
                    ok = box->button(QDialogButtonBox::Ok);
                okBefore = ok && ok->isEnabled();
                dlg->grab().save(QStringLiteral(BRAKELAB_BINARY_DIR "/archive_dialog_%1.png")
                                     .arg(which.mid(1, 4).toLower()));
                // The reason: a text box (void) or the line "Reason for the amendment".
                if (auto *text = dlg->findChild<QPlainTextEdit *>())
                    text->setPlainText(QStringLiteral("test"));
                else
                    for (QLineEdit *e : dlg->findChildren<QLineEdit *>())
                        if (e->text().isEmpty() && !e->isReadOnly() && e->parent() == dlg)
                            e->setText(QStringLiteral("test"));
                okAfter = ok && ok->isEnabled();
                dlg->reject(); // nothing is saved
            });
            open->click();
            QVERIFY(seen);
            QVERIFY2(!okBefore, "the dialog accepts without a reason");
            QVERIFY(okAfter);
        }
        // Cancelled: the test is unchanged.
        auto a = Archive::open(m_folder);
        QVERIFY(!(*a)->version(id)->voided && !(*a)->version(id)->replacedBy);
    }

    // ---- The amend dialog keeps what was typed until the operator lets it go ---------------
    void amendDialogAsksBeforeDroppingEdits()
    {
        QVERIFY(!m_folder.isEmpty());
        QSettings().remove(QStringLiteral("archive/operator")); // nobody remembered
        ArchiveWindow aw;
        QSignalSpy listed(&aw, &ArchiveWindow::listed);
        aw.setFolder(m_folder);
        QVERIFY(listed.wait(10000));
        aw.show();
        QTRY_VERIFY_WITH_TIMEOUT(aw.currentVersion().has_value(), 10000);
        const QString formOperator
            = aw.currentVersion()->meta().value(QLatin1String("operator")).toString();
        QVERIFY(!formOperator.isEmpty());
        QVERIFY(formOperator != archive::systemLogin());
        QStringList asked;
        bool discard = false;
        aw.setQuestionAsker([&](const QString &, const QString &text) {
            asked << text;
            return discard;
        });
        QPushButton *amend = nullptr;
        for (QPushButton *b : aw.findChildren<QPushButton *>())
            if (b->text() == QStringLiteral("&Amend…"))
                amend = b;
        QVERIFY(amend && amend->isEnabled());
        QString amendedBy;
        bool openAfterFirstEscape = false, closedAfterSecond = false, seen = false;
        QTimer::singleShot(200, &aw, [&] {
            auto *dlg = qobject_cast<QDialog *>(QApplication::activeModalWidget());
            if (!dlg)
                return;
            seen = true;
            // The line edits of the dialog itself (not the form's): station, reviewer, reason,
            // amended by.
            QList<QLineEdit *> own;
            for (QLineEdit *e : dlg->findChildren<QLineEdit *>())
                if (e->parent() == dlg)
                    own << e;
            if (own.size() == 4)
                amendedBy = own[3]->text();
            // An edit of the form: Escape asks, and "no" keeps the dialog open.
            auto *form = dlg->findChild<ui::InspectionFormWidget *>();
            if (!form)
                return;
            form->plateEdit()->setText(QStringLiteral("粤B·99999"));
            QTest::keyClick(dlg, Qt::Key_Escape);
            openAfterFirstEscape = dlg->isVisible();
            discard = true;
            QTest::keyClick(dlg, Qt::Key_Escape);
            closedAfterSecond = !dlg->isVisible();
            if (dlg->isVisible())
                dlg->done(QDialog::Rejected);
        });
        amend->click();
        QVERIFY(seen);
        QCOMPARE(amendedBy, formOperator);
        QVERIFY2(openAfterFirstEscape, "Escape dropped the edits without asking");
        QCOMPARE(asked.size(), 2);
        QVERIFY(closedAfterSecond);

        // Untouched, Escape asks nothing.
        asked.clear();
        bool closed = false;
        QTimer::singleShot(200, &aw, [&] {
            auto *dlg = qobject_cast<QDialog *>(QApplication::activeModalWidget());
            if (!dlg)
                return;
            QTest::keyClick(dlg, Qt::Key_Escape);
            closed = !dlg->isVisible();
            if (dlg->isVisible())
                dlg->done(QDialog::Rejected);
        });
        amend->click();
        QVERIFY(closed);
        QVERIFY(asked.isEmpty());
    }

    // ---- The Archive window closes like a dialog ------------------------------------------
    void archiveWindowCloses()
    {
        ArchiveWindow aw;
        aw.setFolder(freshFolder());
        aw.show();
        QVERIFY(QTest::qWaitForWindowExposed(&aw));
        QVERIFY(aw.closeButton() && aw.closeButton()->isVisible());
        QCOMPARE(aw.closeButton()->text(), QStringLiteral("Close"));
        aw.closeButton()->click();
        QVERIFY(!aw.isVisible());
        aw.show();
        aw.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&aw));
        aw.searchEdit()->setFocus();
        QTest::keyClick(aw.windowHandle(), Qt::Key_Escape);
        QTRY_VERIFY(!aw.isVisible());
    }

    // ---- Preferences: the archive folder ----------------------------------------------------
    void preferencesHoldTheArchiveFolder()
    {
        ui::AppSettings s = ui::AppSettings::load();
        s.archiveLocation = m_tmp.filePath(QStringLiteral("station-archive"));
        ui::SettingsDialog dlg(s);
        QLineEdit *folder = nullptr;
        for (QLineEdit *e : dlg.findChildren<QLineEdit *>())
            if (e->placeholderText() == QDir::toNativeSeparators(archive::ArchiveLocation::defaultFolder()))
                folder = e;
        QVERIFY(folder);
        QCOMPARE(folder->text(), s.archiveLocation);
        folder->setText(m_tmp.filePath(QStringLiteral("other")));
        QCOMPARE(dlg.settings().archiveLocation, m_tmp.filePath(QStringLiteral("other")));
        dlg.settings().save();
        QCOMPARE(ArchiveActions::folder(), m_tmp.filePath(QStringLiteral("other")));
        dlg.show();
        QVERIFY(dlg.grab().save(QStringLiteral(BRAKELAB_BINARY_DIR "/preferences_archive.png")));
        // BRAKELAB_ARCHIVE takes precedence over Preferences.
        qputenv("BRAKELAB_ARCHIVE", QFile::encodeName(m_tmp.filePath(QStringLiteral("env"))));
        QCOMPARE(ArchiveActions::folder(), m_tmp.filePath(QStringLiteral("env")));
        qunsetenv("BRAKELAB_ARCHIVE");
    }

    // ---- Both languages, rendered ----------------------------------------------------------
    void rendersInBothLanguages()
    {
        QVERIFY(!m_folder.isEmpty());
        for (const QString &lang : { QStringLiteral("en"), QStringLiteral("zh_CN") }) {
            ui::Language::set(lang);
            ArchiveWindow aw;
            QSignalSpy listed(&aw, &ArchiveWindow::listed);
            aw.setFolder(m_folder);
            QVERIFY(listed.wait(10000));
            aw.resize(1180, 720);
            aw.show();
            QTRY_VERIFY_WITH_TIMEOUT(aw.currentVersion().has_value(), 10000);
            const QString header = aw.model()->headerData(ui::ArchiveListModel::ColPlate, Qt::Horizontal, Qt::DisplayRole).toString();
            QCOMPARE(header, lang == QLatin1String("en") ? QStringLiteral("Plate") : QStringLiteral("号牌号码"));
            QVERIFY(aw.windowTitle().contains(lang == QLatin1String("en") ? QStringLiteral("Archive")
                                                                          : QStringLiteral("档案")));
            QTest::qWait(100);
            const QString png = QStringLiteral(BRAKELAB_BINARY_DIR "/archive_window_%1.png").arg(lang);
            QVERIFY(aw.grab().save(png));
            qInfo("rendered %s", qPrintable(png));
        }
        ui::Language::set(QStringLiteral("en"));
    }
};

QTEST_MAIN(TstArchiveWindow)
#include "tst_archive_window.moc"
