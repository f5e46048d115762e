// bench/io/utf8.h: which arguments are valid UTF-8, and the message that names the option.
#include "bench/io/utf8.h"

#include <gtest/gtest.h>

#include <string>

#include "bench/io/input_error.h"

namespace eodbench {
namespace {

TEST(Utf8, AcceptsWellFormedText) {
  for (const std::string text :
       {std::string(""), std::string("runs/out"), std::string("caf\xC3\xA9"),
        std::string("\xE2\x82\xAC"), std::string("\xF0\x9F\x98\x80"),
        std::string("\xF4\x8F\xBF\xBF")}) {
    EXPECT_TRUE(IsValidUtf8(text)) << text;
  }
}

TEST(Utf8, RefusesMalformedText) {
  for (const std::string text :
       {std::string("\xFF"), std::string("a\x80"), std::string("\xC3"),    // lone, stray, cut
        std::string("\xC0\xAF"), std::string("\xE0\x80\xAF"),              // overlong
        std::string("\xED\xA0\x80"),                                       // a surrogate
        std::string("\xF4\x90\x80\x80"), std::string("\xF5\x80\x80\x80"),  // past U+10FFFF
        std::string("\xE2\x82")}) {
    EXPECT_FALSE(IsValidUtf8(text)) << text;
  }
}

TEST(Utf8, NamesTheOptionOfTheBadArgument) {
  const auto message = [](std::initializer_list<const char*> args) {
    std::vector<const char*> argv(args);
    try {
      CheckArgumentsAreUtf8(static_cast<int>(argv.size()), argv.data());
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message({"eodbench", "sweep", "--out", "ok"}), "accepted");
  EXPECT_EQ(message({"eodbench", "sweep", "--out", "bad\xFF"}),
            "--out: expected valid UTF-8 (outputs record paths as JSON text), got 'bad\\xFF': "
            "rename the file or folder");
  EXPECT_EQ(message({"eodbench", "run", "--trace=x\xFF"}).substr(0, 9), "--trace: ");
  EXPECT_EQ(message({"eodbench", "\xFF"}).substr(0, 12), "argument 1: ");
}

}  // namespace
}  // namespace eodbench
