// The one instantiation of GeneralEigenvalues for the SDRE sizes (support/eigen_oracles.h): the
// attitude or translation half (6) and the whole 12-state problem.
#include "support/eigen_oracles.h"

namespace tumbledock::test_support {

template Eigen::Matrix<std::complex<double>, 6, 1> GeneralEigenvalues<6>(
    const Eigen::Matrix<double, 6, 6>&, bool);
template Eigen::Matrix<std::complex<double>, 12, 1> GeneralEigenvalues<12>(
    const Eigen::Matrix<double, 12, 12>&, bool);

}  // namespace tumbledock::test_support
