#!/usr/bin/python3
"""The instant of an experiment at which the controllers' arms differ most, for `eodbench render
--sequence` (reports/figures/exp3-sequence.png).

    /usr/bin/python3 scripts/sequence_instant.py --traces build/traces --experiment exp3 \\
        --controllers abftsmc,rcsmc,pid --window 10,15

reads <traces>/<experiment>-<controller>.csv (`eodbench tables --traces`) and prints one time in
seconds (3 decimals): among the rows with t in [a, b) where every controller is within
--within-deg (default 1 deg) of its reference on every joint, the row where the controllers'
joint angles differ most (the largest, over the joints, of max - min over the controllers).
The first condition leaves out the slews: there every controller lags its reference alike, at
the motors' full speed, and a picture would show that shared lag rather than what separates
them. The traces must share their time grid (one scenario, one timestep).

Exit codes: 0 printed, 2 bad input (one line naming the file or option and what was expected).
"""
import argparse
import os
import sys

import numpy as np

import figures  # beside this script: read_trace, tracking_error


def parse_window(text):
    try:
        low, high = (float(x) for x in text.split(","))
    except ValueError as error:
        raise figures.InputError(f"--window: expected a,b in seconds, got {text!r}") from error
    if not low < high:
        raise figures.InputError(f"--window: expected a < b, got {text!r}")
    return low, high


def instant(traces, window, within_deg):
    """The time of the row described above, from {controller: trace}."""
    names = list(traces)
    t = traces[names[0]]["t"]
    for name in names[1:]:
        other = traces[name]["t"]
        if len(other) != len(t) or not np.array_equal(other, t):
            raise figures.InputError(f"{name}: its trace's time column differs from {names[0]}'s: "
                                     "expected runs of one scenario")
    joints = figures.JOINTS
    angles = np.stack([np.stack([traces[c][f"q{j}"] for j in joints]) for c in names])
    errors = np.stack([np.stack([figures.tracking_error(traces[c], j) for j in joints])
                       for c in names])
    spread = (angles.max(axis=0) - angles.min(axis=0)).max(axis=0)
    eligible = (t >= window[0]) & (t < window[1]) & (np.abs(errors) <= within_deg).all(axis=(0, 1))
    if not eligible.any():
        raise figures.InputError(f"no row in [{window[0]:g}, {window[1]:g}) s has every "
                                 f"controller within {within_deg:g} deg of its reference")
    return float(t[np.flatnonzero(eligible)[np.argmax(spread[eligible])]])


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--traces", required=True, help="folder of <exp>-<controller>.csv")
    parser.add_argument("--experiment", required=True, help="e.g. exp3")
    parser.add_argument("--controllers", required=True, help="comma list, at least two")
    parser.add_argument("--window", required=True, help="a,b: the rows with a <= t < b (s)")
    parser.add_argument("--within-deg", type=float, default=1.0,
                        help="how close to its reference every controller must be (deg)")
    arguments = parser.parse_args(argv)
    try:
        controllers = [c for c in arguments.controllers.split(",") if c]
        if len(controllers) < 2:
            raise figures.InputError(f"--controllers: expected two or more names, got "
                                     f"{arguments.controllers!r}")
        if not arguments.within_deg > 0:
            raise figures.InputError(f"--within-deg: expected a positive number of degrees, got "
                                     f"{arguments.within_deg:g}")
        window = parse_window(arguments.window)
        traces = {c: figures.read_trace(os.path.join(arguments.traces,
                                                     f"{arguments.experiment}-{c}.csv"))
                  for c in controllers}
        print(f"{instant(traces, window, arguments.within_deg):.3f}")
    except figures.InputError as error:
        print(f"sequence_instant.py: error: {error}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
