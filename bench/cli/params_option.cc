#include "bench/cli/params_option.h"

#include "bench/io/input_error.h"

namespace eodbench {

CLI::Option* AddParamsOption(CLI::App& verb, std::vector<std::string>& items,
                             const std::string& applies) {
  return verb.add_option("--params", items,
                         "NAME=FILE: parameter overrides for controller NAME (a JSON file as run "
                         "--params reads, e.g. tune --out's), " +
                             applies + "; repeatable, one per controller");
}

std::map<std::string, std::filesystem::path> ParamsByController(
    const std::vector<std::string>& items) {
  std::map<std::string, std::filesystem::path> params;
  for (const std::string& item : items) {
    const size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == item.size()) {
      throw InputError("command line", "--params",
                       "expected NAME=FILE (a controller and its parameter file, as run --params "
                       "reads), got '" +
                           item + "'");
    }
    const std::string name = item.substr(0, eq);
    if (!params.emplace(name, item.substr(eq + 1)).second) {
      throw InputError("command line", "--params",
                       "'" + name + "' is given twice; expected one parameter file per controller");
    }
  }
  return params;
}

std::map<std::string, std::filesystem::path> ParamsByController(
    const std::vector<std::string>& items, const std::vector<std::string>& controllers) {
  if (controllers.size() == 1 && items.size() == 1 && items[0].find('=') == std::string::npos) {
    return {{controllers[0], items[0]}};
  }
  return ParamsByController(items);
}

}  // namespace eodbench
