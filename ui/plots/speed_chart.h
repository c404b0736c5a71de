// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/analysis/brake_analysis.h"
#include "core/model/recorded_run.h"
#include "ui/plots/chart_controller.h"
#include "ui/plots/decimator.h"
#include "ui/units.h"

#include <QChart>
#include <QObject>
#include <QPointer>
#include <QRectF>

#include <memory>
#include <vector>

class QGraphicsScene;
class QLineSeries;
class QScatterSeries;
class QValueAxis;
class QPainter;

namespace brakelab::ui {

/// Speed and deceleration against time for one braking run (GB/T 44415-2024 7.1-7.4), or the
/// speed of a whole log with its pedal events. Wraps a QChart (STYLE 7):
///  - speed (processed, display unit, left axis) and the filtered deceleration (m/s², right
///    axis), both min/max-decimated to the plot width for the visible time range (full detail
///    when zoomed in);
///  - markers: the pedal time t_a0 with v_a0, the epochs b and e that MFDD uses (0.8 / 0.1 v_a0),
///    the 75 % MFDD threshold line with t_r, and the stop e0.
/// Time is in seconds after t_a0 (run mode) or after the first epoch (log mode).
class SpeedChart : public QObject, public ChartController
{
    Q_OBJECT

public:
    enum class Mode { Run, Log };

    /// The marker positions (x in chart seconds, speeds SI m/s; plotted in the display unit), for
    /// tests and the record painter's captions. NaN when a marker is absent.
    struct Markers {
        double pedalX = qQNaN(), vA0Mps = qQNaN();
        double bX = qQNaN(), vBMps = qQNaN();
        double eX = qQNaN(), vEMps = qQNaN();
        double e0X = qQNaN();
        double trX = qQNaN();
        double thresholdMps2 = qQNaN();
    };

    explicit SpeedChart(QObject *parent = nullptr);
    ~SpeedChart() override;

    /// Shows one run of a log (both must outlive the next setRun()/clear(): the chart copies
    /// what it draws, so in fact only the call itself needs them).
    void setRun(const core::RecordedRun &log, const core::BrakeRunResult &run);
    /// Shows the raw speed of every epoch of a log and its runs' pedal times.
    void setLog(const core::RecordedRun &log, const core::LogAnalysis &analysis);
    void clear();
    void setUnits(const Units &units);

    /// Sets the raw (x, speed m/s, decel m/s²) arrays directly: for the benchmark and tests.
    void setSeries(std::vector<double> xS, std::vector<double> speedMps,
                   std::vector<double> decelMps2);

    /// The on-screen chart (owned by this object; put it into a QChartView).
    QChart *chart() const { return m_chart; }
    Mode mode() const { return m_mode; }
    const Markers &markers() const { return m_markers; }
    /// Full x range of the data.
    double xMin() const { return m_xMin; }
    double xMax() const { return m_xMax; }

    /// Re-decimates the on-screen series for the current axis range and plot width. Called on
    /// zoom, pan and resize.
    void refreshDecimation();

    /// Read-out for a chart value: "t = 1.234 s   v = 34.56 km/h   a = 6.78 m/s²" of the sample
    /// nearest in time; empty when there is no data.
    QString readout(QPointF value) const override;
    /// Wheel zooms time about the anchor; with Ctrl, the speed and deceleration axes.
    void zoomBy(double factor, QPointF anchorValue, Qt::KeyboardModifiers mods) override;
    void panBy(QPointF pixels) override;
    void resetView() override;
    /// Visible time range (tests).
    double visibleXMin() const;
    double visibleXMax() const;

    /// Paints the chart into `target` on any painter (screen, QImage, QPdfWriter, QPrinter).
    /// Self-contained: it uses a private chart and scene sized to `target` (the on-screen chart
    /// is untouched), decimates to target.width() device pixels, and uses the current data,
    /// units, mode and language. Call setRun()/setLog() first; with no data it paints an empty
    /// frame with the axes.
    void render(QPainter &painter, const QRectF &target);

    /// Retranslates titles and legend names (after a language change).
    void retranslate();

    // Names for tests.
    QLineSeries *speedSeries() const { return m_speed; }
    QLineSeries *decelSeries() const { return m_decel; }
    /// The markers' labels as placed (chart coordinates) on screen or in the last render().
    struct LabelBox {
        QString text;
        QRectF box;
    };
    QList<LabelBox> labelBoxes(bool print = false) const;
    QRectF plotArea(bool print = false) const;
    /// The chart render() paints (null before the first render()).
    QChart *printChart() const;

private:
    struct Parts;
    void build(QChart *chart, Parts &parts);
    void fill(Parts &parts, bool resetRange);
    void decimateInto(Parts &parts, double x0, double x1, int columns) const;
    /// Places the marker labels clear of the curves, the marker lines and each other, inside
    /// the plot area.
    void layoutLabels(Parts &parts) const;
    void onRangeChanged();

    std::vector<double> m_x, m_speed_mps, m_decel_mps2;
    Decimator m_speedIndex, m_decelIndex; ///< min/max indexes over the arrays above
    std::vector<std::pair<double, QString>> m_events; ///< log mode: pedal times with labels
    Mode m_mode = Mode::Run;
    Markers m_markers;
    Units m_units;
    double m_xMin = 0.0, m_xMax = 1.0;

    QPointer<QChart> m_chart;
    std::unique_ptr<Parts> m_screen;
    QLineSeries *m_speed = nullptr;
    QLineSeries *m_decel = nullptr;
    bool m_inRefresh = false;

    std::unique_ptr<QGraphicsScene> m_printScene;
    QChart *m_printChart = nullptr;
    std::unique_ptr<Parts> m_print;
    bool m_printDirty = true;
};

} // namespace brakelab::ui
