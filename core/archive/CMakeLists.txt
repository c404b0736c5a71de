# SPDX-License-Identifier: GPL-3.0-or-later
# The station archive (docs/archive.md): the core plus Qt6::Sql (SQLite through Qt's QSQLITE
# driver, Debian libqt6sql6-sqlite), nothing GUI-side. Its own target, like core/live, so that
# brakelab_core stays Qt Core only and only the code that keeps tests links a database.
file(GLOB BRAKELAB_ARCHIVE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
                                                     ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
qt_add_library(brakelab_archive STATIC ${BRAKELAB_ARCHIVE_SOURCES})
target_link_libraries(brakelab_archive PUBLIC brakelab_core Qt6::Sql)
# The station key's Ed25519 signatures (core/archive/station_key.h): libsodium (Debian
# libsodium-dev), the one library beyond Qt the archive uses.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)
target_link_libraries(brakelab_archive PRIVATE PkgConfig::SODIUM)
# Why a server certificate did not verify (core/archive/tls_probe.h): OpenSSL's libssl, which
# libpq (and so Qt's QPSQL driver) uses already (Debian libssl-dev to build).
find_package(OpenSSL REQUIRED)
target_link_libraries(brakelab_archive PRIVATE OpenSSL::SSL)

# Layering guard: the archive adds only Qt6::Sql (and libsodium and libssl, privately) to the core
# (STYLE 2, 11).
get_target_property(_archive_links brakelab_archive LINK_LIBRARIES)
foreach(_lib IN LISTS _archive_links)
    if(_lib MATCHES "Qt6::(Gui|Widgets|Charts|PrintSupport|SerialPort)")
        message(FATAL_ERROR "brakelab_archive must not link ${_lib} (STYLE 2)")
    endif()
endforeach()
