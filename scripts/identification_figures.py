#!/usr/bin/env python3
"""The identification's profiles as one figure: J against each fitted parameter, every other one
re-optimised at each value (the profile), beside the slice with the others held at the fit
(eodbench identify, reports/identification.json); the fit, the band J_fit + delta and the
identified range marked.

Usage: identification_figures.py --identification reports/identification.json --out reports/figures

Writes identification-profiles.png and .svg. Regenerating gives the same bytes (no dates, a
fixed SVG hash salt). A malformed identification.json is an error (exit 2) naming the field.
"""
import argparse
import json
import os
import sys


class InputError(Exception):
    pass


def read_profiles(path):
    try:
        with open(path, encoding="utf-8") as f:
            document = json.load(f)
    except (OSError, ValueError) as error:
        raise InputError(f"{path}: {error}")
    profiles = document.get("profiles") if isinstance(document, dict) else None
    if not isinstance(profiles, list) or not profiles:
        raise InputError(f"{path}: profiles: expected a list of {{key, values, objective, verdict}}")
    fit = document.get("fit", {}).get("values") if isinstance(document.get("fit"), dict) else None
    if not isinstance(fit, dict):
        raise InputError(f"{path}: fit.values: expected an object of the fitted values")
    for k, p in enumerate(profiles):
        where = f"{path}: profiles[{k}]"
        if not isinstance(p, dict) or not isinstance(p.get("key"), str):
            raise InputError(f"{where}.key: expected a parameter name")
        values, objective = p.get("values"), p.get("objective")
        if (not isinstance(values, list) or not isinstance(objective, list)
                or len(values) != len(objective) or len(values) < 2
                or not all(isinstance(v, (int, float)) for v in values + objective)):
            raise InputError(f"{where}: expected values and objective, two lists of numbers "
                             "of one length (at least 2)")
        if p["key"] not in fit:
            raise InputError(f"{path}: fit.values.{p['key']}: missing for profile {p['key']}")
    return profiles, fit


def document_delta(path):
    with open(path, encoding="utf-8") as f:
        delta = json.load(f).get("procedure", {}).get("delta")
    return delta if isinstance(delta, (int, float)) else None


def fit_objective(path):
    with open(path, encoding="utf-8") as f:
        objective = json.load(f).get("fit", {}).get("objective")
    return objective if isinstance(objective, (int, float)) else None


UNITS = {"worm_efficiency": "", "drag_nm": "N·m", "backlash_deg": "deg", "deadband_v": "V",
         "resistance_scale": "", "latency_samples": "samples"}


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--identification", required=True, help="identification.json")
    parser.add_argument("--out", required=True, help="folder for the figure")
    arguments = parser.parse_args(argv)
    try:
        profiles, fit = read_profiles(arguments.identification)
    except InputError as error:
        print(f"identification_figures.py: error: {error}", file=sys.stderr)
        return 2
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as error:
        print(f"identification_figures.py: {error}; install Debian's python3-matplotlib and run "
              "with /usr/bin/python3", file=sys.stderr)
        return 2
    plt.rcParams.update({"figure.dpi": 100, "font.size": 9, "svg.hashsalt": "eodbench"})
    columns = 3
    rows = (len(profiles) + columns - 1) // columns
    # A row of its own above the panels for the legend, so that it covers no data.
    figure = plt.figure(figsize=(11.0, 3.2 * rows + 0.35), constrained_layout=True)
    grid = figure.add_gridspec(rows + 1, columns, height_ratios=[0.35] + [3.2] * rows)
    legend_axis = figure.add_subplot(grid[0, :])
    legend_axis.set_axis_off()
    axes = [[figure.add_subplot(grid[r + 1, c]) for c in range(columns)] for r in range(rows)]
    flat = [axis for row in axes for axis in row]
    figure.suptitle("Identification profiles: J = Σ log²(ours/paper) against each parameter, "
                    "the others re-optimised (profile) or frozen at the fit (slice)")
    delta = document_delta(arguments.identification)
    best = fit_objective(arguments.identification)
    for axis, p in zip(flat, profiles):
        key = p["key"]
        discrete = key == "latency_samples"
        slice_ = p.get("slice") if isinstance(p.get("slice"), dict) else None
        if slice_ and slice_.get("values"):
            axis.plot(slice_["values"], slice_["objective"], "s" if discrete else "s:",
                      color="#7f7f7f", markersize=3, linewidth=1, label="slice (others frozen)")
        axis.plot(p["values"], p["objective"], "o" if discrete else "o-", color="#1f77b4",
                  markersize=4, label="profile (others re-optimised)")
        axis.axvline(fit[key], color="#d62728", linestyle="--", linewidth=1, label="fit")
        if delta is not None and best is not None:
            axis.axhline(best + delta, color="#2ca02c", linestyle="-", linewidth=0.8,
                         label="J at the fit + Δ")
        identified = p.get("identified")
        if isinstance(identified, list) and len(identified) == 2:
            axis.axvspan(identified[0], identified[1], color="#2ca02c", alpha=0.12,
                         label="identified range")
        axis.set_yscale("log")
        unit = UNITS.get(key, "")
        axis.set_xlabel(f"{key}" + (f" ({unit})" if unit else ""))
        axis.set_ylabel("J (log scale)")
        axis.set_title(f"{key}: {p.get('verdict', '')}", fontsize=9)
        axis.grid(True, alpha=0.3)
    for axis in flat[len(profiles):]:
        axis.set_visible(False)
    handles, labels = flat[0].get_legend_handles_labels()
    legend_axis.legend(handles, labels, loc="center", ncol=len(labels), frameon=False,
                       fontsize="small", borderaxespad=0.0)
    os.makedirs(arguments.out, exist_ok=True)
    for extension in ("png", "svg"):
        path = os.path.join(arguments.out, f"identification-profiles.{extension}")
        temporary = path + ".tmp"
        figure.savefig(temporary, format=extension, metadata={"Software": None} if extension == "png" else {"Date": None})
        os.replace(temporary, path)
        print(path)
    return 0


if __name__ == "__main__":
    # Matplotlib's layout depends, in its last bits, on the order of a set of strings, which
    # Python's per-process hash seed changes: an SVG's clip rectangles (and so their ids) then
    # differ from run to run. One fixed seed gives the same bytes every time.
    if os.environ.get("PYTHONHASHSEED") != "0":
        os.execve(sys.executable, [sys.executable, *sys.argv], {**os.environ, "PYTHONHASHSEED": "0"})
    sys.exit(main(sys.argv[1:]))
