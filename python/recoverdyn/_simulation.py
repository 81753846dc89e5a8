"""recoverdyn.simulate: a scenario run on the runtime's simulator, its samples as NumPy columns."""

import json
import os
import tempfile

from . import _core


class Run:
    """One simulated scenario. run["q1"], run.t: columns named as `recoverdyn simulate`'s CSV;
    run.data: the (rows, columns) array; run.completed, run.stop_reason, run.status ("completed" or
    "stopped early", the CLI's exit status 0 or 3 as run.exit_status)."""

    def __init__(self, result):
        self.scenario = result["scenario"]
        self.robot = result["robot"]
        self.robot_file = result["robot_file"]
        self.controller = result["controller"]
        self.columns = list(result["columns"])
        self.data = result["data"]
        self.completed = bool(result["completed"])
        self.stop_reason = result["stop_reason"]
        self.rhs_evaluations = result["rhs_evaluations"]
        self.steps = result["steps"]
        self.wall_seconds = result["wall_seconds"]
        self._index = {name: k for k, name in enumerate(self.columns)}

    @property
    def status(self):
        return "completed" if self.completed else "stopped early"

    @property
    def exit_status(self):
        return 0 if self.completed else 3

    def __getitem__(self, name):
        if name not in self._index:
            raise KeyError("%s: no column '%s' (columns: %s)" % (self.scenario, name, ", ".join(self.columns)))
        return self.data[:, self._index[name]]

    def __getattr__(self, name):
        index = self.__dict__.get("_index", {})
        if name in index:
            return self.data[:, index[name]]
        raise AttributeError(name)

    def __contains__(self, name):
        return name in self._index

    def __len__(self):
        return self.data.shape[0]

    def keys(self):
        return list(self.columns)

    def to_csv(self):
        """The CSV text `recoverdyn simulate` writes for this run (%.12g)."""
        lines = [",".join(self.columns)]
        lines += [",".join(format(v, ".12g") for v in row) for row in self.data.tolist()]
        return "\n".join(lines) + "\n"

    def to_pandas(self):
        """A pandas DataFrame of the columns (needs pandas)."""
        try:
            import pandas
        except ImportError as error:
            raise ImportError("Run.to_pandas needs pandas (Debian: python3-pandas)") from error
        return pandas.DataFrame(self.data, columns=self.columns)

    def __repr__(self):
        return "<recoverdyn.Run %s: %d rows, %s%s>" % (self.scenario, len(self), self.status,
                                                      "" if self.completed else " at " + self.stop_reason)


def _compile_library(description):
    from ._commands import compile_robot
    return compile_robot(description)


def simulate(scenario, directory=None):
    """Runs a scenario: a file (robots/scenarios/*.yaml), or a dict with the same fields (its robot
    path relative to `directory`, default the current one)."""
    if isinstance(scenario, dict):
        spec = dict(scenario)
        spec.setdefault("scenario", "python")
        folder = os.fspath(directory) if directory is not None else os.getcwd()
        handle, path = tempfile.mkstemp(prefix=".recoverdyn_scenario_", suffix=".yaml", dir=folder)
        try:
            with os.fdopen(handle, "w") as out:
                json.dump(spec, out)  # JSON is YAML
            return Run(_core._simulate(path, _compile_library))
        finally:
            os.unlink(path)
    return Run(_core._simulate(os.fspath(scenario), _compile_library))
