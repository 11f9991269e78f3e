#pragma once
/// Typed reading of a schema-checked study document with documented defaults.
/// Every value read (given or defaulted) is written into `resolved()`, the fully resolved
/// study that each report embeds; every rule broken is collected as a ConfigIssue (all of
/// them, not just the first) and thrown together by ThrowIfIssues().
#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/eigen_types.h"
#include "core/error.h"
#include "scenario/case_parameters.h"

namespace tumbledock::study {

/// Closed/open bounds on a number; unset bounds are not checked.
struct Bounds {
  std::optional<double> min;            ///< value ≥ min
  std::optional<double> exclusive_min;  ///< value > exclusive_min
  std::optional<double> max;            ///< value ≤ max
  static Bounds Positive() { return Bounds{std::nullopt, 0.0, std::nullopt}; }
  static Bounds NonNegative() { return Bounds{0.0, std::nullopt, std::nullopt}; }
  static Bounds Closed(double lo, double hi) { return Bounds{lo, std::nullopt, hi}; }
};

/// The bounds a case parameter's values must respect (scenario/case_parameters.h).
inline Bounds BoundsOf(const scenario::ParameterRange& range) {
  return Bounds{range.min, range.exclusive_min, range.max};
}

/// 2^53: the integers every JSON reader (a double) holds exactly; the default bounds of an integer.
inline constexpr double kMaxExactInteger = 9007199254740992.0;

class StudyReader {
 public:
  StudyReader(std::string file, const nlohmann::json& document);

  bool Has(const std::string& pointer) const;
  double Number(const std::string& pointer, double fallback, const Bounds& bounds = {});
  /// A number without a default: its absence is an issue.
  double RequiredNumber(const std::string& pointer, const Bounds& bounds = {});
  std::optional<double> OptionalNumber(const std::string& pointer, const Bounds& bounds = {});
  /// An integer (a JSON integer literal: 10.0 and 1e3 are not). Range-checked as given, before
  /// any cast; without a bound it must lie within ±kMaxExactInteger.
  long Integer(const std::string& pointer, long fallback, const Bounds& bounds = {});
  /// An integer that must also fit in an int (the bounds are narrowed to int's range).
  int SmallInteger(const std::string& pointer, int fallback, const Bounds& bounds = {});
  bool Boolean(const std::string& pointer, bool fallback);
  std::string String(const std::string& pointer, const std::string& fallback);
  /// One of `allowed`.
  std::string Choice(const std::string& pointer, const std::string& fallback,
                     const std::vector<std::string>& allowed);
  Vector3d Vector3(const std::string& pointer, const Vector3d& fallback);
  /// A unit quaternion [q1, q2, q3, q4] (scalar last); |q| must be 1 within 1e-6.
  Vector4d UnitQuaternion(const std::string& pointer, const Vector4d& fallback);
  /// A symmetric positive-definite inertia: [Ixx, Iyy, Izz] or a 3×3 matrix [kg·m²]. With
  /// `principal`, only the diagonal form is accepted. Also checks the triangle inequality
  /// (a real body has I_i + I_j ≥ I_k).
  Matrix3d Inertia(const std::string& pointer, const Matrix3d& fallback, bool principal);

  void AddIssue(const std::string& pointer, const std::string& message);
  /// Something legal that the user should know of (printed by validate and run, not fatal).
  void AddWarning(const std::string& pointer, const std::string& message);
  /// "file: pointer: message" of each warning, in the order added.
  const std::vector<std::string>& warnings() const { return warnings_; }
  bool HasIssues() const { return !issues_.empty(); }
  void ThrowIfIssues() const;

  const std::string& file() const { return file_; }
  const nlohmann::json& document() const { return document_; }
  nlohmann::json& resolved() { return resolved_; }

 private:
  const nlohmann::json* Find(const std::string& pointer) const;
  void Record(const std::string& pointer, const nlohmann::json& value);
  bool CheckBounds(const std::string& pointer, double value, const Bounds& bounds);
  bool CheckIntegerBounds(const std::string& pointer, const nlohmann::json& node,
                          const Bounds& bounds);

  std::string file_;
  const nlohmann::json& document_;
  nlohmann::json resolved_ = nlohmann::json::object();
  std::vector<ConfigIssue> issues_;
  std::vector<std::string> warnings_;
};

/// A number for a message: 12 significant digits, integers below 10^17 exactly.
std::string ShowNumber(double value);
/// A count for a message: every digit below 10^18 (so a limit is quoted exactly), else 1.2e+20.
std::string ShowCount(double count);

/// A study name of an enumeration value.
template <class E>
struct EnumName {
  E value;
  const char* name;
};

/// The value named at `pointer`, one of `names`; absent, `fallback` (recorded by its name).
template <class E, std::size_t N>
E ReadEnum(StudyReader& reader, const std::string& pointer, E fallback,
           const EnumName<E> (&names)[N]) {
  std::vector<std::string> allowed;
  std::string fallback_name;
  for (const EnumName<E>& n : names) {
    allowed.push_back(n.name);
    if (n.value == fallback) fallback_name = n.name;
  }
  const std::string given = reader.Choice(pointer, fallback_name, allowed);
  for (const EnumName<E>& n : names) {
    if (given == n.name) return n.value;
  }
  return fallback;
}

}  // namespace tumbledock::study
