#!/usr/bin/env bash
# Runs every test: Rust (cargo test) and the Python cross-checks (fmpy, libcosim, the C host on
# Linux, valgrind, and the C host built with mingw over the Windows binaries under wine).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
bash ci/toolchains.sh test
python="$(bash ci/venv.sh)"
echo "== exosim pack" >&2
cargo run --release -q -p exosim-cli -- pack --check
echo "== cargo test" >&2
cargo test --workspace
echo "== pytest" >&2
"$python" -m pytest tests/crosscheck -q
