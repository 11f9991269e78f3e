#include "boundary/point_record.h"

#include <cstdint>
#include <vector>

namespace tumbledock::boundary {
namespace {

using nlohmann::json;

json RootRecord(const RootResult& r) {
  json history = json::array();
  for (const RootEvaluation& e : r.history) history.push_back({e.x, e.f});
  return {{"status", static_cast<int>(r.status)}, {"root", r.root}, {"lower", r.lower},
          {"upper", r.upper}, {"f_root", r.f_root}, {"evaluations", r.evaluations},
          {"history", history}, {"message", r.message}};
}

RootResult RootFromRecord(const json& j) {
  RootResult r;
  r.status = static_cast<RootStatus>(j.at("status").get<int>());
  r.root = j.at("root").get<double>();
  r.lower = j.at("lower").get<double>();
  r.upper = j.at("upper").get<double>();
  r.f_root = j.at("f_root").get<double>();
  r.evaluations = j.at("evaluations").get<int>();
  for (const json& e : j.at("history")) r.history.push_back({e.at(0).get<double>(), e.at(1).get<double>()});
  r.message = j.at("message").get<std::string>();
  return r;
}

json SpinRecord(const SpinEvaluation& e) {
  return {{"spin", e.spin_deg_s}, {"peak", e.worst_peak}, {"saturated", e.saturated},
          {"simulations", e.simulations}, {"parameters", e.worst_parameters},
          {"stop_reason", e.stop_reason}, {"x", e.worst_x}, {"saturated_by", e.saturated_by}};
}

SpinEvaluation SpinFromRecord(const json& j) {
  SpinEvaluation e;
  e.spin_deg_s = j.at("spin").get<double>();
  e.worst_peak = j.at("peak").get<double>();
  e.saturated = j.at("saturated").get<bool>();
  e.simulations = j.at("simulations").get<long>();
  e.worst_parameters = j.at("parameters");
  e.stop_reason = j.at("stop_reason").get<std::string>();
  e.worst_x = j.at("x").get<std::vector<double>>();
  e.saturated_by = j.at("saturated_by").get<std::string>();
  return e;
}

}  // namespace

json PointRecord(const BoundaryPoint& p) {
  json evaluations = json::array();
  for (const SpinEvaluation& e : p.evaluations) evaluations.push_back(SpinRecord(e));
  json checks = json::array();
  for (const PointCheck& c : p.checks) {
    checks.push_back({{"spin", c.spin_deg_s}, {"outcome", SpinRecord(c.outcome)},
                      {"counterexample", c.counterexample}});
  }
  return {{"index", p.index}, {"coordinates", p.coordinates}, {"root", RootRecord(p.root)},
          {"evaluations", evaluations}, {"simulations", p.simulations}, {"error", p.error},
          {"checks", checks}, {"uncorrected_roots", p.uncorrected_roots}, {"round", p.round}};
}

BoundaryPoint PointFromRecord(const json& j) {
  BoundaryPoint p;
  p.index = j.at("index").get<long>();
  p.coordinates = j.at("coordinates").get<std::vector<double>>();
  p.root = RootFromRecord(j.at("root"));
  for (const json& e : j.at("evaluations")) p.evaluations.push_back(SpinFromRecord(e));
  p.simulations = j.at("simulations").get<long>();
  p.error = j.at("error").get<std::string>();
  for (const json& c : j.at("checks")) {
    p.checks.push_back({c.at("spin").get<double>(), SpinFromRecord(c.at("outcome")),
                        c.at("counterexample").get<bool>()});
  }
  p.uncorrected_roots = j.at("uncorrected_roots").get<std::vector<double>>();
  p.round = j.at("round").get<int>();
  return p;
}

json CaseRecord(const VerificationCase& c) {
  return {{"index", c.index}, {"coordinates", c.coordinates}, {"omega_fit", c.omega_fit},
          {"spin", c.spin_deg_s}, {"expected_saturated", c.expected_saturated},
          {"outcome", SpinRecord(c.outcome)}, {"correct", c.correct}, {"error", c.error}};
}

VerificationCase CaseFromRecord(const json& j) {
  VerificationCase c;
  c.index = j.at("index").get<long>();
  c.coordinates = j.at("coordinates").get<std::vector<double>>();
  c.omega_fit = j.at("omega_fit").get<double>();
  c.spin_deg_s = j.at("spin").get<double>();
  c.expected_saturated = j.at("expected_saturated").get<bool>();
  c.outcome = SpinFromRecord(j.at("outcome"));
  c.correct = j.at("correct").get<bool>();
  c.error = j.at("error").get<std::string>();
  return c;
}

std::string ToBytes(const json& record) {
  const std::vector<std::uint8_t> bytes = json::to_cbor(record);
  return std::string(bytes.begin(), bytes.end());
}

json FromBytes(const std::string& bytes) { return json::from_cbor(bytes); }

}  // namespace tumbledock::boundary
