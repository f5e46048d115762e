#ifndef EODBENCH_TESTS_BENCH_SCRATCH_FOLDER_H_
#define EODBENCH_TESTS_BENCH_SCRATCH_FOLDER_H_

// For the unit tests of bench/io and bench/campaign: a fresh folder per test, and the message
// of the error a call throws.

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace eodbench::testing {

// A fixture whose folder(), under the system's temporary folder, is new and empty for each
// test (mkdtemp: unique under ctest -j too; short, as messages shorten long paths) and
// removed after it.
class ScratchFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = (std::filesystem::temp_directory_path() /
                        ("eodbench_" + std::string(test->test_suite_name()) + "_XXXXXX"))
                           .string();
    ASSERT_NE(::mkdtemp(name.data()), nullptr) << name;
    folder_ = name;
  }
  void TearDown() override {
    std::error_code ec;
    std::filesystem::remove_all(folder_, ec);
  }

  const std::filesystem::path& folder() const { return folder_; }

  // Writes `contents` (bytes as given) to folder()/name and returns that path.
  std::filesystem::path Write(const std::string& name, const std::string& contents) const {
    const std::filesystem::path path = folder_ / name;
    std::ofstream(path, std::ios::binary) << contents;
    return path;
  }

  static std::string Read(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }

 private:
  std::filesystem::path folder_;
};

// The what() of the `Error` that `call` throws; a test failure (and "") if it throws none.
// Another exception type propagates, and GoogleTest reports it.
template <class Error, class Call>
std::string MessageOf(Call&& call) {
  try {
    call();
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an exception, none was thrown";
  return "";
}

}  // namespace eodbench::testing

#endif  // EODBENCH_TESTS_BENCH_SCRATCH_FOLDER_H_
