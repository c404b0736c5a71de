// SPDX-License-Identifier: GPL-3.0-or-later
#include "cli.h"
#include "cli_archive.h"
#ifdef BRAKELAB_CLI_REPORT
#include "cli_report.h"
#endif

#include "core/memory_advice.h"

#include <QCoreApplication>

#include <cstdlib>
#include <cstring>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

int main(int argc, char *argv[])
{
#ifdef BRAKELAB_CLI_REPORT
    // report/verify and archive add/amend paint with the GUI library and need a QApplication
    // (docs/report.md).
    if (brakelab::app::reportCommandRequested(argc, argv)
        || brakelab::app::archiveNeedsGui(argc, argv))
        return brakelab::app::runWithGuiApplication(argc, argv);
#endif
#if defined(__GLIBC__)
    // analyze and convert read a whole log once and exit: keep what is freed for the next
    // allocation instead of handing it back. A decoded piece's epochs (some 20 MB of a one-hour
    // log) then hold the evaluation's channels without a new page fault each (page faults are
    // dear on a virtual machine: core/memory_advice.h, docs/decoding.md "Memory").
    if (argc > 1 && (std::strcmp(argv[1], "analyze") == 0 || std::strcmp(argv[1], "convert") == 0)) {
        mallopt(M_MMAP_MAX, 0);
        mallopt(M_TRIM_THRESHOLD, 1 << 30);
        // The heap grown once, untouched, and backed by huge pages where the kernel offers them:
        // every later block of the decode and the evaluation (the channels' dozen vectors too)
        // then costs a fault per 2 MB, not per 4 kB. Address space only until it is written.
        constexpr std::size_t kHeapBytes = std::size_t(512) << 20;
        if (void *heap = std::malloc(kHeapBytes)) {
            brakelab::core::adviseHugePages(heap, kHeapBytes);
            std::free(heap);
        }
    }
#endif
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("brakelab-cli"));
    QCoreApplication::setApplicationVersion(QStringLiteral(BRAKELAB_VERSION));
    QStringList args = QCoreApplication::arguments();
    args.removeFirst();
    return brakelab::app::runCli(args);
}
