// SPDX-License-Identifier: GPL-3.0-or-later
// Serial ports that explain themselves (docs/live-recording.md, "Ports and their problems"), on
// real pseudo-terminals (openpty) and `brakelab-cli record`: permission denied names the device's
// group and the command to join it, a port held by another program names that program, a device
// that does not exist, a port that opens but on which nothing arrives, and a receiver unplugged
// while recording each give their own message, and none of them hangs (every wait is bounded).
// The receiver is found again by its USB serial number after a re-plug under another name, with
// the port list faked at its seam (PortEnumerator).
#include "core/live/journal.h"
#include "core/live/live_session.h"
#include "core/live/serial_ports.h"
#include "live_test_support.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QMutex>
#include <QMutexLocker>
#include <QSerialPort>
#include <QTemporaryDir>

#include <csignal>

#include <fcntl.h>
#include <grp.h>
#include <pty.h>
#include <sys/stat.h>
#include <unistd.h>

using namespace brakelab;
using namespace brakelab::live;
using test::waitFor;

namespace {

/// A pseudo-terminal: the test holds the master, the recorder opens the slave by its path.
class Pty
{
public:
    Pty()
    {
        int slave = -1;
        char name[256] = {};
        if (::openpty(&m_master, &slave, name, nullptr, nullptr) == 0) {
            m_path = QString::fromLocal8Bit(name);
            ::close(slave);
            // Not inherited by the recorder process: closing it here must unplug the device.
            ::fcntl(m_master, F_SETFD, FD_CLOEXEC);
        }
    }
    ~Pty() { closeMaster(); }
    bool ok() const { return m_master >= 0 && !m_path.isEmpty(); }
    QString path() const { return m_path; }
    void write(const QByteArray &bytes) const
    {
        if (m_master >= 0)
            QVERIFY(::write(m_master, bytes.constData(), size_t(bytes.size())) == bytes.size());
    }
    void closeMaster()
    {
        if (m_master >= 0)
            ::close(m_master);
        m_master = -1;
    }

private:
    int m_master = -1;
    QString m_path;
};

/// A background `brakelab-cli record`, its output collected as it comes.
struct Recorder {
    QProcess p;
    QByteArray out, err;
    ~Recorder()
    {
        if (p.state() != QProcess::NotRunning) {
            p.kill();
            p.waitForFinished(5000);
        }
    }
    void start(const QStringList &args) { p.start(QStringLiteral(BRAKELAB_CLI), args); }
    void pump()
    {
        out += p.readAllStandardOutput();
        err += p.readAllStandardError();
    }
    bool waitErr(const QByteArray &text, int timeoutMs)
    {
        return waitFor(
            [&] {
                pump();
                return err.contains(text);
            },
            timeoutMs);
    }
    /// Waits for the exit (bounded: a hang fails the test); the exit code, -1 if it hung.
    int finish(int timeoutMs)
    {
        const bool done = waitFor(
            [&] {
                pump();
                return p.state() == QProcess::NotRunning;
            },
            timeoutMs);
        pump();
        if (!done)
            return -1;
        return p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2;
    }
};

QByteArray nmeaBurst()
{
    const QByteArray body = "GPGGA,120000.00,3030.0000,N,11418.0000,E,4,12,0.8,25.0,M,0.0,M,1.0,0000";
    quint8 sum = 0;
    for (char c : body)
        sum ^= quint8(c);
    QByteArray b;
    for (int i = 0; i < 20; ++i)
        b += '$' + body + '*' + QByteArray::number(sum, 16).rightJustified(2, '0').toUpper() + "\r\n";
    return b;
}

/// `count` GGA epochs at 10 Hz from `hhmmss` (UTC time of day, whole seconds).
QByteArray nmeaEpochs(int hhmmss, int count)
{
    QByteArray b;
    for (int i = 0; i < count; ++i) {
        const int s = hhmmss % 100 + i / 10, m = hhmmss / 100 % 100 + s / 60, h = hhmmss / 10000 + m / 60;
        const QByteArray t = QByteArray::number(h % 24).rightJustified(2, '0')
            + QByteArray::number(m % 60).rightJustified(2, '0')
            + QByteArray::number(s % 60).rightJustified(2, '0') + '.' + QByteArray::number(i % 10) + '0';
        const QByteArray body = "GPGGA," + t + ",3030.0000,N,11418.0000,E,4,12,0.8,25.0,M,0.0,M,1.0,0000";
        quint8 sum = 0;
        for (char c : body)
            sum ^= quint8(c);
        b += '$' + body + '*' + QByteArray::number(sum, 16).rightJustified(2, '0').toUpper() + "\r\n";
    }
    return b;
}

/// The port list of a machine as a test wants it (read from the recorder's thread).
class FakePorts : public PortEnumerator
{
public:
    QList<PortDescription> ports() const override
    {
        QMutexLocker lock(&m_mutex);
        return m_ports;
    }
    void set(const QList<PortDescription> &ports)
    {
        QMutexLocker lock(&m_mutex);
        m_ports = ports;
    }

private:
    mutable QMutex m_mutex;
    QList<PortDescription> m_ports;
};

PortDescription usbPort(const QString &path, const QString &serial)
{
    PortDescription d;
    d.systemLocation = path;
    d.name = QFileInfo(path).fileName();
    d.manufacturer = QStringLiteral("u-blox AG");
    d.description = QStringLiteral("u-blox GNSS receiver");
    d.serialNumber = serial;
    d.vendorId = 0x1546;
    d.productId = 0x01a9;
    d.hasIds = true;
    return d;
}

QStringList jsonEvents(const QString &dir)
{
    QFile f(QDir(dir).filePath(Journal::indexName()));
    QStringList events;
    if (!f.open(QIODevice::ReadOnly))
        return events;
    for (const QByteArray &line : f.readAll().split('\n'))
        if (!line.trimmed().isEmpty())
            events << QJsonDocument::fromJson(line).object().value(QLatin1String("event")).toString()
                          + u' '
                          + QJsonDocument::fromJson(line).object().value(QLatin1String("port")).toString();
    return events;
}

} // namespace

class TstPortProblems : public QObject
{
    Q_OBJECT

    QTemporaryDir m_tmp;

    QString dir(const QString &name) const { return m_tmp.filePath(name); }

private slots:
    void initTestCase() { QVERIFY(m_tmp.isValid()); }

    // ---- Permission denied: the group and the command ---------------------------------------
    void permissionDeniedNamesGroupAndCommand()
    {
        Pty pty;
        QVERIFY(pty.ok());
        const QByteArray path = QFile::encodeName(pty.path());
        QProcess p;
        if (::geteuid() == 0) {
            // Root may open anything: the device gets Debian's serial group and mode, and the
            // recorder runs as an unprivileged user in no group (a fresh user on a fresh install).
            const group *dialout = ::getgrnam("dialout");
            QVERIFY(::chown(path.constData(), 0, dialout ? dialout->gr_gid : 20) == 0);
            QVERIFY(::chmod(path.constData(), 0660) == 0);
            QVERIFY(::chmod(QFile::encodeName(m_tmp.path()).constData(), 0777) == 0);
            p.setChildProcessModifier([] {
                if (::setgroups(0, nullptr) != 0 || ::setgid(65534) != 0 || ::setuid(65534) != 0)
                    ::_exit(126);
            });
        } else {
            QVERIFY(::chmod(path.constData(), 0) == 0); // not even its owner may open it now
        }
        struct stat st {};
        QVERIFY(::stat(path.constData(), &st) == 0);
        const group *g = ::getgrgid(st.st_gid);
        QVERIFY(g);
        const QByteArray groupName = g->gr_name;

        p.start(QStringLiteral(BRAKELAB_CLI), {QStringLiteral("record"), QStringLiteral("--port"),
                                               pty.path(), QStringLiteral("--out"),
                                               dir(QStringLiteral("perm"))});
        if (!p.waitForStarted(10000))
            QSKIP("brakelab-cli cannot be started as an unprivileged user here (build folder "
                  "not readable for 'nobody')");
        QVERIFY2(p.waitForFinished(20000), "record hung on a port it may not open");
        const QByteArray err = p.readAllStandardError();
        if (p.exitCode() == 126 || (err.contains("Permission denied") && err.contains("execv")))
            QSKIP("brakelab-cli is not executable for an unprivileged user here");
        QCOMPARE(p.exitCode(), 3);
        QVERIFY2(err.contains("permission denied on " + path), err.constData());
        QVERIFY2(err.contains("belongs to the group '" + groupName + "'"), err.constData());
        QVERIFY2(err.contains("sudo usermod -aG " + groupName + " $USER"), err.constData());
        QVERIFY2(err.contains("log out and log in again"), err.constData());
        if (::geteuid() == 0)
            QVERIFY2(err.contains("'dialout'"), err.constData());
        // Nothing was received: no empty recording is left behind, the folder can be reused.
        QVERIFY(!QFileInfo::exists(QDir(dir(QStringLiteral("perm"))).filePath(Journal::rawName())));
    }

    // ---- Busy: another program holds the port ------------------------------------------------
    void busyPortNamesTheProgram()
    {
        Pty pty;
        QVERIFY(pty.ok());
        QSerialPort holder; // this test process: lock file + exclusive mode, as any Qt program
        holder.setPortName(pty.path());
        QVERIFY2(holder.open(QIODevice::ReadOnly), qPrintable(holder.errorString()));
        Recorder r;
        r.start({QStringLiteral("record"), QStringLiteral("--port"), pty.path(),
                 QStringLiteral("--out"), dir(QStringLiteral("busy"))});
        QCOMPARE(r.finish(20000), 3);
        QVERIFY2(r.err.contains(QFile::encodeName(pty.path()) + " is in use by another program"),
                 r.err.constData());
        QVERIFY2(r.err.contains("process " + QByteArray::number(QCoreApplication::applicationPid())),
                 r.err.constData());
        QVERIFY(!r.err.contains("permission denied"));
        holder.close();
        // Free again: the same folder records.
        Recorder again;
        again.start({QStringLiteral("record"), QStringLiteral("--port"), pty.path(),
                     QStringLiteral("--out"), dir(QStringLiteral("busy")), QStringLiteral("--seconds"),
                     QStringLiteral("2")});
        QVERIFY(again.waitErr("status: connected", 10000));
        pty.write(nmeaBurst());
        QCOMPARE(again.finish(20000), 0);
    }

    // ---- A device that does not exist -------------------------------------------------------
    void missingDeviceEndsAfterTheWait()
    {
        Recorder r;
        r.start({QStringLiteral("record"), QStringLiteral("--port"),
                 QStringLiteral("/dev/ttyUSB-brakelab-absent"), QStringLiteral("--out"),
                 dir(QStringLiteral("absent")), QStringLiteral("--wait"), QStringLiteral("1")});
        QCOMPARE(r.finish(20000), 3);
        QVERIFY2(r.err.contains("/dev/ttyUSB-brakelab-absent does not exist: the receiver is not "
                                "plugged in"),
                 r.err.constData());
        // By serial number: it names the receiver, not a device.
        Recorder bySerial;
        bySerial.start({QStringLiteral("record"), QStringLiteral("--serial-number"),
                        QStringLiteral("NO-SUCH-RECEIVER"), QStringLiteral("--out"),
                        dir(QStringLiteral("absent2")), QStringLiteral("--wait"),
                        QStringLiteral("1")});
        QCOMPARE(bySerial.finish(20000), 3);
        QVERIFY2(bySerial.err.contains("receiver with USB serial number NO-SUCH-RECEIVER is not "
                                       "connected"),
                 bySerial.err.constData());
    }

    // ---- The port opens, but no receiver sends anything -------------------------------------
    void noReceiverOnThePort()
    {
        Pty pty;
        QVERIFY(pty.ok());
        Recorder r;
        r.start({QStringLiteral("record"), QStringLiteral("--port"), pty.path(),
                 QStringLiteral("--out"), dir(QStringLiteral("silent")), QStringLiteral("--no-data"),
                 QStringLiteral("1"), QStringLiteral("--seconds"), QStringLiteral("3")});
        QVERIFY2(r.waitErr("is open but nothing arrives", 15000), r.err.constData());
        QCOMPARE(r.finish(20000), 3);
        QVERIFY2(r.err.contains("nothing was received"), r.err.constData());
    }

    // ---- Epochs that go back in time: said so, not sent to the baud rate ---------------------
    void epochsGoingBackInTimeAreNamedNotTheBaudRate()
    {
        Pty pty;
        QVERIFY(pty.ok());
        Recorder r;
        r.start({QStringLiteral("record"), QStringLiteral("--port"), pty.path(),
                 QStringLiteral("--out"), dir(QStringLiteral("backwards"))});
        QVERIFY2(r.waitErr("status: connected", 10000), r.err.constData());
        pty.write(nmeaEpochs(120000, 30)); // 12:00:00.0 to 12:00:02.9
        QVERIFY2(r.waitErr("warnings:", 10000), r.err.constData());
        // Then a stream from an hour earlier (a replayed log, another receiver): it decodes,
        // but no epoch is after the last one.
        const bool said = waitFor(
            [&] {
                pty.write(nmeaEpochs(110000, 10));
                r.pump();
                return r.err.contains("epochs not advancing in time");
            },
            15000);
        QVERIFY2(said, r.err.constData());
        QVERIFY2(!r.err.contains("bytes but no decodable epoch"), r.err.constData());
        QVERIFY2(r.err.contains("is not after the last epoch's"), r.err.constData());
        ::kill(pid_t(r.p.processId()), SIGINT);
        QCOMPARE(r.finish(20000), 0);
    }

    // ---- Unplugged while recording -----------------------------------------------------------
    void unpluggedWhileRecording()
    {
        auto pty = std::make_unique<Pty>();
        QVERIFY(pty->ok());
        const QString path = pty->path();
        Recorder r;
        r.start({QStringLiteral("record"), QStringLiteral("--port"), path, QStringLiteral("--out"),
                 dir(QStringLiteral("unplug"))});
        QVERIFY(r.waitErr("status: connected", 10000));
        pty->write(nmeaBurst());
        QVERIFY(waitFor([&] { return QFileInfo(QDir(dir(QStringLiteral("unplug")))
                                                   .filePath(Journal::rawName())).size() > 0; },
                        10000));
        pty.reset(); // the master goes away: the device vanishes, as a pulled USB cable
        QVERIFY2(r.waitErr("was unplugged or its cable lost contact", 10000), r.err.constData());
        QVERIFY(r.err.contains("the recording continues"));
        // Still recording (waiting for it), never hung: Ctrl+C ends it cleanly.
        QCOMPARE(r.p.state(), QProcess::Running);
        ::kill(pid_t(r.p.processId()), SIGINT);
        QCOMPARE(r.finish(20000), 0);
        QVERIFY(jsonEvents(dir(QStringLiteral("unplug"))).join(u',').contains(
            QStringLiteral("disconnect")));
    }

    // ---- The same receiver after a re-plug, under another name --------------------------------
    void replugFoundAgainBySerialNumber()
    {
        Pty first, second;
        QVERIFY(first.ok() && second.ok());
        auto ports = std::make_shared<FakePorts>();
        ports->set({usbPort(first.path(), QStringLiteral("GNSS-0042"))});
        RecorderSettings s;
        s.serial.portName = QStringLiteral("/dev/ttyUSB0"); // as remembered: not this machine's now
        s.serial.serialNumber = QStringLiteral("GNSS-0042");
        s.ports = ports;
        s.reconnectIntervalMs = 100;
        s.outDir = dir(QStringLiteral("replug"));
        LiveSession live;
        QVERIFY(live.start(s));
        const auto connectedTo = [&](const QString &path) {
            return live.status().connection == ConnectionState::Connected
                && path.endsWith(live.status().portName);
        };
        QVERIFY(waitFor([&] { return connectedTo(first.path()); }, 10000));
        first.write(nmeaBurst());
        QVERIFY(waitFor([&] { return live.status().bytesReceived > 0; }, 10000));
        const qint64 before = live.status().bytesReceived;

        // Unplugged; plugged in again it is another pseudo-terminal with the same serial number,
        // and another device has the first one's name meanwhile.
        ports->set({usbPort(second.path(), QStringLiteral("GNSS-0042")),
                    usbPort(QStringLiteral("/dev/ttyUSB0"), QStringLiteral("OTHER-DEVICE"))});
        first.closeMaster();
        QVERIFY(waitFor([&] { return connectedTo(second.path()); }, 10000));
        QCOMPARE(live.status().port.problem, PortProblem::None);
        second.write(nmeaBurst());
        QVERIFY(waitFor([&] { return live.status().bytesReceived > before; }, 10000));
        QVERIFY(live.stopAndWait(10000));
        const QString events = jsonEvents(s.outDir).join(u',');
        QVERIFY2(events.contains(QStringLiteral("connect ") + first.path().mid(5)), qPrintable(events));
        QVERIFY2(events.contains(QStringLiteral("gap")), qPrintable(events));
        QVERIFY2(events.contains(QStringLiteral("connect ") + second.path().mid(5)), qPrintable(events));
    }

    void anotherDeviceUnderTheNameIsNotOpened()
    {
        Pty pty;
        QVERIFY(pty.ok());
        auto ports = std::make_shared<FakePorts>();
        ports->set({usbPort(pty.path(), QStringLiteral("OTHER-DEVICE"))});
        RecorderSettings s;
        s.serial.portName = pty.path();
        s.serial.serialNumber = QStringLiteral("GNSS-0042");
        s.ports = ports;
        s.reconnectIntervalMs = 100;
        LiveSession live;
        QVERIFY(live.start(s));
        QVERIFY(waitFor([&] { return live.status().port.problem == PortProblem::NotFound; }, 10000));
        QCOMPARE(live.status().port.serialNumber, QStringLiteral("GNSS-0042"));
        QVERIFY(live.status().connection != ConnectionState::Connected);
        QVERIFY(describePortProblem(live.status().port).contains(
            QStringLiteral("receiver with USB serial number GNSS-0042 is not connected")));
        QCOMPARE(live.status().bytesReceived, 0);
        QVERIFY(live.stopAndWait(10000));
    }

    // ---- The port list's words ------------------------------------------------------------------
    void portTextNamesVendorProductSerial()
    {
        const PortDescription d = usbPort(QStringLiteral("/dev/ttyUSB1"), QStringLiteral("01A2B3"));
        QCOMPARE(d.displayText(), QStringLiteral("/dev/ttyUSB1 \u2014 u-blox AG, u-blox GNSS receiver, "
                                                 "serial number 01A2B3 (1546:01a9)"));
        const QList<PortDescription> list = {usbPort(QStringLiteral("/dev/ttyUSB0"), QStringLiteral("A")),
                                             usbPort(QStringLiteral("/dev/ttyUSB1"), QStringLiteral("B"))};
        QCOMPARE(resolvePort(list, QStringLiteral("/dev/ttyUSB0"), QStringLiteral("B")),
                 QStringLiteral("/dev/ttyUSB1"));
        QCOMPARE(resolvePort(list, QStringLiteral("/dev/ttyUSB0"), QStringLiteral("C")), QString());
        QCOMPARE(resolvePort(list, QStringLiteral("/dev/ttyUSB0"), QString()),
                 QStringLiteral("/dev/ttyUSB0"));
        QCOMPARE(resolvePort({}, QStringLiteral("/dev/pts/7"), QStringLiteral("B")),
                 QStringLiteral("/dev/pts/7")); // no USB data at that name: opened as given
    }
};

QTEST_GUILESS_MAIN(TstPortProblems)
#include "tst_port_problems.moc"
