"""The FMU as railfmu ships it after scripts/setup.sh (issue 17, points 2,
5, 7, 8): `railfmu export` with no option packages the portable linux64
binary (glibc 2.17 symbols, scripts/build-linux64.sh) and the win64 DLL
(scripts/build-win64.sh), both stripped, in an FMU under 2 MB; the linux64
binary computes what the release build computes; and an importer from the
Python registry that nobody here wrote, fmu-manipulation-toolbox's checker
(`fmutool -check`: the FMI 2.0 XSD schema and its semantic rules), accepts
the default FMU and the nonlinear coach with profiles, lists both platforms
(`fmutool -summary`), and refuses a description broken on purpose (so that
its acceptance means something).

The builds must be there: a missing one fails with the command that makes it.
"""
import pathlib
import re
import struct
import subprocess
import sys
import zipfile

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.validation import validate_fmu

from conftest import ROOT, railfmu

LINUX64 = ROOT / "target" / "x86_64-unknown-linux-gnu" / "fmu" / "librailfmu.so"
WIN64 = ROOT / "target" / "x86_64-pc-windows-gnu" / "fmu" / "railfmu.dll"
RELEASE = ROOT / "target" / "release" / "librailfmu.so"
PROFILES = ROOT / "data" / "profiles"
# fmu-manipulation-toolbox's command, installed into .venv by scripts/setup.sh.
FMUTOOL = pathlib.Path(sys.executable).parent / "fmutool"
# The size the issue sets for the default vehicle's FMU with both platforms.
MAX_FMU_BYTES = 2_000_000


def _built(path, command):
    if not path.is_file():
        pytest.fail(f"{path} is missing: build it with `{command}` (scripts/setup.sh runs it)")
    return path


@pytest.fixture(scope="module")
def shipped(tmp_path_factory):
    """The default vehicle's FMU as `railfmu export` writes it with no option."""
    _built(LINUX64, "bash scripts/build-linux64.sh")
    _built(WIN64, "bash scripts/build-win64.sh")
    out = tmp_path_factory.mktemp("shipped") / "default.fmu"
    railfmu("export", "-o", out)
    return out


@pytest.fixture(scope="module")
def coach(tmp_path_factory):
    """The nonlinear Manchester coach with S1002/UIC60 profiles, both platforms."""
    out = tmp_path_factory.mktemp("coach") / "coach.fmu"
    railfmu("export", "manchester-coach", "--wheel", PROFILES / "MBench_S1002_v3.prw",
            "--rail", PROFILES / "MBench_UIC60_v3.prr", "--platforms", "linux64,win64", "-o", out)
    return out


def _entry(fmu, name):
    with zipfile.ZipFile(fmu) as z:
        return z.read(name)


def elf_sections(data):
    """Section names of an ELF64 little-endian file (System V ABI, ELF header
    and section header table), read from the bytes."""
    assert data[:4] == b"\x7fELF" and data[4] == 2 and data[5] == 1, "not an ELF64 LSB file"
    shoff, = struct.unpack_from("<Q", data, 0x28)
    shentsize, shnum, shstrndx = struct.unpack_from("<HHH", data, 0x3A)
    headers = [struct.unpack_from("<IIQQQQ", data, shoff + i * shentsize) for i in range(shnum)]
    strtab_offset = headers[shstrndx][4]
    names = []
    for h in headers:
        start = strtab_offset + h[0]
        names.append(data[start:data.index(b"\0", start)].decode())
    return names


def pe_coff_symbols_and_sections(data):
    """(number of COFF symbols, section names) of a PE file (Microsoft PE/COFF
    specification §3: the COFF header after the PE signature, the section
    table after the optional header; long names `/N` point into the string
    table, which only exists with a symbol table)."""
    assert data[:2] == b"MZ", "not a PE file"
    pe, = struct.unpack_from("<I", data, 0x3C)
    assert data[pe:pe + 4] == b"PE\0\0"
    _machine, nsections, _time, _symptr, nsymbols, optsize, _chars = struct.unpack_from("<HHIIIHH", data, pe + 4)
    table = pe + 24 + optsize
    names = [data[table + 40 * i:table + 40 * i + 8].rstrip(b"\0").decode("latin-1") for i in range(nsections)]
    return nsymbols, names


def test_the_shipped_fmu_holds_both_stripped_binaries_under_2_mb(shipped):
    with zipfile.ZipFile(shipped) as z:
        names = z.namelist()
    assert "binaries/linux64/railfmu.so" in names and "binaries/win64/railfmu.dll" in names, names
    so, dll = _entry(shipped, "binaries/linux64/railfmu.so"), _entry(shipped, "binaries/win64/railfmu.dll")
    assert so == LINUX64.read_bytes(), "linux64 is not the portable build of scripts/build-linux64.sh"
    assert dll == WIN64.read_bytes(), "win64 is not the build of scripts/build-win64.sh"
    # Stripped: no debug information, no static symbol table.
    sections = elf_sections(so)
    assert ".dynsym" in sections, sections
    assert not [s for s in sections if s.startswith(".debug") or s == ".symtab"], sections
    nsymbols, pe_sections = pe_coff_symbols_and_sections(dll)
    assert ".text" in pe_sections, pe_sections
    assert nsymbols == 0 and not [s for s in pe_sections if s.startswith((".debug", "/"))], (nsymbols, pe_sections)
    size = shipped.stat().st_size
    print(f"linux64 .so {len(so)} B, win64 .dll {len(dll)} B, FMU {size} B")
    assert size < MAX_FMU_BYTES, f"the default FMU with both platforms has {size} bytes, more than {MAX_FMU_BYTES}"


def test_the_linux64_binary_needs_no_glibc_newer_than_2_17(shipped, tmp_path):
    so = tmp_path / "railfmu.so"
    so.write_bytes(_entry(shipped, "binaries/linux64/railfmu.so"))
    check = ROOT / "scripts" / "check-glibc.sh"
    r = subprocess.run(["bash", str(check), str(so), "2.17"], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "needs at most GLIBC_2." in r.stdout, r.stdout
    # The check refuses what is too new: every x86-64 binary needs memcpy@GLIBC_2.14 or later,
    # so a limit of 2.12 must fail, naming the symbols.
    r = subprocess.run(["bash", str(check), str(so), "2.12"], capture_output=True, text=True)
    assert r.returncode == 1 and "needs a glibc newer than 2.12" in r.stderr, r.stdout + r.stderr
    assert re.search(r"^  \S+ needs GLIBC_2\.1[4-7]$", r.stderr, re.M), r.stderr


def test_the_portable_binary_computes_what_the_release_build_computes(shipped, tmp_path):
    """The same source through another linker: the free response of the
    default coach from a 3 mm offset, 2 s, agrees with the release build's
    to 1e-12 relative (both call the system's libm)."""
    release = tmp_path / "release.fmu"
    railfmu("export", "-o", release, "--library", _built(RELEASE, "cargo build --release"), "--platforms", "linux64")
    outputs = ["wheelset[1].y", "wheelset[4].psi", "body.y"]
    runs = [simulate_fmu(str(f), stop_time=2.0, output_interval=0.01, output=outputs,
                         start_values={"wheelset[1].y_start": 0.003, "V": 40.0}) for f in (shipped, release)]
    for name in outputs:
        a, b = runs[0][name], runs[1][name]
        assert np.ptp(a) > 0, f"{name} does not move"
        np.testing.assert_allclose(a, b, rtol=1e-12, atol=1e-12 * np.abs(b).max(), err_msg=name)


def _fmutool(*args):
    if not FMUTOOL.exists():
        pytest.fail(f"{FMUTOOL} is missing: scripts/setup.sh installs fmu-manipulation-toolbox into .venv")
    r = subprocess.run([str(FMUTOOL), *map(str, args)], capture_output=True, text=True)
    return r.returncode, r.stdout + r.stderr


@pytest.mark.parametrize("which", ["shipped", "coach"])
def test_fmu_manipulation_toolbox_accepts_the_fmu_and_lists_both_platforms(which, request):
    fmu = request.getfixturevalue(which)
    assert validate_fmu(str(fmu)) == []
    code, out = _fmutool("-input", fmu, "-check")
    assert code == 0, out
    assert "This FMU seems to be compliant with FMI-2.0." in out, out
    assert "No semantic error against the FMI-2 standard." in out, out
    code, out = _fmutool("-input", fmu, "-summary")
    assert code == 0, out
    platforms = re.findall(r"\|  - (\w+)$", out.split("Supported platforms:")[1].split("|\n")[0], re.M)
    assert sorted(platforms) == ["linux64", "win64"], out


def test_fmu_manipulation_toolbox_refuses_a_broken_description(shipped, tmp_path):
    """A parameter made `continuous` (FMI 2.0 §2.2.7: a parameter is fixed or
    tunable): the checker must fail, naming the variable."""
    broken = tmp_path / "broken.fmu"
    with zipfile.ZipFile(shipped) as src, zipfile.ZipFile(broken, "w", zipfile.ZIP_DEFLATED) as dst:
        for item in src.infolist():
            data = src.read(item.filename)
            if item.filename == "modelDescription.xml":
                text = data.decode()
                m = re.search(r'name="([^"]+)"([^>]*?) causality="parameter" variability="(fixed|tunable)"', text)
                assert m, "no parameter in the description"
                text = text[:m.start(3)] + "continuous" + text[m.end(3):]
                data = text.encode()
                name = m.group(1)
            dst.writestr(item, data)
    code, out = _fmutool("-input", broken, "-check")
    assert code != 0, out
    assert name in out and "error" in out.lower(), out
