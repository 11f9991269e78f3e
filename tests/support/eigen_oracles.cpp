// The one instantiation of GeneralEigenvalues for the small sizes (support/eigen_oracles.h);
// the CARE sizes 6 and 12 are in eigen_oracles_sdre.cpp, so that the two compile side by side.
#include "support/eigen_oracles.h"

namespace tumbledock::test_support {

template Eigen::Matrix<std::complex<double>, 1, 1> GeneralEigenvalues<1>(
    const Eigen::Matrix<double, 1, 1>&, bool);
template Eigen::Matrix<std::complex<double>, 2, 1> GeneralEigenvalues<2>(
    const Eigen::Matrix<double, 2, 2>&, bool);
template Eigen::Matrix<std::complex<double>, 3, 1> GeneralEigenvalues<3>(
    const Eigen::Matrix<double, 3, 3>&, bool);

}  // namespace tumbledock::test_support
