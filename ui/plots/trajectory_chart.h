// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/analysis/brake_analysis.h"
#include "core/model/recorded_run.h"
#include "ui/plots/chart_controller.h"
#include "ui/units.h"

#include <QChart>
#include <QObject>
#include <QPointer>
#include <QPolygonF>
#include <QRectF>

#include <memory>
#include <vector>

class QGraphicsScene;
class QLineSeries;
class QScatterSeries;
class QValueAxis;
class QPainter;

namespace brakelab::ui {

/// The braking run in the horizontal plane (GB/T 44415-2024 7.7), east/north in metres with equal
/// axis scale: the path from 1.5 s before the pedal to the stop e0, the least-squares baseline
/// (7.7.1), the virtual lane of width W_x around it (3.4), the vehicle outline L x W at the stop
/// rotated by the yaw angle Δψ (7.6), drawn red where it leaves the lane, and the point of the
/// largest lateral path deviation (Table A.1). Everything drawn comes from the core's result;
/// only display geometry (corners, clipping to the lane, the deviation's foot point) is done here.
/// Wraps a QChart (STYLE 7).
class TrajectoryChart : public QObject, public ChartController
{
    Q_OBJECT

public:
    explicit TrajectoryChart(QObject *parent = nullptr);
    ~TrajectoryChart() override;

    void setRun(const core::RecordedRun &log, const core::BrakeRunResult &run);
    void clear();
    void setUnits(const Units &units);

    QChart *chart() const { return m_chart; }

    /// Paints the chart into `target` on any painter (screen, QImage, QPdfWriter, QPrinter) with
    /// equal axis scale fitted to the target. Self-contained: a private chart and scene, the
    /// on-screen chart is untouched. Call setRun() first.
    void render(QPainter &painter, const QRectF &target);
    void retranslate();

    /// What is drawn, in ENU metres, for tests and the record painter.
    struct Geometry {
        QPolygonF path;         ///< t_a0 - 1.5 s .. e0
        QPolygonF vehicle;      ///< 4 corners at the stop (empty without L and W)
        QLineF baseline;        ///< the drawn stretch of the baseline
        QLineF laneLeft, laneRight;
        std::vector<QLineF> outsideLane; ///< parts of the outline outside the lane
        QPointF deviationPoint{qQNaN(), qQNaN()}; ///< path point farthest from the baseline
        QPointF deviationFoot{qQNaN(), qQNaN()};  ///< its foot on the baseline
        QPointF pedal{qQNaN(), qQNaN()}, stop{qQNaN(), qQNaN()};
        bool stopped = false; ///< the run has e0 (7.2.2): `stop` and `vehicle` are drawn there
        /// The path's last point when the run did not stop (no e0): where the log, or the run at
        /// the next pedal event, ends. NaN for a run that stopped.
        QPointF end{qQNaN(), qQNaN()};
        double lateralDeviationM = qQNaN(); ///< the core's figure
        double laneDepartureM = qQNaN();
    };
    const Geometry &geometry() const { return m_geo; }

    // ChartController
    void zoomBy(double factor, QPointF anchorValue, Qt::KeyboardModifiers mods) override;
    void panBy(QPointF pixels) override;
    void resetView() override;
    QString readout(QPointF value) const override;

private:
    struct Parts;
    void build(QChart *chart, Parts &parts);
    void fill(Parts &parts);
    void applyScale(Parts &parts, QPointF center, double metersPerPixel);
    double fitScale(const QRectF &plotArea) const;
    void onPlotAreaChanged(const QRectF &area);

    Geometry m_geo;
    QRectF m_bounds; ///< data bounds to fit
    Units m_units;
    QPointer<QChart> m_chart;
    std::unique_ptr<Parts> m_screen;
    QPointF m_center;
    double m_mpp = 0.0; ///< metres per pixel on screen; 0 = fit
    bool m_inFit = false;
    bool m_fitted = false; ///< the view shows the whole run (not zoomed or panned since)

    std::unique_ptr<QGraphicsScene> m_printScene;
    QChart *m_printChart = nullptr;
    std::unique_ptr<Parts> m_print;
};

} // namespace brakelab::ui
