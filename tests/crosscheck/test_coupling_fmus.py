"""The foreign C FMUs for the master's coupling tests (tests/fmus/Mass, Spring, Step, Lag) under
fmpy: valid model descriptions, and every co-simulation step exact against a closed-form oracle
(with inputs held, and with order-1 input derivatives), before exosim's master is tested on them."""
import math
import shutil
from ctypes import byref

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import (FMU2Slave, defaultCallbacks, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE,
                       fmi2LastSuccessfulTime)
from fmpy.logging import addLoggerProxy
from fmpy.validation import validate_fmu

from conftest import value_references

M, C, K, T = 20.0, 2000.0, 2e7, 0.05
A = C / M  # 1/s: the Mass's velocity decays with e^{-A t}

FIXTURES = ["mass_fmu", "spring_fmu", "step_fmu", "lag_fmu"]


def assert_close(actual, expected, rel, abs_=0.0):
    actual, expected = np.asarray(actual), np.asarray(expected)
    err = np.abs(actual - expected)
    bound = rel * np.abs(expected) + abs_
    assert np.all(err <= bound), f"max error {err.max():.3e} (worst relative {np.max(err / np.maximum(bound, 1e-300)):.3g} of the bound)"


@pytest.mark.parametrize("fixture", FIXTURES)
def test_coupling_fmus_pass_fmpy_validation(request, fixture):
    assert validate_fmu(str(request.getfixturevalue(fixture))) == []


def test_model_structures(mass_fmu, spring_fmu, step_fmu, lag_fmu):
    """The outputs are states (or a source): no output depends on an input."""
    for fmu in (mass_fmu, spring_fmu, step_fmu, lag_fmu):
        md = read_model_description(str(fmu))
        for out in md.outputs:
            assert out.dependencies is not None
            assert all(v.causality != "input" for v in out.dependencies), (fmu.name, out.variable.name)
        assert md.defaultExperiment is not None and md.defaultExperiment.stopTime is not None
        if fmu.name == "Step.fmu":
            assert md.modelExchange is None and not md.coSimulation.canInterpolateInputs
        else:
            assert md.modelExchange is not None and md.coSimulation.canInterpolateInputs
        assert md.coSimulation.canGetAndSetFMUstate and md.coSimulation.canHandleVariableCommunicationStepSize
    deps = {u.variable.name: sorted(v.name for v in u.dependencies) for u in read_model_description(str(mass_fmu)).derivatives}
    assert deps == {"der(x)": ["v"], "der(v)": ["F", "v"]}
    deps = {u.variable.name: sorted(v.name for v in u.dependencies) for u in read_model_description(str(spring_fmu)).derivatives}
    assert deps == {"der(F)": ["v"]}


# ---- Mass ----

def test_mass_cs_free_decay_is_exact(mass_fmu):
    r = simulate_fmu(str(mass_fmu), fmi_type="CoSimulation", stop_time=0.2, output_interval=1e-3)
    t = r["time"]
    assert len(t) == 201 and t[-1] == pytest.approx(0.2)
    assert_close(r["v"], 0.1 * np.exp(-A * t), rel=1e-12)
    assert_close(r["x"], 0.1 / A * -np.expm1(-A * t), rel=1e-12)


def test_mass_cs_is_exact_for_any_step(mass_fmu):
    # one step of 0.2 s gives the same as 200 steps of 1 ms
    r = simulate_fmu(str(mass_fmu), fmi_type="CoSimulation", stop_time=0.2, output_interval=0.2,
                     start_values={"F": 50.0})
    v_inf = 50.0 / C
    t = 0.2
    assert r["v"][-1] == pytest.approx(v_inf + (0.1 - v_inf) * math.exp(-A * t), rel=1e-12)
    assert r["x"][-1] == pytest.approx(v_inf * t + (0.1 - v_inf) * -math.expm1(-A * t) / A, rel=1e-12)


def test_mass_cs_without_damping_is_the_limit(mass_fmu):
    r = simulate_fmu(str(mass_fmu), fmi_type="CoSimulation", stop_time=1.0, output_interval=0.1,
                     start_values={"c": 0.0, "F": 2.0})
    t = r["time"]
    assert_close(r["v"], 0.1 + 2.0 * t / M, rel=1e-13)
    assert_close(r["x"], 0.1 * t + 2.0 * t ** 2 / (2 * M), rel=1e-13)


def test_mass_cs_force_ramp_from_input_derivatives(mass_fmu, tmp_path):
    # F(t) = s t, set with dF/dt = s before each step: particular solution v_p = a0 + b t with
    # b = s/c, a0 = -s m/c^2
    s, stop = 1000.0, 0.2
    t, r = ramp_run(mass_fmu, tmp_path, "F", s, stop, 0.01, ("x", "v"))
    b, a0 = s / C, -s * M / C ** 2
    assert_close(r["v"], a0 + b * t + (0.1 - a0) * np.exp(-A * t), rel=1e-12, abs_=1e-15)
    assert_close(r["x"], a0 * t + b * t ** 2 / 2 + (0.1 - a0) * -np.expm1(-A * t) / A, rel=1e-12, abs_=1e-15)
    # without the derivatives the force is held over each step: not exact for the ramp
    _, held = ramp_run(mass_fmu, tmp_path, "F", s, stop, 0.01, ("v",), derivatives=False)
    assert abs(held["v"][-1] - r["v"][-1]) > 1e-4


def test_mass_me_under_cvode(mass_fmu):
    r = simulate_fmu(str(mass_fmu), fmi_type="ModelExchange", solver="CVode", stop_time=0.2,
                     relative_tolerance=1e-8, output=["x", "v", "der(v)"])
    t = r["time"]
    assert t[-1] == pytest.approx(0.2)
    # CVode's error at relative_tolerance 1e-8 is 1.02e-7 here (1e-6 of v0, early in the decay)
    assert np.max(np.abs(r["v"] - 0.1 * np.exp(-A * t))) <= 2e-6 * 0.1
    assert np.max(np.abs(r["x"] - 0.1 / A * -np.expm1(-A * t))) <= 2e-6 * 0.1 / A
    assert_close(r["der(v)"], -C * r["v"] / M, rel=1e-15)


# ---- Spring ----

def test_spring_cs_constant_velocity(spring_fmu):
    r = simulate_fmu(str(spring_fmu), fmi_type="CoSimulation", stop_time=1e-3, output_interval=1e-4,
                     start_values={"v": 1e-3})
    t = r["time"]
    assert len(t) == 11
    assert r["F"][-1] == pytest.approx(-20.0, rel=1e-12)
    assert_close(r["F"], -K * 1e-3 * t, rel=1e-12)


def test_spring_cs_velocity_ramp_from_input_derivatives(spring_fmu, tmp_path):
    # v(t) = 2 t: F = -k t^2, at 1 ms again -20 N; one step of 1 ms or ten give it exactly
    for h in (1e-3, 1e-4):
        t, r = ramp_run(spring_fmu, tmp_path, "v", 2.0, 1e-3, h, ("F",))
        assert_close(r["F"], -K * t ** 2, rel=1e-12)
        assert r["F"][-1] == pytest.approx(-20.0, rel=1e-12)


def test_spring_parameters_and_me(spring_fmu):
    r = simulate_fmu(str(spring_fmu), fmi_type="ModelExchange", solver="CVode", stop_time=1e-3,
                     relative_tolerance=1e-8, start_values={"v": -1e-3, "F0": 5.0, "k": 1e7},
                     output=["F", "der(F)"])
    assert r["F"][0] == 5.0
    assert r["F"][-1] == pytest.approx(5.0 + 1e7 * 1e-6, rel=1e-9)
    assert np.all(r["der(F)"] == 1e4)


# ---- Step ----

def test_step_jumps_at_t_step(step_fmu):
    r = simulate_fmu(str(step_fmu), fmi_type="CoSimulation", stop_time=1.0, output_interval=0.01)
    t, y = r["time"], r["y"]
    assert len(t) == 101
    assert np.all(y[t < 0.5 - 1e-9] == 0.0) and np.all(y[t >= 0.5 - 1e-9] == 1.0)
    i = np.flatnonzero(np.diff(y))
    assert len(i) == 1 and t[i[0] + 1] == pytest.approx(0.5) and t[i[0]] == pytest.approx(0.49)


def test_step_parameters_and_coarse_steps(step_fmu):
    # after a step from t to t + h the output is the value at t + h
    r = simulate_fmu(str(step_fmu), fmi_type="CoSimulation", stop_time=0.9, output_interval=0.3,
                     start_values={"y0": -1.0, "y1": 3.0, "t_step": 0.25})
    assert list(r["y"]) == [-1.0, 3.0, 3.0, 3.0]  # t = 0, 0.3, 0.6, 0.9
    r = simulate_fmu(str(step_fmu), fmi_type="CoSimulation", stop_time=1.0, output_interval=0.1,
                     start_values={"t_step": 0.0})
    assert np.all(r["y"] == 1.0)


# ---- Lag ----

def test_lag_cs_unit_step_is_exact(lag_fmu):
    r = simulate_fmu(str(lag_fmu), fmi_type="CoSimulation", stop_time=0.5, output_interval=1e-3,
                     start_values={"u": 1.0})
    t = r["time"]
    assert len(t) == 501
    assert_close(r["x"], -np.expm1(-t / T), rel=1e-12)


def test_lag_cs_ramp_from_input_derivatives(lag_fmu, tmp_path):
    # u(t) = s t, x(0) = 0: x = s (t - T) + s T e^{-t/T} (particular solution u - s T)
    s, stop = 4.0, 0.5
    for h in (0.5, 0.01):
        t, r = ramp_run(lag_fmu, tmp_path, "u", s, stop, h, ("x",))
        assert_close(r["x"], s * (t - T) + s * T * np.exp(-t / T), rel=1e-12, abs_=1e-14)


def test_lag_me_unit_step_under_cvode(lag_fmu):
    r = simulate_fmu(str(lag_fmu), fmi_type="ModelExchange", solver="CVode", stop_time=0.5,
                     relative_tolerance=1e-8, start_values={"u": 1.0}, output=["x", "der(x)"])
    t = r["time"]
    assert t[-1] == pytest.approx(0.5)
    assert np.max(np.abs(r["x"] - -np.expm1(-t / T))) <= 1e-5
    assert_close(r["der(x)"], (1 - r["x"]) / T, rel=1e-15)


# ---- fmpy's low-level API: GUID check, input derivatives for one step, FMU state ----

class Slave:
    """A CS instance on fmpy's low-level API, with the host logger's (formatted) messages."""

    def __init__(self, fmu, tmp_path, guid=None):
        self.vrs, md_guid = value_references(fmu)
        self.messages = []

        def log(env, name, status, category, message):
            self.messages.append((status, message.decode()))

        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = fmi2CallbackLoggerTYPE(log)
        self.callbacks.allocateMemory = defaultCallbacks.allocateMemory
        self.callbacks.freeMemory = defaultCallbacks.freeMemory
        addLoggerProxy(byref(self.callbacks))
        self.unzipped = extract(str(fmu), str(tmp_path / fmu.stem))
        self.fmu = FMU2Slave(guid=guid or md_guid, unzipDirectory=self.unzipped, modelIdentifier=fmu.stem,
                             instanceName="i")

    def instantiate(self):
        self.fmu.instantiate(callbacks=self.callbacks)

    def init(self, **values):
        self.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        self.set(**values)
        self.fmu.exitInitializationMode()

    def set(self, **values):
        for name, v in values.items():
            self.fmu.setReal([self.vrs[name]], [v])

    def get(self, *names):
        return self.fmu.getReal([self.vrs[n] for n in names])

    def der(self, name, value):
        self.fmu.setRealInputDerivatives([self.vrs[name]], [1], [value])

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()
        shutil.rmtree(self.unzipped, ignore_errors=True)


def ramp_run(fmu, tmp_path, name, slope, stop, h, outputs, derivatives=True):
    """Co-simulates fmu alone from 0 to stop in steps of h with the input name(t) = slope*t: before
    each step the input's value and (if derivatives) its first derivative slope. fmpy's own loop
    cannot do it: simulate_fmu(set_input_derivatives=True) fails in fmpy 0.3.32 (it copies the
    derivatives into a buffer of 9)."""
    sim = Slave(fmu, tmp_path)
    sim.init()
    n = round(stop / h)
    t = np.array([i * h for i in range(n + 1)])
    rows = [sim.get(*outputs)]
    for i in range(n):
        sim.set(**{name: slope * t[i]})
        if derivatives:
            sim.der(name, slope)
        sim.fmu.doStep(t[i], h)
        rows.append(sim.get(*outputs))
    sim.close()
    return t, {o: np.array([row[k] for row in rows]) for k, o in enumerate(outputs)}


@pytest.mark.parametrize("fixture", FIXTURES)
def test_wrong_guid_is_refused(request, fixture, tmp_path):
    fmu = request.getfixturevalue(fixture)
    s = Slave(fmu, tmp_path, guid="{00000000-0000-0000-0000-000000000000}")
    with pytest.raises(Exception):
        s.instantiate()
    assert len(s.messages) == 1 and s.messages[0][0] == 3
    assert s.messages[0][1].startswith("fmi2Instantiate: wrong GUID {00000000-0000-0000-0000-000000000000}, expected {")
    shutil.rmtree(s.unzipped, ignore_errors=True)


def test_input_derivatives_hold_for_one_step(lag_fmu, tmp_path):
    s = Slave(lag_fmu, tmp_path)
    s.init()
    h = 0.01
    s.der("u", 1.0)  # u = 0 + 1*t over [0, h], then u is held at 0 again
    s.fmu.doStep(0.0, h)
    (x1,) = s.get("x")
    assert x1 == pytest.approx(h - T + T * math.exp(-h / T), rel=1e-13)
    s.fmu.doStep(h, h)
    assert s.get("x")[0] == pytest.approx(x1 * math.exp(-h / T), rel=1e-13)
    with pytest.raises(Exception):
        s.fmu.setRealInputDerivatives([s.vrs["u"]], [2], [1.0])
    with pytest.raises(Exception):
        s.fmu.setRealInputDerivatives([s.vrs["x"]], [1], [1.0])
    assert [m for _, m in s.messages] == [
        "fmi2SetRealInputDerivatives: order 2 of value reference 2 is not supported (only 1)",
        "fmi2SetRealInputDerivatives: value reference 0 is not an input"]
    s.close()


@pytest.mark.parametrize("fixture,inputs,outputs,h", [
    ("mass_fmu", {"F": 30.0}, ("x", "v"), 0.05),
    ("spring_fmu", {"v": 1e-3, "x": 1.0}, ("F",), 1e-4),
    ("lag_fmu", {"u": 1.0}, ("x",), 0.05),
    ("step_fmu", {}, ("y",), 0.3),
])
def test_fmu_state_rolls_back(request, fixture, inputs, outputs, h, tmp_path):
    s = Slave(request.getfixturevalue(fixture), tmp_path)
    s.init(**inputs)
    s.fmu.doStep(0.0, h)
    before = s.get(*outputs)
    state = s.fmu.getFMUstate()
    s.fmu.doStep(h, h)
    after = s.get(*outputs)
    assert after != before
    s.fmu.setFMUstate(state)
    assert s.get(*outputs) == before
    assert s.fmu.getRealStatus(fmi2LastSuccessfulTime) == h
    s.fmu.doStep(h, h)
    assert s.get(*outputs) == after
    s.fmu.freeFMUstate(state)
    s.close()


def test_cubic_inputs_and_output_derivatives_of_the_spring_and_the_mass(spring_fmu, mass_fmu, tmp_path):
    """Input derivatives of orders 1 to 3 and first output derivatives (what the master's
    iterative scheme uses for its Hermite coupling), against the closed forms: the Spring's
    F(h) = F - k (v h + v1 h^2/2 + v2 h^3/6 + v3 h^4/24) and der(F) = -k v(h); the Mass under a
    cubic force with c = 0, where v and x are the polynomial's integrals (1e-12 relative)."""
    k, h, v, (v1, v2, v3) = 2e7, 1e-3, 0.3, (2.0, -50.0, 4e4)
    s = Slave(spring_fmu, tmp_path)
    s.init(v=v)
    s.fmu.setRealInputDerivatives([s.vrs["v"]] * 3, [1, 2, 3], [v1, v2, v3])
    s.fmu.doStep(0.0, h)
    expected = -k * (v * h + v1 * h ** 2 / 2 + v2 * h ** 3 / 6 + v3 * h ** 4 / 24)
    assert s.get("F")[0] == pytest.approx(expected, rel=1e-12)
    v_end = v + v1 * h + v2 * h ** 2 / 2 + v3 * h ** 3 / 6
    assert s.fmu.getRealOutputDerivatives([s.vrs["F"]], [1]) == pytest.approx([-k * v_end], rel=1e-12)
    with pytest.raises(Exception):
        s.fmu.setRealInputDerivatives([s.vrs["v"]], [4], [1.0])
    with pytest.raises(Exception):
        s.fmu.getRealOutputDerivatives([s.vrs["F"]], [2])
    assert [m for _, m in s.messages] == [
        "fmi2SetRealInputDerivatives: order 4 of value reference 3 is not supported (1 to 3)",
        "fmi2GetRealOutputDerivatives: order 2 of value reference 0 is not supported (only 1)"]
    s.close()

    m, F, (f1, f2, f3) = 20.0, 30.0, (1e3, -2e5, 3e7)
    s = Slave(mass_fmu, tmp_path)
    s.init(c=0.0, v0=0.1, F=F)
    s.fmu.setRealInputDerivatives([s.vrs["F"]] * 3, [1, 2, 3], [f1, f2, f3])
    s.fmu.doStep(0.0, h)
    x, vm = s.get("x", "v")
    assert vm == pytest.approx(0.1 + (F * h + f1 * h ** 2 / 2 + f2 * h ** 3 / 6 + f3 * h ** 4 / 24) / m, rel=1e-12)
    assert x == pytest.approx(0.1 * h + (F * h ** 2 / 2 + f1 * h ** 3 / 6 + f2 * h ** 4 / 24 + f3 * h ** 5 / 120) / m,
                              rel=1e-12)
    f_end = F + f1 * h + f2 * h ** 2 / 2 + f3 * h ** 3 / 6
    assert s.fmu.getRealOutputDerivatives([s.vrs["v"], s.vrs["x"]], [1, 1]) == pytest.approx([f_end / m, vm],
                                                                                             rel=1e-12)
    s.close()
