#!/usr/bin/env python3
"""`eodbench compare --json` against scipy and numpy (Debian 12: scipy 1.10).

    /usr/bin/python3 tests/bench/campaign/paired_scipy_test.py EODBENCH DATA/paired_runs.csv

Pairs the rows of the runs.csv itself (by scenario and sample, ok rows with a value on every
joint), and checks every block of eodbench's JSON to 1e-9: the mean difference (numpy), the
Wilcoxon signed-rank p (scipy.stats.wilcoxon; the case each block falls in is checked, and every
case must occur: exact, more than 50 differences, zeros, ties), the sign test
(scipy.stats.binomtest), Holm over the scenario's pairs x metrics (by hand: statsmodels is not in
Debian's scipy stack), Cohen's d_z, the rank-biserial correlation, the power formula, and
loosely the exact noncentral-t sample size (within one). The bootstrap interval: the same seed
gives the same bytes, another seed other intervals, each brackets the mean and lies near
scipy.stats.bootstrap's percentile interval. Exit 0 when everything holds.
"""

import csv
import json
import math
import pathlib
import subprocess
import sys
import tempfile
import warnings

import numpy as np
from scipy import stats

METRICS = ["iae", "rmse", "steady_rmse", "limit_cycle"]
TOLERANCE = 1e-9
failures = []


def check(condition, what):
    if not condition:
        failures.append(what)


def close(got, expected, what):
    ok = (got is None and expected is None) or (
        got is not None and expected is not None and
        abs(got - expected) <= TOLERANCE * max(1.0, abs(expected)))
    check(ok, f"{what}: eodbench {got}, reference {expected}")


def compare(eodbench, runs, out, *extra):
    result = subprocess.run([eodbench, "compare", str(runs), "--json", str(out), *extra],
                            capture_output=True, text=True, check=False)
    if result.returncode != 0:
        sys.exit(f"eodbench compare failed ({result.returncode}): {result.stderr}")
    return out.read_bytes(), result.stdout


def paired_values(runs):
    """{scenario: {controller: {sample: {metric: value or None}}}} from the CSV."""
    table = {}
    with open(runs, newline="", encoding="utf-8") as f:
        for row in csv.DictReader(f):
            values = {}
            for m in METRICS:
                cells = [row[f"{m}_q{j}"] for j in (1, 2, 3)]
                if row["status"] != "ok" or any(c == "" for c in cells):
                    values[m] = None
                else:
                    values[m] = (float(cells[0]) + float(cells[1])) + float(cells[2])
            table.setdefault(row["scenario"], {}).setdefault(row["controller"], {})[
                int(row["sample"])] = values
    return table


def differences(by_controller, a, b, metric):
    d = []
    for sample in sorted(by_controller[a]):
        x, y = by_controller[a][sample][metric], by_controller[b][sample][metric]
        if x is not None and y is not None:
            d.append(x - y)
    return np.array(d)


def wilcoxon_reference(d):
    """scipy's p and which case of bench/campaign/paired.h applies."""
    nonzero = d[d != 0]
    if len(nonzero) == 0:
        return None, "none"
    zeros = len(nonzero) < len(d)
    ties = len(np.unique(np.abs(nonzero))) < len(nonzero)
    if len(d) <= 50 and not zeros and not ties:
        return stats.wilcoxon(d).pvalue, "exact"
    if len(d) <= 50 and ties and not zeros:
        # scipy 1.10's default would use the exact table on floor(R+) here; eodbench documents
        # that it uses the normal approximation, which is scipy's method="approx".
        return stats.wilcoxon(d, method="approx").pvalue, "ties"
    case = "zeros" if zeros else ("ties" if ties else "large")
    return stats.wilcoxon(d).pvalue, case  # the default: approx, zeros dropped


def holm(p):
    """statsmodels' multipletests(method='holm')[1], NaN (None) left out of m."""
    index = [k for k, v in enumerate(p) if v is not None]
    order = sorted(index, key=lambda k: p[k])
    m = len(order)
    adjusted = [None] * len(p)
    running = 0.0
    for j, k in enumerate(order):
        running = max(running, (m - j) * p[k])
        adjusted[k] = min(1.0, running)
    return adjusted


def noncentral_power(dz, n):
    """The power of a two-sided paired t-test at 0.05 with n pairs at effect size d_z."""
    t = stats.t.ppf(0.975, n - 1)
    nc = abs(dz) * math.sqrt(n)
    return stats.nct.sf(t, n - 1, nc) + stats.nct.cdf(-t, n - 1, nc)


def check_block(block, d, label):
    close(block["n"], len(d), f"{label} n")
    close(block["mean_diff"], float(np.mean(d)), f"{label} mean_diff")
    p, case = wilcoxon_reference(d)
    close(block["wilcoxon"]["p"], p, f"{label} wilcoxon p ({case})")
    expected_method = {"none": "none", "exact": "exact"}.get(case, "normal")
    check(block["wilcoxon"]["method"] == expected_method,
          f"{label}: method {block['wilcoxon']['method']}, expected {expected_method}")
    positive, negative = int(np.sum(d > 0)), int(np.sum(d < 0))
    check(block["sign"]["positive"] == positive and block["sign"]["negative"] == negative and
          block["sign"]["zeros"] == len(d) - positive - negative, f"{label} sign counts")
    close(block["sign"]["p"], stats.binomtest(positive, positive + negative, 0.5).pvalue,
          f"{label} sign p")
    dz = float(np.mean(d) / np.std(d, ddof=1))
    close(block["cohen_dz"], dz, f"{label} cohen_dz")
    nonzero = d[d != 0]
    ranks = stats.rankdata(np.abs(nonzero))
    r_plus, r_minus = ranks[nonzero > 0].sum(), ranks[nonzero < 0].sum()
    close(block["wilcoxon"]["r_plus"], float(r_plus), f"{label} r_plus")
    close(block["rank_biserial"], float((r_plus - r_minus) / (r_plus + r_minus)),
          f"{label} rank_biserial")
    z = stats.norm.ppf(0.975) + stats.norm.ppf(0.8)
    formula = max(2, math.ceil((z / dz) ** 2 + stats.norm.ppf(0.975) ** 2 / 2))
    close(block["pairs_for_80_power"], formula, f"{label} pairs_for_80_power")
    # Within one of the exact answer, the smallest n whose noncentral-t power reaches 0.8: n + 1
    # reaches it, n − 2 does not (when there is one; below 2 there is no t-test).
    n = block["pairs_for_80_power"]
    check(noncentral_power(dz, n + 1) >= 0.8, f"{label}: {n + 1} pairs have power < 0.8")
    check(n - 2 < 2 or noncentral_power(dz, n - 2) < 0.8, f"{label}: {n - 2} pairs suffice")
    low, high = block["ci_low"], block["ci_high"]
    check(low <= block["mean_diff"] <= high, f"{label}: interval [{low}, {high}] misses the mean")
    reference = stats.bootstrap((d,), np.mean, method="percentile", n_resamples=5000,
                                random_state=1).confidence_interval
    width = reference.high - reference.low
    check(abs(low - reference.low) < 0.15 * width and abs(high - reference.high) < 0.15 * width,
          f"{label}: interval [{low}, {high}], scipy's percentile bootstrap "
          f"[{reference.low}, {reference.high}]")
    return case, block["wilcoxon"]["p"], block["sign"]["p"]


def main():
    # scipy warns that it switches to the normal approximation with zeros (as documented) and
    # that the noncentral t overflows at n = 2; neither is a failure.
    warnings.simplefilter("ignore")
    np.seterr(all="ignore")
    eodbench, runs = sys.argv[1], pathlib.Path(sys.argv[2])
    table = paired_values(runs)
    cases = set()
    with tempfile.TemporaryDirectory() as scratch:
        scratch = pathlib.Path(scratch)
        first, markdown = compare(eodbench, runs, scratch / "a.json", "--seed", "7")
        again, _ = compare(eodbench, runs, scratch / "b.json", "--seed", "7")
        other, _ = compare(eodbench, runs, scratch / "c.json", "--seed", "8")
        check(first == again, "the same seed gave different JSON")
        result = json.loads(first)
        other = json.loads(other)
        intervals = lambda r: [(b["ci_low"], b["ci_high"]) for s in r["scenarios"]
                               for p in s["pairs"] for b in p["paired"]]
        same = sum(x == y for x, y in zip(intervals(result), intervals(other)))
        check(same == 0, f"seeds 7 and 8 gave {same} identical intervals")
        check(result["metrics"] == METRICS, f"metrics {result['metrics']}")
        check("## small" in markdown and "after correction" in markdown, "no Markdown table")
    check([s["scenario"] for s in result["scenarios"]] == list(table),
          "scenarios not in order of first appearance")
    for scenario in result["scenarios"]:
        by_controller = table[scenario["scenario"]]
        wilcoxon_p, sign_p, blocks = [], [], []
        for pair in scenario["pairs"]:
            for block, metric in zip(pair["paired"], METRICS):
                check(block["metric"] == metric, f"block order {block['metric']}")
                label = f"{scenario['scenario']} {pair['a']}-{pair['b']} {metric}"
                d = differences(by_controller, pair["a"], pair["b"], metric)
                case, wp, sp = check_block(block, d, label)
                cases.add(case)
                wilcoxon_p.append(wp)
                sign_p.append(sp)
                blocks.append((block, label))
        for (block, label), w, s in zip(blocks, holm(wilcoxon_p), holm(sign_p)):
            close(block["wilcoxon"]["p_holm"], w, f"{label} wilcoxon p_holm")
            close(block["sign"]["p_holm"], s, f"{label} sign p_holm")
    check(cases >= {"exact", "large", "zeros", "ties"}, f"cases covered: {sorted(cases)}")
    holes = next(s for s in result["scenarios"] if s["scenario"] == "holes")
    check(holes["pairs"][0]["paired"][0]["n"] == 7 and holes["pairs"][0]["paired"][1]["n"] == 8,
          "holes: the diverged, invalid and empty rows were not left out")
    for failure in failures:
        print("FAIL:", failure)
    print(f"{len(failures)} failures; cases {sorted(cases)}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
