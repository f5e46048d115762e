// eodbench protocol: the plugin and the built-ins tuned alike on every profile, the same set for
// any --jobs, and tables --params-set running each section with its own profile's set.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "tests/build_paths.h"
#include "tests/cli/cli_helpers.h"

namespace eodbench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::Eodbench;

const std::string kPlugin = EODBENCH_EXAMPLE_PLUGIN;

json ReadJson(const fs::path& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  return json::parse(in);
}

std::string ReadText(const fs::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A repository scenario cut to `duration` s, on the repository's arm (its "model" made absolute),
// with the events after the end (knocks, a grab, later steps) left out.
json Shortened(const std::string& relative, double duration) {
  json d = ReadJson(fs::path(build_paths::SourceDir()) / "scenarios" / relative);
  d.erase("$schema");
  d["duration"] = duration;
  d["model"] = (fs::path(build_paths::SourceDir()) / "models" / "eod3.xml").string();
  if (d.contains("disturbances")) {
    json kept = json::array();
    for (const json& k : d["disturbances"]) {
      if (k["t"].get<double>() + k["duration"].get<double>() < duration) kept.push_back(k);
    }
    d["disturbances"] = kept;
  }
  if (d.contains("payload_attach_at") && d["payload_attach_at"].get<double>() >= duration)
    d.erase("payload_attach_at");
  if (d["reference"]["type"] == "steps") {
    json kept = json::array();
    for (const json& row : d["reference"]["table"]) {
      if (row["t"].get<double>() < duration) kept.push_back(row);
    }
    d["reference"]["table"] = kept;
  }
  return d;
}

fs::path WriteJson(const fs::path& path, const json& document) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << document.dump(2) << "\n";
  return path;
}

// protocol.json without what varies from run to run (its "timing" members).
json WithoutTiming(json protocol) {
  protocol.erase("timing");
  for (json& entry : protocol["entries"]) entry.erase("timing");
  return protocol;
}

class ProtocolCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::ScratchFolder("protocol_cli");
    ideal_ = WriteJson(dir_ / "ideal-exp1.json", Shortened("exp1.json", 1.0));
    real_ = WriteJson(dir_ / "real-arm-exp1.json", Shortened("real-arm/exp1.json", 1.0));
  }
  void TearDown() override { fs::remove_all(dir_); }

  // eodbench --plugin <example> protocol on the two short profiles.
  testing::Outcome Protocol(const std::string& arguments, const fs::path& out) const {
    return Eodbench("--plugin " + kPlugin + " protocol --profile ideal=" + ideal_.string() +
                    " --profile real-arm=" + real_.string() + " " + arguments + " --out " +
                    out.string());
  }

  fs::path dir_, ideal_, real_;
};

TEST_F(ProtocolCli, TunesThePluginAndTheBuiltInsWithEqualBudgetsOnEveryProfile) {
  const fs::path out = dir_ / "set";
  const testing::Outcome r = Protocol("--budget 6 --jobs 2", out);
  ASSERT_EQ(r.code, 0) << r.output;
  const json protocol = ReadJson(out / "protocol.json");
  // By default every law with a tuning box, the plugin's included.
  EXPECT_EQ(protocol["controllers"], json({"pid", "rcsmc", "abftsmc", "ctpd", "smc"}));
  ASSERT_EQ(protocol["entries"].size(), 10u);
  std::set<std::pair<std::string, std::string>> seen;
  for (const json& e : protocol["entries"]) {
    const std::string law = e["controller"], profile = e["profile"];
    SCOPED_TRACE(law + " on " + profile);
    EXPECT_TRUE(seen.emplace(law, profile).second) << "listed twice";
    EXPECT_EQ(e["budget"], 6);
    EXPECT_EQ(e["seed"], 1);
    EXPECT_EQ(e["evaluations"], 6);
    EXPECT_EQ(e["file"], profile + "/" + law + ".json");
    // The file is a --params file holding what the entry says was found.
    const json params = ReadJson(out / e["file"].get<std::string>());
    ASSERT_FALSE(e["tuned"].empty());
    for (const auto& [name, value] : e["tuned"].items()) EXPECT_EQ(params[name], value) << name;
    EXPECT_LE(e["objective_best"].get<double>(), e["objective_at_start"].get<double>());
  }
  EXPECT_EQ(seen.size(), 10u);
  // Each profile ran its own plant: the same law at the same start scores differently.
  const json& entries = protocol["entries"];
  EXPECT_EQ(entries[0]["profile"], "ideal");
  EXPECT_EQ(entries[5]["profile"], "real-arm");
  EXPECT_NE(entries[0]["objective_at_start"], entries[5]["objective_at_start"]);
  // ABFTSMC: Table 3 in both sets, ω tuned in one and the published defaults in "paper".
  for (const char* profile : {"ideal", "real-arm"}) {
    const json paper = ReadJson(out / profile / "paper" / "abftsmc.json");
    const json tuned = ReadJson(out / profile / "abftsmc.json");
    for (const auto& [name, value] : {std::pair{"lambda", 40.0}, {"k0", 12.0}, {"eta0", 0.5}}) {
      EXPECT_EQ(paper[name], value) << name;
      EXPECT_EQ(tuned[name], value) << name;
    }
    EXPECT_EQ(paper["learning_rate"], 20.73);
  }
  EXPECT_EQ(entries[2]["sets"]["paper"], "ideal/paper/abftsmc.json");
  EXPECT_FALSE(entries[0]["sets"].contains("paper"));
}

TEST_F(ProtocolCli, OneAndTwoJobsWriteTheSameSet) {
  const fs::path one = dir_ / "one", two = dir_ / "two";
  testing::Outcome r = Protocol("--controllers pid,smc --budget 5 --jobs 1", one);
  ASSERT_EQ(r.code, 0) << r.output;
  r = Protocol("--controllers pid,smc --budget 5 --jobs 2", two);
  ASSERT_EQ(r.code, 0) << r.output;
  const json a = ReadJson(one / "protocol.json"), b = ReadJson(two / "protocol.json");
  EXPECT_EQ(a["timing"]["jobs"], 1);
  EXPECT_EQ(b["timing"]["jobs"], 2);
  EXPECT_EQ(WithoutTiming(a).dump(), WithoutTiming(b).dump());
  for (const char* file :
       {"ideal/pid.json", "ideal/smc.json", "real-arm/pid.json", "real-arm/smc.json"}) {
    EXPECT_EQ(ReadText(one / file), ReadText(two / file)) << file;
  }
}

// The default sections, on short copies of the repository's scenarios in a data folder of their
// own: the ideal section runs the ideal profile's set, the real-arm and precision sections the
// real-arm profile's; changing the real-arm set changes those sections' numbers only.
TEST_F(ProtocolCli, TablesRunEachSectionWithItsOwnProfilesSet) {
  const fs::path data = dir_ / "data";
  for (const char* s :
       {"exp1.json", "exp2.json", "exp3.json", "real-arm/exp1.json", "real-arm/exp2.json",
        "real-arm/exp3.json", "precision/small-steps.json", "precision/slow-tracking.json",
        "precision/knocks.json", "precision/grab.json"}) {
    WriteJson(data / "scenarios" / s, Shortened(s, 1.0));
  }
  const fs::path set = dir_ / "set";
  testing::Outcome r = Protocol("--controllers pid,smc --budget 4", set);
  ASSERT_EQ(r.code, 0) << r.output;
  // A second set: the real-arm PID with other gains.
  const fs::path other = dir_ / "other";
  fs::copy(set, other, fs::copy_options::recursive);
  json pid = ReadJson(other / "real-arm" / "pid.json");
  pid["kp"] = pid["kp"].get<double>() * 0.5;
  pid["ki"] = pid["ki"].get<double>() * 0.5;
  WriteJson(other / "real-arm" / "pid.json", pid);

  auto tables = [&](const fs::path& params_set, const std::string& out) {
    const testing::Outcome t = testing::Shell(
        "cd " + data.string() + " && " + build_paths::EodbenchBinary() + " --plugin " + kPlugin +
        " tables --controllers pid smc --paper " + build_paths::SourceDir() +
        "/reports/paper.json --params-set " + params_set.string() + " --out " + out + " 2>&1");
    EXPECT_EQ(t.code, 0) << t.output;
    return ReadJson(data / out / "tables.json");
  };
  const json first = tables(set, "first"), second = tables(other, "second");
  ASSERT_EQ(first["sections"].size(), 3u);
  const std::array<std::string, 3> profiles = {"ideal", "real-arm", "real-arm"};
  for (size_t s = 0; s < 3; ++s) {
    for (const char* law : {"pid", "smc"}) {
      const json& record = first["sections"][s]["params"][law];
      EXPECT_EQ(record["set"], "protocol:" + profiles[s]) << s << " " << law;
      EXPECT_EQ(record["file"], (set / profiles[s] / (std::string(law) + ".json")).string());
    }
  }
  const std::string md = ReadText(data / "first" / "tables.md");
  EXPECT_NE(md.find("Parameters: PID `protocol:ideal` (`" + (set / "ideal/pid.json").string()),
            std::string::npos)
      << md;
  for (size_t s = 0; s < 3; ++s) {
    for (const json& scenario : first["sections"][s]["scenarios"]) {
      const std::string name = scenario;
      const json &a = first["experiments"][name], &b = second["experiments"][name];
      EXPECT_EQ(a["smc"]["joints"], b["smc"]["joints"]) << name;
      if (s == 0) {
        EXPECT_EQ(a["pid"]["joints"], b["pid"]["joints"]) << name;
      } else {
        EXPECT_NE(a["pid"]["joints"], b["pid"]["joints"]) << name;
        EXPECT_EQ(b["pid"]["parameters"]["kp"], pid["kp"]) << name;
      }
    }
  }
  // Without a set, every section records the scenario's own gains.
  const testing::Outcome plain = testing::Shell(
      "cd " + data.string() + " && " + build_paths::EodbenchBinary() +
      " tables --controllers pid --scenarios scenarios/exp1.json --out plain --paper " +
      build_paths::SourceDir() + "/reports/paper.json 2>&1");
  ASSERT_EQ(plain.code, 0) << plain.output;
  EXPECT_EQ(ReadJson(data / "plain" / "tables.json")["sections"][0]["params"]["pid"],
            json({{"set", "scenario"}}));
}

TEST_F(ProtocolCli, BadInputExitsTwoNamingItAndWritesNothing) {
  const fs::path out = dir_ / "never";
  struct Case {
    std::string arguments;
    std::string named;
  };
  for (const Case& c : std::vector<Case>{
           {"--controllers pid,nope", "'nope'"},
           {"--controllers replay", "'replay' has no tuning box"},
           {"--controllers pid,pid", "'pid' is given twice"},
           {"--profiles ideal,moon", "unknown profile 'moon'"},
           {"--profile bad/name=" + ideal_.string(), "--profile"},
           {"--profile mine=" + (dir_ / "missing.json").string(), "missing.json"},
       }) {
    const testing::Outcome r = Protocol(c.arguments, out);
    EXPECT_EQ(r.code, 2) << c.arguments << "\n" << r.output;
    EXPECT_NE(r.output.find(c.named), std::string::npos) << c.arguments << "\n" << r.output;
    EXPECT_FALSE(fs::exists(out)) << c.arguments;
  }

  // A set that lists pid on the ideal profile but whose file is missing, and lists nothing else.
  const fs::path set = dir_ / "set";
  WriteJson(
      set / "protocol.json",
      {{"entries", {{{"controller", "pid"}, {"profile", "ideal"}, {"file", "ideal/pid.json"}}}}});
  const std::string tables = "tables --scenarios " + ideal_.string() + " --out " + out.string();
  for (const Case& c : std::vector<Case>{
           {"--params-set " + (dir_ / "nowhere").string(), "nowhere"},
           {"--params-set " + set.string() + " --params-profile ideal --controllers pid",
            (set / "ideal/pid.json").string() + ": missing"},
           {"--params-set " + set.string() + " --params-profile ideal --controllers ctpd",
            "no entry for controller 'ctpd' on profile 'ideal'"},
           {"--params-set " + set.string() + " --params-profile moon --controllers pid",
            "'moon' is not a profile"},
           {"--params-set " + set.string() + " --controllers pid", "--params-profile"},
           {"--params-profile ideal --controllers pid", "expected --params-set too"},
       }) {
    const testing::Outcome r = Eodbench(tables + " " + c.arguments);
    EXPECT_EQ(r.code, 2) << c.arguments << "\n" << r.output;
    EXPECT_NE(r.output.find(c.named), std::string::npos) << c.arguments << "\n" << r.output;
    EXPECT_FALSE(fs::exists(out)) << c.arguments;
  }
  // The default sections name their profiles themselves.
  const testing::Outcome own = Eodbench("tables --params-set " + set.string() +
                                        " --params-profile ideal --out " + out.string());
  EXPECT_EQ(own.code, 2) << own.output;
  EXPECT_NE(own.output.find("--params-profile: expected --scenarios too"), std::string::npos)
      << own.output;
  EXPECT_FALSE(fs::exists(out));
  // A listed file outside the set is refused, not read.
  WriteJson(
      set / "protocol.json",
      {{"entries", {{{"controller", "pid"}, {"profile", "ideal"}, {"file", "../../pid.json"}}}}});
  testing::Outcome escape = Eodbench(tables + " --params-set " + set.string() +
                                     " --params-profile ideal --controllers pid");
  EXPECT_EQ(escape.code, 2) << escape.output;
  EXPECT_NE(escape.output.find("entries[0].file: expected \"ideal/pid.json\""), std::string::npos)
      << escape.output;
  WriteJson(set / "protocol.json", {{"entries", "none"}});
  const testing::Outcome r =
      Eodbench(tables + " --params-set " + set.string() + " --params-profile ideal");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find((set / "protocol.json").string() + ": entries: expected an array"),
            std::string::npos)
      << r.output;
}

}  // namespace
}  // namespace eodbench
