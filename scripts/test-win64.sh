#!/usr/bin/env bash
# Tests the win64 binary of railfmu's FMUs as a Windows host runs it, under wine:
# - the DLL's import table names system DLLs only (no mingw runtime DLL), it
#   exports the 34 FMI functions and holds no path of this machine;
# - a C host (tests/win64/host.c), built with mingw for Windows and with gcc
#   for Linux, runs the default FMU and the nonlinear Manchester coach with
#   S1002/UIC60 profiles from the same FMU file: the win64 binary under wine
#   with a file:///Z:/… resource URI, the linux64 binary natively; both unpack
#   into a folder with a non-ASCII name (fmü, percent-encoded in the URI);
#   2000 steps of 1 ms with a changing track.y0, the FMU state serialised at
#   step 1000 and restored after step 2000 (the host checks that the replay
#   is identical); every output of wine and Linux must agree within 1e-9
#   relative to the output's largest magnitude in the run (see `runs` below
#   for the coach with large bumps, whose outputs rounding alone moves more).
#
# Needs: the DLL (bash scripts/build-win64.sh), the CLI and librailfmu.so
# (cargo build --release), wine (Debian: wine64), mingw-w64 gcc, gcc, python3.
# Run as root it installs missing Debian packages; otherwise a missing tool
# fails the test with the command that installs it. Nothing is skipped.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
out=$root/target/win64-test
dll=${RAILFMU_WIN64_DLL:-$root/target/x86_64-pc-windows-gnu/fmu/railfmu.dll}
cli=$root/target/release/railfmu
so=$root/target/release/librailfmu.so
tolerance=1e-9

fail() {
    echo "test-win64: FAIL: $*" >&2
    exit 1
}
say() { echo "test-win64: $*" >&2; }
# shellcheck source=scripts/apt.sh
. scripts/apt.sh

# --- tools --------------------------------------------------------------
need_pkgs=()
command -v x86_64-w64-mingw32-gcc >/dev/null 2>&1 || need_pkgs+=(gcc-mingw-w64-x86-64)
command -v x86_64-w64-mingw32-objdump >/dev/null 2>&1 || need_pkgs+=(binutils-mingw-w64-x86-64)
command -v gcc >/dev/null 2>&1 || need_pkgs+=(gcc)
command -v python3 >/dev/null 2>&1 || need_pkgs+=(python3)
find_wine() {
    # Debian's wine64 package: /usr/lib/wine/wine64 (wine, from package wine, is its launcher).
    for w in "${WINE:-}" /usr/lib/wine/wine64 "$(command -v wine64 2>/dev/null)" "$(command -v wine 2>/dev/null)"; do
        if [ -n "$w" ] && [ -x "$w" ]; then
            echo "$w"
            return 0
        fi
    done
    return 1
}
find_wine >/dev/null || need_pkgs+=(wine64 wine)
if [ ${#need_pkgs[@]} -gt 0 ]; then
    say "missing ${need_pkgs[*]}: installing them (as root with apt-get)"
    apt_install "${need_pkgs[@]}" || fail "not installed: ${need_pkgs[*]}: install them (as root: apt-get install ${need_pkgs[*]})"
fi
wine=$(find_wine) || fail "no wine found after installing wine64 (apt-get install wine64 wine)"
[ -f "$dll" ] || fail "no win64 DLL at $dll: build it with 'bash scripts/build-win64.sh' (or set RAILFMU_WIN64_DLL)"
[ -x "$cli" ] && [ -f "$so" ] || fail "no $cli or $so: build them with 'cargo build --release'"
if [ -n "$(find src Cargo.toml -newer "$dll" -print -quit)" ]; then
    say "warning: sources are newer than $dll (rebuild: bash scripts/build-win64.sh)"
fi

rm -rf "$out"
mkdir -p "$out/win"

# --- the DLL, read as a file ------------------------------------------------
imports=$(x86_64-w64-mingw32-objdump -p "$dll" | sed -n 's/^[[:space:]]*DLL Name: //p' | tr 'A-Z' 'a-z' | sort -u)
[ -n "$imports" ] || fail "objdump found no import table in $dll"
say "imports of $(basename "$dll") ($(stat -c %s "$dll") bytes): $(echo $imports)"
for name in $imports; do
    case "$name" in
        kernel32.dll | ntdll.dll | msvcrt.dll | advapi32.dll | bcrypt.dll | bcryptprimitives.dll | userenv.dll | ws2_32.dll | \
            user32.dll | shell32.dll | ole32.dll | dbghelp.dll | api-ms-win-core-*.dll) ;;
        *) fail "$dll imports $name, which is not a Windows system DLL (libgcc and libwinpthread must be linked statically)" ;;
    esac
done
exports=$(x86_64-w64-mingw32-objdump -p "$dll" | sed -n '/\[Ordinal\/Name Pointer\] Table/,/^$/p')
functions=$(sed -n 's/^[[:space:]]*"\(fmi2[A-Za-z]*\)",$/\1/p' src/fmi/functions.rs)
[ "$(echo "$functions" | wc -l)" = 34 ] || fail "could not read the 34 function names from src/fmi/functions.rs"
for f in $functions; do
    grep -q "[[:space:]]$f\$" <<<"$exports" || fail "$dll does not export $f"
done
for p in "$root" "${CARGO_HOME:-$HOME/.cargo}" "$HOME" /usr/lib/rustlib /usr/src/rustc; do
    if grep -qaF "$p/" "$dll"; then fail "$dll contains the path $p/ (the build must remap it)"; fi
done
say "the DLL exports the 34 FMI functions, imports system DLLs only and names no local path"

# --- hosts ----------------------------------------------------------------------
gcc -O2 -Wall -Wextra -o "$out/host-linux" tests/win64/host.c -ldl -lm
x86_64-w64-mingw32-gcc -O2 -Wall -Wextra -static -o "$out/win/host.exe" tests/win64/host.c -lshell32
export WINEPREFIX=$root/target/wine WINEDEBUG=-all WINEDLLOVERRIDES="mscoree,mshtml=" LC_ALL=C.UTF-8
unset DISPLAY
if [ ! -f "$WINEPREFIX/system.reg" ]; then
    say "creating the wine prefix $WINEPREFIX (wineboot -i, once)"
    t0=$(date +%s.%N)
    "$wine" wineboot -i >/dev/null 2>&1 || fail "wineboot -i failed for WINEPREFIX=$WINEPREFIX"
    say "wineboot -i took $(python3 -c "print(f'{$(date +%s.%N) - $t0:.1f}')") s"
fi
sys32=$WINEPREFIX/drive_c/windows/system32
if [ -f "$sys32/bcryptprimitives.dll" ] || [ -f "$(dirname "$(readlink -f "$wine")")/../x86_64-linux-gnu/wine/x86_64-windows/bcryptprimitives.dll" ]; then
    say "this wine has bcryptprimitives.dll: no shim"
else
    # Test-only: wine 8 lacks ProcessPrng's DLL; the shim sits beside the host, never in an FMU.
    x86_64-w64-mingw32-gcc -O2 -Wall -shared -o "$out/win/bcryptprimitives.dll" tests/win64/prng_shim.c -ladvapi32
    say "wine has no bcryptprimitives.dll: test shim placed beside the host"
fi
t0=$(date +%s.%N)
"$wine" "$out/win/host.exe" >/dev/null 2>&1 && fail "host.exe without arguments should exit with its usage"
say "wine start-up (host.exe printing its usage): $(python3 -c "print(f'{$(date +%s.%N) - $t0:.2f}')") s"

# --- the FMUs -----------------------------------------------------------------------
P=data/profiles
both=(--library "$so" --library-win64 "$dll" --platforms linux64,win64)
"$cli" export -o "$out/default.fmu" "${both[@]}" >/dev/null
"$cli" export manchester-coach --wheel $P/MBench_S1002_v3.prw --rail $P/MBench_UIC60_v3.prr -o "$out/coach.fmu" "${both[@]}" >/dev/null

python3 - "$out" "$dll" <<'EOF'
import sys, zipfile, pathlib, urllib.parse
out, dll = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
for name in ("default", "coach"):
    fmu = out / f"{name}.fmu"
    # railfmu export put both binaries in (--platforms linux64,win64): the
    # DLL must be the one built, byte for byte.
    with zipfile.ZipFile(fmu) as z:
        names = z.namelist()
        assert z.read("binaries/win64/railfmu.dll") == dll.read_bytes(), f"{fmu}: win64 binary is not {dll}"
        bad = [n for n in names if "bcryptprimitives" in n.lower()]
        assert not bad, f"{fmu} holds the test shim: {bad}"
        for b in ("binaries/linux64/railfmu.so", "binaries/win64/railfmu.dll", "modelDescription.xml"):
            assert b in names, f"{fmu} has no {b}"
        z.extractall(out / "fmü" / name)
EOF

describe() {
    # GUID, value reference of track.y0, Real outputs, Boolean outputs; the
    # outputs' names (Reals, then Booleans) to the file $2.
    python3 - "$1" "$2" <<'EOF'
import sys, xml.etree.ElementTree as ET
md = ET.parse(sys.argv[1]).getroot()
ident = md.find("CoSimulation").get("modelIdentifier")
assert ident == "railfmu", f"modelIdentifier {ident}"
vars_ = md.find("ModelVariables")
y0 = [v.get("valueReference") for v in vars_ if v.get("name") == "track.y0"]
assert len(y0) == 1, "no input track.y0"
outputs = [v for v in vars_ if v.get("causality") == "output"]
reals = [v for v in outputs if v.find("Real") is not None]
bools = [v for v in outputs if v.find("Boolean") is not None]
others = [v.get("name") for v in outputs if v not in reals and v not in bools]
assert not others, f"outputs of another type: {others}"
open(sys.argv[2], "w", encoding="utf-8").write("\n".join(v.get("name") for v in reals + bools) + "\n")
vr = lambda vs: ",".join(v.get("valueReference") for v in vs) or "-"
print(md.get("guid"), y0[0], vr(reals), vr(bools))
EOF
}

uri_of() {
    python3 -c 'import sys, urllib.parse; print(urllib.parse.quote(sys.argv[1]))' "$1"
}

# The runs: FMU, height of the track.y0 bumps (m), kind of comparison.
# strict: wine and Linux agree within $tolerance; the run must be well
#   conditioned: on Linux alone, the input's amplitude changed by one unit in
#   the last place (ulp) may change no output by more than $tolerance/10, else
#   the comparison would measure rounding, not the binary.
# band: the coach with 4 mm bumps is ill conditioned (its S1002/UIC60 contact
#   geometry jumps: one ulp on the input changes forces by 1e-3 of their
#   range); wine may differ from Linux by at most 10 times what that ulp does.
runs=("default 0.004 strict" "coach 0.0002 strict" "coach 0.004 band")
summary=()
for run in "${runs[@]}"; do
    read -r name amp kind <<<"$run"
    dir=$out/fmü/$name
    tag=$name-$amp
    desc=$(describe "$dir/modelDescription.xml" "$out/$name-names.txt") || fail "cannot read $dir/modelDescription.xml"
    read -r guid y0 reals bools <<<"$desc"
    nreal=$(tr ',' '\n' <<<"$reals" | wc -l)
    say "$tag: track.y0 is value reference $y0; $nreal Real outputs, Boolean outputs: $bools"
    ulp=$(python3 -c "import math; print(repr(math.nextafter($amp, 1)))")
    luri="file://$(uri_of "$dir/resources")"
    for a in "$amp" "$ulp"; do
        "$out/host-linux" "$dir/binaries/linux64/railfmu.so" "$luri" "$guid" "$y0" "$reals" "$bools" 0 "$a" \
            >"$out/$tag-linux-$a.txt" 2>"$out/$tag-linux.err" || fail "linux host on $tag: $(tail -3 "$out/$tag-linux.err")"
    done
    wdll="Z:$(tr / '\\' <<<"$dir/binaries/win64/railfmu.dll")"
    wuri="file:///Z:$(uri_of "$dir/resources")"
    t0=$(date +%s.%N)
    "$wine" "$out/win/host.exe" "$wdll" "$wuri" "$guid" "$y0" "$reals" "$bools" 0 "$amp" \
        >"$out/$tag-wine.txt" 2>"$out/$tag-wine.err" || fail "wine host on $tag ($wuri): $(tail -3 "$out/$tag-wine.err")"
    say "$tag: wine run $(python3 -c "print(f'{$(date +%s.%N) - $t0:.1f}')") s; $(tail -1 "$out/$tag-wine.err")"
    names=$out/$name-names.txt
    res=$(python3 tests/win64/compare.py "$out/$tag-linux-$amp.txt" "$out/$tag-linux-$ulp.txt" "$names") || fail "$tag: comparing the Linux runs"
    read -r sens sens_at sens_of <<<"$res"
    res=$(python3 tests/win64/compare.py "$out/$tag-linux-$amp.txt" "$out/$tag-wine.txt" "$names") || fail "$tag: comparing Linux and wine"
    read -r diff diff_at diff_of <<<"$res"
    say "$tag: linux64 vs win64 $diff (at $diff_at, $diff_of); linux64 vs linux64 with the amplitude one ulp up: $sens (at $sens_at, $sens_of)"
    case $kind in
        strict)
            python3 -c "import sys; sys.exit(not $sens <= $tolerance / 10)" ||
                fail "$tag is ill conditioned (one ulp on the input changes $sens_of by $sens): no test of the binary at $tolerance"
            python3 -c "import sys; sys.exit(not $diff <= $tolerance)" ||
                fail "$tag: linux64 and win64 differ by $diff relative in $diff_of at $diff_at (> $tolerance)"
            ;;
        band)
            python3 -c "import sys; sys.exit(not $diff <= 10 * $sens)" ||
                fail "$tag: linux64 and win64 differ by $diff relative in $diff_of at $diff_at, more than 10 times the run's own rounding sensitivity $sens"
            ;;
    esac
    summary+=("$tag($kind)=$diff")
done
say "PASS: ${summary[*]}"
