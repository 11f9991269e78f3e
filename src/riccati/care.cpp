/// SolveCare: block split when exact, else the warm start (given a guess) or the doubling fast
/// path, each checked by its residual, falling back to the Schur method. See care.h.
#include "riccati/care.h"

#include <algorithm>
#include <cmath>

#include "riccati/care_internal.h"

namespace tumbledock::riccati {

const char* ToString(CareStatus status) {
  switch (status) {
    case CareStatus::kSuccess:
      return "success";
    case CareStatus::kNoStabilisingSolution:
      return "no stabilising solution";
    case CareStatus::kNotConverged:
      return "not converged";
    case CareStatus::kResidualTooLarge:
      return "residual too large";
    case CareStatus::kInvalidInput:
      return "invalid input";
  }
  return "unknown";
}

const char* ToString(CareMethod method) {
  switch (method) {
    case CareMethod::kSchur:
      return "schur";
    case CareMethod::kDoubling:
      return "doubling";
    case CareMethod::kBlockSplit:
      return "block split";
    case CareMethod::kWarmStart:
      return "warm start";
  }
  return "unknown";
}

namespace {

/// Exactly zero off-diagonal blocks of X with leading block K×L.
template <int Rows, int Cols, int K, int L>
bool OffDiagonalBlocksZero(const Eigen::Matrix<double, Rows, Cols>& X) {
  return (X.template topRightCorner<K, Cols - L>().array() == 0.0).all() &&
         (X.template bottomLeftCorner<Rows - K, L>().array() == 0.0).all();
}

/// Orders statuses by severity for combining the two halves of a split problem.
int Severity(CareStatus status) {
  switch (status) {
    case CareStatus::kSuccess:
      return 0;
    case CareStatus::kResidualTooLarge:
      return 1;
    case CareStatus::kNotConverged:
      return 2;
    case CareStatus::kNoStabilisingSolution:
      return 3;
    case CareStatus::kInvalidInput:
      return 4;
  }
  return 4;
}

/// Warm start (if a guess is given and usable), else doubling, else Schur.
template <int N, int M>
CareResult<N> SolveUnsplit(const Eigen::Matrix<double, N, N>& A,
                           const Eigen::Matrix<double, N, M>& B,
                           const Eigen::Matrix<double, N, N>& Q,
                           const Eigen::Matrix<double, M, M>& R, const CareOptions& options,
                           const Eigen::Matrix<double, N, N>* P_guess) {
  int spent = 0;
  bool rejected = false;
  if (P_guess != nullptr && options.allow_warm_start && N <= kMaxWarmStartStates) {
    const CareResult<N> warm = SolveCareWarmStart<N, M>(A, B, Q, R, *P_guess, options);
    if (warm.ok() || warm.status == CareStatus::kInvalidInput) return warm;
    spent = warm.iterations;
    rejected = true;
  }
  CareResult<N> result;
  if (options.allow_fast_path) {
    result = SolveCareDoubling<N, M>(A, B, Q, R, options);
    spent += result.iterations;
  }
  if (!options.allow_fast_path || (!result.ok() && result.status != CareStatus::kInvalidInput)) {
    const bool fast_path_failed = options.allow_fast_path;
    result = SolveCareSchur<N, M>(A, B, Q, R, options);
    result.fell_back = fast_path_failed;
  }
  result.iterations = spent;
  result.warm_start_rejected = rejected;
  return result;
}

}  // namespace

template <int N, int M>
CareResult<N> SolveCare(const Eigen::Matrix<double, N, N>& A, const Eigen::Matrix<double, N, M>& B,
                        const Eigen::Matrix<double, N, N>& Q, const Eigen::Matrix<double, M, M>& R,
                        const CareOptions& options, const Eigen::Matrix<double, N, N>* P_guess) {
  if constexpr (N >= 2 && N % 2 == 0 && M >= 2 && M % 2 == 0) {
    constexpr int kN1 = N / 2;
    constexpr int kM1 = M / 2;
    const bool split_requested = options.split_size == 0 || options.split_size == kN1;
    if (options.allow_block_split && split_requested && A.allFinite() && B.allFinite() &&
        Q.allFinite() && R.allFinite() && OffDiagonalBlocksZero<N, N, kN1, kN1>(A) &&
        OffDiagonalBlocksZero<N, M, kN1, kM1>(B) && OffDiagonalBlocksZero<N, N, kN1, kN1>(Q) &&
        OffDiagonalBlocksZero<M, M, kM1, kM1>(R)) {
      // A guess splits like P: its off-diagonal blocks are the part a warm start ignores.
      internal::MatN<kN1> guess_first;
      internal::MatN<kN1> guess_second;
      if (P_guess != nullptr) {
        guess_first = P_guess->template topLeftCorner<kN1, kN1>();
        guess_second = P_guess->template bottomRightCorner<kN1, kN1>();
      }
      const CareResult<kN1> first = SolveCare<kN1, kM1>(
          A.template topLeftCorner<kN1, kN1>(), B.template topLeftCorner<kN1, kM1>(),
          Q.template topLeftCorner<kN1, kN1>(), R.template topLeftCorner<kM1, kM1>(), options,
          P_guess != nullptr ? &guess_first : nullptr);
      const CareResult<kN1> second = SolveCare<kN1, kM1>(
          A.template bottomRightCorner<kN1, kN1>(), B.template bottomRightCorner<kN1, kM1>(),
          Q.template bottomRightCorner<kN1, kN1>(), R.template bottomRightCorner<kM1, kM1>(),
          options, P_guess != nullptr ? &guess_second : nullptr);
      CareResult<N> result;
      result.method = CareMethod::kBlockSplit;
      result.P.template topLeftCorner<kN1, kN1>() = first.P;
      result.P.template bottomRightCorner<kN1, kN1>() = second.P;
      result.fell_back = first.fell_back || second.fell_back;
      result.warm_start_rejected = first.warm_start_rejected || second.warm_start_rejected;
      result.iterations = first.iterations + second.iterations;
      result.doubling_shift = std::max(first.doubling_shift, second.doubling_shift);
      const CareResult<kN1>& worse =
          Severity(second.status) > Severity(first.status) ? second : first;
      if (worse.status == CareStatus::kInvalidInput) {
        result.status = worse.status;
        result.detail = worse.detail;
        result.P.setZero();
        return result;
      }
      // The residual of the whole problem; the closed-loop spectrum is the union of the halves'.
      // R(P) is block diagonal, so when both halves finished, the whole problem's term norms are
      // the root sum of squares of theirs (exact); otherwise they are computed afresh.
      if (first.status == CareStatus::kSuccess && second.status == CareStatus::kSuccess) {
        const auto rss = [](double a, double b) { return std::sqrt(a * a + b * b); };
        const CareTermNorms& a = first.term_norms;
        const CareTermNorms& b = second.term_norms;
        result.term_norms = {rss(a.residual, b.residual), rss(a.Q, b.Q), rss(a.PA, b.PA),
                             rss(a.PGP, b.PGP)};
      } else {
        internal::MatN<N> G;
        internal::MatN<N> Q_sym;
        internal::PrepareCare<N, M>(A, B, Q, R, G, Q_sym);
        internal::MatN<N> A_closed;
        result.term_norms = internal::ComputeTermNorms<N>(A, G, Q_sym, result.P, A_closed);
      }
      const internal::Residuals residuals = internal::ResidualsFromNorms(result.term_norms);
      result.relative_residual = residuals.relative;
      result.normalized_residual = residuals.normalized;
      result.max_closed_loop_real_part =
          std::max(first.max_closed_loop_real_part, second.max_closed_loop_real_part);
      result.max_closed_loop_real_part_is_bound =
          first.max_closed_loop_real_part_is_bound || second.max_closed_loop_real_part_is_bound;
      result.status = worse.status;
      result.detail = worse.detail;
      if (result.status == CareStatus::kSuccess &&
          !internal::ResidualAccepted(residuals.relative, residuals.normalized, options)) {
        result.status = CareStatus::kResidualTooLarge;
        result.detail = "residual above tolerance";
      }
      return result;
    }
  }
  return SolveUnsplit<N, M>(A, B, Q, R, options, P_guess);
}

#define TUMBLEDOCK_RICCATI_INSTANTIATE_CARE(N, M)                                       \
  template CareResult<N> SolveCare<N, M>(                                               \
      const Eigen::Matrix<double, N, N>&, const Eigen::Matrix<double, N, M>&,           \
      const Eigen::Matrix<double, N, N>&, const Eigen::Matrix<double, M, M>&,           \
      const CareOptions&, const Eigen::Matrix<double, N, N>*);
TUMBLEDOCK_RICCATI_FOR_EACH_SIZE(TUMBLEDOCK_RICCATI_INSTANTIATE_CARE)
#undef TUMBLEDOCK_RICCATI_INSTANTIATE_CARE

}  // namespace tumbledock::riccati
