"""PneumaticMotor.fmu under fmpy: Co-Simulation with communication steps 1e-4, 1e-3 and 1e-2 s
against the Model Exchange FMU integrated by fmpy's CVode at rtol 1e-10, with inputs piecewise
constant on a 1e-2 s grid (valve voltage steps on both ports, output-shaft speed steps): the
output torque within 1e-4 of its peak, no NaN, no failed step. Two valve variants: the default
first-order response, and the second-order response (5 Hz, damping ratio 0.8, so it overshoots by
1.5 %) with a 1 V hysteresis band (its play state has a 1 ms time constant). Validation with fmpy
(`[]`) is in test_fmus.py, for every FMU."""
import numpy as np
import pytest
from fmpy import simulate_fmu

GRID = 1e-2
N = 30
U_A = [8.0, 3.0, 9.5, 0.0, 6.0, 9.0, 1.0, 7.0, 5.0, 2.0]
U_B = [0.0, 4.0, 0.0, 8.0, 6.0, 0.0, 9.0, 2.0, 5.0, 9.5]
W = [0.0, 2.0, -1.0, 3.0, -2.0, 0.0, 1.0, -3.0, 2.0, 0.5]
START = {"p_A_start": 3e5, "p_B_start": 1e5}
VARIANTS = {
    "first-order": {},
    "second-order-hysteresis": {"valveOrder": 2, "f_valve": 5.0, "zeta_valve": 0.8, "hysteresis": 1.0},
}
OUT = ["tau", "p_A", "p_B", "omega_m", "phi"]


def step_signal():
    """Inputs as steps: each grid time appears twice (value before, value after)."""
    rows = [(0.0, U_A[0], U_B[0], 0.0, W[0])]
    for k in range(1, N + 1):
        t = k * GRID
        j, i = (k - 1) % 10, k % 10
        rows.append((t, U_A[j], U_B[j], 0.0, W[j]))
        rows.append((t, U_A[i], U_B[i], 0.0, W[i]))
    # theta_out stays 0: with k_correction = 0 it only sets the initial twist.
    names = ["time", "u_A", "u_B", "theta_out", "omega_out"]
    return np.array(rows, dtype=[(n, float) for n in names])


def at_grid(result, name):
    """`name` at each grid time, as reached from the interval before (first sample at that time)."""
    out = []
    for k in range(1, N + 1):
        idx = np.nonzero(np.abs(result["time"] - k * GRID) < 1e-9)[0]
        assert len(idx), f"no sample at t = {k * GRID}"
        out.append(result[name][idx[0]])
    return np.array(out)


@pytest.fixture(scope="module", params=list(VARIANTS))
def variant(request):
    return request.param


@pytest.fixture(scope="module")
def reference(packed, variant):
    r = simulate_fmu(str(packed / "PneumaticMotor.fmu"), fmi_type="ModelExchange", stop_time=N * GRID,
                     relative_tolerance=1e-10, output_interval=1e-3, start_values={**START, **VARIANTS[variant]},
                     input=step_signal(), output=OUT)
    tau = at_grid(r, "tau")
    assert np.all(np.isfinite(tau))
    return tau


@pytest.mark.parametrize("h", [1e-4, 1e-3, 1e-2])
def test_cs_matches_me_cvode(packed, variant, reference, h):
    r = simulate_fmu(str(packed / "PneumaticMotor.fmu"), fmi_type="CoSimulation", stop_time=N * GRID,
                     step_size=h, output_interval=h, start_values={**START, **VARIANTS[variant]},
                     input=step_signal(), output=OUT)
    assert len(r) == round(N * GRID / h) + 1, "fmpy used the communication step h"
    for name in OUT:
        assert np.all(np.isfinite(r[name])), name
    tau = at_grid(r, "tau")
    peak = np.max(np.abs(reference))
    err = np.max(np.abs(tau - reference)) / peak
    print(f"{variant}, h = {h}: max |tau_CS - tau_ME| = {err:.2e} of the peak torque {peak:.2f} N.m")
    assert err <= 1e-4, f"{variant}, h = {h}: max |tau_CS - tau_ME| = {err:.2e} of the peak torque {peak:.1f} N.m"
