// The small fixed-size kernels the CARE solvers are built on, against Eigen's general
// decompositions (independent implementations): the eigenvalues-only spectral abscissa
// (riccati/spectral_abscissa.h) and the Gauss–Jordan solver of the doubling iteration.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Dense>

#include "riccati/care.h"
#include "riccati/care_internal.h"
#include "riccati/spectral_abscissa.h"
#include "sdre_instances.h"
#include "support/eigen_oracles.h"

namespace tumbledock::riccati {
namespace {

using testing::SplitMix64;

template <int N>
Eigen::Matrix<double, N, N> RandomMatrix(SplitMix64& rng, double amplitude = 1.0) {
  Eigen::Matrix<double, N, N> X;
  for (int j = 0; j < N; ++j) {
    for (int i = 0; i < N; ++i) X(i, j) = rng.Uniform(-amplitude, amplitude);
  }
  return X;
}

/// max Re λ by Eigen's general eigensolver (complex eigenvalues, no Schur shortcut), compiled once
/// for the sizes used here (support/eigen_oracles.h).
template <int N>
double ReferenceAbscissa(const Eigen::Matrix<double, N, N>& X) {
  return test_support::EigenSolverMaxRealPart<N>(X);
}

/// An orthogonal matrix from the QR factorisation of a random one (cond = 1, so similarity
/// by it moves eigenvalues only by rounding).
template <int N>
Eigen::Matrix<double, N, N> RandomOrthogonal(SplitMix64& rng) {
  const Eigen::HouseholderQR<Eigen::Matrix<double, N, N>> qr(RandomMatrix<N>(rng));
  return qr.householderQ();
}

// Random dense matrices. Both methods are backward stable: |Δλ| ≲ c·n·ε·‖X‖·κ(λ); the largest
// eigenvalue condition numbers of uniform random 6×6 and 12×12 matrices stay below ≈ 1e2, so
// 1e-11·‖X‖_F (≈ 45 000 ε) leaves a margin of 10–100 over the expected error.
template <int N>
void CheckRandomDense(std::uint64_t seed) {
  SplitMix64 rng(seed);
  double worst = 0.0;
  for (int trial = 0; trial < 500; ++trial) {
    const Eigen::Matrix<double, N, N> X = RandomMatrix<N>(rng, trial % 2 == 0 ? 1.0 : 1e3);
    const double error = std::abs(internal::SpectralAbscissa<N>(X) - ReferenceAbscissa<N>(X));
    worst = std::max(worst, error / X.norm());
  }
  EXPECT_LE(worst, 1e-11) << "n = " << N;
}

TEST(SpectralAbscissa, MatchesEigenSolverOnRandomDenseMatrices) {
  CheckRandomDense<2>(11);
  CheckRandomDense<3>(12);
  CheckRandomDense<6>(13);
  CheckRandomDense<12>(14);
}

// Known spectra: X = U·D·Uᵀ with U orthogonal and D block diagonal with 1×1 real eigenvalues
// and 2×2 rotation-scaling blocks [a b; −b a] (eigenvalues a ± ib), including repeated real
// parts and a double real eigenvalue (non-defective). The exact abscissa is known; the error
// is rounding of a cond-1 similarity: ≤ 1e-13·‖X‖ (≈ 450 ε).
TEST(SpectralAbscissa, ScalesWithTheMatrixOverTheWholeExponentRange) {
  // Scaling by a power of two is exact, so abscissa(s·X) = s·abscissa(X) up to the QR's own
  // rounding. At s = 2^±505 (≈ 1e∓152) the reflector vectors leave [kSafeMin, kSafeMax] and
  // are rescaled (EISPACK's path) while the shift products (≈ s²) stay normal numbers; at s = 1
  // they are used unscaled; both must give the same answer to the backward-error bound of the
  // random dense test (1e-11·‖X‖ relative to the scale).
  SplitMix64 rng(4242);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Matrix<double, 6, 6> X = RandomMatrix<6>(rng);
    const double reference = ReferenceAbscissa<6>(X);
    for (const double scale : {std::ldexp(1.0, -505), 1.0, std::ldexp(1.0, 505)}) {
      const double abscissa = internal::SpectralAbscissa<6>(Eigen::Matrix<double, 6, 6>(scale * X));
      EXPECT_LE(std::abs(abscissa / scale - reference), 1e-11 * X.norm())
          << "trial " << trial << ", scale " << scale;
    }
  }
}

TEST(SpectralAbscissa, RecoversKnownSpectraWithComplexPairsAndRepeats) {
  SplitMix64 rng(21);
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::Matrix<double, 12, 12> D = Eigen::Matrix<double, 12, 12>::Zero();
    double exact = -std::numeric_limits<double>::infinity();
    int i = 0;
    while (i < 12) {
      const double a = trial % 3 == 0 ? -0.5 : rng.Uniform(-2.0, 0.5);  // repeats when trial%3==0
      if (i + 1 < 12 && rng.Uniform(0.0, 1.0) < 0.5) {
        const double b = rng.Uniform(0.01, 3.0);
        D.block<2, 2>(i, i) << a, b, -b, a;
        i += 2;
      } else {
        D(i, i) = a;
        i += 1;
      }
      exact = std::max(exact, a);
    }
    const Eigen::Matrix<double, 12, 12> U = RandomOrthogonal<12>(rng);
    const Eigen::Matrix<double, 12, 12> X = U * D * U.transpose();
    EXPECT_NEAR(internal::SpectralAbscissa<12>(X), exact, 1e-13 * X.norm()) << "trial " << trial;
  }
}

TEST(SpectralAbscissa, StructuredSpecialCases) {
  EXPECT_EQ(internal::SpectralAbscissa<1>(Eigen::Matrix<double, 1, 1>(-3.0)), -3.0);
  EXPECT_EQ(internal::SpectralAbscissa<6>(Eigen::Matrix<double, 6, 6>::Zero()), 0.0);
  Eigen::Matrix<double, 6, 6> diagonal = Eigen::Matrix<double, 6, 6>::Zero();
  diagonal.diagonal() << -4, -1, -7, 2.5, -0.1, 0;
  EXPECT_DOUBLE_EQ(internal::SpectralAbscissa<6>(diagonal), 2.5);
  // Upper triangular: eigenvalues on the diagonal whatever is above it.
  SplitMix64 rng(31);
  Eigen::Matrix<double, 6, 6> upper = RandomMatrix<6>(rng).triangularView<Eigen::Upper>();
  upper.diagonal() << -1, -2, -3, -0.25, -5, -6;
  EXPECT_NEAR(internal::SpectralAbscissa<6>(upper), -0.25, 1e-14 * upper.norm());
  // Pure rotation generators (eigenvalues ±iω, 0): abscissa 0, the Hurwitz boundary.
  Eigen::Matrix<double, 3, 3> skew = testing::Skew(Eigen::Vector3d(0.3, -0.2, 0.9));
  EXPECT_NEAR(internal::SpectralAbscissa<3>(skew), 0.0, 1e-15);
  // A defective eigenvalue (6×6 Jordan block at −1): rounding perturbs it by ≈ ε^(1/6) ≈ 2e-3
  // in the worst direction; its real part must still come out within that.
  Eigen::Matrix<double, 6, 6> jordan = -Eigen::Matrix<double, 6, 6>::Identity();
  jordan.diagonal<1>().setOnes();
  EXPECT_NEAR(internal::SpectralAbscissa<6>(jordan), -1.0, 5e-3);
}

// The closed loops the SDRE loop actually sees (SDRE-shaped instances, Schur solution): the
// abscissa decides "Hurwitz", so it must agree with Eigen's real Schur form to rounding
// (these spectra are well separated: 1e-12 relative to ‖A − GP‖ is ≈ 4500 ε).
TEST(SpectralAbscissa, AgreesWithRealSchurOnSdreClosedLoops) {
  for (int i = 0; i < 100; ++i) {
    const testing::CareInstance c = testing::MakeSdreInstance(20240611, i);
    const CareResult<12> r = SolveCareSchur<12, 6>(c.A, c.B, c.Q, c.R);
    ASSERT_TRUE(r.ok()) << i;
    const Eigen::Matrix<double, 12, 12> closed =
        c.A - c.B * c.R.llt().solve(c.B.transpose()) * r.P;
    const double ours = internal::SpectralAbscissa<12>(closed);
    EXPECT_LT(ours, 0.0) << i;
    EXPECT_NEAR(ours, internal::MaxRealEigenvalueEigen<12>(closed), 1e-12 * closed.norm()) << i;
  }
}

// Gauss–Jordan with partial pivoting is backward stable in practice (growth factor small for
// these matrices): the residual ‖T·X − Y‖ ≤ c·n·ε·‖T‖‖X‖; 1e-13 relative is ≈ 450 ε.
template <int N, int K>
void CheckGaussJordan(std::uint64_t seed) {
  SplitMix64 rng(seed);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Matrix<double, N, N> T = RandomMatrix<N>(rng);
    Eigen::Matrix<double, N, K> Y;
    for (int j = 0; j < K; ++j) {
      for (int i = 0; i < N; ++i) Y(i, j) = rng.Uniform(-1.0, 1.0);
    }
    Eigen::Matrix<double, N, K> X = Y;
    const double pivot_ratio = internal::GaussJordanSolveInPlace<N, K>(T, X);
    ASSERT_GT(pivot_ratio, 0.0);
    EXPECT_LE(pivot_ratio, 1.0);
    const double residual = (T * X - Y).norm() / (T.norm() * X.norm());
    EXPECT_LE(residual, 1e-13) << "trial " << trial;
    const Eigen::Matrix<double, N, K> reference = T.fullPivLu().solve(Y);
    const double cond = T.norm() * T.inverse().norm();
    EXPECT_LE((X - reference).norm() / reference.norm(), 1e-14 * cond) << "trial " << trial;
  }
}

TEST(GaussJordanSolve, MatchesFullPivotLuAndHasSmallResidual) {
  CheckGaussJordan<6, 12>(41);
  CheckGaussJordan<12, 24>(42);
}

TEST(GaussJordanSolve, ReportsSingularAndNonFiniteMatrices) {
  Eigen::Matrix<double, 6, 6> singular = Eigen::Matrix<double, 6, 6>::Identity();
  singular(3, 3) = 0.0;
  Eigen::Matrix<double, 6, 2> X = Eigen::Matrix<double, 6, 2>::Ones();
  EXPECT_EQ((internal::GaussJordanSolveInPlace<6, 2>(singular, X)), 0.0);
  Eigen::Matrix<double, 6, 6> nan = Eigen::Matrix<double, 6, 6>::Identity();
  nan(0, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ((internal::GaussJordanSolveInPlace<6, 2>(nan, X)), 0.0);
  // A nearly singular matrix gives a small pivot ratio (what the Cayley transform tests).
  Eigen::Matrix<double, 6, 6> nearly = Eigen::Matrix<double, 6, 6>::Identity();
  nearly(5, 5) = 1e-14;
  X.setOnes();
  EXPECT_LT((internal::GaussJordanSolveInPlace<6, 2>(nearly, X)), 1e-12);
}


/// PrepareCare against PrepareConstantTerms (the same terms computed afresh, no memory) on
/// inputs that cycle through more (B, Q, R) than the thread remembers, with one-bit changes and
/// invalid inputs among them: every answer must be the fresh one, bit for bit.
TEST(PrepareCare, RememberedTermsAreTheFreshOnesBitForBit) {
  SplitMix64 rng(7);
  struct Input {
    Eigen::Matrix<double, 6, 3> B;
    Eigen::Matrix<double, 6, 6> Q;
    Eigen::Matrix<double, 3, 3> R;
  };
  std::vector<Input> inputs;
  for (int k = 0; k < 7; ++k) {
    Input in;
    in.B = Eigen::Matrix<double, 6, 3>::Zero();
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 3; ++j) in.B(i, j) = rng.Uniform(-1.0, 1.0);
    }
    const Eigen::Matrix<double, 6, 6> X = RandomMatrix<6>(rng);
    in.Q = X * X.transpose() + Eigen::Matrix<double, 6, 6>::Identity();
    const Eigen::Matrix<double, 3, 3> Y = RandomMatrix<3>(rng);
    in.R = Y * Y.transpose() + 0.1 * Eigen::Matrix<double, 3, 3>::Identity();
    inputs.push_back(in);
  }
  // The last bit of one entry of B: another key, another G.
  inputs.push_back(inputs[0]);
  inputs.back().B(2, 1) = std::nextafter(inputs.back().B(2, 1), 2.0);
  // −0.0 against 0.0 is another key too.
  inputs.push_back(inputs[1]);
  inputs.back().B(0, 0) = 0.0;
  inputs.push_back(inputs[1]);
  inputs.back().B(0, 0) = -0.0;
  // Invalid: R indefinite, Q asymmetric (remembered as invalid, with the reason).
  inputs.push_back(inputs[2]);
  inputs.back().R(1, 1) = -5.0;
  inputs.push_back(inputs[3]);
  inputs.back().Q(0, 5) += 1e-3;

  const Eigen::Matrix<double, 6, 6> A = RandomMatrix<6>(rng);
  int compared = 0;
  for (int round = 0; round < 3; ++round) {
    for (std::size_t k = 0; k < inputs.size(); ++k) {
      // Twice in a row (a hit), then the next (a miss that evicts the oldest).
      for (int again = 0; again < 2; ++again) {
        const Input& in = inputs[(k * (round + 1)) % inputs.size()];
        Eigen::Matrix<double, 6, 6> G, Q_sym, G_fresh, Q_sym_fresh;
        const char* why = internal::PrepareCare<6, 3>(A, in.B, in.Q, in.R, G, Q_sym);
        const char* fresh = internal::PrepareConstantTerms<6, 3>(in.B, in.Q, in.R, G_fresh, Q_sym_fresh);
        ASSERT_EQ(why, fresh);
        if (fresh != nullptr) continue;
        EXPECT_TRUE(internal::SameBits(G, G_fresh));
        EXPECT_TRUE(internal::SameBits(Q_sym, Q_sym_fresh));
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 40);
  // A non-finite A is refused before any remembered term is looked at.
  Eigen::Matrix<double, 6, 6> A_nan = A;
  A_nan(3, 3) = std::numeric_limits<double>::quiet_NaN();
  Eigen::Matrix<double, 6, 6> G, Q_sym;
  const char* refused = internal::PrepareCare<6, 3>(A_nan, inputs[0].B, inputs[0].Q, inputs[0].R, G, Q_sym);
  EXPECT_NE(refused, nullptr);
}

}  // namespace
}  // namespace tumbledock::riccati
