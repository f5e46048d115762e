"""eodbench.units against what the built eodbench says: its files' maps and --list-effects."""

import json

import pytest

import eodbench
from conftest import load, run

pytestmark = pytest.mark.outputs


def test_metric_units_are_the_files_maps(outputs):
    # The package's table (for files without a map) says what a real run's maps say.
    for path in (outputs.tables, outputs.campaign / "summary.json"):
        metrics = load(path)["metrics"]
        assert metrics, path
        for key, entry in metrics.items():
            assert eodbench.units.METRIC_UNITS[key] == entry["unit"], (path.name, key)
    # Between them the two maps name every metric of the table (the pulses' in tables.json).
    named = set(load(outputs.tables)["metrics"]) | set(load(outputs.campaign / "summary.json")
                                                      ["metrics"])
    assert named == set(eodbench.units.METRIC_UNITS)


def test_effect_units_are_list_effects(eodbench_binary):
    effects = json.loads(run([eodbench_binary, "--list-effects", "--json"]).stdout)["effects"]
    assert {e["key"]: e["unit"] or "1" for e in effects} == eodbench.units.EFFECT_UNITS
