#include "bench/io/demand.h"

#include <cstdio>
#include <cstdlib>
#include <string>

namespace eodbench::demand_internal {

void Fail(const char* file, int line, const char* condition, std::string_view message) {
  // The path from bench/ on, whatever folder the checkout is in.
  std::string_view path(file);
  if (const size_t k = path.rfind("bench/"); k != std::string_view::npos) path.remove_prefix(k);
  const std::string text = "eodbench: internal error (a bug): " + std::string(path) + ":" +
                           std::to_string(line) + ": '" + condition +
                           "' failed: " + std::string(message) + "\n";
  std::fputs(text.c_str(), stderr);
  std::fflush(stderr);
  std::abort();
}

}  // namespace eodbench::demand_internal
