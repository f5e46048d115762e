#ifndef EODBENCH_CONTROLLERS_COMMON_SIGNALS_H_
#define EODBENCH_CONTROLLERS_COMMON_SIGNALS_H_

#include <initializer_list>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace eodbench {

// A law's internal signals: what it shows of its state for plotting, e.g. a sliding surface or
// an adaptive gain. Each law declares them in one table, the way parameters have their
// ParameterTable (parameters.h); the trace CSV names the column of each `<law>.<name>[<unit>]`,
// e.g. `abftsmc.s1[rad/s]`, and the formats page (docs/formats.md) documents them.
//
//   static const std::vector<SignalInfo> kSignals = PerJointSignals(
//       {{"error", "rad", "tracking error e = qd - q"}, {"s", "rad/s", "sliding surface"}});
//   // -> error1 error2 error3 s1 s2 s3, each with its unit and description

// One signal.
struct SignalInfo {
  std::string name;         // snake_case ending in the joint index 1..3, e.g. "alpha_hat2"
  std::string unit;         // SI, e.g. "rad/s", "rad^(1-delta)/s"; "1" when dimensionless
  std::string description;  // one line
};

// The signals of per-joint `groups`, each given as {name without the joint index, unit,
// description}: name1, name2, name3 of the first group, then of the next, which is the order in
// which a law's ReadSignals writes its per-joint state vectors one after the other.
std::vector<SignalInfo> PerJointSignals(std::initializer_list<SignalInfo> groups);

// Why `unit` cannot stand between the brackets of a trace column, or "" if it can. A unit is
// one or more of the characters A-Z a-z 0-9 / ^ ( ) * . - with balanced parentheses, and not "-"
// alone (a dimensionless signal's unit is "1"): no spaces, commas, brackets or quotes, so that a
// reader can split a column name `<law>.<name>[<unit>]` without ambiguity.
std::string SignalUnitProblem(std::string_view unit);

// The first problem of a law's signal table, or "" if there is none: a name that is not
// snake_case ending in 1..3, a name that appears twice, a unit SignalUnitProblem refuses, or an
// empty description. Names the signal, e.g. "signal s1: its unit is empty; ...".
std::string SignalTableProblem(std::span<const SignalInfo> signals);

}  // namespace eodbench

#endif  // EODBENCH_CONTROLLERS_COMMON_SIGNALS_H_
