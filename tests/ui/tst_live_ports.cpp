// SPDX-License-Identifier: GPL-3.0-or-later
// The live panel's port list and port problems (docs/live-recording.md, "Ports and their
// problems"), with the machine's port list faked at its seam (live::PortEnumerator): each port
// shows its USB vendor, product and serial number; the receiver chosen for a recording is chosen
// again by its serial number when it comes back as another ttyUSB; every port problem has its own
// translated message (permission: the group and the command), and a port held by another program
// ends the start with that message instead of waiting.
#include "core/live/serial_ports.h"
#include "ui/fonts.h"
#include "ui/language.h"
#include "ui/live/live_panel.h"

#include <QBuffer>
#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QSerialPort>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include <fcntl.h>
#include <pty.h>
#include <unistd.h>

using namespace brakelab;
using live::PortDescription;
using live::PortDiagnosis;
using live::PortProblem;

namespace {

class FakePorts : public live::PortEnumerator
{
public:
    explicit FakePorts(QList<PortDescription> ports) : m_ports(std::move(ports)) {}
    QList<PortDescription> ports() const override { return m_ports; }

private:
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

PortDescription uart(const QString &path)
{
    PortDescription d;
    d.systemLocation = path;
    d.name = QFileInfo(path).fileName();
    return d;
}

QComboBox *portBox(ui::LivePanel &panel)
{
    return panel.findChildren<QComboBox *>().value(0);
}

/// A replay device that delivers nothing: start() saves the chosen port without opening one.
live::SerialReader::DeviceFactory idleFactory()
{
    return [] {
        auto b = std::make_unique<QBuffer>();
        b->open(QIODevice::ReadOnly);
        return std::unique_ptr<QIODevice>(std::move(b));
    };
}

} // namespace

class TstLivePorts : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        ui::Fonts::install();
        QCoreApplication::setOrganizationName(QStringLiteral("BrakeLabTest"));
        QCoreApplication::setApplicationName(QStringLiteral("tst_live_ports"));
        QSettings().clear();
        QVERIFY(m_dir.isValid());
    }

    void cleanupTestCase()
    {
        QSettings().clear();
        ui::Language::set(QStringLiteral("en"));
    }

    void init() { ui::Language::set(QStringLiteral("en")); }

    // ---- The list shows vendor, product and serial number ------------------------------------
    void portListShowsUsbDetails()
    {
        ui::LivePanel panel;
        panel.setPortEnumerator(std::make_shared<FakePorts>(QList<PortDescription>{
            uart(QStringLiteral("/dev/ttyS0")),
            usbPort(QStringLiteral("/dev/ttyUSB0"), QStringLiteral("01A2B3"))}));
        panel.refreshPorts();
        QComboBox *box = portBox(panel);
        QVERIFY(box);
        QCOMPARE(box->count(), 2);
        // The open list: device, vendor, product, serial number, USB ids.
        QCOMPARE(box->itemData(1, Qt::UserRole + 1).toString(),
                 QStringLiteral("/dev/ttyUSB0 — u-blox AG · u-blox GNSS receiver · serial number "
                                "01A2B3 · USB 1546:01a9"));
        QCOMPARE(box->itemData(0, Qt::UserRole + 1).toString(), QStringLiteral("/dev/ttyS0"));
        // The closed box shows the device; its details are under it.
        panel.setPort(QStringLiteral("/dev/ttyUSB0"));
        QCOMPARE(box->currentText(), QStringLiteral("/dev/ttyUSB0"));
        QCOMPARE(panel.portSerialNumber(), QStringLiteral("01A2B3"));
        QCOMPARE(panel.portDetailsText(), QStringLiteral("u-blox AG · u-blox GNSS receiver · serial "
                                                         "number 01A2B3 · USB 1546:01a9"));
        panel.setPort(QStringLiteral("/dev/ttyS0"));
        QVERIFY(panel.portDetailsText().contains(QStringLiteral("No USB details")));
        ui::Language::set(QStringLiteral("zh_CN"));
        panel.setPort(QStringLiteral("/dev/ttyUSB0"));
        QCOMPARE(panel.portDetailsText(), QStringLiteral("u-blox AG · u-blox GNSS receiver · 序列号 "
                                                         "01A2B3 · USB 1546:01a9"));
    }

    // ---- The receiver is chosen again by its serial number after a re-plug ------------------
    void rememberedBySerialNumber()
    {
        QSettings().clear();
        {
            ui::LivePanel panel;
            panel.setPortEnumerator(std::make_shared<FakePorts>(QList<PortDescription>{
                usbPort(QStringLiteral("/dev/ttyUSB0"), QStringLiteral("RECEIVER-7"))}));
            panel.refreshPorts();
            panel.setPort(QStringLiteral("/dev/ttyUSB0"));
            panel.setRecordingFolder(m_dir.filePath(QStringLiteral("remember")));
            panel.setDeviceFactory(idleFactory());
            QVERIFY(panel.start());
            panel.stop();
            QTRY_VERIFY(!panel.isRecording());
        }
        // Next start of the program: the receiver is ttyUSB1 now, and another device has ttyUSB0.
        ui::LivePanel again;
        again.setPortEnumerator(std::make_shared<FakePorts>(QList<PortDescription>{
            usbPort(QStringLiteral("/dev/ttyUSB0"), QStringLiteral("OTHER")),
            usbPort(QStringLiteral("/dev/ttyUSB1"), QStringLiteral("RECEIVER-7"))}));
        again.refreshPorts();
        QCOMPARE(again.port(), QStringLiteral("/dev/ttyUSB1"));
        QCOMPARE(again.portSerialNumber(), QStringLiteral("RECEIVER-7"));
        // A refresh while it is chosen keeps it, whatever the order of the list.
        again.setPortEnumerator(std::make_shared<FakePorts>(QList<PortDescription>{
            usbPort(QStringLiteral("/dev/ttyUSB2"), QStringLiteral("RECEIVER-7")),
            usbPort(QStringLiteral("/dev/ttyUSB0"), QStringLiteral("OTHER"))}));
        again.refreshPorts();
        QCOMPARE(again.port(), QStringLiteral("/dev/ttyUSB2"));
    }

    // ---- Every problem its own message, in both languages -------------------------------------
    void problemMessagesInBothLanguages()
    {
        PortDiagnosis perm;
        perm.problem = PortProblem::PermissionDenied;
        perm.device = QStringLiteral("/dev/ttyUSB0");
        perm.group = QStringLiteral("dialout");
        PortDiagnosis pending = perm;
        pending.groupPendingLogin = true;
        PortDiagnosis busy;
        busy.problem = PortProblem::Busy;
        busy.device = perm.device;
        busy.holderPid = 4242;
        busy.holderName = QStringLiteral("gpsd");
        PortDiagnosis absent;
        absent.problem = PortProblem::NotFound;
        absent.device = perm.device;
        PortDiagnosis unplugged;
        unplugged.problem = PortProblem::Unplugged;
        unplugged.device = perm.device;
        unplugged.sinceMs = QDateTime(QDate(2026, 1, 6), QTime(15, 33, 12)).toMSecsSinceEpoch();
        PortDiagnosis silent;
        silent.problem = PortProblem::NoData;
        silent.device = perm.device;
        const QList<PortDiagnosis> all = {perm, pending, busy, absent, unplugged, silent};

        QStringList english;
        for (const PortDiagnosis &d : all)
            english << ui::LivePanel::problemText(d);
        QVERIFY(english[0].contains(QStringLiteral("group “dialout”")));
        QVERIFY(english[0].contains(QStringLiteral("sudo usermod -aG dialout $USER")));
        QVERIFY(english[0].contains(QStringLiteral("log out and log in again")));
        QVERIFY(english[1].contains(QStringLiteral("was added to the group “dialout”")));
        QVERIFY(!english[1].contains(QStringLiteral("usermod")));
        QVERIFY(english[2].contains(QStringLiteral("in use by another program (gpsd, process 4242)")));
        QVERIFY(english[3].contains(QStringLiteral("does not exist")));
        QVERIFY(english[4].contains(QStringLiteral("unplugged")));
        QVERIFY(english[4].contains(QStringLiteral("15:33:12")));
        QVERIFY(english[5].contains(QStringLiteral("nothing arrives")));
        QCOMPARE(QSet<QString>(english.begin(), english.end()).size(), all.size());

        ui::Language::set(QStringLiteral("zh_CN"));
        QStringList chinese;
        for (const PortDiagnosis &d : all)
            chinese << ui::LivePanel::problemText(d);
        for (int i = 0; i < all.size(); ++i) {
            QVERIFY2(chinese[i] != english[i], qPrintable(chinese[i]));
            QVERIFY2(chinese[i].contains(QStringLiteral("/dev/ttyUSB0")), qPrintable(chinese[i]));
        }
        QVERIFY(chinese[0].contains(QStringLiteral("权限")));
        QVERIFY(chinese[0].contains(QStringLiteral("“dialout”")));
        QVERIFY(chinese[0].contains(QStringLiteral("sudo usermod -aG dialout $USER")));
        QVERIFY(chinese[2].contains(QStringLiteral("gpsd")));
        QVERIFY(chinese[2].contains(QStringLiteral("4242")));
        QVERIFY(chinese[4].contains(QStringLiteral("15:33:12")));

        // Shown in the panel's warning block after a start that ended (not only while recording).
        ui::LivePanel panel;
        live::LiveStatus st;
        st.connection = live::ConnectionState::Failed;
        st.portName = perm.device;
        st.port = perm;
        panel.showStatus(st);
        QVERIFY(panel.warningLabel()->isVisibleTo(&panel));
        QVERIFY(panel.warningLabel()->text().contains(QStringLiteral("sudo usermod -aG dialout $USER")));
        QVERIFY(panel.warningLabel()->text().contains(QStringLiteral("权限")));
    }

    // ---- Another program holds the port: the start ends with that message, no waiting --------
    void busyPortEndsTheStart()
    {
        int master = -1, slave = -1;
        char name[256] = {};
        QVERIFY(::openpty(&master, &slave, name, nullptr, nullptr) == 0);
        ::close(slave);
        const QString path = QString::fromLocal8Bit(name);
        QSerialPort holder;
        holder.setPortName(path);
        QVERIFY2(holder.open(QIODevice::ReadOnly), qPrintable(holder.errorString()));

        ui::Language::set(QStringLiteral("zh_CN"));
        ui::LivePanel panel;
        panel.setPortEnumerator(std::make_shared<FakePorts>(QList<PortDescription>{}));
        panel.refreshPorts();
        panel.setPort(path);
        panel.setRecordingFolder(m_dir.filePath(QStringLiteral("busy")));
        QVERIFY(panel.start());
        QTRY_VERIFY_WITH_TIMEOUT(!panel.isRecording(), 10000);
        QVERIFY(panel.startButton()->isEnabled());
        const QString shown = panel.warningLabel()->text();
        QVERIFY2(shown.contains(path), qPrintable(shown));
        QVERIFY2(shown.contains(QStringLiteral("占用")), qPrintable(shown));
        QVERIFY(panel.itemText(ui::LivePanel::Item::Connection).contains(path));
        // The notice says it in Chinese too, not in the core's English.
        QVERIFY2(panel.noticeTexts().last().contains(QStringLiteral("占用")),
                 qPrintable(panel.noticeTexts().last()));
        holder.close();
        ::close(master);
    }
};

QTEST_MAIN(TstLivePorts)
#include "tst_live_ports.moc"
