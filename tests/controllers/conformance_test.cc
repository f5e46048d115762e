// The contract of controllers/common/controller.h (controllers/conformance/conformance.h),
// checked for every built-in law: one test per law and check, so that ctest names the failure.
#include "controllers/conformance/conformance.h"

#include <gtest/gtest.h>

#include <ostream>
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
  enum class Fault { kNone, kAllocates, kNaN, kOverVoltage, kStateful, kBadSignal, kNoModelCheck };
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
      default:
        break;
    }
    return (r.q - m.q).cwiseMax(-12.0).cwiseMin(12.0);
  }
  std::span<const std::string> SignalNames() const override {
    static const std::string good[] = {"error1"}, bad[] = {"Error"};
    return fault_ == Fault::kBadSignal ? std::span<const std::string>(bad)
                                       : std::span<const std::string>(good);
  }
  void ReadSignals(std::span<double> out) const noexcept override { out[0] = 0.0; }

 private:
  Fault fault_;
  long long calls_ = 0;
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

bool Passed(const ControlLaw& law, const std::string& check) {
  for (const ConformanceResult& r : CheckConformance(law, TestContext())) {
    if (r.check == check) return r.passed;
  }
  return true;
}

TEST(ConformanceChecks, CatchEachFaultTheyLookFor) {
  using F = Misbehaving::Fault;
  EXPECT_TRUE(Passed(MisbehavingLaw(F::kNone), "allocation"));
  EXPECT_FALSE(Passed(MisbehavingLaw(F::kAllocates), "allocation"));
  EXPECT_FALSE(Passed(MisbehavingLaw(F::kNaN), "clamping"));
  EXPECT_FALSE(Passed(MisbehavingLaw(F::kOverVoltage), "clamping"));
  EXPECT_FALSE(Passed(MisbehavingLaw(F::kOverVoltage), "closed-loop"));
  EXPECT_FALSE(Passed(MisbehavingLaw(F::kStateful), "reset"));
  EXPECT_FALSE(Passed(MisbehavingLaw(F::kNaN), "non-finite"));
  EXPECT_FALSE(Passed(MisbehavingLaw(F::kBadSignal), "signals"));
  EXPECT_TRUE(Passed(MisbehavingLaw(F::kNone), "context"));
  EXPECT_FALSE(Passed(MisbehavingLaw(F::kNoModelCheck), "context"));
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
