#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# One entry point for a fresh Debian 12 machine:
#   packaging/build.sh demo   install what is missing, build, evaluate the bundled sample run
#   packaging/build.sh test   install what is missing, build, run the whole test suite
#   packaging/build.sh package    build the Debian package build/brakelab_<version>_<arch>.deb
# Build tree: ./build (override with BUILD_DIR). Compiles through ccache when present.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${BUILD_DIR:-$here/build}
jobs=${JOBS:-$(nproc)}
# ccache hits across clones in other folders (CI builds a fresh clone each time).
export CCACHE_BASEDIR="$here" CCACHE_NOHASHDIR=1
mode=${1:-}

packages=(build-essential cmake ninja-build ccache pkg-config
          qt6-base-dev qt6-charts-dev qt6-serialport-dev qt6-tools-dev qt6-tools-dev-tools
          qt6-l10n-tools libqt6opengl6-dev libgl-dev libeigen3-dev libgeographiclib-dev
          libsodium-dev # the station key's Ed25519 signatures (core/archive/station_key.h)
          libssl-dev) # why a server certificate did not verify (core/archive/tls_probe.h)
test_packages=(socat poppler-utils clang libclang-rt-14-dev util-linux # unshare: the archive's full-disk test
               postgresql-15 # the throwaway server of the tests of the archive on a server
               openssl) # its certificates for the TLS tests (tests/archive/tst_archive_tls.cpp)
# What the programs load at run time (the package depends on them too): a CJK font, Qt's own
# translations (OK/Cancel and file dialogs in Chinese), the archive's SQL drivers.
font_packages=(fonts-wqy-microhei qt6-translations-l10n libqt6sql6-sqlite libqt6sql6-psql)
# Packaging and its test (packaging/test_package.sh): CPack's DEB generator runs dpkg-shlibdeps
# and file; the package is checked with lintian, desktop-file-validate, appstreamcli and
# update-mime-database.
package_packages=(dpkg-dev file lintian desktop-file-utils appstream shared-mime-info man-db)

install_missing() {
    local missing=()
    for p in "$@"; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
    done
    [ ${#missing[@]} -eq 0 ] && return 0
    echo "Installing Debian packages: ${missing[*]}"
    local sudo=""
    [ "$(id -u)" -eq 0 ] || sudo=sudo
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

# A full test run (the build tree, the sanitizer tree and ccache's objects) takes about 5 GB.
# Say so before a link fails half way with "No space left on device".
check_space() {
    local need_gb=$1 dir
    dir=$(dirname "$build")
    local avail_kb
    avail_kb=$(df -Pk "$dir" 2>/dev/null | awk 'NR == 2 { print $4 }')
    [ -n "$avail_kb" ] || return 0
    if [ "$avail_kb" -lt $((need_gb * 1024 * 1024)) ]; then
        echo "Warning: $((avail_kb / 1024)) MB free on the disk of $dir; this build needs about" \
             "$need_gb GB. Free some space if it stops with \"No space left on device\"." >&2
    fi
}

configure() {
    if [ ! -f "$build/build.ninja" ]; then
        cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
    fi
}

case "$mode" in
demo)
    install_missing "${packages[@]}" "${font_packages[@]}"
    check_space 1
    configure
    cmake --build "$build" --parallel "$jobs" --target brakelab-cli brakelab
    sample="$here/resources/samples/demo_session.csv"
    echo
    echo "== brakelab-cli analyze $(basename "$sample") --preset passenger-unladen"
    "$build/app/brakelab-cli" analyze "$sample" --preset passenger-unladen \
        --vehicle-length 4.6 --vehicle-width 1.8
    session="$here/resources/samples/demo_session.brakelab"
    if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ] && [ "${QT_QPA_PLATFORM:-}" != offscreen ]; then
        echo "== brakelab $(basename "$session")  (the desktop application; close it to finish)"
        "$build/app/brakelab" "$session"
    else
        shot="$build/demo_session.png"
        QT_QPA_PLATFORM=offscreen "$build/app/brakelab" "$session" --screenshot "$shot" 2>/dev/null
        echo "== no display: the desktop application's window for $(basename "$session") is in $shot"
    fi
    ;;
test)
    install_missing "${packages[@]}" "${test_packages[@]}" "${font_packages[@]}" \
        "${package_packages[@]}"
    check_space 5
    configure
    # One build tree for everything: the ctest run includes packaging_deb, which packages this
    # tree (no second build) and runs the installed programs.
    cmake --build "$build" --parallel "$jobs"
    (cd "$build" && QT_QPA_PLATFORM=offscreen ctest --output-on-failure --parallel "$jobs")
    # The same suite once more under AddressSanitizer + UndefinedBehaviorSanitizer (clang, a
    # second tree: sanitizer flags change every object), after a short libFuzzer run of every
    # decoder harness (docs/fuzzing.md). SKIP_SANITIZE=1 skips both.
    if [ -z "${SKIP_SANITIZE:-}" ]; then
        asan="$build-asan"
        if [ ! -f "$asan/build.ninja" ]; then
            CC=clang CXX=clang++ cmake -S "$here" -B "$asan" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
                -DBRAKELAB_BUILD_GUI=OFF -DBRAKELAB_FUZZ=ON
        fi
        cmake --build "$asan" --parallel "$jobs"
        bash "$here/packaging/fuzz.sh" "$asan" "$build/app/brakelab-cli" "${FUZZ_SECONDS:-10}"
        (cd "$asan" && QT_QPA_PLATFORM=offscreen ASAN_OPTIONS=detect_leaks=1 \
            UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
            ctest --output-on-failure --parallel "$jobs" --label-exclude nosanitize)
    fi
    ;;
package)
    install_missing "${packages[@]}" "${font_packages[@]}" "${package_packages[@]}"
    configure
    # The programs and the generated files (icons, man pages): what the package holds.
    cmake --build "$build" --parallel "$jobs" --target brakelab brakelab-cli package_files
    (cd "$build" && cpack -G DEB)
    version=$(sed -n 's/^set(CPACK_PACKAGE_VERSION "\(.*\)")$/\1/p' "$build/CPackConfig.cmake")
    deb="$build/brakelab_${version}_$(dpkg --print-architecture).deb"
    echo "== $deb"
    echo "   install: sudo apt install $deb    (lintian: lintian $deb)"
    ;;
*)
    echo "usage: $0 demo|test|package" >&2
    exit 2
    ;;
esac
