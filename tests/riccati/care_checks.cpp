// The one instantiation of the CARE checks (care_checks.h) for the closed-form sizes; the SDRE
// sizes are in care_checks_sdre.cpp, so that the two compile side by side.
#include "care_checks.h"

namespace tumbledock::riccati::testing {

TUMBLEDOCK_RICCATI_TEST_CHECKS(, 1, 1)
TUMBLEDOCK_RICCATI_TEST_CHECKS(, 2, 1)
TUMBLEDOCK_RICCATI_TEST_CHECKS(, 2, 2)

}  // namespace tumbledock::riccati::testing
