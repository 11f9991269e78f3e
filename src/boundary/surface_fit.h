#pragma once
/// Least-squares fits (Ceres) of a boundary ω_crit(z) over D coordinates z, with the
/// coefficients' covariance, residuals and k-fold cross-validation.
///
/// Models (θ the coefficients, ẑ_j = 2·(z_j − min_j)/(max_j − min_j) − 1 ∈ [−1, 1]):
///  - polynomial, total degree p: ω(z) = Σ_{|α| ≤ p} θ_α·Π_j ẑ_j^{α_j}, C(D + p, p) coefficients
///    (monomials in graded lexicographic order, the constant first), optionally with a cap on each
///    coordinate's exponent (max_exponents);
///  - tracking_plus_misalignment (physics, see docs/boundary.md): the wheels' peak is the larger
///    of two peaks. Early, the attitude acquisition overshoots the tracking momentum: a·I·ω
///    (a ≥ 1; a chaser that ends up turning with the debris stores |I_C·w_DI| ≤ I·ω). Late, the
///    settled tracking momentum I·ω plus the misalignment's secular load b·d·ω² (the centripetal
///    thrust ∝ ω² acting d off the centre of mass over an approach of fixed length). Both carry
///    the approach's own load c·d whatever the spin (the impulse m·Δv that cancels the initial
///    relative velocity acts d off the centre of mass: |d × m·Δv| ≤ d·100 N·s here). With
///    H' = H_max − c·d the first to reach H' sets
///         ω_crit = min(H'/(a·I), 2·H' / (I + √(I² + 4·b·d·H')))   [rad/s, reported in deg/s]
///    (the cancellation-free root; d = 0 gives the acquisition bound H_max/(a·I); H' ≤ 0 gives
///    0). a and b are modulated by the coordinates other than the misalignment (d in mm, from
///    its coordinate, or fixed): a = a₀ + Σ_j Σ_{p=1..P_j} a_{j,p}·ẑ_j^p, b likewise, with P_j
///    the coordinate's modulation degree (max_exponents; default 1, 0: not modulated).
///    Coefficients: a₀, b₀ [N·m·s/(mm·(rad/s)²)], c₀ [N·m·s/mm], then a_{j,p}, b_{j,p} for each
///    other coordinate j and power p. a is determined only by points where the acquisition peak
///    is the larger (d ≈ 0): without them its covariance is rank-deficient (said so).
/// Residuals r_i = ω_model(z_i) − ω_i in the data's unit (deg/s), with an optional robust loss
/// (Huber or Cauchy, scale δ in that unit). Covariance: ceres::Covariance (J^T J)⁻¹ at the
/// solution, scaled by the residual variance s² = Σ r_i² / (n − P) (the noise level is not known a
/// priori). Cross-validation: the points are split into k folds by a seeded permutation (so a
/// grid's rows do not fall into one fold); each fold is predicted by a fit to the other k − 1;
/// cv_rms = √(mean of the squared held-out errors).
#include <Eigen/Dense>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace tumbledock::boundary {

/// The highest power of a coordinate that modulates the physical model's a and b.
inline constexpr int kMaxModulationDegree = 3;
/// The highest total degree of the polynomial surface (its monomials are built up to it).
inline constexpr int kMaxPolynomialDegree = 12;

enum class SurfaceModelKind { kPolynomial, kTrackingPlusMisalignment };
const char* ToString(SurfaceModelKind kind);
enum class LossKind { kSquared, kHuber, kCauchy };
const char* ToString(LossKind kind);

struct CoordinateRange {
  std::string name;
  double min = 0.0;
  double max = 1.0;  ///< > min
};

struct SurfaceModelSpec {
  SurfaceModelKind kind = SurfaceModelKind::kPolynomial;
  int degree = 2;                         ///< polynomial: total degree (≥ 0)
  /// polynomial: per-coordinate cap on the exponent (empty, or −1 for a coordinate: only the total
  /// degree limits it). E.g. degree 7 with caps {6, 1}: degree 6 in the misalignment, linear in R̃
  /// (a boundary that drops steeply in one coordinate and barely moves in the other).
  /// tracking_plus_misalignment: the degree (0..kMaxModulationDegree) of the polynomial in a
  /// coordinate that modulates a and b (−1 or empty: 1; the misalignment's entry is unused).
  std::vector<int> max_exponents;
  std::vector<CoordinateRange> coordinates;
  // tracking_plus_misalignment:
  int misalignment_coordinate = -1;       ///< index of d [mm] in z; −1: d fixed
  double fixed_misalignment_mm = 0.0;     ///< d when no coordinate gives it [mm]
  double wheel_momentum_max = 1.0;        ///< H_max [N·m·s]
  double chaser_inertia = 1.0;            ///< I: the largest principal moment of I_C [kg·m²]
  /// Number of coefficients P of the model.
  int CoefficientCount() const;
  /// Names of the coefficients, in order ("1", "z0^2*z1", ...; "a0", "b0", "a_<name>", ...).
  std::vector<std::string> CoefficientNames() const;
};

struct FitSettings {
  LossKind loss = LossKind::kSquared;
  double loss_scale = 1.0;     ///< δ of the robust loss [deg/s]
  int cv_folds = 5;            ///< k (≥ 2; 0 or 1: no cross-validation)
  std::uint64_t seed = 1;      ///< fold assignment
  int max_iterations = 200;    ///< Ceres
};

struct SurfaceFit {
  SurfaceModelSpec model;
  Eigen::VectorXd coefficients;
  std::vector<std::string> coefficient_names;
  std::optional<Eigen::MatrixXd> covariance;  ///< none: rank-deficient or n ≤ P
  double residual_sigma = 0.0;  ///< s = √(Σr²/(n − P)) [deg/s] (0 when n ≤ P)
  double rms_residual = 0.0;    ///< √(Σr²/n) [deg/s]
  double max_residual = 0.0;    ///< max |r_i| [deg/s]
  std::optional<double> cv_rms;  ///< [deg/s]; none when not computed or a fold could not fit
  int cv_folds = 0;
  std::string cv_message;
  int points = 0;
  bool converged = false;       ///< Ceres' termination was CONVERGENCE
  int iterations = 0;
  std::string termination;      ///< Ceres' termination type and message
  std::string covariance_message;
};

/// The model's value [deg/s] at coordinates z (size D) with coefficients θ; NaN where the
/// physical model is undefined (negative discriminant or denominator).
double PredictSurface(const SurfaceModelSpec& model, const Eigen::VectorXd& coefficients,
                      const std::vector<double>& z);

/// Fits ω_i [deg/s] at points z_i. Throws std::invalid_argument when the model is malformed
/// (degree < 0, empty or reversed ranges, no misalignment for the physical model) or when there
/// are fewer points than coefficients.
SurfaceFit FitSurface(const SurfaceModelSpec& model, const std::vector<std::vector<double>>& z,
                      const std::vector<double>& omega, const FitSettings& settings = {});

}  // namespace tumbledock::boundary
