// SPDX-License-Identifier: GPL-3.0-or-later
// A form edit re-evaluates every run of the session. On a one-hour 100 Hz log with 500 braking
// runs (the log of bench_decode): the core's Session::evaluate alone, and in the desktop
// application from the edit of the lane width until the run list and the results show the new
// verdict, and how long the GUI thread is kept from its event loop meanwhile.
//   QT_QPA_PLATFORM=offscreen build-ui/bench/bench_ui_reevaluate
#include "core/formats/csv_run.h"
#include "core/report/session.h"
#include "core/sim/braking_simulator.h"
#include "tests/bench/one_hour_log.h"
#include "ui/inspection_form.h"
#include "ui/language.h"
#include "ui/main_window.h"
#include "ui/run_list_model.h"

#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>

using namespace brakelab;
using namespace brakelab::core;

class BenchUiReevaluate : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    QString m_csv;
    RecordedRun m_log;

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("BrakeLabBench"));
        QCoreApplication::setApplicationName(QStringLiteral("bench_ui_reevaluate"));
        QSettings().clear();
        ui::Language::set(QStringLiteral("en"));
        const sim::SimConfig cfg = brakelab::bench::oneHourLog();
        m_log = sim::simulate(cfg).run;
        m_csv = m_dir.filePath(QStringLiteral("one_hour.csv"));
        QFile f(m_csv);
        const QByteArray bytes = formats::writeRunCsv(m_log, true);
        QVERIFY(f.open(QIODevice::WriteOnly) && f.write(bytes) == bytes.size());
        qInfo("log of %zu epochs (%.0f s), %zu pedal events", m_log.epochs.size(),
              m_log.epochs.back().timeS - m_log.epochs.front().timeS, m_log.pedalEvents.size());
    }

    void cleanupTestCase() { QSettings().clear(); }

    /// The core's part: analyzeLog of the whole log with the session's conditions.
    void sessionEvaluate()
    {
        Session s;
        s.form.presetId = QStringLiteral("passenger-unladen");
        s.form.vehicleLengthM = 4.6;
        s.form.vehicleWidthM = 1.8;
        SessionSource src;
        src.log = m_log;
        s.addSource(std::move(src));
        QBENCHMARK {
            s.evaluate();
        }
        QCOMPARE(s.runs().size(), m_log.pedalEvents.size());
    }

    /// On the screen: a lane-width edit until the first run's badge shows the new verdict.
    void formEditOnScreen()
    {
        ui::MainWindow w;
        w.show();
        QSignalSpy loaded(&w, &ui::MainWindow::loadingFinished);
        w.openFiles({m_csv});
        QVERIFY(loaded.wait(120000));
        QCOMPARE(w.session().runs().size(), m_log.pedalEvents.size());
        w.selectRun(0);
        ui::InspectionFormWidget *f = w.formWidget();
        f->vehicleLengthEdit()->setValue(4600);
        f->vehicleWidthEdit()->setValue(1800);
        auto status = [&] {
            return w.runModel()->index(0, 0).data(ui::RunListModel::StatusKeyRole).toString();
        };
        QTRY_COMPARE_WITH_TIMEOUT(status(), QStringLiteral("pass"), 30000);
        QTRY_VERIFY_WITH_TIMEOUT(!w.isReevaluating(), 30000);
        bool narrow = false;
        qint64 longestEditNs = 0, longestStallNs = 0;
        QBENCHMARK {
            narrow = !narrow;
            // A lane as narrow as the car fails the run; the preset's lane passes it again.
            QElapsedTimer t;
            t.start();
            f->laneWidthEdit()->setValue(narrow ? 1.80 : f->laneWidthEdit()->minimum());
            longestEditNs = std::max(longestEditNs, t.nsecsElapsed());
            const QString expected = narrow ? QStringLiteral("fail") : QStringLiteral("pass");
            // The GUI thread's longest time away from its event loop until the verdict shows.
            while ((status() != expected || w.isReevaluating()) && t.elapsed() < 30000) {
                QElapsedTimer stall;
                stall.start();
                QCoreApplication::processEvents(QEventLoop::AllEvents, 1);
                longestStallNs = std::max(longestStallNs, stall.nsecsElapsed());
            }
            QCOMPARE(status(), expected);
        }
        qInfo("GUI thread: the edit returns after %.1f ms at most; longest event-loop stall "
              "%.1f ms (applying the results to the views)",
              double(longestEditNs) / 1e6, double(longestStallNs) / 1e6);
    }
};

QTEST_MAIN(BenchUiReevaluate)
#include "bench_ui_reevaluate.moc"
