"""What the readers must give, taken from the files with json and csv alone (not eodbench)."""

import csv
import math

import pandas as pd

# The paper's table columns (its Tables 4-9: settling time, RMSE, IAE) and the metric of ours
# each stands beside (reports/README.md); test_identification checks it on the paper's numbers.
PAPER_BESIDE = {"settling_time": "settling_time", "rmse_10s": "rmse", "iae_paper": "iae"}
COUNTS = {"measured_segments", "unsettled_segments"}


def same(a, b):
    """Equal numbers, or both "no value" (None, NaN, <NA>)."""
    def missing(x):
        return x is None or x is pd.NA or (isinstance(x, float) and math.isnan(x))
    if missing(a) or missing(b):
        return missing(a) and missing(b)
    return a == b


def table_cells(doc):
    """{(section, scenario, controller, joint or None, key): (value, paper)} of tables.json."""
    cells = {}
    for section in doc["sections"]:
        for scenario in section["scenarios"]:
            experiment = doc["paper_of"][scenario]
            for controller in doc["controllers"]:
                run = doc["experiments"][scenario][controller]
                if run["status"] != "ok":
                    continue
                for joint in run["joints"]:
                    for key, value in joint.items():
                        if isinstance(value, list) or key == "joint":
                            continue
                        paper = None
                        if experiment is not None and key in PAPER_BESIDE:
                            row = doc["paper"][experiment][PAPER_BESIDE[key]].get(controller)
                            paper = row[joint["joint"] - 1] if row else None
                        cells[(section["title"], scenario, controller, joint["joint"], key)] = (
                            value, paper)
                for key, value in (run["tool"] or {}).items():
                    cells[(section["title"], scenario, controller, None, key)] = (value, None)
    return cells


def nested_rows(doc, list_key):
    """{(section, scenario, controller, joint, index): item} of every joint's `list_key`."""
    rows = {}
    for section in doc["sections"]:
        for scenario in section["scenarios"]:
            for controller in doc["controllers"]:
                run = doc["experiments"][scenario][controller]
                if run["status"] != "ok":
                    continue
                for joint in run["joints"]:
                    for n, item in enumerate(joint[list_key]):
                        rows[(section["title"], scenario, controller, joint["joint"], n)] = item
    return rows


def frame_cells(frame):
    """read_tables' frame as {(section, scenario, controller, joint or None, metric): row}."""
    cells = {}
    for row in frame.itertuples(index=False):
        joint = None if row.joint is pd.NA else int(row.joint)
        key = (row.section, row.scenario, row.controller, joint, row.metric)
        assert key not in cells, f"two rows for {key}"
        cells[key] = row
    return cells


def read_csv(path):
    with open(path, newline="", encoding="utf-8") as f:
        table = list(csv.reader(f))
    return table[0], table[1:]
