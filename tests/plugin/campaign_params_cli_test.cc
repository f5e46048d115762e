// A plugin's parameters reach a campaign through a parameter file ("params_file",
// campaigns/README.md): the runs of the entry are those of the same values given inline, not the
// law's defaults; and editing the file under a finished folder makes the sweep refuse it (exit 2,
// naming the file and the controller, nothing written) until it is restored.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "tests/cli/cli_helpers.h"

namespace eodbench {
namespace {

namespace fs = std::filesystem;
using testing::Eodbench;
using testing::Outcome;

const std::string kPlugin = EODBENCH_EXAMPLE_PLUGIN;

std::string Read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void Write(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
}

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  return cells;
}

// runs.csv as (controller label, sample) -> "iae_q1,iae_q2,iae_q3" (the cells as written).
std::map<std::pair<std::string, std::string>, std::string> Iae(const fs::path& runs) {
  std::stringstream in(Read(runs));
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = Split(line);
  std::map<std::string, size_t> at;
  for (size_t k = 0; k < header.size(); ++k) at[header[k]] = k;
  std::map<std::pair<std::string, std::string>, std::string> iae;
  while (std::getline(in, line)) {
    const std::vector<std::string> row = Split(line);
    iae[{row.at(at.at("controller")), row.at(at.at("sample"))}] =
        row.at(at.at("iae_q1")) + "," + row.at(at.at("iae_q2")) + "," + row.at(at.at("iae_q3"));
  }
  return iae;
}

// Every file under `folder` with its bytes: what "nothing was written" is checked against.
std::map<std::string, std::string> Snapshot(const fs::path& folder) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(folder)) {
    if (entry.is_regular_file() && entry.path().filename() != ".lock") {
      files[fs::relative(entry.path(), folder).string()] = Read(entry.path());
    }
  }
  return files;
}

TEST(CampaignParamsCli, APluginsParameterFileReachesTheRunsAndAnEditIsRefused) {
  const fs::path root = testing::ScratchFolder("campaign_params");
  const nlohmann::json soft = {{"$description", "a soft SMC"}, {"lambda", 5}, {"k", 2}};
  const fs::path params = root / "smc-soft.json";
  Write(params, soft.dump(2));
  const nlohmann::json inline_params = {{"lambda", 5}, {"k", 2}};
  const fs::path campaign = root / "campaign.json";
  Write(campaign,
        nlohmann::json(
            {{"scenarios", {testing::RepoScenario("exp2")}},
             {"controllers",
              {"smc",
               {{"name", "smc"}, {"label", "smc-file"}, {"params_file", "smc-soft.json"}},
               {{"name", "smc"}, {"label", "smc-inline"}, {"params", inline_params}}}},
             {"samples", 2},
             {"seed", 3},
             {"set",
              {{"/duration", 0.5}, {"/reference/table", {{{"t", 0}, {"q", {100, 130, 100}}}}}}}})
            .dump(2));
  const fs::path out = root / "out";
  const std::string sweep = "sweep --plugin " + kPlugin + " --campaign " + campaign.string() +
                            " --out " + out.string() + " --jobs 1";
  const Outcome swept = Eodbench(sweep);
  ASSERT_EQ(swept.code, 0) << swept.output;

  // The file's values ran: the same metrics as the same values inline, not the defaults'.
  const auto iae = Iae(out / "runs.csv");
  ASSERT_EQ(iae.size(), 6u);
  for (const char* sample : {"0", "1"}) {
    SCOPED_TRACE(sample);
    const std::string& from_file = iae.at({"smc-file", sample});
    EXPECT_EQ(from_file, iae.at({"smc-inline", sample}));
    EXPECT_NE(from_file, iae.at({"smc", sample}));
    EXPECT_EQ(from_file.find(",,"), std::string::npos) << from_file;  // a value on every joint
  }
  const nlohmann::json summary = nlohmann::json::parse(Read(out / "summary.json"));
  std::map<std::string, double> score;
  for (const nlohmann::json& cell : summary["cells"]) {
    score[cell["controller"]] = cell["score"]["mean"].get<double>();
  }
  EXPECT_EQ(score.at("smc-file"), score.at("smc-inline"));
  EXPECT_NE(score.at("smc-file"), score.at("smc"));
  // The file is among the inputs the results name, with its SHA-256 (by coreutils).
  const std::string sha =
      testing::Shell("sha256sum '" + params.string() + "'").output.substr(0, 64);
  bool named = false;
  for (const nlohmann::json& f : summary["provenance"]["files"]) {
    if (f["path"] == params.string()) named = f["sha256"] == sha;
  }
  EXPECT_TRUE(named) << summary["provenance"]["files"].dump();

  // Edited under the finished folder: refused, naming the file and the controller, with every
  // file of the folder as it was; restored: resumed, with nothing left to do.
  const std::map<std::string, std::string> before = Snapshot(out);
  nlohmann::json harder = soft;
  harder["k"] = 3;
  Write(params, harder.dump(2));
  const Outcome refused = Eodbench(sweep);
  EXPECT_EQ(refused.code, 2) << refused.output;
  EXPECT_NE(refused.output.find(out.string() +
                                ": campaign.json: this folder holds the results of another build "
                                "of campaign.json: params file " +
                                params.string() + " (controller 'smc-file') changed ("),
            std::string::npos)
      << refused.output;
  EXPECT_EQ(Snapshot(out), before);
  Write(params, soft.dump(2));
  const Outcome again = Eodbench(sweep);
  EXPECT_EQ(again.code, 0) << again.output;
  EXPECT_EQ(Snapshot(out), before);
  fs::remove_all(root);
}

}  // namespace
}  // namespace eodbench
