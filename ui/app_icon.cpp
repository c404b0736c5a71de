// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/app_icon.h"

#include <QColor>
#include <QPainter>
#include <QPainterPath>
#include <QString>

namespace brakelab::ui {

namespace {

// The drawing in a 64 × 64 user space, as data: both painters below read only this.
constexpr double kUnit = 64.0;
struct Tile {
    double x = 2, y = 2, w = 60, h = 60, radius = 12;
    QRgb colour = qRgb(0x1f, 0x77, 0xb4);
};
struct Trace { // speed at the test speed, then falling to zero (a cubic), white
    QPointF start{10, 18}, flatEnd{26, 18}, c1{38, 20}, c2{46, 40}, stop{54, 48};
    double width = 5;
    QRgb colour = qRgb(0xff, 0xff, 0xff);
};
struct Pedal { // the pedal instant, amber
    QPointF top{26, 12}, bottom{26, 54};
    double width = 4;
    QRgb colour = qRgb(0xff, 0xc9, 0x4d);
};
constexpr Tile kTile;
const Trace kTrace;
const Pedal kPedal;

QString hex(QRgb c)
{
    return QColor(c).name(QColor::HexRgb);
}

QString num(double v)
{
    return QString::number(v, 'g', 6);
}

QString pt(QPointF p)
{
    return num(p.x()) + u',' + num(p.y());
}

} // namespace

QImage AppIcon::image(int size)
{
    QImage img(size, size, QImage::Format_ARGB32_Premultiplied);
    img.fill(Qt::transparent);
    QPainter p(&img);
    p.setRenderHint(QPainter::Antialiasing);
    p.scale(size / kUnit, size / kUnit);
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(kTile.colour));
    p.drawRoundedRect(QRectF(kTile.x, kTile.y, kTile.w, kTile.h), kTile.radius, kTile.radius);
    // The pedal line behind the trace, as in the SVG's order.
    p.setPen(QPen(QColor(kPedal.colour), kPedal.width, Qt::SolidLine, Qt::RoundCap));
    p.drawLine(kPedal.top, kPedal.bottom);
    QPainterPath path(kTrace.start);
    path.lineTo(kTrace.flatEnd);
    path.cubicTo(kTrace.c1, kTrace.c2, kTrace.stop);
    p.setBrush(Qt::NoBrush);
    p.setPen(QPen(QColor(kTrace.colour), kTrace.width, Qt::SolidLine, Qt::RoundCap,
                  Qt::RoundJoin));
    p.drawPath(path);
    p.end();
    return img;
}

QByteArray AppIcon::svg()
{
    const QString s
        = QStringLiteral(
              "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
              "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"64\" "
              "height=\"64\" viewBox=\"0 0 64 64\">\n"
              "  <title>BrakeLab</title>\n"
              "  <rect x=\"%1\" y=\"%2\" width=\"%3\" height=\"%4\" rx=\"%5\" ry=\"%5\" "
              "fill=\"%6\"/>\n"
              "  <line x1=\"%14\" y1=\"%15\" x2=\"%16\" y2=\"%17\" stroke=\"%18\" "
              "stroke-width=\"%19\" stroke-linecap=\"round\"/>\n"
              "  <path d=\"M %7 L %8 C %9 %10 %11\" fill=\"none\" stroke=\"%12\" "
              "stroke-width=\"%13\" stroke-linecap=\"round\" stroke-linejoin=\"round\"/>\n"
              "</svg>\n")
              .arg(num(kTile.x), num(kTile.y), num(kTile.w), num(kTile.h), num(kTile.radius),
                   hex(kTile.colour), pt(kTrace.start), pt(kTrace.flatEnd), pt(kTrace.c1))
              .arg(pt(kTrace.c2), pt(kTrace.stop), hex(kTrace.colour), num(kTrace.width),
                   num(kPedal.top.x()), num(kPedal.top.y()), num(kPedal.bottom.x()),
                   num(kPedal.bottom.y()), hex(kPedal.colour))
              .arg(num(kPedal.width));
    return s.toUtf8();
}

QIcon AppIcon::icon()
{
    QIcon icon;
    for (int size : {16, 24, 32, 48, 64, 128, 256})
        icon.addPixmap(QPixmap::fromImage(image(size)));
    return icon;
}

} // namespace brakelab::ui
