"""Shared fixtures of the Python module's tests (run by ctest: python:pytest)."""

import json
import os
import subprocess

import numpy as np
import pytest

import recoverdyn
from recoverdyn import _core

ROOT = _core.source_dir


def cli(*args, check=True):
    """The recoverdyn executable's (exit status, stdout, stderr)."""
    done = subprocess.run([recoverdyn._commands.cli_path()] + [str(a) for a in args], cwd=ROOT,
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if check and done.returncode != 0:
        raise AssertionError("recoverdyn %s: %s" % (" ".join(map(str, args)), done.stderr))
    return done.returncode, done.stdout, done.stderr


def cli_json(*args):
    return json.loads(cli(*args)[1])


def cli_message(*args):
    """The CLI's error message (stderr without the 'recoverdyn: ' prefix) and exit status."""
    rc, _, err = cli(*args, check=False)
    return rc, err.strip().splitlines()[-1][len("recoverdyn: "):]


def reference(robot_name, kernel, q, qd, x, parameters=None):
    """The C++ RobotModel's outputs per row (python/reference/kernel_values.cpp), as float64."""
    exe = os.environ.get("RECOVERDYN_REFERENCE")
    if not exe:
        pytest.skip("RECOVERDYN_REFERENCE (the C++ reference) is set by ctest")
    lines = ["robot " + robot_name]
    for name, value in (parameters or {}).items():
        lines.append("set %s %s" % (name, float(value).hex()))
    lines.append("kernel %s %d" % (kernel, len(q)))
    for row in np.hstack([q, qd, x]):
        lines.append(" ".join(float(v).hex() for v in row))
    done = subprocess.run([exe], input="\n".join(lines) + "\n", stdout=subprocess.PIPE, text=True, check=True)
    return np.array([[float.fromhex(v) for v in line.split()] for line in done.stdout.splitlines()])


def states(robot, n, seed=1):
    rng = np.random.default_rng(seed)
    return (rng.uniform(-2, 2, (n, robot.dof)), rng.uniform(-1, 1, (n, robot.dof)), rng.uniform(-1, 1, (n, robot.dof)))


@pytest.fixture(autouse=True)
def in_source_dir(monkeypatch):
    monkeypatch.chdir(ROOT)
