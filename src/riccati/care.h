#pragma once
/// Continuous-time algebraic Riccati equation (CARE), n states, m inputs:
///     AᵀP + PA − P·B·R⁻¹·Bᵀ·P + Q = 0,
/// stabilising solution P = Pᵀ ⪰ 0 with A − B·R⁻¹·Bᵀ·P Hurwitz.
/// Requires (A, B) stabilisable, (Q, A) detectable, Q = Qᵀ ⪰ 0, R = Rᵀ ≻ 0.
/// "No stabilising solution" is a result (status), never an exception and never a silent
/// wrong P. Nothing here knows about spacecraft.
#include <Eigen/Dense>

namespace tumbledock::riccati {

enum class CareStatus {
  kSuccess,                ///< P stabilising, residual below tolerance
  kNoStabilisingSolution,  ///< Hamiltonian has eigenvalues on/near the imaginary axis, or Y singular
  kNotConverged,           ///< an iterative method hit its iteration limit (fast path only)
  kResidualTooLarge,       ///< a P was found but its residual exceeds the tolerance
  kInvalidInput,           ///< non-finite entries, R not positive definite, ...
};

enum class CareMethod {
  kSchur,       ///< ordered real Schur form of the Hamiltonian (LAPACK dgees), P = X·Y⁻¹
  kDoubling,    ///< structure-preserving doubling algorithm (SDA), fixed-size Eigen
  kBlockSplit,  ///< block-diagonal problem split into independent smaller CAREs
};

const char* ToString(CareStatus status);
const char* ToString(CareMethod method);

struct CareOptions {
  /// Accept a solution when ‖AᵀP+PA−PBR⁻¹BᵀP+Q‖_F / max(‖Q‖_F, tiny) is below this.
  double residual_tolerance = 1e-10;
  /// Doubling stops when the relative change of its iterate falls below this.
  double doubling_tolerance = 1e-14;
  int max_doubling_iterations = 60;
  bool allow_fast_path = true;    ///< try SDA first, fall back to Schur on failure
  bool allow_block_split = true;  ///< split exactly block-diagonal problems
  /// Size of the leading diagonal block for block splitting (0: detect automatically).
  int split_size = 0;
};

template <int N>
struct CareResult {
  Eigen::Matrix<double, N, N> P = Eigen::Matrix<double, N, N>::Zero();
  CareStatus status = CareStatus::kInvalidInput;
  CareMethod method = CareMethod::kSchur;  ///< method that produced P
  bool fell_back = false;                  ///< the fast path failed and Schur was used
  double relative_residual = 0.0;          ///< as defined in CareOptions
  int iterations = 0;                      ///< doubling iterations (0 for a direct method)
  double max_closed_loop_real_part = 0.0;  ///< max Re λ(A − B·R⁻¹·Bᵀ·P) [1/s]
  bool ok() const { return status == CareStatus::kSuccess; }
};

/// Hamiltonian Schur method (LAPACK dgebal-style scaling + dgees with stable selection).
template <int N, int M>
CareResult<N> SolveCareSchur(const Eigen::Matrix<double, N, N>& A,
                             const Eigen::Matrix<double, N, M>& B,
                             const Eigen::Matrix<double, N, N>& Q,
                             const Eigen::Matrix<double, M, M>& R, const CareOptions& options = {});

/// Structure-preserving doubling (no fallback: returns its own status).
template <int N, int M>
CareResult<N> SolveCareDoubling(const Eigen::Matrix<double, N, N>& A,
                                const Eigen::Matrix<double, N, M>& B,
                                const Eigen::Matrix<double, N, N>& Q,
                                const Eigen::Matrix<double, M, M>& R,
                                const CareOptions& options = {});

/// The SDRE entry point: block split when exact, else the fast path, each checked by its
/// residual and falling back to the Schur method.
template <int N, int M>
CareResult<N> SolveCare(const Eigen::Matrix<double, N, N>& A, const Eigen::Matrix<double, N, M>& B,
                        const Eigen::Matrix<double, N, N>& Q, const Eigen::Matrix<double, M, M>& R,
                        const CareOptions& options = {});

}  // namespace tumbledock::riccati
