"""Seed 004, the trunk-support exoskeleton (systems/trunk_support.ssd, packed by `exosim pack` into
dist/trunk_support.ssp): the seed's numbers from `exosim demo`, and the same system run by two
independent masters - an fmpy-scripted Gauss-Seidel loop (fmpy.fmi2.FMU2Slave) and libcosim
(Jacobi) - plus the controller swap to the pythonfmu PI.

Signals are compared on every communication point, as max |a - b| relative to the signal's range
(max - min over the run)."""
import csv
import re
import subprocess
import zipfile
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from conftest import require_module

NS = 1_000_000_000
H = 1e-3
STOP = 8.0
SSD_NS = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
          "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
          "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues"}
COMPARED = ["body.hip.tau", "body.hip.tau_act", "body.hip.tau_muscle", "pidL.y", "pidR.y",
            "motorL.tau", "motorR.tau", "motorL.tau_FB", "motorL.p_A"]


def exosim(cli, *args, rc=0):
    p = subprocess.run([str(cli), *map(str, args)], capture_output=True, text=True, timeout=300)
    assert p.returncode == rc, f"exosim {' '.join(map(str, args))}: exit {p.returncode}\n{p.stdout}\n{p.stderr}"
    return p


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    data = np.array([[float(x) for x in r] for r in rows[1:]])
    return {n: data[:, i] for i, n in enumerate(rows[0])}


def rel_diff(a, b):
    """max |a - b| / range(b)."""
    rng = float(np.ptp(b))
    return float(np.max(np.abs(np.asarray(a) - np.asarray(b)))) / max(rng, 1e-300)


@pytest.fixture(scope="module")
def system(packed) -> Path:
    ssp = packed / "trunk_support.ssp"
    assert ssp.is_file(), "exosim pack did not write dist/trunk_support.ssp"
    return ssp


@pytest.fixture(scope="module")
def demo(exosim_cli, system, tmp_path_factory):
    out = tmp_path_factory.mktemp("demo")
    p = exosim(exosim_cli, "demo", "--system", system, "--out", out)
    assert (out / "trunk_support.png").stat().st_size > 10_000
    return read_csv(out / "trunk_support.csv"), p.stdout


def run_exosim(cli, ssp, tmp_path, name, *extra):
    out = tmp_path / f"{name}.csv"
    p = exosim(cli, "run", ssp, "--vars", ",".join(COMPARED + ["pidL.u_s", "pidL.u_m", "pidR.u_s", "pidR.u_m"]),
               "--output", out, *extra)
    e = read_csv(out)
    assert len(e["time"]) == int(round(STOP / H)) + 1
    return e, p.stderr


def seed_figures(e):
    tau, muscle = e["body.hip.tau"], e["body.hip.tau_muscle"]
    peak_set = max(np.max(np.abs(e["pidL.u_s"])), np.max(np.abs(e["pidR.u_s"])))
    err = max(np.max(np.abs(e["pidL.u_s"] - e["pidL.u_m"])), np.max(np.abs(e["pidR.u_s"] - e["pidR.u_m"])))
    return np.max(np.abs(muscle)) / np.max(np.abs(tau)), err / peak_set


def test_muscle_torque_is_70_percent_and_tracking_within_5_percent(demo):
    """Seed 004's purpose: wearing the exoskeleton, the peak muscle (hip) torque is 70 % of the
    peak required torque (allowed 68-72 %), and each unit tracks its set torque
    T_SET = 0.15 x hip.tau (30 % of its hip's share) with |T_FB - T_SET| below 5 % of the peak
    set torque. Measured: 71.1 %, 4.1 %. The set point is checked to be 0.15 of the required
    torque (exact, by the connection's linear transformation), and the true output torque of the
    units (not the sensor's) tracks within 5 % too."""
    e, stdout = demo
    tau = e["body.hip.tau"]
    for side in "LR":
        assert np.max(np.abs(e[f"pid{side}.u_s"] + 0.15 * tau)) <= 1e-12 * np.max(np.abs(tau))
    ratio, err = seed_figures(e)
    out_err = max(np.max(np.abs(e[f"pid{s}.u_s"] + e[f"motor{s}.tau"])) for s in "LR") / np.max(np.abs(e["pidL.u_s"]))
    print(f"muscle peak / required peak {ratio:.4f}; tracking error {100 * err:.2f} % (sensor), "
          f"{100 * out_err:.2f} % (output torque) of the peak set torque\n{stdout}")
    assert 0.68 <= ratio <= 0.72
    assert err < 0.05 and out_err < 0.05
    # the exoskeleton's torque is the sum of the two units' output torques, one step late: the
    # body steps first (Gauss-Seidel, bodies first) with the units' torques of the last step
    units = e["motorL.tau"] + e["motorR.tau"]
    assert np.max(np.abs(e["body.hip.tau_act"][1:] - units[:-1])) <= 1e-9
    # the demo prints the figures of this run: the ratio, and per hip half the peaks of the CSV
    printed = float(re.search(r"muscle peak = ([\d.]+) % of the required peak", stdout).group(1))
    assert abs(printed - 100 * ratio) < 0.051, (printed, ratio)
    per_hip = float(re.search(r"wearing it: +([\d.]+) N m per hip", stdout).group(1))
    assert abs(per_hip - np.max(np.abs(e["body.hip.tau_muscle"])) / 2) < 0.051, per_hip


def ssd_of(ssp: Path):
    """(components {name: (source, {param: (type, value)})}, connections [(a, va, b, vb, factor,
    offset)]) from the archive's SystemStructure.ssd."""
    with zipfile.ZipFile(ssp) as z:
        root = ET.fromstring(z.read("SystemStructure.ssd"))
    comps = {}
    for c in root.iterfind(".//ssd:Component", SSD_NS):
        params = {}
        for p in c.iterfind(".//ssv:Parameter", SSD_NS):
            (v,) = list(p)
            params[p.get("name")] = (v.tag.split("}")[1], v.get("value"))
        comps[c.get("name")] = (c.get("source"), params)
    conns = []
    for c in root.iterfind(".//ssd:Connection", SSD_NS):
        lt = c.find("ssc:LinearTransformation", SSD_NS)
        factor, offset = (1.0, 0.0) if lt is None else (float(lt.get("factor", 1)), float(lt.get("offset", 0)))
        conns.append((c.get("startElement"), c.get("startConnector"), c.get("endElement"), c.get("endConnector"),
                      factor, offset))
    return comps, conns


def fmpy_gauss_seidel(ssp: Path, order, tmp_path, compared=COMPARED, stop=STOP):
    """A Gauss-Seidel master written out with fmpy.fmi2.FMU2Slave, with exosim's conventions:
    instantiate; setupExperiment(tolerance 1e-6, 0, stop); parameters from the .ssd; enter
    initialization; N sweeps of (read every connected output, then set every connected input,
    through factor * x + offset); exit; one more transfer; record. Per step, for each component
    in `order`: set its inputs from the latest outputs, doStep(t, H), read its outputs. Times
    are integer nanoseconds / 1e9 as in exosim."""
    require_module("fmpy")
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave
    comps, conns = ssd_of(ssp)
    work = tmp_path / "fmpy_gs"
    with zipfile.ZipFile(ssp) as z:
        z.extractall(work)
    fmus = {}
    for name, (source, params) in comps.items():
        path = work / source
        md = read_model_description(str(path))
        s = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(path), str(work / f"x_{name}")),
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        fmus[name] = (s, {v.name: v.valueReference for v in md.modelVariables}, params)
    value = {}  # latest output values, (comp, var)

    def read(name):
        s, vr, _ = fmus[name]
        for a, va, _, _, _, _ in conns:
            if a == name:
                value[(a, va)] = s.getReal([vr[va]])[0]

    def write(name):
        s, vr, _ = fmus[name]
        for a, va, b, vb, f, o in conns:
            if b == name:
                s.setReal([vr[vb]], [f * value[(a, va)] + o])

    def record():
        out = []
        for full in compared:
            comp, var = full.split(".", 1)
            s, vr, _ = fmus[comp]
            out.append(s.getReal([vr[var]])[0])
        return out

    for s, _, _ in fmus.values():
        s.instantiate()
    for s, vr, params in fmus.values():
        s.setupExperiment(tolerance=1e-6, startTime=0.0, stopTime=stop)
        for p, (kind, v) in params.items():
            if kind == "Real":
                s.setReal([vr[p]], [float(v)])
            elif kind == "Boolean":
                s.setBoolean([vr[p]], [v == "true"])
            else:
                s.setInteger([vr[p]], [int(v)])
    for s, _, _ in fmus.values():
        s.enterInitializationMode()
    for _ in range(len(fmus)):
        for n in fmus:
            read(n)
        for n in fmus:
            write(n)
    for s, _, _ in fmus.values():
        s.exitInitializationMode()
    for n in fmus:
        read(n)
    for n in fmus:
        write(n)
    rows = [record()]
    h_ns = round(H * NS)
    for i in range(int(round(stop / H))):
        t, t_end = i * h_ns / NS, (i + 1) * h_ns / NS
        for n in order:
            write(n)
            fmus[n][0].doStep(currentCommunicationPoint=t, communicationStepSize=t_end - t)  # raises on error
            read(n)
        rows.append(record())
    for s, _, _ in fmus.values():
        s.terminate()
        s.freeInstance()
    a = np.array(rows)
    return {name: a[:, k] for k, name in enumerate(compared)}


def test_fmpy_gauss_seidel_loop_reproduces_exosim(exosim_cli, system, tmp_path):
    """exosim's Gauss-Seidel run (the system's own algorithm, H = 1 ms) and the fmpy loop above,
    on the same FMU binaries: every compared signal within 1e-8 of its range."""
    e, log = run_exosim(exosim_cli, system, tmp_path, "gs")
    # The order the README documents: the body first (its torque inputs feed no connected output
    # directly), then each unit's motor before its PID (the PID's output depends directly on the
    # motor's torque feedback), units in file order.
    order = ["body", "motorL", "pidL", "motorR", "pidR"]
    assert f"order {' -> '.join(order)}" in log, log
    f = fmpy_gauss_seidel(system, order, tmp_path)
    worst = 0.0
    for name in COMPARED:
        d = rel_diff(f[name], e[name])
        worst = max(worst, d)
        assert d <= 1e-8, (name, d)
    print(f"fmpy Gauss-Seidel loop vs exosim: worst {worst:.3g} of the range")


def test_libcosim_jacobi_reproduces_exosim(exosim_cli, system, tmp_path):
    """The same .ssp under libcosim (fixed-step Jacobi, its SSP parser: parameter sets, Boolean
    parameters, linear transformations) and exosim --algorithm jacobi: within 1e-8 of each
    signal's range on every communication point (libcosim records step 0 after its
    initialization, as exosim does)."""
    require_module("libcosimpy")
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    e, _ = run_exosim(exosim_cli, system, tmp_path, "jacobi", "--algorithm", "jacobi")
    log_output_level(CosimLogLevel.ERROR)
    h_ns, n = round(H * NS), int(round(STOP / H))
    ex = CosimExecution.from_ssp_file(str(system), step_size=h_ns)
    assert ex.num_slaves() == 5
    obs = CosimObserver.create_time_series()
    assert ex.add_observer(obs)
    refs = {}
    for full in COMPARED:
        comp, var = full.split(".", 1)
        idx = ex.slave_index_from_instance_name(comp)
        vrs = {v.name.decode(): v.reference for v in ex.slave_variables(idx)}
        refs[full] = (idx, vrs[var])
        assert obs.start_time_series(idx, vrs[var], CosimVariableType.REAL)
    assert ex.simulate_until(target_time=n * h_ns)
    worst = 0.0
    for full, (idx, vr) in refs.items():
        # step 0 alone, then 1..n (libcosimpy trims by the count of zero step numbers)
        _, s0, v0 = obs.time_series_real_samples(idx, vr, from_step=0, sample_count=2)
        _, s, v = obs.time_series_real_samples(idx, vr, from_step=1, sample_count=n)
        assert s0[:1] == [0] and s == list(range(1, n + 1))
        ours = np.array(v0[:1] + list(v))
        d = rel_diff(ours, e[full])
        worst = max(worst, d)
        assert d <= 1e-8, (full, d)
    print(f"libcosim Jacobi vs exosim Jacobi: worst {worst:.3g} of the range")
    ratio, err = seed_figures(e)
    print(f"Jacobi at 1 ms: muscle ratio {ratio:.4f}, tracking error {100 * err:.2f} %")
    assert 0.68 <= ratio <= 0.72 and err < 0.05


def test_pythonfmu_pi_swap_gives_the_same_reduction(exosim_cli, system, pi_controller_fmu, libpython, tmp_path):
    """Both PidControllers replaced (--replace) by the pythonfmu PIController with the same
    gains (k = 0.8, Ti = 0.16 s, limits 0..10 V kept from the .ssd; it has no Td and no
    symmetricLimits, which the report lists as dropped, and no anti-windup): the peak muscle
    torque ratio within 1 % of the PidController's (measured below), and the tracking still
    within 5 %."""
    ours, _ = run_exosim(exosim_cli, system, tmp_path, "pid")
    swap = ["--replace", f"pidL={pi_controller_fmu}", "--replace", f"pidR={pi_controller_fmu}",
            "--preload", libpython]
    dry = exosim(exosim_cli, "run", system, *swap, "--dry-run")
    text = dry.stdout + dry.stderr
    for side in "LR":
        assert f"kept connections: body.hip.tau -> pid{side}.u_s, motor{side}.tau_FB -> pid{side}.u_m, " \
               f"pid{side}.y -> motor{side}.u_A" in text, text
    assert text.count("parameters the new FMU lacks (dropped): Td, symmetricLimits\n") == 2, text
    assert "missing connectors" not in text, text
    theirs, _ = run_exosim(exosim_cli, system, tmp_path, "pi", *swap)
    r_ours, e_ours = seed_figures(ours)
    r_theirs, e_theirs = seed_figures(theirs)
    print(f"muscle ratio PidController {r_ours:.5f}, pythonfmu PI {r_theirs:.5f} "
          f"(difference {100 * abs(r_theirs / r_ours - 1):.3f} %); tracking {100 * e_ours:.2f} / {100 * e_theirs:.2f} %")
    assert abs(r_theirs / r_ours - 1) <= 0.01
    assert e_theirs < 0.05


def test_the_tracking_needs_the_wider_efficiency_blend(exosim_cli, system, tmp_path):
    """What the .ssd's omega_eps = 0.2 rad/s buys: with the PneumaticMotor's default blend of
    0.05 rad/s the pressure the units need jumps faster as the flexion ends (back-driven to
    forward efficiency, a factor 1/(0.8 x 0.7)), and the tracking error peaks above the 5 % goal
    (measured 5.68 %) while the muscle-torque ratio stays in 68-72 % (70.9 %)."""
    e, _ = run_exosim(exosim_cli, system, tmp_path, "eps", "--set", "motorL.omega_eps=0.05",
                      "--set", "motorR.omega_eps=0.05")
    ratio, err = seed_figures(e)
    print(f"omega_eps 0.05 rad/s: ratio {ratio:.4f}, tracking {100 * err:.2f} %")
    assert 0.68 <= ratio <= 0.72
    assert 0.05 < err < 0.065
