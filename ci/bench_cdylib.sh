#!/usr/bin/env bash
# The 1 ms co-simulation step of the shipped FMU binaries (the cdylibs a user's tool loads) under
# a bare C host, beside `cargo bench --bench cs_step`, whose C ABI rows call the same exported
# functions linked into the bench binary (tests/fmus/bench/cs_step_host.c; the bench's motions and
# parameters). Prints one line per model and round: `cdylib <model>: X us per step (best of ...)`.
# Usage: bash ci/bench_cdylib.sh [rounds = 3] (needs target/venv for the FMI headers: bash
# ci/venv.sh). Not a test: wall-clock timings, to be read beside criterion's from the same hour.
set -euo pipefail
cd "$(dirname "$0")/.."
rounds=${1:-3}
PY=target/venv/bin/python
[ -x "$PY" ] || { echo "no $PY: run bash ci/venv.sh first" >&2; exit 2; }
headers=$("$PY" -c 'import fmpy, os; print(os.path.join(os.path.dirname(fmpy.__file__), "c-code"))')
cargo build --quiet --release -p pid_controller -p hydraulic_cylinder --features fmu
host=target/cs_step_host
gcc -std=c99 -D_POSIX_C_SOURCE=200809L -O2 -Wall -Wextra -Werror -I"$headers" \
  tests/fmus/bench/cs_step_host.c -o "$host" -ldl -lm

# guid and the value references of the named variables, from modelDescription/<model>.xml
guid() { grep -o 'guid="[^"]*"' "modelDescription/$1.xml" | head -1 | cut -d'"' -f2; }
vr() { grep -o "name=\"$2\" valueReference=\"[0-9]*\"" "modelDescription/$1.xml" | grep -o '[0-9]*"$' | tr -d '"'; }

pid=(target/release/libpid_controller.so pid "$(guid PidController)"
  "$(vr PidController u_s),$(vr PidController u_m)" "$(vr PidController y)"
  "$(vr PidController yMax)=1e6,$(vr PidController k)=2" 1000000)
cylinder=(target/release/libhydraulic_cylinder.so cylinder "$(guid HydraulicCylinder)"
  "$(vr HydraulicCylinder u),$(vr HydraulicCylinder x),$(vr HydraulicCylinder v)"
  "$(vr HydraulicCylinder F)" - 100000)
for _ in $(seq "$rounds"); do
  "$host" "${pid[@]}"
  "$host" "${cylinder[@]}"
done
