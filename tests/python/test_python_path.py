"""One Python (README.md, "One Python"): EODBENCH_PYTHON, else /usr/bin/python3, else python3, for
scripts/python.sh, for the eodbench verbs that start Python, and for every script and test."""

import json
import os
import pathlib
import re
import subprocess

import pytest

from conftest import SOURCE, run

pytestmark = pytest.mark.outputs
DEFAULT = "/usr/bin/python3" if os.access("/usr/bin/python3", os.X_OK) else "python3"


def chosen(value):
    """The Python scripts/python.sh runs with EODBENCH_PYTHON=value (None: unset)."""
    env = {k: v for k, v in os.environ.items() if k != "EODBENCH_PYTHON"}
    if value is not None:
        env["EODBENCH_PYTHON"] = value
    sourced = subprocess.run(["bash", "-c", f'source "{SOURCE}/scripts/python.sh"; '
                              'printf %s "$EODBENCH_PYTHON"'], env=env, capture_output=True,
                             text=True, check=True).stdout
    return sourced


def wrapper(tmp_path):
    """A Python that notes each call in calls.txt, then runs the default one."""
    log = tmp_path / "calls.txt"
    script = tmp_path / "python"
    script.write_text(f'#!/bin/sh\necho "$@" >> "{log}"\nexec {DEFAULT} "$@"\n', encoding="utf-8")
    script.chmod(0o755)
    return script, log


def test_the_helper_follows_the_rule(tmp_path):
    assert chosen(None) == DEFAULT
    assert chosen("") == DEFAULT  # empty is unset
    script, log = wrapper(tmp_path)
    assert chosen(str(script)) == str(script)
    env = {**os.environ, "EODBENCH_PYTHON": str(script)}
    out = run(["bash", SOURCE / "scripts" / "python.sh", "-c", "print(6 * 7)"], env=env).stdout
    assert out == "42\n" and log.read_text(encoding="utf-8") == "-c print(6 * 7)\n"


def sweep(eodbench, tmp_path, name, python):
    campaign = tmp_path / "campaign.json"
    scenario = json.loads((SOURCE / "scenarios" / "exp1.json").read_text(encoding="utf-8"))
    scenario.update(duration=1, model=str(SOURCE / "models" / "eod3.xml"))
    (tmp_path / "exp1.json").write_text(json.dumps(scenario), encoding="utf-8")
    campaign.write_text(json.dumps({"scenarios": ["exp1.json"], "controllers": ["pid", "ctpd"],
                                    "samples": 2, "seed": 1,
                                    "vary": {"/payload_mass": {"uniform": [0, 1]}}}),
                        encoding="utf-8")
    env = {k: v for k, v in os.environ.items() if k != "EODBENCH_PYTHON"}
    if python is not None:
        env["EODBENCH_PYTHON"] = python
    return subprocess.run([eodbench, "sweep", "--campaign", str(campaign), "--out",
                           str(tmp_path / name), "--jobs", "1"], env=env, capture_output=True,
                          text=True)


def have_matplotlib():
    return subprocess.run([DEFAULT, "-c", "import matplotlib"], capture_output=True).returncode == 0


def test_sweep_draws_its_figures_with_eodbench_python(eodbench_binary, tmp_path):
    if not have_matplotlib():
        pytest.skip(f"{DEFAULT} has no matplotlib (apt-get install python3-matplotlib)")
    script, log = wrapper(tmp_path)
    result = sweep(eodbench_binary, tmp_path, "a", str(script))
    assert result.returncode == 0, result.stderr
    assert "campaign_figures.py" in log.read_text(encoding="utf-8")
    assert list((tmp_path / "a" / "figures").glob("*.png"))
    # Empty is unset: the default Python draws them.
    result = sweep(eodbench_binary, tmp_path, "b", "")
    assert result.returncode == 0 and list((tmp_path / "b" / "figures").glob("*.png")), (
        result.stderr)


def test_a_python_that_cannot_run_is_named(eodbench_binary, tmp_path):
    result = sweep(eodbench_binary, tmp_path, "c", "/nonexistent/python3")
    assert result.returncode == 0, result.stderr
    assert "/nonexistent/python3 cannot draw the figures" in result.stderr
    assert "no figures" in result.stderr and (tmp_path / "c" / "runs.csv").is_file()


# A command that runs a Python: python3 or /usr/bin/python3 as a word, outside comments.
PYTHON_COMMAND = re.compile(r"""(^|[\s"'(=])(/usr/bin/)?python3?(?=[\s"')]|$)""")
# Where the rule itself lives, and files that only name Python in text.
OWNERS = {"scripts/python.sh", "bench/cli/sweep_command.cc"}


def test_every_script_and_test_goes_through_the_rule():
    files = [p for pattern in ("scripts/**/*.sh", "scripts/slurm/*", ".ci/run", "tests/**/*.sh",
                               "tests/**/CMakeLists.txt", "tests/**/*.cmake", "tests/**/*.cc",
                               "cmake/*.cmake", "CMakeLists.txt", "bench/**/*.cc")
             for p in SOURCE.glob(pattern) if p.is_file()]
    assert len(files) > 50
    offenders = []
    for path in files:
        relative = str(path.relative_to(SOURCE))
        if relative in OWNERS:
            continue
        for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), start=1):
            code = line.split("//")[0] if path.suffix in (".cc", ".h") else line.split("#")[0]
            # Setting EODBENCH_PYTHON is choosing by the rule, not around it.
            code = re.sub(r"EODBENCH_PYTHON=\S+", "", code)
            if PYTHON_COMMAND.search(code):
                offenders.append(f"{relative}:{number}: {line.strip()}")
    assert offenders == [], "\n".join(offenders)
