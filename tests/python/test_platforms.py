"""The FMUs' binaries for Windows and Linux on ARM (and macOS where cargo-zigbuild is there), as
scripts/cross-build builds them and `invsim export` packs them: what each binary imports and
exports, and a C master (tests/c_master/master.c, compiled with gcc, mingw and aarch64 gcc)
running every paper case's inverse FMU through the win64 DLL under Wine and the aarch64 library
under qemu, against linux64 bit for bit; 100 load/unload cycles of the DLL under Wine.

Runs when INVSIM_PLATFORMS names the cross-built libraries (scripts/test sets it). The cases run
for their first INVSIM_PLATFORM_STOP seconds (default 20: the trims, the first saturations and
several seconds of each manoeuvre; the whole runs take 7 minutes under emulation and were
compared once by hand, bit-identical too)."""

import os
import re
import shutil
import subprocess
import zipfile
from pathlib import Path

import pytest
from fmpy import read_model_description

from conftest import BIN, CASES, ROOT

PLATFORMS = os.environ.get("INVSIM_PLATFORMS")
pytestmark = pytest.mark.skipif(not PLATFORMS, reason="INVSIM_PLATFORMS is not set "
                                "(scripts/cross-build, then scripts/test, set it up)")
WINE = shutil.which("wine64") or "/usr/lib/wine/wine64"
STOP = float(os.environ.get("INVSIM_PLATFORM_STOP", "20"))
MASTER = ROOT / "tests" / "c_master"
# FMI 2.0: 34 common and Co-Simulation, 10 Model Exchange; FMI 3.0: all 75 of its headers.
FMI_FUNCTIONS = 44 + 75
WINDOWS_SYSTEM = {"kernel32.dll", "msvcrt.dll", "ntdll.dll", "api-ms-win-core-synch-l1-2-0.dll",
                  "bcryptprimitives.dll", "userenv.dll", "ws2_32.dll", "advapi32.dll"}


@pytest.fixture(scope="module")
def fmus(tmp_path_factory):
    """Both FMUs and every paper case's inverse FMU, exported with every platform's binary."""
    d = tmp_path_factory.mktemp("fmus")
    subprocess.run([str(BIN), "export", "--out", str(d), "--platforms", PLATFORMS], check=True,
                   capture_output=True)
    paths = {"forward": str(d / "NpsAuv.fmu"), "inverse": str(d / "NpsAuvInverse.fmu")}
    for case in CASES:
        subprocess.run([str(BIN), "export", "--case", case, "--out", str(d), "--platforms",
                        PLATFORMS], check=True, capture_output=True)
        paths[case] = str(d / f"NpsAuvInverse-{case}.fmu")
    return paths


def platforms_built():
    return {p.name for p in Path(PLATFORMS).iterdir() if p.is_dir()} if PLATFORMS else set()


ALL_PLATFORMS = {"linux64", "win64", "aarch64-linux", "darwin64"}


def test_every_platform_is_cross_built():
    """INVSIM_PLATFORMS names a folder scripts/cross-build filled: all four platforms are in it
    (a missing toolchain is a failure here, not a quietly thinner FMU)."""
    missing = ALL_PLATFORMS - platforms_built()
    assert not missing, f"scripts/cross-build did not build {sorted(missing)} into {PLATFORMS}"


@pytest.fixture(scope="module")
def masters(tmp_path_factory):
    """The C master for each platform: (command prefix, master path, unpack folder)."""
    d = tmp_path_factory.mktemp("masters")
    src = str(MASTER / "master.c")
    subprocess.run(["gcc", "-O2", "-Wall", "-Werror", "-o", str(d / "master"), src, "-ldl"],
                   check=True)
    subprocess.run(["x86_64-w64-mingw32-gcc", "-O2", "-Wall", "-Werror", "-o",
                    str(d / "master.exe"), src, "-lpsapi"], check=True)
    # Wine 8 lacks bcryptprimitives.dll (Windows 10 ships it): a stand-in beside the master.
    subprocess.run(["x86_64-w64-mingw32-gcc", "-O2", "-shared", "-o",
                    str(d / "bcryptprimitives.dll"), str(MASTER / "bcryptprimitives.c"),
                    "-ladvapi32"], check=True)
    subprocess.run(["aarch64-linux-gnu-gcc", "-O2", "-Wall", "-Werror", "-o",
                    str(d / "master-arm"), src, "-ldl"], check=True)
    # Wine leaves a wine-* folder in TMPDIR: keep it inside this test's own folder.
    env = dict(os.environ, WINEDEBUG="-all", WINEPREFIX=str(ROOT / "target" / "wineprefix"),
               TMPDIR=str(d))
    return d, env


def wine_path(p):
    return "Z:" + str(p).replace("/", "\\")


def run_master(masters, platform, fmu, tmp_path, args):
    d, env = masters
    md = read_model_description(fmu)
    unpack = tmp_path / f"{Path(fmu).stem}-{platform}"
    if not unpack.exists():
        with zipfile.ZipFile(fmu) as z:
            z.extractall(unpack)
    ident = md.coSimulation.modelIdentifier
    res = unpack / "resources"
    if platform == "win64":
        cmd = [WINE, str(d / "master.exe")]
        lib, uri = wine_path(unpack / "binaries" / "win64" / f"{ident}.dll"), \
            "file:///" + wine_path(res).replace("\\", "/")
    elif platform == "aarch64-linux":
        cmd = ["qemu-aarch64", "-L", "/usr/aarch64-linux-gnu", str(d / "master-arm")]
        lib, uri = str(unpack / "binaries" / "aarch64-linux" / f"{ident}.so"), f"file://{res}"
    else:
        cmd = [str(d / "master")]
        lib, uri = str(unpack / "binaries" / "linux64" / f"{ident}.so"), f"file://{res}"
    # master run LIB GUID URI STOP STEP VRS | master cycles N LIB GUID URI
    full = (["run", lib, md.guid, uri, *args[1:]] if args[0] == "run"
            else ["cycles", args[1], lib, md.guid, uri])
    r = subprocess.run(cmd + full, capture_output=True, text=True, env=env, timeout=900)
    assert r.returncode == 0, (platform, r.stderr[-2000:])
    return r.stdout


def test_each_fmu_carries_the_binaries_and_they_export_only_fmi(fmus):
    built = platforms_built()
    assert {"win64", "aarch64-linux"} <= built, built
    for kind in ["forward", "inverse"]:
        with zipfile.ZipFile(fmus[kind]) as z:
            names = set(z.namelist())
        ident = read_model_description(fmus[kind]).coSimulation.modelIdentifier
        want = {f"binaries/linux64/{ident}.so", f"binaries/win64/{ident}.dll",
                f"binaries/aarch64-linux/{ident}.so"}
        if "darwin64" in built:
            want.add(f"binaries/darwin64/{ident}.dylib")
        assert want <= names, (kind, sorted(names))
    dll = Path(PLATFORMS) / "win64" / "invsim.dll"
    dump = subprocess.run(["x86_64-w64-mingw32-objdump", "-p", str(dll)], capture_output=True,
                          text=True, check=True).stdout
    imports = {m.lower() for m in re.findall(r"DLL Name: (\S+)", dump)}
    assert imports <= WINDOWS_SYSTEM, imports - WINDOWS_SYSTEM
    # The export name table ends at the first blank line (relocations and more follow).
    table = dump.split("[Ordinal/Name Pointer] Table")[1].strip("\n").split("\n\n")[0]
    exports = re.findall(r"\[\s*\d+\] (\S+)", table)
    assert len(exports) == FMI_FUNCTIONS and all(e.startswith(("fmi2", "fmi3")) for e in exports), exports
    arm = Path(PLATFORMS) / "aarch64-linux" / "libinvsim.so"
    syms = subprocess.run(["aarch64-linux-gnu-nm", "-D", "--defined-only", str(arm)],
                          capture_output=True, text=True, check=True).stdout
    defined = [line.split()[-1] for line in syms.splitlines() if line.strip()]
    assert sorted(defined) == sorted(exports), set(defined) ^ set(exports)


@pytest.mark.parametrize("case", CASES)
def test_every_paper_case_gives_linux64_s_bits_under_wine_and_qemu(fmus, masters, case,
                                                                   tmp_path):
    fmu = fmus[case]
    md = read_model_description(fmu)
    outs = ",".join(str(v.valueReference) for v in md.modelVariables
                    if v.causality == "output" and v.type == "Real")
    stop = f"{min(float(md.defaultExperiment.stopTime), STOP)}"
    ref = run_master(masters, "linux64", fmu, tmp_path, ["run", stop, "0.1", outs])
    assert len(ref.splitlines()) == round(float(stop) / 0.1) + 1
    for platform in ["win64", "aarch64-linux"]:
        got = run_master(masters, platform, fmu, tmp_path, ["run", stop, "0.1", outs])
        if got != ref:
            a, b = ref.splitlines(), got.splitlines()
            diff = next(i for i, (x, y) in enumerate(zip(a, b)) if x != y)
            pytest.fail(f"{platform} differs from linux64 at row {diff}:\n{a[diff][:300]}\n"
                        f"{b[diff][:300]}")


def test_the_linux64_binary_needs_glibc_2_28_at_most():
    assert "linux64" in platforms_built(), "no cross-built linux64 (scripts/cross-build linux64)"
    so = Path(PLATFORMS) / "linux64" / "libinvsim.so"
    dump = subprocess.run(["objdump", "-T", str(so)], capture_output=True, text=True,
                          check=True).stdout
    versions = {tuple(int(x) for x in v.split(".")) for v in re.findall(r"GLIBC_([0-9.]+)", dump)}
    assert versions and max(versions) <= (2, 28), sorted(versions)[-3:]
    syms = subprocess.run(["nm", "-D", "--defined-only", str(so)], capture_output=True,
                          text=True, check=True).stdout
    defined = [ln.split()[-1] for ln in syms.splitlines() if ln.strip()]
    assert len(defined) == FMI_FUNCTIONS and all(d.startswith(("fmi2", "fmi3")) for d in defined), defined


def test_the_fmi3_export_packs_each_binary_under_its_platform_tuple(tmp_path):
    assert ALL_PLATFORMS <= platforms_built(), "not every platform is cross-built"
    import zipfile
    subprocess.run([str(BIN), "export", "--fmi", "3", "--case", "paper-5.2a", "--out",
                    str(tmp_path), "--platforms", PLATFORMS], check=True, capture_output=True)
    names = set(zipfile.ZipFile(tmp_path / "NpsAuvInverse-paper-5.2a.fmu").namelist())
    binaries = {n for n in names if n.startswith("binaries/")}
    assert binaries == {"binaries/x86_64-linux/NpsAuvInverse.so",
                        "binaries/x86_64-windows/NpsAuvInverse.dll",
                        "binaries/aarch64-linux/NpsAuvInverse.so",
                        "binaries/x86_64-darwin/NpsAuvInverse.dylib",
                        "binaries/aarch64-darwin/NpsAuvInverse.dylib"}, binaries


def test_the_darwin64_binary_is_universal_with_the_fmi_functions_in_both_slices():
    assert "darwin64" in platforms_built(), "no darwin64 (scripts/cross-build darwin64)"
    dylib = Path(PLATFORMS) / "darwin64" / "libinvsim.dylib"
    lipo = shutil.which("llvm-lipo") or "/usr/bin/llvm-lipo-14"
    info = subprocess.run([lipo, "-info", str(dylib)], capture_output=True, text=True,
                          check=True).stdout
    assert "x86_64" in info and "arm64" in info, info
    nm = shutil.which("llvm-nm") or "/usr/bin/llvm-nm-14"
    for arch in ["x86_64", "arm64"]:
        out = subprocess.run([nm, "--arch", arch, "-g", "--defined-only", str(dylib)],
                             capture_output=True, text=True, check=True).stdout
        fmi = [ln.split()[-1] for ln in out.splitlines() if " T _fmi2" in ln or " T _fmi3" in ln]
        assert len(fmi) == FMI_FUNCTIONS, (arch, len(fmi))


def test_loading_and_unloading_the_dll_100_times_under_wine_keeps_its_memory(fmus, masters,
                                                                            tmp_path):
    out = run_master(masters, "win64", fmus["inverse"], tmp_path, ["cycles", "100"])
    first, last = (int(v) for v in out.split())
    # Without the DLL's cleanup at FreeLibrary this grew by 26.7 MB (262 KB a cycle).
    assert last - first < 2048, (first, last)
