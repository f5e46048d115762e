// bench/io/json_reader.h: parsing with the refusals nlohmann does not make, and the field
// reader whose messages name the file, the dotted field and what was expected.
#include "bench/io/json_reader.h"

#include <gtest/gtest.h>

#include <climits>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "bench/io/input_error.h"
#include "tests/bench/scratch_folder.h"

namespace eodbench {
namespace {

using nlohmann::json;
using testing::MessageOf;

std::string ParseError(const std::string& text) {
  return MessageOf<InputError>([&] { ParseJsonText(text, "f.json"); });
}

std::string Nested(int levels) { return std::string(levels, '[') + std::string(levels, ']'); }

TEST(ParseJsonText, ParsesAnObjectAndSkipsAByteOrderMark) {
  const json plain = ParseJsonText(R"({"a": 1.5, "b": [true, "x"]})", "f.json");
  EXPECT_EQ(plain, json({{"a", 1.5}, {"b", {true, "x"}}}));
  EXPECT_EQ(ParseJsonText("\xEF\xBB\xBF"
                          R"({"a": 1.5, "b": [true, "x"]})",
                          "f.json"),
            plain);
}

TEST(ParseJsonText, ASyntaxErrorNamesTheFileLineAndColumn) {
  const std::string m = ParseError("{\n  \"a\": 1,\n  \"b\": ]\n}");
  EXPECT_TRUE(m.starts_with("f.json: line 3, column 8: expected valid JSON (")) << m;
}

TEST(ParseJsonText, CrLfLineBreaksGiveTheSameLineAndColumn) {
  const std::string m = ParseError("{\r\n  \"a\": 1,\r\n  \"b\": ]\r\n}");
  EXPECT_TRUE(m.starts_with("f.json: line 3, column 8: expected valid JSON (")) << m;
}

TEST(ParseJsonText, EmptyTextAndTrailingTextAreSyntaxErrors) {
  EXPECT_TRUE(ParseError("").starts_with("f.json: line 1, column 1: expected valid JSON ("));
  EXPECT_TRUE(ParseError("{} x").starts_with("f.json: line 1, column 4: expected valid JSON ("));
}

TEST(ParseJsonText, NanAndInfinityTextAreSyntaxErrors) {
  const std::string at = "f.json: line 1, column ";
  EXPECT_TRUE(ParseError(R"({"a": NaN})").starts_with(at + "7: expected valid JSON ("));
  EXPECT_TRUE(ParseError(R"({"a": Infinity})").starts_with(at + "7: expected valid JSON ("));
  EXPECT_TRUE(ParseError(R"({"a": -inf})").starts_with(at + "8: expected valid JSON ("));
}

TEST(ParseJsonText, ANumberTooLargeForADoubleIsRefused) {
  EXPECT_DOUBLE_EQ(ParseJsonText(R"({"a": 1e308})", "f.json")["a"].get<double>(), 1e308);
  const std::string m = ParseError(R"({"a": 1e400})");
  EXPECT_TRUE(m.starts_with("f.json: expected valid JSON with numbers a double can hold (")) << m;
}

TEST(ParseJsonText, NestingIsRefusedBeyondTheLimitWithoutOverflowingTheStack) {
  EXPECT_EQ(ParseJsonText(Nested(kMaxJsonDepth), "f.json").dump(), Nested(kMaxJsonDepth));
  const std::string expected = "f.json: expected JSON nested at most 100 levels deep";
  EXPECT_EQ(ParseError(Nested(kMaxJsonDepth + 1)), expected);
  EXPECT_EQ(ParseError(std::string(100000, '[')), expected);
}

TEST(ParseJsonText, AKeyTwiceInOneObjectIsRefusedWithItsPath) {
  EXPECT_EQ(ParseError(R"({"x": 1, "x": 1})"),
            "f.json: x: appears twice in one object; expected each key once");
  EXPECT_EQ(ParseError(R"({"a": {"b": [1, {"c": 1, "c": 2}]}})"),
            "f.json: a.b[1].c: appears twice in one object; expected each key once");
  // One key in each of two objects is not a repeat.
  EXPECT_EQ(ParseJsonText(R"([{"a": 1}, {"a": 2}])", "f.json").size(), 2u);
}

TEST(ParseJsonText, BuildsTheSameValueAsNlohmannsParser) {
  const std::string text = R"({"z": [1, -2, 3.5, 1e-3, 18446744073709551615, -9223372036854775808],
    "a": {"": null, "b": [[], {}, [{}], {"c": [true, false, "\u00e9\n"]}]}, "m": "x"})";
  EXPECT_EQ(ParseJsonText(text, "f.json"), json::parse(text));
  EXPECT_EQ(ParseJsonText("3", "f.json"), json(3));
  EXPECT_EQ(ParseJsonText(R"("s")", "f.json"), json("s"));
}

TEST(ParseJsonText, ARepeatDeepInALongArrayIsNamedByItsIndex) {
  std::string text = "{\"rows\": [";
  for (int k = 0; k < 5000; ++k) text += "{\"t\": " + std::to_string(k) + "}, ";
  text += R"({"t": 1, "q": [{"x": 1, "x": 2}]}]})";
  EXPECT_EQ(ParseError(text),
            "f.json: rows[5000].q[0].x: appears twice in one object; expected each key once");
}

using ReadJsonFileTest = testing::ScratchFolder;

TEST_F(ReadJsonFileTest, ReadsAFileAndNamesItInErrors) {
  EXPECT_EQ(ReadJsonFile(Write("good.json", R"({"k": [1, 2]})")), json({{"k", {1, 2}}}));
  const auto bad = Write("bad.json", "{\"k\": }");
  EXPECT_TRUE(MessageOf<InputError>([&] {
                ReadJsonFile(bad);
              }).starts_with(bad.string() + ": line 1, column 7: expected valid JSON ("));
}

TEST_F(ReadJsonFileTest, RefusesAMissingFileAFolderAndAnEmptyFile) {
  const auto missing = folder() / "missing.json";
  EXPECT_EQ(MessageOf<InputError>([&] { ReadJsonFile(missing); }),
            missing.string() + ": no such file");
  EXPECT_EQ(MessageOf<InputError>([&] { ReadJsonFile(folder()); }),
            folder().string() + ": expected a file, found a folder");
  const auto empty = Write("empty.json", "");
  EXPECT_EQ(MessageOf<InputError>([&] { ReadJsonFile(empty); }),
            empty.string() + ": the file is empty");
}

// A reader of `text` at the field path "sensors" of "f.json", for a test that reads it.
class Reader {
 public:
  explicit Reader(const std::string& text)
      : value_(json::parse(text)), reader_(value_, "f.json", "sensors") {}
  JsonObjectReader* operator->() { return &reader_; }

 private:
  json value_;
  JsonObjectReader reader_;
};

// The message of the InputError that `call` throws on such a reader.
template <class Call>
std::string ReaderError(const std::string& text, Call&& call) {
  const json value = json::parse(text);
  return MessageOf<InputError>([&] {
    JsonObjectReader reader(value, "f.json", "sensors");
    call(reader);
  });
}

TEST(JsonObjectReader, RefusesAValueThatIsNotAnObject) {
  const json array = json::array({1});
  EXPECT_EQ(MessageOf<InputError>([&] { JsonObjectReader(array, "f.json", ""); }),
            "f.json: top level: expected a JSON object, got [1]");
  EXPECT_EQ(MessageOf<InputError>([&] { JsonObjectReader(json(3), "f.json", "a.b"); }),
            "f.json: a.b: expected a JSON object, got 3");
}

TEST(JsonObjectReader, NumberAcceptsItsRangeEndsAndRefusesOutsideOrNonNumbers) {
  Reader r(R"({"low": 0, "high": 50, "mid": 2.5})");
  EXPECT_EQ(r->Number("low", 0, 50, "Hz"), 0.0);
  EXPECT_EQ(r->Number("high", 0, 50, "Hz"), 50.0);
  EXPECT_EQ(r->Number("mid", 0, 50, "Hz"), 2.5);
  const auto number = [](JsonObjectReader& r) { r.Number("v", 0, 50, "Hz"); };
  for (const std::string v : {"-3", "50.5", "\"5\"", "true", "[1]"}) {
    EXPECT_EQ(ReaderError(R"({"v": )" + v + "}", number),
              "f.json: sensors.v: expected a number in [0, 50] Hz, got " + v);
  }
}

TEST(JsonObjectReader, ARequiredKeyMissingOrNullIsRefused) {
  const auto number = [](JsonObjectReader& r) { r.Number("v", 0, 1, "s"); };
  EXPECT_EQ(ReaderError("{}", number), "f.json: sensors.v: is required but missing");
  EXPECT_EQ(ReaderError(R"({"v": null})", number), "f.json: sensors.v: is required, got null");
  EXPECT_EQ(ReaderError("{}", [](JsonObjectReader& r) { r.String("name"); }),
            "f.json: sensors.name: is required but missing");
}

TEST(JsonObjectReader, TheOrFormsGiveTheFallbackOnlyWhenTheKeyIsAbsent) {
  Reader r(R"({"n": 7, "x": 0.25, "s": "abc"})");
  EXPECT_EQ(r->NumberOr("x", 9, 0, 1, "s"), 0.25);
  EXPECT_EQ(r->NumberOr("absent_x", 9, 0, 1, "s"), 9.0);
  EXPECT_EQ(r->IntegerOr("n", 1, 0, 10), 7);
  EXPECT_EQ(r->IntegerOr("absent_n", 1, 0, 10), 1);
  EXPECT_EQ(r->StringOr("s", "d"), "abc");
  EXPECT_EQ(r->StringOr("absent_s", "d"), "d");
  EXPECT_EQ(ReaderError(R"({"x": 2})", [](JsonObjectReader& r) { r.NumberOr("x", 0, 0, 1, "s"); }),
            "f.json: sensors.x: expected a number in [0, 1] s, got 2");
}

// An optional key given as null is refused with the same words by every Or form (IntegerOr
// used to say "is required", which the key is not).
TEST(JsonObjectReader, AnOptionalKeyGivenAsNullIsRefused) {
  const std::string expected = "f.json: sensors.k: expected a value or no key at all, got null";
  const std::string null = R"({"k": null})";
  EXPECT_EQ(ReaderError(null, [](JsonObjectReader& r) { r.NumberOr("k", 0, 0, 1, ""); }), expected);
  EXPECT_EQ(ReaderError(null, [](JsonObjectReader& r) { r.IntegerOr("k", 0, 0, 1); }), expected);
  EXPECT_EQ(ReaderError(null, [](JsonObjectReader& r) { r.StringOr("k", ""); }), expected);
  EXPECT_EQ(ReaderError(null, [](JsonObjectReader& r) { r.Optional("k"); }), expected);
}

TEST(JsonObjectReader, IntegerRefusesFractionsAndValuesOutsideItsRange) {
  Reader r(R"({"a": 0, "b": -5, "c": 10})");
  EXPECT_EQ(r->Integer("a", 0, 10), 0);
  EXPECT_EQ(r->Integer("b", -5, 10), -5);
  EXPECT_EQ(r->Integer("c", 0, 10), 10);
  const auto integer = [](JsonObjectReader& r) { r.Integer("k", 0, 10); };
  for (const std::string k : {"1.5", "-1", "11", "\"3\""}) {
    EXPECT_EQ(ReaderError(R"({"k": )" + k + "}", integer),
              "f.json: sensors.k: expected a whole number in [0, 10], got " + k);
  }
}

TEST(JsonObjectReader, IntegerHandlesTheEndsOfTheSixtyFourBitRange) {
  Reader r(R"({"max": 9223372036854775807, "min": -9223372036854775808})");
  EXPECT_EQ(r->Integer("max", 0, LLONG_MAX), LLONG_MAX);
  EXPECT_EQ(r->Integer("min", LLONG_MIN, 0), LLONG_MIN);
  // Above LLONG_MAX (nlohmann holds it unsigned), and 2^64 (a double to nlohmann).
  EXPECT_EQ(ReaderError(R"({"k": 18446744073709551615})",
                        [](JsonObjectReader& r) { r.Integer("k", 0, LLONG_MAX); }),
            "f.json: sensors.k: expected a whole number in [0, 9223372036854775807], got "
            "18446744073709551615");
  EXPECT_EQ(ReaderError(R"({"k": 18446744073709551616})",
                        [](JsonObjectReader& r) { r.Integer("k", 0, 100); }),
            "f.json: sensors.k: expected a whole number in [0, 100], got 1.8446744073709552e+19");
  EXPECT_EQ(ReaderError(R"({"k": 9100000000000000000})",
                        [](JsonObjectReader& r) { r.Integer("k", -10, -1); }),
            "f.json: sensors.k: expected a whole number in [-10, -1], got 9100000000000000000");
}

TEST(JsonObjectReader, StringAndChoiceRefuseOtherValues) {
  EXPECT_EQ(ReaderError(R"({"s": 5})", [](JsonObjectReader& r) { r.String("s"); }),
            "f.json: sensors.s: expected a string, got 5");
  Reader r(R"({"mode": "b"})");
  EXPECT_EQ(r->Choice("mode", {"a", "b"}, "a"), "b");
  EXPECT_EQ(r->Choice("absent", {"a", "b"}, "a"), "a");
  const auto choice = [](JsonObjectReader& r) { r.Choice("mode", {"a", "b"}, "a"); };
  EXPECT_EQ(ReaderError(R"({"mode": "c"})", choice),
            "f.json: sensors.mode: expected one of \"a\", \"b\", got \"c\"");
  EXPECT_EQ(ReaderError(R"({"mode": 1})", choice),
            "f.json: sensors.mode: expected a string, got 1");
}

TEST(JsonObjectReader, FinishRefusesAKeyNeverReadAndListsTheKnownOnes) {
  const std::string text = R"({"b": 1, "a": 2, "$schema": "x", "typo": 3})";
  EXPECT_EQ(ReaderError(text,
                        [](JsonObjectReader& r) {
                          r.Number("b", 0, 9, "");
                          r.Number("a", 0, 9, "");
                          r.Finish();
                        }),
            "f.json: sensors.typo: unknown key; known keys here are: a, b");
  Reader r(text);
  r->Number("a", 0, 9, "");
  r->Optional("b");
  r->Finish({"typo"});  // also_known counts as read; "$schema" is always allowed
  // Has() only looks: the key still counts as unread.
  Reader looked(R"({"a": 1})");
  EXPECT_TRUE(looked->Has("a"));
  EXPECT_FALSE(looked->Has("b"));
  EXPECT_EQ(MessageOf<InputError>([&] { looked->Finish(); }),
            "f.json: sensors.a: unknown key; known keys here are: ");
}

TEST(JsonObjectReader, FieldPathsNestUnderThePath) {
  const json value = json::object();
  EXPECT_EQ(JsonObjectReader(value, "f.json", "").FieldPath("k"), "k");
  EXPECT_EQ(JsonObjectReader(value, "f.json", "plant.motor").FieldPath("k"), "plant.motor.k");
}

TEST(CheckedNumber, RefusesNonFiniteNumbersThatJsonTextCannotHold) {
  EXPECT_EQ(CheckedNumber(json(0.5), "f.json", "k", 0, 1, "s"), 0.5);
  const std::string expected = "f.json: k: expected a number in [-1e+300, 1e+300] s, got ";
  for (const double x : {NAN, INFINITY, -INFINITY}) {
    const auto check = [&] { CheckedNumber(json(x), "f.json", "k", -1e300, 1e300, "s"); };
    EXPECT_TRUE(MessageOf<InputError>(check).starts_with(expected)) << x;
  }
}

TEST(Describe, CutsALongValueToSixtyCharacters) {
  EXPECT_EQ(Describe(json("short")), "\"short\"");
  const std::string cut = Describe(json(std::string(100, 'x')));
  EXPECT_EQ(cut, "\"" + std::string(56, 'x') + "...");
}

}  // namespace
}  // namespace eodbench
