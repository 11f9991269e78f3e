#pragma once
/// The unit of a table column (tabular/record_columns.h), for the HDF5 `units` attribute and the
/// docs. Our JSON names carry their unit in a suffix where it is not SI-obvious (MODEL.md:
/// `capture_time_s`, `misalignment_mm`, `final_rate_deg_s`); the journal's metrics named without
/// one are listed here with the unit they are written in (analysis/campaign.cpp, search/).
#include <string>

namespace tumbledock::tabular {

/// "N·m·s", "deg/s", ...; "-" for a dimensionless or unknown name (a count, a fraction, a flag).
/// Only the leaf's last path component counts ("metrics.capture_time_s" → "s"); an array
/// index ("[0]") is ignored.
std::string UnitOf(const std::string& column_name);

}  // namespace tumbledock::tabular
