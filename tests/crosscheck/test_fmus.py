"""Every packed FMU: fmpy validation with zero problems, a binary that links only the C runtime
and exports only the fmi2* functions, and the checked-in modelDescription.xml inside."""
import subprocess
import zipfile

import pytest
from fmpy.validation import validate_fmu

from conftest import ROOT, require_tool

# Every FMU with a checked-in model description (the Rust test keeps that list complete).
MODELS = sorted(p.stem for p in (ROOT / "modelDescription").glob("*.xml"))
assert MODELS, "no modelDescription/*.xml"
ALLOWED = ("linux-vdso", "libc.so", "libm.so", "libgcc_s.so", "libpthread.so", "libdl.so", "ld-linux",
           "/lib64/ld-linux")


@pytest.mark.parametrize("model", MODELS)
def test_fmpy_validates_with_no_problem(packed, model):
    assert validate_fmu(str(packed / f"{model}.fmu")) == []


@pytest.mark.parametrize("model", MODELS)
def test_binary_links_only_the_c_runtime_and_exports_only_fmi2(packed, model, tmp_path):
    with zipfile.ZipFile(packed / f"{model}.fmu") as z:
        z.extract(f"binaries/linux64/{model}.so", tmp_path)
    so = tmp_path / "binaries" / "linux64" / f"{model}.so"
    out = subprocess.run([require_tool("ldd"), str(so)], capture_output=True, text=True, check=True).stdout
    libs = [line.split()[0] for line in out.splitlines() if line.strip()]
    assert libs, out
    bad = [lib for lib in libs if not lib.startswith(ALLOWED)]
    assert not bad, f"unexpected dependencies {bad}:\n{out}"
    nm = subprocess.run([require_tool("nm"), "-D", "--defined-only", str(so)], capture_output=True, text=True,
                        check=True).stdout
    exported = [line.split()[-1] for line in nm.splitlines() if line.strip()]
    assert sorted(exported) == sorted(s for s in exported if s.startswith("fmi2")), exported
    assert len(exported) == 44, exported


@pytest.mark.parametrize("model", MODELS)
def test_model_description_in_fmu_is_the_checked_in_one(packed, model):
    with zipfile.ZipFile(packed / f"{model}.fmu") as z:
        inside = z.read("modelDescription.xml").decode()
        names = z.namelist()
        html = z.read("documentation/index.html").decode()
    assert inside == (ROOT / "modelDescription" / f"{model}.xml").read_text()
    assert f"binaries/linux64/{model}.so" in names
    assert f"<h1>{model}</h1>" in html and "<table>" in html
