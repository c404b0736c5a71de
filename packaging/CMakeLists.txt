# SPDX-License-Identifier: GPL-3.0-or-later
# The Debian package (docs/packaging.md): `packaging/build.sh package`, or `cpack -G DEB` in a
# configured and built tree. Everything installed below is what the package holds; the version is
# the project's (PROJECT_VERSION), as in --version, About and the printed record.

# Where the public project lives: the AppStream homepage and the screenshots' base URL. Set them
# for a published release (-DBRAKELAB_HOMEPAGE=...); the defaults are placeholders.
set(BRAKELAB_HOMEPAGE "https://brakelab.example/" CACHE STRING "Project homepage (AppStream, package)")
set(BRAKELAB_SCREENSHOT_URL "${BRAKELAB_HOMEPAGE}docs/images/" CACHE STRING
    "Base URL of docs/images for the AppStream screenshots")
set(BRAKELAB_MAINTAINER "BrakeLab maintainers <packages@brakelab.example>" CACHE STRING
    "Package maintainer (Name <address>)")
# The release of PROJECT_VERSION: date and one line for the AppStream release and the Debian
# changelog (bump both with the version in the top-level CMakeLists.txt).
set(BRAKELAB_RELEASE_DATE "2026-12-16")
set(BRAKELAB_RELEASE_NOTE "First packaged release of the application, command line and recorder.")

# RFC 2822 date of the release for the changelog (the weekday by Zeller's congruence).
string(REGEX MATCH "^([0-9]+)-([0-9]+)-([0-9]+)$" _d "${BRAKELAB_RELEASE_DATE}")
math(EXPR _y "${CMAKE_MATCH_1}")
math(EXPR _m "${CMAKE_MATCH_2}")
math(EXPR _day "${CMAKE_MATCH_3}")
if(_m LESS 3)
    math(EXPR _zm "${_m} + 12")
    math(EXPR _zy "${_y} - 1")
else()
    set(_zm ${_m})
    set(_zy ${_y})
endif()
math(EXPR _h "(${_day} + (13 * (${_zm} + 1)) / 5 + ${_zy} % 100 + (${_zy} % 100) / 4 + (${_zy} / 100) / 4 + 5 * (${_zy} / 100)) % 7")
set(_weekdays Sat Sun Mon Tue Wed Thu Fri)
list(GET _weekdays ${_h} _wd)
math(EXPR _mi "${_m} - 1")
set(_months Jan Feb Mar Apr May Jun Jul Aug Sep Oct Nov Dec)
list(GET _months ${_mi} _mon)
set(BRAKELAB_RELEASE_DATE_RFC2822 "${_wd}, ${_day} ${_mon} ${_y} 12:00:00 +0000")

set(_gen ${CMAKE_CURRENT_BINARY_DIR})
configure_file(linux/org.brakelab.BrakeLab.metainfo.xml.in
               ${_gen}/org.brakelab.BrakeLab.metainfo.xml @ONLY)
configure_file(linux/changelog.in ${_gen}/changelog @ONLY)

# ---- Files of the package ---------------------------------------------------------------------
install(FILES linux/org.brakelab.BrakeLab.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${_gen}/org.brakelab.BrakeLab.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES linux/brakelab-mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages
        RENAME brakelab.xml)
install(FILES ${PROJECT_SOURCE_DIR}/resources/gb7258_limits.json
        DESTINATION ${CMAKE_INSTALL_DATADIR}/brakelab)
install(FILES ${PROJECT_SOURCE_DIR}/resources/samples/demo_session.csv
              ${PROJECT_SOURCE_DIR}/resources/samples/demo_session.brakelab
              ${PROJECT_SOURCE_DIR}/resources/samples/demo_session.truth.json
        DESTINATION ${CMAKE_INSTALL_DATADIR}/brakelab/samples)
install(FILES linux/copyright DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/brakelab) # the package name

# gzip -9n: no name or time stamp in the header (reproducible; lintian).
add_custom_command(OUTPUT ${_gen}/changelog.gz
                   COMMAND gzip -9nc ${_gen}/changelog > ${_gen}/changelog.gz
                   DEPENDS ${_gen}/changelog VERBATIM)
set(_generated ${_gen}/changelog.gz)
install(FILES ${_gen}/changelog.gz DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/brakelab) # the package name

if(BRAKELAB_BUILD_GUI)
    # Icons: SVG and hicolor PNGs drawn by the application's own icon code (ui/app_icon.h).
    qt_add_executable(brakelab-icons icons/brakelab_icons.cpp)
    target_link_libraries(brakelab-icons PRIVATE brakelab_ui)
    set(_icon_sizes 16 22 24 32 48 64 128 256 512)
    set(_icons ${_gen}/icons/hicolor/scalable/apps/brakelab.svg)
    foreach(_s IN LISTS _icon_sizes)
        list(APPEND _icons ${_gen}/icons/hicolor/${_s}x${_s}/apps/brakelab.png)
    endforeach()
    add_custom_command(OUTPUT ${_icons}
                       COMMAND brakelab-icons ${_gen}/icons
                       DEPENDS brakelab-icons VERBATIM)
    list(APPEND _generated ${_icons})
    install(DIRECTORY ${_gen}/icons/hicolor DESTINATION ${CMAKE_INSTALL_DATADIR}/icons)

    # Man pages from the executables' own --help (packaging/manpage.sh).
    foreach(_exe brakelab brakelab-cli)
        add_custom_command(OUTPUT ${_gen}/${_exe}.1.gz
                           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/manpage.sh
                                   $<TARGET_FILE:${_exe}> ${_exe} ${PROJECT_VERSION} ${_gen}/${_exe}.1
                           COMMAND gzip -9nf ${_gen}/${_exe}.1
                           DEPENDS ${_exe} ${CMAKE_CURRENT_SOURCE_DIR}/manpage.sh VERBATIM)
        list(APPEND _generated ${_gen}/${_exe}.1.gz)
        install(FILES ${_gen}/${_exe}.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
    endforeach()
endif()
add_custom_target(package_files ALL DEPENDS ${_generated})

# ---- CPack: the .deb --------------------------------------------------------------------------
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME brakelab)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "BrakeLab")
set(CPACK_PACKAGE_CONTACT "${BRAKELAB_MAINTAINER}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "GNSS braking road-test evaluation (GB/T 44415-2024)")
set(CPACK_PACKAGE_DESCRIPTION
    "BrakeLab evaluates GNSS-based road tests of motor-vehicle braking. It reads\n"
    "what the RTK receiver in the test vehicle recorded (position, Doppler speed,\n"
    "dual-antenna heading and the brake-pedal switch on the event input) and\n"
    "computes every figure of GB/T 44415-2024 clause 7, judged against the\n"
    "GB 7258-2017 limits. It records receivers live on a serial port and prints\n"
    "the inspection record of GB/T 44415 Table A.1.\n"
    "\n"
    "This package holds the desktop application brakelab and the command line\n"
    "brakelab-cli, in English and Chinese.")
string(CONCAT CPACK_PACKAGE_DESCRIPTION ${CPACK_PACKAGE_DESCRIPTION})
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT) # brakelab_<version>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${BRAKELAB_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "${BRAKELAB_HOMEPAGE}")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# What dpkg-shlibdeps cannot see, because Qt loads it at run time: the SQL drivers of the archive
# (SQLite, PostgreSQL), a CJK font for the Chinese screen and record (ui/fonts.h), and Qt's own
# translations (OK/Cancel, file dialogs in Chinese; ui/language.cpp).
set(CPACK_DEBIAN_PACKAGE_DEPENDS
    "libqt6sql6-sqlite, libqt6sql6-psql, fonts-wqy-microhei | fonts-noto-cjk, qt6-translations-l10n")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "qt6-wayland")
set(CPACK_STRIP_FILES ON)
include(CPack)

# ---- The package test (docs/packaging.md): package this tree, validate, install into a scratch
# root and run the installed programs. It reuses this build tree (no second build).
if(BRAKELAB_BUILD_TESTS AND BRAKELAB_BUILD_GUI AND NOT BRAKELAB_SANITIZE)
    add_test(NAME packaging_deb
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_package.sh ${PROJECT_BINARY_DIR}
                     ${PROJECT_VERSION} ${PROJECT_SOURCE_DIR})
    set_tests_properties(packaging_deb PROPERTIES TIMEOUT 600 LABELS "package;gui"
                         ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endif()
