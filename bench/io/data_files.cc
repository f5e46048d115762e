#include "bench/io/data_files.h"

#include <algorithm>
#include <cstdlib>

#include "bench/version.h"

namespace eodbench {

std::vector<std::filesystem::path> DataDirectories() {
  std::vector<std::filesystem::path> dirs;
  if (const char* dir = std::getenv("EODBENCH_DATA_DIR"); dir != nullptr && *dir != '\0') {
    dirs.emplace_back(dir);
  }
  // Installed: <prefix>/bin/eodbench beside <prefix>/share/eodbench, wherever the prefix is.
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) dirs.push_back(exe.parent_path().parent_path() / "share" / "eodbench");
  dirs.emplace_back(kInstallDataDir);
  dirs.emplace_back(kSourceDir);
  return dirs;
}

std::optional<std::filesystem::path> FindDataFile(const std::filesystem::path& relative) {
  for (const std::filesystem::path& dir : DataDirectories()) {
    std::error_code ec;
    const std::filesystem::path candidate = dir / relative;
    if (std::filesystem::is_regular_file(candidate, ec)) return candidate;
  }
  return std::nullopt;
}

std::optional<std::filesystem::path> FindDataFolder(const std::filesystem::path& relative) {
  for (const std::filesystem::path& dir : DataDirectories()) {
    std::error_code ec;
    const std::filesystem::path candidate = dir / relative;
    if (std::filesystem::is_directory(candidate, ec)) return candidate;
  }
  return std::nullopt;
}

std::filesystem::path HereOrDataFile(const std::filesystem::path& relative) {
  std::error_code ec;
  if (std::filesystem::exists(relative, ec)) return relative;
  return FindDataFile(relative).value_or(relative);
}

std::filesystem::path HereOrDataFolder(const std::filesystem::path& relative) {
  std::error_code ec;
  if (std::filesystem::exists(relative, ec)) return relative;
  return FindDataFolder(relative).value_or(relative);
}

NamedFile FindBesideOrDataFile(const std::filesystem::path& folder,
                               const std::filesystem::path& name) {
  NamedFile found;
  std::error_code ec;
  const std::filesystem::path beside = folder / name;
  found.tried.push_back(beside);
  if (std::filesystem::exists(beside, ec)) {
    found.path = beside;
    return found;
  }
  if (name.is_absolute()) return found;
  const std::filesystem::path normal = name.lexically_normal();
  const bool climbs = !normal.empty() && *normal.begin() == "..";
  const std::filesystem::path within =
      climbs ? (std::filesystem::path("campaigns") / name).lexically_normal() : normal;
  if (within.empty() || *within.begin() == "..") return found;
  for (const std::filesystem::path& dir : DataDirectories()) {
    const std::filesystem::path candidate = (dir / within).lexically_normal();
    if (std::find(found.tried.begin(), found.tried.end(), candidate) != found.tried.end()) continue;
    found.tried.push_back(candidate);
    if (std::filesystem::is_regular_file(candidate, ec)) {
      found.path = candidate;
      return found;
    }
  }
  return found;
}

}  // namespace eodbench
