"""A robot without built-in kernels is generated and compiled at load time (the run-time
compilation cache); the one slow test of the module (seconds the first time, cached after)."""

import numpy as np

import recoverdyn
from conftest import ROOT, states


def test_a_new_robot_compiles_at_load_time_and_matches_the_builtin_one(tmp_path):
    text = open(ROOT + "/robots/pd1991_fixed_2link.yaml").read()
    description = tmp_path / "python_test_arm.yaml"
    description.write_text(text.replace("robot: pd1991_fixed_2link", "robot: python_test_arm"))
    robot = recoverdyn.load(description)
    builtin = recoverdyn.load("pd1991_fixed_2link")
    assert not robot.builtin and robot.name == "python_test_arm" and robot.dof == 2
    q, qd, x = states(robot, 5)
    # The same description's code, compiled by the cache's compiler and flags: equal to rounding.
    assert np.allclose(robot.mass_matrix(q), builtin.mass_matrix(q), rtol=1e-14, atol=1e-14)
    assert np.allclose(robot.inverse_dynamics(q, qd, x), builtin.inverse_dynamics(q, qd, x), rtol=1e-13, atol=1e-13)
    robot.parameters["l2"] = 0.0
    builtin.parameters["l2"] = 0.0
    assert np.allclose(robot.mass_matrix(q), builtin.mass_matrix(q), rtol=1e-14, atol=1e-14)
