"""The units and names the reader needs that a file does not carry itself.

tables.json and summary.json name the unit of every metric they hold (their "metrics" map), and
a trace's controller-signal columns carry theirs in the header; the reader takes those from the
file. What is here is the rest: the trace's base columns, the units of the metrics for the
files that have no "metrics" map (identification.json, and tables.json files written before
eodbench had one), the units of the plant effects the identification fits, the keys of
tables.json that are not metrics (segment counts, a segment's and a pulse's bounds), and which of
our metrics the paper's table columns are set beside. tests/python/ checks each table against what
eodbench itself says (a real run's "metrics" map, `eodbench --list-effects`, the paper values
in identification.json), so they cannot drift.
"""

# The trace CSV's base columns (`eodbench run --trace`, `tables --traces`, `sweep --traces`),
# in file order: (column, unit, meaning). The controller's own signals follow them, each named
# `<law>.<signal>[<unit>]`. eodbench writes SI values converted to degrees for angles.
TRACE_COLUMNS = (
    [("t", "s", "time of the row: one row per physics step, from 0 to the duration")]
    + [(f"qd{j}", "deg", f"reference angle of joint {j}") for j in (1, 2, 3)]
    + [(f"q{j}", "deg", f"true angle of joint {j}") for j in (1, 2, 3)]
    + [(f"u{j}", "V", f"voltage the controller commands to motor {j} over [t, t + dt), after "
        "the ±12 V clamp (what the controller is told; the real arm's effects act after it)")
       for j in (1, 2, 3)]
    + [(f"dq{j}", "deg/s", f"true rate of joint {j}") for j in (1, 2, 3)]
    + [(f"qm{j}", "deg", f"joint {j}'s angle as the controller last read it (encoder, noise, "
        "latency)") for j in (1, 2, 3)]
    + [(f"dqm{j}", "deg/s", f"the controller's last estimate of joint {j}'s rate")
       for j in (1, 2, 3)]
    + [("sample", "1", "True on the rows where the controller took a sample and updated u "
        "(every control period); u holds between them")]
)

# bench/metrics/metric_table.cc: every metric's key and unit (joint metrics, then the tool's).
METRIC_UNITS = {
    "rmse": "deg",
    "iae": "deg·s",
    "rmse_10s": "deg",
    "iae_paper": "deg·s^½",
    "settling_time": "s",
    "steady_rmse": "deg",
    "limit_cycle": "deg",
    "max_error_after_settling": "deg",
    "effort": "V²·s",
    "saturation_fraction": "1",
    "chattering": "V/s",
    "peak_deviation": "deg",
    "recovery_time": "s",
    "overshoot": "%",
    "rise_time": "s",
    "peak_time": "s",
    "tool_rmse": "mm",
    "tool_steady_rmse": "mm",
    "tool_limit_cycle": "mm",
}

# bench/plant/effect_table.cc (`eodbench --list-effects`): the unit of each real-arm effect, by
# its key in a scenario's "plant" or "sensors" object; "1" where the table says "-".
EFFECT_UNITS = {
    "worm_efficiency": "1",
    "drag_nm": "N m",
    "backlash_deg": "deg",
    "deadband_v": "V",
    "supply_v": "V",
    "mass_scale": "1",
    "kt_scale": "1",
    "resistance_scale": "1",
    "rotor_inertia_scale": "1",
    "damping_scale": "1",
    "latency_samples": "samples",
}

# bench/report/paper.h (kPaperColumns): the paper's table columns (keys of paper.json's
# experiments) and our metric each is set beside. Its RMSE and IAE are our 10 s window's.
PAPER_COLUMNS = {
    "settling_time": "settling_time",
    "rmse_10s": "rmse",
    "iae_paper": "iae",
}

# tables.json's per-joint numbers that are not metrics of the table: the segments counted.
JOINT_COUNTS = {
    "measured_segments": "1",    # the segments of the reference whose error was large enough
    "unsettled_segments": "1",   # of those, the ones that never settled
}

# bench/metrics/metrics.h (SegmentMetrics, DisturbanceMetrics): the keys of a joint's
# "segments" and "disturbances" (pulses) in tables.json that are not metrics of the table.
SEGMENT_UNITS = {
    "start": "s",                  # the segment's first sample
    "end": "s",                    # its last sample
    "e0": "deg",                   # |e| at its start
    "skipped": "1",                # True: e0 too small to measure; its metrics are then NaN
    "max_error_after_band": "deg",  # largest |e| after first entering the band
}
PULSE_UNITS = {
    "start": "s",       # the torque pulse's start
    "end": "s",         # its end
    "window_end": "s",  # the next pulse's start or the run's end
}
