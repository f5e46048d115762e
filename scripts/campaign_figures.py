#!/usr/bin/env python3
"""Box plots, paired differences and ECDFs of a campaign's runs.csv, per scenario.

`eodbench sweep` and `eodbench merge` run this with the campaign's runs.csv; it writes, per
scenario:

  <scenario>-boxes.png  top row: per controller, the score, the worst joint's steady RMSE and
                        limit cycle and the mean settling time over the joints, one value per
                        finished run; bottom row, beside them: the paired differences A - B, per
                        sample (the same arm for both), for each pair and compared metric of
                        summary.json (the score, then rmse, steady_rmse and limit_cycle, each
                        summed over the joints), with a zero line and the mean's 95 % bootstrap
                        interval from summary.json
  <scenario>-ecdf.png   the empirical distribution of the score per controller

A distribution is drawn as a box (quartiles, whiskers to 1.5 IQR) over its points only when it
has at least MIN_BOX_SAMPLES values; with fewer, as its points alone, since quartiles of a
handful of values say less than the values do. Each set's n is under its label. Every numeric
axis names its unit; legends sit outside the axes. Byte-reproducible: no dates or software
versions in the files, points spread sideways by a fixed rule (no random jitter).

    python3 scripts/campaign_figures.py --runs DIR/runs.csv --out DIR/figures --score iae

summary.json is read from beside runs.csv (--summary to name another); without it the
differences are drawn for every pair of controllers, without intervals.
"""
import argparse
import csv
import json
import math
import os
import sys

# Exit code 4 means "matplotlib is not installed": eodbench then draws no figures and says so
# (exit 0); any other failure (a full disk, say) makes the sweep fail with exit 2.
try:
    import matplotlib
except ImportError:
    sys.stderr.write("campaign_figures.py: matplotlib is not installed\n")
    sys.exit(4)

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

JOINTS = (1, 2, 3)
MIN_BOX_SAMPLES = 10  # a box (and its quartiles) from at least this many values, else points
FORMATS = ("png", "svg")

# The unit of each metric a campaign can score or compare on (bench/metrics/metric_table.h);
# summary.json's own "metrics" or paired "unit" take precedence where they give one.
UNITS = {"rmse": "deg", "iae": "deg·s", "rmse_10s": "deg", "iae_paper": "deg·s$^{1/2}$",
         "steady_rmse": "deg", "limit_cycle": "deg", "effort": "V²·s", "settling_time": "s"}
NAMES = {"rmse": "RMSE", "iae": "IAE", "rmse_10s": "RMSE over 10 s", "iae_paper": "IAE (paper)",
         "steady_rmse": "steady RMSE", "limit_cycle": "limit cycle", "effort": "effort"}
DEFAULT_COMPARED = ("rmse", "steady_rmse", "limit_cycle")  # after the score, as summary.json


class InputError(Exception):
    """Bad input: one line naming the file and what was expected, exit 2."""


def number(cell):
    return float(cell) if cell not in ("", None) else None


def per_run(row, metric, combine):
    try:
        values = [number(row[f"{metric}_q{j}"]) for j in JOINTS]
    except KeyError as error:
        raise InputError(f"no column {error} in runs.csv") from error
    if any(v is None for v in values):
        return None
    return combine(values)


def unit(metric, summary):
    """The unit of `metric`: summary.json's "metrics" entry, else UNITS."""
    listed = summary.get("metrics") if isinstance(summary, dict) else None
    entry = listed.get(metric) if isinstance(listed, dict) else None
    if isinstance(entry, dict) and isinstance(entry.get("unit"), str) and entry["unit"]:
        return entry["unit"]
    return UNITS.get(metric, "1")


PANELS = [
    ("score", "score: {score_name} summed over the joints ({score_unit})",
     lambda r, s: per_run(r, s, sum)),
    ("steady", "steady RMSE, worst joint (deg)", lambda r, s: per_run(r, "steady_rmse", max)),
    ("cycle", "limit cycle, worst joint (deg, p-p)", lambda r, s: per_run(r, "limit_cycle", max)),
    ("settling", "settling time, mean of the joints (s)",
     lambda r, s: per_run(r, "settling_time", lambda v: sum(v) / len(v))),
]


def spread(n):
    """Sideways offsets of n points about their position, in [-0.18, 0.18]: golden-ratio steps,
    so that points of equal value do not hide each other, the same for the same n every time."""
    return [0.36 * (((k * 0.6180339887498949) % 1.0) - 0.5) for k in range(n)]


def distribution(ax, position, values, colour, gid):
    """`values` at x = position: a box over the points if there are MIN_BOX_SAMPLES or more,
    else the points alone. The artists are named (gid) box-<gid> and points-<gid> in an SVG."""
    if not values:
        return
    if len(values) >= MIN_BOX_SAMPLES:
        boxes = ax.boxplot([values], positions=[position], widths=0.45, patch_artist=True,
                           showfliers=False, manage_ticks=False)
        for patch in boxes["boxes"]:
            patch.set_facecolor(colour)
            patch.set_alpha(0.45)
            patch.set_gid(f"box-{gid}")
        for median in boxes["medians"]:
            median.set_color("black")
    points = ax.scatter([position + dx for dx in spread(len(values))], values, s=9,
                        color=colour, edgecolors="black", linewidths=0.3, alpha=0.8, zorder=3)
    points.set_gid(f"points-{gid}")


def paired_differences(rows, scenario, a, b, metric):
    """d = A - B of `metric` summed over the joints, per sample where both runs finished (ok)
    with a value on every joint, in sample order (the pairing of summary.json's paired)."""
    runs = {}
    for r in rows:
        if r["scenario"] == scenario and r["controller"] in (a, b) and r["status"] == "ok":
            value = per_run(r, metric, sum)
            if value is not None and math.isfinite(value):
                runs[(r["controller"], int(r["sample"]))] = value
    samples = sorted({s for c, s in runs if c == a} & {s for c, s in runs if c == b})
    return [runs[(a, s)] - runs[(b, s)] for s in samples]


def compared(summary, scenario, controllers, score):
    """[(a, b, [(metric, unit or None, ci_low, ci_high, mean)])] for `scenario`: summary.json's
    pairs and their paired metrics in its order, else every pair of `controllers` on the score
    and DEFAULT_COMPARED, without intervals."""
    pairs = summary.get("pairs") if isinstance(summary, dict) else None
    if isinstance(pairs, list):
        found = []
        for pair in pairs:
            if not isinstance(pair, dict) or pair.get("scenario") != scenario:
                continue
            metrics = []
            for entry in pair.get("paired", []):
                if isinstance(entry, dict) and isinstance(entry.get("metric"), str):
                    metrics.append((entry["metric"], entry.get("unit"), entry.get("ci_low"),
                                    entry.get("ci_high"), entry.get("mean_diff")))
            found.append((pair.get("a"), pair.get("b"), metrics))
        if found:
            return found
    metrics = [(m, None, None, None, None)
               for m in (score,) + tuple(m for m in DEFAULT_COMPARED if m != score)]
    return [(controllers[i], controllers[j], metrics)
            for i in range(len(controllers)) for j in range(i + 1, len(controllers))]


def save(fig, out, stem, formats):
    for extension in formats:
        plt.rcParams["svg.hashsalt"] = stem
        metadata = {"Date": None} if extension == "svg" else {"Software": None}
        fig.savefig(os.path.join(out, f"{stem}.{extension}"), dpi=100, format=extension,
                    metadata=metadata)
    plt.close(fig)


def legend_above(fig, handles, labels):
    """The legend as a row above the panels, clear of the data."""
    fig.legend(handles, labels, loc="upper center", ncol=max(len(labels), 1), frameon=False,
               fontsize=8, bbox_to_anchor=(0.5, 0.955))


def draw_scenario(rows, scenario, controllers, summary, args, colours, formats):
    mine = [r for r in rows if r["scenario"] == scenario and r["status"] == "ok"]
    score_name, score_unit = NAMES.get(args.score, args.score), unit(args.score, summary)
    pairs = compared(summary, scenario, controllers, args.score)
    metric_order = []
    for _, _, metrics in pairs:
        for entry in metrics:
            if entry[0] not in metric_order:
                metric_order.append(entry[0])
    columns = max(len(PANELS), len(metric_order))
    fig, axes = plt.subplots(2, columns, figsize=(4 * columns, 8.6), squeeze=False)
    for ax, (key, title, value) in zip(axes[0], PANELS):
        names = []
        for k, c in enumerate(controllers):
            values = [v for v in (value(r, args.score) for r in mine if r["controller"] == c)
                      if v is not None and math.isfinite(v)]
            distribution(ax, k + 1, values, colours(k % colours.N), f"{key}-{c}")
            names.append(f"{c}\n(n={len(values)})")
        ax.set_xticks(range(1, len(names) + 1))
        ax.set_xticklabels(names, fontsize=8)
        ax.set_xlim(0.4, len(names) + 0.6)
        ax.set_ylabel(title.format(score_name=score_name, score_unit=score_unit), fontsize=8)
        ax.set_title(title.split(" (")[0].format(score_name=score_name), fontsize=9)
        ax.grid(axis="y", alpha=0.3)
    for ax in axes[0][len(PANELS):]:
        ax.set_visible(False)

    ci_handle = None
    for column, metric in enumerate(metric_order):
        ax = axes[1][column]
        names = []
        metric_unit = None
        for k, (a, b, metrics) in enumerate(pairs):
            entry = next((e for e in metrics if e[0] == metric), None)
            if entry is None:
                continue
            metric_unit = metric_unit or entry[1]
            d = paired_differences(rows, scenario, a, b, metric)
            distribution(ax, k + 1, d, "0.55", f"paired-{metric}-{a}-{b}")
            _, _, low, high, mean = entry
            if all(isinstance(x, (int, float)) for x in (low, high, mean)):
                ci_handle = ax.errorbar([k + 1.38], [mean], yerr=[[mean - low], [high - mean]],
                                        fmt="D", color="black", markersize=4, capsize=3,
                                        linewidth=1.2, zorder=4)
                ci_handle[0].set_gid(f"ci-{metric}-{a}-{b}")
            names.append(f"{a} − {b}\n(n={len(d)})")
        ax.axhline(0.0, color="black", linewidth=0.8)
        ax.set_xticks(range(1, len(names) + 1))
        ax.set_xticklabels(names, fontsize=8)
        ax.set_xlim(0.4, len(names) + 0.8)
        shown_unit = metric_unit or unit(metric, summary)
        ax.set_ylabel(f"A − B, {NAMES.get(metric, metric)} summed over the joints "
                      f"({shown_unit})", fontsize=8)
        ax.set_title(f"paired: {NAMES.get(metric, metric)}"
                     + (" (the score)" if metric == args.score else ""), fontsize=9)
        ax.grid(axis="y", alpha=0.3)
    for ax in axes[1][len(metric_order):]:
        ax.set_visible(False)

    handles = [plt.Rectangle((0, 0), 1, 1, color=colours(k % colours.N), alpha=0.6)
               for k in range(len(controllers))]
    labels = list(controllers)
    labels.append(f"box: n ≥ {MIN_BOX_SAMPLES} values (else the points alone)")
    handles.append(plt.Rectangle((0, 0), 1, 1, facecolor="white", edgecolor="black"))
    if ci_handle is not None:
        handles.append(ci_handle)
        labels.append("mean difference, 95 % bootstrap interval (summary.json)")
    legend_above(fig, handles, labels)
    fig.suptitle(f"{args.title}: {scenario} ({len(mine)} finished runs); bottom: paired "
                 "differences A − B on the same arm (below 0: A lower, better)", fontsize=10)
    fig.tight_layout(rect=(0, 0, 1, 0.93), h_pad=2.0)
    save(fig, args.out, f"{scenario}-boxes", formats)

    fig, ax = plt.subplots(figsize=(6, 4.4))
    for k, c in enumerate(controllers):
        values = sorted(v for v in (per_run(r, args.score, sum) for r in mine
                                    if r["controller"] == c) if v is not None)
        if not values:
            continue
        ys = [(i + 1) / len(values) for i in range(len(values))]
        ax.step(values, ys, where="post", label=f"{c} (n={len(values)})",
                color=colours(k % colours.N))
    ax.set_xlabel(f"score: {score_name} summed over the joints ({score_unit})")
    ax.set_ylabel("share of samples with a score ≤ x (0 to 1)")
    ax.set_ylim(0.0, 1.05)
    ax.grid(alpha=0.3)
    handles, labels = ax.get_legend_handles_labels()
    if handles:
        ax.legend(handles, labels, fontsize=8, loc="lower center", bbox_to_anchor=(0.5, 1.01),
                  ncol=len(labels), frameon=False)
    fig.suptitle(f"{args.title}: {scenario}", fontsize=10)
    fig.tight_layout()
    save(fig, args.out, f"{scenario}-ecdf", formats)


def read_summary(path, required):
    if not os.path.exists(path):
        if required:
            raise InputError(f"{path}: --summary: no such file")
        return None
    try:
        with open(path, encoding="utf-8") as handle:
            summary = json.load(handle)
    except (OSError, ValueError) as error:
        raise InputError(f"{path}: expected a campaign's summary.json ({error})") from error
    if not isinstance(summary, dict):
        raise InputError(f"{path}: expected a JSON object (a campaign's summary.json)")
    return summary


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--runs", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--score", default="iae")
    parser.add_argument("--title", default="campaign")
    parser.add_argument("--summary", help="summary.json (default: beside --runs)")
    parser.add_argument("--formats", default="png", help="comma list of png, svg (default png)")
    args = parser.parse_args()
    try:
        formats = [f for f in args.formats.split(",") if f]
        if not formats or any(f not in FORMATS for f in formats):
            raise InputError(f"--formats: expected some of {','.join(FORMATS)}, got "
                             f"{args.formats!r}")
        try:
            with open(args.runs, newline="", encoding="utf-8") as f:
                rows = list(csv.DictReader(f))
        except OSError as error:
            raise InputError(f"{args.runs}: cannot read: {error.strerror}") from error
        missing = [c for c in ("sample", "scenario", "controller", "status")
                   if rows and c not in rows[0]]
        if missing:
            raise InputError(f"{args.runs}: missing column(s) {', '.join(missing)}")
        summary_path = args.summary or os.path.join(os.path.dirname(args.runs), "summary.json")
        summary = read_summary(summary_path, args.summary is not None)
        scenarios, controllers = [], []
        for r in rows:
            if r["scenario"] not in scenarios:
                scenarios.append(r["scenario"])
            if r["controller"] not in controllers:
                controllers.append(r["controller"])
        os.makedirs(args.out, exist_ok=True)
        colours = plt.get_cmap("tab10" if len(controllers) <= 10 else "tab20")
        for scenario in scenarios:
            draw_scenario(rows, scenario, controllers, summary, args, colours, formats)
    except (InputError, ValueError) as error:
        sys.stderr.write(f"campaign_figures.py: error: {args.runs}: {error}\n"
                         if isinstance(error, ValueError) else
                         f"campaign_figures.py: error: {error}\n")
        return 2
    return 0


if __name__ == "__main__":
    # Matplotlib's layout depends, in its last bits, on the order of a set of strings, which
    # Python's per-process hash seed changes: an SVG's clip rectangles (and so their ids) then
    # differ from run to run. One fixed seed gives the same bytes every time.
    if os.environ.get("PYTHONHASHSEED") != "0":
        os.execve(sys.executable, [sys.executable, *sys.argv], {**os.environ, "PYTHONHASHSEED": "0"})
    sys.exit(main())
