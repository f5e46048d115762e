#ifndef EODBENCH_BENCH_RUNNER_PROVENANCE_H_
#define EODBENCH_BENCH_RUNNER_PROVENANCE_H_

// What made a result, recorded in every result eodbench writes (run JSON, tables.json, a
// campaign folder's campaign.json and summary.json) under the key "provenance":
//
//   "build":   {"version": "0.1.0", "git": "<git describe --always --dirty --tags>", "mujoco"}
//   "plugins": [{"library", "name", "sha256", "abi", "laws": [{"name", "summary"}]}, ...]
//   "files":   [{"role", "path", "sha256"}, ...]
//
// Roles: "scenario" (a scenario file as read), "model" (its MJCF), "model file" (a file the
// MJCF names: an <include>, a mesh, a texture), "params" and "voltages" (files given to `run`).
// Paths inside eodbench's data folder are shown relative to it ("models/eod3.xml"), others as
// given, so that a committed report does not name the folder of the checkout that made it.
// Documented in reports/README.md.

#include <filesystem>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

namespace eodbench {

// The build's git describe (cmake/BuildId.cmake): "unknown" outside a git checkout.
extern const char* const kGitDescribe;

struct FileDigest {
  std::string role;
  std::string path;  // as shown (see above)
  std::string sha256;
};

// `path` as a result shows it: relative to the data folder that holds it, else as given.
std::string ShownPath(const std::filesystem::path& path);

// The digests of a scenario file (left out if `scenario_file` is not a file: a scenario made in
// memory) and of every file its model reads (ModelFiles), in that order.
std::vector<FileDigest> ScenarioDigests(const std::filesystem::path& scenario_file,
                                        const std::filesystem::path& model);

// The digest of one more input (a --params file, a voltage schedule) under `role`.
FileDigest InputDigest(const std::string& role, const std::filesystem::path& file);

// The same files once each, in first-seen order (tables read one model for many scenarios).
std::vector<FileDigest> Unique(std::vector<FileDigest> digests);

nlohmann::json BuildJson();
nlohmann::json PluginsJson();
nlohmann::json FilesJson(const std::vector<FileDigest>& files);

// {"build": BuildJson(), "plugins": PluginsJson(), "files": FilesJson(files)}.
nlohmann::json ProvenanceJson(const std::vector<FileDigest>& files);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_RUNNER_PROVENANCE_H_
