#include "bench/scenario/set_at_pointer.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <vector>

namespace eodbench {
namespace {

// nlohmann's parse_error for a malformed pointer, as the std::invalid_argument SetAtPointer
// throws for everything in the way (same text).
nlohmann::json::json_pointer ParsePointer(const std::string& pointer) {
  try {
    return nlohmann::json::json_pointer(pointer);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::invalid_argument(e.what());
  }
}

}  // namespace

void SetAtPointer(nlohmann::json& scenario, const std::string& pointer,
                  const nlohmann::json& value) {
  const nlohmann::json::json_pointer path = ParsePointer(pointer);
  if (path.empty()) throw std::invalid_argument("the empty pointer would replace the scenario");
  nlohmann::json* node = &scenario;
  std::vector<std::string> tokens;
  for (nlohmann::json::json_pointer p = path; !p.empty(); p = p.parent_pointer()) {
    tokens.insert(tokens.begin(), p.back());
  }
  auto is_index_token = [](const std::string& token) {
    return !token.empty() && std::all_of(token.begin(), token.end(), ::isdigit) &&
           (token == "0" || token[0] != '0');
  };
  for (size_t k = 0; k < tokens.size(); ++k) {
    const std::string& token = tokens[k];
    const bool last = k + 1 == tokens.size();
    const bool is_index = is_index_token(token);
    if (is_index && node->is_number()) {
      const nlohmann::json v = *node;
      *node = nlohmann::json::array({v, v, v});  // a per-joint value given as one number
    }
    if (node->is_array()) {
      size_t index = 0;
      const bool fits =
          is_index &&
          std::from_chars(token.data(), token.data() + token.size(), index).ec == std::errc() &&
          index < node->size();
      if (!fits) {
        throw std::invalid_argument("'" + token + "' is not an index of the " +
                                    std::to_string(node->size()) + "-element array there");
      }
      node = &(*node)[index];
    } else if (node->is_object()) {
      if (!last && !node->contains(token)) {
        if (is_index_token(tokens[k + 1])) {
          throw std::invalid_argument("there is no '" + token +
                                      "' to index; give it a value "
                                      "(a number or [q1, q2, q3]) in the base scenario or in "
                                      "the campaign's \"set\"");
        }
        (*node)[token] = nlohmann::json::object();
      }
      node = &(*node)[token];
    } else {
      throw std::invalid_argument("'" + token + "' goes into a " + std::string(node->type_name()) +
                                  ", which has no members or elements");
    }
  }
  *node = value;
}

}  // namespace eodbench
