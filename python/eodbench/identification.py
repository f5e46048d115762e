"""read_identification: `eodbench identify`'s identification.json as DataFrames."""

import dataclasses

import pandas as pd

from eodbench._files import Fields, load_json
from eodbench.units import EFFECT_UNITS, METRIC_UNITS

# The six fitted numbers of a point ("ours", "log_ratio"), in the objective's order
# (bench/identify/identify.h, FitNumbers): settling q1..q3, then rmse_10s q1..q3.
FIT_CELLS = [("settling_time", 1), ("settling_time", 2), ("settling_time", 3),
             ("rmse_10s", 1), ("rmse_10s", 2), ("rmse_10s", 3)]


@dataclasses.dataclass
class Identification:
    """identification.json (bench/identify/README.md), one DataFrame per table.

    fit: one row per fitted parameter (index: its scenario key, e.g. drag_nm): value (the fit,
        rounded to the scenario files' decimals), unit, before (the hand-picked starting
        profile), search_low/search_high (the box searched; the latency's grid ends), prior_low
        /prior_high, identified_low/identified_high (where its profile stays within delta of
        the best), verdict (the profile's) and slice_verdict (a one-parameter slice's).
    cells: the six fitted numbers at the hand-picked point and at the fit: point ("before",
        "fit"), metric (settling_time, rmse_10s), joint, unit, ours, paper (the target),
        log_ratio (log(ours / paper)).
    profiles: long, one row per point of each parameter's profile: parameter, kind ("profile":
        the others re-optimised; "slice": the others held at the fit), value, objective.
    basins: the fit's basins: objective, ok, starts, one column per parameter (its value).
    evidence_set: the arms within delta of the best: label, objective, one column per
        parameter.
    out_of_sample: every cell of the paper's Tables 4-9 predicted with the fitted arm:
        experiment, controller, joint, metric, unit, ours, paper, log_ratio (NaN where the file
        has null), in_sample (the six fitted cells).
    claims: the paper's claims judged out of sample: id, claim, holds, evidence.
    objective: {"before", "fit", "fit_unrounded", "per_latency": {latency: J}}.
    raw: the whole document, for what has no table here (paper_like, retuned,
        settling_readings, paper_size_steps, procedure, target).
    """

    fit: pd.DataFrame
    cells: pd.DataFrame
    profiles: pd.DataFrame
    basins: pd.DataFrame
    evidence_set: pd.DataFrame
    out_of_sample: pd.DataFrame
    claims: pd.DataFrame
    objective: dict
    raw: dict


def read_identification(path):
    """identification.json as an Identification. Units: eodbench.units (the file has none).

    Raises FormatError naming the file and the field for anything eodbench would not write.
    """
    document = load_json(path, "identification.json")
    f = Fields(path)
    fit = f.object(document, "fit", "")
    before = f.object(document, "before", "")
    values = f.object(fit, "values", "fit")
    before_values = f.object(before, "values", "before")
    procedure = f.object(document, "procedure", "")
    bounds = f.object(procedure, "bounds", "procedure")
    profiles = {f.text(p, "key", f"profiles[{i}]"): (i, p)
                for i, p in enumerate(f.array(document, "profiles", ""))}

    fit_rows = []
    for key, value in values.items():
        row = {"parameter": key, "value": f.number(value, f"fit.values.{key}"),
               "unit": EFFECT_UNITS.get(key),
               "before": f.number(f.get(before_values, key, "before.values"),
                                  f"before.values.{key}")}
        box = f.array(bounds, key, "procedure.bounds")
        numbers = [f.number(b, f"procedure.bounds.{key}[{n}]") for n, b in enumerate(box)]
        row["search_low"], row["search_high"] = min(numbers), max(numbers)
        index, profile = profiles.get(key, (None, None))
        where = f"profiles[{index}]"
        for name in ("prior", "identified"):
            pair = f.array(profile, name, where) if profile is not None else [None, None]
            if len(pair) != 2:
                f.fail(f"{where}.{name}", "[low, high]", pair)
            row[f"{name}_low"] = f.number(pair[0], f"{where}.{name}[0]", nullable=True)
            row[f"{name}_high"] = f.number(pair[1], f"{where}.{name}[1]", nullable=True)
        row["verdict"] = f.text(profile, "verdict", where) if profile is not None else None
        piece = f.object(profile, "slice", where, optional=True) if profile is not None else None
        row["slice_verdict"] = f.text(piece, "verdict", where + ".slice") if piece else None
        fit_rows.append(row)
    fit_frame = pd.DataFrame(fit_rows).set_index("parameter")

    target = f.object(document, "target", "")
    cells = []
    for point, where in ((before, "before"), (fit, "fit")):
        ours = _six(f, f.array(point, "ours", where), f"{where}.ours")
        ratios = _six(f, f.array(point, "log_ratio", where), f"{where}.log_ratio")
        for n, (metric, joint) in enumerate(FIT_CELLS):
            row = f.array(target, metric, "target")
            if len(row) != 3:
                f.fail(f"target.{metric}", "an array of 3 numbers", row)
            cells.append({"point": where, "metric": metric, "joint": joint,
                          "unit": METRIC_UNITS[metric], "ours": ours[n],
                          "paper": f.number(row[joint - 1], f"target.{metric}[{joint - 1}]"),
                          "log_ratio": ratios[n]})

    profile_rows = []
    for key, (i, profile) in profiles.items():
        where = f"profiles[{i}]"
        piece = f.object(profile, "slice", where, optional=True)
        for kind, source, at in (("profile", profile, where), ("slice", piece, where + ".slice")):
            if source is None:
                continue
            xs = f.array(source, "values", at)
            ys = f.array(source, "objective", at)
            if len(xs) != len(ys):
                f.fail(f"{at}.objective", f"{len(xs)} numbers, one per value", ys)
            for n, (x, y) in enumerate(zip(xs, ys)):
                profile_rows.append({"parameter": key, "kind": kind,
                                     "value": f.number(x, f"{at}.values[{n}]"),
                                     "objective": f.number(y, f"{at}.objective[{n}]")})

    def points(name, extra):
        rows = []
        for i, point in enumerate(f.array(document, name, "")):
            where = f"{name}[{i}]"
            row = {}
            for key in extra:
                value = f.get(point, key, where)
                row[key] = (f.number(value, f"{where}.{key}") if key == "objective" else value)
            for key, value in f.object(point, "values", where).items():
                row[key] = f.number(value, f"{where}.values.{key}")
            rows.append(row)
        return pd.DataFrame(rows)

    out = f.object(document, "out_of_sample", "")
    sample_rows = []
    for i, cell in enumerate(f.array(out, "cells", "out_of_sample")):
        where = f"out_of_sample.cells[{i}]"
        metric = f.text(cell, "metric", where)
        sample_rows.append({
            "experiment": f.text(cell, "experiment", where),
            "controller": f.text(cell, "controller", where),
            "joint": f.get(cell, "joint", where),
            "metric": metric,
            "unit": METRIC_UNITS.get(metric),
            "ours": f.number(f.get(cell, "ours", where), where + ".ours", nullable=True),
            "paper": f.number(f.get(cell, "paper", where), where + ".paper", nullable=True),
            "log_ratio": f.number(f.get(cell, "log_ratio", where), where + ".log_ratio",
                                  nullable=True),
            "in_sample": bool(f.get(cell, "in_sample", where)),
        })
    claims = [{"id": f.text(c, "id", f"out_of_sample.claims[{i}]"),
               "claim": f.text(c, "claim", f"out_of_sample.claims[{i}]"),
               "holds": f.get(c, "holds", f"out_of_sample.claims[{i}]"),
               "evidence": f.text(c, "evidence", f"out_of_sample.claims[{i}]")}
              for i, c in enumerate(f.array(out, "claims", "out_of_sample"))]

    per_latency = f.object(document, "objective_per_latency", "")
    objective = {
        "before": f.number(f.get(before, "objective", "before"), "before.objective"),
        "fit": f.number(f.get(fit, "objective", "fit"), "fit.objective"),
        "fit_unrounded": f.number(f.get(document, "fit_unrounded_objective", ""),
                                  "fit_unrounded_objective"),
        "per_latency": {int(k): f.number(v, f"objective_per_latency.{k}")
                        for k, v in per_latency.items()},
    }
    return Identification(
        fit=fit_frame,
        cells=pd.DataFrame(cells),
        profiles=pd.DataFrame(profile_rows, columns=["parameter", "kind", "value", "objective"]),
        basins=points("basins", ["objective", "ok", "starts"]),
        evidence_set=points("evidence_set", ["label", "objective"]),
        out_of_sample=pd.DataFrame(sample_rows).astype({"joint": "int64"}),
        claims=pd.DataFrame(claims, columns=["id", "claim", "holds", "evidence"]),
        objective=objective,
        raw=document,
    )


def _six(f, values, where):
    if len(values) != len(FIT_CELLS):
        f.fail(where, f"{len(FIT_CELLS)} numbers", values)
    return [f.number(v, f"{where}[{n}]", nullable=True) for n, v in enumerate(values)]

