#include "bench/campaign/results_folder.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "bench/io/files.h"
#include "bench/io/input_error.h"
#include "bench/io/json_reader.h"
#include "bench/io/temporaries.h"
#include "bench/runner/provenance.h"
#include "bench/version.h"

namespace eodbench {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// Short digests for messages.
std::string Short(const std::string& digest) { return digest.substr(0, 12) + "…"; }

// Why a folder's campaign.json (`meta`) is not this campaign's: the first entry of the identity
// that differs, or another campaign altogether.
std::string WhatChanged(const nlohmann::json& meta, const Campaign& campaign) {
  const nlohmann::json* theirs =
      meta.is_object() && meta.contains("identity") && meta["identity"].is_object()
          ? &meta["identity"]
          : nullptr;
  const std::string file = fs::path(campaign.file).filename().string();
  if (theirs == nullptr || !theirs->contains("campaign file " + ShownPath(campaign.file))) {
    const std::string hash = meta.is_object() && meta.contains("hash") && meta["hash"].is_string()
                                 ? meta["hash"].get<std::string>()
                                 : "";
    return "another campaign (hash " + Short(hash) + ", " + file + "'s is " + Short(campaign.hash) +
           ")";
  }
  for (const auto& [what, digest] : campaign.identity) {
    const auto it = theirs->find(what);
    if (it == theirs->end()) return file + " with other inputs: " + what + " was not read then";
    const std::string before = it->is_string() ? it->get<std::string>() : "";
    if (before != digest) {
      return "another build of " + file + ": " + what + " changed (" + Short(before) + " then, " +
             Short(digest) + " now)";
    }
  }
  for (const auto& item : theirs->items()) {
    // Not a structured binding: clang 14 (the fuzz build) does not capture one in a lambda.
    const std::string& what = item.key();
    const bool ours = std::any_of(campaign.identity.begin(), campaign.identity.end(),
                                  [&](const auto& entry) { return entry.first == what; });
    if (!ours) return file + " with other inputs: " + what + " was read then and is not now";
  }
  return "another campaign (its hash differs)";
}

}  // namespace

FolderLock::FolderLock(const fs::path& folder, std::chrono::milliseconds wait) {
  const fs::path path = folder / ".lock";
  // O_NONBLOCK and fstat: a FIFO or a device planted at .lock is refused, not waited on.
  fd_ =
      ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK | O_NOCTTY, 0644);
  if (fd_ < 0) throw InputError(folder.string(), "", "cannot create its lock file: " + Errno());
  struct stat st {};
  if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd_);
    throw InputError(path.string(), "",
                     "expected a regular file for the folder's lock, found " +
                         DescribeFileType(st.st_mode) + "; remove it");
  }
  const auto deadline = Clock::now() + wait;
  while (::flock(fd_, LOCK_EX | LOCK_NB) != 0 && Clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd_);
    throw InputError(folder.string(), "",
                     "another eodbench is writing this folder (it holds "
                     ".lock); wait for it or use another --out");
  }
}

FolderLock::~FolderLock() { ::close(fd_); }

void ClaimFolder(const fs::path& out, const Campaign& campaign) {
  std::error_code ec;
  const fs::path meta = out / kCampaignMetaFile;
  if (fs::exists(meta, ec)) {
    const nlohmann::json j = ReadJsonFile(meta);
    const std::string hash = j.is_object() && j.contains("hash") && j["hash"].is_string()
                                 ? j["hash"].get<std::string>()
                                 : "";
    if (hash != campaign.hash) {
      const std::string what = WhatChanged(j, campaign);
      throw InputError(out.string(), kCampaignMetaFile,
                       "this folder holds the results of " + what +
                           (what.starts_with("another campaign")
                                ? "; use another --out"
                                : "; use another --out, or restore what changed"));
    }
    return;
  }
  if (fs::exists(out, ec) && !fs::is_directory(out, ec)) {
    throw InputError(out.string(), "--out", "expected a folder, found a file");
  }
  if (fs::exists(out, ec)) {
    // Shards claim a new DIR at the same moment: besides the lock, another shard's
    // campaign.json on its way in (a temporary of bench/io's) may be there, or the file
    // itself and what follows it may have arrived since the check above.
    for (const auto& entry : fs::directory_iterator(out, ec)) {
      const std::string name = entry.path().filename().string();
      if (name != ".lock" && TemporaryOwner(name) < 0) {
        if (fs::exists(meta, ec)) return ClaimFolder(out, campaign);  // arrived: check it
        throw InputError(out.string(), "--out",
                         "expected a new or empty folder (or one of this "
                         "campaign's), found other files in it");
      }
    }
  }
}

void WriteMeta(const fs::path& out, const Campaign& campaign) {
  nlohmann::json identity = nlohmann::json::object();
  for (const auto& [what, digest] : campaign.identity) identity[what] = digest;
  nlohmann::json scenarios = nlohmann::json::object();
  // A Campaign made by hand (the tests') may have no hashes: none are recorded then.
  for (size_t s = 0; s < campaign.scenarios.size() && s < campaign.scenario_hashes.size(); ++s) {
    scenarios[campaign.scenarios[s].name] = campaign.scenario_hashes[s];
  }
  const nlohmann::json meta = {
      {"campaign", fs::absolute(campaign.file).lexically_normal().string()},
      {"hash", campaign.hash},
      {"runs", campaign.Runs()},
      {"eodbench", kVersion},
      {"identity", identity},
      {"scenario_hashes", scenarios},
      {"provenance", ProvenanceJson(campaign.inputs)}};
  WriteFileAtomically(out / kCampaignMetaFile, meta.dump(2) + "\n");
}

}  // namespace eodbench
