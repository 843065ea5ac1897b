"""Rewrites the FMU interface tables in README.md from `exosim list --tables` (the test
readme_interface_tables_are_up_to_date checks they match). Usage: python3 ci/readme_tables.py"""
import re
import subprocess
from pathlib import Path

root = Path(__file__).resolve().parents[1]
out = subprocess.run(["cargo", "run", "--release", "-q", "-p", "exosim-cli", "--", "list", "--tables"],
                     cwd=root, check=True, capture_output=True, text=True).stdout
tables = {}
for block in re.split(r"^(?=\w+ \(crate )", out, flags=re.M):
    if block.strip():
        head, _, body = block.partition("\n")
        tables[head.split()[0]] = body.strip("\n")
readme = (root / "README.md").read_text()
for model, table in tables.items():
    heading = re.search(rf"^### {model} \(", readme, flags=re.M)
    assert heading, model
    start = readme.index("| name | causality |", heading.end())
    end = start
    lines = readme[start:].split("\n")
    n = next(i for i, line in enumerate(lines) if not line.startswith("|"))
    end = start + len("\n".join(lines[:n]))
    readme = readme[:start] + table.strip() + readme[end:]
(root / "README.md").write_text(readme)
print("tables updated:", ", ".join(tables))
