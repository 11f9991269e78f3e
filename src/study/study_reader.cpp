#include "study/study_reader.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>
#include <sstream>

namespace tumbledock::study {
namespace {

using nlohmann::json;

std::string Show(double value) {
  std::ostringstream out;
  // 17 significant digits: integers below 2^53 (the integer limits) print exactly.
  out.precision(std::abs(value) < 1e17 && value == std::floor(value) ? 17 : 12);
  out << value;
  return out.str();
}

json ToJson(const Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

}  // namespace

std::string ShowNumber(double value) { return Show(value); }

std::string ShowCount(double count) {
  if (std::abs(count) < 1e18) return std::to_string(std::llround(count));
  std::ostringstream out;
  out.precision(3);
  out << count;
  return out.str();
}

StudyReader::StudyReader(std::string file, const json& document)
    : file_(std::move(file)), document_(document) {}

const json* StudyReader::Find(const std::string& pointer) const {
  const json::json_pointer p(pointer);
  if (!document_.contains(p)) return nullptr;
  return &document_.at(p);
}

bool StudyReader::Has(const std::string& pointer) const { return Find(pointer) != nullptr; }

void StudyReader::Record(const std::string& pointer, const json& value) {
  resolved_[json::json_pointer(pointer)] = value;
}

void StudyReader::AddIssue(const std::string& pointer, const std::string& message) {
  issues_.push_back(ConfigIssue{file_, pointer, message});
}

void StudyReader::AddWarning(const std::string& pointer, const std::string& message) {
  warnings_.push_back(file_ + ": " + pointer + ": " + message);
}

void StudyReader::ThrowIfIssues() const {
  if (!issues_.empty()) throw ConfigError(issues_);
}

bool StudyReader::CheckBounds(const std::string& pointer, double value, const Bounds& b) {
  if (!std::isfinite(value)) {
    AddIssue(pointer, "expected a finite number, got " + Show(value));
    return false;
  }
  if (b.min && value < *b.min) {
    AddIssue(pointer, "expected a number ≥ " + Show(*b.min) + ", got " + Show(value));
    return false;
  }
  if (b.exclusive_min && value <= *b.exclusive_min) {
    AddIssue(pointer, "expected a number > " + Show(*b.exclusive_min) + ", got " + Show(value));
    return false;
  }
  if (b.max && value > *b.max) {
    AddIssue(pointer, "expected a number ≤ " + Show(*b.max) + ", got " + Show(value));
    return false;
  }
  return true;
}

std::optional<double> StudyReader::OptionalNumber(const std::string& pointer, const Bounds& b) {
  const json* node = Find(pointer);
  if (node == nullptr || node->is_null()) {
    Record(pointer, nullptr);
    return std::nullopt;
  }
  if (!node->is_number()) {
    AddIssue(pointer, "expected a number, got " + std::string(node->type_name()));
    return std::nullopt;
  }
  const double value = node->get<double>();
  if (!CheckBounds(pointer, value, b)) return std::nullopt;
  Record(pointer, value);
  return value;
}

double StudyReader::Number(const std::string& pointer, double fallback, const Bounds& b) {
  if (!Has(pointer)) {
    Record(pointer, fallback);
    return fallback;
  }
  const std::optional<double> value = OptionalNumber(pointer, b);
  if (!value && Find(pointer)->is_null()) AddIssue(pointer, "expected a number, got null");
  return value.value_or(fallback);
}

double StudyReader::RequiredNumber(const std::string& pointer, const Bounds& b) {
  if (!Has(pointer)) {
    AddIssue(pointer, "a number is required here");
    return 0.0;
  }
  return Number(pointer, 0.0, b);
}

bool StudyReader::CheckIntegerBounds(const std::string& pointer, const json& node,
                                     const Bounds& b) {
  // Compared as a double before any cast: a cast first would wrap 4294967298 to 2 (as an int)
  // and 2^64 − 1 to −1 (as a long). Every bound is an integer below 2^53, exact as a double.
  const double value = node.get<double>();
  const double lo = b.exclusive_min ? *b.exclusive_min + 1.0 : b.min.value_or(-kMaxExactInteger);
  const double hi = b.max.value_or(kMaxExactInteger);
  if (value >= lo && value <= hi) return true;
  const bool has_lo = b.min || b.exclusive_min;
  const std::string range = has_lo && (b.max || value > hi)
                                ? "in " + Show(lo) + ".." + Show(hi)
                            : value < lo ? "≥ " + Show(lo)
                                         : "≤ " + Show(hi);
  AddIssue(pointer, "expected an integer " + range + ", got " + node.dump());
  return false;
}

long StudyReader::Integer(const std::string& pointer, long fallback, const Bounds& b) {
  const json* node = Find(pointer);
  if (node == nullptr) {
    Record(pointer, fallback);
    return fallback;
  }
  if (!node->is_number_integer()) {
    AddIssue(pointer, "expected an integer, got " + node->dump());
    return fallback;
  }
  if (!CheckIntegerBounds(pointer, *node, b)) return fallback;
  const long value = node->get<long>();  // within ±2^53 now: exact
  Record(pointer, value);
  return value;
}

int StudyReader::SmallInteger(const std::string& pointer, int fallback, const Bounds& b) {
  Bounds in_int = b;
  constexpr double kIntMax = std::numeric_limits<int>::max();
  if (!in_int.max || *in_int.max > kIntMax) in_int.max = kIntMax;
  if (!in_int.exclusive_min && (!in_int.min || *in_int.min < -kIntMax)) in_int.min = -kIntMax;
  return static_cast<int>(Integer(pointer, fallback, in_int));
}

bool StudyReader::Boolean(const std::string& pointer, bool fallback) {
  const json* node = Find(pointer);
  if (node == nullptr) {
    Record(pointer, fallback);
    return fallback;
  }
  if (!node->is_boolean()) {
    AddIssue(pointer, "expected true or false, got " + node->dump());
    return fallback;
  }
  Record(pointer, node->get<bool>());
  return node->get<bool>();
}

std::string StudyReader::String(const std::string& pointer, const std::string& fallback) {
  const json* node = Find(pointer);
  if (node == nullptr) {
    Record(pointer, fallback);
    return fallback;
  }
  if (!node->is_string()) {
    AddIssue(pointer, "expected a string, got " + node->dump());
    return fallback;
  }
  Record(pointer, node->get<std::string>());
  return node->get<std::string>();
}

std::string StudyReader::Choice(const std::string& pointer, const std::string& fallback,
                                const std::vector<std::string>& allowed) {
  const std::string value = String(pointer, fallback);
  for (const std::string& a : allowed) {
    if (a == value) return value;
  }
  std::string list;
  for (const std::string& a : allowed) list += (list.empty() ? "\"" : ", \"") + a + "\"";
  AddIssue(pointer, "expected one of " + list + ", got \"" + value + "\"");
  return fallback;
}

Vector3d StudyReader::Vector3(const std::string& pointer, const Vector3d& fallback) {
  const json* node = Find(pointer);
  if (node == nullptr) {
    Record(pointer, ToJson(fallback));
    return fallback;
  }
  if (!node->is_array() || node->size() != 3) {
    AddIssue(pointer, "expected an array of 3 numbers, got " + node->dump());
    return fallback;
  }
  Vector3d v;
  for (int i = 0; i < 3; ++i) {
    const json& e = (*node)[i];
    if (!e.is_number()) {
      AddIssue(pointer + "/" + std::to_string(i), "expected a number, got " + e.dump());
      return fallback;
    }
    v(i) = e.get<double>();
  }
  Record(pointer, ToJson(v));
  return v;
}

Vector4d StudyReader::UnitQuaternion(const std::string& pointer, const Vector4d& fallback) {
  const json* node = Find(pointer);
  if (node == nullptr) {
    Record(pointer, json::array({fallback(0), fallback(1), fallback(2), fallback(3)}));
    return fallback;
  }
  if (!node->is_array() || node->size() != 4 ||
      !std::all_of(node->begin(), node->end(), [](const json& e) { return e.is_number(); })) {
    AddIssue(pointer, "expected a quaternion [q1, q2, q3, q4] (scalar last), got " +
                          node->dump());
    return fallback;
  }
  Vector4d q;
  for (int i = 0; i < 4; ++i) q(i) = (*node)[i].get<double>();
  // A study states attitudes to more digits than this; a larger error is a typo.
  constexpr double kUnitNormTolerance = 1e-6;
  const double norm = q.norm();
  if (norm == 0.0) {
    AddIssue(pointer, "zero-norm quaternion; expected a unit quaternion such as [0, 0, 0, 1]");
    return fallback;
  }
  if (std::abs(norm - 1.0) > kUnitNormTolerance) {
    const Vector4d unit = q / norm;
    AddIssue(pointer, "quaternion norm is " + Show(norm) + ", expected 1 (within 1e-6); did you "
                      "mean [" + Show(unit(0)) + ", " + Show(unit(1)) + ", " + Show(unit(2)) +
                      ", " + Show(unit(3)) + "]?");
    return fallback;
  }
  q /= norm;
  Record(pointer, json::array({q(0), q(1), q(2), q(3)}));
  return q;
}

Matrix3d StudyReader::Inertia(const std::string& pointer, const Matrix3d& fallback,
                              bool principal) {
  const json* node = Find(pointer);
  Matrix3d I = fallback;
  if (node != nullptr) {
    const bool diagonal_form = node->is_array() && node->size() == 3 &&
                               std::all_of(node->begin(), node->end(),
                                           [](const json& e) { return e.is_number(); });
    const bool matrix_form =
        !principal && node->is_array() && node->size() == 3 &&
        std::all_of(node->begin(), node->end(), [](const json& row) {
          return row.is_array() && row.size() == 3 &&
                 std::all_of(row.begin(), row.end(), [](const json& e) { return e.is_number(); });
        });
    if (diagonal_form) {
      I = Vector3d((*node)[0].get<double>(), (*node)[1].get<double>(), (*node)[2].get<double>())
              .asDiagonal();
    } else if (matrix_form) {
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) I(r, c) = (*node)[r][c].get<double>();
    } else {
      AddIssue(pointer, principal ? "expected principal moments [Ixx, Iyy, Izz] in kg·m²"
                                  : "expected [Ixx, Iyy, Izz] or a 3×3 matrix in kg·m²");
      return fallback;
    }
  }
  // Symmetry to round-off of the written digits; then positive definiteness (Cholesky).
  constexpr double kSymmetryTolerance = 1e-12;
  if ((I - I.transpose()).norm() > kSymmetryTolerance * std::max(1.0, I.norm())) {
    AddIssue(pointer, "inertia matrix is not symmetric");
    return fallback;
  }
  const Eigen::SelfAdjointEigenSolver<Matrix3d> eig(I);
  const Vector3d m = eig.eigenvalues();
  if (!I.allFinite() || m.minCoeff() <= 0.0) {
    AddIssue(pointer, "inertia is not positive definite (principal moments " + Show(m(0)) + ", " +
                          Show(m(1)) + ", " + Show(m(2)) + " kg·m²); every moment must be > 0");
    return fallback;
  }
  // Relative slack for moments written with a few digits (a thin rod sits on the limit).
  constexpr double kTriangleSlack = 1e-9;
  if (m(0) + m(1) < m(2) * (1.0 - kTriangleSlack)) {
    AddIssue(pointer, "principal moments " + Show(m(0)) + ", " + Show(m(1)) + ", " + Show(m(2)) +
                          " kg·m² violate the triangle inequality I1 + I2 ≥ I3: no rigid body "
                          "has them");
    return fallback;
  }
  if (principal || (I - Matrix3d(I.diagonal().asDiagonal())).norm() == 0.0) {
    Record(pointer, json::array({I(0, 0), I(1, 1), I(2, 2)}));
  } else {
    Record(pointer, json::array({ToJson(I.row(0).transpose()), ToJson(I.row(1).transpose()),
                                 ToJson(I.row(2).transpose())}));
  }
  return I;
}

}  // namespace tumbledock::study
