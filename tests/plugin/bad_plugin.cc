// Plugins that are wrong in one way each, for the loader's tests (plugin_cli_test.cc) and the
// containment tests (misbehaving_plugin_test.cc). One BAD_PLUGIN_<fault> macro is defined per
// build.
#include <chrono>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <thread>
#include <vector>

#include "bench/plugin/plugin_api.h"
#include "controllers/pid/pid.h"

namespace {

// The simulated time from which a misbehaving law misbehaves: late enough that the message's
// "at t = 0.5 s" shows how far the run got.
constexpr double kMisbehaveAt = 0.5;

// Not inlined into the noexcept Update, so that the compiler cannot see that it always throws.
[[gnu::noinline, maybe_unused]] void Fail() {
  throw std::runtime_error("the law's own Update failed");
}

[[maybe_unused]] volatile int* volatile nowhere =
    nullptr;  // read at run time: a real invalid access

// PID, until t = kMisbehaveAt; then, in Update, what its name says.
class MisbehavingPid final : public eodbench::Controller {
 public:
  explicit MisbehavingPid(std::unique_ptr<eodbench::Controller> pid) : pid_(std::move(pid)) {}
  void Reset(const eodbench::Measurement& m, const eodbench::Reference& r) override {
    pid_->Reset(m, r);
  }
  eodbench::Vec3 Update(const eodbench::Measurement& m,
                        const eodbench::Reference& r) noexcept override {
    if (m.t >= kMisbehaveAt) Misbehave();
    return pid_->Update(m, r);
  }
  std::span<const eodbench::SignalInfo> Signals() const override { return pid_->Signals(); }
  void ReadSignals(std::span<double> out) const noexcept override { pid_->ReadSignals(out); }

 private:
  static void Misbehave() noexcept {
#if defined(BAD_PLUGIN_update_throws)
    Fail();
#elif defined(BAD_PLUGIN_update_crashes)
    *nowhere = 1;
#elif defined(BAD_PLUGIN_update_exits)
    std::exit(0);
#elif defined(BAD_PLUGIN_update_hangs)
    while (true) std::this_thread::sleep_for(std::chrono::hours(1));
#endif
  }
  std::unique_ptr<eodbench::Controller> pid_;
};

// PID whose signal table leaves a unit blank, as a plugin's law might: refused by every verb
// that builds it, and by conform's signals check.
class BlankUnitPid final : public eodbench::Controller {
 public:
  explicit BlankUnitPid(std::unique_ptr<eodbench::Controller> pid) : pid_(std::move(pid)) {}
  void Reset(const eodbench::Measurement& m, const eodbench::Reference& r) override {
    pid_->Reset(m, r);
  }
  eodbench::Vec3 Update(const eodbench::Measurement& m,
                        const eodbench::Reference& r) noexcept override {
    return pid_->Update(m, r);
  }
  std::span<const eodbench::SignalInfo> Signals() const override {
    // The PID's own table, with the first unit left blank.
    static const std::vector<eodbench::SignalInfo> kSignals = [this] {
      const std::span<const eodbench::SignalInfo> pid = pid_->Signals();
      std::vector<eodbench::SignalInfo> signals(pid.begin(), pid.end());
      signals.front().unit = "";
      return signals;
    }();
    return kSignals;
  }
  void ReadSignals(std::span<double> out) const noexcept override { pid_->ReadSignals(out); }

 private:
  std::unique_ptr<eodbench::Controller> pid_;
};

// The PID law under another name, built as MisbehavingPid.
[[maybe_unused]] eodbench::ControlLaw Misbehaving(const char* name) {
  eodbench::ControlLaw law = eodbench::MakeControlLaw<eodbench::PidController>("misbehaving pid");
  law.name = name;
  auto make = law.make;
  law.make = [make](const eodbench::ParameterList& list, const eodbench::ControllerContext& c) {
    return std::unique_ptr<eodbench::Controller>(std::make_unique<MisbehavingPid>(make(list, c)));
  };
  return law;
}

[[maybe_unused]] void Register(eodbench::PluginRegistry& registry) {
#if defined(BAD_PLUGIN_throws)
  (void)registry;
  throw std::runtime_error("the plugin's own registration failed");
#elif defined(BAD_PLUGIN_duplicate)
  registry.Add({eodbench::MakeControlLaw<eodbench::PidController>("a second pid"), {}});
#elif defined(BAD_PLUGIN_empty)
  (void)registry;
#elif defined(BAD_PLUGIN_path_name)
  // A law name that would walk out of an output folder once it is part of a file name.
  eodbench::ControlLaw law = eodbench::MakeControlLaw<eodbench::PidController>("renamed pid");
  law.name = "a/../../../../x";
  registry.Add({law, {}});
#elif defined(BAD_PLUGIN_line_break_name)
  // A law name that would break the tables' lines and a CSV's rows.
  eodbench::ControlLaw law = eodbench::MakeControlLaw<eodbench::PidController>("renamed pid");
  law.name = "pid\ncopy";
  registry.Add({law, {}});
#elif defined(BAD_PLUGIN_bad_start)
  // What a box written without its start used to become: a search from 0, outside the box.
  eodbench::ControlLaw law = eodbench::MakeControlLaw<eodbench::PidController>("renamed pid");
  law.name = "pid_copy";
  registry.Add({law, {{"kp", 10.0, 3000.0, true, 0.0}}});
#elif defined(BAD_PLUGIN_blank_unit)
  eodbench::ControlLaw law = eodbench::MakeControlLaw<eodbench::PidController>("pid, a unit blank");
  law.name = "blank_unit";
  auto make = law.make;
  law.make = [make](const eodbench::ParameterList& list, const eodbench::ControllerContext& c) {
    return std::unique_ptr<eodbench::Controller>(std::make_unique<BlankUnitPid>(make(list, c)));
  };
  registry.Add({law, {}});
#elif defined(BAD_PLUGIN_update_throws)
  registry.Add({Misbehaving("bad_throw"), {}});
#elif defined(BAD_PLUGIN_update_crashes)
  registry.Add({Misbehaving("bad_crash"), {}});
#elif defined(BAD_PLUGIN_update_exits)
  registry.Add({Misbehaving("bad_exit"), {}});
#elif defined(BAD_PLUGIN_update_hangs)
  registry.Add({Misbehaving("bad_hang"), {}});
#else
  eodbench::ControlLaw law = eodbench::MakeControlLaw<eodbench::PidController>("renamed pid");
  law.name = "pid_copy";
  registry.Add({law, {}});
#endif
}

}  // namespace

#if defined(BAD_PLUGIN_abi)
extern "C" __attribute__((visibility("default"))) const EodbenchPlugin* eodbench_plugin_v1() {
  static const EodbenchPlugin record = {99,  // no eodbench loads ABI 99
                                        sizeof(eodbench::LawEntry),
                                        sizeof(eodbench::PluginRegistry), "abi", Register};
  return &record;
}
#elif defined(BAD_PLUGIN_missing_symbol)
extern "C" __attribute__((visibility("default"))) int not_an_eodbench_plugin() { return 0; }
#else
EODBENCH_PLUGIN("bad", Register)
#endif
