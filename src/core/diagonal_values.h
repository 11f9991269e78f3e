#pragma once
/// The diagonal of a square Eigen matrix as a std::vector (JSON of the SDRE weights).
#include <vector>

namespace tumbledock {

template <typename Matrix>
std::vector<double> DiagonalValues(const Matrix& m) {
  std::vector<double> d(static_cast<std::size_t>(m.rows()));
  for (int i = 0; i < m.rows(); ++i) d[static_cast<std::size_t>(i)] = m(i, i);
  return d;
}

}  // namespace tumbledock
