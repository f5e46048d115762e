#include "controllers/replay/replay.h"

#include <stdexcept>

namespace eodbench {

ReplayController::ReplayController(std::vector<VoltageRow> rows) : rows_(std::move(rows)) {
  if (rows_.empty()) throw std::invalid_argument("replay: the voltage schedule is empty");
  for (size_t i = 1; i < rows_.size(); ++i) {
    if (!(rows_[i].t > rows_[i - 1].t)) {
      throw std::invalid_argument("replay: row " + std::to_string(i + 1) +
                                  ": t must increase strictly");
    }
  }
}

void ReplayController::Reset(const Measurement&, const Reference&) { next_ = 0; }

Vec3 ReplayController::Update(const Measurement& measurement, const Reference&) noexcept {
  // Samples come in increasing time, so one forward scan over the whole run. A small
  // tolerance keeps a row logged at exactly a sample instant from slipping a sample late.
  constexpr double kTimeTolerance = 1e-9;
  while (next_ < rows_.size() && rows_[next_].t <= measurement.t + kTimeTolerance) ++next_;
  return next_ == 0 ? Vec3::Zero() : rows_[next_ - 1].u;
}

}  // namespace eodbench
