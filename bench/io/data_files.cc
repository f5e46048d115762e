#include "bench/io/data_files.h"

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

}  // namespace eodbench
