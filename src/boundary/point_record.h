#pragma once
/// The exact record of a boundary point and of a verification case: every field, every double
/// bit for bit (CBOR keeps NaN and infinities, which JSON text turns into null). How a point's
/// or a case's result crosses MPI ranks (engine/batch.h, "Ranks"); the report's JSON is written
/// elsewhere (report/boundary_*), for people and schemas.
#include <nlohmann/json.hpp>
#include <string>

#include "boundary/boundary_study.h"

namespace tumbledock::boundary {

nlohmann::json PointRecord(const BoundaryPoint& p);
BoundaryPoint PointFromRecord(const nlohmann::json& j);

nlohmann::json CaseRecord(const VerificationCase& c);
VerificationCase CaseFromRecord(const nlohmann::json& j);

/// A record as bytes and back (CBOR); FromBytes throws nlohmann::json::exception on bad bytes.
std::string ToBytes(const nlohmann::json& record);
nlohmann::json FromBytes(const std::string& bytes);

}  // namespace tumbledock::boundary
