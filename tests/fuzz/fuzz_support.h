#ifndef EODBENCH_TESTS_FUZZ_FUZZ_SUPPORT_H_
#define EODBENCH_TESTS_FUZZ_FUZZ_SUPPORT_H_

// What the fuzz targets share: how a finding is reported, and JSON parsed the way
// ReadJsonFile parses a user's file.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <typeinfo>

#include "bench/io/input_error.h"
#include "bench/io/json_reader.h"

namespace eodbench::fuzz {

// Aborts, which libFuzzer records as a crash with this input.
[[noreturn]] inline void Finding(const std::string& what) {
  std::fprintf(stderr, "FINDING: %s\n", what.c_str());
  std::abort();
}

[[noreturn]] inline void UnexpectedException(const std::exception& e) {
  Finding(std::string("unexpected exception ") + typeid(e).name() + ": " + e.what());
}

// Parses `text` as ReadJsonFile parses a user's file; false if that refuses it (an
// InputError: a syntax error, a number too large for a double, nesting too deep). Any other
// exception escapes and is a finding.
inline bool ParseJson(std::string_view text, nlohmann::json& out) {
  try {
    out = ParseJsonText(text, "fuzz.json");
    return true;
  } catch (const InputError&) {
    return false;
  }
}

inline std::string_view Text(const uint8_t* data, size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

}  // namespace eodbench::fuzz

#endif  // EODBENCH_TESTS_FUZZ_FUZZ_SUPPORT_H_
