// Translate (bench/io/input_error.h): the named errors become InputError with the file, the field
// and the prefix; every other error passes through as it was; the value comes back.
#include "bench/io/input_error.h"

#include <gtest/gtest.h>

#include <new>
#include <stdexcept>
#include <string>

namespace eodbench {
namespace {

TEST(Translate, ReturnsWhatTheFunctionReturns) {
  EXPECT_EQ(Translate<std::invalid_argument>({"f.json", "x", ""}, [] { return 7; }), 7);
  int calls = 0;
  Translate<std::invalid_argument>({"f.json", "x", ""}, [&] { ++calls; });
  EXPECT_EQ(calls, 1);
}

TEST(Translate, TurnsANamedErrorIntoAnInputErrorNamingTheFileAndField) {
  try {
    Translate<std::out_of_range, std::invalid_argument>(
        {"f.json", "plant.backlash_deg", "backlash: "},
        [] { throw std::invalid_argument("expected >= 0, got -1"); });
    FAIL() << "nothing thrown";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "f.json: plant.backlash_deg: backlash: expected >= 0, got -1");
  }
  // A derived error is the error it derives from; an empty field is left out.
  try {
    Translate<std::logic_error>({"f.json", "", ""}, [] { throw std::domain_error("d"); });
    FAIL() << "nothing thrown";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "f.json: d");
  }
}

TEST(Translate, LetsEveryOtherErrorThroughUnchanged) {
  const InputWhere where{"f.json", "x", ""};
  EXPECT_THROW(Translate<std::invalid_argument>(where, [] { throw std::bad_alloc(); }),
               std::bad_alloc);
  try {
    Translate<std::invalid_argument>(where, [] { throw std::logic_error("a bug"); });
    FAIL() << "nothing thrown";
  } catch (const std::invalid_argument&) {
    FAIL() << "translated";
  } catch (const InputError&) {
    FAIL() << "translated";
  } catch (const std::logic_error& e) {
    EXPECT_STREQ(e.what(), "a bug");
  }
  EXPECT_THROW(Translate<std::invalid_argument>(where, [] { throw 3; }), int);
}

}  // namespace
}  // namespace eodbench
