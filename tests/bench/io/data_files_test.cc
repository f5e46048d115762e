// bench/io/data_files.h, FindBesideOrDataFile: a file named inside another one (a campaign's
// scenarios and parameter files) is found beside it first, then in eodbench's data folder, and
// every place tried is listed for the message when neither has it.
#include "bench/io/data_files.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <string>

#include "tests/bench/scratch_folder.h"

namespace eodbench {
namespace {

namespace fs = std::filesystem;

// A scratch folder with a data folder (data/) that $EODBENCH_DATA_DIR names, and a folder of
// one's own (mine/) that stands for the naming file's.
class FindBesideOrDataFileTest : public testing::ScratchFolder {
 protected:
  void SetUp() override {
    testing::ScratchFolder::SetUp();
    fs::create_directories(Data() / "scenarios" / "params");
    fs::create_directories(Data() / "campaigns");
    fs::create_directories(Mine() / "scenarios");
    Write("data/scenarios/exp2.json", "{}");
    Write("data/scenarios/params/pid.json", "{}");
    ASSERT_EQ(::setenv("EODBENCH_DATA_DIR", Data().c_str(), 1), 0);
  }
  void TearDown() override {
    ::unsetenv("EODBENCH_DATA_DIR");
    testing::ScratchFolder::TearDown();
  }
  fs::path Data() const { return folder() / "data"; }
  fs::path Mine() const { return folder() / "mine"; }
};

TEST_F(FindBesideOrDataFileTest, ANameBesideTheFileIsUsedBeforeTheDataFolders) {
  Write("mine/scenarios/exp2.json", "{}");
  const NamedFile found = FindBesideOrDataFile(Mine(), "scenarios/exp2.json");
  ASSERT_TRUE(found.path);
  EXPECT_EQ(*found.path, Mine() / "scenarios/exp2.json");
  EXPECT_EQ(found.tried.size(), 1u);
}

TEST_F(FindBesideOrDataFileTest, ANameNotBesideIsTakenFromTheTopOfTheDataFolder) {
  const NamedFile found = FindBesideOrDataFile(Mine(), "scenarios/params/pid.json");
  ASSERT_TRUE(found.path);
  EXPECT_EQ(*found.path, Data() / "scenarios/params/pid.json");
  ASSERT_GE(found.tried.size(), 2u);
  EXPECT_EQ(found.tried[0], Mine() / "scenarios/params/pid.json");
  EXPECT_EQ(found.tried[1], Data() / "scenarios/params/pid.json");
}

// The shipped campaigns name their scenarios "../scenarios/..." from campaigns/: in the data
// folder such a name is read from there, so a copy of a shipped campaign finds them.
TEST_F(FindBesideOrDataFileTest, ANameThatClimbsIsTakenFromTheDataFoldersCampaigns) {
  const NamedFile found = FindBesideOrDataFile(Mine(), "../scenarios/exp2.json");
  ASSERT_TRUE(found.path);
  EXPECT_EQ(*found.path, Data() / "scenarios/exp2.json");
  EXPECT_EQ(found.tried[0], Mine() / "../scenarios/exp2.json");
  // Beside still comes first: mine/../scenarios is folder()/scenarios.
  fs::create_directories(folder() / "scenarios");
  Write("scenarios/exp2.json", "{}");
  EXPECT_EQ(FindBesideOrDataFile(Mine(), "../scenarios/exp2.json").path,
            Mine() / "../scenarios/exp2.json");
}

TEST_F(FindBesideOrDataFileTest, WhatIsInNeitherListsEveryPlaceTriedAndNothingOutside) {
  const NamedFile found = FindBesideOrDataFile(Mine(), "scenarios/exp9.json");
  EXPECT_FALSE(found.path);
  ASSERT_GE(found.tried.size(), 2u);
  EXPECT_EQ(found.tried[0], Mine() / "scenarios/exp9.json");
  EXPECT_EQ(found.tried[1], Data() / "scenarios/exp9.json");
  for (const fs::path& place : found.tried) EXPECT_EQ(place.filename(), "exp9.json") << place;
  // A folder in the data folder is not a file.
  EXPECT_FALSE(FindBesideOrDataFile(Mine(), "scenarios/params").path);
  // An absolute name, and one that climbs out of the data folder even from its campaigns/, are
  // looked for only as they are.
  const fs::path absolute = Data() / "scenarios/none.json";
  EXPECT_EQ(FindBesideOrDataFile(Mine(), absolute).tried, std::vector<fs::path>{absolute});
  EXPECT_EQ(FindBesideOrDataFile(Mine(), "../../data/scenarios/exp2.json").tried.size(), 1u);
  EXPECT_FALSE(FindBesideOrDataFile(Mine(), "../../data/scenarios/exp2.json").path);
}

}  // namespace
}  // namespace eodbench
