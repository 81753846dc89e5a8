"""analyze, derive, evaluate, linearize: the CLI's JSON as data; errors carry the CLI's messages."""

import numpy as np
import pytest

import recoverdyn
from conftest import cli_json, cli_message, states

FIXED = "robots/pd1991_fixed_2link.yaml"


def analysis(report):
    """An analyze report without its wall time ("seconds"), the one entry that differs per run."""
    return {k: v for k, v in report.items() if k != "seconds"}


def close(a, b, tol=1e-12):
    """Two JSON values equal, numbers to `tol` relative (evaluate's last bits vary per run on
    the free-floating models: its summation order is not fixed)."""
    if isinstance(a, dict):
        return a.keys() == b.keys() and all(close(a[k], b[k], tol) for k in a)
    if isinstance(a, list):
        return len(a) == len(b) and all(close(x, y, tol) for x, y in zip(a, b))
    if isinstance(a, float):
        return abs(a - b) <= tol * max(1.0, abs(b))
    return a == b


def test_analyze_equals_the_cli_json():
    report = recoverdyn.analyze(FIXED)
    assert report["schema"].startswith("recoverdyn.analyze/") and "seconds" in report
    assert analysis(report) == analysis(cli_json("analyze", FIXED, "--json"))
    expected = cli_json("analyze", FIXED, "--json", "--failed", "q1")
    assert analysis(recoverdyn.analyze(FIXED, failed=["q1"])) == analysis(expected)
    both = cli_json("analyze", FIXED, "--json", "--failed", "q1", "--failed", "q1,q2")
    assert analysis(recoverdyn.analyze(FIXED, failed=["q1", ("q1", "q2")])) == analysis(both)


def test_analyze_a_loaded_robot_with_changed_parameters():
    robot = recoverdyn.load(FIXED)
    default = analysis(cli_json("analyze", FIXED, "--json", "--failed", "q1"))
    assert analysis(recoverdyn.analyze(robot, failed="q1")) == default
    robot.parameters["l2"] = 0.0
    changed = analysis(cli_json("analyze", FIXED, "--json", "--failed", "q1", "--set", "l2=0.0"))
    assert changed != default
    assert analysis(recoverdyn.analyze(robot, failed="q1")) == changed
    assert analysis(recoverdyn.analyze("pd1991_fixed_2link", set={"l2": 0}, failed="q1")) == changed


def test_derive_gives_h_as_strings_and_sympy_text():
    result = recoverdyn.derive(FIXED)
    assert result["H"] == cli_json("derive", FIXED, "--json")["H"]
    assert result["H_sympy"][1][1] == "l2**2*m2+I2"
    assert "cos(q2)" in result["H_sympy"][0][1]
    sympy = pytest.importorskip("sympy")
    h12 = sympy.sympify(result["H_sympy"][0][1])
    values = {"l1": 0.5, "l2": 0.5, "r1": 0.5, "m2": 3, "I2": 0.25, "q2": 0.3}
    robot = recoverdyn.load(FIXED)
    H = robot.mass_matrix(np.array([0.0, 0.3]))
    assert abs(float(h12.subs({sympy.Symbol(k): v for k, v in values.items()})) - H[0, 1]) < 1e-14


def test_kernels_agree_with_cli_evaluate():
    # evaluate is the generator's own numeric evaluation (recursions or the symbolic model), a
    # different program from the generated kernels: equal to rounding, not bit for bit.
    for name in ("pd1991_fixed_2link", "pd1991_free_floating", "iiwa7_fixed"):
        robot = recoverdyn.load(name)
        q, qd, _ = states(robot, 1)
        j = recoverdyn.evaluate(robot, q=q[0], qd=qd[0])
        assert close(j, cli_json("evaluate", robot.description, "--json", "--q=" + ",".join(map(repr, q[0])),
                             "--qd=" + ",".join(map(repr, qd[0]))))
        scale = np.abs(j["H"]).max()
        assert np.allclose(robot.mass_matrix(q[0]), j["H"], rtol=0, atol=1e-12 * scale)
        assert np.allclose(robot.bias(q[0], qd[0]), j["bias"], rtol=0, atol=1e-12 * scale)
        assert abs(robot.kinetic_energy(q[0], qd[0]) - j["kinetic_energy"]) <= 1e-12 * scale
        assert np.allclose(robot.end_effector(q[0])[:len(j["end_effector"])], j["end_effector"], rtol=0, atol=1e-12)


def test_linearize_equals_the_cli_json():
    q = [0.0, 2.3]
    expected = cli_json("linearize", FIXED, "--json", "--q=0.0,2.3", "--failed", "q1")
    assert recoverdyn.linearize(FIXED, q=q, failed="q1") == expected
    scenario = "robots/scenarios/pd1991_fig2_recovery.yaml"
    assert recoverdyn.linearize(scenario, at=1.0) == cli_json("linearize", scenario, "--at", "1.0", "--json")


def test_errors_carry_the_cli_messages():
    rc, message = cli_message("analyze", FIXED, "--json", "--failed", "q9")
    assert rc == 2
    with pytest.raises(ValueError) as error:
        recoverdyn.analyze(FIXED, failed=["q9"])
    assert str(error.value) == message
    rc, message = cli_message("linearize", FIXED, "--json", "--q=1,2,3")
    with pytest.raises(ValueError) as error:
        recoverdyn.linearize(FIXED, q=[1, 2, 3])
    assert str(error.value) == message
    with pytest.raises(ValueError, match="no such robot description file"):
        recoverdyn.analyze("robots/missing.yaml")


def test_a_broken_description_fails_to_load_with_the_cli_message(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("robot: bad\ngeometry: planar\nbase: {mode: fixed}\nlinks:\n  - name: a\n    joint: q1\n    l: -1\n")
    rc, message = cli_message("compile", str(bad))
    assert rc == 2
    with pytest.raises(ValueError) as error:
        recoverdyn.load(bad)
    assert str(error.value) == message
