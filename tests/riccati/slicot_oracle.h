#pragma once
/// SLICOT as an independent CARE oracle for tests and benchmarks (never used by the library).
///  * SB02OD: generalised Schur (deflating subspace) method on the extended (2n+m) pencil,
///    DICO='C', JOBB='B' (B and R given), FACT='N', UPLO='U', JOBL='Z' (no cross term),
///    SORT='S' (stable eigenvalues first).
///  * SB02MD: Laub's Schur vector method on the 2n×2n Hamiltonian with G = B·R⁻¹·Bᵀ given,
///    DICO='C', SORT='S', SCAL='G' (general scaling) or 'N'.
/// Both solve Q + AᵀX + XA − X·B·R⁻¹·Bᵀ·X = 0. Workspaces are owned by the oracle object so a
/// benchmark loop does not allocate.
#include <vector>

#include <Eigen/Dense>

namespace tumbledock::riccati::testing {

struct SlicotResult {
  Eigen::MatrixXd X;
  int info = -1;       ///< SLICOT INFO (0: success)
  double rcond = 0.0;  ///< SLICOT's reciprocal condition estimate of the X1 solve
  bool ok() const { return info == 0; }
};

/// Reusable SLICOT caller for fixed n, m.
class SlicotCare {
 public:
  SlicotCare(int n, int m);

  /// SB02OD with B and R.
  const SlicotResult& SolveSb02od(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                  const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R);
  /// SB02MD with G = B·R⁻¹·Bᵀ (formed here by Cholesky of R); `scale` selects SCAL='G'.
  const SlicotResult& SolveSb02md(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                  const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                                  bool scale = true);
  /// SB02MD with G given directly.
  const SlicotResult& SolveSb02mdG(const Eigen::MatrixXd& A, const Eigen::MatrixXd& G,
                                   const Eigen::MatrixXd& Q, bool scale = true);

 private:
  int n_;
  int m_;
  Eigen::MatrixXd a_, b_, q_, r_, l_, g_;
  std::vector<double> alfar_, alfai_, beta_, s_, t_, u_, dwork_;
  std::vector<int> iwork_, bwork_;
  SlicotResult result_;
};

}  // namespace tumbledock::riccati::testing
