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
[[ "$rounds" =~ ^[1-9][0-9]*$ ]] || { echo "rounds must be a positive integer, not $rounds" >&2; exit 2; }
PY=target/venv/bin/python
[ -x "$PY" ] || { echo "no $PY: run bash ci/venv.sh first" >&2; exit 2; }
headers=$("$PY" -c 'import fmpy, os; print(os.path.join(os.path.dirname(fmpy.__file__), "c-code"))')
cargo build --quiet --release -p pid_controller -p hydraulic_cylinder --features fmu
host=target/cs_step_host
# The host's own flags, shared with its test (tests/crosscheck/test_c_host.py).
read -ra flags < tests/fmus/bench/cs_step_host.flags
gcc -std=c99 "${flags[@]}" -Wall -Wextra -Werror -I"$headers" \
  tests/fmus/bench/cs_step_host.c -o "$host" -ldl -lm

# The guid and the value references of the named variables, from modelDescription/<model>.xml.
lookup() {
  "$PY" - "$@" <<'PYEOF'
import sys
import xml.etree.ElementTree as ET
model, names = sys.argv[1], sys.argv[2:]
root = ET.parse(f"modelDescription/{model}.xml").getroot()
vrs = {v.get("name"): v.get("valueReference") for v in root.iter("ScalarVariable")}
missing = [n for n in names if n not in vrs]
if missing:
    sys.exit(f"no variables {missing} in modelDescription/{model}.xml")
print(root.get("guid"), *(vrs[n] for n in names))
PYEOF
}
# Looked up first, read apart after: a failed lookup stops the script (set -e).
pid_vars=$(lookup PidController u_s u_m y yMax k)
cylinder_vars=$(lookup HydraulicCylinder u x v F)
read -r pid_guid u_s u_m y y_max k <<< "$pid_vars"
read -r cylinder_guid u x v f <<< "$cylinder_vars"
pid=(target/release/libpid_controller.so pid "$pid_guid" "$u_s,$u_m" "$y" "$y_max=1e6,$k=2" 1000000)
cylinder=(target/release/libhydraulic_cylinder.so cylinder "$cylinder_guid" "$u,$x,$v" "$f" - 100000)
for _ in $(seq "$rounds"); do
  "$host" "${pid[@]}"
  "$host" "${cylinder[@]}"
done
