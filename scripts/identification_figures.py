#!/usr/bin/env python3
"""The identification's profiles as one figure: J against each fitted parameter, the others
held at the fit (eodbench identify, reports/identification.json), the fit marked.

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
    figure, axes = plt.subplots(rows, columns, figsize=(11.0, 3.2 * rows), constrained_layout=True,
                                squeeze=False)
    figure.suptitle("Identification profiles: J = Σ log²(ours/paper) against each parameter, "
                    "the others at the fit")
    for axis, p in zip(axes.flat, profiles):
        key = p["key"]
        discrete = key == "latency_samples"
        axis.plot(p["values"], p["objective"], "o" if discrete else "o-", color="#1f77b4",
                  markersize=4)
        axis.axvline(fit[key], color="#d62728", linestyle="--", linewidth=1, label="fit")
        unit = UNITS.get(key, "")
        axis.set_xlabel(f"{key}" + (f" ({unit})" if unit else ""))
        axis.set_ylabel("J")
        axis.set_title(f"{key}: {p.get('verdict', '')}", fontsize=9)
        axis.grid(True, alpha=0.3)
    for axis in list(axes.flat)[len(profiles):]:
        axis.set_visible(False)
    axes.flat[0].legend(loc="best", fontsize="x-small")
    os.makedirs(arguments.out, exist_ok=True)
    for extension in ("png", "svg"):
        path = os.path.join(arguments.out, f"identification-profiles.{extension}")
        temporary = path + ".tmp"
        figure.savefig(temporary, format=extension, metadata={"Software": None} if extension == "png" else {"Date": None})
        os.replace(temporary, path)
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
