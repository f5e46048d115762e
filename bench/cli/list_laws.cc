#include "bench/cli/list_laws.h"

#include <iostream>
#include <nlohmann/json.hpp>

#include "bench/catalog/control_laws.h"

namespace eodbench {
namespace {

std::string_view RoleName(PaperRole role) {
  switch (role) {
    case PaperRole::kBaseline:
      return "baseline";
    case PaperRole::kProposed:
      return "proposed";
    case PaperRole::kNone:
      break;
  }
  return "none";
}

}  // namespace

void PrintLaws(bool json) {
  if (!json) {
    for (const LawEntry& entry : Catalog()) {
      std::cout << entry.law.name << "  " << entry.Label() << "  " << entry.law.summary << "\n";
    }
    return;
  }
  nlohmann::json laws = nlohmann::json::array();
  for (const LawEntry& entry : Catalog()) {
    nlohmann::json box = nlohmann::json::array();
    for (const TunedParameter& t : entry.tuning) {
      box.push_back({{"name", t.name},
                     {"lower", t.lower},
                     {"upper", t.upper},
                     {"log", t.log},
                     {"start", t.start}});
    }
    laws.push_back(
        {{"name", entry.law.name},
         {"label", entry.Label()},
         {"colour", entry.colour.empty() ? nlohmann::json(nullptr) : nlohmann::json(entry.colour)},
         {"paper", RoleName(entry.paper)},
         {"needs_schedule", entry.needs_schedule},
         {"summary", entry.law.summary},
         {"tuning", box}});
  }
  std::cout << nlohmann::json{{"laws", laws}}.dump(2) << "\n";
}

}  // namespace eodbench
