// bench/campaign/results_folder.h: a results folder belongs to one campaign (its hash in
// campaign.json) and is written by one eodbench at a time (a lock on DIR/.lock).
#include "bench/campaign/results_folder.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "bench/campaign/campaign.h"
#include "bench/io/input_error.h"
#include "bench/io/json_reader.h"
#include "bench/runner/provenance.h"
#include "bench/version.h"
#include "tests/bench/scratch_folder.h"

namespace eodbench {
namespace {

namespace fs = std::filesystem;
using std::chrono::milliseconds;
using testing::MessageOf;

Campaign WithHash(const std::string& hash) {
  Campaign c;
  c.file = "campaigns/small.json";
  c.scenarios.push_back({"exp1", "exp1.json", {}});
  c.controllers.push_back({"pid", "pid", {}});
  c.samples = 3;
  c.hash = hash;
  return c;
}

class ResultsFolderTest : public testing::ScratchFolder {
 protected:
  fs::path Out() const { return folder() / "out"; }
  std::string ClaimError(const fs::path& out, const Campaign& campaign) const {
    return MessageOf<InputError>([&] { ClaimFolder(out, campaign); });
  }
  // The refusal of Out() whose campaign.json has a hash starting `held`, by a campaign whose
  // hash starts `claiming`.
  std::string AnotherCampaigns(const std::string& held, const std::string& claiming) const {
    return Out().string() +
           ": campaign.json: this folder holds the results of another campaign (hash " + held +
           "…, small.json's is " + claiming + "…); use another --out";
  }
  const Campaign ours_ = WithHash(std::string(64, 'a'));
  const Campaign theirs_ = WithHash(std::string(64, 'b'));
};

TEST_F(ResultsFolderTest, ANewOrEmptyFolderIsClaimedAndNothingIsCreated) {
  EXPECT_NO_THROW(ClaimFolder(Out(), ours_));
  EXPECT_FALSE(fs::exists(Out()));
  fs::create_directory(Out());
  EXPECT_NO_THROW(ClaimFolder(Out(), ours_));
  EXPECT_TRUE(fs::is_empty(Out()));
}

// What another shard may have put there a moment before: its lock, and its campaign.json on
// its way in (a temporary of bench/io's).
TEST_F(ResultsFolderTest, AFolderHoldingOnlyALockAndOurTemporariesIsClaimed) {
  fs::create_directory(Out());
  Write("out/.lock", "");
  Write("out/.eodbench-tmp-" + std::to_string(::getpid()) + "-a1b2c3", "{");
  EXPECT_NO_THROW(ClaimFolder(Out(), ours_));
}

TEST_F(ResultsFolderTest, AFolderOfOtherFilesOrAFileIsRefused) {
  fs::create_directory(Out());
  Write("out/notes.txt", "mine");
  EXPECT_EQ(ClaimError(Out(), ours_), Out().string() +
                                          ": --out: expected a new or empty folder (or one of this "
                                          "campaign's), found other files in it");
  const fs::path file = Write("plain", "x");
  EXPECT_EQ(ClaimError(file, ours_), file.string() + ": --out: expected a folder, found a file");
  EXPECT_EQ(Read(folder() / "out" / "notes.txt"), "mine");
}

TEST_F(ResultsFolderTest, WriteMetaRecordsTheCampaignAndClaimsTheFolderForItAlone) {
  fs::create_directory(Out());
  WriteMeta(Out(), ours_);
  const nlohmann::json meta = ReadJsonFile(Out() / kCampaignMetaFile);
  const std::string campaign = fs::absolute(ours_.file).lexically_normal().string();
  EXPECT_EQ(meta["campaign"], campaign);
  EXPECT_EQ(meta["hash"], ours_.hash);
  EXPECT_EQ(meta["runs"], 3);
  EXPECT_EQ(meta["eodbench"], kVersion);
  EXPECT_EQ(meta["identity"], nlohmann::json::object());  // this test's campaign reads nothing
  EXPECT_EQ(meta["provenance"]["build"]["version"], kVersion);
  EXPECT_EQ(meta["provenance"]["build"]["git"], kGitDescribe);
  Write("out/runs.csv", "run\n");  // the campaign's own files do not matter then
  EXPECT_NO_THROW(ClaimFolder(Out(), ours_));
  EXPECT_EQ(ClaimError(Out(), theirs_), AnotherCampaigns("aaaaaaaaaaaa", "bbbbbbbbbbbb"));
}

TEST_F(ResultsFolderTest, ACampaignJsonWithoutAHashOrUnreadableIsRefused) {
  fs::create_directory(Out());
  Write("out/campaign.json", "{\"runs\": 3}");
  EXPECT_EQ(ClaimError(Out(), ours_), AnotherCampaigns("", "aaaaaaaaaaaa"));
  const fs::path meta = Write("out/campaign.json", "{\"hash\": ");
  EXPECT_TRUE(ClaimError(Out(), ours_).starts_with(meta.string() + ": line 1, column 10: "));
  fs::remove(meta);
  fs::create_directory(meta);
  EXPECT_EQ(ClaimError(Out(), ours_), meta.string() + ": expected a file, found a folder");
}

TEST_F(ResultsFolderTest, OneLockAtATime) {
  {
    const FolderLock first(folder());
    EXPECT_TRUE(fs::is_regular_file(folder() / ".lock"));
    EXPECT_EQ(MessageOf<InputError>([&] { FolderLock second(folder()); }),
              folder().string() +
                  ": another eodbench is writing this folder (it holds .lock); "
                  "wait for it or use another --out");
  }
  EXPECT_NO_THROW(FolderLock again(folder()));
}

TEST_F(ResultsFolderTest, AWaitingLockGetsTheFolderWhenItIsReleased) {
  auto first = std::make_unique<FolderLock>(folder());
  std::thread release([&] {
    std::this_thread::sleep_for(milliseconds(50));
    first.reset();
  });
  EXPECT_NO_THROW(FolderLock waited(folder(), milliseconds(5000)));
  release.join();
}

TEST_F(ResultsFolderTest, AWaitingLockGivesUpAfterItsWait) {
  const FolderLock first(folder());
  const auto start = std::chrono::steady_clock::now();
  EXPECT_THROW(FolderLock second(folder(), milliseconds(100)), InputError);
  EXPECT_GE(std::chrono::steady_clock::now() - start, milliseconds(100));
}

TEST_F(ResultsFolderTest, ALockThatCannotBeCreatedIsNamed) {
  const fs::path missing = folder() / "missing";
  EXPECT_EQ(MessageOf<InputError>([&] { FolderLock lock(missing); }),
            missing.string() + ": cannot create its lock file: No such file or directory");
  // A symbolic link planted at .lock is not followed.
  const fs::path target = Write("target", "keep");
  fs::create_directory(Out());
  fs::create_symlink(target, Out() / ".lock");
  EXPECT_EQ(MessageOf<InputError>([&] { FolderLock lock(Out()); }),
            Out().string() + ": cannot create its lock file: Too many levels of symbolic links");
  EXPECT_EQ(Read(target), "keep");
}

}  // namespace
}  // namespace eodbench
