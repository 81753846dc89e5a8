"""recoverdyn from Python: kernels on NumPy arrays, analysis as data, simulations as arrays.

    import recoverdyn
    robot = recoverdyn.load("robots/iiwa7_free_floating.yaml")
    H = robot.mass_matrix(q)                  # (dof,) -> (dof, dof); (N, dof) -> (N, dof, dof)
    robot.parameters["l2"] = 0.0              # later calls use the new value
    report = recoverdyn.analyze(robot, failed=["q1"])   # the `analyze --json` object
    run = recoverdyn.simulate("robots/scenarios/pd1991_fig2_recovery.yaml")

The kernels are the runtime's RobotModel (C++, recoverdyn._core); analyze, derive, evaluate,
linearize and the run-time compilation of a robot run the recoverdyn executable, so their data
is the CLI's JSON. docs/python.md lists the API.
"""

from ._core import Robot, builtin_robots
from ._robot import ParameterError, Parameters, load
from ._commands import analyze, compile_robot, derive, evaluate, linearize, sympy_text
from ._simulation import Run, simulate

__all__ = [
    "Robot", "Parameters", "ParameterError", "load", "builtin_robots",
    "analyze", "derive", "evaluate", "linearize", "compile_robot", "sympy_text",
    "simulate", "Run",
]
