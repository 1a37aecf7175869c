#!/usr/bin/env bash
# Checks a linux64 FMU binary for what would keep it from loading on an
# older Linux, by reading it (objdump -T, never loading it):
#   - every versioned glibc symbol it needs is at most GLIBC_<MAX>;
#   - it needs some glibc symbol at all (else the reading failed);
#   - it holds no path of this machine (the checkout, cargo's home).
# Usage: bash scripts/check-glibc.sh [LIBRARY] [MAX]
#   LIBRARY default target/x86_64-unknown-linux-gnu/fmu/librailfmu.so
#   (scripts/build-linux64.sh builds it), MAX default 2.17.
# Exits 1 naming each symbol that needs a newer glibc.
set -euo pipefail
cd "$(dirname "$0")/.."

lib=${1:-target/x86_64-unknown-linux-gnu/fmu/librailfmu.so}
max=${2:-2.17}
command -v objdump >/dev/null || { echo "check-glibc: objdump not found (apt-get install binutils)" >&2; exit 1; }
[ -f "$lib" ] || { echo "check-glibc: $lib is missing: build it with 'bash scripts/build-linux64.sh'" >&2; exit 1; }

table=$(objdump -T "$lib") || { echo "check-glibc: objdump cannot read the dynamic symbols of $lib" >&2; exit 1; }
# Lines such as `0000 DF *UND* 0000 (GLIBC_2.35) hypot`: version and name.
needs=$(printf '%s\n' "$table" | sed -n 's/.*[( ]GLIBC_\([0-9][0-9.]*\))\{0,1\}[[:space:]]\{1,\}\([^[:space:]]\{1,\}\)$/\1 \2/p')
[ -n "$needs" ] || { echo "check-glibc: $lib needs no versioned glibc symbol: not a glibc shared library, or objdump misread it" >&2; exit 1; }

newest=$(printf '%s\n' "$needs" | awk '{print $1}' | sort -uV | tail -1)
bad=$(printf '%s\n' "$needs" | while read -r v name; do
    if [ "$(printf '%s\n%s\n' "$v" "$max" | sort -V | tail -1)" != "$max" ]; then
        echo "  $name needs GLIBC_$v"
    fi
done)
if [ -n "$bad" ]; then
    echo "check-glibc: $lib needs a glibc newer than $max:" >&2
    printf '%s\n' "$bad" >&2
    echo "check-glibc: build the shipped binary with 'bash scripts/build-linux64.sh' (links against glibc $max)" >&2
    exit 1
fi

cargo_home=${CARGO_HOME:-$HOME/.cargo}
for p in "$PWD" "$cargo_home"; do
    if grep -qF -- "$p" "$lib"; then
        echo "check-glibc: $lib holds the build path $p (the --remap-path-prefix flags of scripts/build-linux64.sh are missing)" >&2
        exit 1
    fi
done
echo "check-glibc: $lib needs at most GLIBC_$newest (limit $max), $(printf '%s\n' "$needs" | wc -l) versioned symbols; no build path"
