#ifndef EODBENCH_BENCH_SCENARIO_SET_AT_POINTER_H_
#define EODBENCH_BENCH_SCENARIO_SET_AT_POINTER_H_

#include <nlohmann/json_fwd.hpp>
#include <string>

namespace eodbench {

// Writes `value` at `pointer` in the scenario document `scenario`. Missing objects on the way
// are created; an index into a number (a per-joint value given as one number) expands it to
// [v, v, v] first. Throws std::invalid_argument saying what is in the way otherwise (a
// malformed pointer included).
// Campaigns' "set" and "vary" and the sensitivity study's effects edit scenarios this way.
void SetAtPointer(nlohmann::json& scenario, const std::string& pointer,
                  const nlohmann::json& value);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_SCENARIO_SET_AT_POINTER_H_
