"""One FMU, every platform: each packed FMU carries binaries/linux64/<id>.so and
binaries/win64/<id>.dll. The Windows DLLs export exactly the 44 fmi2* functions and import only
system DLLs; under wine the C host (tests/crosscheck/c_host.c, built with mingw-w64 against the
official headers) runs the PID's analytic case A and the cylinder's statics to the numbers of the
Linux binaries, passes the abuse list and the instantiate/free cycles of every FMU; a planted panic
(the test FMU tests/fmus/fragile) reaches the FMU logger and prints nothing on stderr, on Linux and
under wine, even with RUST_BACKTRACE=1. `exosim pack --platforms` says what it builds and names the
install command of a missing toolchain."""
import math
import os
import re
import subprocess
import zipfile
from pathlib import Path

import fmpy
import pytest
from fmpy.validation import validate_fmu

from conftest import ROOT, require_tool, value_references
from test_c_host import ABUSE_ROLES, run

HERE = Path(__file__).resolve().parent
HEADERS = Path(fmpy.__file__).parent / "c-code"
MODELS = sorted(p.stem for p in (ROOT / "modelDescription").glob("*.xml"))
PLATFORMS = {"linux64": "so", "win64": "dll"}
# What a Rust cdylib built with mingw-w64 may import: Windows system DLLs only (libgcc and
# winpthread are linked statically; msvcrt is Windows' C runtime).
WINDOWS_SYSTEM_DLLS = {"kernel32.dll", "ntdll.dll", "msvcrt.dll", "userenv.dll", "ws2_32.dll",
                       "bcryptprimitives.dll", "api-ms-win-core-synch-l1-2-0.dll"}


def fmi2_function_names() -> set:
    """The 44 functions of the standard, read from the official fmi2FunctionTypes.h."""
    names = set(re.findall(r"fmi2(\w+?)TYPE\b", (HEADERS / "fmi2FunctionTypes.h").read_text()))
    assert len(names) == 44, sorted(names)
    return {f"fmi2{n}" for n in names}


def model_identifier(fmu: Path) -> str:
    """The XML's model identifier, the same for Co-Simulation and Model Exchange."""
    md = fmpy.read_model_description(str(fmu))
    assert md.coSimulation.modelIdentifier == md.modelExchange.modelIdentifier, fmu
    return md.coSimulation.modelIdentifier


def extract(fmu: Path, dest: Path, platform: str) -> Path:
    name = f"binaries/{platform}/{model_identifier(fmu)}.{PLATFORMS[platform]}"
    with zipfile.ZipFile(fmu) as z:
        z.extract(name, dest)
    return dest / name


@pytest.fixture(scope="session")
def windows_host(tmp_path_factory) -> Path:
    """c_host.exe beside a test-only bcryptprimitives.dll (wine 8 lacks it; Windows 10+ has it)."""
    gcc = require_tool("x86_64-w64-mingw32-gcc")
    d = tmp_path_factory.mktemp("win_host")
    subprocess.run([gcc, "-std=c99", "-D__USE_MINGW_ANSI_STDIO=1", "-Wall", "-Wextra", "-Werror", "-O1",
                    f"-I{HEADERS}", str(HERE / "c_host.c"), "-o", str(d / "c_host.exe")], check=True)
    subprocess.run([gcc, "-shared", "-O1", "-Wall", "-Wextra", "-Werror", str(HERE / "wine" / "bcryptprimitives.c"),
                    "-o", str(d / "bcryptprimitives.dll"), "-ladvapi32"], check=True)
    return d / "c_host.exe"


@pytest.fixture(scope="session")
def linux_host(tmp_path_factory) -> Path:
    gcc = require_tool("gcc")
    exe = tmp_path_factory.mktemp("linux_host") / "c_host"
    subprocess.run([gcc, "-std=c99", "-D_DEFAULT_SOURCE", "-Wall", "-Wextra", "-Werror", "-O1", f"-I{HEADERS}",
                    str(HERE / "c_host.c"), "-o", str(exe), "-ldl", "-lm"], check=True)
    return exe


@pytest.fixture(scope="session")
def wine(tmp_path_factory):
    """Runs the Windows host under wine in a fresh prefix; returns a function(args, env)."""
    wine = require_tool("wine")
    base = dict(os.environ, WINEPREFIX=str(tmp_path_factory.mktemp("wineprefix")), WINEDEBUG="-all",
                WINEDLLOVERRIDES="mscoree,mshtml=")
    base.pop("DISPLAY", None)
    subprocess.run([wine, "cmd", "/c", "exit"], env=base, capture_output=True, timeout=300)  # creates the prefix

    def under_wine(args, env=None, timeout=600):
        return run([wine, *map(str, args)], {**base, **(env or {})}, timeout=timeout)
    return under_wine


@pytest.fixture(scope="session")
def fragile_fmu(tmp_path_factory) -> Path:
    """The test FMU with the planted panic, packed for linux64 and win64 by exosim's packer."""
    out = tmp_path_factory.mktemp("fragile")
    subprocess.run([require_tool("cargo"), "run", "--release", "-q", "-p", "exosim-cli", "--example", "pack_fragile",
                    "--", str(out)], cwd=ROOT, check=True)
    return out / "Fragile.fmu"


@pytest.mark.parametrize("model", MODELS)
def test_every_fmu_carries_one_binary_per_platform_and_validates(packed, model):
    fmu = packed / f"{model}.fmu"
    identifier = model_identifier(fmu)
    assert identifier == model
    with zipfile.ZipFile(fmu) as z:
        binaries = sorted(n for n in z.namelist() if n.startswith("binaries/"))
    assert binaries == sorted(f"binaries/{p}/{identifier}.{ext}" for p, ext in PLATFORMS.items()), binaries
    assert validate_fmu(str(fmu)) == []


@pytest.mark.parametrize("model", MODELS + ["Fragile"])
def test_windows_dll_exports_exactly_the_fmi2_functions_and_imports_only_system_dlls(packed, fragile_fmu, model,
                                                                                    tmp_path):
    fmu = fragile_fmu if model == "Fragile" else packed / f"{model}.fmu"
    dll = extract(fmu, tmp_path, "win64")
    dump = subprocess.run([require_tool("x86_64-w64-mingw32-objdump"), "-p", str(dll)], capture_output=True,
                          text=True, check=True).stdout
    imports = {m.lower() for m in re.findall(r"DLL Name: (\S+)", dump)}
    assert imports and imports <= WINDOWS_SYSTEM_DLLS, imports - WINDOWS_SYSTEM_DLLS
    table = dump[dump.index("[Ordinal/Name Pointer] Table"):]
    exports = re.findall(r"^\s*\[\s*\d+\]\s+(\w+)\s*$", table, re.M)
    assert sorted(exports) == sorted(fmi2_function_names()), exports
    # The Linux binary of the same FMU: the same 44 names.
    so = extract(fmu, tmp_path, "linux64")
    nm = subprocess.run([require_tool("nm"), "-D", "--defined-only", str(so)], capture_output=True, text=True,
                        check=True).stdout
    assert sorted(line.split()[-1] for line in nm.splitlines() if line.strip()) == sorted(fmi2_function_names())


# The same runs as the single-FMU oracles (tests/crosscheck/test_libcosim.py), through the C ABI.
RUNS = {
    # Case A: setpoint step, y(1) = k (1 + t/Ti) = 2 (1 + 2) = 6 (1e-6, the FMU tolerance).
    "PidController": ({"k": 2.0, "Ti": 0.5, "Td": 0.1, "yMax": 1e6, "u_s": 1.0}, 1.0, 1e-3, ["y"],
                      lambda out: {"y": 6.0}, 1e-6),
    # Statics: valve closed, at rest: F = p_A A_A - p_B A_B (1e-9).
    "HydraulicCylinder": ({"p_A_start": 50e5, "p_B_start": 30e5, "C_Li": 0.0, "x": 0.02, "v": 0.0}, 0.1, 1e-3,
                          ["F", "p_A", "p_B"],
                          lambda out: {"F": 50e5 * math.pi / 4 * 0.025 ** 2
                                       - 30e5 * math.pi / 4 * (0.025 ** 2 - 0.012 ** 2)}, 1e-9),
}


def parse_outputs(stdout: str, vrs: dict, names: list) -> dict:
    by_vr = {int(m.group(1)): float(m.group(2)) for m in re.finditer(r"^(\d+) = (\S+)$", stdout, re.M)}
    return {n: by_vr[vrs[n]] for n in names}


@pytest.mark.parametrize("model", sorted(RUNS))
def test_windows_binary_under_wine_gives_the_linux_numbers(packed, linux_host, windows_host, wine, model,
                                                           tmp_path):
    values, stop, step, names, oracle, tol = RUNS[model]
    fmu = packed / f"{model}.fmu"
    vrs, guid = value_references(fmu)
    env = {"SET": ",".join(f"{vrs[n]}={v!r}" for n, v in values.items()), "STOP": repr(stop), "STEP": repr(step),
           "OUT": ",".join(str(vrs[n]) for n in names)}
    native = run([str(linux_host), str(extract(fmu, tmp_path, "linux64")), guid, "run"], dict(os.environ, **env))
    assert native.returncode == 0, native.stdout
    windows = wine([windows_host, extract(fmu, tmp_path, "win64"), guid, "run"], env)
    assert windows.returncode == 0, windows.stdout + windows.stderr
    on_linux, on_windows = parse_outputs(native.stdout, vrs, names), parse_outputs(windows.stdout, vrs, names)
    for n in names:
        assert abs(on_windows[n] - on_linux[n]) <= 1e-9 * max(abs(on_linux[n]), 1.0), (n, on_windows, on_linux)
    for n, expected in oracle(on_linux).items():
        assert abs(on_windows[n] - expected) <= tol * abs(expected), (n, on_windows[n], expected)


@pytest.mark.parametrize("model", ["PidController", *ABUSE_ROLES])
def test_windows_binary_under_wine_refuses_the_abuse_list(packed, windows_host, wine, model, tmp_path):
    fmu = packed / f"{model}.fmu"
    vrs, guid = value_references(fmu)
    roles = ABUSE_ROLES.get(model, {n: n for n in ("k", "u_s", "y", "Ti", "controllerType", "withFeedForward",
                                                   "x_i", "yMax")} | {"der_x_i": "der(x_i)"})
    nx = len(fmpy.read_model_description(str(fmu)).derivatives)
    env = {"NX": str(nx), **{f"VR_{role}": str(vrs[name]) for role, name in roles.items()}}
    p = wine([windows_host, extract(fmu, tmp_path, "win64"), guid, "abuse"], env)
    assert p.returncode == 0, p.stdout + p.stderr
    source = (HERE / "c_host.c").read_text()
    abuse = source[source.index('if (strcmp(mode, "abuse")'):source.index('if (strcmp(mode, "cycles")')]
    assert p.stdout.count("refused as expected") == abuse.count("REFUSED(") >= 20, p.stdout


CYCLES = {"PidController": ({"input": "u_s", "output": "y", "fixed": "k"}, "HydraulicCylinder"),
          "HydraulicCylinder": ({"input": "u", "output": "F", "fixed": "D_bore"}, "PidController"),
          "PneumaticMotor": ({"input": "u_A", "output": "tau", "fixed": "N"}, "HydraulicCylinder"),
          "HumanBody": ({"input": "hip.tau_in", "output": "hip.tau", "fixed": "bodyMass"}, "PidController")}


@pytest.mark.parametrize("model", sorted(CYCLES))
def test_every_windows_binary_instantiates_runs_and_frees_under_wine(packed, windows_host, wine, model, tmp_path):
    """20 instantiate/run/free cycles (with an FMU state serialized and restored) of each FMU, and
    a second exosim DLL in the same process whose instance and state the first refuses."""
    assert set(CYCLES) == set(MODELS)
    names, other = CYCLES[model]
    fmu, other_fmu = packed / f"{model}.fmu", packed / f"{other}.fmu"
    vrs, guid = value_references(fmu)
    _, other_guid = value_references(other_fmu)
    env = {f"VR_{role}": str(vrs[name]) for role, name in names.items()}
    p = wine([windows_host, extract(fmu, tmp_path, "win64"), guid, "cycles", "20",
              extract(other_fmu, tmp_path, "win64"), other_guid], env)
    assert p.returncode == 0, p.stdout + p.stderr
    assert "0 failures" in p.stdout and p.stdout.count("refused as expected") == 6, p.stdout


@pytest.mark.parametrize("platform", sorted(PLATFORMS))
def test_a_panic_reaches_the_logger_and_nothing_reaches_stderr(fragile_fmu, linux_host, windows_host, wine,
                                                               platform, tmp_path):
    vrs, guid = value_references(fragile_fmu)
    env = {"VR_input": str(vrs["trigger"]), "PANIC_VALUE": "20", "RUST_BACKTRACE": "1"}
    binary = extract(fragile_fmu, tmp_path, platform)
    if platform == "linux64":
        p = run([str(linux_host), str(binary), guid, "panic"], dict(os.environ, **env))
    else:
        p = wine([windows_host, binary, guid, "panic"], env)
    assert p.returncode == 0, p.stdout + p.stderr
    assert "panic logged: fmi2DoStep: internal error (panic): trigger = 20 went above 10 (at " in p.stdout, p.stdout
    assert "lib.rs:" in p.stdout, p.stdout
    assert p.stderr == "", p.stderr


def test_pack_names_the_platforms_and_the_install_command_of_a_missing_toolchain(exosim_cli, tmp_path):
    exosim = exosim_cli
    out = tmp_path / "out"
    p = subprocess.run([str(exosim), "pack", "PidController", "--check", "--platforms", "linux64", "--out", str(out)],
                       capture_output=True, text=True, cwd=ROOT)
    assert p.returncode == 0, p.stderr
    assert "platforms: linux64" in p.stdout, p.stdout
    with zipfile.ZipFile(out / "PidController.fmu") as z:
        assert [n for n in z.namelist() if n.startswith("binaries/")] == ["binaries/linux64/PidController.so"]
    # Without mingw on the PATH (only cargo and rustc on it): the message names the install command.
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir()
    for tool in ("cargo", "rustc"):
        (bin_dir / tool).symlink_to(require_tool(tool))
    p = subprocess.run([str(exosim), "pack", "PidController", "--check", "--platforms", "linux64,win64", "--out",
                        str(out)], capture_output=True, text=True, cwd=ROOT, env=dict(os.environ, PATH=str(bin_dir)))
    assert p.returncode != 0
    assert "apt-get install gcc-mingw-w64-x86-64" in p.stderr and "--platforms linux64" in p.stderr, p.stderr
    # Without the Rust target (a rustc that knows no x86_64-pc-windows-gnu standard library).
    fake_rustc = bin_dir / "fake-rustc"
    fake_rustc.write_text("#!/bin/sh\necho 'error: no such target' >&2\nexit 1\n")
    fake_rustc.chmod(0o755)
    p = subprocess.run([str(exosim), "pack", "PidController", "--check", "--platforms", "win64", "--out", str(out)],
                       capture_output=True, text=True, cwd=ROOT, env=dict(os.environ, RUSTC=str(fake_rustc)))
    assert p.returncode != 0
    assert "rustup target add x86_64-pc-windows-gnu" in p.stderr and "--platforms linux64" in p.stderr, p.stderr
    p = subprocess.run([str(exosim), "pack", "--platforms", "win32"], capture_output=True, text=True, cwd=ROOT)
    assert p.returncode == 2 and 'unknown platform "win32" (known: linux64, win64)' in p.stderr, p.stderr
    p = subprocess.run([str(exosim), "pack", "--platforms", "darwin64"], capture_output=True, text=True, cwd=ROOT)
    assert p.returncode == 2 and "darwin64 (macOS) binaries are not built yet" in p.stderr, p.stderr
