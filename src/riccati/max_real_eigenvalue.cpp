/// The one instantiation of internal::MaxRealEigenvalueEigen for each size of the solvers
/// (care_internal.h says why).
#include "riccati/care_internal.h"

namespace tumbledock::riccati::internal {

#define TUMBLEDOCK_RICCATI_INSTANTIATE_MAX_REAL_EIGENVALUE_EIGEN(N) \
  template double MaxRealEigenvalueEigen<N>(const MatN<N>&);
TUMBLEDOCK_RICCATI_FOR_EACH_N(TUMBLEDOCK_RICCATI_INSTANTIATE_MAX_REAL_EIGENVALUE_EIGEN)
#undef TUMBLEDOCK_RICCATI_INSTANTIATE_MAX_REAL_EIGENVALUE_EIGEN

}  // namespace tumbledock::riccati::internal
