"""read_summary against summary.json read with json alone."""

import re

import pandas as pd
import pytest

import eodbench
from conftest import load
from expected import same

STATISTICS = ["n", "mean", "std", "median", "p5", "p95", "worst", "cvar95"]


def flat(block, prefix=""):
    out = {}
    for key, value in block.items():
        if isinstance(value, dict):
            out.update(flat(value, f"{prefix}{key}_"))
        else:
            out[f"{prefix}{key}"] = value
    return out


@pytest.mark.outputs
def test_every_statistic_of_summary_json(outputs):
    doc = load(outputs.campaign / "summary.json")
    summary = eodbench.read_summary(outputs.campaign)
    units = {key: entry["unit"] for key, entry in doc["metrics"].items()}
    score = doc["campaign"]["score"]

    cells = {}
    for row in summary.cells.to_dict("records"):
        joint = None if row["joint"] is pd.NA else int(row["joint"])
        key = (row["scenario"], row["controller"], row["metric"], joint)
        assert key not in cells
        cells[key] = row
    expected = 0
    for cell in doc["cells"]:
        where = (cell["scenario"], cell["controller"])
        entries = [("score", None, cell["score"], units[score])]
        for key, stats in cell["metrics"].items():
            match = re.fullmatch(r"(.+)_q([123])", key)
            metric, joint = (match[1], int(match[2])) if match else (key, None)
            entries.append((metric, joint, stats, units[metric]))
        for metric, joint, stats, unit in entries:
            row = cells[where + (metric, joint)]
            assert row["unit"] == unit
            for s in STATISTICS:
                assert same(row[s], stats[s]), (where, metric, joint, s)
            expected += 1
        failures = summary.failures[(summary.failures.scenario == cell["scenario"]) &
                                    (summary.failures.controller == cell["controller"])]
        assert len(failures) == 1
        got = failures.iloc[0]
        for key in ("runs", "invalid", "diverged", "failures"):
            assert got[key] == cell[key]
        for key, column in (("share", "failure_share"), ("low", "failure_share_low"),
                            ("high", "failure_share_high"), ("k", "failure_share_k"),
                            ("n", "failure_share_n")):
            assert got[column] == cell["failure_share"][key]
    assert len(summary.cells) == expected
    assert len(summary.failures) == len(doc["cells"])

    assert len(summary.pairs) == len(doc["pairs"])
    blocks = 0
    for i, pair in enumerate(doc["pairs"]):
        got = summary.pairs.iloc[i]
        assert (got["scenario"], got["a"], got["b"]) == (pair["scenario"], pair["a"], pair["b"])
        for share in ("a_beats_b", "a_beats_b_finished"):
            assert got[share] == pair[share]["share"]
            for key in ("low", "high", "k", "n"):
                assert got[f"{share}_{key}"] == pair[share][key]
        for block in pair["paired"]:
            row = summary.paired.iloc[blocks].to_dict()
            want = {"scenario": pair["scenario"], "a": pair["a"], "b": pair["b"], **flat(block)}
            assert set(row) == set(want)
            for key, value in want.items():
                assert same(row[key], value), (i, block["metric"], key)
            # Its unit is the block's own, which is its metric's in the "metrics" map.
            assert row["unit"] == units[block["metric"]]
            blocks += 1
    assert blocks == len(summary.paired) > 0

    assert summary.campaign == doc["campaign"]
    assert summary.scenarios == doc["scenarios"] and summary.controllers == doc["controllers"]
    assert summary.vary == doc["vary"] and summary.metrics == doc["metrics"]
    assert summary.paired_settings == doc["paired_settings"]
    assert summary.provenance == doc["provenance"]
    # The same from the file's own path.
    again = eodbench.read_summary(outputs.campaign / "summary.json")
    assert again.cells.equals(summary.cells) and again.paired.equals(summary.paired)
