// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/live/serial_ports.h"

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSerialPortInfo>

#include <cerrno>

#include <grp.h>
#include <pwd.h>
#include <sys/stat.h>
#include <unistd.h>

namespace brakelab::live {

namespace {

    class SystemPorts final : public PortEnumerator
    {
    public:
        QList<PortDescription> ports() const override
        {
            QList<PortDescription> out;
            for (const QSerialPortInfo &i : QSerialPortInfo::availablePorts()) {
                PortDescription d;
                d.name = i.portName();
                d.systemLocation = i.systemLocation();
                d.description = i.description();
                d.manufacturer = i.manufacturer();
                d.serialNumber = i.serialNumber();
                d.hasIds = i.hasVendorIdentifier() && i.hasProductIdentifier();
                d.vendorId = i.vendorIdentifier();
                d.productId = i.productIdentifier();
                out.append(d);
            }
            return out;
        }
    };

    QString canonical(const QString &path)
    {
        const QString c = QFileInfo(path).canonicalFilePath();
        return c.isEmpty() ? QFileInfo(path).absoluteFilePath() : c;
    }

    QString devicePath(const QString &portName)
    {
        // QSerialPort takes "ttyUSB0" for "/dev/ttyUSB0".
        return portName.contains(u'/') ? portName : QStringLiteral("/dev/") + portName;
    }

    /// The program holding `device`: the pid in its UUCP lock file (QSerialPort, minicom, ...
    /// write /var/lock/LCK..ttyUSB0), else a process of this user with the device open.
    void findHolder(const QString &device, PortDiagnosis &d)
    {
        QString lockName = device;
        if (lockName.startsWith(QLatin1String("/dev/")))
            lockName = lockName.mid(5);
        lockName.replace(u'/', u'_');
        for (const char *dir : {"/var/lock", "/run/lock", "/tmp", "/var/spool/locks"}) {
            QFile f(QStringLiteral("%1/LCK..%2").arg(QLatin1String(dir), lockName));
            if (!f.open(QIODevice::ReadOnly))
                continue;
            bool ok = false;
            const qint64 pid = QString::fromLatin1(f.readLine().trimmed()).toLongLong(&ok);
            if (ok && pid > 0 && pid != qint64(::getpid())) {
                d.holderPid = pid;
                break;
            }
        }
        const QString target = canonical(device);
        if (d.holderPid < 0) {
            const QStringList pids = QDir(QStringLiteral("/proc"))
                                         .entryList(QDir::Dirs | QDir::NoDotAndDotDot);
            for (const QString &pid : pids) {
                bool ok = false;
                const qint64 n = pid.toLongLong(&ok);
                if (!ok || n == qint64(::getpid()))
                    continue;
                const QDir fds(QStringLiteral("/proc/%1/fd").arg(pid));
                for (const QFileInfo &fd : fds.entryInfoList(QDir::Files | QDir::System)) {
                    if (fd.symLinkTarget() == target) {
                        d.holderPid = n;
                        break;
                    }
                }
                if (d.holderPid >= 0)
                    break;
            }
        }
        if (d.holderPid > 0) {
            QFile comm(QStringLiteral("/proc/%1/comm").arg(d.holderPid));
            if (comm.open(QIODevice::ReadOnly))
                d.holderName = QString::fromLocal8Bit(comm.readAll().trimmed());
        }
    }

    /// The device's group, and whether this user is in it: per /etc/group (and the primary
    /// group) and per this process (a user added with usermod is in the first, not yet in the
    /// second: that needs a new login).
    void findGroup(const QString &device, PortDiagnosis &d)
    {
        struct stat st {};
        if (::stat(QFile::encodeName(device).constData(), &st) != 0)
            return;
        if (const group *g = ::getgrgid(st.st_gid)) {
            d.group = QString::fromLocal8Bit(g->gr_name);
            bool listed = false;
            if (const passwd *pw = ::getpwuid(::getuid())) {
                listed = pw->pw_gid == st.st_gid;
                for (char **m = g->gr_mem; m && *m && !listed; ++m)
                    listed = qstrcmp(*m, pw->pw_name) == 0;
            }
            gid_t groups[256];
            const int n = ::getgroups(256, groups);
            bool inProcess = ::getegid() == st.st_gid;
            for (int i = 0; i < n && !inProcess; ++i)
                inProcess = groups[i] == st.st_gid;
            d.groupPendingLogin = listed && !inProcess;
        }
    }

} // namespace

QString PortDescription::usbText() const
{
    QStringList parts;
    if (!manufacturer.isEmpty())
        parts << manufacturer;
    if (!description.isEmpty())
        parts << description;
    if (!serialNumber.isEmpty())
        parts << QStringLiteral("serial number %1").arg(serialNumber);
    QString s = parts.join(QStringLiteral(", "));
    if (hasIds)
        s += QStringLiteral("%1(%2:%3)")
                 .arg(s.isEmpty() ? QString() : QStringLiteral(" "))
                 .arg(vendorId, 4, 16, QLatin1Char('0'))
                 .arg(productId, 4, 16, QLatin1Char('0'));
    return s;
}

QString PortDescription::displayText() const
{
    const QString s = systemLocation.isEmpty() ? name : systemLocation;
    const QString usb = usbText();
    return usb.isEmpty() ? s : s + QStringLiteral(" \u2014 ") + usb;
}

std::shared_ptr<const PortEnumerator> systemPortEnumerator()
{
    static const auto system = std::make_shared<const SystemPorts>();
    return system;
}

QList<PortDescription> availableSerialPorts(const PortEnumerator *enumerator)
{
    return enumerator ? enumerator->ports() : systemPortEnumerator()->ports();
}

QList<qint32> standardBaudRates()
{
    return QSerialPortInfo::standardBaudRates();
}

std::optional<PortDescription> findPort(const QList<PortDescription> &ports,
                                        const QString &portName)
{
    if (portName.isEmpty())
        return std::nullopt;
    const QString want = canonical(devicePath(portName));
    for (const PortDescription &p : ports)
        if (p.systemLocation == portName || p.name == portName
            || canonical(p.systemLocation) == want)
            return p;
    return std::nullopt;
}

QString resolvePort(const QList<PortDescription> &ports, const QString &portName,
                    const QString &serialNumber)
{
    if (serialNumber.isEmpty())
        return portName;
    for (const PortDescription &p : ports)
        if (p.serialNumber == serialNumber)
            return p.systemLocation;
    const std::optional<PortDescription> named = findPort(ports, portName);
    if (named && !named->serialNumber.isEmpty())
        return QString(); // another receiver has that name now
    return portName;
}

PortDiagnosis diagnoseOpenFailure(const QString &portName, QSerialPort::SerialPortError error,
                                  const QString &errorString)
{
    PortDiagnosis d;
    d.device = devicePath(portName);
    d.systemText = errorString;
    const QByteArray path = QFile::encodeName(d.device);
    if (error == QSerialPort::DeviceNotFoundError || !QFileInfo::exists(d.device)) {
        d.problem = PortProblem::NotFound;
        return d;
    }
    if (error == QSerialPort::PermissionError || error == QSerialPort::OpenError) {
        // EACCES from access(2): the file mode forbids it, whatever holds the port. Otherwise the
        // permission error is QSerialPort's lock file or TIOCEXCL/EBUSY: another program.
        if (::access(path.constData(), R_OK | W_OK) != 0 && (errno == EACCES || errno == EPERM)) {
            d.problem = PortProblem::PermissionDenied;
            findGroup(d.device, d);
        } else {
            d.problem = PortProblem::Busy;
            findHolder(d.device, d);
        }
        return d;
    }
    d.problem = PortProblem::Other;
    return d;
}

QString describePortProblem(const PortDiagnosis &d)
{
    const QString dev = d.device;
    switch (d.problem) {
    case PortProblem::None:
        return QString();
    case PortProblem::PermissionDenied:
        if (d.group.isEmpty())
            return QStringLiteral("permission denied on %1: this user may not open it (%2)")
                .arg(dev, d.systemText);
        if (d.groupPendingLogin)
            return QStringLiteral("permission denied on %1: this user was added to the group '%2', "
                                  "but this login started before that. Log out and log in "
                                  "again (or restart the computer), then start again.")
                .arg(dev, d.group);
        return QStringLiteral("permission denied on %1: the port belongs to the group '%2' and this "
                              "user is not in it. Run: sudo usermod -aG %2 $USER, then log out "
                              "and log in again (or restart the computer), then start again.")
            .arg(dev, d.group);
    case PortProblem::Busy:
        return QStringLiteral("%1 is in use by another program%2. Close that program (a terminal "
                              "program, another recorder, gpsd or ModemManager), then start "
                              "again.")
            .arg(dev,
                 d.holderPid > 0 ? QStringLiteral(" (%1, process %2)")
                                       .arg(d.holderName.isEmpty() ? QStringLiteral("?")
                                                                   : d.holderName)
                                       .arg(d.holderPid)
                                 : QString());
    case PortProblem::NotFound:
        if (!d.serialNumber.isEmpty())
            return QStringLiteral("the receiver with USB serial number %1 is not connected "
                                  "(plug it in; it is found under whatever name it gets)")
                .arg(d.serialNumber);
        return QStringLiteral("%1 does not exist: the receiver is not plugged in, or it got "
                              "another name (see 'brakelab-cli record --list-ports')")
            .arg(dev);
    case PortProblem::Unplugged:
        return QStringLiteral("the receiver on %1 was unplugged or its cable lost contact%2; "
                              "waiting for it to come back, the recording continues and keeps "
                              "everything received")
            .arg(dev,
                 d.sinceMs > 0 ? QStringLiteral(" at %1").arg(QDateTime::fromMSecsSinceEpoch(
                                     d.sinceMs).toString(QStringLiteral("HH:mm:ss")))
                               : QString());
    case PortProblem::NoData:
        return QStringLiteral("%1 is open but nothing arrives: is the receiver switched on, "
                              "connected to this port, and sending its output on it?")
            .arg(dev);
    case PortProblem::Undecodable:
        return QStringLiteral("bytes arrive on %1 but nothing decodes: check the baud rate and the "
                              "receiver's output messages")
            .arg(dev);
    case PortProblem::Other:
        return QStringLiteral("cannot open %1: %2").arg(dev, d.systemText);
    }
    return QString();
}

} // namespace brakelab::live
