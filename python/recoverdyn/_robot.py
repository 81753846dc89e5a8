"""recoverdyn.load and the dict-like view of a robot's design parameters."""

import os
from collections.abc import MutableMapping

from . import _core


class ParameterError(KeyError, ValueError):
    """A name that is not a design parameter of the robot (both a KeyError and a ValueError)."""

    def __str__(self):
        return str(self.args[0]) if self.args else ""


class Parameters(MutableMapping):
    """robot.parameters: the design parameters (the description's symbols) and their current
    values; setting one changes every later kernel call of this robot (RobotModel::set_parameter)."""

    def __init__(self, robot):
        self._robot = robot

    def _index(self, name):
        names = self._robot._parameter_names()
        if name not in names:
            raise ParameterError("robot '%s' has no design parameter '%s' (parameters: %s)"
                                 % (self._robot.name, name, ", ".join(names) or "none"))
        return names.index(name)

    def __getitem__(self, name):
        return self._robot._parameter_values()[self._index(name)]

    def __setitem__(self, name, value):
        self._index(name)
        try:
            value = float(value)
        except (TypeError, ValueError):
            raise ValueError("parameters['%s']: expected a number, got %r" % (name, value)) from None
        self._robot._set_parameter(name, value)

    def __delitem__(self, name):
        raise TypeError("design parameters cannot be removed; reset one with robot.parameters.reset(name)")

    def __iter__(self):
        return iter(self._robot._parameter_names())

    def __len__(self):
        return len(self._robot._parameter_names())

    def defaults(self):
        """The description's default values."""
        return dict(zip(self._robot._parameter_names(), self._robot._parameter_defaults()))

    def reset(self, name=None):
        """Back to the description's default (one parameter, or all)."""
        for key, value in self.defaults().items():
            if name is None or key == name:
                self[key] = value

    def __repr__(self):
        return "Parameters(%r)" % dict(self.items())


def _parameters(robot):
    return Parameters(robot)


def _set_parameters(robot, values):
    view = Parameters(robot)
    for key, value in dict(values).items():
        view[key] = value


_core.Robot.parameters = property(_parameters, _set_parameters, doc=Parameters.__doc__)


def _builtin_description(name):
    path = os.path.join(_core.source_dir, "robots", name + ".yaml")
    return path if os.path.isfile(path) else ""


def load(robot, quiet=True):
    """A robot by description file (.yaml, .urdf, overlays) or by the name of a built-in robot.

    A description whose `robot:` name is built in (generated/) uses the built-in kernels, as
    `recoverdyn simulate` does; any other robot (and every bare URDF) is generated and compiled
    at load time through the run-time compilation cache (`recoverdyn compile`; seconds to
    minutes the first time, a library load afterwards)."""
    if isinstance(robot, _core.Robot):
        return robot
    text = os.fspath(robot)
    if os.path.isfile(text):
        path = os.path.abspath(text)
        name = None if path.endswith(".urdf") else _core._description_name(path)
        if name:
            builtin = _core.Robot._builtin(name, path)
            if builtin is not None:
                return builtin
        from ._commands import compile_robot
        return _core.Robot._from_library(compile_robot(path, quiet=quiet), path)
    builtin = _core.Robot._builtin(text, _builtin_description(text))
    if builtin is not None:
        return builtin
    raise ValueError("%s: no such robot description file, and no built-in robot of that name (built in: %s)"
                     % (text, ", ".join(_core.builtin_robots())))
