#ifndef EODBENCH_CONTROLLERS_REGISTRY_H_
#define EODBENCH_CONTROLLERS_REGISTRY_H_

#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "controllers/common/controller.h"
#include "controllers/common/nominal_model.h"
#include "controllers/common/parameters.h"

namespace eodbench {

// What every controller may know about the plant and the loop when it is built.
struct ControllerContext {
  const NominalModel* model = nullptr;  // nominal links + motors, no payload, no friction
  double control_period = 0.01;         // s, the sample time Ts
};

// One parameter that `eodbench tune` searches (one value shared by the three joints), in
// [lower, upper], on a log scale if `log`.
struct TunedParameter {
  std::string name;
  double lower = 0.0;
  double upper = 0.0;
  bool log = true;
  double start = 0.0;  // where the search starts (the provisional value before tuning), so
                       // that re-running the procedure reproduces the frozen default
};

// One control law the suite knows. Adding a controller = a folder + one line in
// ControlLaws() (controllers/registry.cc).
struct ControlLawEntry {
  std::string name;     // CLI name, e.g. "pid"
  std::string summary;  // one line for --help and the reports
  std::function<ParameterList()> defaults;  // the frozen, documented defaults
  // builds from (possibly user-overridden) parameters; throws std::invalid_argument.
  std::function<std::unique_ptr<Controller>(const ParameterList&, const ControllerContext&)>
      make;
  // what the common tuning procedure may change (controllers/README.md, "Tuning"); the rest
  // stays at its documented default.
  std::vector<TunedParameter> tuned = {};
};

// every registered control law, in the order the reports list them.
std::span<const ControlLawEntry> ControlLaws();

// the entry called `name`, or nullptr.
const ControlLawEntry* FindControlLaw(std::string_view name);

}  // namespace eodbench

#endif  // EODBENCH_CONTROLLERS_REGISTRY_H_
