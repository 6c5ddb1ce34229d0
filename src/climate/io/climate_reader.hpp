// Reads a climate folder (docs/formats/climate.md): climate.toml and its CSV tables.
#pragma once

#include <array>
#include <optional>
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

/// The Hs label convention a scatter CSV states itself, in the first cell of its header:
/// `hs_upper_m` (as climate-from-series writes it) is "class-upper", `hs_centre_m` or
/// `hs_center_m` "class-centre"; any other cell states none (docs/formats/climate.md, "scatter.csv").
[[nodiscard]] std::optional<std::string> stated_hs_labels(const std::string& first_header_cell);

/// A scatter CSV whose Hs label convention comes from the file when its header states one, else
/// from `hs_labels` (an option named `option`). A file that states one and an option that says
/// the other are refused, and so is a file that states none without the option: the convention is
/// never assumed (docs/formats/limits.md, "The scatter diagram's Hs labels").
[[nodiscard]] ScatterDiagram read_scatter_stated(const std::string& path, const std::optional<std::string>& hs_labels,
                                                 const std::string& option, std::vector<std::string>& notes);

}  // namespace workability::climate
