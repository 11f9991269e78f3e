#include "slicot_oracle.h"

#include <algorithm>
#include <cstddef>

// Fortran interfaces (SLICOT 5.0 documentation of SB02OD / SB02MD). gfortran passes the
// length of every CHARACTER argument as a hidden trailing size_t; LOGICAL is a 4-byte int.
extern "C" {
void sb02od_(const char* dico, const char* jobb, const char* fact, const char* uplo,
             const char* jobl, const char* sort, const int* n, const int* m, const int* p,
             const double* a, const int* lda, const double* b, const int* ldb, const double* q,
             const int* ldq, const double* r, const int* ldr, const double* l, const int* ldl,
             double* rcond, double* x, const int* ldx, double* alfar, double* alfai,
             double* beta, double* s, const int* lds, double* t, const int* ldt, double* u,
             const int* ldu, const double* tol, int* iwork, double* dwork, const int* ldwork,
             int* bwork, int* info, std::size_t, std::size_t, std::size_t, std::size_t,
             std::size_t, std::size_t);
void sb02md_(const char* dico, const char* hinv, const char* uplo, const char* scal,
             const char* sort, const int* n, double* a, const int* lda, double* g,
             const int* ldg, double* q, const int* ldq, double* rcond, double* wr, double* wi,
             double* s, const int* lds, double* u, const int* ldu, int* iwork, double* dwork,
             const int* ldwork, int* bwork, int* info, std::size_t, std::size_t, std::size_t,
             std::size_t, std::size_t);
}

namespace tumbledock::riccati::testing {
namespace {
/// Generous workspace: SB02OD needs max(7(2n+1)+16, 16n, 2n+m, 3m), SB02MD max(3, 6n);
/// more lets the LAPACK calls inside use blocked code.
int WorkspaceSize(int n, int m) { return std::max({64 * (2 * n + m), 16 * n + 64, 1024}); }
}  // namespace

SlicotCare::SlicotCare(int n, int m)
    : n_(n),
      m_(m),
      a_(n, n),
      b_(n, m),
      q_(n, n),
      r_(m, m),
      l_(Eigen::MatrixXd::Zero(std::max(n, 1), std::max(m, 1))),
      g_(n, n),
      alfar_(2 * n),
      alfai_(2 * n),
      beta_(2 * n),
      s_((2 * n + m) * (2 * n + m)),
      t_((2 * n + m) * 2 * n),
      u_(4 * n * n),
      dwork_(WorkspaceSize(n, m)),
      iwork_(std::max({1, m, 2 * n})),
      bwork_(2 * n) {
  result_.X.resize(n, n);
}

const SlicotResult& SlicotCare::SolveSb02od(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                            const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R) {
  a_ = A;
  b_ = B;
  q_ = Q;
  r_ = R;
  const int n = n_;
  const int m = m_;
  const int p = n_;
  const int lds = 2 * n + m;
  const int ldt = 2 * n + m;
  const int ldu = 2 * n;
  const int ldl = n;
  const int ldwork = static_cast<int>(dwork_.size());
  const double tol = 0.0;  // SLICOT's default (machine epsilon)
  sb02od_("C", "B", "N", "U", "Z", "S", &n, &m, &p, a_.data(), &n, b_.data(), &n, q_.data(), &n,
          r_.data(), &m, l_.data(), &ldl, &result_.rcond, result_.X.data(), &n, alfar_.data(),
          alfai_.data(), beta_.data(), s_.data(), &lds, t_.data(), &ldt, u_.data(), &ldu, &tol,
          iwork_.data(), dwork_.data(), &ldwork, bwork_.data(), &result_.info, 1, 1, 1, 1, 1, 1);
  return result_;
}

const SlicotResult& SlicotCare::SolveSb02md(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                            const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                                            bool scale) {
  const Eigen::LLT<Eigen::MatrixXd> llt(R);
  const Eigen::MatrixXd W = llt.matrixL().solve(B.transpose());
  g_.noalias() = W.transpose() * W;
  return SolveSb02mdG(A, g_, Q, scale);
}

const SlicotResult& SlicotCare::SolveSb02mdG(const Eigen::MatrixXd& A, const Eigen::MatrixXd& G,
                                             const Eigen::MatrixXd& Q, bool scale) {
  a_ = A;
  if (&G != &g_) g_ = G;
  result_.X = Q;  // SB02MD overwrites Q with the solution X
  const int n = n_;
  const int n2 = 2 * n_;
  const int ldwork = static_cast<int>(dwork_.size());
  sb02md_("C", "D", "U", scale ? "G" : "N", "S", &n, a_.data(), &n, g_.data(), &n,
          result_.X.data(), &n, &result_.rcond, alfar_.data(), alfai_.data(), s_.data(), &n2,
          u_.data(), &n2, iwork_.data(), dwork_.data(), &ldwork, bwork_.data(), &result_.info, 1,
          1, 1, 1, 1);
  return result_;
}

}  // namespace tumbledock::riccati::testing
