// The contract of controllers/common/controller.h (controllers/conformance/conformance.h),
// checked for every built-in law: one test per law and check, so that ctest names the failure.
#include "controllers/conformance/conformance.h"

#include <gtest/gtest.h>

#include <chrono>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench/catalog/control_laws.h"
#include "controllers/registry.h"
#include "tests/controllers/test_plant.h"

namespace eodbench {
namespace {

struct Case {
  std::string law;
  std::string check;
};

// "pid/defaults" in test listings and ctest's names, not a dump of the struct's bytes.
void PrintTo(const Case& c, std::ostream* os) { *os << c.law << "/" << c.check; }

std::vector<Case> Cases() {
  std::vector<Case> cases;
  for (const std::string& law : ClosedLoopLawNames()) {
    for (const std::string& check : ConformanceChecks()) cases.push_back({law, check});
  }
  return cases;
}

class Conformance : public ::testing::TestWithParam<Case> {};

TEST_P(Conformance, Passes) {
  const LawEntry* entry = FindInCatalog(GetParam().law);
  ASSERT_NE(entry, nullptr);
  for (const ConformanceResult& r : CheckConformance(entry->law, TestContext())) {
    if (r.check != GetParam().check) continue;
    EXPECT_TRUE(r.passed) << GetParam().law << " " << r.check << ": " << r.detail;
    return;
  }
  FAIL() << "no check called " << GetParam().check;
}

INSTANTIATE_TEST_SUITE_P(EveryBuiltInLaw, Conformance, ::testing::ValuesIn(Cases()),
                         [](const auto& info) {
                           std::string name = info.param.law + "_" + info.param.check;
                           for (char& c : name) c = c == '-' ? '_' : c;
                           return name;
                         });

// The checks must be able to fail: a law that breaks each rule on purpose fails that check.
class Misbehaving final : public Controller {
 public:
  static constexpr double kSlow = 2e-4;  // s an Update of kSlow takes
  enum class Fault {
    kNone,
    kAllocates,
    kNaN,
    kOverVoltage,
    kStateful,
    kBadSignal,
    kBlankUnit,
    kMalformedUnit,
    kNoDescription,
    kNoModelCheck,
    kThrows,
    kSlow
  };
  explicit Misbehaving(Fault fault) : fault_(fault) {}
  void Reset(const Measurement&, const Reference&) override { calls_ = 0; }
  Vec3 Update(const Measurement& m, const Reference& r) noexcept override {
    ++calls_;
    switch (fault_) {
      case Fault::kAllocates:
        scratch_.push_back(m.t);  // grows: allocates now and then
        break;
      case Fault::kNaN:
        return Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
      case Fault::kOverVoltage:
        return Vec3::Constant(50.0);
      case Fault::kStateful:
        return Vec3::Constant(0.001 * static_cast<double>(calls_ + hidden_++));
      case Fault::kThrows:
        if (m.t >= 0.5) Throw();
        break;
      case Fault::kSlow: {  // busy for kSlowSeconds: sleep is coarser than that
        const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(kSlow);
        while (std::chrono::steady_clock::now() < until) {
        }
        break;
      }
      default:
        break;
    }
    return (r.q - m.q).cwiseMax(-12.0).cwiseMin(12.0);
  }
  std::span<const SignalInfo> Signals() const override {
    static const SignalInfo good[] = {{"error1", "rad", "tracking error"}};
    static const SignalInfo bad_name[] = {{"Error", "rad", "tracking error"}};
    static const SignalInfo blank_unit[] = {{"error1", "", "tracking error"}};
    static const SignalInfo malformed_unit[] = {{"error1", "rad, deg", "tracking error"}};
    static const SignalInfo no_description[] = {{"error1", "rad", ""}};
    switch (fault_) {
      case Fault::kBadSignal:
        return bad_name;
      case Fault::kBlankUnit:
        return blank_unit;
      case Fault::kMalformedUnit:
        return malformed_unit;
      case Fault::kNoDescription:
        return no_description;
      default:
        return good;
    }
  }
  void ReadSignals(std::span<double> out) const noexcept override { out[0] = 0.0; }

 private:
  Fault fault_;
  long long calls_ = 0;
  // Not inlined into the noexcept Update, so that the compiler does not see it always throws.
  [[gnu::noinline]] static void Throw() { throw std::runtime_error("misbehaving threw"); }
  long long hidden_ = 0;  // not reset: the state Reset() forgets to clear
  std::vector<double> scratch_;
};

ControlLaw MisbehavingLaw(Misbehaving::Fault fault) {
  ControlLaw law;
  law.name = "misbehaving";
  law.summary = "breaks one rule on purpose";
  law.defaults = [] { return ParameterList{}; };
  law.make = [fault](const ParameterList& list, const ControllerContext& context) {
    if (!list.empty()) throw std::invalid_argument("misbehaving: takes no parameters");
    if (context.model == nullptr && fault != Misbehaving::Fault::kNoModelCheck) {
      throw std::invalid_argument("misbehaving: no model");
    }
    return std::unique_ptr<Controller>(new Misbehaving(fault));
  };
  return law;
}

ConformanceResult Result(const ControlLaw& law, const std::string& check,
                         const ControllerContext& context = TestContext()) {
  for (const ConformanceResult& r : CheckConformance(law, context)) {
    if (r.check == check) return r;
  }
  return {check, true, "no such check"};
}

bool Passed(const ControlLaw& law, const std::string& check) { return Result(law, check).passed; }

TEST(ConformanceChecks, CatchEachFaultTheyLookFor) {
  using F = Misbehaving::Fault;
  EXPECT_TRUE(Passed(MisbehavingLaw(F::kNone), "allocation"));
  EXPECT_FALSE(Passed(MisbehavingLaw(F::kAllocates), "allocation"));
  EXPECT_FALSE(Passed(MisbehavingLaw(F::kNaN), "clamping"));
  EXPECT_FALSE(Passed(MisbehavingLaw(F::kOverVoltage), "clamping"));
  EXPECT_FALSE(Passed(MisbehavingLaw(F::kOverVoltage), "closed-loop"));
  EXPECT_FALSE(Passed(MisbehavingLaw(F::kStateful), "reset"));
  EXPECT_FALSE(Passed(MisbehavingLaw(F::kNaN), "non-finite"));
  EXPECT_TRUE(Passed(MisbehavingLaw(F::kNone), "signals"));
  EXPECT_FALSE(Passed(MisbehavingLaw(F::kBadSignal), "signals"));
  EXPECT_TRUE(Passed(MisbehavingLaw(F::kNone), "context"));
  EXPECT_FALSE(Passed(MisbehavingLaw(F::kNoModelCheck), "context"));
}

// A plugin cannot leave a signal's unit blank or write one that would break the trace's header
// `<law>.<name>[<unit>]`; the check names the signal and says what is expected.
TEST(ConformanceChecks, SignalsNeedAWellFormedUnitAndADescription) {
  using F = Misbehaving::Fault;
  EXPECT_EQ(Result(MisbehavingLaw(F::kBlankUnit), "signals").detail,
            "signal error1: its unit is empty; give one, e.g. \"rad/s\", or \"1\" if it has none");
  EXPECT_EQ(Result(MisbehavingLaw(F::kMalformedUnit), "signals").detail,
            "signal error1: its unit \"rad, deg\" has a character other than A-Z a-z 0-9 / ^ ( ) "
            "* . -");
  EXPECT_EQ(Result(MisbehavingLaw(F::kNoDescription), "signals").detail,
            "signal error1 has no description");
}

// A throw from the noexcept Update ends the process that runs it (std::terminate): the check runs
// the law in a child, reports the exception, and the checks after it are not run here.
TEST(ConformanceChecks, AThrowInUpdateFailsThrowingAndStopsTheChecksAfterIt) {
  using F = Misbehaving::Fault;
  EXPECT_TRUE(Passed(MisbehavingLaw(F::kNone), "throwing"));
  const ConformanceResult thrown = Result(MisbehavingLaw(F::kThrows), "throwing");
  EXPECT_FALSE(thrown.passed);
  EXPECT_EQ(thrown.detail, "threw in Update at t = 0.5 s: misbehaving threw");
  const ConformanceResult after = Result(MisbehavingLaw(F::kThrows), "clamping");
  EXPECT_FALSE(after.passed);
  EXPECT_EQ(after.detail, "not run: Update does not return normally (see throwing)");
}

// At a 0.1 ms period, an Update that takes 0.2 ms overruns it and one that does almost nothing
// does not (the median of 101 calls against half the period).
TEST(ConformanceChecks, AnUpdateSlowerThanHalfThePeriodFailsOverrun) {
  using F = Misbehaving::Fault;
  ControllerContext fast = TestContext();
  fast.control_period = 1e-4;
  EXPECT_TRUE(Result(MisbehavingLaw(F::kNone), "overrun", fast).passed);
  const ConformanceResult slow = Result(MisbehavingLaw(F::kSlow), "overrun", fast);
  EXPECT_FALSE(slow.passed);
  EXPECT_NE(slow.detail.find("more than half the 1e-04 s control period"), std::string::npos)
      << slow.detail;
}

TEST(CatalogTest, FindsEveryLawByItsNameAndNothingElse) {
  for (const LawEntry& entry : Catalog()) {
    ASSERT_NE(FindInCatalog(entry.law.name), nullptr) << entry.law.name;
    EXPECT_EQ(FindInCatalog(entry.law.name), &entry);
  }
  EXPECT_EQ(FindInCatalog("nonexistent"), nullptr);
}

}  // namespace
}  // namespace eodbench
