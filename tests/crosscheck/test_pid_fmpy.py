"""PidController.fmu imported by fmpy: the analytic cases of physics.md 4.4 in Co-Simulation (1e-6 relative) and Model Exchange with CVode (1e-5 relative at
rtol 1e-8, CVode's own tolerance is the limit there)."""
import math
import numpy as np
import pytest
from fmpy import simulate_fmu


PID_A = {"k": 2.0, "Ti": 0.5, "Td": 0.1, "Nd": 10.0, "wd": 0.0, "yMax": 1e6}
CS_REL = 1e-6
ME_REL = 1e-5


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
    """Setpoint piecewise constant on a 1e-2 grid (steps given as repeated times), communication
    steps 1e-4, 1e-3, 1e-2: x_i and x_d agree to 1e-6 (of scale 1) at every grid point."""
    grid = 1e-2
    n = 100
    u = 1.5 * np.sin(2 * np.pi * grid * np.arange(n + 1))
    rows = [(0.0, u[0])]
    for k in range(1, n + 1):
        rows += [(k * grid, u[k - 1]), (k * grid, u[k])]
    signal = np.array(rows, dtype=[("time", float), ("u_s", float)])
    start = {"k": 4.0, "Ti": 0.2, "Td": 0.05, "wd": 0.5, "yMax": 2.0}
    at_grid = {}
    for h in (1e-2, 1e-3, 1e-4):
        r = simulate_fmu(str(pid_fmu), fmi_type="CoSimulation", stop_time=n * grid, step_size=h,
                         output_interval=h, start_values=start, input=signal, output=["x_i", "x_d"])
        assert len(r) == round(n * grid / h) + 1, "fmpy used the communication step h"
        idx = [int(np.argmin(np.abs(r["time"] - k * grid))) for k in range(n + 1)]
        at_grid[h] = r[idx]
    ref = at_grid[1e-2]
    assert np.max(np.abs(ref["x_i"])) > 0.1, "the integrator moved"
    for h in (1e-3, 1e-4):
        for name in ("x_i", "x_d"):
            diff = np.max(np.abs(at_grid[h][name] - ref[name]) / np.maximum(1.0, np.abs(ref[name])))
            assert diff <= CS_REL, f"{name} with h = {h} differs by {diff:.2e}"
