#ifndef EODBENCH_CONTROLLERS_REGISTRY_H_
#define EODBENCH_CONTROLLERS_REGISTRY_H_

#include <functional>
#include <memory>
#include <string>

#include "controllers/common/controller.h"
#include "controllers/common/parameters.h"

namespace eodbench {

// A control law as generic code sees it: its name, its parameters as a list, and a factory.
// This is what the bench (CLI, tables, tuner, conformance tests) and plugins share; the laws'
// own headers do not include this file. The list of laws is the bench's catalog
// (bench/catalog/control_laws.cc), which adds what the bench needs to know of each.
struct ControlLaw {
  std::string name;                         // CLI name, e.g. "pid"
  std::string summary;                      // one line for --help and the reports
  std::function<ParameterList()> defaults;  // the documented defaults, as a list
  // builds from (possibly user-overridden) parameters; throws std::invalid_argument
  // (ParameterError for a bad parameter).
  std::function<std::unique_ptr<Controller>(const ParameterList&, const ControllerContext&)> make;
};

// The ControlLaw of a law type `Law` with `Law::Parameters` (the aggregate, whose default
// member values are the documented defaults), `static const ParameterTable<Law::Parameters>&
// Law::Table()` and a constructor `Law(const Law::Parameters&, const ControllerContext&)`.
// The name is the table's.
template <typename Law>
ControlLaw MakeControlLaw(std::string summary) {
  using Parameters = typename Law::Parameters;
  ControlLaw law;
  law.name = Law::Table().law();
  law.summary = std::move(summary);
  law.defaults = [] { return Law::Table().ToList(Parameters{}); };
  law.make = [](const ParameterList& list,
                const ControllerContext& context) -> std::unique_ptr<Controller> {
    return std::make_unique<Law>(Law::Table().FromList(list), context);
  };
  return law;
}

}  // namespace eodbench

#endif  // EODBENCH_CONTROLLERS_REGISTRY_H_
