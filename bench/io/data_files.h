#ifndef EODBENCH_BENCH_IO_DATA_FILES_H_
#define EODBENCH_BENCH_IO_DATA_FILES_H_

#include <filesystem>
#include <optional>
#include <vector>

namespace eodbench {

// Where eodbench finds its own data files (models/, scenarios/, campaigns/, scripts/), in
// order: $EODBENCH_DATA_DIR, <dir of the binary>/../share/eodbench (an installed eodbench,
// wherever its prefix), the configured install folder, and the source tree it was built from. A
// file exists in the first that has it.
std::vector<std::filesystem::path> DataDirectories();

// `relative` (e.g. "models/eod3.xml") in the first data directory that has it, or nothing.
std::optional<std::filesystem::path> FindDataFile(const std::filesystem::path& relative);

// The folder `relative` (e.g. "scenarios/real-arm") in the first data directory that has it.
std::optional<std::filesystem::path> FindDataFolder(const std::filesystem::path& relative);

// `relative` in the current folder if it is there, else in the first data directory that has it
// as a file (an installed eodbench run from anywhere, or a built one run outside its checkout),
// else `relative` itself, for an error to name. What the commands' default inputs go through.
std::filesystem::path HereOrDataFile(const std::filesystem::path& relative);
// The same for a folder (tables' "scenarios", identify's "scenarios/real-arm").
std::filesystem::path HereOrDataFolder(const std::filesystem::path& relative);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_IO_DATA_FILES_H_
