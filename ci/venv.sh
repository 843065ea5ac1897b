#!/usr/bin/env bash
# Creates target/venv with the pinned Python tools (idempotent) and prints its python.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
venv="$root/target/venv"
py="$(command -v python3.11 || command -v python3)"
if [ ! -x "$venv/bin/python" ]; then
  mkdir -p "$root/target"
  "$py" -m venv "$venv" >&2
fi
stamp="$venv/.requirements"
if ! cmp -s "$root/ci/requirements.txt" "$stamp" 2>/dev/null; then
  "$venv/bin/python" -m pip install --quiet --disable-pip-version-check -r "$root/ci/requirements.txt" >&2
  cp "$root/ci/requirements.txt" "$stamp"
fi
echo "$venv/bin/python"
