"""HydraulicCylinder.fmu under fmpy: Co-Simulation with communication steps 1e-5, 1e-3 and 1e-2 s
against the Model Exchange FMU integrated by fmpy's CVode at rtol 1e-10, with inputs piecewise
constant on a 1e-2 s grid (valve steps, velocity steps): F within 1e-4 of the peak force, no NaN,
no failed step."""
import numpy as np
import pytest
from fmpy import simulate_fmu

GRID = 1e-2
N = 30
U = [0.3, -0.5, 0.8, 0.0, -0.2, 0.6, -0.9, 0.4, 0.1, -0.3]
V = [0.0, 0.02, -0.01, 0.03, -0.02, 0.0, 0.01, -0.03, 0.02, 0.0]
START = {"x": 0.025, "p_A_start": 20e5, "p_B_start": 30e5}


def step_signal():
    """Inputs as steps: each grid time appears twice (value before, value after)."""
    rows = [(0.0, U[0], V[0])]
    for k in range(1, N + 1):
        t = k * GRID
        rows.append((t, U[(k - 1) % 10], V[(k - 1) % 10]))
        rows.append((t, U[k % 10], V[k % 10]))
    return np.array(rows, dtype=[("time", float), ("u", float), ("v", float)])


def force_at_grid(result):
    """F at each grid time, as reached from the interval before (first sample at that time)."""
    out = []
    for k in range(1, N + 1):
        idx = np.nonzero(np.abs(result["time"] - k * GRID) < 1e-9)[0]
        assert len(idx), f"no sample at t = {k * GRID}"
        out.append(result["F"][idx[0]])
    return np.array(out)


@pytest.fixture(scope="module")
def reference(packed):
    r = simulate_fmu(str(packed / "HydraulicCylinder.fmu"), fmi_type="ModelExchange", stop_time=N * GRID,
                     relative_tolerance=1e-10, output_interval=1e-3, start_values=START, input=step_signal(),
                     output=["F", "p_A", "p_B"])
    f = force_at_grid(r)
    assert np.all(np.isfinite(f))
    return f


@pytest.mark.parametrize("h", [1e-5, 1e-3, 1e-2])
def test_cs_matches_me_cvode(packed, reference, h):
    r = simulate_fmu(str(packed / "HydraulicCylinder.fmu"), fmi_type="CoSimulation", stop_time=N * GRID,
                     step_size=h, output_interval=h, start_values=START, input=step_signal(),
                     output=["F", "p_A", "p_B"])
    assert len(r) == round(N * GRID / h) + 1, "fmpy used the communication step h"
    assert np.all(np.isfinite(r["F"])) and np.all(np.isfinite(r["p_A"]))
    f = force_at_grid(r)
    peak = np.max(np.abs(reference))
    err = np.max(np.abs(f - reference)) / peak
    assert err <= 1e-4, f"h = {h}: max |F_CS - F_ME| = {err:.2e} of the peak force {peak:.1f} N"
