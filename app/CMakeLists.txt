# SPDX-License-Identifier: GPL-3.0-or-later
qt_add_executable(brakelab-cli cli_main.cpp cli.cpp cli.h cli_common.cpp cli_common.h cli_live.cpp
                  cli_live.h cli_archive.cpp cli_archive.h cli_instruments.cpp cli_instruments.h)
target_link_libraries(brakelab-cli PRIVATE brakelab_core brakelab_live brakelab_archive)
install(TARGETS brakelab-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The desktop application (docs/gui.md).
if(BRAKELAB_BUILD_GUI)
    qt_add_executable(brakelab WIN32 main.cpp)
    target_link_libraries(brakelab PRIVATE brakelab_ui)
    install(TARGETS brakelab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

    # report/verify paint the inspection record with the GUI library (docs/report.md).
    target_sources(brakelab-cli PRIVATE cli_report.cpp cli_report.h)
    target_link_libraries(brakelab-cli PRIVATE brakelab_ui)
    target_compile_definitions(brakelab-cli PRIVATE BRAKELAB_CLI_REPORT)
endif()
