#pragma once
/// Fixed-size Eigen aliases used on every hot path (no heap allocation).
#include <Eigen/Dense>

namespace tumbledock {

using Vector3d = Eigen::Vector3d;
using Vector4d = Eigen::Vector4d;
using Vector6d = Eigen::Matrix<double, 6, 1>;
using Vector12d = Eigen::Matrix<double, 12, 1>;
using Matrix3d = Eigen::Matrix3d;
using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Matrix12d = Eigen::Matrix<double, 12, 12>;
using Matrix12x6d = Eigen::Matrix<double, 12, 6>;
using Matrix6x12d = Eigen::Matrix<double, 6, 12>;

}  // namespace tumbledock
