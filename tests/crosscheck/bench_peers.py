"""The peers of exosim's master benchmark: the per-FMU-step cost of other masters on the Dahlquist
FMU (tests/fmus/Dahlquist), with 1 and 4 unconnected instances, H = 1e-3; each step is doStep on
every instance, then getReal of x on every instance. Best of 7 repetitions, fresh instances each.
  fmpy_python - a Python loop over fmpy.fmi2.FMU2Slave (doStep + getReal)
  libcosim    - libcosimpy 0.0.6 (C++ libcosim, fixed-step Jacobi on its thread pool; integer
                nanoseconds); at most 20000 steps (about 30 us per macro step), normalised per
                FMU-step; initialization (the first step) is outside the timing
  bare_c      - tests/fmus/bench/bare_loop.c, compiled with gcc -O2 -ldl (the floor)
Not a test. Usage: target/venv/bin/python tests/crosscheck/bench_peers.py [--steps N]
Prints one line per peer and instance count: <peer> instances=N steps=S ns_per_fmu_step=X"""
import argparse
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from foreign_fmus import FMUS, build_c_fmu, fmi_headers  # noqa: E402

H = 1e-3
NS = 1_000_000_000
REPETITIONS = 7
LIBCOSIM_MAX_STEPS = 20_000


def line(peer, n, steps, seconds):
    print(f"{peer} instances={n} steps={steps} ns_per_fmu_step={seconds * 1e9 / (steps * n):.1f}", flush=True)


def fmpy_loop(fmu, unzipped, n, steps):
    from fmpy import read_model_description
    from fmpy.fmi2 import FMU2Slave
    md = read_model_description(str(fmu))
    vr = [next(v.valueReference for v in md.modelVariables if v.name == "x")]
    best = float("inf")
    for _ in range(REPETITIONS):
        slaves = [FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier="Dahlquist",
                            instanceName=f"d{i}") for i in range(n)]
        for s in slaves:
            s.instantiate()
            s.setupExperiment(startTime=0.0)
            s.enterInitializationMode()
            s.exitInitializationMode()
        t0 = time.perf_counter()
        for k in range(steps):
            t = k * H
            for s in slaves:
                s.doStep(t, H)
            for s in slaves:
                s.getReal(vr)
        best = min(best, time.perf_counter() - t0)
        for s in slaves:
            s.terminate()
            s.freeInstance()
    line("fmpy_python", n, steps, best)


def libcosim(fmu, n, steps):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimSlave import CosimLocalSlave
    log_output_level(CosimLogLevel.ERROR)
    steps = min(steps, LIBCOSIM_MAX_STEPS)
    step_ns = int(round(H * NS))
    best = float("inf")
    for _ in range(REPETITIONS):
        ex = CosimExecution.from_step_size(step_size=step_ns)
        for i in range(n):
            assert ex.add_local_slave(CosimLocalSlave(fmu_path=str(fmu), instance_name=f"d{i}")) >= 0
        assert ex.step(1)  # initialization and the first step, outside the timing
        t0 = time.perf_counter()
        assert ex.simulate_until(target_time=(steps + 1) * step_ns)
        best = min(best, time.perf_counter() - t0)
        del ex
    line("libcosim", n, steps, best)


def bare_c(so, work, n, steps):
    gcc = shutil.which("gcc")
    if gcc is None:
        raise RuntimeError("gcc is not installed")
    exe = work / "bare_loop"
    if not exe.exists():
        subprocess.run([gcc, "-std=c99", "-D_POSIX_C_SOURCE=200809L", "-O2", "-Wall", "-Wextra", "-Werror",
                        f"-I{fmi_headers()}", str(FMUS / "bench" / "bare_loop.c"), "-o", str(exe), "-ldl"],
                       check=True)
    subprocess.run([str(exe), str(so), str(n), str(steps)], check=True)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--steps", type=int, default=100_000, help="macro steps (default 1e5)")
    args = p.parse_args()
    with tempfile.TemporaryDirectory() as d:
        work = Path(d)
        fmu = build_c_fmu("Dahlquist", work)
        unzipped = work / "unzipped"
        import zipfile
        with zipfile.ZipFile(fmu) as z:
            z.extractall(unzipped)
        so = unzipped / "binaries" / "linux64" / "Dahlquist.so"
        for n in (1, 4):
            fmpy_loop(fmu, str(unzipped), n, args.steps)
            libcosim(fmu, n, args.steps)
            bare_c(so, work, n, args.steps)


if __name__ == "__main__":
    main()
