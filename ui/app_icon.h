// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QByteArray>
#include <QIcon>
#include <QImage>

namespace brakelab::ui {

/// The application's icon: a speed trace falling to a stop at the pedal line, on a blue tile.
/// One drawing, three outputs: the window icon, the hicolor PNGs and the SVG of the package
/// (packaging/icons, made at build time by brakelab-icons), so that they cannot drift apart and
/// no SVG renderer is needed at build or run time.
class AppIcon
{
public:
    /// The icon at `size` × `size` pixels, antialiased, transparent outside the tile.
    static QImage image(int size);
    /// The same drawing as SVG 1.1 (a 64 × 64 user space).
    static QByteArray svg();
    /// The window icon (16 … 256 px images).
    static QIcon icon();
};

} // namespace brakelab::ui
