"""A file that is not what eodbench writes: FormatError, one line naming the file and the field."""

import json

import pytest

import eodbench
from conftest import SOURCE, load

pytestmark = pytest.mark.committed


def write(path, text):
    path.write_text(text, encoding="utf-8")
    return path


def raises(call, *parts):
    with pytest.raises(eodbench.FormatError) as error:
        call()
    message = str(error.value)
    assert "\n" not in message
    for part in parts:
        assert part in message, message
    return message


def test_tables_json(tmp_path):
    doc = load(SOURCE / "reports" / "tables.json")
    doc["experiments"]["exp2"]["pid"]["joints"][1]["rmse"] = "x"
    bad = write(tmp_path / "tables.json", json.dumps(doc))
    raises(lambda: eodbench.read_tables(bad), str(bad), "experiments.exp2.pid.joints[1].rmse",
           "expected a number or null", '"x"')
    del doc["sections"]
    raises(lambda: eodbench.read_tables(write(bad, json.dumps(doc))), "sections: missing")
    raises(lambda: eodbench.read_tables(write(bad, "{\"a\": ")), str(bad), "not JSON")
    raises(lambda: eodbench.read_tables(write(bad, "[1]")), "expected a JSON object")
    raises(lambda: eodbench.read_tables(tmp_path / "none.json"), "none.json", "cannot read")


def test_a_key_without_a_unit(tmp_path):
    doc = load(SOURCE / "reports" / "tables.json")
    doc["experiments"]["exp1"]["pid"]["joints"][0]["new_metric"] = 1.0
    bad = write(tmp_path / "tables.json", json.dumps(doc))
    raises(lambda: eodbench.read_tables(bad), "experiments.exp1.pid.joints[0].new_metric",
           "has no unit")


def test_runs_csv(tmp_path):
    header = ("run,sample,scenario,controller,/payload_mass,status,failed,rmse_q1,rmse_q2,"
              "rmse_q3,tool_rmse,reason\n")
    good = "0,0,exp2,pid,1.5,ok,0,1,2,3,4,\n"
    assert eodbench.read_runs(write(tmp_path / "runs.csv", header + good)).shape == (1, 12)
    raises(lambda: eodbench.read_runs(write(tmp_path / "runs.csv", header + good.replace(
        ",2,", ",two,"))), "runs.csv: line 2: rmse_q2: expected a number or an empty cell",
        '"two"')
    raises(lambda: eodbench.read_runs(write(tmp_path / "runs.csv", header + good.replace(
        "ok,0", "ok,2"))), "line 2: failed: expected 0 or 1")
    raises(lambda: eodbench.read_runs(write(tmp_path / "runs.csv", header + "0,0,exp2\n")),
           "line 2: 3 cells, expected 12")
    raises(lambda: eodbench.read_runs(write(tmp_path / "runs.csv", "a,b\n")), "line 1: expected")
    (tmp_path / "shards-only").mkdir()
    raises(lambda: eodbench.read_runs(tmp_path / "shards-only"), "shards-only/runs.csv",
           "no such file")
    raises(lambda: eodbench.read_runs(tmp_path / "none"), "none/runs.csv", "no such file")


def test_trace_csv(tmp_path):
    base = "t,qd1,qd2,qd3,q1,q2,q3,u1,u2,u3,dq1,dq2,dq3,qm1,qm2,qm3,dqm1,dqm2,dqm3,sample"
    row = ",".join(["0"] * 20)
    good = write(tmp_path / "good.csv", f"{base},pid.error1[rad]\n{row},0.5\n")
    assert eodbench.read_trace(good).attrs["units"]["pid.error1"] == "rad"
    raises(lambda: eodbench.read_trace(write(tmp_path / "a.csv", f"{base},error1\n{row},0\n")),
           "a.csv: line 1: column 21 (error1)", "<law>.<signal>[<unit>]")
    raises(lambda: eodbench.read_trace(write(tmp_path / "b.csv", "t,q1\n0,0\n")),
           "b.csv: line 1: expected a trace's columns")
    raises(lambda: eodbench.read_trace(write(tmp_path / "c.csv", f"{base}\n{row[:-1]}2\n")),
           "c.csv: sample: expected 0 or 1")
    raises(lambda: eodbench.read_trace(write(tmp_path / "d.csv", f"{base}\nx{row[1:]}\n")),
           "d.csv: not a trace CSV")


def test_summary_and_identification(tmp_path):
    raises(lambda: eodbench.read_summary(write(tmp_path / "summary.json", "{}")),
           "summary.json: campaign: missing")
    doc = load(SOURCE / "reports" / "identification.json")
    doc["fit"]["ours"] = [1, 2]
    bad = write(tmp_path / "identification.json", json.dumps(doc))
    raises(lambda: eodbench.read_identification(bad), "identification.json: fit.ours",
           "expected 6 numbers")
