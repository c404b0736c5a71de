// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/plots/chart_view.h"

#include "ui/plots/chart_controller.h"

#include <QGraphicsRectItem>
#include <QGraphicsSimpleTextItem>
#include <QLegend>
#include <QLegendMarker>
#include <QMouseEvent>
#include <QWheelEvent>

#include <cmath>

namespace brakelab::ui {

ChartView::ChartView(QChart *chart, ChartController *controller, QWidget *parent)
    : QChartView(chart, parent), m_controller(controller)
{
    setRenderHint(QPainter::Antialiasing);
    setMouseTracking(true);
    setFocusPolicy(Qt::StrongFocus);
    setRubberBand(QChartView::NoRubberBand);
    m_readoutBack = new QGraphicsRectItem(chart);
    m_readoutBack->setBrush(QColor(255, 255, 255, 220));
    m_readoutBack->setPen(QPen(QColor(0xbb, 0xbb, 0xbb)));
    m_readoutBack->setZValue(20);
    m_readout = new QGraphicsSimpleTextItem(chart);
    m_readout->setZValue(21);
    m_readoutBack->hide();
    m_readout->hide();
    // Entries come and go with the run shown (and the language): fit again after each layout.
    connect(chart, &QChart::plotAreaChanged, this, [this] { fitLegend(); }, Qt::QueuedConnection);
}

void ChartView::resizeEvent(QResizeEvent *event)
{
    QChartView::resizeEvent(event);
    fitLegend();
}

void ChartView::fitLegend()
{
    QLegend *legend = chart()->legend();
    if (!legend->isVisible())
        return;
    const QFontMetrics fm(legend->font());
    // A legend entry: the marker (about one line high), a gap, the label; entries are spaced.
    int row = 2 * 8;
    int entries = 0;
    for (QLegendMarker *m : legend->markers()) {
        if (!m->isVisible() || m->label().isEmpty())
            continue;
        row += fm.height() + 6 + fm.horizontalAdvance(m->label()) + 14;
        ++entries;
    }
    const QMargins margins = chart()->margins();
    const int room = width() - margins.left() - margins.right();
    const Qt::Alignment want = entries > 0 && row > room ? Qt::AlignRight : Qt::AlignTop;
    if (legend->alignment() != want)
        legend->setAlignment(want);
}

QString ChartView::readoutText() const
{
    return m_readout->isVisible() ? m_readout->text() : QString();
}

void ChartView::hideReadout()
{
    m_readout->hide();
    m_readoutBack->hide();
}

void ChartView::showReadoutAt(QPointF viewPos)
{
    const QPointF scenePos = mapToScene(viewPos.toPoint());
    const QPointF chartPos = chart()->mapFromScene(scenePos);
    if (!chart()->plotArea().contains(chartPos)) {
        m_readout->hide();
        m_readoutBack->hide();
        return;
    }
    const QString text = m_controller->readout(chart()->mapToValue(chartPos));
    if (text.isEmpty()) {
        m_readout->hide();
        m_readoutBack->hide();
        return;
    }
    m_readout->setText(text);
    const QPointF at = chart()->plotArea().topLeft() + QPointF(6, 6);
    m_readout->setPos(at);
    m_readoutBack->setRect(m_readout->boundingRect().translated(at).adjusted(-3, -2, 3, 2));
    m_readout->show();
    m_readoutBack->show();
}

void ChartView::wheelEvent(QWheelEvent *event)
{
    const double steps = event->angleDelta().y() / 120.0;
    if (steps == 0) {
        QChartView::wheelEvent(event);
        return;
    }
    const QPointF chartPos = chart()->mapFromScene(mapToScene(event->position().toPoint()));
    m_controller->zoomBy(std::pow(1.25, steps), chart()->mapToValue(chartPos), event->modifiers());
    showReadoutAt(event->position());
    event->accept();
}

void ChartView::mousePressEvent(QMouseEvent *event)
{
    if (event->button() == Qt::LeftButton) {
        m_dragging = true;
        m_lastDrag = event->position();
        setCursor(Qt::ClosedHandCursor);
        event->accept();
        return;
    }
    QChartView::mousePressEvent(event);
}

void ChartView::mouseMoveEvent(QMouseEvent *event)
{
    if (m_dragging) {
        const QPointF d = event->position() - m_lastDrag;
        m_lastDrag = event->position();
        m_controller->panBy(d);
    }
    showReadoutAt(event->position());
    QChartView::mouseMoveEvent(event);
}

void ChartView::mouseReleaseEvent(QMouseEvent *event)
{
    if (event->button() == Qt::LeftButton && m_dragging) {
        m_dragging = false;
        unsetCursor();
        event->accept();
        return;
    }
    QChartView::mouseReleaseEvent(event);
}

void ChartView::mouseDoubleClickEvent(QMouseEvent *event)
{
    m_controller->resetView();
    event->accept();
}

void ChartView::keyPressEvent(QKeyEvent *event)
{
    switch (event->key()) {
    case Qt::Key_Home:
    case Qt::Key_0:
        m_controller->resetView();
        return;
    case Qt::Key_Plus:
    case Qt::Key_Equal:
        m_controller->zoomBy(1.25, chart()->mapToValue(chart()->plotArea().center()),
                             event->modifiers());
        return;
    case Qt::Key_Minus:
        m_controller->zoomBy(0.8, chart()->mapToValue(chart()->plotArea().center()),
                             event->modifiers());
        return;
    case Qt::Key_Left:
        m_controller->panBy(QPointF(40, 0));
        return;
    case Qt::Key_Right:
        m_controller->panBy(QPointF(-40, 0));
        return;
    default:
        QChartView::keyPressEvent(event);
    }
}

void ChartView::leaveEvent(QEvent *event)
{
    m_readout->hide();
    m_readoutBack->hide();
    QChartView::leaveEvent(event);
}

} // namespace brakelab::ui
