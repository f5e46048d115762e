#ifndef EODBENCH_BENCH_CLI_PARAMS_OPTION_H_
#define EODBENCH_BENCH_CLI_PARAMS_OPTION_H_

// --params NAME=FILE, the one way a verb that runs several controllers (tables, sensitivity,
// identify, render) is given a parameter file per controller: repeatable, each controller once,
// FILE a flat {"name": value or [q1, q2, q3]} object as `run --params` reads it (tune --out
// writes one). Which NAMEs a verb takes is checked against the controllers it runs by
// CheckParamsInRun (bench/runner/controller_setup.h), the same message everywhere.

#include <CLI/CLI.hpp>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace eodbench {

// Adds --params to `verb`, collecting the items as typed into `items`; `applies` says where the
// files apply ("in every scenario", ...) for --help.
CLI::Option* AddParamsOption(CLI::App& verb, std::vector<std::string>& items,
                             const std::string& applies);

// The items of --params as NAME -> FILE. InputError naming --params for an item that is not
// NAME=FILE or a NAME given twice.
std::map<std::string, std::filesystem::path> ParamsByController(
    const std::vector<std::string>& items);

// The same for a verb whose single-controller form takes --params FILE (render): with one
// controller, an item without '=' is that controller's file. With several, every item must be
// NAME=FILE.
std::map<std::string, std::filesystem::path> ParamsByController(
    const std::vector<std::string>& items, const std::vector<std::string>& controllers);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_CLI_PARAMS_OPTION_H_
