# SPDX-License-Identifier: GPL-3.0-or-later
# The calculation library. It links Qt6::Core, Eigen and GeographicLib only (STYLE 2.1); the
# check at the end of this file fails the configure step if anything GUI-side creeps in.
file(GLOB_RECURSE BRAKELAB_CORE_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/model/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/model/*.h
     ${CMAKE_CURRENT_SOURCE_DIR}/analysis/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/analysis/*.h
     ${CMAKE_CURRENT_SOURCE_DIR}/formats/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/formats/*.h
     ${CMAKE_CURRENT_SOURCE_DIR}/sim/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/sim/*.h
     ${CMAKE_CURRENT_SOURCE_DIR}/report/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/report/*.h
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
# The last pattern recurses: core/live and core/archive are their own targets (brakelab_live,
# brakelab_archive; their CMakeLists.txt).
list(FILTER BRAKELAB_CORE_SOURCES EXCLUDE REGEX "/core/(live|archive)/")

qt_add_library(brakelab_core STATIC ${BRAKELAB_CORE_SOURCES})
qt_add_resources(brakelab_core "core_data"
    PREFIX "/brakelab"
    BASE "${PROJECT_SOURCE_DIR}/resources"
    FILES "${PROJECT_SOURCE_DIR}/resources/gb7258_limits.json")
target_include_directories(brakelab_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..
                                                ${GeographicLib_INCLUDE_DIRS})
find_package(Threads REQUIRED) # core/parallel.h
target_link_libraries(brakelab_core PUBLIC Qt6::Core Eigen3::Eigen ${GeographicLib_LIBRARIES}
                                           Threads::Threads)
target_compile_definitions(brakelab_core PUBLIC BRAKELAB_VERSION="${PROJECT_VERSION}")

# Layering guard: core must never see QtGui/QtWidgets. Qt6::Sql is allowed for the archive only,
# which is the separate target brakelab_archive (core/archive/CMakeLists.txt), so the core itself
# needs no database.
get_target_property(_core_links brakelab_core LINK_LIBRARIES)
foreach(_lib IN LISTS _core_links)
    if(_lib MATCHES "Qt6::(Gui|Widgets|Charts|PrintSupport|SerialPort|Sql)")
        message(FATAL_ERROR "brakelab_core must not link ${_lib} (STYLE 2.1)")
    endif()
endforeach()
