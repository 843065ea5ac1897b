"""PidController.fmu imported by fmpy: validation, binary dependencies, and the analytic cases of
physics.md 4.4 in Co-Simulation (1e-6 relative) and Model Exchange with CVode (1e-5 relative at
rtol 1e-8, CVode's own tolerance is the limit there)."""
import math
import subprocess
import zipfile

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.validation import validate_fmu

from conftest import ROOT, require_tool

PID_A = {"k": 2.0, "Ti": 0.5, "Td": 0.1, "Nd": 10.0, "wd": 0.0, "yMax": 1e6}
CS_REL = 1e-6
ME_REL = 1e-5


def test_fmpy_validates_with_no_problem(pid_fmu):
    assert validate_fmu(str(pid_fmu)) == []


def test_binary_links_only_the_c_runtime(pid_unzipped):
    ldd = require_tool("ldd")
    so = pid_unzipped / "binaries" / "linux64" / "PidController.so"
    out = subprocess.run([ldd, str(so)], capture_output=True, text=True, check=True).stdout
    allowed = ("linux-vdso", "libc.so", "libm.so", "libgcc_s.so", "libpthread.so", "libdl.so", "ld-linux")
    libs = [line.split()[0] for line in out.splitlines() if line.strip()]
    assert libs, out
    for lib in libs:
        assert lib.startswith(allowed) or "ld-linux" in lib, f"unexpected dependency {lib}:\n{out}"
    nm = require_tool("nm")
    symbols = subprocess.run([nm, "-D", "--defined-only", str(so)], capture_output=True, text=True,
                             check=True).stdout.split()
    exported = [s for s in symbols if len(s) > 2 and not s.isupper() and not all(c in "0123456789abcdef" for c in s)]
    assert all(s.startswith("fmi2") for s in exported), [s for s in exported if not s.startswith("fmi2")]
    assert len([s for s in exported if s.startswith("fmi2")]) == 44


def test_model_description_in_fmu_is_the_checked_in_one(pid_fmu):
    with zipfile.ZipFile(pid_fmu) as z:
        inside = z.read("modelDescription.xml").decode()
        names = z.namelist()
    assert inside == (ROOT / "modelDescription" / "PidController.xml").read_text()
    assert "documentation/index.html" in names and "binaries/linux64/PidController.so" in names


def sim(fmu, fmi_type, h, start, output, stop=1.0):
    kw = dict(relative_tolerance=1e-8) if fmi_type == "ModelExchange" else {}
    return simulate_fmu(str(fmu), fmi_type=fmi_type, start_time=0.0, stop_time=stop, step_size=h,
                        output_interval=h if fmi_type == "CoSimulation" else 1e-3,
                        start_values=start, output=output, **kw)


def at(result, name, t):
    i = int(np.argmin(np.abs(result["time"] - t)))
    assert abs(result["time"][i] - t) < 1e-9, f"no sample at t = {t}"
    return result[name][i]


def rel_close(actual, expected, rel, what):
    assert abs(actual - expected) <= rel * max(abs(expected), 1e-12), \
        f"{what}: {actual} vs {expected} ({abs(actual - expected) / abs(expected):.2e} relative)"


CASES = [("CoSimulation", h, CS_REL) for h in (1e-4, 1e-3, 1e-2)] + [("ModelExchange", 1e-3, ME_REL)]


@pytest.mark.parametrize("fmi_type,h,rel", CASES)
def test_case_a_setpoint_step(pid_fmu, fmi_type, h, rel):
    r = sim(pid_fmu, fmi_type, h, {**PID_A, "u_s": 1.0}, ["y"])
    for t in (0.0, 0.3, 1.0):
        rel_close(at(r, "y", t), 2.0 * (1.0 + 2.0 * t), rel, f"y({t})")


@pytest.mark.parametrize("fmi_type,h,rel", CASES)
def test_case_b_derivative_kick(pid_fmu, fmi_type, h, rel):
    r = sim(pid_fmu, fmi_type, h, {**PID_A, "u_m": 1.0}, ["y"])
    rel_close(at(r, "y", 0.0), -22.0, rel, "y(0+)")
    for t in (0.01, 0.05, 0.5):
        rel_close(at(r, "y", t), 2.0 * (-1.0 - 2.0 * t - 10.0 * math.exp(-100.0 * t)), rel, f"y({t})")


@pytest.mark.parametrize("fmi_type,h,rel", CASES)
def test_case_c_saturated_pi_anti_windup(pid_fmu, fmi_type, h, rel):
    start = {"controllerType": 2, "k": 2.0, "Ti": 0.5, "Ni": 0.9, "yMax": 1.0, "u_s": 1.0}
    r = sim(pid_fmu, fmi_type, h, start, ["y", "x_i", "y_unlimited"], stop=3.0)
    assert np.all(r["y"] == 1.0)
    for t in (0.1, 0.45, 2.0):
        rel_close(at(r, "x_i", t), 0.4 * (1.0 - math.exp(-t / 0.45)), rel, f"x_i({t})")
    rel_close(at(r, "x_i", 0.45), 0.25285, 2e-5, "x_i(Ni*Ti) oracle")


@pytest.mark.parametrize("fmi_type", ["CoSimulation", "ModelExchange"])
def test_case_d_limiter(pid_fmu, fmi_type):
    t = np.linspace(0.0, 1.0, 101)
    signal = np.array(list(zip(t, 3.0 * np.sin(2 * np.pi * t))), dtype=[("time", float), ("u_s", float)])
    kw = dict(relative_tolerance=1e-8) if fmi_type == "ModelExchange" else {}
    r = simulate_fmu(str(pid_fmu), fmi_type=fmi_type, stop_time=1.0, step_size=1e-3, output_interval=1e-3,
                     start_values={"k": 5.0, "yMax": 0.7}, input=signal, output=["y", "y_unlimited"], **kw)
    assert r["y"].max() <= 0.7 and r["y"].min() >= -0.7
    assert r["y_unlimited"].max() > 0.7 and r["y_unlimited"].min() < -0.7, "the limiter was exercised"


def test_cs_is_independent_of_the_communication_step(pid_fmu):
    """Inputs piecewise constant on a 1e-2 grid: steps 1e-4, 1e-3, 1e-2 agree to 1e-6 (of scale 1)."""
    grid = np.arange(0.0, 1.0 + 1e-12, 1e-2)
    u = 1.5 * np.sin(2 * np.pi * grid)
    signal = np.array(list(zip(grid, u)), dtype=[("time", float), ("u_s", float)])
    start = {"k": 4.0, "Ti": 0.2, "Td": 0.05, "wd": 0.5, "yMax": 2.0}
    results = {}
    for h in (1e-2, 1e-3, 1e-4):
        # Discrete-looking input: fmpy interpolates continuous inputs, so feed a step-held copy.
        held = np.array([(t, u[min(int(round(t / 1e-2 - 0.5 + 1e-9)), len(u) - 1)]) for t in np.arange(0, 1.0, h)],
                        dtype=[("time", float), ("u_s", float)])
        r = simulate_fmu(str(pid_fmu), fmi_type="CoSimulation", stop_time=1.0, step_size=h, output_interval=1e-2,
                         start_values=start, input=held if h < 1e-2 else signal, output=["x_i", "x_d"])
        results[h] = r
    ref = results[1e-2]
    for h in (1e-3, 1e-4):
        for name in ("x_i", "x_d"):
            n = min(len(ref), len(results[h]))
            diff = np.max(np.abs(results[h][name][:n] - ref[name][:n]) / np.maximum(1.0, np.abs(ref[name][:n])))
            assert diff <= CS_REL, f"{name} with h = {h} differs by {diff:.2e}"
