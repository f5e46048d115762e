#!/usr/bin/env python3
"""Writes paired_runs.csv beside it: a small runs.csv (campaigns/README.md's columns, plus one
column eodbench does not know, after `reason`) whose scenarios exercise each branch of the
paired statistics (bench/campaign/paired.h) for tests/bench/campaign/paired_scipy_test.py:

  small  12 samples, controllers A, B, C, distinct |d|: the exact signed-rank distribution
  large  60 samples, A and B: more than 50, the normal approximation
  zeros  20 samples, A and B, some equal values (d = 0): zeros dropped, normal approximation
  ties   15 samples, A and B, dyadic values so that |d| ties exactly: normal approximation with
         the tie correction
  holes  10 samples, A and B, with diverged, invalid and empty-cell rows that are left out

    /usr/bin/python3 tests/bench/campaign/data/make_paired_runs.py   # rewrites the file
"""

import pathlib
import random

METRICS = ["rmse", "iae", "rmse_10s", "iae_paper", "settling_time", "steady_rmse", "limit_cycle",
           "max_error_after_settling", "effort", "saturation_fraction", "chattering"]


def main():
    rng = random.Random(20261217)
    header = ["run", "sample", "scenario", "controller", "/payload_mass", "status", "failed"]
    header += [f"{m}_q{j}" for m in METRICS for j in (1, 2, 3)] + ["reason", "provenance"]
    lines = [",".join(header)]
    run = 0

    def row(sample, scenario, controller, mass, status, values, reason=""):
        nonlocal run
        cells = [str(run), str(sample), scenario, controller, repr(mass), status, "0"]
        for m in METRICS:
            for j in range(3):
                v = values.get(m, [None] * 3)[j] if status == "ok" else None
                cells.append("" if v is None else repr(v))
        cells += [reason, "h" + str(run % 7)]
        lines.append(",".join(cells))
        run += 1

    def joints(base, spread):
        return {m: [round(base * (1 + j) + rng.uniform(-spread, spread), 6) for j in range(3)]
                for m in METRICS}

    for sample in range(12):
        mass = round(rng.uniform(0, 15), 4)
        for c, shift in (("A", 0.0), ("B", 0.3), ("C", -0.1)):
            row(sample, "small", c, mass, "ok", joints(1.0 + shift, 0.4))
    for sample in range(60):
        mass = round(rng.uniform(0, 15), 4)
        for c, shift in (("A", 0.0), ("B", 0.05)):
            row(sample, "large", c, mass, "ok", joints(2.0 + shift, 0.5))
    for sample in range(20):
        mass = round(rng.uniform(0, 15), 4)
        a = joints(1.5, 0.3)
        b = {m: list(v) for m, v in a.items()} if sample % 3 == 0 else joints(1.6, 0.3)
        row(sample, "zeros", "A", mass, "ok", a)
        row(sample, "zeros", "B", mass, "ok", b)
    for sample in range(15):
        mass = round(rng.uniform(0, 15), 4)
        a = {m: [rng.randrange(0, 16) / 4 for _ in range(3)] for m in METRICS}
        b = {m: [rng.randrange(0, 16) / 4 for _ in range(3)] for m in METRICS}
        row(sample, "ties", "A", mass, "ok", a)
        row(sample, "ties", "B", mass, "ok", b)
    for sample in range(10):
        mass = round(rng.uniform(0, 15), 4)
        a, b = joints(1.0, 0.5), joints(1.4, 0.5)
        if sample == 2:
            b["iae"][1] = None  # no value on one joint: out of the iae pairs only
        row(sample, "holes", "A", mass, "ok", a)
        if sample == 4:
            row(sample, "holes", "B", mass, "diverged", {}, "simulation unstable; qacc NaN")
        elif sample == 7:
            row(sample, "holes", "B", mass, "invalid", {}, "scenario refused")
        else:
            row(sample, "holes", "B", mass, "ok", b)
    out = pathlib.Path(__file__).with_name("paired_runs.csv")
    out.write_text("\n".join(lines) + "\n", encoding="utf-8")


if __name__ == "__main__":
    main()
