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

// Where a file named inside another one (a campaign's scenarios and parameter files) is found,
// and everywhere that was tried: `path` is empty if none had it.
struct NamedFile {
  std::optional<std::filesystem::path> path;
  std::vector<std::filesystem::path> tried;  // in the order tried
};

// `name` as the file in `folder` (the naming file's) names it: `folder / name` if that exists
// (whatever it is: reading it then says what is wrong with it), else in the first data
// directory that has it as a regular file. In a data directory a name that climbs out with
// ".." is read as from its campaigns/ folder, where the shipped campaigns are:
// "scenarios/exp2.json" is <data>/scenarios/exp2.json and "../scenarios/exp2.json" is
// <data>/campaigns/../scenarios/exp2.json, so a copy of a shipped campaign finds what the
// original does. An absolute name, or one that climbs out of the data directory even from
// campaigns/, is looked for only as it is.
NamedFile FindBesideOrDataFile(const std::filesystem::path& folder,
                               const std::filesystem::path& name);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_IO_DATA_FILES_H_
