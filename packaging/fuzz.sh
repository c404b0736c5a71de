#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Runs every decoder's libFuzzer harness for a few seconds on seeds made here: simulated streams
# (brakelab-cli simulate) and, when the shared captures are present, their first 8 KiB.
#   packaging/fuzz.sh ASAN_BUILD_DIR BRAKELAB_CLI [SECONDS_PER_HARNESS]
set -euo pipefail
asan=$1
cli=$2
seconds=${3:-10}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
shared=${BRAKELAB_SHARED_DIR:-$here/../shared}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

seed() { # seed DIR FILE: the first 8 KiB of FILE into DIR
    mkdir -p "$1"
    head -c 8192 "$2" > "$1/$(basename "$2").seed"
}
for f in csv nmea ubx novatel sbf unicore; do
    "$cli" simulate --rate 20 --speed 20 --format "$f" -o "$work/sim.$f"
done
seed "$work/csv" "$work/sim.csv"
seed "$work/nmea" "$work/sim.nmea"
seed "$work/ubx" "$work/sim.ubx"
seed "$work/novatel" "$work/sim.novatel"
for f in sim.nmea sim.ubx sim.novatel; do seed "$work/mixed" "$work/$f"; done
# SBF is binary from its first byte: its seeds begin with the harness's chunk-size byte.
mkdir -p "$work/sbf"
{ printf '\x40'; head -c 8191 "$work/sim.sbf"; } > "$work/sbf/sim.sbf.seed"
# Unicore binary too (AA 44 B5 from the first byte); its ASCII mark lines also seed mixed.
mkdir -p "$work/unicore"
{ printf '\x40'; head -c 8191 "$work/sim.unicore"; } > "$work/unicore/sim.unicore.seed"
{ printf '\x13'; head -c 8191 "$work/sim.unicore"; } > "$work/mixed/sim.unicore.seed"
if [ -d "$shared/testdata" ]; then
    for f in "$shared"/testdata/gpsd/*.log "$shared"/testdata/pyubx2/* "$shared"/testdata/novatel/*; do
        [ -f "$f" ] && seed "$work/mixed" "$f"
    done
    for f in "$shared"/testdata/gpsd/*.log; do seed "$work/nmea" "$f"; done
    for f in "$shared"/testdata/sbf/*.log; do
        [ -f "$f" ] && { printf '\x11'; head -c 8191 "$f"; } > "$work/sbf/$(basename "$f").seed"
        [ -f "$f" ] && seed "$work/mixed" "$f"
    done
    for f in "$shared"/testdata/vbo/*.vbo; do seed "$work/vbo" "$f"; done
    mkdir -p "$work/vbb"
    for f in "$shared"/testdata/real/*.vbb; do
        [ -f "$f" ] && { printf '\x40'; head -c 8191 "$f"; } > "$work/vbb/$(basename "$f").seed"
    done
fi
mkdir -p "$work/vbo" "$work/vbb"
# A .vbb is binary from its first byte: its seeds begin with the harness's chunk-size byte.
printf '\x07\x56\x42\x42\x02\x00\x00\x00\x01\x48\xdb\xd1\x5d\xd3\xe4\xad\x40\x48\xdb\xd1\x5d\xd3\xe4\xad\x40\x07\x01\x01\x01\x04\x74\x69\x6d\x65\x04\x74\x69\x6d\x65\x00\x05\x3f\x50\x62\x4d\xd2\xf1\xa9\xfc\x00\x00\x00\x00\x00\x00\x00\x00\x00\x07\x01\x02\x01\x08\x6c\x61\x74\x69\x74\x75\x64\x65\x08\x6c\x61\x74\x69\x74\x75\x64\x65\x00\x09\x3f\xf0\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x07\x01\x03\x01\x09\x6c\x6f\x6e\x67\x69\x74\x75\x64\x65\x09\x6c\x6f\x6e\x67\x69\x74\x75\x64\x65\x00\x09\x3f\xf0\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x07\x01\x04\x01\x08\x76\x65\x6c\x6f\x63\x69\x74\x79\x08\x76\x65\x6c\x6f\x63\x69\x74\x79\x00\x08\x3f\xf0\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x07\x01\x1c\x01\x0c\x45\x76\x65\x6e\x74\x20\x31\x20\x74\x69\x6d\x65\x0c\x45\x76\x65\x6e\x74\x20\x31\x20\x74\x69\x6d\x65\x00\x08\x3f\xf0\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x08\x01\x00\x05\x01\x01\x01\x02\x01\x03\x01\x04\x01\x1c\x09\x18\x96\x76\x6c\x01\x02\x75\x2b\xee\x40\xa8\x5e\x33\x33\x33\x33\x33\xc0\x4f\xb3\x33\x33\x33\x33\x33\x42\x48\x00\x00\x00\x00\x00\x00\x09\x18\x96\x76\xd0\x01\x02\x75\x2b\xf8\x40\xa8\x5e\x33\x33\x33\x33\x33\xc0\x4f\xb3\x33\x33\x33\x33\x33\x42\x48\x00\x00\x00\x00\x00\x00\x09\x18\x96\x77\x34\x01\x02\x75\x2c\x02\x40\xa8\x5e\x33\x33\x33\x33\x33\xc0\x4f\xb3\x33\x33\x33\x33\x33\x42\x48\x00\x00\x3b\x83\x12\x6f' > "$work/vbb/tiny.vbb" # 3 samples of time, latitude, longitude, velocity, event
printf 'File created on 01/02/2024 @ 10:00:00\r\n\r\n[column names]\r\nsats time lat long velocity heading height\r\n\r\n[data]\r\n137 100000.00 +01800.00000 -06600.00000 050.00 090.00 +00010.00\r\n' > "$work/vbo/tiny.vbo"

status=0
for f in csv nmea ubx novatel vbo mixed vbb sbf unicore; do
    echo "== fuzz_$f (${seconds} s)"
    if ! "$asan/fuzz/fuzz_$f" -max_total_time="$seconds" -max_len=16384 -rss_limit_mb=2048 \
            -timeout=10 -print_final_stats=1 -artifact_prefix="$work/crash-$f-" "$work/$f" \
            > "$work/fuzz_$f.log" 2>&1; then
        echo "fuzz_$f FAILED:"; tail -40 "$work/fuzz_$f.log"
        status=1
    else
        grep -E "stat::number_of_executed_units|Done" "$work/fuzz_$f.log" | tr '\n' ' '; echo
    fi
done
exit $status
