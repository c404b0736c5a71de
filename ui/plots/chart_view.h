// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QChartView>

class QGraphicsSimpleTextItem;
class QGraphicsRectItem;

namespace brakelab::ui {

class ChartController;

/// A QChartView with the operator's gestures: wheel = zoom about the cursor (Ctrl+wheel on the
/// speed chart zooms the value axes), left drag = pan, double click or Home = reset, and a
/// read-out of the value under the cursor in the plot's top-left corner.
class ChartView : public QChartView
{
    Q_OBJECT

public:
    ChartView(QChart *chart, ChartController *controller, QWidget *parent = nullptr);

    /// The read-out text currently shown (tests).
    QString readoutText() const;
    /// Shows the read-out for a position in view coordinates (what a mouse move does).
    void showReadoutAt(QPointF viewPos);
    /// Hides the read-out (another run is shown: the next mouse move shows its values).
    void hideReadout();

protected:
    void wheelEvent(QWheelEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void mouseDoubleClickEvent(QMouseEvent *event) override;
    void keyPressEvent(QKeyEvent *event) override;
    void leaveEvent(QEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;

private:
    /// The legend goes above the plot where its entries fit in one row, else beside it, one
    /// entry a line: Qt Charts would cut the entries ("Virtual l...") on a narrow chart
    /// (docs/gui.md, "Small screens"). Screen only; the printed record lays out its own chart.
    void fitLegend();

    ChartController *m_controller;
    QGraphicsSimpleTextItem *m_readout = nullptr;
    QGraphicsRectItem *m_readoutBack = nullptr;
    QPointF m_lastDrag;
    bool m_dragging = false;
};

} // namespace brakelab::ui
