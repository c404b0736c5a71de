// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/live/serial_reader.h"

#include "core/analysis/result_json.h"
#include "core/formats/csv_run.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QDateTime>
#include <QTimer>

#include <cmath>

#include <unistd.h>

namespace brakelab::live {

namespace {

    constexpr qint64 kStaleMs = 1000; // "time since last epoch" warning
    constexpr qint64 kUndecodableMs = 2000; // bytes but no epoch this long: wrong baud rate/format
    constexpr double kIdleFlushMs = 500; // silence after which held-back epochs are delivered

} // namespace

SerialReader::SerialReader(RecorderSettings settings, QObject *parent)
    : QObject(parent)
    , m_settings(std::move(settings))
{
}

SerialReader::~SerialReader()
{
    if (m_running)
        stop();
}

void SerialReader::start()
{
    if (m_running)
        return;
    m_running = true;
    m_pipeline = std::make_unique<LivePipeline>(m_settings.live);
    if (!m_settings.outDir.isEmpty()) {
        QJsonObject meta;
        meta[QLatin1String("port")] = m_settings.serial.portName;
        meta[QLatin1String("baud")] = m_settings.serial.baudRate;
        meta[QLatin1String("program")] = QStringLiteral("brakelab " BRAKELAB_VERSION);
        const core::Result<bool> r = m_journal.open(m_settings.outDir, meta);
        if (!r) {
            m_fatal = r.error().detail;
            m_fault = r.error();
            m_state = ConnectionState::Failed;
            m_detail = m_fatal;
            m_running = false;
            emitStatus();
            emit stopped(m_fatal);
            return;
        }
        m_pipeline->setSourcePath(m_journal.rawPath());
    }
    m_sinceSync.start();
    m_sinceStart.start();
    m_reconnectTimer = new QTimer(this);
    m_reconnectTimer->setSingleShot(true);
    connect(m_reconnectTimer, &QTimer::timeout, this, &SerialReader::tryOpen);
    m_statusTimer = new QTimer(this);
    connect(m_statusTimer, &QTimer::timeout, this, [this] {
        if (m_pipeline->msSinceFeed() >= kIdleFlushMs) {
            m_pipeline->flushIdle();
            deliver();
        }
        emitStatus();
        if (m_journal.isOpen() && m_sinceSync.elapsed() >= m_settings.syncIntervalMs) {
            m_journal.sync();
            m_sinceSync.restart();
        }
    });
    m_statusTimer->start(m_settings.statusIntervalMs);
    m_batchTimer = new QTimer(this);
    m_batchTimer->setSingleShot(true);
    connect(m_batchTimer, &QTimer::timeout, this, &SerialReader::emitEpochBatch);
    m_state = ConnectionState::Opening;
    tryOpen();
}

void SerialReader::tryOpen()
{
    if (!m_running)
        return;
    QString why;
    PortDiagnosis diagnosis;
    if (m_factory) {
        m_device = m_factory();
        if (!m_device || !m_device->isOpen()) {
            m_device.reset();
            why = QStringLiteral("replay device not available");
        }
    } else {
        auto port = std::make_unique<QSerialPort>();
        const QList<PortDescription> list = ports();
        // The receiver by its USB serial number (given, or learned at the first open): after a
        // re-plug it may have another name, and another device may have its old one.
        const QString wanted = m_settings.serial.serialNumber.isEmpty()
            ? m_serialNumber : m_settings.serial.serialNumber;
        const QString name = resolvePort(list, m_settings.serial.portName, wanted);
        if (name.isEmpty()) {
            PortDiagnosis d;
            d.problem = PortProblem::NotFound;
            d.device = m_settings.serial.portName;
            d.serialNumber = wanted;
            diagnosis = d;
            why = describePortProblem(d);
        } else {
            port->setPortName(name);
            port->setBaudRate(m_settings.serial.baudRate);
            port->setDataBits(m_settings.serial.dataBits);
            port->setParity(m_settings.serial.parity);
            port->setStopBits(m_settings.serial.stopBits);
            port->setFlowControl(m_settings.serial.flowControl);
            if (port->open(QIODevice::ReadOnly)) {
                if (m_serialNumber.isEmpty())
                    if (const auto p = findPort(list, name))
                        m_serialNumber = p->serialNumber;
                m_openedDevice = name;
                m_port = port.get();
                m_device = std::move(port);
            } else {
                diagnosis = diagnoseOpenFailure(name, port->error(), port->errorString());
                diagnosis.serialNumber = wanted;
                why = describePortProblem(diagnosis);
            }
        }
    }
    if (!m_device) {
        if (!m_everConnected) {
            // A first open that cannot succeed by waiting stops the recording with its reason
            // (never an endless "waiting"); a missing device is waited for, if so configured.
            if (diagnosis.problem == PortProblem::PermissionDenied
                || diagnosis.problem == PortProblem::Busy
                || (diagnosis.problem == PortProblem::NotFound && m_settings.firstOpenTimeoutMs > 0
                    && m_sinceStart.elapsed() >= m_settings.firstOpenTimeoutMs)) {
                failFirstOpen(diagnosis);
                return;
            }
            m_problem = diagnosis;
        }
        // While recording, the problem stays "unplugged" (set by linkLost); the detail says
        // what the last attempt found.
        m_detail = m_everConnected ? QStringLiteral("reconnecting: ") + why
                                   : QStringLiteral("waiting for the device: ") + why;
        if (m_state != ConnectionState::Reconnecting)
            m_state = ConnectionState::Opening;
        emitStatus();
        m_reconnectTimer->start(m_settings.reconnectIntervalMs);
        return;
    }
    m_problem = PortDiagnosis {};
    m_connectedAtMs = monotonicMs();
    m_bytesSinceConnect = 0;
    QJsonObject f;
    f[QLatin1String("port")] = m_port ? m_port->portName() : QStringLiteral("replay");
    f[QLatin1String("baud")] = m_settings.serial.baudRate;
    if (m_lostSinceConnect) {
        // The journal continues; the sidecar says where bytes are missing and for how long.
        QJsonObject g;
        g[QLatin1String("duration_s")] = double(m_sinceLost.elapsed()) / 1000.0;
        m_journal.mark(QStringLiteral("gap"), g);
        m_pipeline->markGap();
    }
    m_journal.mark(QStringLiteral("connect"), f);
    m_everConnected = true;
    m_lostSinceConnect = false;
    m_state = ConnectionState::Connected;
    m_detail.clear();
    QIODevice *dev = m_device.get();
    if (m_port) {
        connect(m_port, &QSerialPort::readyRead, this, &SerialReader::onReadyRead);
        connect(m_port, &QSerialPort::errorOccurred, this, [this](QSerialPort::SerialPortError e) {
            if (e == QSerialPort::ResourceError || e == QSerialPort::ReadError)
                linkLost(QStringLiteral("device went away (%1)")
                             .arg(m_port ? m_port->errorString() : QString()));
        });
    } else if (dev->isSequential()) {
        connect(dev, &QIODevice::readyRead, this, &SerialReader::onReadyRead);
        connect(dev, &QIODevice::readChannelFinished, this,
            [this] { linkLost(QStringLiteral("end of stream")); });
    } else {
        QTimer::singleShot(0, this, &SerialReader::readReplayChunk);
    }
    deliver();
    emitStatus();
    if (m_device && dev->isSequential() && dev->bytesAvailable() > 0)
        QTimer::singleShot(0, this, &SerialReader::onReadyRead);
}

void SerialReader::readReplayChunk()
{
    if (!m_device || !m_running)
        return;
    const QByteArray bytes = m_device->read(m_settings.replayChunkBytes);
    if (!bytes.isEmpty())
        onData(bytes);
    if (m_device && !m_device->atEnd())
        QTimer::singleShot(0, this, &SerialReader::readReplayChunk);
    else
        m_detail = QStringLiteral("end of replayed data");
}

void SerialReader::onReadyRead()
{
    if (!m_device)
        return;
    const QByteArray bytes = m_device->readAll();
    if (!bytes.isEmpty())
        onData(bytes);
}

void SerialReader::onData(const QByteArray &bytes)
{
    if (m_firstByteMs < 0)
        m_firstByteMs = monotonicMs();
    m_bytesSinceConnect += bytes.size();
    // Journal first: the bytes are safe before anything can go wrong in decoding.
    if (m_journal.isOpen() && !m_journal.append(bytes)) {
        m_fault = core::Error::coded(core::ErrorCode::Io, core::MessageCode::JournalWriteFailed,
                                     {m_journal.lastError()});
        m_fatal = m_fault.detail;
        m_detail = m_fatal;
    }
    m_pipeline->feed(bytes);
    deliver();
}

void SerialReader::linkLost(const QString &why)
{
    if (!m_device)
        return;
    // Read what is still buffered, then let the device go (deleteLater: we may be inside one of
    // its signals).
    const QByteArray rest = m_device->readAll();
    if (!rest.isEmpty())
        onData(rest);
    m_device->disconnect(this);
    m_device->close();
    m_device.release()->deleteLater();
    m_port = nullptr;
    m_pipeline->flushIdle(); // the epochs before the cut are complete: deliver them now
    m_pipeline->linkLost(); // a run in progress ends here, interrupted
    deliver();
    QJsonObject f;
    f[QLatin1String("reason")] = why;
    m_journal.mark(QStringLiteral("disconnect"), f);
    m_journal.sync();
    m_sinceLost.start();
    m_lostSinceConnect = true;
    m_state = ConnectionState::Reconnecting;
    m_detail = QStringLiteral("connection lost: ") + why;
    m_problem = PortDiagnosis {};
    m_problem.problem = PortProblem::Unplugged;
    m_problem.device = m_openedDevice.isEmpty() ? m_settings.serial.portName : m_openedDevice;
    m_problem.serialNumber = m_serialNumber;
    m_problem.sinceMs = QDateTime::currentMSecsSinceEpoch();
    m_problem.systemText = why;
    emitStatus();
    if (m_running)
        m_reconnectTimer->start(m_settings.reconnectIntervalMs);
}

void SerialReader::deliver()
{
    for (GnssEpoch &e : m_pipeline->takeEpochs())
        m_batch.append(std::move(e));
    if (!m_batch.isEmpty() && !m_batchTimer->isActive())
        m_batchTimer->start(m_settings.epochBatchMs);
    for (LiveRun &run : m_pipeline->takeRuns()) {
        writeRunFiles(run);
        emit runCompleted(run);
    }
    for (const LiveNotice &n : m_pipeline->takeNotices()) {
        QJsonObject f;
        f[QLatin1String("detail")] = n.detail;
        if (std::isfinite(n.timeS))
            f[QLatin1String("gnss_time_s")] = n.timeS;
        if (n.kind != LiveNotice::Kind::Gap) // the gap line is written by tryOpen()
            m_journal.mark(QStringLiteral("notice"), f);
        emit noticeRaised(n);
    }
}

void SerialReader::writeRunFiles(LiveRun &run)
{
    if (m_journal.isOpen()) {
        const QDir d(m_journal.dir());
        const QString base = QStringLiteral("run-%1").arg(run.index + 1, 3, 10, QLatin1Char('0'));
        run.csvPath = d.filePath(base + QStringLiteral(".csv"));
        run.jsonPath = d.filePath(base + QStringLiteral(".json"));
        auto write = [](const QString &path, const QByteArray &data) {
            QFile f(path);
            if (f.open(QIODevice::WriteOnly | QIODevice::Truncate)) {
                f.write(data);
                f.flush();
                ::fsync(f.handle());
            }
        };
        write(run.csvPath, core::formats::writeRunCsv(run.run, true));
        write(run.jsonPath, QJsonDocument(core::runToJson(run.result)).toJson());
        QJsonObject f;
        f[QLatin1String("index")] = run.index;
        f[QLatin1String("pedal_time_s")] = run.result.pedalTimeS;
        f[QLatin1String("file")] = base + QStringLiteral(".csv");
        m_journal.mark(QStringLiteral("run"), f);
        m_journal.sync(); // fsync on run end
        m_sinceSync.restart();
    }
    // Both figures count from the moment the bytes that completed the ending epoch arrived.
    run.writtenMs = m_pipeline->msSinceFeed();
}

void SerialReader::emitEpochBatch()
{
    if (m_batch.isEmpty())
        return;
    QList<GnssEpoch> out;
    out.swap(m_batch);
    emit epochsReceived(out);
}

LiveStatus SerialReader::currentStatus() const
{
    LiveStatus s = m_pipeline ? m_pipeline->status() : LiveStatus {};
    s.connection = m_state;
    s.portName = m_port ? m_port->portName() : m_settings.serial.portName;
    s.baudRate = m_settings.serial.baudRate;
    s.detail = m_fatal.isEmpty() ? m_detail : m_fatal;
    s.fault = m_fault;
    const qint64 now = monotonicMs();
    if (m_state != ConnectionState::Connected)
        s.warnings |= warning::kDisconnected;
    if (s.lastEpochMonotonicMs >= 0 && now - s.lastEpochMonotonicMs > kStaleMs)
        s.warnings |= warning::kStale;
    s.port = m_problem;
    if (m_state == ConnectionState::Connected && m_bytesSinceConnect == 0 && m_connectedAtMs >= 0
        && now - m_connectedAtMs >= m_settings.noDataMs) {
        // Open, and not one byte: no receiver on this port, or it sends nothing.
        s.warnings |= warning::kNoData;
        s.port.problem = PortProblem::NoData;
        s.port.device = m_openedDevice.isEmpty() ? s.portName : m_openedDevice;
        s.port.sinceMs = QDateTime::currentMSecsSinceEpoch() - (now - m_connectedAtMs);
    }
    if (m_state == ConnectionState::Connected && m_pipeline
        && m_pipeline->bytesSinceLastEpoch() > 0) {
        const qint64 since = std::max(s.lastEpochMonotonicMs, m_firstByteMs);
        if (since >= 0 && now - since > kUndecodableMs && std::isfinite(s.droppedEpochTimeS)) {
            // They decode, but go back in time: not the baud rate.
            s.warnings |= warning::kTimeWentBack;
            if (s.detail.isEmpty())
                s.detail = QStringLiteral("epochs decode but their time (%1 s) is not after the "
                                          "last epoch's (%2 s): they are not used")
                               .arg(s.droppedEpochTimeS, 0, 'f', 2)
                               .arg(s.last.timeS, 0, 'f', 2);
        } else if (since >= 0 && now - since > kUndecodableMs) {
            s.warnings |= warning::kNoEpochs;
            if (s.port.problem == PortProblem::None) {
                s.port.problem = PortProblem::Undecodable;
                s.port.device = m_openedDevice.isEmpty() ? s.portName : m_openedDevice;
            }
            if (s.detail.isEmpty())
                s.detail = QStringLiteral("%1 bytes received without a decodable epoch (%2 "
                                          "unrecognised, %3 rejected): check the baud rate and "
                                          "the receiver's output messages")
                               .arg(m_pipeline->bytesSinceLastEpoch())
                               .arg(m_pipeline->skippedBytes())
                               .arg(m_pipeline->rejectedMessages());
        }
    }
    return s;
}

void SerialReader::emitStatus()
{
    emit statusChanged(currentStatus());
}

void SerialReader::stop()
{
    if (!m_running)
        return;
    m_running = false;
    if (m_reconnectTimer)
        m_reconnectTimer->stop();
    if (m_statusTimer)
        m_statusTimer->stop();
    if (m_device) {
        const QByteArray rest = m_device->readAll();
        if (!rest.isEmpty())
            onData(rest);
        m_device->disconnect(this);
        m_device->close();
        m_device.reset();
        m_port = nullptr;
    }
    m_pipeline->finish();
    deliver();
    emitEpochBatch();
    m_journal.close();
    m_state = ConnectionState::Closed;
    m_detail = QStringLiteral("stopped");
    if (m_problem.problem == PortProblem::Unplugged || m_problem.problem == PortProblem::NotFound)
        m_problem = PortDiagnosis {}; // stopped by the operator: nothing is wrong any more
    emitStatus();
    emit stopped(m_fatal);
}

void SerialReader::failFirstOpen(const PortDiagnosis &d)
{
    m_problem = d;
    m_fatal = describePortProblem(d);
    m_running = false;
    if (m_reconnectTimer)
        m_reconnectTimer->stop();
    if (m_statusTimer)
        m_statusTimer->stop();
    m_pipeline->finish();
    deliver();
    if (m_journal.isOpen()) {
        const QString dir = m_journal.dir();
        const bool empty = m_journal.size() == 0;
        m_journal.close();
        // Nothing was ever received: leave no recording behind, so that the same folder can be
        // used once the problem is solved.
        if (empty) {
            QDir folder(dir);
            for (const QString &f : {Journal::rawName(), Journal::indexName(),
                                     Journal::openMarkerName()})
                folder.remove(f);
            QDir().rmdir(dir);
        }
    }
    m_state = ConnectionState::Failed;
    m_detail = m_fatal;
    emitStatus();
    emit stopped(m_fatal);
}

QList<PortDescription> SerialReader::ports() const
{
    return availableSerialPorts(m_settings.ports.get());
}

} // namespace brakelab::live
