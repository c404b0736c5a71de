// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// What the tests of the operator's window share (header only): settings of their own, logs
// written with the core's simulator, the core's own analysis of a file to compare the window's
// with, and a window that has opened its files.

#include "core/analysis/brake_analysis.h"
#include "core/formats/log_reader.h"
#include "core/sim/braking_simulator.h"
#include "ui/main_window.h"

#include <QCoreApplication>
#include <QFile>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>

namespace brakelab::test {

/// Settings of the test's own (organisation BrakeLabTest, application `name`), cleared: the
/// user's Preferences and recent files are neither read nor changed.
inline void useOwnSettings(const char *name)
{
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("BrakeLabTest"));
    QCoreApplication::setApplicationName(QString::fromLatin1(name));
    QSettings().clear();
}

/// Writes `bytes` to `name` in `dir`; its path, or empty when it could not be written.
inline QString writeFile(const QTemporaryDir &dir, const QString &name, const QByteArray &bytes)
{
    const QString path = dir.filePath(name);
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size())
        return {};
    return path;
}

/// The core's analysis of a file, read and evaluated without the window (empty when it cannot
/// be read or evaluated).
inline core::LogAnalysis coreAnalysis(const QString &path, const core::TestConditions &conditions)
{
    core::Result<core::RecordedRun> log = core::formats::readLogFile(path);
    if (!log)
        return {};
    core::Result<core::LogAnalysis> a = core::analyzeLog(*log, conditions);
    return a ? *a : core::LogAnalysis();
}

/// Opens files in the window and waits (30 s at most) until they are read and evaluated.
inline bool openAndWait(ui::MainWindow &w, const QStringList &paths)
{
    QSignalSpy spy(&w, &ui::MainWindow::loadingFinished);
    w.openFiles(paths);
    return spy.count() > 0 || spy.wait(30000);
}

} // namespace brakelab::test
