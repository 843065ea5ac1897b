"""Seed 000, the hydraulic squat-to-stand system (systems/squat_hydraulic.ssd, packed into
dist/squat_hydraulic.ssp): the same FMUs run by an fmpy-scripted Gauss-Seidel master
(FMU2Slave, exosim's initialization and the documented order) reproduce exosim's trajectories.
The seed's own checks (quasi-static forces at rest, strokes) are in tests/squat_hydraulic.rs."""
import pytest

from test_trunk_support import fmpy_gauss_seidel, read_csv, rel_diff, exosim

STOP = 5.0
COMPARED = ["cyl1.F", "cyl2.F", "cyl3.F", "cyl1.p_A", "cyl2.p_A", "cyl3.p_A", "cyl1.p_B", "cyl2.p_B", "cyl3.p_B",
            "cyl1.x", "cyl2.x", "cyl3.x", "body.ankle.q", "body.knee.q", "body.hip.q"]


@pytest.fixture(scope="module")
def system(packed):
    ssp = packed / "squat_hydraulic.ssp"
    assert ssp.is_file(), "exosim pack did not write dist/squat_hydraulic.ssp"
    return ssp


def test_fmpy_gauss_seidel_loop_reproduces_exosim(exosim_cli, system, tmp_path):
    """Gauss-Seidel (the .ssd recommends the iterative scheme; Gauss-Seidel is what the loop below
    writes out) at H = 1 ms for 5 s; order: the body first (its actuator force inputs feed
    no connected output directly), then the reference body, then each cylinder before its
    controller (the controller's output depends directly on the joint angle and the feed-forward,
    the cylinder's force on its rod position and speed). Every compared signal within 1e-8 of its
    range (measured 0: the same binaries, the same calls)."""
    out = tmp_path / "gs.csv"
    p = exosim(exosim_cli, "run", system, "--algorithm", "gauss-seidel", "--vars", ",".join(COMPARED),
               "--output", out)
    order = ["body", "reference", "cyl1", "pid1", "cyl2", "pid2", "cyl3", "pid3"]
    assert f"order {' -> '.join(order)}" in p.stderr, p.stderr
    e = read_csv(out)
    f = fmpy_gauss_seidel(system, order, tmp_path, compared=COMPARED, stop=STOP)
    worst = 0.0
    for name in COMPARED:
        d = rel_diff(f[name], e[name])
        worst = max(worst, d)
        assert d <= 1e-8, (name, d)
    print(f"fmpy Gauss-Seidel loop vs exosim (squat): worst {worst:.3g} of the range")
