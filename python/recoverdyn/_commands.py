"""The generator's commands as data: analyze, derive, evaluate, linearize and compile run the
recoverdyn executable (the one this module was built with, or $RECOVERDYN_CLI) and return its
JSON as dicts and lists. An input error (exit status 2) is a ValueError with the CLI's message
("file:line: field: reason"); any other failure a RuntimeError."""

import json
import os
import re
import subprocess

from . import _core


def cli_path():
    """The recoverdyn executable the commands run."""
    return os.environ.get("RECOVERDYN_CLI") or _core.cli_path


def _message(stderr):
    lines = [line for line in stderr.strip().splitlines() if line.strip()]
    for line in reversed(lines):
        if line.startswith("recoverdyn: "):
            return line[len("recoverdyn: "):]
    return lines[-1] if lines else "no message"


def run_cli(args, quiet=True):
    """Runs `recoverdyn ARGS...` and returns its standard output."""
    try:
        done = subprocess.run([cli_path()] + [str(a) for a in args], stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, text=True)
    except OSError as error:
        raise RuntimeError("cannot run the recoverdyn executable %s (%s); set RECOVERDYN_CLI to it"
                           % (cli_path(), error)) from None
    if not quiet and done.stderr:
        print(done.stderr, end="")
    if done.returncode == 0:
        return done.stdout
    if done.returncode == 2:
        raise ValueError(_message(done.stderr))
    raise RuntimeError("recoverdyn %s: exit status %d: %s" % (args[0], done.returncode, _message(done.stderr)))


def _description(robot_or_path):
    """(description file, --set items of the robot's changed parameters)."""
    if isinstance(robot_or_path, _core.Robot):
        robot = robot_or_path
        if not robot.description:
            raise ValueError("robot '%s' has no description file (load it from one)" % robot.name)
        defaults = robot.parameters.defaults()
        changed = ["%s=%r" % (k, v) for k, v in robot.parameters.items() if v != defaults[k]]
        return robot.description, changed
    text = os.fspath(robot_or_path)
    if os.path.isfile(text):
        return text, []
    from ._robot import _builtin_description
    path = _builtin_description(text)
    if path:
        return path, []
    raise ValueError("%s: no such robot description file, and no built-in robot of that name" % text)


def _set_args(changed, overrides):
    items = list(changed)
    if isinstance(overrides, dict):
        items += ["%s=%s" % (k, v if isinstance(v, str) else repr(v)) for k, v in overrides.items()]
    elif overrides:
        items += [overrides] if isinstance(overrides, str) else list(overrides)
    args = []
    for item in items:
        args += ["--set", item]
    return args


def _values(name, values):
    if values is None:
        return []
    return ["--%s=%s" % (name, ",".join(repr(float(v)) for v in values))]


def _failed_args(failed):
    if failed is None:
        return []
    if isinstance(failed, str):
        failed = [failed]
    args = []
    for one in failed:
        args += ["--failed", one if isinstance(one, str) else ",".join(one)]
    return args


def analyze(robot_or_path, failed=None, set=None, max_work=None, figures=None):
    """`recoverdyn analyze --json` as a dict (schema recoverdyn.analyze/1). failed: a name, or a
    list whose items are one failure each ("q1", or ("q1", "q2") / "q1,q2" for a joint pair);
    None: each joint alone. A Robot's changed parameters are passed as --set (exact decimals)."""
    path, changed = _description(robot_or_path)
    args = ["analyze", path, "--json"] + _failed_args(failed) + _set_args(changed, set)
    if max_work is not None:
        args.append("--max-work=%d" % max_work)
    if figures is not None:
        args += ["--figures", os.fspath(figures)]
    return json.loads(run_cli(args))


_TRIG = re.compile(r"\b([cs])(\d+)\b")


def sympy_text(expression, coordinates=None):
    """recoverdyn's expression text (cN = cos(qN), sN = sin(qN), ^) as SymPy-parsable text."""
    by_index = {}
    for name in coordinates or []:
        digits = re.search(r"(\d+)$", name)
        if digits:
            by_index.setdefault(digits.group(1), name)

    def trig(match):
        name = by_index.get(match.group(2), "q" + match.group(2))
        return "%s(%s)" % ("cos" if match.group(1) == "c" else "sin", name)

    return _TRIG.sub(trig, expression).replace("^", "**")


def derive(robot_or_path, set=None, max_nodes=None):
    """`recoverdyn derive --json` as a dict: H entries (and the Christoffel symbols) as strings,
    plus "H_sympy", the same entries as SymPy-parsable text (sympy.sympify(text))."""
    path, changed = _description(robot_or_path)
    args = ["derive", path, "--json"] + _set_args(changed, set)
    if max_nodes is not None:
        args.append("--max-nodes=%d" % max_nodes)
    result = json.loads(run_cli(args))
    coordinates = result.get("coordinates", [])
    if "H" in result:
        result["H_sympy"] = [[sympy_text(e, coordinates) for e in row] for row in result["H"]]
    return result


def evaluate(robot_or_path, q=None, qd=None, qdd=None, tau=None, derivatives=False, set=None):
    """`recoverdyn evaluate --json` at one state (the generator's own evaluation, independent of
    the generated kernels) as a dict."""
    path, changed = _description(robot_or_path)
    args = (["evaluate", path, "--json"] + _values("q", q) + _values("qd", qd) + _values("qdd", qdd)
            + _values("tau", tau) + (["--derivatives"] if derivatives else []) + _set_args(changed, set))
    return json.loads(run_cli(args))


def linearize(robot_or_path, q=None, qd=None, tau=None, failed=None, set=None, at=None):
    """`recoverdyn linearize --json` as a dict: A, B of x = (q, qd) at one state with the failed
    joints' inputs removed, eigenvalues, Kalman singular values and rank. failed: names. With a
    scenario file and at=T: the scenario simulated to T, plus its closed loop (`--at T`)."""
    path, changed = _description(robot_or_path)
    if isinstance(failed, str):
        failed = [failed]
    args = (["linearize", path, "--json"] + _values("q", q) + _values("qd", qd) + _values("tau", tau)
            + [a for name in (failed or []) for a in ("--failed", name)] + _set_args(changed, set)
            + ([] if at is None else ["--at=%r" % float(at)]))
    return json.loads(run_cli(args))


def compile_robot(description, quiet=True):
    """Generates and compiles a robot into the run-time compilation cache (`recoverdyn compile`;
    found there when already built) and returns its library's path."""
    path = os.path.abspath(os.fspath(description))
    args = ["compile", path, "--print-library"] + (["--quiet"] if quiet else [])
    return run_cli(args, quiet=quiet).strip().splitlines()[-1]
