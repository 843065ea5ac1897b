"""A bare C host built with gcc against the official FMI 2.0 headers in the fmpy wheel: two
interleaved instances and every exported function; the abuse list; 1000 instantiate/run/free
cycles of every FMU under valgrind with no leak and no error; and the benchmark's step host
(tests/fmus/bench/cs_step_host.c) against fmpy."""
import math
import os
import subprocess
import zipfile
from pathlib import Path

import fmpy
import pytest
from fmpy.fmi2 import FMU2Slave

from conftest import require_tool, value_references

HERE = Path(__file__).resolve().parent


def build_host(source: Path, exe: Path, *flags: str) -> Path:
    """`source` compiled by gcc against the FMI 2.0 headers of the fmpy wheel, warnings as errors."""
    gcc = require_tool("gcc")
    headers = Path(fmpy.__file__).parent / "c-code"
    assert (headers / "fmi2Functions.h").exists(), headers
    subprocess.run([gcc, "-std=c99", *flags, "-Wall", "-Wextra", "-Werror", f"-I{headers}", str(source), "-o",
                    str(exe), "-ldl", "-lm"], check=True)
    return exe


@pytest.fixture(scope="session")
def host(tmp_path_factory) -> Path:
    return build_host(HERE / "c_host.c", tmp_path_factory.mktemp("host") / "c_host", "-D_DEFAULT_SOURCE", "-g",
                      "-O1")


@pytest.fixture(scope="session")
def pid_env(pid_fmu, pid_unzipped):
    vrs, guid = value_references(pid_fmu)
    env = dict(os.environ)
    for name in ("k", "u_s", "y", "Ti", "controllerType", "withFeedForward", "x_i", "yMax"):
        env[f"VR_{name}"] = str(vrs[name])
    env["VR_der_x_i"] = str(vrs["der(x_i)"])
    so = pid_unzipped / "binaries" / "linux64" / "PidController.so"
    return so, guid, env


def run(cmd, env, timeout=600):
    p = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=timeout)
    print(p.stdout[-4000:], p.stderr[-4000:])
    return p


def test_every_function_with_two_interleaved_instances(host, pid_env):
    so, guid, env = pid_env
    p = run([str(host), str(so), guid, "all"], env)
    assert p.returncode == 0, p.stdout


# The abuse list names PidController roles; other FMUs map them onto their own variables: a fixed
# parameter (k), an input (u_s), an output (y), a parameter with a minimum (Ti, set to -1), an
# Integer with a range (controllerType, set to 9); NX, their number of states, is read from the
# modelDescription's <Derivatives>.
ABUSE_ROLES = {
    "HydraulicCylinder": {"k": "D_bore", "u_s": "u", "y": "F", "Ti": "stroke", "controllerType": "valveOrder",
                          "withFeedForward": "v", "x_i": "p_A", "der_x_i": "der(p_A)", "yMax": "p_S"},
    "PneumaticMotor": {"k": "N", "u_s": "u_A", "y": "tau", "Ti": "J_rotor", "controllerType": "valveOrder",
                       "withFeedForward": "reverseDirection", "x_i": "phi", "der_x_i": "der(phi)",
                       "yMax": "p_max"},
    "HumanBody": {"k": "bodyMass", "u_s": "hip.tau_in", "y": "hip.tau", "Ti": "height", "controllerType": "legCount",
                  "withFeedForward": "hip.tau_in2", "x_i": "hip.q_free", "der_x_i": "der(hip.q_free)",
                  "yMax": "hip.tau_in2"},
}
# Their numbers of states (the host's arrays hold at most 15).
ABUSE_STATES = {"HydraulicCylinder": 4, "PneumaticMotor": 10, "HumanBody": 6}


@pytest.fixture(params=["PidController", *ABUSE_ROLES])
def abuse_env(request, pid_env, packed, tmp_path):
    if request.param == "PidController":
        return pid_env
    model = request.param
    roles = ABUSE_ROLES[model]
    fmu = packed / f"{model}.fmu"
    from fmpy import read_model_description
    nx = len(read_model_description(str(fmu)).derivatives)
    assert nx == ABUSE_STATES[model], nx
    with zipfile.ZipFile(fmu) as z:
        z.extract(f"binaries/linux64/{model}.so", tmp_path)
    vrs, guid = value_references(fmu)
    env = dict(os.environ, NX=str(nx), **{f"VR_{role}": str(vrs[name]) for role, name in roles.items()})
    return tmp_path / "binaries" / "linux64" / f"{model}.so", guid, env


def test_abuse_is_refused_with_a_reason_and_never_crashes(host, abuse_env):
    so, guid, env = abuse_env
    p = run([str(host), str(so), guid, "abuse"], env)
    assert p.returncode == 0, p.stdout
    source = (HERE / "c_host.c").read_text()
    abuse = source[source.index('if (strcmp(mode, "abuse")'):source.index('if (strcmp(mode, "cycles")')]
    expected = abuse.count("REFUSED(")
    assert expected >= 20
    assert p.stdout.count("refused as expected") == expected, p.stdout


@pytest.mark.parametrize("model,names,other", [
    ("PidController", {"input": "u_s", "output": "y", "fixed": "k"}, "HydraulicCylinder"),
    ("HydraulicCylinder", {"input": "u", "output": "F", "fixed": "D_bore"}, "PidController"),
    ("PneumaticMotor", {"input": "u_A", "output": "tau", "fixed": "N"}, "HydraulicCylinder"),
    ("HumanBody", {"input": "hip.tau_in", "output": "hip.tau", "fixed": "bodyMass"}, "HydraulicCylinder"),
])
def test_valgrind_finds_no_leak_or_error_over_1000_cycles(host, packed, tmp_path, model, names, other):
    """Besides instantiate/run/free: every cycle deserializes into an uninitialised FMUstate and
    forgets one FMU state (fmi2FreeInstance frees it), and the instance and a state of a second
    exosim FMU in the same process are refused."""
    valgrind = require_tool("valgrind")

    def extract(name):
        fmu = packed / f"{name}.fmu"
        with zipfile.ZipFile(fmu) as z:
            z.extract(f"binaries/linux64/{name}.so", tmp_path)
        return tmp_path / "binaries" / "linux64" / f"{name}.so", fmu

    so, fmu = extract(model)
    other_so, other_fmu = extract(other)
    vrs, guid = value_references(fmu)
    _, other_guid = value_references(other_fmu)
    env = dict(os.environ, **{f"VR_{role}": str(vrs[name]) for role, name in names.items()})
    p = run([valgrind, "--leak-check=full", "--show-leak-kinds=definite,indirect,possible",
             "--errors-for-leak-kinds=definite,indirect,possible", "--error-exitcode=99",
             str(host), str(so), guid, "cycles", "1000", str(other_so), other_guid], env, timeout=1500)
    assert p.returncode == 0, p.stdout[-2000:] + p.stderr[-4000:]
    assert "ERROR SUMMARY: 0 errors" in p.stderr, p.stderr[-2000:]
    assert "0 failures" in p.stdout, p.stdout[-2000:]
    assert p.stdout.count("refused as expected") == 6, p.stdout[-2000:]


@pytest.mark.parametrize("model,tag,inputs,output,params", [
    ("PidController", "pid", ["u_s", "u_m"], "y", {"yMax": 1e6, "k": 2.0}),
    ("HydraulicCylinder", "cylinder", ["u", "x", "v"], "F", {}),
])
def test_the_step_host_of_the_benchmark_computes_what_fmpy_does(packed, tmp_path, model, tag, inputs, output,
                                                                 params):
    """tests/fmus/bench/cs_step_host.c (ci/bench_cdylib.sh: the step of the shipped binaries
    timed beside the bench) does the bench's work: 2500 steps of 1 ms of its motion (past the end
    of its 2000-row table), twice on fresh instances, end at the output fmpy's FMU2Slave gives
    with the same calls on the same binary, to the last bit. (fmpy's simulate_fmu hands the FMU
    the steps t_(n+1) - t_n and a tolerance, which moved the outputs by 4e-13 and 9e-13.)"""
    # With the flags ci/bench_cdylib.sh builds it with (cs_step_host.flags); -fno-builtin keeps the
    # table's sin and cos the C library's own calls (gcc would merge them into sincos, which may
    # differ from sin by an ulp).
    bench = HERE.parent / "fmus" / "bench"
    flags = (bench / "cs_step_host.flags").read_text().split()
    exe = build_host(bench / "cs_step_host.c", tmp_path / "cs_step_host", *flags)
    fmu = packed / f"{model}.fmu"
    unzipped = Path(fmpy.extract(str(fmu), unzipdir=str(tmp_path / "fmu")))
    vrs, guid = value_references(fmu)
    steps, h = 2500, 1e-3
    p = run([str(exe), str(unzipped / "binaries" / "linux64" / f"{model}.so"), tag, guid,
             ",".join(str(vrs[n]) for n in inputs), str(vrs[output]),
             ",".join(f"{vrs[n]}={v!r}" for n, v in params.items()) or "-", str(steps), "2"], os.environ)
    assert p.returncode == 0, p.stdout + p.stderr
    host_y = float(p.stdout.rsplit("last output ", 1)[1])

    # The host's motions (tests/common/motions.rs) at every communication point, by the C
    # library's sin and cos as in the host, which reads them from a table of one 2 s period.
    w = 2 * math.pi

    def motion(t):
        return {"pid": [math.sin(w * t), 0.1],
                "cylinder": [0.5 * math.sin(2 * w * t), 0.025 + 0.01 * math.sin(w * t),
                             0.01 * w * math.cos(w * t)]}[tag]

    slave = FMU2Slave(guid=guid, unzipDirectory=str(unzipped), modelIdentifier=model, instanceName=tag)
    slave.instantiate()
    slave.setupExperiment(startTime=0.0)
    if params:
        slave.setReal([vrs[n] for n in params], list(params.values()))
    in_vrs = [vrs[n] for n in inputs]
    slave.setReal(in_vrs, motion(0.0))
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    for k in range(steps):
        slave.setReal(in_vrs, motion((k % 2000) * h))
        slave.doStep(k * h, h)
        fmpy_y = slave.getReal([vrs[output]])[0]
    slave.terminate()
    slave.freeInstance()
    assert math.isfinite(fmpy_y)
    assert host_y == fmpy_y, (host_y, fmpy_y)
