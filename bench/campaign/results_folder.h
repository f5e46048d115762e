#ifndef EODBENCH_BENCH_CAMPAIGN_RESULTS_FOLDER_H_
#define EODBENCH_BENCH_CAMPAIGN_RESULTS_FOLDER_H_

// A campaign's results folder (--out DIR) belongs to one campaign, bound by its hash in
// DIR/campaign.json, and is written by one eodbench at a time, which holds DIR/.lock.

#include <chrono>
#include <filesystem>

#include "bench/campaign/campaign.h"

namespace eodbench {

inline constexpr const char* kCampaignMetaFile = "campaign.json";

// An exclusive advisory lock (flock) on DIR/.lock for the life of the object. With `wait`, a
// lock someone else holds is tried again until then, for locks that are only held briefly.
// @throws InputError naming the folder if it is held (after `wait`) or cannot be created.
class FolderLock {
 public:
  explicit FolderLock(const std::filesystem::path& folder,
                      std::chrono::milliseconds wait = std::chrono::milliseconds(0));
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

// Whose folder `out` is: it passes for a new or empty folder, or one whose campaign.json has
// this campaign's hash. InputError (exit 2) for another campaign's folder, a file, or a folder
// of other files, before anything is touched. For the same campaign file with another
// identity (an edited scenario or model file, a rebuilt plugin, another eodbench version), the
// message names the first entry that changed.
void ClaimFolder(const std::filesystem::path& out, const Campaign& campaign);

// DIR/campaign.json: the campaign file's absolute path, its hash, its runs, eodbench's version,
// its identity ({"what": "sha256"}) and the provenance of its results (the build, the plugins,
// the input files' digests: bench/runner/provenance.h).
void WriteMeta(const std::filesystem::path& out, const Campaign& campaign);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_CAMPAIGN_RESULTS_FOLDER_H_
