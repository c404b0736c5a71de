// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/analysis/brake_analysis.h"
#include "core/analysis/limits.h"
#include "core/live/live_session.h"
#include "ui/units.h"

#include <QStringList>
#include <QWidget>

#include <functional>
#include <optional>

class QComboBox;
class QGroupBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;
class QToolButton;

namespace brakelab::ui {

class LiveSpeedChart;

/// What the live recorder evaluates runs with: the session's conditions, with a copy of its
/// preset (the recorder keeps a pointer to it for the whole recording) and base station.
struct LiveEvaluation {
    core::TestConditions conditions;
    std::optional<core::LimitPreset> preset;
    std::optional<core::GeodeticOrigin> base;
    /// The station's receiver profiles (Preferences > Receivers), read beside the stream.
    std::shared_ptr<const core::formats::ReceiverProfile> receiverProfile;
};

/// The live-recording panel (docs/gui.md, "Live recording"): port, baud rate, recording folder,
/// Start/Stop; fix, satellites, received update rate, age of corrections, speed, heading and its
/// source, time since the last epoch; warnings (rate < 20 Hz, not RTK fixed, no pedal event
/// input, ...); the live speed chart of the last 60 s; notices. It owns the LiveSession (which
/// owns the worker thread, STYLE 6) and hands every completed run on through runCompleted().
/// Never parses bytes or evaluates: everything shown comes from LiveStatus / LiveRun /
/// LiveNotice.
class LivePanel : public QWidget
{
    Q_OBJECT
public:
    /// The status items, for tests.
    enum class Item {
        Connection,
        Fix,
        Satellites,
        Rate,
        CorrectionAge,
        Speed,
        Heading,
        SinceLastEpoch,
        Phase,
        Counters,
        Folder,
    };

    explicit LivePanel(QWidget *parent = nullptr);
    ~LivePanel() override;

    void setUnits(const Units &units);
    /// Called at every start for the conditions the runs are evaluated with.
    void setEvaluationProvider(std::function<LiveEvaluation()> provider)
    {
        m_evaluation = std::move(provider);
    }
    /// Test hook: replay devices instead of the serial port (SerialReader::setDeviceFactory).
    void setDeviceFactory(live::SerialReader::DeviceFactory factory)
    {
        m_factory = std::move(factory);
    }

    /// Test hook: the port list (nullptr: the machine's ports). Call refreshPorts() after.
    void setPortEnumerator(std::shared_ptr<const live::PortEnumerator> ports)
    {
        m_ports = std::move(ports);
    }
    /// Re-reads the serial ports (device, USB vendor, product and serial number). The receiver
    /// chosen last is selected again by its USB serial number, whatever its device name now.
    void refreshPorts();
    /// USB serial number of the chosen port ("" when it has none or is typed).
    QString portSerialNumber() const;
    /// The USB details of the chosen port as shown under the port box.
    QString portDetailsText() const;
    /// Port name or system location as typed in the port box (pty links work too).
    void setPort(const QString &port);
    QString port() const;
    void setBaudRate(qint32 baud);
    qint32 baudRate() const;
    /// The folder each recording gets a new time-stamped subfolder in (stored in the settings).
    void setRecordingFolder(const QString &folder);
    QString recordingFolder() const;

    /// Starts recording into a new subfolder of the recording folder; false (with the reason
    /// shown) if already recording or the folder cannot be made.
    bool start();
    /// Asks the recorder to stop; recordingChanged(false) follows once the journal is closed.
    void stop();
    bool isRecording() const;
    /// The folder of the current (or last) recording.
    QString currentRecordingDir() const { return m_currentDir; }
    live::LiveSession *liveSession() const { return m_live; }

    // For tests and the screenshot.
    QString itemText(Item item) const;
    /// Warning bits currently shown, and the warning text.
    quint32 shownWarnings() const { return m_shownWarnings; }
    QLabel *warningLabel() const { return m_warning; }
    QStringList noticeTexts() const;
    LiveSpeedChart *speedChart() const { return m_chart; }
    QPushButton *startButton() const { return m_start; }
    QPushButton *stopButton() const { return m_stop; }
    /// The at-a-glance block (docs/gui.md, "Small screens"): receiver state and the last run's
    /// v_a0, S, MFDD and verdict in large type, always at the top of the panel.
    QWidget *glanceBlock() const { return m_glance; }
    /// Texts of the at-a-glance block: state, last run title, v_a0, S, MFDD, verdict.
    QStringList glanceTexts() const;

    /// Translated name of a GGA fix quality ("RTK fixed", "RTK float", ...).
    static QString fixName(int fixQuality);
    /// Translated text of a notice (never the core's English detail alone).
    static QString noticeText(const live::LiveNotice &notice, const Units &units);
    /// Translated explanation of a port problem: what happened and what to do (permission:
    /// the group and the command; busy: the program holding it; unplugged; no receiver; ...).
    static QString problemText(const live::PortDiagnosis &problem);
    /// Translated USB details of a port: vendor, product, serial number, ids ("" if none).
    static QString usbDetails(const live::PortDescription &port);

signals:
    void runCompleted(const brakelab::live::LiveRun &run);
    void noticeRaised(const brakelab::live::LiveNotice &notice);
    /// Recording started (true) or stopped, journal closed (false).
    void recordingChanged(bool recording);

public slots:
    void showStatus(const brakelab::live::LiveStatus &status);
    void showNotice(const brakelab::live::LiveNotice &notice);
    void recordingStopped(const QString &error);

protected:
    void changeEvent(QEvent *event) override;

private:
    void retranslateUi();
    void updateButtons();
    void browseFolder();
    void addNoticeLine(const QString &text);
    void updatePortInfo();
    void showLastRun(const live::LiveRun &run);
    void updateGlance();
    /// The listed port the port box shows, if it is one.
    std::optional<live::PortDescription> currentListedPort() const;

    Units m_units;
    std::function<LiveEvaluation()> m_evaluation;
    live::SerialReader::DeviceFactory m_factory;
    std::shared_ptr<const live::PortEnumerator> m_ports;
    QList<live::PortDescription> m_listed; ///< the ports in the port box, in its order
    live::LiveSession *m_live = nullptr;
    std::optional<core::LimitPreset> m_preset; ///< pointed to by the running recorder's settings
    live::LiveStatus m_last;
    bool m_hasStatus = false;
    quint32 m_shownWarnings = 0;
    QString m_currentDir;
    QString m_lastError;

    QGroupBox *m_receiverBox = nullptr, *m_statusBox = nullptr;
    QLabel *m_portLabel = nullptr, *m_baudLabel = nullptr, *m_folderLabel = nullptr;
    QComboBox *m_portBox = nullptr, *m_baudBox = nullptr;
    QLabel *m_portInfo = nullptr; ///< USB vendor, product, serial number of the chosen port
    QToolButton *m_refresh = nullptr, *m_browse = nullptr;
    QLineEdit *m_folder = nullptr;
    QPushButton *m_start = nullptr, *m_stop = nullptr;
    struct Row {
        QLabel *name = nullptr;
        QLabel *value = nullptr;
    };
    Row m_rows[int(Item::Folder) + 1];
    QLabel *m_warning = nullptr;
    QWidget *m_glance = nullptr;
    QLabel *m_glanceState = nullptr, *m_lastRunTitle = nullptr;
    QLabel *m_glanceName[4] = {}, *m_glanceValue[4] = {}; ///< v_a0, S, MFDD, verdict
    std::optional<live::LiveRun> m_lastRun;
    QList<QWidget *> m_settingsRows; ///< port, baud rate, folder: hidden while recording
    QLabel *m_chartTitle = nullptr, *m_noticeTitle = nullptr;
    LiveSpeedChart *m_chart = nullptr;
    QListWidget *m_notices = nullptr;
};

} // namespace brakelab::ui
