#include "controllers/conformance/conformance.h"

#include <poll.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <functional>
#include <limits>
#include <new>
#include <regex>
#include <set>
#include <stdexcept>

#include "controllers/common/number_text.h"
#include "controllers/conformance/nominal_plant.h"

namespace eodbench {
namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

// A check returns an empty string when it passes, else why it failed.
using Check = std::function<std::string(const ControlLaw&, const ControllerContext&)>;

struct Sample {
  Measurement measurement;
  Reference reference;
};

// Random but plausible inputs around the exp2 pose.
std::vector<Sample> RandomSamples(std::uint64_t seed, int count, double period) {
  SplitMix random(seed);
  const Vec3 pose = Vec3(90, 120, 90) * kDegree;
  std::vector<Sample> samples(count);
  for (int k = 0; k < count; ++k) {
    Sample& s = samples[k];
    s.measurement.t = k * period;
    s.measurement.q = pose + random.Uniform3(-0.5, 0.5);
    s.measurement.qdot = random.Uniform3(-0.5, 0.5);
    s.measurement.u_applied = random.Uniform3(-12, 12);
    s.reference.q = pose + random.Uniform3(-0.5, 0.5);
    s.reference.qdot = random.Uniform3(-0.3, 0.3);
    s.reference.qddot = random.Uniform3(-2, 2);
  }
  return samples;
}

Vec3 Limits(const ControllerContext& context) {
  Vec3 limit;
  for (int i = 0; i < kJoints; ++i) limit[i] = context.model->parameters().motors[i].voltage_limit;
  return limit;
}

std::unique_ptr<Controller> Make(const ControlLaw& law, const ControllerContext& context) {
  return law.make(law.defaults(), context);
}

std::string InRange(const Vec3& u, const Vec3& limit, double t) {
  if (!u.allFinite()) return "non-finite volts at t = " + NumberText(t) + " s";
  for (int i = 0; i < kJoints; ++i) {
    if (std::abs(u[i]) > limit[i]) {
      return "u" + std::to_string(i + 1) + " = " + NumberText(u[i]) + " V is beyond the " +
             NumberText(limit[i]) + " V limit at t = " + NumberText(t) + " s";
    }
  }
  return "";
}

std::string Defaults(const ControlLaw& law, const ControllerContext& context) {
  const ParameterList defaults = law.defaults();
  if (law.summary.empty()) return "the law has no summary";
  std::set<std::string> names;
  const std::regex snake("[a-z][a-z0-9_]*");
  for (const Parameter& p : defaults) {
    if (!std::regex_match(p.name, snake))
      return "parameter name '" + p.name + "' is not snake_case";
    if (!names.insert(p.name).second) return "parameter " + p.name + " appears twice";
    if (p.unit.empty()) return "parameter " + p.name + " has no unit";
    if (p.description.empty()) return "parameter " + p.name + " has no description";
    if (!(p.min <= p.max)) return "parameter " + p.name + " has min > max";
  }
  if (Make(law, context) == nullptr) return "make() returned no controller for the defaults";
  const ParameterList reversed(defaults.rbegin(), defaults.rend());
  law.make(reversed, context);  // order does not matter
  ParameterList unknown = defaults;
  unknown.push_back({"no_such_parameter", "-", "", 0.0, 1.0, false, {0.5}});
  try {
    law.make(unknown, context);
    return "accepted an unknown parameter 'no_such_parameter'";
  } catch (const std::invalid_argument&) {
  }
  if (!defaults.empty()) {
    const ParameterList missing(defaults.begin() + 1, defaults.end());
    try {
      law.make(missing, context);
      return "accepted a list without '" + defaults.front().name + "'";
    } catch (const std::invalid_argument&) {
    }
  }
  return "";
}

std::string Ranges(const ControlLaw& law, const ControllerContext& context) {
  const ParameterList defaults = law.defaults();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < defaults.size(); ++k) {
    const Parameter& original = defaults[k];
    std::vector<std::vector<double>> bad;
    for (size_t j = 0; j < original.value.size(); ++j) {
      for (double v : {nan, original.max + std::abs(original.max) + 1.0,
                       original.min - std::abs(original.min) - 1.0, inf}) {
        std::vector<double> values = original.value;
        values[j] = v;
        bad.push_back(values);
      }
    }
    bad.push_back({original.value[0], original.value[0]});  // neither 1 nor 3 values
    for (const std::vector<double>& v : bad) {
      ParameterList parameters = defaults;
      parameters[k].value = v;
      try {
        law.make(parameters, context);
        return "accepted " + original.name + " = " + NumberText(v[0]) +
               (v.size() > 1 ? ", ... (" + std::to_string(v.size()) + " values)" : "");
      } catch (const std::invalid_argument& e) {
        if (std::string(e.what()).find(original.name) == std::string::npos) {
          return "the message for a bad " + original.name + " does not name it: " + e.what();
        }
      }
    }
  }
  return "";
}

std::string Context(const ControlLaw& law, const ControllerContext& context) {
  ControllerContext none = context;
  none.model = nullptr;
  try {
    law.make(law.defaults(), none);
  } catch (const std::invalid_argument&) {
    return "";
  }
  return "accepted a context without a nominal model";
}

std::string Clamping(const ControlLaw& law, const ControllerContext& context) {
  const std::vector<Sample> samples = RandomSamples(7, 500, context.control_period);
  auto controller = Make(law, context);
  controller->Reset(samples[0].measurement, samples[0].reference);
  std::vector<double> signals(controller->Signals().size());
  const Vec3 limit = Limits(context);
  for (const Sample& s : samples) {
    const Vec3 u = controller->Update(s.measurement, s.reference);
    if (std::string why = InRange(u, limit, s.measurement.t); !why.empty()) return why;
    controller->ReadSignals(signals);
    for (double x : signals) {
      if (!std::isfinite(x)) return "a non-finite signal at t = " + NumberText(s.measurement.t);
    }
  }
  return "";
}

std::string ClosedLoop(const ControlLaw& law, const ControllerContext& context) {
  // An exp1-like sinusoid, faster, from rest at an offset pose.
  auto controller = Make(law, context);
  const Vec3 q0 = Vec3(85, 150, 85) * kDegree;
  NominalPlant plant(*context.model, q0);
  auto reference_at = [](double t) {
    Reference r;
    const Vec3 centre = Vec3(100, 130, 100) * kDegree;
    const Vec3 amplitude = Vec3(20, 15, 25) * kDegree;
    const double w = 2.0;
    r.q = centre + amplitude * std::sin(w * t);
    r.qdot = amplitude * (w * std::cos(w * t));
    r.qddot = amplitude * (-w * w * std::sin(w * t));
    return r;
  };
  const Vec3 limit = Limits(context);
  Measurement m;
  m.q = q0;
  controller->Reset(m, reference_at(0));
  const int substeps = 10;
  const double dt = context.control_period / substeps;
  for (int k = 0; k < 300; ++k) {
    m.t = k * context.control_period;
    m.q = plant.q();
    m.qdot = plant.qdot();
    const Vec3 u = controller->Update(m, reference_at(m.t));
    if (std::string why = InRange(u, limit, m.t); !why.empty()) return why;
    m.u_applied = u.cwiseMax(-limit).cwiseMin(limit);
    for (int j = 0; j < substeps; ++j) plant.Step(m.u_applied, dt);
    if (!plant.q().allFinite())
      return "the nominal plant left the finite numbers at t = " + NumberText(m.t);
  }
  return "";
}

std::string NonFinite(const ControlLaw& law, const ControllerContext& context) {
  auto controller = Make(law, context);
  const std::vector<Sample> samples = RandomSamples(11, 3, context.control_period);
  controller->Reset(samples[0].measurement, samples[0].reference);
  Sample bad = samples[1];
  bad.measurement.q[1] = std::numeric_limits<double>::quiet_NaN();
  bad.reference.qddot[2] = std::numeric_limits<double>::infinity();
  const Vec3 limit = Limits(context);
  if (std::string why = InRange(controller->Update(bad.measurement, bad.reference), limit, 0.01);
      !why.empty()) {
    return "on a NaN input: " + why;
  }
  if (std::string why =
          InRange(controller->Update(samples[2].measurement, samples[2].reference), limit, 0.02);
      !why.empty()) {
    return "after a NaN input: " + why;
  }
  std::vector<double> signals(controller->Signals().size());
  controller->ReadSignals(signals);
  for (double x : signals) {
    if (!std::isfinite(x)) return "a NaN input poisoned a signal";
  }
  return "";
}

std::string Determinism(const ControlLaw& law, const ControllerContext& context) {
  const std::vector<Sample> samples = RandomSamples(3, 300, context.control_period);
  auto a = Make(law, context);
  auto b = Make(law, context);
  a->Reset(samples[0].measurement, samples[0].reference);
  b->Reset(samples[0].measurement, samples[0].reference);
  std::vector<double> sa(a->Signals().size()), sb(b->Signals().size());
  for (const Sample& s : samples) {
    const Vec3 ua = a->Update(s.measurement, s.reference);
    const Vec3 ub = b->Update(s.measurement, s.reference);
    if (std::memcmp(ua.data(), ub.data(), sizeof(double) * kJoints) != 0) {
      return "two instances gave different volts at t = " + NumberText(s.measurement.t);
    }
    a->ReadSignals(sa);
    b->ReadSignals(sb);
    if (sa.size() != sb.size() ||
        std::memcmp(sa.data(), sb.data(), sizeof(double) * sa.size()) != 0) {
      return "two instances gave different signals at t = " + NumberText(s.measurement.t);
    }
  }
  return "";
}

std::string Reset(const ControlLaw& law, const ControllerContext& context) {
  const std::vector<Sample> samples = RandomSamples(5, 200, context.control_period);
  auto fresh = Make(law, context);
  auto used = Make(law, context);
  used->Reset(samples[100].measurement, samples[100].reference);
  for (int k = 100; k < 200; ++k) used->Update(samples[k].measurement, samples[k].reference);
  fresh->Reset(samples[0].measurement, samples[0].reference);
  used->Reset(samples[0].measurement, samples[0].reference);
  for (int k = 0; k < 100; ++k) {
    const Vec3 uf = fresh->Update(samples[k].measurement, samples[k].reference);
    const Vec3 uu = used->Update(samples[k].measurement, samples[k].reference);
    if (std::memcmp(uf.data(), uu.data(), sizeof(double) * kJoints) != 0) {
      return "after Reset() a used instance differs from a fresh one at sample " +
             std::to_string(k);
    }
  }
  return "";
}

std::string Allocation(const ControlLaw& law, const ControllerContext& context) {
  // The counter must see what it looks for.
  const long long probe = HeapAllocations();
  delete new std::vector<double>(100);
  if (HeapAllocations() - probe < 1) return "the allocation counter is not linked in";
  const std::vector<Sample> samples = RandomSamples(9, 200, context.control_period);
  auto controller = Make(law, context);
  controller->Reset(samples[0].measurement, samples[0].reference);
  std::vector<double> signals(controller->Signals().size());
  controller->ReadSignals(signals);  // a first call may build a static name table
  Vec3 sum = Vec3::Zero();
  const long long before = HeapAllocations();
  for (const Sample& s : samples) {
    sum += controller->Update(s.measurement, s.reference);
    controller->ReadSignals(signals);
  }
  const long long allocations = HeapAllocations() - before;
  if (allocations != 0) {
    return std::to_string(allocations) + " heap allocations in 200 Update() + ReadSignals() calls";
  }
  return sum.allFinite() ? "" : "non-finite volts";
}

std::string Signals(const ControlLaw& law, const ControllerContext& context) {
  auto controller = Make(law, context);
  const std::span<const SignalInfo> signals = controller->Signals();
  if (const std::string problem = SignalTableProblem(signals); !problem.empty()) return problem;
  const std::vector<double> sentinel(signals.size() + 1, -12345.0);
  std::vector<double> out = sentinel;
  const std::vector<Sample> samples = RandomSamples(1, 5, context.control_period);
  controller->Reset(samples[0].measurement, samples[0].reference);
  for (const Sample& s : samples) controller->Update(s.measurement, s.reference);
  controller->ReadSignals(std::span<double>(out.data(), signals.size()));
  for (size_t k = 0; k < signals.size(); ++k) {
    if (out[k] == -12345.0) return "signal " + signals[k].name + " was not written";
  }
  if (out.back() != -12345.0) return "ReadSignals() wrote past the end";
  if (controller->Signals().size() != signals.size() ||
      controller->Signals().data() != signals.data()) {
    return "Signals() changed after running";
  }
  return "";
}

// --- throwing and overrun: a law that throws in its noexcept Update (std::terminate), crashes,
// exits or never returns would take the checking process with it, so these two run the law in a
// forked child, with a time limit, and read its verdict from a pipe.

// Whether the last child ran to its end (returned a verdict); the checks after a child that did
// not would call the same Update in this process, and are not run.
bool child_returned = true;
// Where the child is, in memory shared with the parent: for the child's terminate handler, and
// for the parent when the child crashed or exited. `where` points to a string literal, at the same
// address in both processes.
struct ChildPlace {
  volatile double t = 0.0;
  const char* volatile where = "";
};
ChildPlace& Place() {
  static ChildPlace* place = [] {
    void* memory = ::mmap(nullptr, sizeof(ChildPlace), PROT_READ | PROT_WRITE,
                          MAP_SHARED | MAP_ANONYMOUS, -1, 0);
    return memory == MAP_FAILED ? new ChildPlace : new (memory) ChildPlace;
  }();
  return *place;
}
int child_out = -1;

void At(const char* where, double t) {
  Place().where = where;
  Place().t = t;
}

// "in Update at t = 0.5 s", or "while its controller was built".
std::string PlaceText() {
  const std::string where = Place().where;
  if (where.rfind("in ", 0) != 0) return where;
  return where + " at t = " + NumberText(Place().t) + " s";
}

std::string CurrentExceptionText() {
  try {
    if (const std::exception_ptr e = std::current_exception()) std::rethrow_exception(e);
  } catch (const std::exception& e) {
    return e.what();
  } catch (...) {
    return "something that is not a std::exception";
  }
  return "no exception (std::terminate was called)";
}

[[noreturn]] void ChildTerminate() {
  const std::string text = "threw " + PlaceText() + ": " + CurrentExceptionText();
  [[maybe_unused]] const ssize_t n = ::write(child_out, text.data(), text.size());
  ::_exit(3);
}

// Runs `body` (empty string: pass, else why it failed) in a forked child that gets `limit` s.
std::string InChild(const std::function<std::string()>& body, double limit) {
  child_returned = false;
  int pipe_fds[2];
  if (::pipe(pipe_fds) != 0) return "cannot make a pipe to a child process";
  std::fflush(nullptr);
  At("while its controller was built", 0.0);  // before the fork: the child alone writes it after
  const pid_t pid = ::fork();
  if (pid < 0) return "cannot fork a child process";
  if (pid == 0) {
    ::close(pipe_fds[0]);
    child_out = pipe_fds[1];
    std::set_terminate(ChildTerminate);
    std::string verdict;
    try {
      verdict = "ok:" + body();
    } catch (const std::exception& e) {
      verdict = "threw " + PlaceText() + ": " + e.what();
    }
    [[maybe_unused]] const ssize_t n = ::write(child_out, verdict.data(), verdict.size());
    ::_exit(0);
  }
  ::close(pipe_fds[1]);
  std::string text;
  const auto start = std::chrono::steady_clock::now();
  bool killed = false;
  char buffer[512];
  while (true) {
    const double left =
        limit - std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (left <= 0) {
      ::kill(pid, SIGKILL);
      killed = true;
      break;
    }
    pollfd fd{pipe_fds[0], POLLIN, 0};
    const int ready = ::poll(&fd, 1, static_cast<int>(std::ceil(left * 1000.0)));
    if (ready <= 0) continue;
    const ssize_t n = ::read(pipe_fds[0], buffer, sizeof buffer);
    if (n <= 0) break;  // the child ended
    text.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(pipe_fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (killed)
    return "the law did not return within " + NumberText(limit) + " s (" + PlaceText() + ")";
  if (text.rfind("ok:", 0) == 0 && WIFEXITED(status) && WEXITSTATUS(status) == 0) {
    child_returned = true;
    return text.substr(3);
  }
  if (!text.empty()) return text;
  if (WIFSIGNALED(status)) {
    return "the law crashed (signal " + std::to_string(WTERMSIG(status)) + ") " + PlaceText();
  }
  return "the law ended its process (exit status " + std::to_string(WEXITSTATUS(status)) + ") " +
         PlaceText();
}

// Feeds a fresh instance `samples` in order (from Reset), noting where it is for the handler.
void Feed(Controller& controller, const std::vector<Sample>& samples) {
  At("in Reset", samples[0].measurement.t);
  controller.Reset(samples[0].measurement, samples[0].reference);
  for (const Sample& s : samples) {
    At("in Update", s.measurement.t);
    controller.Update(s.measurement, s.reference);
  }
}

// Samples the throwing check feeds: 1000 plausible inputs, 10 s at the default 0.01 s period.
constexpr int kThrowingSamples = 1000;

// The time limit of a child that calls Update `calls` times: far more than a law within its
// period needs, even on a loaded machine or under a sanitizer.
double ChildLimit(int calls, const ControllerContext& context) {
  return 1.0 + 2.0 * calls * context.control_period;
}

std::string Throwing(const ControlLaw& law, const ControllerContext& context) {
  return InChild(
      [&]() -> std::string {
        auto controller = Make(law, context);
        Feed(*controller, RandomSamples(13, kThrowingSamples, context.control_period));
        return "";
      },
      ChildLimit(kThrowingSamples, context));
}

// The overrun check: the median of kTimedCalls Update calls (after kWarmUpCalls untimed) must be
// at most kOverrunShare of the control period. The median, so that a call the machine preempted
// does not fail a law; half the period, so that the sensors, the motor driver and the loop keep
// the other half.
constexpr int kWarmUpCalls = 20;
constexpr int kTimedCalls = 101;
constexpr double kOverrunShare = 0.5;

double MonotonicSeconds() {
  timespec now{};
  ::clock_gettime(CLOCK_MONOTONIC, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

std::string Overrun(const ControlLaw& law, const ControllerContext& context) {
  const int calls = kWarmUpCalls + kTimedCalls;
  return InChild(
      [&]() -> std::string {
        auto controller = Make(law, context);
        const std::vector<Sample> samples = RandomSamples(17, calls, context.control_period);
        At("in Reset", 0.0);
        controller->Reset(samples[0].measurement, samples[0].reference);
        std::vector<double> seconds;
        for (int k = 0; k < calls; ++k) {
          At("in Update", samples[k].measurement.t);
          const double before = MonotonicSeconds();
          controller->Update(samples[k].measurement, samples[k].reference);
          if (k >= kWarmUpCalls) seconds.push_back(MonotonicSeconds() - before);
        }
        std::nth_element(seconds.begin(), seconds.begin() + kTimedCalls / 2, seconds.end());
        const double median = seconds[kTimedCalls / 2];
        if (median <= kOverrunShare * context.control_period) return "";
        return "the median Update takes " + NumberText(median) + " s, more than half the " +
               NumberText(context.control_period) + " s control period";
      },
      ChildLimit(calls, context));
}

const std::vector<std::pair<std::string, Check>>& Checks() {
  static const std::vector<std::pair<std::string, Check>> kChecks = {
      {"defaults", Defaults},       {"ranges", Ranges},
      {"context", Context},         {"throwing", Throwing},
      {"overrun", Overrun},         {"clamping", Clamping},
      {"closed-loop", ClosedLoop},  {"non-finite", NonFinite},
      {"determinism", Determinism}, {"reset", Reset},
      {"allocation", Allocation},   {"signals", Signals},
  };
  return kChecks;
}

}  // namespace

const std::vector<std::string>& ConformanceChecks() {
  static const std::vector<std::string> kNames = [] {
    std::vector<std::string> names;
    for (const auto& [name, check] : Checks()) names.push_back(name);
    return names;
  }();
  return kNames;
}

std::vector<ConformanceResult> CheckConformance(const ControlLaw& law,
                                                const ControllerContext& context) {
  std::vector<ConformanceResult> results;
  std::string blocked;  // why the checks after a child that did not return are not run
  for (const auto& [name, check] : Checks()) {
    ConformanceResult r{name, false, ""};
    if (!blocked.empty()) {
      r.detail = blocked;
      results.push_back(std::move(r));
      continue;
    }
    child_returned = true;
    try {
      r.detail = check(law, context);
      r.passed = r.detail.empty();
    } catch (const std::exception& e) {
      r.detail = std::string("threw: ") + e.what();
    } catch (...) {
      r.detail = "threw something that is not a std::exception";
    }
    if (!child_returned) blocked = "not run: Update does not return normally (see " + name + ")";
    results.push_back(std::move(r));
  }
  return results;
}

}  // namespace eodbench
