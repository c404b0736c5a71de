// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/plots/trajectory_chart.h"

#include "ui/plots/chart_style.h"
#include "ui/labels.h"

#include <QGraphicsLayout>
#include <QGraphicsScene>
#include <QLegendMarker>
#include <QLineSeries>
#include <QPainter>
#include <QScatterSeries>
#include <QValueAxis>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace brakelab::ui {

struct TrajectoryChart::Parts {
    QChart *chart = nullptr;
    QValueAxis *x = nullptr, *y = nullptr;
    QLineSeries *path = nullptr, *baseline = nullptr, *laneLeft = nullptr, *laneRight = nullptr;
    QLineSeries *vehicle = nullptr, *deviation = nullptr;
    std::vector<QLineSeries *> outside;
    QScatterSeries *points = nullptr, *deviationPoint = nullptr, *endOfLog = nullptr;
};

namespace {

QLineSeries *line(QChart *chart, const QColor &c, double width, Qt::PenStyle style = Qt::SolidLine)
{
    auto *s = new QLineSeries(chart);
    s->setPen(QPen(c, width, style, Qt::FlatCap, Qt::MiterJoin));
    return s;
}

void hideLegend(QChart *chart, QAbstractSeries *s)
{
    for (QLegendMarker *m : chart->legend()->markers(s))
        m->setVisible(false);
}

QList<QPointF> points(const QLineF &l)
{
    if (l.isNull() || !std::isfinite(l.x1()))
        return {};
    return {l.p1(), l.p2()};
}

double dot(QPointF a, QPointF b)
{
    return a.x() * b.x() + a.y() * b.y();
}

} // namespace

TrajectoryChart::TrajectoryChart(QObject *parent) : QObject(parent)
{
    m_chart = new QChart();
    m_screen = std::make_unique<Parts>();
    build(m_chart, *m_screen);
    connect(m_chart, &QChart::plotAreaChanged, this, &TrajectoryChart::onPlotAreaChanged);
    retranslate();
}

TrajectoryChart::~TrajectoryChart()
{
    if (m_chart && !m_chart->scene())
        delete m_chart.data();
    m_print.reset();
    m_printScene.reset();
}

void TrajectoryChart::build(QChart *chart, Parts &p)
{
    p.chart = chart;
    chartstyle::apply(chart);
    QFont title = chart->titleFont();
    title.setPointSizeF(9);
    chart->setTitleFont(title);
    p.x = new QValueAxis(chart);
    p.y = new QValueAxis(chart);
    for (QValueAxis *a : {p.x, p.y}) {
        chartstyle::styleAxis(a);
        chartstyle::keepNiceTicks(a, 6);
    }
    chart->addAxis(p.x, Qt::AlignBottom);
    chart->addAxis(p.y, Qt::AlignLeft);
    p.laneLeft = line(chart, chartstyle::kLaneColor, 1.5, Qt::DashLine);
    p.laneRight = line(chart, chartstyle::kLaneColor, 1.5, Qt::DashLine);
    p.baseline = line(chart, chartstyle::kBaselineColor, 1.0, Qt::DashDotLine);
    p.path = line(chart, chartstyle::kPathColor, 2.0);
    p.vehicle = line(chart, chartstyle::kVehicleColor, 1.8);
    p.deviation = line(chart, chartstyle::kMfddColor, 1.5);
    p.points = new QScatterSeries(chart);
    p.points->setMarkerSize(8);
    p.points->setColor(chartstyle::kMarkerColor);
    p.points->setBorderColor(Qt::white);
    p.deviationPoint = new QScatterSeries(chart);
    p.deviationPoint->setMarkerSize(8);
    p.deviationPoint->setColor(chartstyle::kMfddColor);
    p.deviationPoint->setBorderColor(Qt::white);
    p.deviationPoint->setPointLabelsClipping(false);
    p.deviationPoint->setPointLabelsColor(chartstyle::kMfddColor.darker(130));
    // A run that never stopped has no e0 and no vehicle at a stop: its path ends where the log
    // (or the run, at the next pedal) ends, drawn as a hollow square.
    p.endOfLog = new QScatterSeries(chart);
    p.endOfLog->setMarkerShape(QScatterSeries::MarkerShapeRectangle);
    p.endOfLog->setMarkerSize(9);
    p.endOfLog->setColor(Qt::white);
    p.endOfLog->setBorderColor(chartstyle::kMarkerColor);
    for (QAbstractSeries *s :
         std::initializer_list<QAbstractSeries *>{p.laneLeft, p.laneRight, p.baseline, p.path,
                                                  p.vehicle, p.deviation, p.points,
                                                  p.deviationPoint, p.endOfLog}) {
        chart->addSeries(s);
        s->attachAxis(p.x);
        s->attachAxis(p.y);
    }
    hideLegend(chart, p.laneRight);
    hideLegend(chart, p.points);
    hideLegend(chart, p.deviation);
}

void TrajectoryChart::retranslate()
{
    for (Parts *p : {m_screen.get(), m_print.get()}) {
        if (!p)
            continue;
        p->x->setTitleText(tr("East (m)"));
        p->y->setTitleText(tr("North (m)"));
        p->path->setName(tr("Path"));
        p->baseline->setName(tr("Baseline"));
        p->laneLeft->setName(tr("Virtual lane"));
        p->vehicle->setName(tr("Vehicle at stop"));
        p->deviationPoint->setName(tr("Lateral deviation"));
        p->endOfLog->setName(tr("End of log, no stop"));
        p->chart->setTitle(m_geo.path.isEmpty()
                               ? QString()
                               // The title is rich text: runs of spaces collapse to one.
                               : tr("Lateral path deviation %1; lane departure Δd %2")
                                     .arg(m_units.formatDistance(m_geo.lateralDeviationM, 3),
                                          m_units.formatDistance(m_geo.laneDepartureM,
                                              Labels::laneDecimals())));
        for (QLineSeries *s : p->outside)
            s->setName(tr("Outside the lane"));
    }
}

void TrajectoryChart::setUnits(const Units &units)
{
    m_units = units;
    retranslate();
}

void TrajectoryChart::clear()
{
    m_geo = Geometry();
    m_bounds = QRectF();
    m_mpp = 0;
    fill(*m_screen);
}

void TrajectoryChart::setRun(const core::RecordedRun &log, const core::BrakeRunResult &r)
{
    Geometry g;
    const core::RunSeries &s = r.series;
    const double tStart = r.pedalTimeS - 1.5;
    const double tStop = r.epochE0 >= 0 && r.epochE0 < int(log.epochs.size())
        ? log.epochs[std::size_t(r.epochE0)].timeS
        : (s.timeS.empty() ? qQNaN() : s.timeS.back());
    std::size_t pedalIndex = 0;
    for (std::size_t i = 0; i < s.timeS.size(); ++i) {
        if (s.timeS[i] < tStart - 1e-9 || s.timeS[i] > tStop + 1e-9)
            continue;
        if (std::isfinite(s.eastM[i]) && std::isfinite(s.northM[i])) {
            if (s.timeS[i] < r.pedalTimeS)
                pedalIndex = std::size_t(g.path.size()) + 1;
            g.path.append(QPointF(s.eastM[i], s.northM[i]));
        }
    }
    g.pedal = QPointF(r.eastA0M, r.northA0M);
    g.stop = QPointF(r.stopEastM, r.stopNorthM);
    g.stopped = r.epochE0 >= 0;
    if (!g.stopped && !g.path.isEmpty())
        g.end = g.path.back();
    g.lateralDeviationM = r.lateralDeviationM;
    g.laneDepartureM = r.laneDepartureM;

    const QPointF b0(r.baselineEastM, r.baselineNorthM);
    const QPointF dir(r.baselineDirEast, r.baselineDirNorth);
    const QPointF left(-dir.y(), dir.x()); // left of the travel direction in east/north
    const bool haveBaseline = std::isfinite(b0.x()) && std::isfinite(dir.x());
    if (haveBaseline && !g.path.isEmpty()) {
        // Along-track extent of what is drawn, plus a margin of a vehicle length.
        double s0 = 1e300, s1 = -1e300;
        for (const QPointF &p : g.path) {
            const double a = dot(p - b0, dir);
            s0 = std::min(s0, a);
            s1 = std::max(s1, a);
        }
        const double margin = std::isfinite(r.vehicleLengthM) ? r.vehicleLengthM : 3.0;
        s0 -= margin;
        s1 += margin;
        g.baseline = QLineF(b0 + dir * s0, b0 + dir * s1);
        if (std::isfinite(r.laneWidthM)) {
            const QPointF h = left * (r.laneWidthM / 2);
            g.laneLeft = QLineF(g.baseline.p1() + h, g.baseline.p2() + h);
            g.laneRight = QLineF(g.baseline.p1() - h, g.baseline.p2() - h);
        }
        // Where the core's lateral deviation lies: the path point farthest from the baseline
        // between the pedal and the stop (Table A.1, docs/clause7-readings.md R7). A run without
        // a stop has no such figure, and no point is drawn for it.
        double best = -1;
        for (qsizetype i = qsizetype(pedalIndex);
             std::isfinite(r.lateralDeviationM) && i < g.path.size(); ++i) {
            const double d = std::abs(dot(g.path[i] - b0, left));
            if (d > best) {
                best = d;
                g.deviationPoint = g.path[i];
            }
        }
        if (best >= 0)
            g.deviationFoot = b0 + dir * dot(g.deviationPoint - b0, dir);
    }
    // Vehicle outline at the stop, centred on the antenna (6.2.3: main antenna in the middle of
    // the vehicle), its long axis along the baseline turned by the yaw angle (clockwise positive,
    // like the azimuth of 7.6).
    if (haveBaseline && std::isfinite(g.stop.x()) && std::isfinite(r.vehicleLengthM)
        && std::isfinite(r.vehicleWidthM)) {
        const double yaw = std::isfinite(r.yawDeg) ? r.yawDeg : 0.0;
        const double az = std::atan2(dir.x(), dir.y()) + yaw * std::numbers::pi / 180.0;
        const QPointF f(std::sin(az), std::cos(az));
        const QPointF l(-f.y(), f.x());
        const QPointF hl = f * (r.vehicleLengthM / 2), hw = l * (r.vehicleWidthM / 2);
        g.vehicle << g.stop + hl + hw << g.stop + hl - hw << g.stop - hl - hw << g.stop - hl + hw;
        // Clip each edge against the lane strip |offset| <= W_x / 2; keep what lies outside.
        if (std::isfinite(r.laneWidthM)) {
            const double half = r.laneWidthM / 2;
            for (int k = 0; k < 4; ++k) {
                const QPointF p = g.vehicle[k], q = g.vehicle[(k + 1) % 4];
                const double op = dot(p - b0, left), oq = dot(q - b0, left);
                // Parameter interval [t0, t1] of the edge inside the strip.
                double t0 = 0, t1 = 1;
                const double d = oq - op;
                if (std::abs(d) < 1e-12) {
                    if (std::abs(op) <= half)
                        continue;
                    t0 = 1;
                    t1 = 0;
                } else {
                    double ta = (-half - op) / d, tb = (half - op) / d;
                    if (ta > tb)
                        std::swap(ta, tb);
                    t0 = std::max(0.0, ta);
                    t1 = std::min(1.0, tb);
                }
                auto at = [&](double t) { return p + (q - p) * t; };
                if (t0 >= t1) {
                    g.outsideLane.emplace_back(p, q);
                    continue;
                }
                if (t0 > 1e-9)
                    g.outsideLane.emplace_back(p, at(t0));
                if (t1 < 1 - 1e-9)
                    g.outsideLane.emplace_back(at(t1), q);
            }
        }
    }
    m_geo = g;
    QRectF bounds = g.path.boundingRect();
    if (!g.vehicle.isEmpty())
        bounds = bounds.united(g.vehicle.boundingRect());
    if (!g.laneLeft.isNull())
        bounds = bounds.united(QRectF(g.laneLeft.p1(), g.laneRight.p2()).normalized());
    m_bounds = bounds;
    m_mpp = 0;
    fill(*m_screen);
}

void TrajectoryChart::fill(Parts &p)
{
    p.path->replace(QList<QPointF>(m_geo.path.begin(), m_geo.path.end()));
    p.baseline->replace(points(m_geo.baseline));
    p.laneLeft->replace(points(m_geo.laneLeft));
    p.laneRight->replace(points(m_geo.laneRight));
    QList<QPointF> v(m_geo.vehicle.begin(), m_geo.vehicle.end());
    if (!v.isEmpty())
        v.append(v.front());
    p.vehicle->replace(v);
    QList<QPointF> pts;
    for (QPointF q : {m_geo.pedal, m_geo.stop})
        if (std::isfinite(q.x()))
            pts.append(q);
    p.points->replace(pts);
    if (std::isfinite(m_geo.end.x()))
        p.endOfLog->replace(QList<QPointF>{m_geo.end});
    else
        p.endOfLog->clear();
    // A legend entry names only what is drawn: "Vehicle at stop" for a run that stopped (its
    // point, and the outline with L and W), "End of log, no stop" for one that did not.
    for (QLegendMarker *mk : p.chart->legend()->markers(p.vehicle))
        mk->setVisible(m_geo.stopped);
    for (QLegendMarker *mk : p.chart->legend()->markers(p.endOfLog))
        mk->setVisible(std::isfinite(m_geo.end.x()));
    for (QLegendMarker *mk : p.chart->legend()->markers(p.deviationPoint))
        mk->setVisible(std::isfinite(m_geo.deviationPoint.x()));
    if (std::isfinite(m_geo.deviationPoint.x())) {
        p.deviationPoint->replace(QList<QPointF>{m_geo.deviationPoint});
        p.deviation->replace(QList<QPointF>{m_geo.deviationFoot, m_geo.deviationPoint});
    } else {
        p.deviationPoint->clear();
        p.deviation->clear();
    }
    for (QLineSeries *s : p.outside) {
        p.chart->removeSeries(s);
        delete s;
    }
    p.outside.clear();
    for (const QLineF &l : m_geo.outsideLane) {
        QLineSeries *s = line(p.chart, chartstyle::kDepartureColor, 3.0);
        s->replace(points(l));
        p.chart->addSeries(s);
        s->attachAxis(p.x);
        s->attachAxis(p.y);
        if (!p.outside.empty())
            hideLegend(p.chart, s);
        p.outside.push_back(s);
    }
    p.vehicle->setPen(QPen(m_geo.laneDepartureM > 0 ? chartstyle::kDepartureColor.darker(110)
                                                   : chartstyle::kVehicleColor,
                           1.8));
    retranslate();
    const QRectF area = p.chart->plotArea();
    const double mpp = fitScale(area);
    applyScale(p, m_bounds.isValid() ? m_bounds.center() : QPointF(0, 0), mpp);
    if (&p == m_screen.get()) {
        m_center = m_bounds.isValid() ? m_bounds.center() : QPointF(0, 0);
        m_mpp = mpp;
        m_fitted = true;
    }
}

double TrajectoryChart::fitScale(const QRectF &area) const
{
    const double w = std::max(area.width(), 50.0), h = std::max(area.height(), 50.0);
    const QRectF b = m_bounds.isValid() ? m_bounds : QRectF(-10, -10, 20, 20);
    return std::max({b.width() / w, b.height() / h, 1e-3}) * 1.1;
}

void TrajectoryChart::applyScale(Parts &p, QPointF center, double mpp)
{
    const QRectF area = p.chart->plotArea();
    const double w = std::max(area.width(), 50.0), h = std::max(area.height(), 50.0);
    const bool was = m_inFit;
    m_inFit = true;
    chartstyle::setNiceRange(p.x, center.x() - mpp * w / 2, center.x() + mpp * w / 2);
    chartstyle::setNiceRange(p.y, center.y() - mpp * h / 2, center.y() + mpp * h / 2);
    m_inFit = was;
}

void TrajectoryChart::onPlotAreaChanged(const QRectF &area)
{
    if (m_inFit || area.width() <= 0)
        return;
    // Until the operator zooms or pans, the run stays fitted: the legend (its entries depend on
    // the run) and the window may change the plot area after fill().
    if (m_mpp <= 0 || m_fitted) {
        m_mpp = fitScale(area);
        m_center = m_bounds.isValid() ? m_bounds.center() : QPointF(0, 0);
    }
    applyScale(*m_screen, m_center, m_mpp);
}

void TrajectoryChart::zoomBy(double factor, QPointF anchor, Qt::KeyboardModifiers)
{
    if (!(factor > 0) || m_mpp <= 0)
        return;
    // Keep the anchor under the cursor: c' = a + (c - a) / factor.
    m_fitted = false;
    m_center = anchor + (m_center - anchor) / factor;
    m_mpp = std::clamp(m_mpp / factor, 1e-4, 100.0);
    applyScale(*m_screen, m_center, m_mpp);
}

void TrajectoryChart::panBy(QPointF pixels)
{
    if (m_mpp <= 0)
        return;
    m_fitted = false;
    m_center -= QPointF(pixels.x() * m_mpp, -pixels.y() * m_mpp);
    applyScale(*m_screen, m_center, m_mpp);
}

void TrajectoryChart::resetView()
{
    m_center = m_bounds.isValid() ? m_bounds.center() : QPointF(0, 0);
    m_mpp = fitScale(m_chart->plotArea());
    m_fitted = true;
    applyScale(*m_screen, m_center, m_mpp);
}

QString TrajectoryChart::readout(QPointF value) const
{
    if (m_geo.path.isEmpty())
        return {};
    return tr("E = %1   N = %2").arg(m_units.formatDistance(value.x(), 2),
                                     m_units.formatDistance(value.y(), 2));
}

void TrajectoryChart::render(QPainter &painter, const QRectF &target)
{
    if (!m_printScene) {
        m_printScene = std::make_unique<QGraphicsScene>();
        m_printChart = new QChart();
        m_print = std::make_unique<Parts>();
        build(m_printChart, *m_print);
        m_printScene->addItem(m_printChart);
    }
    const QRectF local(QPointF(0, 0), target.size());
    m_printChart->setGeometry(local);
    m_printChart->layout()->activate();
    fill(*m_print);
    // The print chart's series are named here (the legend of the record): retranslate() names
    // only the parts that exist when it runs.
    retranslate();
    // The axis labels may have changed the plot area; fit once more on the final layout.
    m_printChart->layout()->activate();
    applyScale(*m_print, m_bounds.isValid() ? m_bounds.center() : QPointF(0, 0),
               fitScale(m_printChart->plotArea()));
    m_printScene->setSceneRect(local);
    m_printScene->render(&painter, target, local, Qt::IgnoreAspectRatio);
}

} // namespace brakelab::ui
