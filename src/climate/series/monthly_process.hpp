// Seasonal sea-state processes: one transition matrix per calendar month, switched at month
// boundaries. The year is a 365-day year starting 1 January 00:00 UTC; the matrix
// that moves the state from step t to t + 1 is the one of the month in which step t begins.
// Leap days are not modelled (a 366th day would shift the boundaries by at most a day).
#pragma once

#include <array>
#include <cstddef>
#include <string>

#include <Eigen/Dense>

#include "climate/markov_chain.hpp"

namespace workability::climate {

struct MonthlyChains {
  double time_step_h = 0.0;                     ///< dt [h]; 8760 h must be a whole number of steps
  std::array<Eigen::MatrixXd, 12> transition;   ///< [m - 1]: month m, all n x n row-stochastic
  std::string origin;                           ///< where they came from (file, estimator)
};

/// Steps of a 365-day year; throws InputError naming `source` when 8760 h / dt is not whole.
[[nodiscard]] std::size_t steps_per_year(double time_step_h, const std::string& source);

/// The step of the year (0-based) at 00:00 on `day` of `month` (1..12).
[[nodiscard]] std::size_t step_of_year(double time_step_h, unsigned month, unsigned day);

/// The seasonal process started at 00:00 on `day` (1..days of the month) of `start_month`.
[[nodiscard]] SeaStateProcess monthly_process(const MonthlyChains& chains, unsigned start_month, unsigned day = 1);

/// Days of `month` in a 365-day year.
[[nodiscard]] unsigned days_in_month(unsigned month);

}  // namespace workability::climate
