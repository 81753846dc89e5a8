"""simulate: the scenario's run as NumPy columns, equal to the CLI's CSV."""

import pytest
import yaml

import recoverdyn
from conftest import cli

SCENARIO = "robots/scenarios/pd1991_fig2_recovery.yaml"


def test_simulate_equals_the_cli_csv(tmp_path):
    out = tmp_path / "run.csv"
    cli("simulate", SCENARIO, "-o", str(out), "-q")
    run = recoverdyn.simulate(SCENARIO)
    assert run.to_csv() == out.read_text()
    assert run.columns == out.read_text().splitlines()[0].split(",")
    assert run.completed and run.status == "completed" and run.exit_status == 0 and run.stop_reason == ""
    assert run.t[0] == 0.0 and len(run.t) == len(run) == run.data.shape[0]
    assert (run["q1"] == run.data[:, run.columns.index("q1")]).all()
    assert run.q1 is not None and "q2" in run
    with pytest.raises(KeyError, match="no column 'q9'"):
        run["q9"]


def test_a_scenario_as_a_dict_runs_like_its_file():
    with open(SCENARIO) as f:
        spec = yaml.safe_load(f)
    spec["scenario"] = "pd1991_fig2_recovery"
    run = recoverdyn.simulate(spec, directory="robots/scenarios")
    assert run.to_csv() == recoverdyn.simulate(SCENARIO).to_csv()


def test_to_pandas():
    pandas = pytest.importorskip("pandas")
    frame = recoverdyn.simulate(SCENARIO).to_pandas()
    assert isinstance(frame, pandas.DataFrame) and list(frame.columns)[0] == "t"


def test_scenario_errors_are_value_errors_with_the_cli_message(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("robot: ../../robots/pd1991_fixed_2link.yaml\nduration: -1\n")
    rc, _, err = cli("simulate", str(bad), "-o", str(tmp_path / "x.csv"), check=False)
    assert rc == 2
    with pytest.raises(ValueError) as error:
        recoverdyn.simulate(bad)
    assert "recoverdyn: " + str(error.value) == err.strip().splitlines()[-1]
