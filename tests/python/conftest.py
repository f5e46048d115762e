"""Fixtures of the reader's tests (tests/python/README.md): the real outputs of a small run.

ctest runs three parts, each a marker: `committed` (the committed reports), `outputs` (a small
run made here with the built eodbench: EODBENCH names it, EODBENCH_TEST_PLUGIN the test plugin
whose law throws) and `install` (`cmake --install` of EODBENCH_BUILD_DIR). Every test carries
exactly one of them, so that none is left out of every part.
"""

import json
import os
import pathlib
import subprocess
import types

import pytest

SOURCE = pathlib.Path(__file__).resolve().parents[2]
PARTS = {
    "committed": "reads the committed reports/ only",
    "outputs": "reads the outputs of a small run made with $EODBENCH",
    "install": "installs $EODBENCH_BUILD_DIR with cmake --install",
}


def pytest_configure(config):
    for name, what in PARTS.items():
        config.addinivalue_line("markers", f"{name}: {what}")


def pytest_collection_modifyitems(config, items):
    for item in items:
        parts = [m.name for m in item.iter_markers() if m.name in PARTS]
        if len(parts) != 1:
            raise pytest.UsageError(f"{item.nodeid}: carries {parts or 'no part'}; exactly one "
                                    f"of {', '.join(PARTS)} is needed")


def environment(name):
    value = os.environ.get(name, "")
    if not value:
        pytest.fail(f"{name} is not set (ctest sets it: ctest --test-dir build -R python.reader)")
    return value


def run(command, **kwargs):
    """Runs `command`; a failure fails the test with its output."""
    result = subprocess.run([str(c) for c in command], capture_output=True, text=True, **kwargs)
    if result.returncode != 0:
        pytest.fail(f"{' '.join(map(str, command))}: exit {result.returncode}\n{result.stdout}"
                    f"{result.stderr}")
    return result


def short_copy(source, destination, duration, keep_pulses_before=None):
    """A scenario of scenarios/ cut to `duration` s (its pulses before that kept), its model
    path made absolute: the same kind of run, in a fraction of the time."""
    scenario = json.loads((SOURCE / source).read_text(encoding="utf-8"))
    scenario.pop("$schema", None)
    scenario["duration"] = duration
    scenario["model"] = str((SOURCE / source).parent.joinpath(scenario["model"]).resolve())
    if keep_pulses_before is not None:
        scenario["disturbances"] = [d for d in scenario["disturbances"]
                                    if d["t"] < keep_pulses_before]
    destination.write_text(json.dumps(scenario, indent=1), encoding="utf-8")
    return destination


@pytest.fixture(scope="session")
def eodbench_binary():
    return environment("EODBENCH")


@pytest.fixture(scope="session")
def outputs(tmp_path_factory, eodbench_binary):
    """tables (2 s of exp1, the paper's; 5 s of the precision suite's knocks, one pulse) with
    --traces, and a sweep of 3 samples x pid, abftsmc, a labelled pid and the test plugin's law
    that throws (crashed rows), with a drawn number, a drawn per-joint value and a drawn string,
    and --traces."""
    root = tmp_path_factory.mktemp("outputs")
    exp1 = short_copy("scenarios/exp1.json", root / "exp1.json", 2)
    knocks = short_copy("scenarios/precision/knocks.json", root / "knocks.json", 5,
                        keep_pulses_before=4)
    eodbench = eodbench_binary
    run([eodbench, "tables", "--scenarios", exp1, knocks, "--out", root / "tables", "--traces",
         root / "tables" / "traces", "--jobs", "2"])
    campaign = root / "campaign.json"
    campaign.write_text(json.dumps({
        "scenarios": ["exp1.json"],
        "controllers": ["pid", "bad_throw", "abftsmc",
                        {"name": "pid", "label": "pid-soft", "params": {"kp": 200}}],
        "samples": 3, "seed": 4,
        "set": {"/plant/backlash_deg": 0},
        "vary": {"/payload_mass": {"uniform": [0, 5]},
                 "/plant/backlash_deg/1": {"uniform": [0, 0.5]},
                 "/sensors/mode": {"choice": ["ideal", "realistic"]}},
    }), encoding="utf-8")
    plugin = environment("EODBENCH_TEST_PLUGIN")
    run([eodbench, "sweep", "--campaign", campaign, "--out", root / "campaign", "--jobs", "2",
         "--plugin", plugin, "--traces"],
        env={**os.environ, "EODBENCH_PYTHON": "/nonexistent"})  # no figures: quicker
    return types.SimpleNamespace(tables=root / "tables" / "tables.json",
                                 traces=root / "tables" / "traces",
                                 campaign=root / "campaign", root=root)


def load(path):
    return json.loads(pathlib.Path(path).read_text(encoding="utf-8"))
