#ifndef EODBENCH_CONTROLLERS_COMMON_PARAMETERS_H_
#define EODBENCH_CONTROLLERS_COMMON_PARAMETERS_H_

#include <initializer_list>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "controllers/common/types.h"

namespace eodbench {

// Controller parameters, in two forms.
//
// Inside a control law they are one plain aggregate with defaults and units, e.g.
//
//   struct PidParameters {
//     Vec3 kp = Vec3::Constant(400.0);  // V/rad
//     ...
//   };
//
// and the law reads its members directly. At the boundaries (scenario files, --params, the
// reports, the tuner, plugins) they travel as a ParameterList: name, unit, range and values,
// in the order of the law's ParameterTable. The table is the one description of each member
// ({name, unit, description, range, &member}); it generates the list, reads it back, and
// validates, so no law looks anything up by name.

// One parameter as it crosses a boundary. A scalar has one value; a per-joint parameter has
// one value (all joints alike) or kJoints values (q1, q2, q3).
struct Parameter {
  std::string name;         // JSON key, snake_case
  std::string unit;         // e.g. "V/rad"
  std::string description;  // one line
  double min = 0.0;         // inclusive allowed range
  double max = 0.0;
  bool per_joint = false;
  std::vector<double> value;
};

using ParameterList = std::vector<Parameter>;

// Thrown for a parameter outside its range or of the wrong shape. what() names the law, the
// parameter (with the joint index when there are three values), the value and the range:
//   "pid: kp[2] = -1 is outside [0, 10000] (V/rad)"
class ParameterError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// The parameter called `name` in `list`, or nullptr. For callers at a boundary (the tuner, the
// JSON reader); control laws use their typed aggregate instead.
const Parameter* FindParameter(const ParameterList& list, std::string_view name);
Parameter* FindParameter(ParameterList& list, std::string_view name);

namespace parameters_internal {
// The checks behind ParameterTable, kept out of line. Each throws ParameterError.
void CheckRange(std::string_view law, std::string_view name, int index, double value, double min,
                double max, std::string_view unit);
[[noreturn]] void FailShape(std::string_view law, std::string_view name, size_t size,
                            bool per_joint);
[[noreturn]] void FailUnknown(std::string_view law, std::string_view name);
[[noreturn]] void FailMissing(std::string_view law, std::string_view name);
}  // namespace parameters_internal

// The description of one member of a law's parameter aggregate P.
template <typename P>
struct ParameterField {
  const char* name;         // JSON key, snake_case
  const char* unit;         // e.g. "V/rad"
  const char* description;  // one line
  double min;               // inclusive allowed range
  double max;
  std::variant<double P::*, Vec3 P::*> member;  // scalar, or one value per joint
};

// Every parameter of a law, in report order. Built once (a function-local static) and read
// only; nothing here is on a real-time path.
template <typename P>
class ParameterTable {
 public:
  ParameterTable(std::string law, std::initializer_list<ParameterField<P>> fields)
      : law_(std::move(law)), fields_(fields) {}

  const std::string& law() const { return law_; }
  const std::vector<ParameterField<P>>& fields() const { return fields_; }

  // Throws ParameterError for the first value outside its field's range (or not finite).
  void Validate(const P& p) const {
    for (const ParameterField<P>& f : fields_) {
      if (const auto* scalar = std::get_if<double P::*>(&f.member)) {
        parameters_internal::CheckRange(law_, f.name, -1, p.*(*scalar), f.min, f.max, f.unit);
      } else {
        const Vec3& v = p.*std::get<Vec3 P::*>(f.member);
        const bool same = v.isConstant(v[0]);
        for (int i = 0; i < (same ? 1 : kJoints); ++i) {
          parameters_internal::CheckRange(law_, f.name, same ? -1 : i, v[i], f.min, f.max, f.unit);
        }
      }
    }
  }

  // `p` as a list. A per-joint value with three equal entries is written as one value.
  ParameterList ToList(const P& p) const {
    ParameterList list;
    list.reserve(fields_.size());
    for (const ParameterField<P>& f : fields_) {
      Parameter out{f.name, f.unit, f.description, f.min, f.max, false, {}};
      if (const auto* scalar = std::get_if<double P::*>(&f.member)) {
        out.value = {p.*(*scalar)};
      } else {
        const Vec3& v = p.*std::get<Vec3 P::*>(f.member);
        out.per_joint = true;
        out.value =
            v.isConstant(v[0]) ? std::vector<double>{v[0]} : std::vector<double>{v[0], v[1], v[2]};
      }
      list.push_back(std::move(out));
    }
    return list;
  }

  // The aggregate that `list` describes, validated. Every field must be present exactly once;
  // a scalar needs one value, a per-joint parameter one or kJoints. Throws ParameterError.
  P FromList(const ParameterList& list) const {
    for (const Parameter& given : list) {
      if (Field(given.name) == nullptr) parameters_internal::FailUnknown(law_, given.name);
    }
    P p{};
    for (const ParameterField<P>& f : fields_) {
      const Parameter* given = FindParameter(list, f.name);
      if (given == nullptr) parameters_internal::FailMissing(law_, f.name);
      const std::vector<double>& v = given->value;
      if (auto* scalar = std::get_if<double P::*>(&f.member)) {
        if (v.size() != 1) parameters_internal::FailShape(law_, f.name, v.size(), false);
        p.*(*scalar) = v[0];
      } else {
        Vec3& out = p.*std::get<Vec3 P::*>(f.member);
        if (v.size() == 1) {
          out = Vec3::Constant(v[0]);
        } else if (v.size() == static_cast<size_t>(kJoints)) {
          out = Vec3(v[0], v[1], v[2]);
        } else {
          parameters_internal::FailShape(law_, f.name, v.size(), true);
        }
      }
    }
    Validate(p);
    return p;
  }

 private:
  const ParameterField<P>* Field(std::string_view name) const {
    for (const ParameterField<P>& f : fields_) {
      if (name == f.name) return &f;
    }
    return nullptr;
  }

  std::string law_;
  std::vector<ParameterField<P>> fields_;
};

}  // namespace eodbench

#endif  // EODBENCH_CONTROLLERS_COMMON_PARAMETERS_H_
