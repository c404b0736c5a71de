// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/live/journal.h"
#include "core/live/live_pipeline.h"
#include "core/live/live_types.h"
#include "core/live/serial_ports.h"

#include <QElapsedTimer>
#include <QIODevice>
#include <QList>
#include <QObject>
#include <QSerialPort>
#include <QString>

#include <functional>
#include <memory>

class QTimer;

namespace brakelab::live {

struct SerialSettings {
    QString portName; ///< system location or name ("/dev/ttyUSB0", "ttyUSB0", a pty link)
    /// The receiver's USB serial number, if known: the port with that serial number is opened,
    /// whatever its name (after a re-plug it may be ttyUSB1), and a port of that name holding
    /// another device is not (docs/live-recording.md, "The same receiver after a re-plug").
    QString serialNumber;
    qint32 baudRate = 115200;
    QSerialPort::DataBits dataBits = QSerialPort::Data8;
    QSerialPort::Parity parity = QSerialPort::NoParity;
    QSerialPort::StopBits stopBits = QSerialPort::OneStop;
    QSerialPort::FlowControl flowControl = QSerialPort::NoFlowControl;
};

struct RecorderSettings {
    SerialSettings serial;
    /// Recording folder: journal + run-NNN.csv/json. Empty = no files (display only).
    QString outDir;
    LiveConfig live;
    int reconnectIntervalMs = 500; ///< retry period while the port is gone
    /// A first open that fails because the device does not exist is retried this long, then
    /// the recording stops with PortProblem::NotFound; 0 = wait until stop() (the GUI waits,
    /// showing why). Permission and busy stop a first open at once: waiting would not help.
    int firstOpenTimeoutMs = 0;
    /// The port is open but no byte arrived for this long: PortProblem::NoData, kNoData.
    int noDataMs = 5000;
    /// The port list (nullptr: the machine's, systemPortEnumerator()); tests fake it.
    std::shared_ptr<const PortEnumerator> ports;
    int statusIntervalMs = 250; ///< statusChanged period
    int epochBatchMs = 40; ///< epochsReceived batching (STYLE 6)
    int syncIntervalMs = 2000; ///< periodic fsync of the journal (also on every run end)
    qint64 replayChunkBytes = 4096; ///< replay devices (setDeviceFactory) are read in such chunks
};

/// The recorder worker (STYLE 6): lives in its own QThread, creates its QSerialPort in start(),
/// reads on readyRead, appends every byte to the journal before decoding, and emits batched
/// results over queued connections. Use it through LiveSession, which owns the thread.
class SerialReader : public QObject
{
    Q_OBJECT
public:
    /// Makes the device to read; runs in the worker thread on every (re)connect. The device is
    /// returned open, or nullptr when it is not available (yet). Non-sequential devices (QBuffer,
    /// QFile) are replayed in RecorderSettings::replayChunkBytes chunks.
    using DeviceFactory = std::function<std::unique_ptr<QIODevice>()>;

    explicit SerialReader(RecorderSettings settings, QObject *parent = nullptr);
    ~SerialReader() override;

    /// Test hook: read from devices made by `factory` instead of the serial port. Call before
    /// start().
    void setDeviceFactory(DeviceFactory factory) { m_factory = std::move(factory); }

public slots:
    /// Opens the journal and the device; keeps retrying the device until stop().
    void start();
    /// Closes the device, finishes decoding (a run in progress is evaluated), closes the
    /// journal cleanly and emits stopped().
    void stop();

signals:
    void statusChanged(const brakelab::live::LiveStatus &status);
    void epochsReceived(const QList<brakelab::core::GnssEpoch> &epochs);
    void runCompleted(const brakelab::live::LiveRun &run);
    void noticeRaised(const brakelab::live::LiveNotice &notice);
    /// Journal closed. `error` is empty after a clean stop.
    void stopped(const QString &error);

private:
    void tryOpen();
    void onReadyRead();
    void readReplayChunk();
    void onData(const QByteArray &bytes);
    void linkLost(const QString &why);
    void deliver();
    void emitStatus();
    void emitEpochBatch();
    void writeRunFiles(LiveRun &run);
    LiveStatus currentStatus() const;
    /// The recording cannot start: the problem is kept for the status, the journal closed
    /// (removed when it received nothing), stopped(describePortProblem) emitted.
    void failFirstOpen(const PortDiagnosis &d);
    QList<PortDescription> ports() const;

    RecorderSettings m_settings;
    DeviceFactory m_factory;
    std::unique_ptr<QIODevice> m_device;
    QSerialPort *m_port = nullptr; ///< = m_device when it is a serial port
    Journal m_journal;
    std::unique_ptr<LivePipeline> m_pipeline;
    QTimer *m_reconnectTimer = nullptr;
    QTimer *m_statusTimer = nullptr;
    QTimer *m_batchTimer = nullptr;
    QList<core::GnssEpoch> m_batch;
    ConnectionState m_state = ConnectionState::Closed;
    QString m_detail;
    QString m_serialNumber; ///< of the port first opened: found again under another name
    PortDiagnosis m_problem; ///< the port's problem now (None while all is well)
    QString m_openedDevice; ///< the device path last opened
    QElapsedTimer m_sinceStart;
    qint64 m_connectedAtMs = -1; ///< monotonicMs() of the last connect
    qint64 m_bytesSinceConnect = 0;
    bool m_everConnected = false;
    bool m_lostSinceConnect = false;
    bool m_running = false;
    QElapsedTimer m_sinceLost;
    QElapsedTimer m_sinceSync;
    qint64 m_firstByteMs = -1;
    QString m_fatal;
    core::Error m_fault; ///< the journal's error behind m_fatal, with its code (LiveStatus::fault)
};

} // namespace brakelab::live
