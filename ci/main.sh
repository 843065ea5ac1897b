#!/usr/bin/env bash
# The main job: builds every FMU into dist/ and prints their interfaces.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
cargo run --release -q -p exosim-cli -- pack
cargo run --release -q -p exosim-cli -- list --tables
