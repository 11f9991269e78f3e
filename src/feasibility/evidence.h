#pragma once
/// The body of evidence of a feasibility study: one record per closed-loop run of its parts, from
/// the parts' typed outcomes (in memory), and the one place the requirement table, the wheel
/// recommendation and the quality gates take their numbers from.
///
/// Sources and what each record knows (every part runs with the actuator limits lifted, so the
/// peaks are demands: a limited run equals the lifted one until it first touches a limit):
///   nominal     the run's metrics                     all quantities
///   montecarlo  each case's record (cases.jsonl line) all quantities
///   worstcase   each evaluation (evaluations.jsonl)   wheel momentum and torque, capture
///   sizing      each evaluation (evaluations.jsonl)   (search points carry no thrust or delta-v)
/// The boundary part's runs are not evidence of the mission's demand: they sit at spins outside
/// the mission's set (the boundary searches the spin), keep the envelope on and stop at the first
/// saturation, and their records carry no capture outcome. They are counted, not used.
///
/// Units: SI (N·m·s, N·m, N, m/s, s). The wheel momentum is the study envelope's measure:
/// |h_w| for the ball, max_i |h_w,i| for the box (MODEL.md).
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "sim/simulation.h"

namespace tumbledock::feasibility {

struct EvidenceRecord {
  std::string source;              ///< part: nominal, montecarlo, worstcase, sizing
  std::string label;               ///< "montecarlo case 9", "worstcase evaluation 12"
  nlohmann::json parameters = nlohmann::json::object();  ///< named values applied ({} nominal)
  std::string status;              ///< sim::RunStatus name ("ok", "not_captured", ...)
  bool captured = false;
  std::optional<double> capture_time;         ///< [s], when captured
  std::string not_captured_reason;            ///< "" when captured
  /// The run's diagnosis reason (sim/run_diagnosis.h name: thrust_limit, time_limit_converging,
  /// ...) when it did not capture; "" when captured or when the source carries none (a search
  /// evaluation without it, an old journal).
  std::string diagnosis_reason;
  std::optional<double> peak_wheel_momentum;  ///< envelope measure, envelope lifted [N·m·s]
  std::optional<double> peak_wheel_torque;    ///< max_i |τ_w,i| [N·m]
  std::optional<double> peak_thrust;          ///< max_i |F_C,i| [N]; unknown for search points
  std::optional<double> delta_v;              ///< ∫|F|/m dt [m/s]; unknown for search points
  bool numerical_failure = false;             ///< Riccati failure or divergence
  long riccati_failures = 0;                  ///< steps without a stabilising solution
  nlohmann::json ToJson() const;
};

/// Why a run did not capture, from its status: "time limit" (not_captured), "no stabilising
/// Riccati solution", "diverged", "runaway (stopped above the wheel-momentum cap)".
std::string NotCapturedReason(const std::string& status, bool runaway);

/// A run's metrics (the nominal part; a rerun campaign case).
EvidenceRecord FromRunMetrics(const sim::RunMetrics& metrics, const std::string& source,
                              bool box_envelope);
/// One campaign record as its journal line holds it ({index, status, parameters, metrics}).
EvidenceRecord FromCampaignRecord(const nlohmann::json& record, const std::string& source,
                                  bool box_envelope);
/// One search evaluation as evaluations.jsonl holds it (search::Evaluation with its
/// PointOutcome detail; peak_demanded_wheel_momentum is already the envelope measure).
EvidenceRecord FromSearchEvaluation(const nlohmann::json& evaluation, const std::string& source);

}  // namespace tumbledock::feasibility
