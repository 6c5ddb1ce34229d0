// Reads a climate folder (docs/formats/climate.md): climate.toml and its CSV tables.
#pragma once

#include <array>
#include <string>

#include <Eigen/Dense>

#include "climate/climate.hpp"

namespace workability::climate {

/// The most sea states a climate may have: its dense transition matrix is then 8 MB, and the
/// job engine's cells grow with it (docs/formats/limits.md).
inline constexpr std::size_t max_sea_states = 1000;

[[nodiscard]] Climate read_climate(const std::string& folder);

/// A transition matrix CSV: header "state,1,2,...,n", one row per from-state, 1..n in order.
[[nodiscard]] Eigen::MatrixXd read_transition_matrix(const std::string& path);

/// Monthly matrices CSV: header "month,state,1,2,...,n", for each month 1..12 in order its
/// rows from-state 1..n in order (docs/formats/climate.md, "Monthly transition matrices").
[[nodiscard]] std::array<Eigen::MatrixXd, 12> read_monthly_transition_matrices(const std::string& path);

/// A scatter diagram CSV: header "<any>,tz1,tz2,..." (Tz labels), rows "hs, counts...".
/// hs_labels: "class-centre" or "class-upper"; tz labels are class centres.
[[nodiscard]] ScatterDiagram read_scatter(const std::string& path, const std::string& hs_labels,
                                          std::vector<std::string>& notes);

}  // namespace workability::climate
