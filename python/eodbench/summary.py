"""read_summary: a campaign folder's summary.json as DataFrames."""

import dataclasses
import math
import pathlib
import re

import pandas as pd

from eodbench._files import FormatError, Fields, load_json
from eodbench.units import METRIC_UNITS

_JOINT_KEY = re.compile(r"^(?P<metric>.+)_q(?P<joint>[123])$")
_PAIRED_FIRST = ["scenario", "a", "b", "metric", "score", "unit", "n", "mean_diff", "ci_low",
                 "ci_high"]
_STATISTICS = ["n", "mean", "std", "median", "p5", "p95", "worst", "cvar95"]


@dataclasses.dataclass
class Summary:
    """summary.json (campaigns/README.md, "The statistics"), one DataFrame per table.

    cells: one row per scenario x controller x metric x joint: scenario, controller, metric
        (a metric's key, or "score": the campaign's score metric summed over the joints), joint
        (1-3; <NA> for the score and the tool's metrics), unit, and the statistics over the
        runs that finished with a value: n, mean, std, median, p5, p95, worst, cvar95
        (NaN where summary.json has null, when n is 0).
    failures: one row per scenario x controller: runs, invalid, diverged, failures (int), and
        failure_share with its 95 % Wilson interval failure_share_low/_high (and its k, n).
    pairs: one row per scenario and pair (a, b): a_beats_b with _low, _high, _k, _n, and the
        same for a_beats_b_finished.
    paired: one row per scenario x pair x compared metric, the paired statistics on d = a - b:
        metric, score (bool), unit, n, mean_diff, ci_low, ci_high, wilcoxon_n, wilcoxon_method,
        wilcoxon_r_plus, wilcoxon_r_minus, wilcoxon_p, wilcoxon_p_holm, sign_positive,
        sign_negative, sign_zeros, sign_p, sign_p_holm, cohen_dz, rank_biserial,
        pairs_for_80_power, sentence (a nested key k of j becomes column j_k).
    campaign, paired_settings, provenance: the objects of summary.json, as dicts; scenarios,
        controllers, vary: its lists; metrics: its "metrics" map ({key: {"unit",
        "description"}}).
    """

    cells: pd.DataFrame
    failures: pd.DataFrame
    pairs: pd.DataFrame
    paired: pd.DataFrame
    campaign: dict
    scenarios: list
    controllers: list
    vary: list
    metrics: dict
    paired_settings: dict
    provenance: dict


def read_summary(folder):
    """summary.json of a campaign folder (or the file itself) as a Summary.

    Units come from the file's "metrics" map (from eodbench.units for a summary.json written
    before it had one). Raises FormatError naming the file and the field.
    """
    path = pathlib.Path(folder)
    if path.suffix != ".json" or path.is_dir():
        path = path / "summary.json"
    document = load_json(path, "summary.json")
    f = Fields(path)
    units = f.metric_units(document)
    metrics = f.object(document, "metrics", "", optional=True)
    if units is None:
        units = dict(METRIC_UNITS)
        metrics = {key: {"unit": unit} for key, unit in METRIC_UNITS.items()}
    campaign = f.object(document, "campaign", "")
    score = f.text(campaign, "score", "campaign")

    def unit_of(key, where):
        if key not in units:
            raise FormatError(f"{path}: {where}: {key} is not in the file's \"metrics\" map")
        return units[key]

    cells, failures = [], []
    for c, cell in enumerate(f.array(document, "cells", "")):
        at = f"cells[{c}]"
        scenario = f.text(cell, "scenario", at)
        controller = f.text(cell, "controller", at)
        row = {"scenario": scenario, "controller": controller}
        for key in ("runs", "invalid", "diverged", "failures"):
            row[key] = _count(f, f.get(cell, key, at), f"{at}.{key}")
        row.update(_share(f, f.object(cell, "failure_share", at), "failure_share",
                          f"{at}.failure_share"))
        failures.append(row)
        cells.append(_statistics(f, scenario, controller, "score", pd.NA,
                                 unit_of(score, "campaign.score"),
                                 f.object(cell, "score", at), f"{at}.score"))
        for key, value in f.object(cell, "metrics", at).items():
            match = _JOINT_KEY.match(key)
            if match and match["metric"] in units:
                metric, joint = match["metric"], int(match["joint"])
            else:
                metric, joint = key, pd.NA
            cells.append(_statistics(f, scenario, controller, metric, joint,
                                     unit_of(metric, f"{at}.metrics.{key}"),
                                     _object(f, value, f"{at}.metrics.{key}"),
                                     f"{at}.metrics.{key}"))

    pairs, paired = [], []
    for p, pair in enumerate(f.array(document, "pairs", "")):
        at = f"pairs[{p}]"
        key = {"scenario": f.text(pair, "scenario", at), "a": f.text(pair, "a", at),
               "b": f.text(pair, "b", at)}
        row = dict(key)
        for share in ("a_beats_b", "a_beats_b_finished"):
            row.update(_share(f, f.object(pair, share, at), share, f"{at}.{share}"))
        pairs.append(row)
        for b, block in enumerate(f.array(pair, "paired", at)):
            where = f"{at}.paired[{b}]"
            flat = dict(key)
            flat.update(_flatten(f, _object(f, block, where), "", where))
            if "unit" not in flat or "metric" not in flat:
                raise FormatError(f"{path}: {where}: expected a metric and its unit")
            paired.append(flat)

    cells_frame = pd.DataFrame(cells, columns=["scenario", "controller", "metric", "joint",
                                               "unit"] + _STATISTICS)
    cells_frame["joint"] = cells_frame["joint"].astype("Int64")
    cells_frame["n"] = cells_frame["n"].astype("int64")
    return Summary(
        cells=cells_frame,
        failures=pd.DataFrame(failures),
        pairs=pd.DataFrame(pairs),
        paired=_first(pd.DataFrame(paired), _PAIRED_FIRST),
        campaign=campaign,
        scenarios=list(f.array(document, "scenarios", "")),
        controllers=list(f.array(document, "controllers", "")),
        vary=list(f.array(document, "vary", "")),
        metrics=metrics,
        paired_settings=f.object(document, "paired_settings", ""),
        provenance=f.object(document, "provenance", "", optional=True) or {},
    )


def _first(frame, columns):
    """`frame` with `columns` (those it has) first, the others after them in their order."""
    first = [c for c in columns if c in frame.columns]
    return frame[first + [c for c in frame.columns if c not in first]]


def _object(f, value, where):
    if not isinstance(value, dict):
        f.fail(where, "an object", value)
    return value


def _count(f, value, where):
    if isinstance(value, bool) or not isinstance(value, int) or value < 0:
        f.fail(where, "a whole number ≥ 0", value)
    return value


def _statistics(f, scenario, controller, metric, joint, unit, stats, where):
    row = {"scenario": scenario, "controller": controller, "metric": metric, "joint": joint,
           "unit": unit}
    for key in _STATISTICS:
        value = f.get(stats, key, where)
        row[key] = (_count(f, value, f"{where}.{key}") if key == "n"
                    else f.number(value, f"{where}.{key}", nullable=True))
    return row


def _share(f, share, name, where):
    """{"share", "low", "high", "k", "n"} as columns name, name_low, name_high, name_k, name_n."""
    out = {}
    for key in ("share", "low", "high", "k", "n"):
        column = name if key == "share" else f"{name}_{key}"
        out[column] = f.number(f.get(share, key, where), f"{where}.{key}", nullable=True)
    return out


def _flatten(f, obj, prefix, where):
    """A paired block's keys, nested objects joined with "_"; null numbers become NaN."""
    out = {}
    for key, value in obj.items():
        name = f"{prefix}{key}"
        if isinstance(value, dict):
            out.update(_flatten(f, value, name + "_", f"{where}.{key}"))
        elif value is None:
            out[name] = math.nan
        elif isinstance(value, (bool, str)):
            out[name] = value
        elif isinstance(value, (int, float)):
            out[name] = float(value) if isinstance(value, float) else value
        else:
            f.fail(f"{where}.{key}", "a number, a string, a boolean, null or an object", value)
    return out
