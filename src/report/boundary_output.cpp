// report.json's boundary result (schemas/report.schema.json, boundary_result); the figures are
// in boundary_figures.cpp.
#include <algorithm>
#include <cmath>

#include "report/boundary_output.h"
#include "analysis/json_values.h"
#include "report/boundary_check_output.h"

namespace tumbledock::report {

// This file formats a boundary run: its types are read unqualified.
using namespace tumbledock::boundary;

namespace {

using nlohmann::json;

using analysis::NumberOrNull;
using analysis::ValueOrNull;

json Coordinates(const boundary::BoundarySpec& b, const std::vector<double>& z) {
  json o = json::object();
  for (std::size_t j = 0; j < b.coordinates.size() && j < z.size(); ++j) o[b.coordinates[j].name] = z[j];
  return o;
}

json FitJson(const boundary::BoundarySpec& b, const BoundaryRun& run) {
  json f = {{"model", ToString(b.fit.model)},
            {"loss", ToString(b.fit.loss)},
            {"loss_scale_deg_s", b.fit.loss_scale},
            {"exclude_below_deg_s", b.fit.exclude_below_deg_s},
            {"message", run.fit_message}};
  if (b.fit.model == SurfaceModelKind::kPolynomial) f["degree"] = b.fit.degree;
  // Polynomial: exponent caps; physical model: modulation degrees (study/boundary_spec.h).
  if (!b.fit.max_exponents.empty()) {
    json caps = json::object();
    for (std::size_t j = 0; j < b.coordinates.size(); ++j) {
      if (b.fit.max_exponents[j] >= 0) caps[b.coordinates[j].name] = b.fit.max_exponents[j];
    }
    f["degrees"] = caps;
  }
  if (!run.fit) {
    f.update({{"status", "not_fitted"}, {"coefficient_names", json::array()},
              {"coefficients", json::array()}, {"covariance", nullptr},
              {"standard_errors", nullptr}, {"rms_residual", nullptr}, {"max_residual", nullptr},
              {"cv_rms", nullptr}});
    return f;
  }
  const SurfaceFit& fit = *run.fit;
  json coefficients = json::array(), names = json::array(), errors = nullptr, cov = nullptr;
  for (int k = 0; k < fit.coefficients.size(); ++k) {
    coefficients.push_back(fit.coefficients[k]);
    names.push_back(fit.coefficient_names[static_cast<std::size_t>(k)]);
  }
  if (fit.covariance) {
    cov = json::array();
    errors = json::array();
    for (int i = 0; i < fit.covariance->rows(); ++i) {
      json row = json::array();
      for (int j = 0; j < fit.covariance->cols(); ++j) row.push_back((*fit.covariance)(i, j));
      cov.push_back(row);
      errors.push_back(std::sqrt(std::max(0.0, (*fit.covariance)(i, i))));
    }
  }
  f.update({{"status", "fitted"},
            {"coefficient_names", names},
            {"coefficients", coefficients},
            {"covariance", cov},
            {"covariance_message", fit.covariance_message},
            {"standard_errors", errors},
            {"residual_sigma", fit.residual_sigma},
            {"rms_residual", fit.rms_residual},
            {"max_residual", NumberOrNull(fit.max_residual)},
            {"cv_rms", ValueOrNull(fit.cv_rms)},
            {"cv_folds", fit.cv_folds},
            {"cv_message", fit.cv_message},
            {"points", fit.points},
            {"converged", fit.converged},
            {"iterations", fit.iterations},
            {"termination", fit.termination}});
  return f;
}

}  // namespace

json BoundaryResultJson(const boundary::BoundaryJob& s, const BoundaryRun& run, const json& files) {
  const boundary::BoundarySpec& b = s.boundary;
  json coords = json::array();
  for (const boundary::BoundaryCoordinate& c : b.coordinates) {
    coords.push_back({{"name", c.name}, {"min", c.min}, {"max", c.max}});
  }
  json points = json::array();
  for (const BoundaryPoint& p : run.points) {
    json history = json::array();
    for (const SpinEvaluation& e : p.evaluations) history.push_back(SpinEvaluationJson(e));
    json o = {{"index", p.index},
              {"coordinates", Coordinates(b, p.coordinates)},
              {"omega_crit", p.HasRoot() ? json(p.root.root) : json(nullptr)},
              {"status", p.error.empty() ? ToString(p.root.status) : "error"},
              {"message", p.error.empty() ? p.root.message : p.error},
              {"spin_evaluations", p.root.evaluations},
              {"simulations", p.simulations},
              {"fitted", p.HasRoot() && p.root.root >= b.fit.exclude_below_deg_s},
              {"added_in_round", p.round},
              {"history", history}};
    if (p.HasRoot()) {
      o["bracket_deg_s"] = {p.root.lower, p.root.upper};
      if (run.fit) {
        o["omega_fit"] = NumberOrNull(PredictSurface(run.fit->model, run.fit->coefficients, p.coordinates));
      }
    }
    if (!p.checks.empty()) o["check"] = PointCheckJson(p);
    if (p.error.empty() && (p.root.status == RootStatus::kBelowRange ||
                            p.root.status == RootStatus::kAboveRange)) {
      o["censored_at_deg_s"] = p.root.root;
    }
    points.push_back(o);
  }
  const VerificationRound& final_round = run.Verification();
  json cases = json::array();
  for (const VerificationCase& c : final_round.cases) {
    json o = {{"index", c.index},
              {"coordinates", Coordinates(b, c.coordinates)},
              {"omega_fit", NumberOrNull(c.omega_fit)},
              {"spin_deg_s", NumberOrNull(c.spin_deg_s)},
              {"side", c.expected_saturated ? "outside" : "inside"},
              {"expected_saturated", c.expected_saturated}};
    if (c.error.empty()) {
      o.update({{"saturated", c.outcome.saturated},
                {"worst_peak_wheel_momentum", NumberOrNull(c.outcome.worst_peak)},
                {"simulations", c.outcome.simulations},
                {"correct", c.correct}});
    } else {
      o["error"] = c.error;
    }
    cases.push_back(o);
  }
  json rounds = json::array();
  for (const VerificationRound& v : run.verification_rounds) {
    long simulations = 0;
    for (const VerificationCase& c : v.cases) simulations += c.outcome.simulations;
    rounds.push_back({{"round", v.round},
                      {"fitted_points", v.fitted_points},
                      {"fit_rms_residual", v.fit_rms},
                      {"fit_cv_rms", ValueOrNull(v.fit_cv_rms)},
                      {"runs", v.ran},
                      {"correct", v.correct},
                      {"correct_fraction", NumberOrNull(v.CorrectFraction())},
                      {"points_added", v.points_added},
                      {"simulations", simulations}});
  }
  json verification = {{"points", b.verification.points},
                       {"inside_factor", b.verification.inside_factor},
                       {"outside_factor", b.verification.outside_factor},
                       {"min_spin_deg_s", b.verification.min_spin_deg_s},
                       {"refinement_rounds", b.verification.refinement_rounds},
                       {"round", final_round.round},
                       {"candidates_drawn", final_round.drawn},
                       {"skipped_low_spin", final_round.skipped_low_spin},
                       {"runs", final_round.ran},
                       {"correct", final_round.correct},
                       {"correct_fraction", NumberOrNull(final_round.CorrectFraction())},
                       {"message", final_round.message},
                       {"rounds", rounds},
                       {"cases", cases}};
  long with_root = 0, censored = 0, failed = 0;
  for (const BoundaryPoint& p : run.points) {
    if (p.HasRoot()) ++with_root;
    else if (p.error.empty() && p.root.status != RootStatus::kNonFinite &&
             p.root.status != RootStatus::kMaxEvaluations) ++censored;
    else ++failed;
  }
  return {{"boundary",
           {{"coordinates", coords},
            {"design", boundary::ToString(b.design)},
            {"planned_points", b.points},
            {"points_with_root", with_root},
            {"censored_points", censored},
            {"failed_points", failed},
            {"wheel_momentum_max_Nms", b.wheel_momentum_max},
            {"stop_above_wheel_momentum_Nms", b.wheel_momentum_max * (1.0 + b.stop_margin)},
            {"physical_bound_deg_s", run.physical_bound_deg_s},
            {"definition",
             "omega_crit: the debris spin [deg/s] at which the worst case over the search set "
             "(envelope lifted) first demands more than H_max; acceptable: spin < omega_crit"}}},
          {"points", points},
          {"fit", FitJson(b, run)},
          {"verification", verification},
          {"independent_check", IndependentCheckJson(s, run)},
          {"simulations", run.simulations},
          {"wall_time_s", run.wall_time},
          {"units", {{"omega_crit", "deg/s"}, {"coefficients", "deg/s per monomial (polynomial); a0 [-], b0 [N m s/(mm (rad/s)^2)] (tracking_plus_misalignment)"},
                     {"residuals", "deg/s"}, {"worst_peak_wheel_momentum", "N m s"}}},
          {"files", files}};
}

}  // namespace tumbledock::report
