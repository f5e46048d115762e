#!/usr/bin/python3
"""The paper's figures, redrawn from eodbench's run traces and tables (matplotlib).

For every experiment found in --traces (files <exp>-<controller>.csv, as written by
`eodbench run --trace`), into --out, each as .png and .svg:

  <exp>-positions   joint angles with their references          (paper Figs. 5, 10, 15)
  <exp>-velocities  joint rates; the reference's where it is smooth (Figs. 6, 11, 16)
  <exp>-errors      tracking errors e = qd - q                     (Figs. 7, 12, 17)
  <exp>-voltages    control voltages, as held between samples      (Figs. 8, 13, 18)
  <exp>-gains       ABFTSMC's adaptive gains alpha, beta, eta, K   (only if a trace has them)
  <exp>-bars        RMSE and IAE per joint and controller, with the paper's values beside
                    ours when the tables have them                 (Figs. 9, 14, 20;
                    only with --tables)

Trace columns (bench/runner/simulation.h, TraceCsv): t,qd1..3,q1..3,u1..3,dq1..3,qm1..3,
dqm1..3,sample, then the controller's signals (ABFTSMC: alpha_hat1.., beta_hat1..,
eta_hat1.., k_hat1..). Degrees, deg/s, volts, seconds.

Tables (eodbench tables): {"experiments": {"exp1": {"pid": {"joints": [{"rmse", "iae",
...}, ...]}}}, "paper": {"exp1": {"rmse": {"pid": [3 values]}, "iae": {...}}}}; a missing
--tables file only drops the bar charts (with a note), a malformed one is an error.

Runs under Debian's /usr/bin/python3 with python3-matplotlib (numpy comes with it).
Exit codes: 0 written, 2 bad input (the message names the file and what was expected).
The list of files written goes to stdout, one per line.
"""

import argparse
import csv
import json
import math
import os
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
except ImportError as error:  # pragma: no cover - environment problem, not input
    sys.exit(
        f"figures.py: {error}; install Debian's python3-matplotlib and run with "
        "/usr/bin/python3"
    )

# Report order and one colour per controller, the same in every figure.
CONTROLLER_ORDER = ["pid", "rcsmc", "abftsmc"]
COLOURS = {"pid": "#d62728", "rcsmc": "#1f77b4", "abftsmc": "#2ca02c", "ctpd": "#9467bd"}
LABELS = {"pid": "PID", "rcsmc": "RCSMC", "abftsmc": "ABFTSMC (proposed)", "ctpd": "CTPD"}
JOINTS = (1, 2, 3)
FORMATS = ("png", "svg")
MAX_POINTS = 4000  # per drawn line: keeps SVGs small, invisible at figure resolution
STEP_JUMP_DEG = 0.5  # a reference jump larger than this between rows is a step (SPEC 3)
GAIN_FAMILIES = [
    ("alpha_hat", r"$\hat\alpha$"),
    ("beta_hat", r"$\hat\beta$"),
    ("eta_hat", r"$\hat\eta$"),
    ("k_hat", r"$\hat K$"),
]


class InputError(Exception):
    """Bad input: printed on one line, exit code 2."""


def read_trace(path):
    """The trace's columns as float arrays, by header name."""
    try:
        with open(path, newline="") as handle:
            header = next(csv.reader(handle), None)
            if not header:
                raise InputError(f"{path}: empty file, expected a trace CSV header")
            data = np.loadtxt(handle, delimiter=",", ndmin=2)
    except OSError as error:
        raise InputError(f"{path}: cannot read: {error.strerror}") from error
    except ValueError as error:
        raise InputError(f"{path}: expected numbers, {len(header)} per row ({error})") from error
    required = ["t"] + [f"{name}{j}" for name in ("qd", "q", "u") for j in JOINTS]
    missing = [name for name in required if name not in header]
    if missing:
        raise InputError(f"{path}: missing column(s) {', '.join(missing)}; expected a trace "
                         "written by `eodbench run --trace`")
    if data.shape[0] < 2:
        raise InputError(f"{path}: expected at least 2 data rows, got {data.shape[0]}")
    if data.shape[1] != len(header):
        raise InputError(f"{path}: expected {len(header)} cells per row, got {data.shape[1]}")
    return {name: data[:, k] for k, name in enumerate(header)}


def find_traces(folder):
    """{experiment: {controller: path}} from <exp>-<controller>.csv files."""
    if not os.path.isdir(folder):
        raise InputError(f"{folder}: --traces: expected a folder of <exp>-<controller>.csv files")
    found = {}
    for name in sorted(os.listdir(folder)):
        stem, extension = os.path.splitext(name)
        if extension != ".csv" or "-" not in stem:
            continue
        experiment, controller = stem.split("-", 1)
        found.setdefault(experiment, {})[controller] = os.path.join(folder, name)
    if not found:
        raise InputError(f"{folder}: --traces: no <exp>-<controller>.csv files in it")
    return found


def ordered(controllers):
    known = [c for c in CONTROLLER_ORDER if c in controllers]
    return known + sorted(c for c in controllers if c not in CONTROLLER_ORDER)


def thin(n):
    """Row indices to draw: every row, or an even stride down to MAX_POINTS (ends kept)."""
    if n <= MAX_POINTS:
        return slice(None)
    return np.unique(np.r_[np.arange(0, n, math.ceil(n / MAX_POINTS)), n - 1])


def colour(controller):
    return COLOURS.get(controller, None)


def label(controller):
    return LABELS.get(controller, controller)


def reference_rate(trace, j):
    """d(qd_j)/dt by finite differences, blanked around steps (there it is an impulse)."""
    t, qd = trace["t"], trace[f"qd{j}"]
    rate = np.gradient(qd, t)
    jumps = np.flatnonzero(np.abs(np.diff(qd)) > STEP_JUMP_DEG)
    for k in jumps:
        rate[max(k - 1, 0):k + 3] = np.nan
    return rate


def save(figure, out, stem, written):
    for extension in FORMATS:
        path = os.path.join(out, f"{stem}.{extension}")
        # Written beside and renamed, so a reader never sees half a figure.
        partial = os.path.join(out, f".{stem}.partial.{extension}")
        # No dates or version strings in the files: regenerating gives the same bytes.
        metadata = {"Date": None} if extension == "svg" else {"Software": None}
        if extension == "svg":
            plt.rcParams["svg.hashsalt"] = stem
        figure.savefig(partial, dpi=150 if extension == "png" else None, format=extension,
                       metadata=metadata)
        os.replace(partial, path)
        written.append(path)
    plt.close(figure)


def joint_figure(title):
    figure, axes = plt.subplots(3, 1, figsize=(8.0, 7.5), sharex=True, constrained_layout=True)
    figure.suptitle(title)
    return figure, axes


def plot_positions(experiment, traces, out, written):
    figure, axes = joint_figure(f"{experiment}: joint positions")
    first = traces[ordered(traces)[0]]
    for j, axis in zip(JOINTS, axes):
        keep = thin(len(first["t"]))
        axis.plot(first["t"][keep], first[f"qd{j}"][keep], "k--", linewidth=1.2, label="reference")
        for controller in ordered(traces):
            trace = traces[controller]
            keep = thin(len(trace["t"]))
            axis.plot(trace["t"][keep], trace[f"q{j}"][keep], color=colour(controller),
                      linewidth=1.0, label=label(controller))
        axis.set_ylabel(f"$q_{j}$ (deg)")
        axis.grid(True, alpha=0.3)
    axes[0].legend(loc="best", fontsize="small")
    axes[-1].set_xlabel("t (s)")
    save(figure, out, f"{experiment}-positions", written)


def plot_velocities(experiment, traces, out, written):
    figure, axes = joint_figure(f"{experiment}: joint velocities")
    first = traces[ordered(traces)[0]]
    has_rates = all(f"dq{j}" in trace for trace in traces.values() for j in JOINTS)
    for j, axis in zip(JOINTS, axes):
        keep = thin(len(first["t"]))
        axis.plot(first["t"][keep], reference_rate(first, j)[keep], "k--", linewidth=1.2,
                  label="reference")
        for controller in ordered(traces):
            trace = traces[controller]
            if not has_rates:
                continue
            keep = thin(len(trace["t"]))
            axis.plot(trace["t"][keep], trace[f"dq{j}"][keep], color=colour(controller),
                      linewidth=1.0, label=label(controller))
        axis.set_ylabel(f"$\\dot q_{j}$ (deg/s)")
        axis.grid(True, alpha=0.3)
    axes[0].legend(loc="best", fontsize="small")
    axes[-1].set_xlabel("t (s)")
    save(figure, out, f"{experiment}-velocities", written)


def plot_errors(experiment, traces, out, written):
    figure, axes = joint_figure(f"{experiment}: tracking errors $e = q_d - q$")
    for j, axis in zip(JOINTS, axes):
        for controller in ordered(traces):
            trace = traces[controller]
            keep = thin(len(trace["t"]))
            error = trace[f"qd{j}"] - trace[f"q{j}"]
            axis.plot(trace["t"][keep], error[keep], color=colour(controller), linewidth=1.0,
                      label=label(controller))
        axis.axhline(0.0, color="k", linewidth=0.6)
        axis.set_ylabel(f"$e_{j}$ (deg)")
        axis.grid(True, alpha=0.3)
    axes[0].legend(loc="best", fontsize="small")
    axes[-1].set_xlabel("t (s)")
    save(figure, out, f"{experiment}-errors", written)


def plot_voltages(experiment, traces, out, written):
    """One panel per controller with its three voltages (the paper shows each law's own)."""
    controllers = ordered(traces)
    figure, axes = plt.subplots(len(controllers), 1, figsize=(8.0, 2.3 * len(controllers) + 0.8),
                                sharex=True, constrained_layout=True, squeeze=False)
    figure.suptitle(f"{experiment}: control voltages")
    for controller, axis in zip(controllers, axes[:, 0]):
        trace = traces[controller]
        # The voltage changes only at control samples: draw those, held (exact ZOH).
        rows = (np.flatnonzero(trace["sample"] == 1) if "sample" in trace
                else np.arange(len(trace["t"])))
        rows = np.r_[rows, len(trace["t"]) - 1]
        rows = rows[thin(len(rows))]
        for j, shade in zip(JOINTS, ("#1b9e77", "#d95f02", "#7570b3")):
            axis.step(trace["t"][rows], trace[f"u{j}"][rows], where="post", color=shade,
                      linewidth=0.9, label=f"$u_{j}$")
        axis.set_title(label(controller), fontsize="medium", loc="left")
        axis.set_ylabel("u (V)")
        axis.set_ylim(-13, 13)
        axis.grid(True, alpha=0.3)
    axes[0, 0].legend(loc="upper right", fontsize="small", ncol=3)
    axes[-1, 0].set_xlabel("t (s)")
    save(figure, out, f"{experiment}-voltages", written)


def plot_gains(experiment, traces, out, written):
    """ABFTSMC's adaptive gains, if its trace carries them; returns whether it drew."""
    trace = traces.get("abftsmc")
    if trace is None:
        return False
    families = [(name, symbol) for name, symbol in GAIN_FAMILIES
                if all(f"{name}{j}" in trace for j in JOINTS)]
    if not families:
        return False
    figure, axes = plt.subplots(len(families), 1, figsize=(8.0, 2.2 * len(families) + 0.8),
                                sharex=True, constrained_layout=True, squeeze=False)
    figure.suptitle(f"{experiment}: ABFTSMC adaptive gains")
    keep = thin(len(trace["t"]))
    for (name, symbol), axis in zip(families, axes[:, 0]):
        for j, style in zip(JOINTS, ("-", "--", ":")):
            axis.plot(trace["t"][keep], trace[f"{name}{j}"][keep], style, linewidth=1.1,
                      label=f"joint {j}")
        axis.set_ylabel(symbol)
        axis.grid(True, alpha=0.3)
    axes[0, 0].legend(loc="best", fontsize="small")
    axes[-1, 0].set_xlabel("t (s)")
    save(figure, out, f"{experiment}-gains", written)
    return True


def read_tables(path):
    try:
        with open(path) as handle:
            tables = json.load(handle)
    except OSError as error:
        raise InputError(f"{path}: cannot read: {error.strerror}") from error
    except json.JSONDecodeError as error:
        raise InputError(f"{path}: not JSON: {error}") from error
    if not isinstance(tables, dict) or not isinstance(tables.get("experiments"), dict):
        raise InputError(f'{path}: experiments: expected {{"experiments": {{"exp1": {{"pid": '
                         '{"joints": [...]}}}}}}')
    return tables


def table_values(tables, path, experiment, controller, metric):
    """Our three per-joint values of `metric`, or None if the tables lack this cell."""
    entry = tables["experiments"].get(experiment, {}).get(controller)
    if entry is None:
        return None
    joints = entry.get("joints") if isinstance(entry, dict) else None
    if not isinstance(joints, list) or len(joints) != 3:
        raise InputError(f"{path}: experiments.{experiment}.{controller}.joints: expected a "
                         "list of 3 joint objects")
    values = []
    for j, joint in enumerate(joints, start=1):
        value = joint.get(metric) if isinstance(joint, dict) else None
        if not isinstance(value, (int, float)):
            raise InputError(f"{path}: experiments.{experiment}.{controller}.joints[{j - 1}]."
                             f"{metric}: expected a number, got {value!r}")
        values.append(float(value))
    return values


def paper_values(tables, experiment, controller, metric):
    """The paper's three values from tables["paper"], or None where it has none."""
    values = tables
    for key in ("paper", experiment, metric, controller):
        values = values.get(key) if isinstance(values, dict) else None
    if (isinstance(values, list) and len(values) == 3
            and all(isinstance(v, (int, float)) for v in values)):
        return [float(v) for v in values]
    return None


def plot_bars(experiment, tables, path, out, written):
    """RMSE and IAE bars (ours solid, the paper's hatched); returns whether it drew."""
    controllers = ordered(tables["experiments"].get(experiment, {}).keys())
    if not controllers:
        return False
    figure, axes = plt.subplots(1, 2, figsize=(10.0, 4.2), constrained_layout=True)
    figure.suptitle(f"{experiment}: RMSE and IAE per joint (solid: ours, hatched: paper)")
    for axis, metric, unit in zip(axes, ("rmse", "iae"), ("deg", "deg·s")):
        series = []
        for controller in controllers:
            ours = table_values(tables, path, experiment, controller, metric)
            if ours is not None:
                paper = paper_values(tables, experiment, controller, metric)
                series.append((controller, ours, paper))
        with_paper = any(paper is not None for _, _, paper in series)
        bars_per_joint = len(series) * (2 if with_paper else 1)
        width = 0.8 / max(bars_per_joint, 1)
        x = np.arange(len(JOINTS))
        slot = 0
        for controller, ours, paper in series:
            axis.bar(x - 0.4 + (slot + 0.5) * width, ours, width, color=colour(controller),
                     label=label(controller))
            slot += 1
            if with_paper:
                if paper is not None:
                    axis.bar(x - 0.4 + (slot + 0.5) * width, paper, width, color="white",
                             edgecolor=colour(controller), hatch="///",
                             label=f"{label(controller)}, paper")
                slot += 1
        axis.set_xticks(x, [f"$q_{j}$" for j in JOINTS])
        axis.set_ylabel(f"{metric.upper()} ({unit})")
        axis.grid(True, axis="y", alpha=0.3)
    axes[0].legend(loc="best", fontsize="x-small")
    save(figure, out, f"{experiment}-bars", written)
    return True


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--traces", required=True,
                        help="folder of <exp>-<controller>.csv run traces")
    parser.add_argument("--tables", help="tables.json of `eodbench tables` (bar charts)")
    parser.add_argument("--out", required=True, help="folder for the .png and .svg figures")
    parser.add_argument("--experiments", help="comma list, e.g. exp1,exp3 (default: all found)")
    arguments = parser.parse_args(argv)

    try:
        found = find_traces(arguments.traces)
        experiments = sorted(found)
        if arguments.experiments:
            experiments = [e for e in arguments.experiments.split(",") if e]
            unknown = [e for e in experiments if e not in found]
            if unknown:
                raise InputError(f"{arguments.traces}: --experiments: no traces for "
                                 f"{', '.join(unknown)} (found {', '.join(sorted(found))})")
        tables = None
        if arguments.tables:
            if os.path.exists(arguments.tables):
                tables = read_tables(arguments.tables)
            else:
                print(f"figures.py: {arguments.tables} does not exist: no bar charts",
                      file=sys.stderr)
        # Everything is read before anything is written.
        loaded = {e: {c: read_trace(p) for c, p in found[e].items()} for e in experiments}
        if tables is not None:
            for e in experiments:
                for c in tables["experiments"].get(e, {}):
                    for metric in ("rmse", "iae"):
                        table_values(tables, arguments.tables, e, c, metric)
    except InputError as error:
        print(f"figures.py: error: {error}", file=sys.stderr)
        return 2

    os.makedirs(arguments.out, exist_ok=True)
    plt.rcParams.update({"figure.dpi": 100, "font.size": 9, "svg.hashsalt": "eodbench"})
    written = []
    for experiment in experiments:
        traces = loaded[experiment]
        plot_positions(experiment, traces, arguments.out, written)
        plot_velocities(experiment, traces, arguments.out, written)
        plot_errors(experiment, traces, arguments.out, written)
        plot_voltages(experiment, traces, arguments.out, written)
        plot_gains(experiment, traces, arguments.out, written)
        if tables is not None:
            plot_bars(experiment, tables, arguments.tables, arguments.out, written)
    for path in written:
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
