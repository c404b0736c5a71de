# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.25)
project(BrakeLab VERSION 0.1.0 DESCRIPTION "GNSS braking road-test evaluation (GB/T 44415-2024)"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

option(BRAKELAB_BUILD_GUI "Build the desktop application" ON)
option(BRAKELAB_BUILD_TESTS "Build the test suites" ON)
option(BRAKELAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(BRAKELAB_FUZZ "Build the libFuzzer harnesses (clang; implies BRAKELAB_SANITIZE)" OFF)
if(BRAKELAB_FUZZ)
    set(BRAKELAB_SANITIZE ON)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake" "/usr/share/cmake/geographiclib")

set(_qt_components Core SerialPort Sql)
if(BRAKELAB_BUILD_GUI)
    list(APPEND _qt_components Gui Widgets Charts PrintSupport LinguistTools)
endif()
if(BRAKELAB_BUILD_TESTS)
    list(APPEND _qt_components Test)
endif()
find_package(Qt6 6.4 REQUIRED COMPONENTS ${_qt_components})
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(GeographicLib REQUIRED)
qt_standard_project_setup()

add_compile_options(-Wall -Wextra -Wshadow)
# What the programs keep of the debug information is compressed (zlib: gdb, valgrind 3.19 and
# clang's llvm-symbolizer 14 all read it; valgrind 3.19 reads neither zstd nor split DWARF): the
# test tree links the core libraries into some seventy test programs, each of which carried
# 120 MB of debug information, and the build tree took 6.2 GB. The sanitizer tree (nobody runs
# valgrind on it) also keeps the debug information in .dwo files beside the objects instead of
# linking it into every program.
include(CheckLinkerFlag)
check_linker_flag(CXX "-Wl,--compress-debug-sections=zlib" BRAKELAB_LINKER_COMPRESSES_DEBUG)
if(BRAKELAB_LINKER_COMPRESSES_DEBUG)
    add_link_options("$<$<CONFIG:Debug,RelWithDebInfo>:-Wl,--compress-debug-sections=zlib>")
endif()
if(BRAKELAB_SANITIZE)
    add_compile_options("$<$<CONFIG:Debug,RelWithDebInfo>:-gsplit-dwarf>")
    if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
        add_compile_options("$<$<CONFIG:Debug,RelWithDebInfo>:-gno-gnu-pubnames>")
    endif()
endif()
add_compile_definitions(QT_DISABLE_DEPRECATED_BEFORE=0x060400 QT_NO_CAST_FROM_ASCII
                        QT_NO_CAST_TO_ASCII QT_NO_URL_CAST_FROM_STRING QT_NO_FOREACH)
if(BRAKELAB_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                        -fno-sanitize-recover=undefined)
    if(BRAKELAB_FUZZ)
        add_compile_options(-fsanitize=fuzzer-no-link)
    endif()
    add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
# Installing (and cpack) takes what is built and does not build the test suites first:
# `packaging/build.sh package` builds the programs and the package's files only.
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)
if(BRAKELAB_BUILD_TESTS)
    enable_testing()
endif()

add_subdirectory(core)
add_subdirectory(core/live)
add_subdirectory(core/archive)
if(BRAKELAB_BUILD_GUI)
    add_subdirectory(ui)
endif()
add_subdirectory(app)
if(BRAKELAB_BUILD_TESTS)
    add_subdirectory(tests)
endif()
if(BRAKELAB_FUZZ)
    add_subdirectory(tests/fuzz)
endif()
add_subdirectory(packaging)
