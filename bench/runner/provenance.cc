#include "bench/runner/provenance.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "bench/catalog/control_laws.h"
#include "bench/catalog/plugins.h"
#include "bench/io/data_files.h"
#include "bench/io/sha256.h"
#include "bench/plant/mujoco_model.h"
#include "bench/version.h"

namespace eodbench {

namespace fs = std::filesystem;

std::string ShownPath(const fs::path& path) {
  std::error_code ec;
  const fs::path absolute = fs::absolute(path, ec).lexically_normal();
  for (const fs::path& folder : DataDirectories()) {
    const fs::path root = fs::absolute(folder, ec).lexically_normal();
    const fs::path relative = absolute.lexically_relative(root);
    if (!relative.empty() && *relative.begin() != "..") return relative.string();
  }
  return path.lexically_normal().string();
}

std::vector<FileDigest> ScenarioDigests(const fs::path& scenario_file, const fs::path& model) {
  std::vector<FileDigest> digests;
  std::error_code ec;
  if (fs::is_regular_file(scenario_file, ec))
    digests.push_back(InputDigest("scenario", scenario_file));
  bool first = true;
  for (const fs::path& file : ModelFiles(model)) {
    digests.push_back({first ? "model" : "model file", ShownPath(file), Sha256OfFile(file)});
    first = false;
  }
  return digests;
}

FileDigest InputDigest(const std::string& role, const fs::path& file) {
  return {role, ShownPath(file), Sha256OfFile(file)};
}

std::vector<FileDigest> Unique(std::vector<FileDigest> digests) {
  std::vector<FileDigest> unique;
  for (FileDigest& d : digests) {
    const bool seen = std::any_of(unique.begin(), unique.end(), [&](const FileDigest& u) {
      return u.path == d.path && u.sha256 == d.sha256;
    });
    if (!seen) unique.push_back(std::move(d));
  }
  return unique;
}

nlohmann::json BuildJson() {
  return {{"version", kVersion}, {"git", kGitDescribe}, {"mujoco", mj_versionString()}};
}

nlohmann::json PluginsJson() {
  nlohmann::json plugins = nlohmann::json::array();
  for (const LoadedPlugin& p : LoadedPlugins()) {
    nlohmann::json laws = nlohmann::json::array();
    for (const std::string& name : p.laws) {
      const LawEntry* entry = FindInCatalog(name);
      laws.push_back({{"name", name}, {"summary", entry != nullptr ? entry->law.summary : ""}});
    }
    plugins.push_back({{"library", p.library.string()},
                       {"name", p.name},
                       {"sha256", p.sha256},
                       {"abi", p.abi},
                       {"laws", laws}});
  }
  return plugins;
}

nlohmann::json FilesJson(const std::vector<FileDigest>& files) {
  nlohmann::json list = nlohmann::json::array();
  for (const FileDigest& f : files) {
    list.push_back({{"role", f.role}, {"path", f.path}, {"sha256", f.sha256}});
  }
  return list;
}

nlohmann::json ProvenanceJson(const std::vector<FileDigest>& files) {
  return {{"build", BuildJson()}, {"plugins", PluginsJson()}, {"files", FilesJson(files)}};
}

}  // namespace eodbench
