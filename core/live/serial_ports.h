// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/live/live_types.h"

#include <QList>
#include <QSerialPort>
#include <QString>

#include <memory>
#include <optional>

/// The serial ports of the machine and why one cannot be used (docs/live-recording.md, "Ports
/// and their problems"). The port list goes through PortEnumerator, the one seam over
/// QSerialPortInfo::availablePorts(), so that tests can fake the USB devices a machine has.
namespace brakelab::live {

/// One serial port as the port list shows it.
struct PortDescription {
    QString name; ///< "ttyUSB0"
    QString systemLocation; ///< "/dev/ttyUSB0": what SerialSettings::portName takes
    QString description; ///< USB product: "u-blox GNSS receiver"
    QString manufacturer; ///< USB vendor: "u-blox AG"
    QString serialNumber; ///< USB serial number: the receiver's identity across re-plugs
    quint16 vendorId = 0, productId = 0;
    bool hasIds = false;
    /// "/dev/ttyUSB0 — u-blox AG, u-blox GNSS receiver, serial number 01A2 (1546:01a9)"
    QString displayText() const;
    /// "u-blox AG, u-blox GNSS receiver, serial number 01A2 (1546:01a9)"; "" for a port with
    /// no USB data (a built-in UART, a pseudo-terminal).
    QString usbText() const;
};

/// The port list, behind an interface (tests fake it).
class PortEnumerator
{
public:
    virtual ~PortEnumerator() = default;
    virtual QList<PortDescription> ports() const = 0;
};

/// The machine's ports (QSerialPortInfo::availablePorts()).
std::shared_ptr<const PortEnumerator> systemPortEnumerator();

/// The machine's ports; with `enumerator`, that one's.
QList<PortDescription> availableSerialPorts(const PortEnumerator *enumerator = nullptr);
/// Baud rates the port dialog offers (QSerialPortInfo::standardBaudRates()).
QList<qint32> standardBaudRates();

/// The port to open for `portName` and the wanted USB `serialNumber` (empty: any device):
/// the listed port with that serial number, whatever its name today (ttyUSB0 before a re-plug,
/// ttyUSB1 after); else `portName` unless it is listed with another serial number (another
/// device now has that name: then ""). Names compare after resolving links.
QString resolvePort(const QList<PortDescription> &ports, const QString &portName,
                    const QString &serialNumber);
/// The listed port at `portName` (links resolved), if any.
std::optional<PortDescription> findPort(const QList<PortDescription> &ports,
                                        const QString &portName);

/// Why opening `device` failed, from QSerialPort's error and the system: permission (the
/// device's group and whether this user is in it, or was added without logging in again),
/// another program holding it (from the lock file or /proc: its pid and name when visible), a
/// device that does not exist, or something else (`systemText`).
PortDiagnosis diagnoseOpenFailure(const QString &device, QSerialPort::SerialPortError error,
                                  const QString &errorString);

/// English sentence for the CLI, the journal and LiveStatus::detail; the GUI has its own
/// translated text (ui::LivePanel::problemText).
QString describePortProblem(const PortDiagnosis &d);

} // namespace brakelab::live
