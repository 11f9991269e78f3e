#include "search/search_settings.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace tumbledock::search {
namespace {

using nlohmann::json;

SearchShape ShapeOf(const std::string& name) {
  const scenario::CaseParameterInfo* info = scenario::FindCaseParameter(name);
  return info != nullptr ? info->shape : SearchShape::kScalar;
}

/// p in place of the parameter of its name, or appended when there is none.
void Put(std::vector<SearchParameter>& parameters, const SearchParameter& p) {
  for (SearchParameter& q : parameters) {
    if (q.name == p.name) {
      q = p;
      return;
    }
  }
  parameters.push_back(p);
}

std::string Str(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

}  // namespace

long SearchBudget(const OptimiserSettings& o) {
  const bool polish = o.local_algorithm != "none";
  return o.screening + o.max_evaluations + (polish ? o.local_starts * o.local_evaluations : 0);
}

const DesignVariable* DesignSpec::Find(const std::string& name) const {
  for (const DesignVariable& v : variables) {
    if (v.name == name) return &v;
  }
  return nullptr;
}

bool SearchParameter::Searched() const { return fixed.empty(); }

int SearchParameter::Dimensions() const {
  if (!Searched()) return 0;
  return shape == SearchShape::kScalar ? 1 : 3;
}

int UncertainSet::Dimensions() const {
  int n = 0;
  for (const SearchParameter& p : parameters) n += p.Dimensions();
  return n;
}

const SearchParameter* UncertainSet::Find(const std::string& name) const {
  for (const SearchParameter& p : parameters) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

void UncertainSet::Fix(const std::string& name, std::vector<double> value) {
  SearchParameter p;
  p.name = name;
  p.shape = ShapeOf(name);
  p.fixed = std::move(value);
  Put(parameters, p);
}

void UncertainSet::SetRange(const std::string& name, double lower, double upper) {
  SearchParameter p;
  p.name = name;
  p.shape = SearchShape::kScalar;
  p.lower = {lower};
  p.upper = {upper};
  if (lower == upper) p.fixed = {lower};
  Put(parameters, p);
}

std::vector<double> CoordinatesOf(const UncertainSet& set, const json& parameters,
                                  std::string* why) {
  // Campaign values are drawn inside their ranges and written with 17 digits: a relative slack
  // of 1e-12 only forgives the last digit of a bound that was itself printed and re-read.
  constexpr double kBoundSlack = 1e-12;
  const auto fail = [&](const std::string& reason) {
    if (why != nullptr) *why = reason;
    return std::vector<double>{};
  };
  if (!parameters.is_object()) return fail("the point is not an object of parameter values");
  for (const auto& [name, value] : parameters.items()) {
    (void)value;
    if (set.Find(name) == nullptr) return fail(name + " is varied but not part of the set");
  }
  const auto inside = [&](double v, double lo, double hi) {
    const double slack = kBoundSlack * std::max({1.0, std::abs(lo), std::abs(hi)});
    return v >= lo - slack && v <= hi + slack;
  };
  std::vector<double> x;
  for (const SearchParameter& p : set.parameters) {
    const std::size_t size = p.shape == SearchShape::kScalar ? 1 : 3;
    if (!parameters.contains(p.name)) {
      if (p.Searched()) return fail(p.name + " is searched but the point has no value for it");
      continue;  // fixed and not varied: the point takes the set's value
    }
    const json& v = parameters[p.name];
    std::vector<double> values;
    if (v.is_number() && size == 1) {
      values = {v.get<double>()};
    } else if (v.is_array() && v.size() == size) {
      for (const json& c : v) {
        if (!c.is_number()) return fail(p.name + " has a non-numeric component");
        values.push_back(c.get<double>());
      }
    } else {
      return fail(p.name + " has no value of its shape (\"base\" or a wrong size)");
    }
    if (!p.Searched()) {
      for (std::size_t i = 0; i < size; ++i) {
        if (!inside(values[i], p.fixed[i], p.fixed[i])) {
          return fail(p.name + " = " + Str(values[i]) + " differs from the set's fixed value " +
                      Str(p.fixed[i]));
        }
      }
      continue;
    }
    if (p.shape == SearchShape::kDirection) {
      const double norm = std::sqrt(values[0] * values[0] + values[1] * values[1] +
                                    values[2] * values[2]);
      if (!(norm > 0.0)) return fail(p.name + " is not a direction (zero vector)");
      for (double& c : values) x.push_back(c / norm);  // a unit vector lies in [−1, 1]³
      continue;
    }
    for (std::size_t i = 0; i < size; ++i) {
      if (!inside(values[i], p.lower[i], p.upper[i])) {
        return fail(p.name + " = " + Str(values[i]) + " is outside [" + Str(p.lower[i]) + ", " +
                    Str(p.upper[i]) + "]");
      }
      x.push_back(std::clamp(values[i], p.lower[i], p.upper[i]));
    }
  }
  return x;
}

}  // namespace tumbledock::search
