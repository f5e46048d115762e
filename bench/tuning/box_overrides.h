#ifndef EODBENCH_BENCH_TUNING_BOX_OVERRIDES_H_
#define EODBENCH_BENCH_TUNING_BOX_OVERRIDES_H_

// `eodbench tune --box FILE`, --bound and --start: a law's tuning box changed for one search.
// Apart from tuning_box.h, which plugins include, so that they need no JSON library.

#include <nlohmann/json_fwd.hpp>
#include <string>

#include "bench/catalog/tuning_box.h"

namespace eodbench {

// `box` with the overrides of `overrides` ({"name": {"lower": x, "upper": y, "start": z,
// "log": true}, ...}; `file` and its fields in messages) applied: each member changes what it
// gives. A parameter of `parameters` that is not in the box joins it when lower, upper and
// start are all given (log defaults to true). The result is validated (ValidateTuningBox).
// InputError naming `file` and the field for anything else.
TuningBox OverrideTuningBox(TuningBox box, const nlohmann::json& overrides, const std::string& file,
                            const ParameterList& parameters);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_TUNING_BOX_OVERRIDES_H_
