#ifndef EODBENCH_CONTROLLERS_CONFORMANCE_CONFORMANCE_H_
#define EODBENCH_CONTROLLERS_CONFORMANCE_CONFORMANCE_H_

#include <string>
#include <vector>

#include "controllers/common/controller.h"
#include "controllers/registry.h"

namespace eodbench {

// The contract of controllers/common/controller.h as checks any control law can be put
// through: the built-ins in the test suite, a plugin's laws by `eodbench conform`, and a
// user's own law in the user's own tests (link eodbench::conformance). Eigen only, no MuJoCo:
// the closed-loop checks integrate the nominal model itself.
//
//   defaults     defaults() builds; every parameter has a snake_case name, a unit, a
//                description and min <= max; the list round-trips (any order) and an
//                unknown or missing parameter is refused
//   ranges       every out-of-range value (NaN, +-inf, above max, below min) and a wrong
//                number of values is refused with the parameter's name in the message
//   context      a context without a nominal model is refused
//   throwing     1000 plausible inputs (10 s at 0.01 s) go through Reset and Update without a
//                throw, a crash or an exit, within 1 s + 2 x their simulated time; run in a
//                forked child, since a throw from the noexcept Update ends the process
//                (std::terminate). The checks after a child that did not return are not run.
//   overrun      the median of 101 timed Update calls (after 20 untimed) is at most half the
//                control period, leaving the other half to the sensors and the motor driver;
//                the median, so that a preempted call cannot fail a law. In a child, likewise
//   clamping     random plausible inputs give finite volts within each motor's limit, and
//                finite signals
//   closed-loop  300 samples of a fast sinusoid on the nominal model stay finite, in range
//   non-finite   a NaN or infinite input gives finite volts and does not poison the state
//   determinism  two instances fed the same inputs give bit-identical outputs and signals
//   reset        Reset() forgets everything: a used instance behaves as a fresh one
//   allocation   Update() and ReadSignals() make no heap allocation
//   signals      signal names are unique snake_case ending in the joint number 1..3; each
//                signal has a well-formed unit ("1" if dimensionless; SignalUnitProblem,
//                controllers/common/signals.h) and a description; the table is fixed for
//                life, and ReadSignals() writes exactly that many values

struct ConformanceResult {
  std::string check;  // one of ConformanceChecks()
  bool passed = false;
  std::string detail;  // why it failed (empty when it passed)
};

// The names of the checks, in the order they run.
const std::vector<std::string>& ConformanceChecks();

// Runs every check on `law` with `context` (its nominal model must outlive the call).
// Never throws: a law that throws where it must not fails that check. Forks (POSIX) for the
// throwing and overrun checks: call it while the process runs one thread.
std::vector<ConformanceResult> CheckConformance(const ControlLaw& law,
                                                const ControllerContext& context);

// Heap allocations made by the program so far (operator new, counted by this library's
// replacement of the global allocation functions). For the allocation check.
long long HeapAllocations();

}  // namespace eodbench

#endif  // EODBENCH_CONTROLLERS_CONFORMANCE_CONFORMANCE_H_
