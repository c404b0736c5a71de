// SPDX-License-Identifier: GPL-3.0-or-later
// Build-time tool: writes the package's icons from the application's own drawing (ui/app_icon.h)
//   brakelab-icons OUTDIR
// OUTDIR/hicolor/scalable/apps/brakelab.svg and OUTDIR/hicolor/NxN/apps/brakelab.png for the
// hicolor sizes. QImage and QPainter need no platform plugin, so this runs on a build machine
// without a display; no SVG renderer is involved (docs/packaging.md, "Icon").
#include "ui/app_icon.h"

#include <QDir>
#include <QFile>
#include <QImage>

#include <cstdio>

int main(int argc, char *argv[])
{
    if (argc != 2) {
        std::fprintf(stderr, "usage: brakelab-icons OUTDIR\n");
        return 2;
    }
    const QDir out(QString::fromLocal8Bit(argv[1]));
    const QString svgDir = out.filePath(QStringLiteral("hicolor/scalable/apps"));
    QFile svg(QDir(svgDir).filePath(QStringLiteral("brakelab.svg")));
    if (!QDir().mkpath(svgDir) || !svg.open(QIODevice::WriteOnly | QIODevice::Truncate)
        || svg.write(brakelab::ui::AppIcon::svg()) < 0) {
        std::fprintf(stderr, "brakelab-icons: cannot write %s\n", qPrintable(svg.fileName()));
        return 3;
    }
    svg.close();
    for (int size : {16, 22, 24, 32, 48, 64, 128, 256, 512}) {
        const QString dir = out.filePath(QStringLiteral("hicolor/%1x%1/apps").arg(size));
        const QString png = QDir(dir).filePath(QStringLiteral("brakelab.png"));
        if (!QDir().mkpath(dir) || !brakelab::ui::AppIcon::image(size).save(png, "PNG")) {
            std::fprintf(stderr, "brakelab-icons: cannot write %s\n", qPrintable(png));
            return 3;
        }
    }
    return 0;
}
