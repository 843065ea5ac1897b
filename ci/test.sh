#!/usr/bin/env bash
# Runs every test: Rust (cargo test) and the Python cross-checks (fmpy, C host, valgrind).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
for tool in gcc valgrind; do
  if ! command -v "$tool" >/dev/null; then
    echo "installing $tool" >&2
    (apt-get update -qq && apt-get install -y -qq "$tool") >&2
  fi
done
python="$(bash ci/venv.sh)"
echo "== exosim pack" >&2
cargo run --release -q -p exosim-cli -- pack --check
echo "== cargo test" >&2
cargo test --workspace
echo "== pytest" >&2
"$python" -m pytest tests/crosscheck -q
