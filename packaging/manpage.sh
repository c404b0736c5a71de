#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Writes the man page of a BrakeLab executable from its own --help (docs/packaging.md, "Man
# pages"): the page is never written by hand, so it says what --help says.
#   manpage.sh PROGRAM NAME VERSION OUT.1
# NAME is brakelab or brakelab-cli. For brakelab-cli the command list of 'brakelab-cli --help'
# becomes COMMANDS, and each command's own 'brakelab-cli COMMAND --help' (QCommandLineParser
# form) becomes a subsection with its options, so a command added later gets its section
# without touching this script.
set -euo pipefail
program=$1 name=$2 version=$3 out=$4
export QT_QPA_PLATFORM=offscreen LC_ALL=C.UTF-8

# QCommandLineParser help -> man body. $1 = heading level (SH or SS), $2 = synopsis prefix.
qt_help_to_man() {
    awk -v level="$1" -v prefix="$2" -v sq="'" '
    function esc(s) {
        gsub(/\\/, "\\e", s)
        gsub(/—/, "\\(em", s); gsub(/–/, "\\(en", s); gsub(/…/, "...", s)
        gsub(/≤/, "\\(<=", s); gsub(/≥/, "\\(>=", s)
        c = substr(s, 1, 1)
        if (c == "." || c == sq) s = "\\&" s
        return s
    }
    function opt(s) { s = esc(s); gsub(/-/, "\\-", s); return s }
    function flush() { if (pending != "") { print esc(pending); pending = "" } }
    NR == 1 && /^Usage: / {
        sub(/^Usage: [^ ]+ ?/, "")
        synopsis = $0
        next
    }
    section == "" && /^$/ { next }
    section == "" && !/^(Options|Arguments):$/ { desc = desc (desc == "" ? "" : " ") $0; next }
    /^Options:$/ || /^Arguments:$/ {
        flush()
        if (!printedHead) {
            printedHead = 1
            if (level == "SH") {
                print ".SH SYNOPSIS"
                print ".B " prefix
                print opt(synopsis)
                print ".SH DESCRIPTION"
                print esc(desc)
            } else {
                print ".SS " prefix
                print ".B " prefix
                print opt(synopsis)
                print ".PP"
                print esc(desc)
            }
        }
        section = $0
        if (level == "SH") print ".SH " (section == "Options:" ? "OPTIONS" : "ARGUMENTS")
        else print ".PP\n" (section == "Options:" ? "Options:" : "Arguments:")
        next
    }
    /^  [^ ]/ {
        flush()
        line = substr($0, 3)
        split(line, parts, /  +/)
        head = parts[1]
        rest = substr(line, length(head) + 1)
        sub(/^ +/, "", rest)
        print ".TP"
        print "\\fB" opt(head) "\\fR"
        pending = rest
        next
    }
    /^   +[^ ]/ { t = $0; sub(/^ +/, "", t); pending = pending " " t; next }
    /^$/ { flush(); next }
    END {
        flush()
        if (!printedHead) {
            print (level == "SH" ? ".SH SYNOPSIS" : ".SS " prefix)
            print ".B " prefix
            print opt(synopsis)
            print (level == "SH" ? ".SH DESCRIPTION" : ".PP")
            print esc(desc)
        }
    }'
}

tmp=$(mktemp)
trap 'rm -f "$tmp"' EXIT
{
    date=$(date -u -d "@${SOURCE_DATE_EPOCH:-$(date +%s)}" +%Y-%m-%d)
    echo ".\\\" Generated from '$name --help' by packaging/manpage.sh; do not edit."
    echo ".TH ${name^^} 1 \"$date\" \"BrakeLab $version\" \"BrakeLab\""
    echo ".SH NAME"
    if [ "$name" = brakelab-cli ]; then
        echo "brakelab-cli \\- evaluate, record and report GNSS braking road tests (GB/T 44415-2024)"
        top=$("$program" --help)
        # 'usage: brakelab-cli <command> [options]', 'commands:' list, closing lines.
        echo ".SH SYNOPSIS"
        echo ".B brakelab-cli"
        echo "\\fICOMMAND\\fR [\\fIoptions\\fR]"
        echo ".SH COMMANDS"
        commands=()
        in_list=0
        while IFS= read -r line; do
            case "$line" in
            commands:) in_list=1; continue ;;
            "") in_list=0; continue ;;
            esac
            if [ $in_list = 1 ] && [[ $line =~ ^\ \ ([a-z][a-z-]*)(.*)$ ]]; then
                cmd=${BASH_REMATCH[1]}
                rest=${BASH_REMATCH[2]}
                # Argument words (FILE, PDF, RAW..., [FILE...]) up to the first lower-case word.
                args="" what=""
                read -ra words <<<"$rest"
                for word in "${words[@]}"; do
                    if [ -z "$what" ] && [[ $word =~ ^\[?[A-Z][A-Z.…]*\]?$ ]]; then
                        args+="$word "
                    else
                        what+="$word "
                    fi
                done
                what=${what% }
                echo ".TP"
                echo "\\fB$cmd\\fR${args:+ ${args% }}"
                echo "$what"
                commands+=("$cmd")
            elif [ $in_list = 0 ] && [[ $line != usage:* ]]; then
                extra+="$line"$'\n'
            fi
        done <<<"$top"
        if [ -n "${extra:-}" ]; then
            echo ".PP"
            sed -e 's/\\/\\e/g' -e "s/^\\([.']\\)/\\\\\\&\\1/" <<<"${extra%$'\n'}" | sed 's/^$/.PP/'
        fi
        echo ".SH COMMAND OPTIONS"
        for cmd in "${commands[@]}"; do
            help=$("$program" "$cmd" --help 2>/dev/null) || continue
            case "$help" in Usage:*) ;; *) continue ;; esac
            qt_help_to_man SS "brakelab-cli $cmd" <<<"$help"
        done
        echo ".SH SEE ALSO"
        echo ".BR brakelab (1)"
    else
        echo "brakelab \\- the BrakeLab desktop application for GNSS braking road tests"
        "$program" --help | qt_help_to_man SH brakelab
        echo ".SH SEE ALSO"
        echo ".BR brakelab\\-cli (1)"
    fi
} >"$tmp"
mv "$tmp" "$out"
trap - EXIT
