"""eodbench's results as pandas DataFrames, with their units (python/README.md).

    import eodbench
    tables = eodbench.read_tables("reports/tables.json")    # one row per value
    runs = eodbench.read_runs("results/payload")             # a campaign folder's runs.csv
    trace = eodbench.read_trace("build/traces/exp1-pid.csv")
    summary = eodbench.read_summary("results/payload")      # .cells, .failures, .pairs, .paired
    fit = eodbench.read_identification("reports/identification.json")   # .fit, .profiles, ...

Pure Python on Debian's python3-pandas. Every reader raises eodbench.FormatError, whose message
names the file and the field, for a file that is not what eodbench writes.
"""

from eodbench._files import FormatError
from eodbench.identification import Identification, read_identification
from eodbench.runs import read_runs
from eodbench.summary import Summary, read_summary
from eodbench.tables import read_pulses, read_segments, read_tables
from eodbench.trace import read_trace

__all__ = ["FormatError", "Identification", "Summary", "read_identification", "read_runs",
           "read_pulses", "read_segments", "read_summary", "read_tables", "read_trace"]
