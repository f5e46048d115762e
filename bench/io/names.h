#ifndef EODBENCH_BENCH_IO_NAMES_H_
#define EODBENCH_BENCH_IO_NAMES_H_

// The one rule for every name that can become part of a file name: a law's name (built in or a
// plugin's), a campaign's controller label, a scenario's name (its "name", or its file's stem
// when it has none) and a campaign's scenario stems. Such names key results, make trace and
// figure file names and fill CSV cells and markdown tables, so none may hold a path separator,
// "..", a line break, a comma or anything else that means something there:
//
//   1 to 64 characters, each a letter, a digit, '_', '.' or '-', the first not '.' or '-'
//   ([A-Za-z0-9_][A-Za-z0-9_.-]{0,63}).
//
// README.md ("Names") states the same rule for users.

#include <string>
#include <string_view>

namespace eodbench {

inline constexpr std::size_t kMaxNameLength = 64;

bool IsSafeName(std::string_view name);

// "1 to 64 letters, digits, '_', '.' or '-' (not first)": what messages say is expected.
std::string_view SafeNameRule();

// The name as a message shows it: in quotes, with every byte outside printable ASCII (line
// breaks, invalid UTF-8) and every quote or backslash escaped as \xNN, so that the message stays
// one line of valid text whatever the name holds.
std::string QuotedName(std::string_view name);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_IO_NAMES_H_
