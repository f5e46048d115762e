#ifndef EODBENCH_BENCH_IO_SHA256_H_
#define EODBENCH_BENCH_IO_SHA256_H_

#include <filesystem>
#include <string>
#include <string_view>

namespace eodbench {

// SHA-256 (OpenSSL), as 64 lowercase hex digits.
std::string Sha256Hex(std::string_view bytes);

// SHA-256 of a file's bytes, read in blocks (no size cap: a plugin library may be large).
// InputError naming the file if it cannot be opened or is not a regular file.
std::string Sha256OfFile(const std::filesystem::path& path);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_IO_SHA256_H_
