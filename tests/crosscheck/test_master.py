"""Cross-checks of the `exosim` master (the CLI, target/release/exosim) against independent tools:
fmpy's `simulate_fmu` on single FMUs (CS and ME), libcosim (libcosimpy) and an fmpy-scripted
Jacobi loop (fmpy.fmi2.FMU2Slave) on an SSP system, plus the CLI's own behaviour (info, --vars,
--plot, --set range errors, a failing run keeping its CSV rows, --replace with its report).

Time alignment: both exosim and fmpy (CS) record t0 and then every communication point; exosim's
times are integer nanoseconds from the start, fmpy's are float sums. Samples are matched on the
time rounded to 1 ns (`common`), and a comparison fails if too few points are common.
"""
import csv
import math
import re
import subprocess
import zipfile
from pathlib import Path

import numpy as np
import pytest

from conftest import require_module

NS = 1_000_000_000

# ---------------------------------------------------------------------------------------------
# helpers


def exosim(cli: Path, *args, rc: int = 0, cwd=None) -> subprocess.CompletedProcess:
    """Runs `exosim ARGS`; fails the test unless it exits with `rc`."""
    p = subprocess.run([str(cli), *map(str, args)], capture_output=True, text=True, cwd=cwd, timeout=120)
    assert p.returncode == rc, f"exosim {' '.join(map(str, args))}: exit {p.returncode}, expected {rc}\n" \
                               f"stdout:\n{p.stdout}\nstderr:\n{p.stderr}"
    return p


def read_csv(path: Path) -> dict:
    """The exosim CSV (quoted names, time first) as {name: numpy array}."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    names, data = rows[0], np.array([[float(x) for x in r] for r in rows[1:]], dtype=float)
    assert names[0] == "time", names
    return {n: data[:, i] for i, n in enumerate(names)}


def keys(t) -> np.ndarray:
    return np.round(np.asarray(t) * NS).astype(np.int64)


def common(t_a, t_b, min_points: int):
    """Index arrays (ia, ib) of the time points present in both (matched to 1 ns; times that
    repeat in either series, i.e. event points, are left out)."""
    ka, kb = keys(t_a), keys(t_b)
    ua, ca = np.unique(ka, return_counts=True)
    ub, cb = np.unique(kb, return_counts=True)
    shared = np.intersect1d(ua[ca == 1], ub[cb == 1])
    assert len(shared) >= min_points, f"only {len(shared)} common time points, expected >= {min_points}"
    ia = np.searchsorted(ka, shared) if np.all(np.diff(ka) >= 0) else None
    ib = np.searchsorted(kb, shared) if np.all(np.diff(kb) >= 0) else None
    assert ia is not None and ib is not None, "time must be non-decreasing"
    return ia, ib


def diff(a, b):
    """(max abs difference, max abs difference / max |b|)."""
    d = float(np.max(np.abs(np.asarray(a) - np.asarray(b))))
    return d, d / max(float(np.max(np.abs(b))), 1e-300)


def fmpy_sim(fmu, **kw):
    require_module("fmpy")
    from fmpy import simulate_fmu
    return simulate_fmu(str(fmu), **kw)


def compare_cs(cli, fmu, tmp_path, names, tol, stop, step, start_values=(), extra=()):
    """exosim run (CS) against fmpy.simulate_fmu (CS, output_interval = step) on `names`;
    returns {name: (max abs, max rel)}."""
    out = tmp_path / f"{Path(fmu).stem}.csv"
    sets = [a for k, v in dict(start_values).items() for a in ("--set", f"{k}={v}")]
    exosim(cli, "run", fmu, "--stop", stop, "--step", step, "--output", out, *sets, *extra)
    e = read_csv(out)
    r = fmpy_sim(fmu, fmi_type="CoSimulation", stop_time=stop, step_size=step, output_interval=step,
                 start_values=dict(start_values), output=list(names))
    n = int(round(stop / step)) + 1
    assert len(e["time"]) == n and len(r) == n, (len(e["time"]), len(r), n)
    ie, ir = common(e["time"], r["time"], n)
    res = {}
    for name in names:
        res[name] = diff(e[name][ie], r[name][ir])
        assert res[name][0] <= tol, f"{fmu}: {name} differs from fmpy by {res[name][0]:.3g} > {tol}"
    print(f"{Path(fmu).name} CS step {step}: " + ", ".join(f"{k} abs {a:.3g} rel {b:.3g}" for k, (a, b) in res.items()))
    return res


# ---------------------------------------------------------------------------------------------
# 1. single FMUs against fmpy.simulate_fmu


@pytest.mark.parametrize("step", [0.1, 1e-3])
def test_dahlquist_cs_matches_fmpy(exosim_cli, dahlquist_fmu, tmp_path, step):
    """Same binary, same communication points, same Euler substeps: agreement to rounding
    (tolerance 1e-12, measured ~1e-16)."""
    res = compare_cs(exosim_cli, dahlquist_fmu, tmp_path, ["x"], 1e-12, 1.0, step)
    assert res["x"][0] <= 1e-12
    if step == 0.1:  # and the Reference-FMU number: x(1) = 0.9^10
        e = read_csv(tmp_path / "Dahlquist.csv")
        assert abs(e["x"][-1] - 0.9 ** 10) <= 1e-15


def test_bouncing_ball_cs_matches_fmpy(exosim_cli, bouncing_ball_fmu, tmp_path):
    """CS with events inside the FMU's own substeps: within 1e-6 (measured 0)."""
    compare_cs(exosim_cli, bouncing_ball_fmu, tmp_path, ["h", "v"], 1e-6, 3.0, 0.01)


def test_pythonfmu_pi_controller_cs_matches_fmpy(exosim_cli, pi_controller_fmu, libpython, tmp_path):
    """The pythonfmu FMU in exosim (libpython preloaded RTLD_GLOBAL) and in fmpy: within 1e-9."""
    compare_cs(exosim_cli, pi_controller_fmu, tmp_path, ["y"], 1e-9, 1.0, 1e-3,
               {"u_s": 1.0, "u_m": 0.25, "k": 2.0, "Ti": 0.4, "yMax": 5.0},
               ["--preload", libpython])


def test_pid_controller_cs_matches_fmpy(exosim_cli, pid_fmu, tmp_path):
    """Our PidController (PID, with the derivative filter on a measurement that is held) with
    --set values: within 1e-9."""
    compare_cs(exosim_cli, pid_fmu, tmp_path, ["y", "y_unlimited"], 1e-9, 1.0, 1e-3,
               {"controllerType": 4, "k": 2.0, "Ti": 0.5, "Td": 0.1, "yMax": 10.0, "u_s": 1.0, "u_m": 0.25,
                "wd": 1.0})


def test_dahlquist_me_matches_fmpy_cvode(exosim_cli, dahlquist_fmu, tmp_path):
    """Model Exchange: fmpy integrates with CVode at relative_tolerance 1e-8; exosim with its own
    stiff integrator, run with --tolerance 1e-6 (its ME integrator runs at 1e-2 x that = 1e-8).
    Tolerance: 3e-6 absolute on x in [0.37, 1] (a few times the master tolerance); measured
    6e-8 (exosim is 7e-10 from exp(-t), fmpy/CVode 6e-8). exosim is also checked against
    exp(-t) with the same bound."""
    out = tmp_path / "dme.csv"
    exosim(exosim_cli, "run", dahlquist_fmu, "--model-exchange", "--tolerance", 1e-6, "--stop", 1.0,
           "--step", 0.01, "--output", out)
    e = read_csv(out)
    r = fmpy_sim(dahlquist_fmu, fmi_type="ModelExchange", stop_time=1.0, output_interval=0.01,
                 relative_tolerance=1e-8)
    ie, ir = common(e["time"], r["time"], 101)
    a, rel = diff(e["x"][ie], r["x"][ir])
    exact = diff(e["x"], np.exp(-e["time"]))
    print(f"Dahlquist ME: exosim - fmpy abs {a:.3g} rel {rel:.3g}; exosim - exp(-t) abs {exact[0]:.3g}")
    assert a <= 3e-6 and exact[0] <= 3e-6


def bounce_times(t, h, v, g=-9.81):
    """Bounce times of an exosim ME run sampled at communication points: between samples the
    ball flies ballistically (h'' = g exactly), so from the last sample before a bounce (v jumps
    from < 0 to > 0 in the next sample) the impact is at the root of h + v s + g s^2 / 2."""
    out = []
    for k in range(len(t) - 1):
        if v[k] < 0 and v[k + 1] > 0:
            s = (-v[k] - math.sqrt(v[k] ** 2 - 2 * g * h[k])) / g
            out.append(t[k] + s)
    return out


def test_bouncing_ball_me_events_match_fmpy_cvode(exosim_cli, bouncing_ball_fmu, tmp_path):
    """Model Exchange with a state event. fmpy (CVode, rtol 1e-8) records each event as a repeated
    time; exosim records communication points only, so its bounce times are reconstructed from
    the sample before each bounce (ballistic flight between samples: exact). The first three
    bounce times agree within 1e-5 s (and with the closed form t1 = sqrt(2/g), t1 (1 + 2e),
    t1 (1 + 2e + 2e^2)); h and v on the common grid, away from events (>= 0.02 s) and before the
    bounces accumulate (t <= 2 s), agree within 1e-5 (m, m/s; solver tolerance 1e-6 relative on
    states of size ~1-4). Measured: bounce times 2e-8 s apart (exosim 3e-12 s from the closed
    form), h 4e-8 m, v 4e-7 m/s."""
    out = tmp_path / "bb_me.csv"
    exosim(exosim_cli, "run", bouncing_ball_fmu, "--model-exchange", "--tolerance", 1e-6, "--stop", 3.0,
           "--step", 0.01, "--output", out)
    e = read_csv(out)
    r = fmpy_sim(bouncing_ball_fmu, fmi_type="ModelExchange", stop_time=3.0, output_interval=0.01,
                 relative_tolerance=1e-8)
    tr = r["time"]
    fmpy_events = tr[1:][np.diff(tr) == 0]
    ours = bounce_times(e["time"], e["h"], e["v"])
    t1 = math.sqrt(2 / 9.81)
    closed = [t1, t1 * (1 + 2 * 0.7), t1 * (1 + 2 * 0.7 + 2 * 0.49)]
    assert len(fmpy_events) >= 3 and len(ours) >= 3, (fmpy_events, ours)
    dt = [abs(a - b) for a, b in zip(ours[:3], fmpy_events[:3])]
    dc = [abs(a - b) for a, b in zip(ours[:3], closed)]
    print(f"BouncingBall ME bounce times exosim {ours[:3]} fmpy {list(fmpy_events[:3])}: "
          f"max |diff| {max(dt):.3g} s, vs closed form {max(dc):.3g} s")
    assert max(dt) <= 1e-5 and max(dc) <= 1e-5
    ie, ir = common(e["time"], tr, 250)
    t = e["time"][ie]
    away = (t <= 2.0) & (np.min(np.abs(t[:, None] - fmpy_events[None, :]), axis=1) >= 0.02)
    assert away.sum() >= 150, away.sum()
    for name in ("h", "v"):
        a, rel = diff(e[name][ie][away], r[name][ir][away])
        print(f"BouncingBall ME {name} away from events: abs {a:.3g} rel {rel:.3g}")
        assert a <= 1e-5, (name, a)


# ---------------------------------------------------------------------------------------------
# 2. a system from SSP: our PID around the C Lag, run by exosim, libcosim and an fmpy loop

SSD = """<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription version="1.0" name="pid_lag"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues">
  <ssd:System name="root">
    <ssd:Elements>
      <ssd:Component name="pid" source="resources/PidController.fmu">
        <ssd:Connectors>
          <ssd:Connector name="u_s" kind="input"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="u_m" kind="input"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="y" kind="output"><ssc:Real/></ssd:Connector>
        </ssd:Connectors>
        <ssd:ParameterBindings>
          <ssd:ParameterBinding>
            <ssd:ParameterValues>
              <ssv:ParameterSet version="1.0" name="pid">
                <ssv:Parameters>
{params}
                </ssv:Parameters>
              </ssv:ParameterSet>
            </ssd:ParameterValues>
          </ssd:ParameterBinding>
        </ssd:ParameterBindings>
      </ssd:Component>
      <ssd:Component name="lag" source="resources/Lag.fmu">
        <ssd:Connectors>
          <ssd:Connector name="u" kind="input"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="x" kind="output"><ssc:Real/></ssd:Connector>
        </ssd:Connectors>
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="pid" startConnector="y" endElement="lag" endConnector="u"/>
      <ssd:Connection startElement="lag" startConnector="x" endElement="pid" endConnector="u_m"/>
    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="1"/>
</ssd:SystemStructureDescription>
"""

# PID parameters bound in the .ssp. Every one exists in the pythonfmu PIController too, so that
# replacing pid by it is clean. controllerType stays at its start 4 (PID; Td = 0.1 by default):
# libcosim does not expose Enumeration variables, so it could not be bound there anyway; the PI
# runs set it with --set pid.controllerType=2 (PI in the README's SimpleController enumeration).
PID_PARAMS = {"k": 2.0, "Ti": 0.2, "yMax": 100.0, "u_s": 1.0}
H, STOP = 1e-3, 1.0


@pytest.fixture(scope="module")
def loop_ssp(pid_fmu, lag_fmu, tmp_path_factory) -> Path:
    """pid.y -> lag.u, lag.x -> pid.u_m, pid.u_s = 1 by a parameter binding; written with zipfile."""
    params = "\n".join(f'                  <ssv:Parameter name="{k}"><ssv:Real value="{v!r}"/></ssv:Parameter>'
                       for k, v in PID_PARAMS.items())
    path = tmp_path_factory.mktemp("ssp") / "pid_lag.ssp"
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("SystemStructure.ssd", SSD.format(params=params))
        z.write(pid_fmu, "resources/PidController.fmu")
        z.write(lag_fmu, "resources/Lag.fmu")
    return path


def run_loop(cli, ssp, tmp_path, name, *extra):
    out = tmp_path / f"{name}.csv"
    p = exosim(cli, "run", ssp, "--algorithm", "jacobi", "--step", H, "--stop", STOP, "--vars", "pid.y,lag.x",
               "--output", out, *extra)
    e = read_csv(out)
    assert len(e["time"]) == int(round(STOP / H)) + 1
    return e, p


def test_pid_lag_system_replaced_by_pythonfmu_pi(exosim_cli, loop_ssp, pi_controller_fmu, libpython, tmp_path):
    """Our PidController as a PI (controllerType = 2, limits +-100 never reached: |y| <= 2.1, so
    the anti-windup term is 0) and the pythonfmu PIController are the same PI law,
    y = k (e + integral(e)/Ti), integrated exactly for inputs held over a step. With --replace
    the loop's trajectories agree within 1e-9 of their range (measured ~1e-15); the dry run
    reports the swap as compatible and lists the kept connections."""
    dry = exosim(exosim_cli, "run", loop_ssp, "--replace", f"pid={pi_controller_fmu}", "--preload", libpython,
                 "--dry-run")
    text = dry.stdout + dry.stderr
    assert re.search(r'replacing "pid" with .*PIController\.fmu: compatible', text), text
    assert re.search(r"kept connections: pid\.y -> lag\.u, lag\.x -> pid\.u_m", text), text
    assert "INCOMPATIBLE" not in text and "missing" not in text and "dropped" not in text, text

    ours, _ = run_loop(exosim_cli, loop_ssp, tmp_path, "pid", "--set", "pid.controllerType=2")
    theirs, _ = run_loop(exosim_cli, loop_ssp, tmp_path, "pi", "--replace", f"pid={pi_controller_fmu}",
                         "--preload", libpython)
    assert np.max(np.abs(ours["pid.y"])) < PID_PARAMS["yMax"] / 10
    for name in ("pid.y", "lag.x"):
        rng = float(np.ptp(ours[name]))
        a, rel = diff(theirs[name], ours[name])
        print(f"PID(PI) vs pythonfmu PI in the loop, {name}: abs {a:.3g} rel {rel:.3g} (range {rng:.3g})")
        assert a <= 1e-9 * rng, (name, a)
    # the loop does something: the lag follows the set point 1 (PI: no steady-state error)
    assert abs(ours["lag.x"][-1] - 1.0) < 0.02 and np.max(ours["lag.x"]) > 0.5


def test_incompatible_replacement_reports_and_drops(exosim_cli, loop_ssp, dahlquist_fmu, tmp_path):
    """Replacing the controller by Dahlquist (no u_s, u_m, y): both connections are reported
    missing and dropped, so the lag's input stays 0 and so does its output."""
    p = exosim(exosim_cli, "run", loop_ssp, "--replace", f"pid={dahlquist_fmu}", "--dry-run")
    text = p.stdout + p.stderr
    assert "INCOMPATIBLE PARTS DROPPED" in text, text
    missing = re.search(r"missing connectors \(connection dropped\): (.*)", text)
    assert missing, text
    for label in ("pid.y -> lag.u", "lag.x -> pid.u_m", "pid.u_s"):
        assert label in missing.group(1), (label, text)
    assert re.search(r"parameters the new FMU lacks \(dropped\): .*Ti", text), text
    assert "kept connections" not in text, text
    assert "0 connection(s)" in text, text
    out = tmp_path / "dropped.csv"
    exosim(exosim_cli, "run", loop_ssp, "--replace", f"pid={dahlquist_fmu}", "--algorithm", "jacobi",
           "--stop", 0.1, "--step", H, "--vars", "lag.x,lag.u", "--output", out)
    e = read_csv(out)
    assert np.all(e["lag.x"] == 0.0) and np.all(e["lag.u"] == 0.0)


def libcosim_run(ssp: Path, signals):
    """Runs the .ssp under libcosim (fixed-step Jacobi, integer-nanosecond step H) with a time-series
    observer on each (component, variable); returns (times [s], {"comp.var": values}) for steps
    0..n. Step 0 is the state after libcosim's initialization."""
    require_module("libcosimpy")
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    log_output_level(CosimLogLevel.ERROR)
    h_ns, n = int(round(H * NS)), int(round(STOP / H))
    ex = CosimExecution.from_ssp_file(str(ssp), step_size=h_ns)
    assert ex.num_slaves() == 2
    obs = CosimObserver.create_time_series()
    assert ex.add_observer(obs)
    refs = {}
    for comp, var in signals:
        idx = ex.slave_index_from_instance_name(comp)
        vrs = {v.name.decode(): v.reference for v in ex.slave_variables(idx)}
        refs[f"{comp}.{var}"] = (idx, vrs[var])
        assert obs.start_time_series(idx, vrs[var], CosimVariableType.REAL)
    assert ex.simulate_until(target_time=n * h_ns)
    out, times = {}, None
    for name, (idx, vr) in refs.items():
        # libcosimpy trims its sample arrays by the number of zero step numbers, which counts the
        # real step 0 too: read step 0 alone (2 slots, second one empty) and steps 1..n apart.
        t0, s0, v0 = obs.time_series_real_samples(idx, vr, from_step=0, sample_count=2)
        t, s, v = obs.time_series_real_samples(idx, vr, from_step=1, sample_count=n)
        assert s0[:1] == [0] and t0[:1] == [0] and s == list(range(1, n + 1)), (s0, s[:3], len(s))
        out[name] = np.array(v0[:1] + list(v))
        tt = np.array([0] + list(t)) / NS
        assert times is None or np.array_equal(times, tt)
        times = tt
    assert np.allclose(times, np.arange(n + 1) * H, rtol=0, atol=1e-12)
    return times, out


def fmpy_jacobi(pid_fmu, lag_fmu, tmp_path):
    """A fixed-step Jacobi master written out with fmpy.fmi2.FMU2Slave, with libcosim's and
    exosim's initialization convention: start values in Instantiated; setupExperiment;
    enterInitializationMode; N = 2 sweeps of (read every connected output, then set every
    connected input); exitInitializationMode; one more transfer; record t0. Then per step: every
    FMU doStep(t, H) from the inputs of the last transfer, record the outputs at t + H, transfer."""
    require_module("fmpy")
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave
    fmus = {}
    for name, path in (("pid", pid_fmu), ("lag", lag_fmu)):
        md = read_model_description(str(path))
        s = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(path), str(tmp_path / name)),
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        fmus[name] = (s, {v.name: v.valueReference for v in md.modelVariables})
    conns = [("pid", "y", "lag", "u"), ("lag", "x", "pid", "u_m")]

    def transfer():
        vals = [fmus[a][0].getReal([fmus[a][1][va]])[0] for a, va, _, _ in conns]  # read all, then set
        for (_, _, b, vb), val in zip(conns, vals):
            fmus[b][0].setReal([fmus[b][1][vb]], [val])

    def record():
        return [fmus["pid"][0].getReal([fmus["pid"][1]["y"]])[0], fmus["lag"][0].getReal([fmus["lag"][1]["x"]])[0]]

    for s, vrs in fmus.values():
        s.instantiate()
    pid, pvr = fmus["pid"]
    for k, v in PID_PARAMS.items():
        pid.setReal([pvr[k]], [v])
    for s, _ in fmus.values():
        s.setupExperiment(startTime=0.0, stopTime=STOP)
        s.enterInitializationMode()
    for _ in range(len(fmus)):
        transfer()
    for s, _ in fmus.values():
        s.exitInitializationMode()
    transfer()
    rows = [record()]
    n = int(round(STOP / H))
    for i in range(n):
        # exosim's clock: integer ns, divided by 1e9; the step is the difference of two such times
        t = i * round(H * NS) / NS
        h = (i + 1) * round(H * NS) / NS - t
        for s, _ in fmus.values():
            s.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        rows.append(record())
        transfer()
    for s, _ in fmus.values():
        s.terminate()
        s.freeInstance()
    a = np.array(rows)
    return {"pid.y": a[:, 0], "lag.x": a[:, 1]}


def test_ssp_system_exosim_jacobi_matches_libcosim_and_fmpy_loop(exosim_cli, loop_ssp, pid_fmu, lag_fmu, tmp_path):
    """The PID + Lag loop from one .ssp by exosim (--algorithm jacobi), libcosim and an fmpy
    Jacobi loop: every recorded sample agrees within 1e-9 relative to the signal's largest
    magnitude (measured: libcosim 0 bit for bit, the fmpy loop likewise). The fmpy loop passes the
    step exosim passes, the difference of two integer-nanosecond times, which differs from H by
    rounding: with H itself the PID's error-controlled internal steps differ and so do the results,
    by up to the integrator's error (8e-9 measured; solver.relativeTolerance 1e-6 bounds it).

    How the conventions are aligned: libcosim's fixed_step_algorithm::initialize sets start
    values in Instantiated, calls setupExperiment + enterInitializationMode, runs N (= number of
    simulators, 2) iterations of (every simulator's do_iteration, then transfer all connections),
    exitInitializationMode, transfers all; exosim's system.rs documents the same sequence and the
    fmpy loop writes it out. Recording: libcosim's time-series observer samples every simulator's
    outputs at step 0 (after initialization) and after each step, before the step's transferred
    inputs reach the FMU; exosim records t0 after its final initialization transfer and the outputs
    at each communication point, as does the fmpy loop. So sample k of all three is the outputs at
    t = k H (k = 0..1000), matched by step number (libcosim's integer-ns times are checked to be
    k H). Only outputs are compared (pid.y, lag.x): the inputs are the same values one transfer
    later."""
    ours, _ = run_loop(exosim_cli, loop_ssp, tmp_path, "exosim_jacobi")
    t_lc, lc = libcosim_run(loop_ssp, [("pid", "y"), ("lag", "x")])
    ie, il = common(ours["time"], t_lc, len(t_lc))
    loop = fmpy_jacobi(pid_fmu, lag_fmu, tmp_path)
    for name in ("pid.y", "lag.x"):
        a, rel = diff(ours[name][ie], lc[name][il])
        a2, rel2 = diff(ours[name], loop[name])
        print(f"PID+Lag Jacobi {name}: exosim - libcosim abs {a:.3g} rel {rel:.3g}; "
              f"exosim - fmpy loop abs {a2:.3g} rel {rel2:.3g}")
        assert rel <= 1e-9 and rel2 <= 1e-9, (name, rel, rel2)
    # the derivative part acts (PID, Td = 0.1): y differs from the PI run's y
    assert np.max(np.abs(np.diff(ours["pid.y"]))) > 1e-3


# ---------------------------------------------------------------------------------------------
# 4. CLI behaviour

C_FMUS = ["dahlquist_fmu", "bouncing_ball_fmu", "mass_fmu", "spring_fmu", "step_fmu", "lag_fmu"]


@pytest.mark.parametrize("fixture", C_FMUS)
def test_info_lists_the_variables_fmpy_reads(exosim_cli, request, fixture):
    """`exosim info` lists exactly the inputs, outputs and parameters fmpy's
    read_model_description finds, in model-description order."""
    require_module("fmpy")
    from fmpy import read_model_description
    fmu = request.getfixturevalue(fixture)
    text = exosim(exosim_cli, "info", fmu).stdout
    md = read_model_description(str(fmu))
    assert f"Model Name         {md.modelName}" in text and md.guid in text, text
    lines = text.split("Variables (input, output, parameter)", 1)[1].splitlines()
    rows = [ln.split() for ln in lines[1:] if ln.strip()]
    assert rows[0][:2] == ["Name", "Causality"], rows[0]
    listed = [(r[0], r[1]) for r in rows[1:]]
    expected = [(v.name, v.causality) for v in md.modelVariables if v.causality in ("input", "output", "parameter")]
    assert listed == expected, (listed, expected)


def test_vars_selects_columns_and_plot_writes_png(exosim_cli, dahlquist_fmu, tmp_path):
    out, png = tmp_path / "v.csv", tmp_path / "v.png"
    exosim(exosim_cli, "run", dahlquist_fmu, "--vars", "x,k", "--output", out, "--plot", png)
    with open(out) as f:
        assert f.readline().strip() == '"time","x","k"'
    e = read_csv(out)
    assert np.all(e["k"] == 1.0) and abs(e["x"][-1] - 0.9 ** 10) <= 1e-15
    exosim(exosim_cli, "run", dahlquist_fmu, "--vars", "x*", "--output", out)
    assert list(read_csv(out)) == ["time", "x", "x0"]
    data = png.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and data[12:16] == b"IHDR", data[:16]
    w, h = int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")
    assert w >= 200 and h >= 150 and len(data) > 5000, (w, h, len(data))


def test_set_out_of_range_exits_2_naming_it(exosim_cli, pid_fmu, tmp_path):
    out = tmp_path / "never.csv"
    p = exosim(exosim_cli, "run", pid_fmu, "--set", "Ti=-1", "--output", out, rc=2)
    text = p.stderr + p.stdout
    assert re.search(r"\bTi = -1 is outside its range \[(1e-12|0\.000000000001), inf\]", text), text
    assert not out.exists() or len(out.read_text().splitlines()) <= 1


def test_failing_run_exits_1_and_keeps_rows(exosim_cli, dahlquist_fmu, tmp_path):
    """Dahlquist's fmi2DoStep fails from t >= failAt = 0.5: exit 1, the message names the FMU and
    the time, and the rows at t = 0 .. 0.5 (x = 0.9^k) stay in the CSV."""
    out = tmp_path / "fail.csv"
    p = exosim(exosim_cli, "run", dahlquist_fmu, "--set", "failAt=0.5", "--output", out, rc=1)
    text = p.stderr + p.stdout
    assert "fmi2Error" in text and "failAt" in text and "0.5" in text, text
    e = read_csv(out)
    assert np.allclose(e["time"], np.arange(6) * 0.1, rtol=0, atol=1e-12), e["time"]
    assert np.allclose(e["x"], 0.9 ** np.arange(6), rtol=1e-15, atol=0), e["x"]


TWO_LOOPS = """<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription version="1.0" name="two_loops"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues">
  <ssd:System name="root">
    <ssd:Elements>
{components}
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="pid" startConnector="y" endElement="lag1" endConnector="u"/>
      <ssd:Connection startElement="lag1" startConnector="x" endElement="pid" endConnector="u_m"/>
      <ssd:Connection startElement="pi" startConnector="y" endElement="lag2" endConnector="u"/>
      <ssd:Connection startElement="lag2" startConnector="x" endElement="pi" endConnector="u_m"/>
    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="1"/>
</ssd:SystemStructureDescription>
"""


def test_our_pid_and_a_pythonfmu_controller_in_one_system(exosim_cli, pid_fmu, pi_controller_fmu, lag_fmu,
                                                          libpython, tmp_path):
    """Both controllers in the same system at once, each closing its own loop around a Lag:
    our PidController as a PI (controllerType = 2) and the pythonfmu PIController, same gains.
    The two loops are the same PI law on the same plant, so pid.y and pi.y agree within 1e-9 of
    their range at every step, under Gauss-Seidel (the default) and Jacobi."""
    def controller(name, source, extra):
        params = {"k": 2.0, "Ti": 0.2, "yMax": 100.0, "u_s": 1.0, **extra}
        values = "\n".join(
            f'<ssv:Parameter name="{k}"><ssv:{"Integer" if isinstance(v, int) else "Real"} value="{v!r}"/></ssv:Parameter>'
            for k, v in params.items())
        return f"""<ssd:Component name="{name}" source="resources/{source}">
        <ssd:Connectors>
          <ssd:Connector name="u_m" kind="input"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="y" kind="output"><ssc:Real/></ssd:Connector>
        </ssd:Connectors>
        <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>
          <ssv:ParameterSet version="1.0" name="{name}"><ssv:Parameters>{values}</ssv:Parameters></ssv:ParameterSet>
        </ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
      </ssd:Component>"""

    def lag(name):
        return f"""<ssd:Component name="{name}" source="resources/Lag.fmu">
        <ssd:Connectors>
          <ssd:Connector name="u" kind="input"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="x" kind="output"><ssc:Real/></ssd:Connector>
        </ssd:Connectors>
      </ssd:Component>"""

    components = "\n".join([controller("pid", "PidController.fmu", {"controllerType": 2}),
                            controller("pi", "PIController.fmu", {}), lag("lag1"), lag("lag2")])
    ssp = tmp_path / "two_loops.ssp"
    with zipfile.ZipFile(ssp, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("SystemStructure.ssd", TWO_LOOPS.format(components=components))
        z.write(pid_fmu, "resources/PidController.fmu")
        z.write(pi_controller_fmu, "resources/PIController.fmu")
        z.write(lag_fmu, "resources/Lag.fmu")
    for algorithm in ("gauss-seidel", "jacobi"):
        out = tmp_path / f"{algorithm}.csv"
        exosim(exosim_cli, "run", ssp, "--algorithm", algorithm, "--step", H, "--stop", STOP,
               "--vars", "pid.y,pi.y,lag1.x,lag2.x", "--output", out, "--preload", libpython)
        r = read_csv(out)
        assert len(r["time"]) == int(round(STOP / H)) + 1
        rng = float(np.ptp(r["pid.y"]))
        a, rel = diff(r["pi.y"], r["pid.y"])
        print(f"{algorithm}: pid.y vs pi.y in one system: abs {a:.3g} (range {rng:.3g})")
        assert rng > 0.5 and a <= 1e-9 * rng, (algorithm, a)
        assert abs(r["lag1.x"][-1] - 1.0) < 0.02
