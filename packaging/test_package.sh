#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The package test (ctest packaging_deb; docs/packaging.md):
#   test_package.sh BUILD_DIR VERSION SOURCE_DIR
# Packages the already built tree with CPack (no rebuild), validates what the package holds
# (desktop entry, AppStream, MIME types, man pages, lintian), unpacks it into a scratch root with
# dpkg -x (the machine's package database is not touched, as root or not) and runs the installed
# brakelab-cli analyze on the installed sample and the installed brakelab --screenshot.
set -euo pipefail
build=$1 version=$2 src=$3
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
# Nothing the programs run here may read or write the user's settings.
export HOME=$scratch/home XDG_CONFIG_HOME=$scratch/home/.config XDG_DATA_HOME=$scratch/home/.local/share
export QT_QPA_PLATFORM=offscreen
export XDG_CACHE_HOME=$scratch/home/.cache XDG_RUNTIME_DIR=$scratch/run
mkdir -p "$HOME" "$XDG_RUNTIME_DIR" && chmod 700 "$XDG_RUNTIME_DIR"

echo "== cpack -G DEB ($build)"
(cd "$scratch" && cpack -G DEB --config "$build/CPackConfig.cmake" -B "$scratch/out" >"$scratch/cpack.log" 2>&1) \
    || { cat "$scratch/cpack.log"; fail "cpack"; }
arch=$(dpkg --print-architecture)
deb=$scratch/out/brakelab_${version}_${arch}.deb
[ -f "$deb" ] || { ls "$scratch/out"; fail "no $(basename "$deb")"; }
echo "   $(basename "$deb"): $(stat -c %s "$deb") bytes"

echo "== control fields"
field() { dpkg-deb -f "$deb" "$1"; }
[ "$(field Package)" = brakelab ] || fail "Package: $(field Package)"
[ "$(field Version)" = "$version" ] || fail "Version $(field Version), project $version"
depends=$(field Depends)
echo "   Depends: $depends"
for dep in libqt6sql6-sqlite libqt6sql6-psql qt6-translations-l10n fonts-wqy-microhei \
           libqt6widgets6 libqt6charts6 libqt6serialport6; do
    grep -Eq "(^|[ ,|])$dep( |,|$)" <<<"$depends" || fail "Depends lacks $dep"
done

echo "== contents"
dpkg-deb -c "$deb" | awk '{print $6}' | sed 's#^\./#/#' | sort >"$scratch/contents"
for f in /usr/bin/brakelab /usr/bin/brakelab-cli \
         /usr/share/applications/org.brakelab.BrakeLab.desktop \
         /usr/share/metainfo/org.brakelab.BrakeLab.metainfo.xml \
         /usr/share/mime/packages/brakelab.xml \
         /usr/share/icons/hicolor/scalable/apps/brakelab.svg \
         /usr/share/icons/hicolor/48x48/apps/brakelab.png \
         /usr/share/icons/hicolor/256x256/apps/brakelab.png \
         /usr/share/man/man1/brakelab.1.gz /usr/share/man/man1/brakelab-cli.1.gz \
         /usr/share/brakelab/gb7258_limits.json /usr/share/brakelab/samples/demo_session.csv \
         /usr/share/brakelab/samples/demo_session.brakelab \
         /usr/share/doc/brakelab/copyright /usr/share/doc/brakelab/changelog.gz; do
    grep -qx "$f" "$scratch/contents" || fail "package lacks $f"
done

root=$scratch/root
dpkg -x "$deb" "$root"

echo "== desktop entry, AppStream, MIME types, man pages"
desktop-file-validate "$root/usr/share/applications/org.brakelab.BrakeLab.desktop" \
    || fail "desktop-file-validate"
appstreamcli validate --no-net "$root/usr/share/metainfo/org.brakelab.BrakeLab.metainfo.xml" \
    || fail "appstreamcli validate"
grep -q "<release version=\"$version\"" "$root/usr/share/metainfo/org.brakelab.BrakeLab.metainfo.xml" \
    || fail "metainfo has no release $version"
# The MIME database built from the system's types plus ours maps the extensions to our types.
mime=$scratch/share/mime
mkdir -p "$mime/packages"
cp /usr/share/mime/packages/freedesktop.org.xml "$root/usr/share/mime/packages/brakelab.xml" "$mime/packages/"
XDG_DATA_DIRS=$scratch/share update-mime-database "$mime" 2>"$scratch/mime.log" || { cat "$scratch/mime.log"; fail "update-mime-database"; }
[ ! -s "$scratch/mime.log" ] || { cat "$scratch/mime.log"; fail "update-mime-database warnings"; }
for pair in application/x-brakelab-session:*.brakelab application/x-ubx:*.ubx text/x-nmea:*.nmea \
            text/x-vbo:*.vbo application/x-vbb:*.vbb application/x-sbf:*.sbf; do
    grep -qxF "50:$pair" "$mime/globs2" || fail "MIME glob $pair missing"
    type=${pair%%:*}
    grep -q "MimeType=.*$type;" "$root/usr/share/applications/org.brakelab.BrakeLab.desktop" \
        || fail "the desktop entry does not open $type"
done
for page in brakelab brakelab-cli; do
    warnings=$(LC_ALL=C.UTF-8 MANROFFSEQ='' MANWIDTH=80 man --warnings -E UTF-8 -l -Tutf8 \
        "$root/usr/share/man/man1/$page.1.gz" 2>&1 >/dev/null || true)
    [ -z "$warnings" ] || fail "man $page: $warnings"
    zcat "$root/usr/share/man/man1/$page.1.gz" | grep -q "BrakeLab $version" || fail "man $page version"
done
# Every command of brakelab-cli --help has its section in the man page (same source).
for cmd in $("$root/usr/bin/brakelab-cli" --help | awk '/^commands:/{l=1;next} /^$/{l=0} l{print $1}'); do
    zcat "$root/usr/share/man/man1/brakelab-cli.1.gz" | grep -q "^\\\\fB$cmd\\\\fR" \
        || fail "man brakelab-cli lacks $cmd"
done

if command -v lintian >/dev/null; then
    echo "== lintian"
    lintian --fail-on error --tag-display-limit 0 "$deb" | tee "$scratch/lintian.log" \
        || fail "lintian reports an error"
    # Every warning that stays is explained in docs/packaging.md.
    while read -r tag; do
        grep -q "\`$tag\`" "$src/docs/packaging.md" || fail "lintian warning $tag not explained in docs/packaging.md"
    done < <(awk '/^W: /{print $3}' "$scratch/lintian.log" | sort -u)
else
    echo "== lintian not installed: skipped"
fi

echo "== installed programs"
cli=$root/usr/bin/brakelab-cli
gui=$root/usr/bin/brakelab
[ "$("$cli" --version)" = "brakelab-cli $version" ] || fail "brakelab-cli --version: $("$cli" --version)"
[ "$("$gui" --version 2>/dev/null)" = "BrakeLab $version" ] || fail "brakelab --version: $("$gui" --version)"
sample=$root/usr/share/brakelab/samples
"$cli" analyze "$sample/demo_session.csv" --json --preset passenger-unladen >"$scratch/installed.json" \
    || fail "installed brakelab-cli analyze"
"$build/app/brakelab-cli" analyze "$sample/demo_session.csv" --json --preset passenger-unladen \
    >"$scratch/built.json"
cmp -s "$scratch/installed.json" "$scratch/built.json" \
    || fail "the installed brakelab-cli gives other results than the build tree's"
runs=$(grep -o '"pedal_time_s"' "$scratch/installed.json" | wc -l)
[ "$runs" = 3 ] || fail "installed analyze found $runs runs, the sample has 3"
echo "   analyze: $runs runs, as the build tree's brakelab-cli"
for lang in en zh_CN; do
    "$gui" "$sample/demo_session.brakelab" --lang "$lang" --screenshot "$scratch/shot_$lang.png" \
        --size 1366x768 2>"$scratch/gui.log" || { cat "$scratch/gui.log"; fail "installed brakelab --screenshot"; }
    [ "$(head -c 8 "$scratch/shot_$lang.png" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] \
        || fail "screenshot $lang is not a PNG"
    echo "   brakelab --screenshot --lang $lang: $(stat -c %s "$scratch/shot_$lang.png") bytes"
done
echo "package test passed: $(basename "$deb")"
