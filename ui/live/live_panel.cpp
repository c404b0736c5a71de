// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/live/live_panel.h"

#include "ui/labels.h"
#include "ui/run_list_model.h"
#include "ui/live/journal_recovery.h"
#include "ui/live/live_speed_chart.h"

#include <QComboBox>
#include <QDateTime>
#include <QDir>
#include <QEvent>
#include <QFileDialog>
#include <QFormLayout>
#include <QFrame>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QScrollArea>
#include <QSettings>
#include <QStyle>
#include <QStyledItemDelegate>
#include <QToolButton>
#include <QVBoxLayout>

#include <cmath>

namespace brakelab::ui {

namespace {

const QString kPortKey = QStringLiteral("live/port");
const QString kPortSerialKey = QStringLiteral("live/portSerialNumber");
const QString kBaudKey = QStringLiteral("live/baud");
constexpr int kDetailRole = Qt::UserRole + 1; ///< port list: device with its USB details

/// The port list shows each port with its USB vendor, product and serial number; the closed box
/// shows the device only (its details are in the label under it), so it is never cut off.
class PortItemDelegate : public QStyledItemDelegate
{
public:
    using QStyledItemDelegate::QStyledItemDelegate;

protected:
    void initStyleOption(QStyleOptionViewItem *option, const QModelIndex &index) const override
    {
        QStyledItemDelegate::initStyleOption(option, index);
        const QString detail = index.data(kDetailRole).toString();
        if (!detail.isEmpty())
            option->text = detail;
    }
};

// Colours of the status: the same green/amber/red as the run list badges.
const QString kOk = QStringLiteral("color: #1b7f3b; font-weight: bold;");
const QString kWarn = QStringLiteral("color: #b36b00; font-weight: bold;");
const QString kBad = QStringLiteral("color: #c62828; font-weight: bold;");

QLabel *boldTitle(QWidget *parent)
{
    auto *l = new QLabel(parent);
    QFont f = l->font();
    f.setBold(true);
    l->setFont(f);
    return l;
}

} // namespace

LivePanel::LivePanel(QWidget *parent) : QWidget(parent)
{
    setObjectName(QStringLiteral("livePanel"));
    setMinimumWidth(340);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);

    // ---- Receiver: port, baud rate, folder, start/stop
    m_receiverBox = new QGroupBox(this);
    auto *form = new QGridLayout(m_receiverBox);
    m_portLabel = new QLabel(m_receiverBox);
    m_portBox = new QComboBox(m_receiverBox);
    m_portBox->setEditable(true); // pty links and device names not (yet) listed
    m_portBox->setInsertPolicy(QComboBox::NoInsert);
    m_portBox->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_portBox->setMinimumContentsLength(16);
    m_portBox->setItemDelegate(new PortItemDelegate(m_portBox));
    m_portInfo = new QLabel(m_receiverBox);
    m_portInfo->setObjectName(QStringLiteral("livePortInfo"));
    m_portInfo->setWordWrap(true);
    m_portInfo->setTextInteractionFlags(Qt::TextSelectableByMouse);
    connect(m_portBox, &QComboBox::currentIndexChanged, this, &LivePanel::updatePortInfo);
    connect(m_portBox, &QComboBox::editTextChanged, this, &LivePanel::updatePortInfo);
    m_refresh = new QToolButton(m_receiverBox);
    m_refresh->setIcon(style()->standardIcon(QStyle::SP_BrowserReload));
    connect(m_refresh, &QToolButton::clicked, this, &LivePanel::refreshPorts);
    m_baudLabel = new QLabel(m_receiverBox);
    m_baudBox = new QComboBox(m_receiverBox);
    for (qint32 baud : live::standardBaudRates())
        m_baudBox->addItem(QString::number(baud), baud);
    m_folderLabel = new QLabel(m_receiverBox);
    m_folder = new QLineEdit(m_receiverBox);
    m_browse = new QToolButton(m_receiverBox);
    m_browse->setIcon(style()->standardIcon(QStyle::SP_DirOpenIcon));
    connect(m_browse, &QToolButton::clicked, this, &LivePanel::browseFolder);
    connect(m_folder, &QLineEdit::editingFinished, this,
            [this] { ui::setRecordingFolder(m_folder->text()); });
    m_start = new QPushButton(style()->standardIcon(QStyle::SP_MediaPlay), QString(),
                              m_receiverBox);
    m_stop = new QPushButton(style()->standardIcon(QStyle::SP_MediaStop), QString(),
                             m_receiverBox);
    connect(m_start, &QPushButton::clicked, this, [this] { start(); });
    connect(m_stop, &QPushButton::clicked, this, &LivePanel::stop);
    form->addWidget(m_portLabel, 0, 0);
    form->addWidget(m_portBox, 0, 1);
    form->addWidget(m_refresh, 0, 2);
    form->addWidget(m_portInfo, 1, 1, 1, 2);
    form->addWidget(m_baudLabel, 2, 0);
    form->addWidget(m_baudBox, 2, 1, 1, 2);
    form->addWidget(m_folderLabel, 3, 0);
    form->addWidget(m_folder, 3, 1);
    form->addWidget(m_browse, 3, 2);
    auto *buttons = new QHBoxLayout;
    buttons->addWidget(m_start);
    buttons->addWidget(m_stop);
    form->addLayout(buttons, 4, 0, 1, 3);
    form->setColumnStretch(1, 1);
    m_settingsRows = {m_portLabel, m_portBox, m_refresh, m_portInfo, m_baudLabel, m_baudBox,
                      m_folderLabel, m_folder, m_browse};
    layout->addWidget(m_receiverBox);

    // ---- At a glance: what the operator reads from the driver's seat, at arm's length
    // (docs/gui.md, "Small screens"): the receiver's state and the last run in large type.
    auto *glance = new QFrame(this);
    glance->setObjectName(QStringLiteral("liveGlance"));
    glance->setFrameShape(QFrame::StyledPanel);
    m_glance = glance;
    auto *glanceLayout = new QGridLayout(glance);
    glanceLayout->setContentsMargins(6, 4, 6, 6);
    glanceLayout->setVerticalSpacing(0);
    QFont stateFont = font();
    stateFont.setPointSizeF(stateFont.pointSizeF() * 1.4);
    stateFont.setBold(true);
    QFont bigFont = font();
    bigFont.setPointSizeF(bigFont.pointSizeF() * 2.0);
    bigFont.setBold(true);
    m_glanceState = new QLabel(glance);
    m_glanceState->setFont(stateFont);
    m_glanceState->setWordWrap(true);
    m_lastRunTitle = new QLabel(glance);
    m_lastRunTitle->setWordWrap(true);
    glanceLayout->addWidget(m_glanceState, 0, 0, 1, 2);
    glanceLayout->addWidget(m_lastRunTitle, 1, 0, 1, 2);
    for (int i = 0; i < 4; ++i) {
        m_glanceName[i] = new QLabel(glance);
        m_glanceValue[i] = new QLabel(glance);
        m_glanceValue[i]->setFont(bigFont);
        m_glanceValue[i]->setTextInteractionFlags(Qt::TextSelectableByMouse);
        glanceLayout->addWidget(m_glanceName[i], 2 + 2 * (i / 2), i % 2);
        glanceLayout->addWidget(m_glanceValue[i], 3 + 2 * (i / 2), i % 2);
    }
    glanceLayout->setColumnStretch(0, 1);
    glanceLayout->setColumnStretch(1, 1);
    layout->addWidget(glance);

    // ---- Details below, in a scroll area: the panel fits a laptop screen's height.
    auto *details = new QWidget;
    auto *detailsLayout = new QVBoxLayout(details);
    detailsLayout->setContentsMargins(0, 0, 0, 0);
    auto *scroll = new QScrollArea(this);
    scroll->setObjectName(QStringLiteral("liveDetails"));
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setWidgetResizable(true);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);

    // ---- Status
    m_statusBox = new QGroupBox(details);
    auto *grid = new QFormLayout(m_statusBox);
    grid->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    grid->setRowWrapPolicy(QFormLayout::DontWrapRows);
    for (Row &r : m_rows) {
        r.name = new QLabel(m_statusBox);
        r.value = new QLabel(m_statusBox);
        r.value->setTextInteractionFlags(Qt::TextSelectableByMouse);
        r.value->setWordWrap(true);
        grid->addRow(r.name, r.value);
    }
    QFont big = m_rows[int(Item::Fix)].value->font();
    big.setPointSizeF(big.pointSizeF() * 1.25);
    for (Item i : {Item::Fix, Item::Rate, Item::Speed})
        m_rows[int(i)].value->setFont(big);

    // ---- Warnings: one red block, hidden while all is well.
    m_warning = new QLabel(this);
    m_warning->setObjectName(QStringLiteral("liveWarning"));
    m_warning->setWordWrap(true);
    m_warning->setStyleSheet(QStringLiteral(
        "QLabel#liveWarning { background: #c62828; color: white; font-weight: bold;"
        " padding: 6px; border-radius: 3px; }"));
    m_warning->hide();
    layout->addWidget(m_warning);

    // ---- Status, live chart and notices
    detailsLayout->addWidget(m_statusBox);
    m_chartTitle = boldTitle(details);
    detailsLayout->addWidget(m_chartTitle);
    m_chart = new LiveSpeedChart(details);
    detailsLayout->addWidget(m_chart, 1);
    m_noticeTitle = boldTitle(details);
    detailsLayout->addWidget(m_noticeTitle);
    m_notices = new QListWidget(details);
    m_notices->setWordWrap(true);
    m_notices->setMinimumHeight(90);
    m_notices->setMaximumHeight(120);
    detailsLayout->addWidget(m_notices);
    scroll->setWidget(details);
    layout->addWidget(scroll, 1);

    // The port list is read by refreshPorts() (which selects the remembered receiver), and
    // again whenever a test installs its own list (setPortEnumerator).
    refreshPorts();
    const QSettings settings;
    setBaudRate(settings.value(kBaudKey, 115200).toInt());
    m_folder->setText(ui::recordingFolder());
    retranslateUi();
    updateButtons();
}

LivePanel::~LivePanel()
{
    // LiveSession's destructor stops the recorder (journal closed cleanly) and joins the thread;
    // the chart must not read its series afterwards.
    m_chart->setSource(nullptr);
    delete m_live;
}

void LivePanel::setUnits(const Units &units)
{
    m_units = units;
    m_chart->setUnits(units);
    if (m_hasStatus)
        showStatus(m_last);
}

// ---- Settings -----------------------------------------------------------------------------------

void LivePanel::refreshPorts()
{
    // Keep the chosen receiver: by its USB serial number (it may have another name after a
    // re-plug), else by name; at start-up the one remembered from the last recording.
    QString keepSerial = portSerialNumber();
    QString keep = port();
    const QSettings settings;
    if (keepSerial.isEmpty()
        && (keep.isEmpty() || keep == settings.value(kPortKey).toString())) {
        keep = settings.value(kPortKey).toString();
        keepSerial = settings.value(kPortSerialKey).toString();
    }
    const QSignalBlocker block(m_portBox);
    m_portBox->clear();
    m_listed = live::availableSerialPorts(m_ports.get());
    int widest = 0;
    for (const live::PortDescription &p : m_listed) {
        const QString usb = usbDetails(p);
        const QString full = usb.isEmpty() ? p.systemLocation
                                           : QStringLiteral("%1 \u2014 %2").arg(p.systemLocation, usb);
        m_portBox->addItem(p.systemLocation, p.systemLocation);
        m_portBox->setItemData(m_portBox->count() - 1, full, kDetailRole);
        m_portBox->setItemData(m_portBox->count() - 1, full, Qt::ToolTipRole);
        widest = std::max(widest, m_portBox->fontMetrics().horizontalAdvance(full));
    }
    // The open list is as wide as its widest entry (the closed box stays narrow).
    m_portBox->view()->setMinimumWidth(widest + 4 * style()->pixelMetric(QStyle::PM_ScrollBarExtent));
    int found = -1;
    if (!keepSerial.isEmpty())
        for (int i = 0; i < m_listed.size() && found < 0; ++i)
            if (m_listed[i].serialNumber == keepSerial)
                found = i;
    if (found >= 0)
        m_portBox->setCurrentIndex(found);
    else if (!keep.isEmpty())
        setPort(keep);
    else if (m_portBox->count() > 0)
        m_portBox->setCurrentIndex(0);
    updatePortInfo();
}

void LivePanel::setPort(const QString &name)
{
    const int i = m_portBox->findData(name);
    if (i >= 0)
        m_portBox->setCurrentIndex(i);
    else
        m_portBox->setEditText(name);
    updatePortInfo();
}

QString LivePanel::port() const
{
    const int i = m_portBox->currentIndex();
    // A listed port shows its system location; a typed one is taken as typed.
    if (i >= 0 && m_portBox->currentText() == m_portBox->itemText(i))
        return m_portBox->itemData(i).toString();
    return m_portBox->currentText().trimmed();
}

std::optional<live::PortDescription> LivePanel::currentListedPort() const
{
    const int i = m_portBox->currentIndex();
    if (i < 0 || i >= m_listed.size() || m_portBox->currentText() != m_portBox->itemText(i))
        return std::nullopt;
    return m_listed[i];
}

QString LivePanel::portSerialNumber() const
{
    const auto p = currentListedPort();
    return p ? p->serialNumber : QString();
}

QString LivePanel::portDetailsText() const
{
    return m_portInfo->text();
}

void LivePanel::updatePortInfo()
{
    if (!m_portInfo)
        return;
    const auto p = currentListedPort();
    QString text;
    if (p)
        text = usbDetails(*p);
    if (text.isEmpty())
        text = p ? tr("No USB details (a built-in serial port or a virtual one)")
                 : m_portBox->currentText().trimmed().isEmpty()
                       ? tr("No serial port found: plug the receiver in, then refresh the list.")
                       : tr("Not in the list of ports: the name is used as typed.");
    m_portInfo->setText(text);
}

QString LivePanel::usbDetails(const live::PortDescription &p)
{
    QStringList parts;
    if (!p.manufacturer.isEmpty())
        parts << p.manufacturer;
    if (!p.description.isEmpty())
        parts << p.description;
    if (!p.serialNumber.isEmpty())
        parts << tr("serial number %1").arg(p.serialNumber);
    if (p.hasIds)
        parts << tr("USB %1:%2")
                     .arg(p.vendorId, 4, 16, QLatin1Char('0'))
                     .arg(p.productId, 4, 16, QLatin1Char('0'));
    return parts.join(QStringLiteral(" · "));
}

void LivePanel::setBaudRate(qint32 baud)
{
    int i = m_baudBox->findData(baud);
    if (i < 0) {
        m_baudBox->addItem(QString::number(baud), baud);
        i = m_baudBox->count() - 1;
    }
    m_baudBox->setCurrentIndex(i);
}

qint32 LivePanel::baudRate() const
{
    return m_baudBox->currentData().toInt();
}

void LivePanel::setRecordingFolder(const QString &folder)
{
    m_folder->setText(folder);
    ui::setRecordingFolder(folder);
}

QString LivePanel::recordingFolder() const
{
    return m_folder->text().trimmed();
}

void LivePanel::browseFolder()
{
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Recording folder"),
                                                          recordingFolder());
    if (!dir.isEmpty())
        setRecordingFolder(dir);
}

// ---- Recording ----------------------------------------------------------------------------------

bool LivePanel::isRecording() const
{
    return m_live && m_live->isRunning();
}

bool LivePanel::start()
{
    if (isRecording())
        return false;
    const QString portName = port();
    if (portName.isEmpty() && !m_factory) {
        addNoticeLine(tr("Choose the receiver's serial port first."));
        return false;
    }
    // Every recording gets its own folder: a journal is never overwritten (docs/live-recording.md).
    const QString root = recordingFolder();
    const QString stamp = QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss"));
    QString dir = QDir(root).filePath(stamp);
    for (int n = 2; QFileInfo::exists(dir); ++n)
        dir = QDir(root).filePath(QStringLiteral("%1-%2").arg(stamp).arg(n));
    if (root.isEmpty() || !QDir().mkpath(dir)) {
        addNoticeLine(tr("The recording folder %1 cannot be created.")
                          .arg(QDir::toNativeSeparators(dir)));
        return false;
    }
    ui::setRecordingFolder(root);
    // Remembered by name and by USB serial number: next time (or after a re-plug as another
    // ttyUSB) the same receiver is chosen again.
    const QString serialNumber = portSerialNumber();
    QSettings().setValue(kPortKey, portName);
    QSettings().setValue(kPortSerialKey, serialNumber);
    QSettings().setValue(kBaudKey, baudRate());

    live::RecorderSettings s;
    s.serial.portName = portName.isEmpty() ? QStringLiteral("replay") : portName;
    s.serial.baudRate = baudRate();
    s.serial.serialNumber = serialNumber;
    s.ports = m_ports;
    s.outDir = dir;
    if (m_evaluation) {
        const LiveEvaluation e = m_evaluation();
        m_preset = e.preset;
        s.live.conditions = e.conditions;
        s.live.conditions.preset = m_preset ? &*m_preset : nullptr;
        s.live.decoderOptions.base = e.base;
        s.live.decoderOptions.receiverProfile = e.receiverProfile;
    }

    m_chart->setSource(nullptr);
    delete m_live;
    m_live = new live::LiveSession(this);
    connect(m_live, &live::LiveSession::statusChanged, this, &LivePanel::showStatus);
    connect(m_live, &live::LiveSession::epochsReceived, m_chart,
            &LiveSpeedChart::scheduleRedraw);
    connect(m_live, &live::LiveSession::runCompleted, this, &LivePanel::showLastRun);
    connect(m_live, &live::LiveSession::runCompleted, this, &LivePanel::runCompleted);
    connect(m_live, &live::LiveSession::noticeRaised, this, &LivePanel::showNotice);
    connect(m_live, &live::LiveSession::stopped, this, &LivePanel::recordingStopped);
    m_chart->clear();
    m_chart->setSource(&m_live->speedSeries());
    m_hasStatus = false;
    m_lastRun.reset();
    m_lastError.clear();
    m_currentDir = dir;
    if (!m_live->start(s, m_factory)) {
        addNoticeLine(tr("The recorder could not be started."));
        return false;
    }
    addNoticeLine(tr("Recording started: %1").arg(QDir::toNativeSeparators(dir)));
    updateButtons();
    showStatus(m_live->status());
    emit recordingChanged(true);
    return true;
}

void LivePanel::stop()
{
    if (isRecording())
        m_live->stop();
    m_stop->setEnabled(false);
}

void LivePanel::recordingStopped(const QString &error)
{
    m_lastError = error;
    // A port problem and the journal's errors in words; anything else in the core's.
    const bool explained = m_hasStatus && m_last.port.problem != live::PortProblem::None;
    const bool coded = m_hasStatus && m_last.fault.message != core::MessageCode::None;
    if (!error.isEmpty())
        addNoticeLine(tr("Recording stopped with an error: %1")
                          .arg(explained ? problemText(m_last.port)
                               : coded   ? Labels::errorDetail(m_last.fault)
                                         : error));
    else
        addNoticeLine(tr("Recording stopped; the journal is closed."));
    updateButtons();
    if (m_hasStatus)
        showStatus(m_last);
    emit recordingChanged(false);
}

void LivePanel::updateButtons()
{
    const bool rec = isRecording();
    m_start->setEnabled(!rec);
    m_stop->setEnabled(rec);
    for (QWidget *w : std::initializer_list<QWidget *>{m_portBox, m_baudBox, m_folder, m_browse,
                                                       m_refresh})
        w->setEnabled(!rec);
    // While recording the settings cannot change: their rows make room for the glance block
    // (the connection row says port and baud rate).
    for (QWidget *w : std::as_const(m_settingsRows))
        w->setVisible(!rec);
}

// ---- Status -------------------------------------------------------------------------------------

QString LivePanel::fixName(int q)
{
    switch (q) {
    case core::fix::kNone:
        return tr("No fix");
    case core::fix::kAutonomous:
        return tr("Single point (no corrections)");
    case core::fix::kDifferential:
        return tr("Differential (DGNSS)");
    case core::fix::kPps:
        return tr("PPS");
    case core::fix::kRtkFixed:
        return tr("RTK fixed");
    case core::fix::kRtkFloat:
        return tr("RTK float");
    case core::fix::kDeadReckoning:
        return tr("Dead reckoning");
    case core::fix::kManual:
        return tr("Manual input");
    case core::fix::kSimulated:
        return tr("Simulated");
    default:
        return tr("Unknown (%1)").arg(q);
    }
}

void LivePanel::showStatus(const live::LiveStatus &st)
{
    m_last = st;
    m_hasStatus = true;
    auto set = [this](Item i, const QString &text, const QString &style = QString()) {
        m_rows[int(i)].value->setText(text);
        m_rows[int(i)].value->setStyleSheet(style);
    };
    const QString dash = Units::missing();
    const bool rec = isRecording();

    QString conn;
    QString connStyle;
    const QString port = st.portName.isEmpty() ? this->port() : st.portName;
    switch (st.connection) {
    case live::ConnectionState::Closed:
        conn = rec ? tr("Starting…") : tr("Not recording");
        break;
    case live::ConnectionState::Opening:
        conn = tr("Waiting for %1…").arg(port);
        connStyle = kWarn;
        break;
    case live::ConnectionState::Connected:
        conn = tr("Recording from %1 at %2 Bd").arg(port).arg(st.baudRate);
        connStyle = kOk;
        break;
    case live::ConnectionState::Reconnecting:
        conn = tr("Link lost, reconnecting to %1…").arg(port);
        connStyle = kBad;
        break;
    case live::ConnectionState::Failed:
        conn = tr("Cannot open %1").arg(port);
        connStyle = kBad;
        break;
    }
    // What went wrong, where the warning block does not explain the port's problem: the
    // journal's error in words, else the core's own detail (the replay device).
    if (st.port.problem == live::PortProblem::None
        && st.connection != live::ConnectionState::Connected
        && st.connection != live::ConnectionState::Closed) {
        const QString why = st.fault.message != core::MessageCode::None
            ? Labels::errorDetail(st.fault)
            : st.detail;
        if (!why.isEmpty())
            conn += QStringLiteral("\n") + why;
    }
    set(Item::Connection, conn, connStyle);

    // The receiver's fix, speed and rate only while it is connected: after a pulled cable the
    // last values would describe a receiver that is gone.
    const bool receiverHere = st.connection == live::ConnectionState::Connected
        || st.connection == live::ConnectionState::Closed;
    if (st.hasEpoch && receiverHere) {
        const int q = st.last.fixQuality;
        set(Item::Fix, fixName(q),
            q == core::fix::kRtkFixed ? kOk : q == core::fix::kRtkFloat ? kWarn : kBad);
        set(Item::Satellites,
            st.last.satellites >= 0 ? QString::number(st.last.satellites) : dash);
        set(Item::CorrectionAge, std::isfinite(st.last.correctionAgeS)
                                     ? m_units.formatTime(st.last.correctionAgeS, 1)
                                     : dash);
        set(Item::Speed, m_units.formatSpeed(st.last.speedMps));
        set(Item::Heading, std::isfinite(st.last.headingDeg)
                               ? tr("%1 (%2)").arg(m_units.formatAngle(st.last.headingDeg),
                                                   Labels::headingSource(st.last.headingSource))
                               : dash);
    } else {
        for (Item i : {Item::Fix, Item::Satellites, Item::CorrectionAge, Item::Speed,
                       Item::Heading})
            set(i, dash);
    }
    const bool rateKnown = std::isfinite(st.updateRateHz) && receiverHere;
    set(Item::Rate, rateKnown ? tr("%1 Hz").arg(m_units.formatNumber(st.updateRateHz, 1)) : dash,
        !rateKnown ? QString() : (st.warnings & live::warning::kLowRate) ? kBad : kOk);
    const double since = st.secondsSinceLastEpoch();
    set(Item::SinceLastEpoch,
        std::isfinite(since) && rec ? m_units.formatTime(since, 1) : dash,
        (st.warnings & live::warning::kStale) && rec ? kBad : QString());
    QString phase;
    switch (st.phase) {
    case live::RunPhase::Idle:
        phase = tr("Waiting for the pedal");
        break;
    case live::RunPhase::Braking:
        phase = tr("Braking");
        break;
    case live::RunPhase::Standstill:
        phase = tr("Standstill, run ends shortly");
        break;
    }
    set(Item::Phase, phase, st.phase == live::RunPhase::Idle ? QString() : kWarn);
    set(Item::Counters, tr("%1 epochs, %2 pedal events, %3 runs, %4 notices")
                            .arg(st.epochsDecoded)
                            .arg(st.eventsSeen)
                            .arg(st.runsCompleted)
                            .arg(st.noticesRaised));
    // The subfolder's name; the whole path in the tooltip (the panel is narrow).
    set(Item::Folder, m_currentDir.isEmpty() ? dash : QFileInfo(m_currentDir).fileName());
    m_rows[int(Item::Folder)].value->setToolTip(QDir::toNativeSeparators(m_currentDir));

    // Warnings: only while recording (a stopped recorder is "stale" and "disconnected" anyway);
    // the port's problem also after a start it ended (permission, busy, missing device).
    const quint32 w = rec ? st.warnings : 0;
    QStringList lines;
    const bool showProblem = st.port.problem != live::PortProblem::None
        && st.port.problem != live::PortProblem::Undecodable // the kNoEpochs line says it
        && (rec || st.connection == live::ConnectionState::Failed);
    if (showProblem)
        lines << problemText(st.port);
    if ((w & live::warning::kDisconnected) && !showProblem)
        lines << tr("Receiver disconnected: reconnecting, the journal continues.");
    if (w & live::warning::kNoEpochs)
        lines << tr("Bytes arrive but nothing decodes: check the baud rate and the receiver's "
                    "output messages.");
    if (w & live::warning::kTimeWentBack)
        lines << tr("The receiver's epochs do not advance in time (%1, after %2): they are not used. "
                    "Was the receiver restarted or another one plugged in? Stop and start the "
                    "recording.")
                     .arg(Labels::clockTime(st.droppedEpochTimeS, st.droppedEpochAbsolute),
                          Labels::clockTime(st.last.timeS, st.droppedEpochAbsolute));
    if (w & live::warning::kStale)
        lines << tr("No epoch for %1.").arg(m_units.formatTime(since, 1));
    if (w & live::warning::kLowRate)
        lines << tr("Update rate %1 Hz is below 20 Hz (GB/T 44415 5.4.1.3).")
                     .arg(m_units.formatNumber(st.updateRateHz, 1));
    if (w & live::warning::kNotRtkFixed)
        lines << tr("The fix is not RTK fixed (%1): runs now are not valid (6.2.6).")
                     .arg(fixName(st.last.fixQuality));
    if (w & live::warning::kNoPedalInput)
        lines << tr("No brake pedal event input seen yet: check the pedal switch on the "
                    "receiver's event input.");
    m_shownWarnings = w;
    m_warning->setText(QStringLiteral("⚠ ") + lines.join(QStringLiteral("\n⚠ ")));
    m_warning->setVisible(!lines.isEmpty());
    updateGlance();
}

void LivePanel::showLastRun(const live::LiveRun &run)
{
    m_lastRun = run;
    m_lastRun->run = core::RecordedRun(); // the figures are enough here
    updateGlance();
}

void LivePanel::updateGlance()
{
    const live::LiveStatus &st = m_last;
    const bool rec = isRecording();
    // State: recording or not, fix and rate, in the colour of the fix.
    QString state;
    QString colour = QStringLiteral("#555555");
    if (!rec) {
        state = st.connection == live::ConnectionState::Failed ? tr("Not recording: see below")
                                                              : tr("Not recording");
        if (st.connection == live::ConnectionState::Failed)
            colour = QStringLiteral("#c62828");
    } else if (st.connection != live::ConnectionState::Connected) {
        state = st.connection == live::ConnectionState::Reconnecting
            ? tr("Receiver lost: reconnecting") : tr("Waiting for the receiver");
        colour = QStringLiteral("#c62828");
    } else if (!st.hasEpoch) {
        state = tr("Connected, no position yet");
        colour = QStringLiteral("#b36b00");
    } else {
        const int q = st.last.fixQuality;
        state = tr("%1 · %2").arg(fixName(q),
                                  std::isfinite(st.updateRateHz)
                                      ? tr("%1 Hz").arg(m_units.formatNumber(st.updateRateHz, 1))
                                      : Units::missing());
        colour = q == core::fix::kRtkFixed ? QStringLiteral("#1b7f3b")
            : q == core::fix::kRtkFloat    ? QStringLiteral("#b36b00")
                                           : QStringLiteral("#c62828");
        if (st.warnings & live::warning::kLowRate)
            colour = QStringLiteral("#c62828");
    }
    m_glanceState->setText(QStringLiteral("● ") + state);
    m_glanceState->setStyleSheet(QStringLiteral("color: %1;").arg(colour));

    const QString names[4] = {tr("Initial speed v_a0"), tr("Braking distance S"), tr("MFDD"),
                              tr("Verdict")};
    for (int i = 0; i < 4; ++i)
        m_glanceName[i]->setText(names[i]);
    if (!m_lastRun) {
        m_lastRunTitle->setText(rec ? tr("Last run: none yet in this recording")
                                    : tr("Last run: none"));
        for (QLabel *v : m_glanceValue) {
            v->setText(Units::missing());
            v->setStyleSheet(QString());
        }
        return;
    }
    const core::BrakeRunResult &r = m_lastRun->result;
    m_lastRunTitle->setText(tr("Last run: run %1 of this recording").arg(m_lastRun->index + 1));
    m_glanceValue[0]->setText(m_units.formatSpeed(r.vA0Mps));
    m_glanceValue[1]->setText(m_units.formatDistance(r.brakingDistanceM));
    m_glanceValue[2]->setText(m_units.formatDecel(r.mfddMps2));
    m_glanceValue[3]->setText(Labels::runStatus(r));
    const QString key = RunListModel::statusKey(r);
    m_glanceValue[3]->setStyleSheet(key == QLatin1String("pass") ? kOk
                                    : key == QLatin1String("fail") ? kBad
                                    : key == QLatin1String("invalid") ? kWarn
                                                                      : QString());
}

QStringList LivePanel::glanceTexts() const
{
    QStringList out{m_glanceState->text(), m_lastRunTitle->text()};
    for (const QLabel *v : m_glanceValue)
        out << v->text();
    return out;
}

QString LivePanel::problemText(const live::PortDiagnosis &d)
{
    const QString dev = d.device;
    switch (d.problem) {
    case live::PortProblem::None:
        return QString();
    case live::PortProblem::PermissionDenied:
        if (d.group.isEmpty())
            return tr("Permission denied on %1: this user may not open it (%2).")
                .arg(dev, d.systemText);
        if (d.groupPendingLogin)
            return tr("Permission denied on %1: this user was added to the group “%2”, but this "
                      "login started before that. Log out and log in again (or restart the "
                      "computer), then start the recording again.")
                .arg(dev, d.group);
        return tr("Permission denied on %1: the port belongs to the group “%2” and this user is "
                  "not in it. In a terminal run\n    sudo usermod -aG %2 $USER\nthen log out "
                  "and log in again (or restart the computer), then start the recording again.")
            .arg(dev, d.group);
    case live::PortProblem::Busy:
        if (d.holderPid > 0)
            return tr("%1 is in use by another program (%2, process %3). Close that program, then "
                      "start the recording again.")
                .arg(dev, d.holderName.isEmpty() ? QStringLiteral("?") : d.holderName)
                .arg(d.holderPid);
        return tr("%1 is in use by another program (a terminal program, another recorder, gpsd "
                  "or ModemManager). Close it, then start the recording again.")
            .arg(dev);
    case live::PortProblem::NotFound:
        if (!d.serialNumber.isEmpty())
            return tr("The receiver with serial number %1 is not connected. Plug it in: it is "
                      "found under whatever name it gets.")
                .arg(d.serialNumber);
        return tr("%1 does not exist: the receiver is not plugged in, or it has another name now. "
                  "Plug it in and refresh the list of ports.")
            .arg(dev);
    case live::PortProblem::Unplugged:
        return tr("The receiver on %1 was unplugged, or its cable lost contact, at %2. Plug it in "
                  "again: the recording continues, nothing received so far is lost.")
            .arg(dev, d.sinceMs > 0 ? QDateTime::fromMSecsSinceEpoch(d.sinceMs)
                                          .toString(QStringLiteral("HH:mm:ss"))
                                    : Units::missing());
    case live::PortProblem::NoData:
        return tr("%1 is open, but nothing arrives: no receiver on this port? Check that the "
                  "receiver is switched on, connected to this port and sends its output on it.")
            .arg(dev);
    case live::PortProblem::Undecodable:
        return tr("Bytes arrive on %1 but nothing decodes: check the baud rate and the receiver's "
                  "output messages.")
            .arg(dev);
    case live::PortProblem::Other:
        return tr("%1 cannot be opened: %2").arg(dev, d.systemText);
    }
    return QString();
}

QString LivePanel::itemText(Item item) const
{
    return m_rows[int(item)].value->text();
}

// ---- Notices ------------------------------------------------------------------------------------

QString LivePanel::noticeText(const live::LiveNotice &n, const Units &units)
{
    switch (n.kind) {
    case live::LiveNotice::Kind::StopWithoutPedal: {
        const QString what = tr("Stop without pedal event from %1 (mean deceleration %2): not "
                                "evaluated, no run is guessed.")
                                 .arg(units.formatSpeed(n.speedKmh / 3.6),
                                      units.formatDecel(n.decelMps2));
        return what + u' '
            + (n.pedalInputEverSeen
                   ? tr("Was the brake pedal switch pressed?")
                   : tr("No pedal event has been seen in this session: is the pedal switch "
                        "connected?"));
    }
    case live::LiveNotice::Kind::LeftRtkFixed:
        return tr("The fix left RTK fixed.");
    case live::LiveNotice::Kind::RunNotEvaluable:
        return tr("Run %1 could not be evaluated: %2")
            .arg(n.run)
            .arg(n.error.message == core::MessageCode::None && n.error.detail.isEmpty()
                     ? tr("no braking run was found in its data.")
                     : Labels::errorDetail(n.error));
    case live::LiveNotice::Kind::Gap:
        return tr("The receiver link was lost and reopened; the gap is marked in the journal.");
    case live::LiveNotice::Kind::RunInterrupted:
        return tr("Run %1: recording interrupted at %2 (receiver disconnected); not judged.")
            .arg(n.runIndex + 1)
            .arg(Labels::clockTime(n.timeS, n.absoluteTime));
    }
    return n.detail;
}

void LivePanel::showNotice(const live::LiveNotice &notice)
{
    addNoticeLine(noticeText(notice, m_units));
    if (notice.kind != live::LiveNotice::Kind::LeftRtkFixed)
        m_notices->item(m_notices->count() - 1)->setForeground(QColor(0xc6, 0x28, 0x28));
    emit noticeRaised(notice);
}

void LivePanel::addNoticeLine(const QString &text)
{
    const QString time = QTime::currentTime().toString(QStringLiteral("HH:mm:ss"));
    m_notices->addItem(QStringLiteral("%1  %2").arg(time, text));
    m_notices->scrollToBottom();
    // Bounded: a long session keeps the last 200 lines.
    while (m_notices->count() > 200)
        delete m_notices->takeItem(0);
}

QStringList LivePanel::noticeTexts() const
{
    QStringList out;
    for (int i = 0; i < m_notices->count(); ++i)
        out << m_notices->item(i)->text();
    return out;
}

// ---- Language -----------------------------------------------------------------------------------

void LivePanel::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QWidget::changeEvent(event);
}

void LivePanel::retranslateUi()
{
    m_receiverBox->setTitle(tr("Receiver"));
    m_statusBox->setTitle(tr("Status"));
    m_portLabel->setText(tr("Port"));
    m_baudLabel->setText(tr("Baud rate"));
    m_folderLabel->setText(tr("Folder"));
    m_refresh->setToolTip(tr("Refresh the list of serial ports"));
    m_browse->setToolTip(tr("Choose the recording folder (each recording gets a subfolder)"));
    m_start->setText(tr("Start recording"));
    m_stop->setText(tr("Stop"));
    const QString names[] = {tr("Connection"),      tr("Fix"),
                             tr("Satellites"),      tr("Update rate"),
                             tr("Correction age"),  tr("Speed"),
                             tr("Heading"),         tr("Since last epoch"),
                             tr("Run"),             tr("Received"),
                             tr("Recording")};
    static_assert(std::size(names) == std::size_t(Item::Folder) + 1);
    for (std::size_t i = 0; i < std::size(names); ++i)
        m_rows[i].name->setText(names[i]);
    m_chartTitle->setText(tr("Live speed (last 60 s)"));
    m_noticeTitle->setText(tr("Notices"));
    m_chart->retranslate();
    updatePortInfo(); // the hint under the port box is a text of this language too
    if (m_hasStatus)
        showStatus(m_last);
    else
        showStatus(live::LiveStatus{});
}

} // namespace brakelab::ui
