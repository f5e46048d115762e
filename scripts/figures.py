#!/usr/bin/python3
"""The paper's figures, redrawn from eodbench's run traces and tables (matplotlib).

For every experiment found in --traces (files <exp>-<controller>.csv, as written by
`eodbench run --trace` or `eodbench tables --traces`), into --out, each as .png and .svg:

  <exp>-positions   joint angles with their references          (paper Figs. 5, 10, 15)
  <exp>-velocities  joint rates; the reference's where it is smooth (Figs. 6, 11, 16)
  <exp>-errors      tracking errors e = qd - q                     (Figs. 7, 12, 17)
  <exp>-errors-zoom the same errors, the y axis set by the errors after the transients (from
                    2 s after each step of 0.5 deg or more; a whole segment that starts on its
                    reference): the slews leave the axis, what follows them is on a scale of
                    tenths of a degree; a knock's pulse (from --tables) shaded on its joint
  <exp>-steady      the steady state: e over the last 2 s of each segment of the reference
                    (the window of the limit_cycle metric, bench/metrics/README.md: a segment
                    starts at t = 0 and at every jump of the reference of more than 0.5 deg;
                    exp1's smooth reference is one segment, so its last 2 s), a row per joint,
                    a column per segment, the y axis set by those windows alone, so that each
                    controller's limit cycle and offset are visible
  <exp>-voltages    control voltages, as held between samples      (Figs. 8, 13, 18)
  <exp>-gains       ABFTSMC's adaptive gains alpha, beta, eta, K on a log axis, with the
                    projection bounds each is held to (dashed; from the parameters in
                    --tables)                                      (only if a trace has them)
  <exp>-bars        RMSE and IAE per joint and controller, with the paper's values beside
                    ours when the tables have them                 (Figs. 9, 14, 20;
                    only with --tables)
  precision-suite   the precision suite (the tables' section of kind "precision", when one of
                    its scenarios is among the experiments drawn; only with --tables): per
                    scenario the steady RMSE and limit cycle per joint (deg) and the tool's
                    limit cycle (mm), and each knock's peak deviation (deg), a bar per controller

Every legend sits in a row of its own above the panels, clear of the data.

Trace columns (docs/formats.md): t,qd1..3,q1..3,u1..3,dq1..3,qm1..3,dqm1..3,sample, then the
controller's signals, each named <law>.<signal>[<unit>] (ABFTSMC: abftsmc.alpha_hat1[1/s], ...,
abftsmc.k_hat3[rad/s^2]) and read through signal(). Degrees, deg/s, volts, seconds; the
signals in their own units.

Tables (eodbench tables): {"experiments": {"exp1": {"pid": {"joints": [{"rmse_10s",
"iae_paper", "steady_rmse", "limit_cycle", "disturbances": [{"start", "end",
"peak_deviation"}], ...}, ...], "tool": {"tool_limit_cycle"}}, "abftsmc": {"parameters":
{"alpha0", ..., "gain_min_factor", ...}, ...}}}, "sections": [{"kind": "precision",
"scenarios": [...]}], "paper_of": {"real-arm-exp1": "exp1", ...}, "paper": {"exp1": {"rmse":
{"pid": [3 values]}, "iae": {...}}}, "metrics": {"<key>": {"unit"}}}; a missing --tables file
only drops the bar charts, the knocks' shading and the gains' bounds (with a note), a malformed
one is an error.

--figures (e.g. gains) and --formats (png or svg) restrict a run to some of the figures and
formats, for a quick look or a test. Each file is then the one a full run writes, but for an SVG
written without its PNG (--formats svg): its layout is then worked out afresh, and may differ in
the last digits (its clip-path ids do). Without them every figure is written in both formats.

The time-series figures are rows of the FIGURES table, all drawn by plot(); a new one is a
new row. Regenerating gives the same bytes: no dates or versions in the files, a fixed SVG
hash salt.

Runs under Debian's /usr/bin/python3 with python3-matplotlib (numpy comes with it); matplotlib
is imported once the input is read, so that bad input is refused without that wait.
Exit codes: 0 written, 2 bad input (the message names the file and what was expected).
The list of files written goes to stdout, one per line.
"""

import argparse
import colorsys
import csv
import dataclasses
import json
import math
import os
import sys
from typing import Callable, Optional

import eodbench_laws  # beside this script


def missing_matplotlib(error):  # pragma: no cover - environment problem, not input
    sys.exit(f"figures.py: {error}; install Debian's python3-matplotlib and run with "
             "/usr/bin/python3")


try:
    import numpy as np
except ImportError as error:  # pragma: no cover
    missing_matplotlib(error)

plt = None  # matplotlib.pyplot, from load_pyplot()


def load_pyplot():
    """Imports matplotlib.pyplot (Agg) into `plt`: a third of a second, so only once the
    input has been read and found good."""
    global plt
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as pyplot
    except ImportError as error:  # pragma: no cover
        missing_matplotlib(error)
    plt = pyplot

# Report order and one colour per controller, the same in every figure, from eodbench's catalog
# (use_laws): the paper's controllers in its order, each law's label (the paper's proposed one
# marked) and colour. A law without a colour (a plugin's may have none) gets one from
# EXTRA_COLOURS, then from evenly spread hues (assign_colours), so that no two controllers of one
# run share a colour.
CONTROLLER_ORDER = []
COLOURS = {}
EXTRA_COLOURS = ["#ff7f0e", "#8c564b", "#e377c2", "#17becf", "#bcbd22", "#7f7f7f"]
LABELS = {}
JOINTS = (1, 2, 3)
FORMATS = ("png", "svg")
MAX_POINTS = 4000  # per drawn line: keeps SVGs small, invisible at figure resolution
STEP_JUMP_DEG = 0.5  # a reference jump larger than this between rows is a step
GAIN_FAMILIES = [
    ("alpha_hat", r"$\hat\alpha$"),
    ("beta_hat", r"$\hat\beta$"),
    ("eta_hat", r"$\hat\eta$"),
    ("k_hat", r"$\hat K$"),
]
# ABFTSMC's parameter holding each family's initial value, in GAIN_FAMILIES' order.
GAIN_INITIAL_VALUES = ("alpha0", "beta0", "eta0", "k0")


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


def signal(trace, law, name):
    """The values of controller signal `name` (e.g. "alpha_hat1") of `law` in `trace`, from its
    column <law>.<name>[<unit>], whatever the unit; None if the trace has no such column."""
    prefix = f"{law}.{name}["
    for column, values in trace.items():
        if column.startswith(prefix) and column.endswith("]"):
            return values
    return None


def find_traces(folder):
    """{experiment: {controller: path}} from <exp>-<controller>.csv files."""
    if not os.path.isdir(folder):
        raise InputError(f"{folder}: --traces: expected a folder of <exp>-<controller>.csv files")
    found = {}
    for name in sorted(os.listdir(folder)):
        stem, extension = os.path.splitext(name)
        if extension != ".csv" or "-" not in stem:
            continue
        experiment, controller = stem.rsplit("-", 1)  # controller names have no "-"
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


def use_laws(laws):
    """Takes the labels, colours and paper order of `laws` (eodbench_laws.read_laws)."""
    CONTROLLER_ORDER[:] = [law["name"] for law in laws if law["paper"] != "none"]
    for law in laws:
        proposed = " (proposed)" if law["paper"] == "proposed" else ""
        LABELS[law["name"]] = law["label"] + proposed
        if law["colour"] is not None:
            COLOURS[law["name"]] = law["colour"]


def assign_colours(controllers):
    """Gives every controller without a colour its own, in name order (deterministic)."""
    others = sorted(set(c for c in controllers if c not in COLOURS))
    for k, controller in enumerate(others):
        if k < len(EXTRA_COLOURS):
            COLOURS[controller] = EXTRA_COLOURS[k]
        else:
            # Golden-ratio steps round the hue circle: distinct for any number of controllers.
            hue = ((k - len(EXTRA_COLOURS)) * 0.618033988749895 + 0.05) % 1.0
            r, g, b = colorsys.hsv_to_rgb(hue, 0.75, 0.8)
            COLOURS[controller] = "#%02x%02x%02x" % (round(r * 255), round(g * 255), round(b * 255))


def colour(controller):
    if controller not in COLOURS:
        assign_colours([controller])
    return COLOURS[controller]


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


def save(figure, out, stem, written, formats=FORMATS):
    for extension in formats:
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


# How a time-series figure is laid out: what its panels are, and what each line in a panel is.
PER_JOINT = "per joint"            # a panel per joint, a line per controller, the reference dashed
PER_CONTROLLER = "per controller"  # a panel per controller, a line per joint
PER_GAIN = "per gain"              # a panel per ABFTSMC gain present, a line per joint

# The windows of the metrics (bench/metrics/README.md), which the zoomed figures are set by.
SKIP_E0_DEG = 0.5  # a segment starting closer than this to its reference has no transient
TRANSIENT_S = 2.0  # a step's transient, at most (the steady window of a step that never settles)
LIMIT_CYCLE_WINDOW_S = 2.0  # the limit cycle is over each segment's last 2 s
MIN_ZOOM_SPAN_DEG = 0.05  # a zoomed axis spans at least this (about half an encoder count)


@dataclasses.dataclass(frozen=True)
class Figure:
    """One <exp>-<name> figure drawn from the traces (the FIGURES table below)."""

    name: str
    title: str  # after "<exp>: "
    layout: str  # PER_JOINT, PER_CONTROLLER or PER_GAIN
    value: Callable  # (trace, joint, gain family or None) -> the drawn values
    ylabel: str  # with {j} for the joint, {symbol} for the gain
    line_label: str = "joint {j}"  # where the lines are joints
    linewidth: float = 1.0
    reference: Optional[Callable] = None  # (trace, joint) -> the reference, PER_JOINT only
    needs: str = ""  # column prefix every drawn trace must have ("dq"); others are left out
    zero_line: bool = False
    held: bool = False  # changes only at control samples: drawn as held between them
    ylim: Optional[tuple] = None
    zoom: bool = False  # y limits from the values after the transients (zoom_limits)
    pulses: bool = False  # the knocks' torque pulses shaded on the joint they hit
    log: bool = False
    panel_height: float = 2.5  # in
    extra_height: float = 0.0  # in, title and axis labels
    legend_columns: Optional[int] = None  # entries per legend row (default: all in one)


def tracking_error(trace, j):
    return trace[f"qd{j}"] - trace[f"q{j}"]


FIGURES = [
    Figure("positions", "joint positions", PER_JOINT, lambda tr, j, _: tr[f"q{j}"],
           "$q_{j}$ (deg)", reference=lambda tr, j: tr[f"qd{j}"]),
    Figure("velocities", "joint velocities", PER_JOINT, lambda tr, j, _: tr[f"dq{j}"],
           "$\\dot q_{j}$ (deg/s)", reference=lambda tr, j: reference_rate(tr, j), needs="dq"),
    Figure("errors", "tracking errors $e = q_d - q$", PER_JOINT,
           lambda tr, j, _: tracking_error(tr, j), "$e_{j}$ (deg)", zero_line=True, pulses=True),
    Figure("errors-zoom", "tracking errors past the transients (zoomed: the slews leave the "
           "axis)", PER_JOINT,
           lambda tr, j, _: tracking_error(tr, j), "$e_{j}$ (deg)", zero_line=True, zoom=True,
           pulses=True),
    # The paper shows each law's own voltages.
    Figure("voltages", "control voltages", PER_CONTROLLER, lambda tr, j, _: tr[f"u{j}"],
           "u (V)", line_label="$u_{j}$", linewidth=0.9, held=True, ylim=(-13, 13),
           panel_height=2.3, extra_height=0.8),
    # On a log axis the projection bounds, 1/10 and 10 times the initial value, sit
    # symmetrically about it: a gain pinned to one shows as a flat line on the dashes.
    Figure("gains", "ABFTSMC adaptive gains", PER_GAIN,
           lambda tr, j, family: signal(tr, "abftsmc", f"{family}{j}"),
           "{symbol}", linewidth=1.1, log=True, panel_height=2.2, extra_height=0.8),
]
JOINT_SHADES = ("#1b9e77", "#d95f02", "#7570b3")  # per joint, where lines are joints
PULSE_SHADE = "#f2c14e"  # a knock's torque pulse


def canvas(rows, columns, panel_height, width=8.0, extra_height=0.0, legend_rows=1,
           width_ratios=None, sharex=False, sharey_rows=False, full_rows=()):
    """A figure with a row of its own for the legend (legend_row) above a rows x columns grid of
    panels: (figure, legend axis, 2-D array of axes). A row in `full_rows` is one panel across
    every column (at [row, 0]; the row's other cells are None)."""
    legend_height = 0.22 * legend_rows + 0.1
    figure = plt.figure(figsize=(width, legend_height + panel_height * rows + extra_height),
                        constrained_layout=True)
    grid = figure.add_gridspec(rows + 1, columns,
                               height_ratios=[legend_height] + [panel_height] * rows,
                               width_ratios=width_ratios)
    legend_axis = figure.add_subplot(grid[0, :])
    legend_axis.set_axis_off()
    axes = np.full((rows, columns), None, dtype=object)
    for r in range(rows):
        for c in range(1 if r in full_rows else columns):
            share_x = axes[0, c] if sharex and r > 0 else None
            share_y = axes[r, 0] if sharey_rows and c > 0 else None
            cell = grid[r + 1, :] if r in full_rows else grid[r + 1, c]
            axes[r, c] = figure.add_subplot(cell, sharex=share_x, sharey=share_y)
            if sharex and r < rows - 1:
                axes[r, c].tick_params(labelbottom=False)
    return figure, legend_axis, axes


def legend_row(legend_axis, axes, columns=None):
    """Every labelled line or bar of `axes`, each label once, as one legend in `legend_axis`
    (canvas's row above the panels), so that no legend covers data."""
    handles, labels = [], []
    for axis in np.ravel(axes):
        if axis is None:
            continue
        for handle, text in zip(*axis.get_legend_handles_labels()):
            if text not in labels:
                handles.append(handle)
                labels.append(text)
    if handles:
        legend_axis.legend(handles, labels, loc="center", ncol=columns or len(labels),
                           frameon=False, fontsize="small", borderaxespad=0.0)


def segments(trace, j):
    """Joint j's segments of the reference as (first row, last row): one from the first row and
    one from every row where qd_j jumps by more than STEP_JUMP_DEG, as the metrics cut them."""
    starts = np.r_[0, np.flatnonzero(np.abs(np.diff(trace[f"qd{j}"])) > STEP_JUMP_DEG) + 1]
    ends = np.r_[starts[1:] - 1, len(trace["t"]) - 1]
    return list(zip(starts.tolist(), ends.tolist()))


def limit_cycle_windows(trace, j):
    """[(t0, t1)]: the last LIMIT_CYCLE_WINDOW_S of each of joint j's segments (the whole segment
    if it is shorter), the window of the limit_cycle metric."""
    t = trace["t"]
    return [(max(t[b], t[last] - LIMIT_CYCLE_WINDOW_S), t[last]) for b, last in segments(trace, j)]


def after_transients(trace, j):
    """The rows of joint j past its transients: a segment that starts within SKIP_E0_DEG of its
    reference entirely, any other from TRANSIENT_S after its start."""
    t, e = trace["t"], tracking_error(trace, j)
    keep = np.zeros(len(t), dtype=bool)
    for b, last in segments(trace, j):
        rows = slice(b, last + 1)
        keep[rows] = True if abs(e[b]) < SKIP_E0_DEG else t[rows] >= t[b] + TRANSIENT_S
    return keep


def padded_limits(values):
    """y limits around `values` and 0, padded by a tenth, at least MIN_ZOOM_SPAN_DEG wide."""
    values = np.asarray(values, dtype=float)
    values = values[np.isfinite(values)]
    low, high = (min(values.min(), 0.0), max(values.max(), 0.0)) if values.size else (-1.0, 1.0)
    if high - low < MIN_ZOOM_SPAN_DEG:
        middle = (high + low) / 2
        low, high = middle - MIN_ZOOM_SPAN_DEG / 2, middle + MIN_ZOOM_SPAN_DEG / 2
    pad = 0.1 * (high - low)
    return low - pad, high + pad


def zoom_limits(figure, lines):
    """y limits of a zoomed panel: the drawn values past the transients of every line."""
    values = [figure.value(trace, j, family)[after_transients(trace, j)]
              for trace, j, family, _ in lines]
    return padded_limits(np.concatenate(values) if values else [])


def panels(figure, traces):
    """[(panel key, [(trace, joint, family, line options)])] for `figure`, or [] to skip it."""
    controllers = ordered(traces)

    def joint_lines(trace, family):
        return [(trace, j, family, {"color": shade, "linewidth": figure.linewidth,
                                    "label": figure.line_label.format(j=j)})
                for j, shade in zip(JOINTS, JOINT_SHADES)]

    if figure.layout == PER_JOINT:
        drawn = [c for c in controllers
                 if not figure.needs or all(f"{figure.needs}{j}" in traces[c] for j in JOINTS)]
        return [(j, [(traces[c], j, None, {"color": colour(c), "linewidth": figure.linewidth,
                                           "label": label(c)}) for c in drawn])
                for j in JOINTS]
    if figure.layout == PER_CONTROLLER:
        return [(c, joint_lines(traces[c], None)) for c in controllers]
    trace = traces.get("abftsmc")
    if trace is None:
        return []
    return [(family, joint_lines(trace, family)) for family, _ in GAIN_FAMILIES
            if all(signal(trace, "abftsmc", f"{family}{j}") is not None for j in JOINTS)]


def plot(figure, experiment, traces, bounds, pulses, out, written, formats=FORMATS):
    """Draws `figure` of `experiment`; returns whether it had anything to draw.

    bounds: {gain family: [(low, high) per joint]}, ABFTSMC's projection bounds, or None.
    pulses: {joint: [(start, end)]}, the knocks' torque pulses, or None.
    """
    rows = panels(figure, traces)
    if not rows:
        return False
    canvas_figure, legend_axis, axes = canvas(len(rows), 1, figure.panel_height,
                                              extra_height=figure.extra_height, sharex=True)
    title = figure.title
    if figure.layout == PER_GAIN and bounds:
        title += " (dashed: the projection bounds)"
    canvas_figure.suptitle(f"{experiment}: {title}")
    symbols = dict(GAIN_FAMILIES)
    first = traces[ordered(traces)[0]]
    for (key, lines), axis in zip(rows, axes[:, 0]):
        if figure.pulses and pulses:
            for start, end in pulses.get(key, []):
                axis.axvspan(start, end, color=PULSE_SHADE, alpha=0.5, linewidth=0,
                             label="knock (torque pulse)")
        if figure.reference is not None:
            keep = thin(len(first["t"]))
            axis.plot(first["t"][keep], figure.reference(first, key)[keep], "k--",
                      linewidth=1.2, label="reference")
        for trace, j, family, options in lines:
            if figure.held:
                # The value changes only at control samples: draw those, held (exact ZOH).
                rows_drawn = (np.flatnonzero(trace["sample"] == 1) if "sample" in trace
                              else np.arange(len(trace["t"])))
                rows_drawn = np.r_[rows_drawn, len(trace["t"]) - 1]
                rows_drawn = rows_drawn[thin(len(rows_drawn))]
                axis.step(trace["t"][rows_drawn], figure.value(trace, j, family)[rows_drawn],
                          where="post", **options)
            else:
                keep = thin(len(trace["t"]))
                axis.plot(trace["t"][keep], figure.value(trace, j, family)[keep], **options)
        if figure.zero_line:
            axis.axhline(0.0, color="k", linewidth=0.6)
        if figure.layout == PER_GAIN and bounds and key in bounds:
            draw_bounds(axis, key, bounds[key])
        if figure.layout == PER_CONTROLLER:
            axis.set_title(label(key), fontsize="medium", loc="left")
        axis.set_ylabel(figure.ylabel.format(j=key, symbol=symbols.get(key, key)))
        if figure.log:
            axis.set_yscale("log")
        if figure.ylim:
            axis.set_ylim(*figure.ylim)
        if figure.zoom:
            axis.set_ylim(*zoom_limits(figure, lines))
        axis.grid(True, alpha=0.3)
    legend_row(legend_axis, axes, figure.legend_columns)
    axes[-1, 0].set_xlabel("t (s)")
    save(canvas_figure, out, f"{experiment}-{figure.name}", written, formats)
    return True


def plot_steady(experiment, traces, out, written, formats=FORMATS):
    """<exp>-steady: each controller's error over the last 2 s of every segment of the reference,
    a row per joint (one y axis per row, set by these windows alone), a column per segment."""
    controllers = ordered(traces)
    first = traces[controllers[0]]
    windows = {j: limit_cycle_windows(first, j) for j in JOINTS}
    columns = max(len(w) for w in windows.values())
    figure, legend_axis, axes = canvas(len(JOINTS), columns, 2.0,
                                       width=8.0 if columns == 1 else min(2.9 * columns, 12.0),
                                       extra_height=0.4, sharey_rows=True)
    figure.suptitle(f"{experiment}: steady state, $e = q_d - q$ over each segment's last 2 s "
                    "(the limit cycle's window)")
    for r, j in enumerate(JOINTS):
        row_values = []
        for c in range(columns):
            axis = axes[r, c]
            if c >= len(windows[j]):
                axis.set_visible(False)
                continue
            t0, t1 = windows[j][c]
            for controller in controllers:
                trace = traces[controller]
                inside = (trace["t"] >= t0) & (trace["t"] <= t1)
                if not inside.any():
                    continue  # a run that ended (diverged) before this window
                error = tracking_error(trace, j)[inside]
                row_values.append(error)
                axis.plot(trace["t"][inside], error, color=colour(controller), linewidth=1.0,
                          label=label(controller))
            axis.axhline(0.0, color="k", linewidth=0.6)
            axis.set_title(f"$q_{j}$, {t0:.1f}–{t1:.1f} s", fontsize="small", loc="left")
            axis.grid(True, alpha=0.3)
            if c > 0:
                axis.tick_params(labelleft=False)
            if r == len(JOINTS) - 1 or c >= len(windows[JOINTS[r + 1]]):
                axis.set_xlabel("t (s)")
        axes[r, 0].set_ylabel(f"$e_{j}$ (deg)")
        axes[r, 0].set_ylim(*padded_limits(np.concatenate(row_values) if row_values else []))
    legend_row(legend_axis, axes)
    save(figure, out, f"{experiment}-steady", written, formats)
    return True


def draw_bounds(axis, family, joint_bounds):
    """ABFTSMC's projection bounds of one gain as dashed lines (one pair if the joints share it)."""
    for k, (low, high) in enumerate(sorted(set(joint_bounds))):
        for side, value in (("lower", low), ("upper", high)):
            line = axis.axhline(value, color="0.35", linestyle=(0, (5, 3)), linewidth=0.9,
                                label="projection bounds" if k == 0 and side == "lower" else None)
            # Named in the SVG, so that a test (or a reader of the file) can find them.
            line.set_gid(f"projection-bound-{family}-{side}")
    axis.set_ylim(min(low for low, _ in joint_bounds) / 1.6,
                  max(high for _, high in joint_bounds) * 1.6)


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
    """The paper's three values from tables["paper"] for the paper experiment that
    `experiment` stands for (tables["paper_of"], else its own name), or None where it has none."""
    paper_of = tables.get("paper_of")
    if isinstance(paper_of, dict) and experiment in paper_of:
        experiment = paper_of[experiment]
    values = tables
    for key in ("paper", experiment, metric, controller):
        values = values.get(key) if isinstance(values, dict) else None
    if (isinstance(values, list) and len(values) == 3
            and all(isinstance(v, (int, float)) for v in values)):
        return [float(v) for v in values]
    return None


def gain_bounds(tables, path, experiment):
    """{gain family: [(low, high) per joint]}: ABFTSMC's projection bounds in `experiment`,
    gain_min_factor and gain_max_factor times each gain's initial value, from the parameters
    the tables record for its run (a number, or one per joint); None if they are not there."""
    entry = tables["experiments"].get(experiment, {}).get("abftsmc")
    parameters = entry.get("parameters") if isinstance(entry, dict) else None
    if parameters is None:
        return None
    where = f"{path}: experiments.{experiment}.abftsmc.parameters"
    if not isinstance(parameters, dict):
        raise InputError(f"{where}: expected an object of parameter values")

    def per_joint(name):
        value = parameters.get(name)
        values = value if isinstance(value, list) else [value] * len(JOINTS)
        if len(values) != len(JOINTS) or not all(
                isinstance(v, (int, float)) and not isinstance(v, bool) and v > 0 for v in values):
            raise InputError(f"{where}.{name}: expected a positive number or {len(JOINTS)} of "
                             f"them, got {value!r}")
        return [float(v) for v in values]

    low, high = per_joint("gain_min_factor"), per_joint("gain_max_factor")
    return {family: [(lo * g0, hi * g0) for lo, hi, g0 in zip(low, high, per_joint(initial))]
            for (family, _), initial in zip(GAIN_FAMILIES, GAIN_INITIAL_VALUES)}


# Our metric and the paper's column it is set beside: the paper's RMSE and IAE columns are
# over the first 10 s (bench/metrics/README.md), so the bars are too.
BAR_METRICS = (("rmse_10s", "rmse"), ("iae_paper", "iae"))
BAR_LABELS = {"rmse_10s": "RMSE$_{10}$", "iae_paper": "IAE (paper)"}


def plot_bars(experiment, tables, path, out, written, formats=FORMATS):
    """RMSE and IAE bars (ours solid, the paper's hatched); returns whether it drew."""
    controllers = ordered(tables["experiments"].get(experiment, {}).keys())
    if not controllers:
        return False
    figure, legend_axis, axes = canvas(1, 2, 3.6, width=10.0, extra_height=0.4, legend_rows=2)
    figure.suptitle(f"{experiment}: RMSE and IAE over the first 10 s, per joint "
                    "(solid: ours, hatched: paper)")
    for axis, (metric, paper_metric), unit in zip(
            axes[0], BAR_METRICS, ("deg", "deg·s$^{1/2}$")):
        series = []
        for controller in controllers:
            ours = table_values(tables, path, experiment, controller, metric)
            if ours is not None:
                paper = paper_values(tables, experiment, controller, paper_metric)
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
        axis.set_ylabel(f"{BAR_LABELS[metric]} ({unit})")
        axis.grid(True, axis="y", alpha=0.3)
    legend_row(legend_axis, axes, columns=4)
    save(figure, out, f"{experiment}-bars", written, formats)
    return True


# The precision suite's figure: per scenario, these metrics per joint (bars per joint), then the
# tool's; the unit of each from the tables' "metrics" when they list it, else this one.
PRECISION_JOINT_METRICS = (("steady_rmse", "steady RMSE", "deg"),
                           ("limit_cycle", "limit cycle, p-p", "deg"))
PRECISION_TOOL_METRIC = ("tool_limit_cycle", "tool limit cycle", "mm")
PEAK_DEVIATION = ("peak_deviation", "peak deviation", "deg")


def unit_of(tables, metric, default):
    """The unit the tables give `metric` ("metrics": {key: {"unit"}}), else `default`."""
    listed = tables.get("metrics")
    entry = listed.get(metric) if isinstance(listed, dict) else None
    unit = entry.get("unit") if isinstance(entry, dict) else None
    return unit if isinstance(unit, str) and unit else default


def precision_suite(tables, path, experiments):
    """The precision suite's numbers, read (and checked) before anything is drawn: None if no
    scenario of the tables' "precision" section is among `experiments`, else {"scenarios":
    [(scenario, {controller: {"joints": {metric: [3 values]}, "tool": value}})], "knocks":
    [(scenario, [(joint, start, end, {controller: peak deviation})])]}; a missing value (a
    metric that has none, e.g. no steady window) is NaN, and draws no bar."""
    suite = []
    sections = tables.get("sections")
    for section in sections if isinstance(sections, list) else []:
        if isinstance(section, dict) and section.get("kind") == "precision":
            suite += [s for s in section.get("scenarios", []) if s in experiments and s not in suite]
    if not suite:
        return None

    def number(value, where):
        if value is None:
            return math.nan
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise InputError(f"{path}: {where}: expected a number or null, got {value!r}")
        return float(value)

    scenarios, knocks = [], []
    for scenario in suite:
        runs = {}
        pulses = {}
        for controller in ordered(tables["experiments"].get(scenario, {}).keys()):
            where = f"experiments.{scenario}.{controller}"
            entry = tables["experiments"][scenario][controller]
            joints = entry.get("joints") if isinstance(entry, dict) else None
            if not isinstance(joints, list) or len(joints) != len(JOINTS) or \
                    not all(isinstance(joint, dict) for joint in joints):
                raise InputError(f"{path}: {where}.joints: expected a list of 3 joint objects")
            tool = entry.get("tool")
            tool_value = tool.get(PRECISION_TOOL_METRIC[0]) if isinstance(tool, dict) else None
            runs[controller] = {
                "joints": {metric: [number(joint.get(metric), f"{where}.joints[{k}].{metric}")
                                    for k, joint in enumerate(joints)]
                           for metric, _, _ in PRECISION_JOINT_METRICS},
                "tool": number(tool_value, f"{where}.tool.{PRECISION_TOOL_METRIC[0]}")}
            for k, joint in enumerate(joints):
                listed = joint.get("disturbances", [])
                if not isinstance(listed, list):
                    raise InputError(f"{path}: {where}.joints[{k}].disturbances: expected a list")
                for n, pulse in enumerate(listed):
                    at = f"{where}.joints[{k}].disturbances[{n}]"
                    if not isinstance(pulse, dict):
                        raise InputError(f"{path}: {at}: expected an object")
                    key = (k + 1, number(pulse.get("start"), f"{at}.start"),
                           number(pulse.get("end"), f"{at}.end"))
                    pulses.setdefault(key, {})[controller] = number(
                        pulse.get(PEAK_DEVIATION[0]), f"{at}.{PEAK_DEVIATION[0]}")
        scenarios.append((scenario, runs))
        if pulses:
            knocks.append((scenario, [(j, start, end, peaks) for (j, start, end), peaks
                                      in sorted(pulses.items(), key=lambda item: item[0][1])]))
    return {"scenarios": scenarios, "knocks": knocks}


def knock_pulses(tables, experiment):
    """{joint: [(start, end)]}: the torque pulses the tables record for `experiment`'s runs (the
    same for every controller; checked by precision_suite), or None."""
    pulses = {}
    for entry in tables["experiments"].get(experiment, {}).values():
        joints = entry.get("joints") if isinstance(entry, dict) else None
        for j, joint in zip(JOINTS, joints if isinstance(joints, list) else []):
            for pulse in joint.get("disturbances", []) if isinstance(joint, dict) else []:
                if isinstance(pulse, dict) and all(
                        isinstance(pulse.get(k), (int, float)) for k in ("start", "end")):
                    span = (float(pulse["start"]), float(pulse["end"]))
                    if span not in pulses.setdefault(j, []):
                        pulses[j].append(span)
    return pulses or None


def grouped_bars(axis, groups, values, controllers, gid):
    """A group of bars per entry of `groups` (tick labels), a bar per controller in each, its
    values[controller][group] (NaN: no bar); a controller's label once, for the legend row. Each
    bar is named bar-<gid>-<controller>-<group index> in an SVG."""
    width = 0.8 / max(len(controllers), 1)
    x = np.arange(len(groups))
    for slot, controller in enumerate(controllers):
        heights = np.asarray(values[controller], dtype=float)
        drawn = np.isfinite(heights)
        bars = axis.bar((x - 0.4 + (slot + 0.5) * width)[drawn], heights[drawn], width,
                        color=colour(controller), label=label(controller))
        for patch, k in zip(bars.patches, np.flatnonzero(drawn)):
            patch.set_gid(f"bar-{gid}-{controller}-{k}")
    axis.set_xticks(x, groups)
    axis.set_ylim(bottom=0.0)
    axis.grid(True, axis="y", alpha=0.3)


def plot_precision(suite, tables, out, written, formats=FORMATS):
    """precision-suite: precision_suite's numbers as bars, a row per scenario (steady RMSE and
    limit cycle per joint, the tool's limit cycle) and a row per knocked scenario (each pulse's
    peak deviation)."""
    scenarios, knocks = suite["scenarios"], suite["knocks"]
    rows = len(scenarios) + len(knocks)
    figure, legend_axis, axes = canvas(rows, 3, 2.1, width=11.0, extra_height=0.4,
                                       width_ratios=[3.0, 3.0, 1.3],
                                       full_rows=range(len(scenarios), rows))
    figure.suptitle("The precision suite: what separates the controllers after the transients")
    joint_groups = [f"$q_{j}$" for j in JOINTS]
    for r, (scenario, runs) in enumerate(scenarios):
        controllers = list(runs)
        for c, (metric, name, unit) in enumerate(PRECISION_JOINT_METRICS):
            axis = axes[r, c]
            grouped_bars(axis, joint_groups, {k: runs[k]["joints"][metric] for k in controllers},
                         controllers, f"{scenario}-{metric}")
            axis.set_ylabel(f"{name} ({unit_of(tables, metric, unit)})")
            axis.set_title(scenario, fontsize="small", loc="left")
        metric, name, unit = PRECISION_TOOL_METRIC
        axis = axes[r, 2]
        grouped_bars(axis, ["tool"], {k: [runs[k]["tool"]] for k in controllers}, controllers,
                     f"{scenario}-{metric}")
        axis.set_ylabel(f"{name} ({unit_of(tables, metric, unit)})")
    for r, (scenario, pulses) in enumerate(knocks, start=len(scenarios)):
        axis = axes[r, 0]
        controllers = ordered({c for _, _, _, peaks in pulses for c in peaks})
        groups = [f"$q_{j}$, {start:g}–{end:g} s" for j, start, end, _ in pulses]
        metric, name, unit = PEAK_DEVIATION
        grouped_bars(axis, groups, {c: [peaks.get(c, math.nan) for _, _, _, peaks in pulses]
                                    for c in controllers}, controllers, f"{scenario}-{metric}")
        axis.set_ylabel(f"{name} ({unit_of(tables, metric, unit)})")
        axis.set_title(f"{scenario}: each knock's largest |e| on the joint it hits, until the "
                       "next knock", fontsize="small", loc="left")
    legend_row(legend_axis, axes)
    save(figure, out, "precision-suite", written, formats)
    return True


FIGURE_NAMES = tuple(figure.name for figure in FIGURES) + ("steady", "bars", "precision-suite")


def chosen(listed, known, option):
    """The names of `known` in the comma list `listed` (all of them if it is None), in
    `known`'s order, which is the order a full run writes them in."""
    if listed is None:
        return known
    names = [name for name in listed.split(",") if name]
    unknown = [name for name in names if name not in known]
    if unknown or not names:
        raise InputError(f"{option}: expected some of {','.join(known)}, got {listed!r}")
    return tuple(name for name in known if name in names)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--traces", required=True,
                        help="folder of <exp>-<controller>.csv run traces")
    parser.add_argument("--tables", help="tables.json of `eodbench tables` (bar charts)")
    parser.add_argument("--out", required=True, help="folder for the .png and .svg figures")
    parser.add_argument("--experiments", help="comma list, e.g. exp1,exp3 (default: all found)")
    parser.add_argument("--figures", help="comma list of the figures to write, some of "
                        f"{','.join(FIGURE_NAMES)} (default: all)")
    parser.add_argument("--formats", help="comma list, some of "
                        f"{','.join(FORMATS)} (default: all)")
    parser.add_argument("--laws", help="the laws' labels and colours as `eodbench --list-laws "
                        "--json` writes them (default: run eodbench: $EODBENCH, the build beside "
                        "this script, or PATH)")
    arguments = parser.parse_args(argv)

    try:
        try:
            use_laws(eodbench_laws.read_laws(arguments.laws))
        except eodbench_laws.LawsError as error:
            raise InputError(str(error)) from error
        selected = chosen(arguments.figures, FIGURE_NAMES, "--figures")
        formats = chosen(arguments.formats, FORMATS, "--formats")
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
            elif "bars" in selected or "precision-suite" in selected:
                print(f"figures.py: {arguments.tables} does not exist: no bar charts",
                      file=sys.stderr)
        # Everything is read before anything is written.
        loaded = {e: {c: read_trace(p) for c, p in found[e].items()} for e in experiments}
        bounds, pulses, suite = {}, {}, None
        if tables is not None:
            for e in experiments:
                for c in tables["experiments"].get(e, {}):
                    for metric, _ in BAR_METRICS:
                        table_values(tables, arguments.tables, e, c, metric)
                bounds[e] = gain_bounds(tables, arguments.tables, e)
            suite = precision_suite(tables, arguments.tables, experiments)
            pulses = {e: knock_pulses(tables, e) for e in experiments}
        for e in experiments:
            if "gains" in selected and "abftsmc" in loaded[e] and bounds.get(e) is None:
                print(f"figures.py: no experiments.{e}.abftsmc.parameters in --tables: the gains "
                      "figure has no projection bounds", file=sys.stderr)
    except InputError as error:
        print(f"figures.py: error: {error}", file=sys.stderr)
        return 2

    named = {c for e in experiments for c in loaded[e]}
    if tables is not None:
        named |= {c for e in experiments for c in tables["experiments"].get(e, {})}
    assign_colours(named)
    load_pyplot()
    os.makedirs(arguments.out, exist_ok=True)
    plt.rcParams.update({"figure.dpi": 100, "font.size": 9, "svg.hashsalt": "eodbench"})
    written = []
    for experiment in experiments:
        traces = loaded[experiment]
        for figure in FIGURES:
            if figure.name in selected:
                plot(figure, experiment, traces, bounds.get(experiment), pulses.get(experiment),
                     arguments.out, written, formats)
        if "steady" in selected:
            plot_steady(experiment, traces, arguments.out, written, formats)
        if tables is not None and "bars" in selected:
            plot_bars(experiment, tables, arguments.tables, arguments.out, written, formats)
    if suite is not None and "precision-suite" in selected:
        plot_precision(suite, tables, arguments.out, written, formats)
    for path in written:
        print(path)
    return 0


if __name__ == "__main__":
    # Matplotlib's layout depends, in its last bits, on the order of a set of strings, which
    # Python's per-process hash seed changes: an SVG's clip rectangles (and so their ids) then
    # differ from run to run. One fixed seed gives the same bytes every time.
    if os.environ.get("PYTHONHASHSEED") != "0":
        os.execve(sys.executable, [sys.executable, *sys.argv], {**os.environ, "PYTHONHASHSEED": "0"})
    sys.exit(main(sys.argv[1:]))
