#!/usr/bin/env python3
"""Box plots and ECDFs of a campaign's runs.csv, one figure per scenario.

`eodbench sweep` and `eodbench merge` run this with the campaign's runs.csv; it writes
<scenario>-boxes.png (score, worst steady RMSE, worst limit cycle and mean settling time over
the three joints, one box per controller) and <scenario>-ecdf.png (the empirical distribution of
the score per controller). Byte-reproducible: no dates or software versions in the files.

    python3 scripts/campaign_figures.py --runs DIR/runs.csv --out DIR/figures --score iae
"""
import argparse
import csv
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


def number(cell):
    return float(cell) if cell != "" else None


def per_run(row, metric, combine):
    values = [number(row[f"{metric}_q{j}"]) for j in JOINTS]
    if any(v is None for v in values):
        return None
    return combine(values)


PANELS = [
    ("score", "score: {score} summed over the joints", lambda r, s: per_run(r, s, sum)),
    ("steady", "steady RMSE, worst joint (deg)", lambda r, s: per_run(r, "steady_rmse", max)),
    ("cycle", "limit cycle, worst joint (deg p-p)", lambda r, s: per_run(r, "limit_cycle", max)),
    ("settling", "settling time, mean of the joints (s)",
     lambda r, s: per_run(r, "settling_time", lambda v: sum(v) / len(v))),
]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--runs", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--score", default="iae")
    parser.add_argument("--title", default="campaign")
    args = parser.parse_args()
    with open(args.runs, newline="") as f:
        rows = list(csv.DictReader(f))
    scenarios, controllers = [], []
    for r in rows:
        if r["scenario"] not in scenarios:
            scenarios.append(r["scenario"])
        if r["controller"] not in controllers:
            controllers.append(r["controller"])
    os.makedirs(args.out, exist_ok=True)
    plt.rcParams["svg.hashsalt"] = "eodbench"
    metadata = {"Software": None}
    colours = plt.get_cmap("tab10" if len(controllers) <= 10 else "tab20")
    for scenario in scenarios:
        mine = [r for r in rows if r["scenario"] == scenario and r["status"] == "ok"]
        fig, axes = plt.subplots(1, len(PANELS), figsize=(4 * len(PANELS), 4))
        for ax, (_, label, value) in zip(axes, PANELS):
            data, names = [], []
            for c in controllers:
                values = [v for v in (value(r, args.score) for r in mine if r["controller"] == c)
                          if v is not None and math.isfinite(v)]
                data.append(values if values else [math.nan])
                names.append(f"{c}\n(n={len(values)})")
            boxes = ax.boxplot(data, patch_artist=True, showfliers=True)
            for k, patch in enumerate(boxes["boxes"]):
                patch.set_facecolor(colours(k % colours.N))
                patch.set_alpha(0.6)
            ax.set_xticks(range(1, len(names) + 1))
            ax.set_xticklabels(names, fontsize=8)
            ax.set_title(label.format(score=args.score), fontsize=9)
            ax.grid(axis="y", alpha=0.3)
        fig.suptitle(f"{args.title}: {scenario} ({len(mine)} finished runs)", fontsize=10)
        fig.tight_layout()
        fig.savefig(os.path.join(args.out, f"{scenario}-boxes.png"), dpi=100, metadata=metadata)
        plt.close(fig)

        fig, ax = plt.subplots(figsize=(6, 4))
        for k, c in enumerate(controllers):
            values = sorted(v for v in (per_run(r, args.score, sum) for r in mine
                                        if r["controller"] == c) if v is not None)
            if not values:
                continue
            ys = [(i + 1) / len(values) for i in range(len(values))]
            ax.step(values, ys, where="post", label=c, color=colours(k % colours.N))
        ax.set_xlabel(f"{args.score} summed over the joints")
        ax.set_ylabel("share of samples ≤ x")
        ax.set_title(f"{args.title}: {scenario}", fontsize=10)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(args.out, f"{scenario}-ecdf.png"), dpi=100, metadata=metadata)
        plt.close(fig)


if __name__ == "__main__":
    main()
