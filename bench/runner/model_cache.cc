#include "bench/runner/model_cache.h"

namespace eodbench {

const mjModel& ModelCache::Rigid(const std::filesystem::path& mjcf) {
  auto it = rigid_.find(mjcf);
  if (it == rigid_.end()) {
    it = rigid_.emplace(mjcf, LoadModel(mjcf)).first;
    ++compiled_;
  }
  return *it->second;
}

ModelPtr ModelCache::Backlash(const std::filesystem::path& mjcf, const Vec3& play_rad) {
  auto key = std::make_pair(mjcf, ShapeOf(play_rad));
  auto it = backlash_.find(key);
  if (it == backlash_.end()) {
    it = backlash_.try_emplace(key, mjcf, key.second).first;
    ++compiled_;
  }
  return it->second.Make(play_rad);
}

ModelCache& WorkerModels() {
  thread_local ModelCache cache;
  return cache;
}

}  // namespace eodbench
