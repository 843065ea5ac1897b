#!/usr/bin/env bash
# The main job: builds every FMU (Linux and Windows binaries) and system into dist/ (exosim pack), then runs the trunk-support
# exoskeleton of seed 004 (exosim demo): prints the peak hip torque with and without the
# exoskeleton and the reduction, and writes results/trunk_support.csv and results/trunk_support.png.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
bash ci/toolchains.sh build
cargo run --release -q -p exosim-cli -- pack
cargo run --release -q -p exosim-cli -- demo --system dist/trunk_support.ssp --out results
