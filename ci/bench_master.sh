#!/usr/bin/env bash
# Per FMU-step cost of the exosim master beside its peers, in one run, as a Markdown table.
# Dahlquist C FMU (tests/fmus/Dahlquist), 1 and 4 unconnected instances, H = 1e-3, 1e5 steps
# (libcosim: 2e4), each step doStep on every instance then getReal of x; best of 7 each.
#   exosim      - benches/master.rs --summary (System::step, Jacobi)
#   fmpy_python - Python loop over fmpy.fmi2.FMU2Slave   } tests/crosscheck/bench_peers.py
#   libcosim    - libcosimpy                             }
#   bare_c      - tests/fmus/bench/bare_loop.c (gcc -O2) }
# Goals (issue 6): exosim <= 2x bare C, fmpy >= 50x exosim, libcosim >= 300x exosim.
# Usage: bash ci/bench_master.sh   (needs target/venv: bash ci/venv.sh). The machine should be
# idle: the timings are wall-clock. Not a test: it prints, it does not fail on a missed goal.
set -euo pipefail
cd "$(dirname "$0")/.."
PY=target/venv/bin/python
[ -x "$PY" ] || { echo "no $PY: run bash ci/venv.sh first" >&2; exit 2; }

out=$(mktemp)
trap 'rm -f "$out"' EXIT
nice -n 10 cargo bench --quiet --bench master -- --summary | grep -E '^exosim instances=' | tee -a "$out"
nice -n 10 "$PY" tests/crosscheck/bench_peers.py | tee -a "$out"

"$PY" - "$out" <<'EOF'
import re, sys
ns = {}
for line in open(sys.argv[1]):
    m = re.match(r"^(\S+) instances=(\d+) steps=(\d+) ns_per_fmu_step=([0-9.]+)$", line.strip())
    if m:
        ns[(m.group(1), int(m.group(2)))] = float(m.group(4))
peers = ["exosim", "bare_c", "fmpy_python", "libcosim"]
missing = [(p, n) for p in peers for n in (1, 4) if (p, n) not in ns]
if missing:
    sys.exit(f"missing results: {missing}")
print()
print("| peer | ns per FMU-step, 1 instance | ns per FMU-step, 4 instances |")
print("|---|---:|---:|")
for p in peers:
    print(f"| {p} | {ns[(p, 1)]:.1f} | {ns[(p, 4)]:.1f} |")
print()
print("| ratio | 1 instance | 4 instances | goal |")
print("|---|---:|---:|---|")
for name, num, den, goal, ok in [
    ("exosim / bare C", "exosim", "bare_c", "<= 2", lambda r: r <= 2),
    ("fmpy / exosim", "fmpy_python", "exosim", ">= 50", lambda r: r >= 50),
    ("libcosim / exosim", "libcosim", "exosim", ">= 300", lambda r: r >= 300),
]:
    r = [ns[(num, n)] / ns[(den, n)] for n in (1, 4)]
    met = " and ".join("met" if ok(x) else "missed" for x in r)
    print(f"| {name} | {r[0]:.2f} | {r[1]:.2f} | {goal} ({met}) |")
EOF
