// SPDX-License-Identifier: GPL-3.0-or-later
#include "cli.h"
#include "cli_archive.h"
#ifdef BRAKELAB_CLI_REPORT
#include "cli_report.h"
#endif

#include <QCoreApplication>

int main(int argc, char *argv[])
{
#ifdef BRAKELAB_CLI_REPORT
    // report/verify and archive add/amend paint with the GUI library and need a QApplication
    // (docs/report.md).
    if (brakelab::app::reportCommandRequested(argc, argv)
        || brakelab::app::archiveNeedsGui(argc, argv))
        return brakelab::app::runWithGuiApplication(argc, argv);
#endif
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("brakelab-cli"));
    QCoreApplication::setApplicationVersion(QStringLiteral(BRAKELAB_VERSION));
    QStringList args = QCoreApplication::arguments();
    args.removeFirst();
    return brakelab::app::runCli(args);
}
