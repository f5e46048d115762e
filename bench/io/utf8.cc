#include "bench/io/utf8.h"

#include <cstdlib>
#include <string>

#include "bench/io/input_error.h"
#include "bench/io/names.h"

namespace eodbench {

bool IsValidUtf8(std::string_view text) {
  size_t i = 0;
  while (i < text.size()) {
    const auto byte = [&](size_t k) { return static_cast<unsigned char>(text[k]); };
    const unsigned char c = byte(i);
    size_t length = 0;
    unsigned char low = 0x80, high = 0xBF;  // the allowed range of the second byte
    if (c < 0x80) {
      ++i;
      continue;
    } else if (c >= 0xC2 && c <= 0xDF) {
      length = 2;
    } else if (c >= 0xE0 && c <= 0xEF) {
      length = 3;
      if (c == 0xE0) low = 0xA0;   // overlong
      if (c == 0xED) high = 0x9F;  // surrogates
    } else if (c >= 0xF0 && c <= 0xF4) {
      length = 4;
      if (c == 0xF0) low = 0x90;   // overlong
      if (c == 0xF4) high = 0x8F;  // above U+10FFFF
    } else {
      return false;
    }
    if (i + length > text.size()) return false;
    if (byte(i + 1) < low || byte(i + 1) > high) return false;
    for (size_t k = 2; k < length; ++k) {
      if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return false;
    }
    i += length;
  }
  return true;
}

void CheckArgumentsAreUtf8(int argc, const char* const* argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string_view argument = argv[i];
    if (IsValidUtf8(argument)) continue;
    std::string option = "argument " + std::to_string(i);
    if (argument.size() > 2 && argument.substr(0, 2) == "--" &&
        argument.find('=') != std::string_view::npos) {
      option = std::string(argument.substr(0, argument.find('=')));
    } else if (i > 1 && std::string_view(argv[i - 1]).substr(0, 1) == "-") {
      option = argv[i - 1];
    }
    if (!IsValidUtf8(option)) option = "argument " + std::to_string(i);
    throw InputError(option, "",
                     "expected valid UTF-8 (outputs record paths as JSON text), got " +
                         QuotedName(argument) + ": rename the file or folder");
  }
}

void CheckEnvironmentIsUtf8() {
  for (const char* name : {"EODBENCH_PLUGIN_PATH", "EODBENCH_DATA_DIR"}) {
    const char* value = std::getenv(name);
    if (value == nullptr || IsValidUtf8(value)) continue;
    throw InputError(name, "",
                     "expected valid UTF-8 (outputs record paths as JSON text), got " +
                         QuotedName(value) + ": rename the file or folder");
  }
}

}  // namespace eodbench
