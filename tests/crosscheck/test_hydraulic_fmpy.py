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
    print(f"h = {h}: max |F_CS - F_ME| = {err:.2e} of the peak force {peak:.1f} N")
    assert err <= 1e-4, f"h = {h}: max |F_CS - F_ME| = {err:.2e} of the peak force {peak:.1f} N"


def test_valve_ramp_as_value_and_slope_matches_model_exchange_with_the_continuous_ramp(packed):
    """Input derivatives through fmpy (issue 11): the valve ramp u = 2 t handed to the CS FMU as
    (u, du/dt) at each 1e-2 s communication point agrees with the ME FMU under CVode (rtol 1e-10)
    fed the continuous ramp (set at every right-hand-side evaluation) within 1e-6 of the peak
    force; held inputs (u only) are visibly worse.
    fmpy validates the FMU (canInterpolateInputs, maxOutputDerivativeOrder) with no problem."""
    from fmpy import read_model_description
    from fmpy.fmi2 import FMU2Model, FMU2Slave
    from fmpy.sundials import CVodeSolver
    from fmpy.validation import validate_fmu
    from conftest import value_references
    import shutil
    import tempfile
    import zipfile

    fmu = packed / "HydraulicCylinder.fmu"
    assert validate_fmu(str(fmu)) == []
    n, slope = 40, 2.0
    vrs, guid = value_references(fmu)
    unzipped = tempfile.mkdtemp()
    with zipfile.ZipFile(fmu) as z:
        z.extractall(unzipped)
    md = read_model_description(str(fmu))

    # The ME FMU under fmpy's CVode (rtol 1e-10) with the ramp set at every right-hand-side
    # evaluation (fmpy's simulate_fmu holds inputs over each output interval, as its CVode
    # callback sets only the time).
    class NoInput:
        def apply(self, *args, **kwargs):
            pass

    me = FMU2Model(guid=guid, unzipDirectory=unzipped, modelIdentifier="HydraulicCylinder", instanceName="me")
    me.instantiate()
    me.setupExperiment(startTime=0.0)
    me.enterInitializationMode()
    me.setReal([vrs["x"], vrs["u"]], [0.025, 0.0])
    me.exitInitializationMode()
    assert not me.newDiscreteStates()[0]
    me.enterContinuousTimeMode()

    def at(t):
        me.setTime(t)
        me.setReal([vrs["u"]], [slope * t])

    solver = CVodeSolver(nx=md.numberOfContinuousStates, nz=md.numberOfEventIndicators,
                         get_x=me.getContinuousStates, set_x=me.setContinuousStates, get_dx=me.getDerivatives,
                         get_z=me.getEventIndicators, get_nominals=me.getNominalsOfContinuousStates,
                         set_time=at, input=NoInput(), startTime=0.0, maxStep=GRID, relativeTolerance=1e-10,
                         maxNumSteps=100000)
    reference, t = [], 0.0
    for k in range(1, n + 1):
        _, _, t = solver.step(t, k * GRID)
        assert abs(t - k * GRID) < 1e-12, t
        at(t)
        reference.append(me.getReal([vrs["F"]])[0])
    reference = np.array(reference)
    me.terminate()
    me.freeInstance()
    peak = np.abs(reference).max()

    try:
        def run(with_slope):
            s = FMU2Slave(guid=guid, unzipDirectory=unzipped, modelIdentifier="HydraulicCylinder",
                          instanceName="ramp")
            s.instantiate()
            s.setupExperiment(startTime=0.0)
            s.enterInitializationMode()
            s.setReal([vrs["x"]], [0.025])
            s.exitInitializationMode()
            out = []
            for k in range(n):
                t = k * GRID
                s.setReal([vrs["u"]], [slope * t])
                if with_slope:
                    s.setRealInputDerivatives([vrs["u"]], [1], [slope])
                s.doStep(t, GRID)
                out.append(s.getReal([vrs["F"]])[0])
            s.terminate()
            s.freeInstance()
            return np.array(out)

        ramped = np.abs(run(True) - reference).max() / peak
        held = np.abs(run(False) - reference).max() / peak
    finally:
        shutil.rmtree(unzipped, ignore_errors=True)
    print(f"peak force {peak:.1f} N; error of the peak against ME CVode: (u, du/dt) {ramped:.2e}, held u {held:.2e}")
    assert ramped <= 1e-6, ramped
    assert held > 1e3 * ramped, (held, ramped)
