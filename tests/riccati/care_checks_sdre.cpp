// The one instantiation of the CARE checks (care_checks.h) for the SDRE-shaped problem (12
// states, 6 inputs) and its attitude and translation halves (6 states, 3 inputs).
#include "care_checks.h"

namespace tumbledock::riccati::testing {

TUMBLEDOCK_RICCATI_TEST_CHECKS(, 6, 3)
TUMBLEDOCK_RICCATI_TEST_CHECKS(, 12, 6)

}  // namespace tumbledock::riccati::testing
