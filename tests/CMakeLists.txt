# SPDX-License-Identifier: GPL-3.0-or-later
# One QtTest executable per tst_*.cpp (STYLE 9). Sources are never recompiled into tests: each
# links the library it tests. Tests that read ../shared/testdata get BRAKELAB_SHARED_DIR and skip
# with a message when it is absent.
get_filename_component(BRAKELAB_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" ABSOLUTE)

function(brakelab_add_test source)
    get_filename_component(_name "${source}" NAME_WE)
    get_filename_component(_dir "${source}" DIRECTORY)
    get_filename_component(_group "${_dir}" NAME)
    set(_target "${_group}_${_name}")
    qt_add_executable(${_target} ${source})
    target_link_libraries(${_target} PRIVATE Qt6::Test ${ARGN})
    target_compile_definitions(${_target} PRIVATE
        BRAKELAB_SHARED_DIR="${BRAKELAB_SHARED_DIR}"
        BRAKELAB_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
        BRAKELAB_BINARY_DIR="${PROJECT_BINARY_DIR}")
    set_target_properties(${_target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
    add_test(NAME ${_target} COMMAND ${_target})
    set_tests_properties(${_target} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 600)
endfunction()

file(GLOB _core_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/tst_*.cpp
                                        ${CMAKE_CURRENT_SOURCE_DIR}/formats/tst_*.cpp)
foreach(_t IN LISTS _core_tests)
    brakelab_add_test(${_t} brakelab_core)
endforeach()

# Benchmarks are executables, built with the tests but not run by ctest (speed is measured, never
# asserted; docs/benchmarks.md).
# bench_ui_* link the GUI library and exist only with BRAKELAB_BUILD_GUI; bench_live_* link
# brakelab_live (blocks below).
file(GLOB _benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_*.cpp)
if(NOT BRAKELAB_BUILD_GUI)
    list(FILTER _benches EXCLUDE REGEX "/bench_ui_[^/]*$")
endif()
foreach(_b IN LISTS _benches)
    get_filename_component(_name "${_b}" NAME_WE)
    qt_add_executable(${_name} ${_b})
    target_link_libraries(${_name} PRIVATE Qt6::Test brakelab_core)
    set_target_properties(${_name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bench")
endforeach()

# The CLI's contract (exit codes, JSON keys) is tested by running the real executable.
file(GLOB _cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/tst_*.cpp)
foreach(_t IN LISTS _cli_tests)
    brakelab_add_test(${_t} brakelab_core)
    get_filename_component(_name "${_t}" NAME_WE)
    add_dependencies(cli_${_name} brakelab-cli)
    target_compile_definitions(cli_${_name} PRIVATE BRAKELAB_CLI="$<TARGET_FILE:brakelab-cli>"
        $<$<BOOL:${BRAKELAB_BUILD_GUI}>:BRAKELAB_CLI_PRINTS_RECORD>)
endforeach()

# GUI tests (QTEST_MAIN, offscreen platform from brakelab_add_test) and the GUI benchmarks.
if(BRAKELAB_BUILD_GUI)
    file(GLOB _ui_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ui/tst_*.cpp)
    foreach(_t IN LISTS _ui_tests)
        brakelab_add_test(${_t} brakelab_ui)
    endforeach()
    # The laptop screen test again at 1920 × 1080 with 125 % scaling (docs/gui.md, "Small screens").
    if(TARGET ui_tst_layout)
        add_test(NAME ui_tst_layout_scaled COMMAND ui_tst_layout)
        set_tests_properties(ui_tst_layout_scaled PROPERTIES TIMEOUT 600 ENVIRONMENT
            "QT_QPA_PLATFORM=offscreen;QT_SCALE_FACTOR=1.25;BRAKELAB_LAYOUT_SCREEN=1920x1080")
    endif()
    file(GLOB _ui_benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_ui_*.cpp)
    foreach(_b IN LISTS _ui_benches)
        get_filename_component(_name "${_b}" NAME_WE)
        target_link_libraries(${_name} PRIVATE brakelab_ui)
    endforeach()
    # The start-up benchmark runs the application itself (docs/benchmarks.md).
    if(TARGET bench_ui_startup)
        add_dependencies(bench_ui_startup brakelab)
        target_compile_definitions(bench_ui_startup PRIVATE BRAKELAB_APP="$<TARGET_FILE:brakelab>")
    endif()
endif()

# Live recording (core/live): replay and pipeline tests, and the pseudo-terminal tests, which run
# brakelab-cli (simulate --serial, record) against socat pty pairs and skip without socat.
file(GLOB _live_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/live/tst_*.cpp)
foreach(_t IN LISTS _live_tests)
    brakelab_add_test(${_t} brakelab_live)
    get_filename_component(_name "${_t}" NAME_WE)
    add_dependencies(live_${_name} brakelab-cli)
    target_compile_definitions(live_${_name} PRIVATE BRAKELAB_CLI="$<TARGET_FILE:brakelab-cli>")
endforeach()
file(GLOB _live_benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_live_*.cpp)
foreach(_b IN LISTS _live_benches)
    get_filename_component(_name "${_b}" NAME_WE)
    target_link_libraries(${_name} PRIVATE brakelab_live)
endforeach()

# The station archive (core/archive, docs/archive.md): the library, the process tests (SIGKILL in
# the middle of saves, two writers at once, a full and a read-only file system) with their helper
# program archive_writer, and the contract of brakelab-cli archive. brakelab-cli prints the record
# only when built with the desktop application (BRAKELAB_CLI_PRINTS_RECORD).
qt_add_executable(archive_writer ${CMAKE_CURRENT_SOURCE_DIR}/archive/archive_writer.cpp)
target_link_libraries(archive_writer PRIVATE brakelab_archive)
set_target_properties(archive_writer PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
file(GLOB _archive_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/archive/tst_*.cpp)
foreach(_t IN LISTS _archive_tests)
    brakelab_add_test(${_t} brakelab_archive)
    get_filename_component(_name "${_t}" NAME_WE)
    add_dependencies(archive_${_name} brakelab-cli archive_writer)
    target_compile_definitions(archive_${_name} PRIVATE
        BRAKELAB_CLI="$<TARGET_FILE:brakelab-cli>"
        BRAKELAB_ARCHIVE_WRITER="$<TARGET_FILE:archive_writer>"
        $<$<BOOL:${BRAKELAB_BUILD_GUI}>:BRAKELAB_CLI_PRINTS_RECORD>)
endforeach()
if(TARGET bench_archive)
    target_link_libraries(bench_archive PRIVATE brakelab_archive)
endif()

# Long real-time tests (pseudo-terminals, the one-hour endurance run) are not repeated in the
# sanitizer build; their logic runs there through the replay tests.
# The coverage proof of the uncertainty (3 x 1050 simulated runs) and its Monte Carlo validation
# take minutes under the sanitizers; the uncertainty code runs there through analyze (GUM, and a
# short Monte Carlo) in the CLI tests.
foreach(_t live_tst_live_endurance live_tst_live_pty core_tst_uncertainty)
    if(TEST ${_t})
        set_tests_properties(${_t} PROPERTIES LABELS nosanitize)
    endif()
endforeach()

# The inspection record (ui/report, brakelab-cli report/verify): PDF text, fonts and page counts
# through poppler-utils (each test skips, saying so, without them). GUI-dependent: they link the
# GUI library and run brakelab-cli, so they exist only with BRAKELAB_BUILD_GUI (label "gui").
if(BRAKELAB_BUILD_GUI)
    file(GLOB _report_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/report/tst_*.cpp)
    foreach(_t IN LISTS _report_tests)
        brakelab_add_test(${_t} brakelab_ui Qt6::PrintSupport)
        get_filename_component(_name "${_t}" NAME_WE)
        add_dependencies(report_${_name} brakelab-cli)
        target_compile_definitions(report_${_name} PRIVATE BRAKELAB_CLI="$<TARGET_FILE:brakelab-cli>")
        set_property(TEST report_${_name} PROPERTY LABELS gui)
    endforeach()
endif()
