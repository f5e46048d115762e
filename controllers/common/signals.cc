#include "controllers/common/signals.h"

#include <set>

namespace eodbench {
namespace {

bool IsLower(char c) { return c >= 'a' && c <= 'z'; }
bool IsDigit(char c) { return c >= '0' && c <= '9'; }

// [a-z][a-z0-9_]*[1-3]
bool IsSignalName(std::string_view name) {
  if (name.size() < 2 || !IsLower(name.front())) return false;
  if (name.back() < '1' || name.back() > '3') return false;
  for (char c : name) {
    if (!IsLower(c) && !IsDigit(c) && c != '_') return false;
  }
  return true;
}

bool IsUnitCharacter(char c) {
  return IsLower(c) || (c >= 'A' && c <= 'Z') || IsDigit(c) || c == '/' || c == '^' || c == '(' ||
         c == ')' || c == '*' || c == '.' || c == '-';
}

}  // namespace

std::vector<SignalInfo> PerJointSignals(std::initializer_list<SignalInfo> groups) {
  std::vector<SignalInfo> signals;
  signals.reserve(groups.size() * 3);
  for (const SignalInfo& group : groups) {
    for (char joint : {'1', '2', '3'}) {
      signals.push_back({group.name + joint, group.unit, group.description});
    }
  }
  return signals;
}

std::string SignalUnitProblem(std::string_view unit) {
  if (unit.empty()) return "its unit is empty; give one, e.g. \"rad/s\", or \"1\" if it has none";
  if (unit == "-") return "its unit is \"-\"; a dimensionless signal's unit is \"1\"";
  int depth = 0;
  for (char c : unit) {
    if (!IsUnitCharacter(c)) {
      return "its unit \"" + std::string(unit) +
             "\" has a character other than A-Z a-z 0-9 / ^ ( ) * . -";
    }
    depth += c == '(' ? 1 : (c == ')' ? -1 : 0);
    if (depth < 0) break;
  }
  if (depth != 0) return "its unit \"" + std::string(unit) + "\" has unbalanced parentheses";
  return "";
}

std::string SignalTableProblem(std::span<const SignalInfo> signals) {
  std::set<std::string_view> names;
  for (const SignalInfo& s : signals) {
    if (!IsSignalName(s.name))
      return "signal name '" + s.name + "' is not snake_case ending in 1..3";
    if (!names.insert(s.name).second) return "signal " + s.name + " appears twice";
    if (const std::string unit = SignalUnitProblem(s.unit); !unit.empty()) {
      return "signal " + s.name + ": " + unit;
    }
    if (s.description.empty()) return "signal " + s.name + " has no description";
  }
  return "";
}

}  // namespace eodbench
