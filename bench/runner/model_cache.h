#ifndef EODBENCH_BENCH_RUNNER_MODEL_CACHE_H_
#define EODBENCH_BENCH_RUNNER_MODEL_CACHE_H_

#include <filesystem>
#include <map>
#include <utility>

#include "bench/plant/mujoco_model.h"
#include "bench/plant/plant_model.h"

namespace eodbench {

// The compiled models one worker reuses from run to run: each MJCF compiled once (LoadModel),
// and its backlash model once per shape (which joints have play) with the play set per run
// (BacklashTemplate). What it hands out is bit for bit what compiling afresh would give, so a
// run's result does not depend on what ran before it in the same worker. Not thread-safe:
// one cache per thread (WorkerModels()).
class ModelCache {
 public:
  // LoadModel(mjcf), compiled on first use. Throws as LoadModel does.
  const mjModel& Rigid(const std::filesystem::path& mjcf);

  // A model equal to BuildBacklashModel(mjcf, play_rad), the caller's to change.
  // Throws as BuildBacklashModel does.
  ModelPtr Backlash(const std::filesystem::path& mjcf, const Vec3& play_rad);

  // How many models were compiled (rigid and backlash templates), for the tests.
  int compiled() const { return compiled_; }

 private:
  std::map<std::filesystem::path, ModelPtr> rigid_;
  std::map<std::pair<std::filesystem::path, BacklashShape>, BacklashTemplate> backlash_;
  int compiled_ = 0;
};

// The calling thread's cache (thread_local): campaigns and the identification compile each
// model, and each backlash shape, once per worker thread rather than once per run.
ModelCache& WorkerModels();

}  // namespace eodbench

#endif  // EODBENCH_BENCH_RUNNER_MODEL_CACHE_H_
