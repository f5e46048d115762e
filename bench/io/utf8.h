#ifndef EODBENCH_BENCH_IO_UTF8_H_
#define EODBENCH_BENCH_IO_UTF8_H_

// Command-line arguments become text in JSON outputs (paths in run JSON, campaign.json,
// tables.json): JSON is UTF-8, so an argument that is not valid UTF-8 (a file name in another
// encoding) is refused at the door, naming the option, rather than failing deep inside a write.

#include <string_view>

namespace eodbench {

// Whether `text` is well-formed UTF-8 (RFC 3629: no overlong forms, no surrogates, at most
// U+10FFFF).
bool IsValidUtf8(std::string_view text);

// InputError naming the option (the argument before a value, or "--flag" of "--flag=value")
// if an argument in argv[1..argc) is not valid UTF-8.
void CheckArgumentsAreUtf8(int argc, const char* const* argv);

// InputError naming the variable if one of the environment variables whose value becomes a
// path (EODBENCH_PLUGIN_PATH, EODBENCH_DATA_DIR) is set and not valid UTF-8.
void CheckEnvironmentIsUtf8();

}  // namespace eodbench

#endif  // EODBENCH_BENCH_IO_UTF8_H_
