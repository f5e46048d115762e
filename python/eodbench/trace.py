"""read_trace: a run's trace CSV, one row per physics step, with the unit of every column."""

import pathlib
import re

import pandas as pd

from eodbench._files import FormatError
from eodbench.units import TRACE_COLUMNS

_BASE = [name for name, _, _ in TRACE_COLUMNS]
# `<law>.<signal>[<unit>]`, e.g. abftsmc.error1[rad], abftsmc.alpha_hat1[1].
_SIGNAL = re.compile(r"^(?P<name>[^\[\],]+\.[^\[\],]+)\[(?P<unit>[^\[\],]+)\]$")


def read_trace(path):
    """A trace CSV (`eodbench run --trace`, `tables --traces`, `sweep --traces`) as a DataFrame.

    One row per physics step. The base columns keep their names (t, qd1..3, q1..3, u1..3,
    dq1..3, qm1..3, dqm1..3, sample; eodbench.units.TRACE_COLUMNS gives each one's unit and
    meaning); sample is bool, the others float64, exactly the file's numbers. Each controller
    signal, `<law>.<signal>[<unit>]` in the header, becomes a float64 column named
    `<law>.<signal>` (e.g. ``abftsmc.error1``).

    ``df.attrs["units"]`` maps every column to its unit (deg, deg/s, V, s, "1" for the sample
    flag; a signal's from its header), ``df.attrs["signals"]`` lists the signal columns in file
    order and ``df.attrs["file"]`` is the path. Raises FormatError for a header that is not a
    trace's (naming the column) or a cell that is not a number.
    """
    path = pathlib.Path(path)
    try:
        with open(path, encoding="utf-8") as stream:
            header = stream.readline().rstrip("\n").split(",")
    except OSError as error:
        raise FormatError(f"{path}: cannot read the trace: {error.strerror or error}") from None
    except UnicodeDecodeError:
        raise FormatError(f"{path}: not a trace CSV (not UTF-8 text)") from None
    if header[:len(_BASE)] != _BASE:
        got = ",".join(header[:len(_BASE)])
        raise FormatError(f"{path}: line 1: expected a trace's columns {','.join(_BASE)}, "
                          f"then the controller's signals; got {got}")
    units = {name: unit for name, unit, _ in TRACE_COLUMNS}
    names = list(_BASE)
    signals = []
    for index, column in enumerate(header[len(_BASE):], start=len(_BASE) + 1):
        match = _SIGNAL.match(column)
        if match is None:
            raise FormatError(f"{path}: line 1: column {index} ({column}): expected a "
                              "controller signal named <law>.<signal>[<unit>], e.g. "
                              "abftsmc.error1[rad]")
        name = match["name"]
        if name in units:
            raise FormatError(f"{path}: line 1: column {index}: {name} appears twice")
        units[name] = match["unit"]
        names.append(name)
        signals.append(name)
    dtypes = {name: "float64" for name in names}
    dtypes["sample"] = "int8"
    try:
        frame = pd.read_csv(path, header=0, names=names, dtype=dtypes, engine="c",
                            float_precision="round_trip", na_filter=False)
    except (ValueError, pd.errors.ParserError) as error:
        raise FormatError(f"{path}: not a trace CSV: {error}") from None
    if not frame["sample"].isin([0, 1]).all():
        raise FormatError(f"{path}: sample: expected 0 or 1 on every row")
    frame["sample"] = frame["sample"].astype(bool)
    frame.attrs = {"file": str(path), "units": units, "signals": signals}
    return frame
