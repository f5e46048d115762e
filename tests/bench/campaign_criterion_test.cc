// A campaign's failure criterion (campaigns/README.md, "criterion"): the tool's limit cycle by
// default, a joint's on request; read and refused at the door, applied to runs.csv's `failed`,
// named in summary.json and part of the campaign's hash.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench/campaign/campaign.h"
#include "bench/campaign/run_row.h"
#include "bench/campaign/summary.h"
#include "bench/io/input_error.h"
#include "tests/bench/test_paths.h"

namespace eodbench {
namespace {

namespace fs = std::filesystem;

// Three settled joints with the given limit cycles (deg).
std::vector<JointMetrics> Joints(double cycle1, double cycle2, double cycle3) {
  std::vector<JointMetrics> joints(3);
  const double cycles[3] = {cycle1, cycle2, cycle3};
  for (int j = 0; j < 3; ++j) {
    joints[j].tracking.joint = j + 1;
    joints[j].tracking.measured_segments = 1;
    joints[j].tracking.settling_time = 1.0;
    joints[j].tracking.limit_cycle = cycles[j];
  }
  return joints;
}

ToolMetrics ToolCycle(double mm) {
  ToolMetrics tool;
  tool.rmse = 5.0;
  tool.steady_rmse = 0.5;
  tool.limit_cycle = mm;
  return tool;
}

bool Failed(const std::vector<JointMetrics>& joints, const ToolMetrics& tool,
            const FailureCriterion& criterion) {
  RunRow row;
  FillRunRowMetrics(joints, tool, criterion, row);
  return row.failed;
}

TEST(CampaignCriterion, TheToolsLimitCycleAboveTheThresholdFailsARun) {
  const FailureCriterion tool;  // the default
  ASSERT_EQ(tool.kind, FailureCriterion::Kind::kTool);
  EXPECT_EQ(tool.tool_limit_cycle_mm, 2.2);
  EXPECT_TRUE(Failed(Joints(0.1, 0.1, 0.1), ToolCycle(2.3), tool));
  EXPECT_FALSE(Failed(Joints(0.1, 0.1, 0.1), ToolCycle(2.1), tool));
  // A joint cycling above 0.5° while the tip stays inside 2.2 mm is not a failure here.
  EXPECT_FALSE(Failed(Joints(0.1, 0.7, 0.1), ToolCycle(1.0), tool));
  FailureCriterion looser;
  looser.tool_limit_cycle_mm = 3.0;
  EXPECT_FALSE(Failed(Joints(0.1, 0.1, 0.1), ToolCycle(2.3), looser));
  EXPECT_TRUE(Failed(Joints(0.1, 0.1, 0.1), ToolCycle(3.1), looser));
}

TEST(CampaignCriterion, TheJointCriterionStillFailsAJointAboveHalfADegree) {
  FailureCriterion joint;
  joint.kind = FailureCriterion::Kind::kJoint;
  EXPECT_TRUE(Failed(Joints(0.1, 0.6, 0.1), ToolCycle(1.0), joint));
  EXPECT_FALSE(Failed(Joints(0.1, 0.4, 0.1), ToolCycle(1.0), joint));
  EXPECT_FALSE(Failed(Joints(0.1, 0.4, 0.1), ToolCycle(50.0), joint));  // the tool is not asked
}

TEST(CampaignCriterion, AnUnsettledJointFailsUnderEither) {
  std::vector<JointMetrics> joints = Joints(0.1, 0.1, 0.1);
  joints[2].tracking.settling_time.reset();
  joints[2].tracking.unsettled_segments = 1;
  FailureCriterion joint;
  joint.kind = FailureCriterion::Kind::kJoint;
  EXPECT_TRUE(Failed(joints, ToolCycle(0.1), FailureCriterion{}));
  EXPECT_TRUE(Failed(joints, ToolCycle(0.1), joint));
}

TEST(CampaignCriterion, TheToolColumnsFollowTheJointColumnsAndSurviveTheCsv) {
  RunRow row;
  FillRunRowMetrics(Joints(0.1, 0.2, 0.3), ToolCycle(2.5), FailureCriterion{}, row);
  EXPECT_EQ(row.tool, (std::vector<std::optional<double>>{5.0, 0.5, 2.5}));
  EXPECT_EQ(RunRowToolColumn(Metric::kToolLimitCycle), 2u);
  EXPECT_THROW(RunRowToolColumn(Metric::kRmse), std::invalid_argument);
}

// The small test campaign with `criterion` (as JSON text; empty: none), written beside it so
// that its relative scenario paths resolve; the file's name carries the process id.
fs::path WithCriterion(const std::string& criterion, const std::string& tag) {
  const fs::path base = testing::SourceDir() / "tests/bench/data/small_campaign.json";
  nlohmann::json document = nlohmann::json::parse(std::ifstream(base));
  if (!criterion.empty()) document["criterion"] = nlohmann::json::parse(criterion);
  const fs::path file =
      base.parent_path() / ("criterion_test_" + std::to_string(getpid()) + "_" + tag + ".json");
  std::ofstream(file) << document.dump(2);
  return file;
}

Campaign Read(const std::string& criterion, const std::string& tag) {
  const fs::path file = WithCriterion(criterion, tag);
  try {
    Campaign campaign = ReadCampaign(file);
    fs::remove(file);
    return campaign;
  } catch (...) {
    fs::remove(file);
    throw;
  }
}

std::string Refusal(const std::string& criterion, const std::string& tag) {
  try {
    Read(criterion, tag);
  } catch (const InputError& e) {
    return e.what();
  }
  return "<accepted>";
}

TEST(CampaignCriterion, IsReadFromTheCampaignFile) {
  const Campaign absent = Read("", "absent");
  EXPECT_EQ(absent.criterion.kind, FailureCriterion::Kind::kTool);
  EXPECT_EQ(absent.criterion.tool_limit_cycle_mm, kToolLimitCycleFailureMm);
  const Campaign tool = Read(R"("tool")", "tool");
  EXPECT_EQ(tool.criterion.kind, FailureCriterion::Kind::kTool);
  const Campaign joint = Read(R"("joint")", "joint");
  EXPECT_EQ(joint.criterion.kind, FailureCriterion::Kind::kJoint);
  const Campaign three = Read(R"({"tool_limit_cycle_mm": 3})", "three");
  EXPECT_EQ(three.criterion.kind, FailureCriterion::Kind::kTool);
  EXPECT_EQ(three.criterion.tool_limit_cycle_mm, 3.0);
  // The criterion is part of what a results folder is keyed by.
  EXPECT_NE(absent.hash, joint.hash);
  EXPECT_NE(absent.hash, three.hash);
  EXPECT_EQ(SummaryJson(joint, {})["campaign"]["criterion"],
            nlohmann::json({{"kind", "joint"}, {"joint_limit_cycle_deg", 0.5}}));
  EXPECT_EQ(SummaryJson(three, {})["campaign"]["criterion"],
            nlohmann::json({{"kind", "tool"}, {"tool_limit_cycle_mm", 3.0}}));
  EXPECT_NE(SummaryMarkdown(three, {}).find("the tool limit-cycled above 3 mm"), std::string::npos);
}

TEST(CampaignCriterion, ABadValueIsAnInputErrorNamingTheFileAndTheField) {
  for (const auto& [value, tag] : {std::pair{R"("gripper")", "word"},
                                   {R"(2.2)", "number"},
                                   {R"({"tool_limit_cycle_mm": 0})", "zero"},
                                   {R"({"tool_limit_cycle_mm": "2"})", "text"},
                                   {R"({"limit_cycle_mm": 2})", "key"}}) {
    const std::string message = Refusal(value, tag);
    EXPECT_NE(message.find("criterion_test_"), std::string::npos) << value << ": " << message;
    EXPECT_NE(message.find("criterion"), std::string::npos) << value << ": " << message;
  }
  EXPECT_NE(Refusal(R"("gripper")", "word").find("expected \"tool\""), std::string::npos);
  EXPECT_NE(Refusal(R"({"tool_limit_cycle_mm": 0})", "zero").find("criterion.tool_limit_cycle_mm"),
            std::string::npos);
}

}  // namespace
}  // namespace eodbench
