# SPDX-License-Identifier: GPL-3.0-or-later
# The desktop application's widgets, charts and report painter (issue: desktop application).
# brakelab_ui links the core, the live recorder (ui/live) and Qt Widgets/Charts; it never parses
# bytes or computes physics (STYLE 2.3). The translations are compiled into this library (not only
# into the executable) so that the GUI tests can switch the language exactly as the application
# does.
file(GLOB_RECURSE BRAKELAB_UI_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)

qt_add_library(brakelab_ui STATIC ${BRAKELAB_UI_SOURCES})
target_link_libraries(brakelab_ui PUBLIC brakelab_core brakelab_live brakelab_archive Qt6::Widgets
                                  Qt6::Charts PRIVATE Qt6::PrintSupport)

# Qt 6.4 form (STYLE 8): lupdate scans the ui sources given here; the .qm files land in the
# library's resources under :/i18n.
qt_add_translations(brakelab_ui
    TS_FILES ${PROJECT_SOURCE_DIR}/translations/brakelab_zh_CN.ts
             ${PROJECT_SOURCE_DIR}/translations/brakelab_en.ts
    SOURCES ${BRAKELAB_UI_SOURCES} ${PROJECT_SOURCE_DIR}/app/main.cpp
    RESOURCE_PREFIX /i18n
    LUPDATE_OPTIONS -no-obsolete -locations none)
