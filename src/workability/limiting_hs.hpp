// Limiting significant wave heights: for each heading and wave period, the largest Hs at which
// each criterion (and the whole set) is met (docs/method.md sections 3-4).
//
// Linear responses scale with Hs at a fixed spectral shape, so one evaluation at Hs = 1 m gives
// the limit directly: Hs_lim = limit / statistic(Hs = 1 m). Responses that depend on the sea
// state (nonlinear roll damping, the moonpool) come through sea-state models and RAOs and are
// searched for by bisection on Hs, with a stated tolerance.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "response/rao_set.hpp"
#include "waves/sea_state.hpp"
#include "waves/spectrum.hpp"
#include "waves/statistics.hpp"
#include "workability/criteria.hpp"

namespace workability::operability {

struct LimitOptions {
  /// Spectral shape of the sea states (scatter diagrams are usually paired with Pierson-Moskowitz).
  waves::SpectrumShape shape = waves::SpectrumShape::pierson_moskowitz;
  double gamma = 3.3;  ///< JONSWAP peak enhancement [-] (JONSWAP only)
  /// What the period axis means (Tz for scatter diagrams).
  waves::PeriodKind period_kind = waves::PeriodKind::tz;
  /// Long-crested by default. With spreading, the RAO headings must cover 0..180 deg (a hull
  /// symmetric about its centre plane; directions are folded).
  waves::Spreading spreading{};
  /// Limits above this are reported as this value with status `capped` [m].
  double hs_max_m = 30.0;
  /// Points of the fine frequency grid on which |H|^2 (interpolated linearly from the RAO grid)
  /// meets the spectrum; the grid spans the RAO frequencies.
  int grid_points = 200;
  /// Bisection stops when the bracket on Hs is narrower than this [m] (sea-state-dependent responses).
  double hs_tolerance_m = 0.005;
  double g_m_s2 = 9.80665;
};

/// Messages naming field, value and rule; empty when valid.
[[nodiscard]] std::vector<std::string> validate(const LimitOptions& options);

enum class CellStatus { ok, capped, not_evaluated };
[[nodiscard]] const char* to_string(CellStatus s);

/// Messages raised while the sea-state-dependent responses ran, by kind (the text up to its
/// first digit): how many sea states gave one, and the first in full.
struct LimitDiagnostics {
  std::map<std::string, std::pair<int, std::string>> by_kind;
  void add(const std::string& message);
  void merge(const LimitDiagnostics& other);
};

/// A response whose statistic depends on the sea state, outside the linear RAOs: the moonpool
/// water column now; dynamic positioning and moored vessels in the time domain join it as
/// further models (docs/architecture.md, "Where new work goes"). The first model of a list that
/// handles a criterion gives its statistic; its limit is then searched by bisection on Hs.
class SeaStateModel {
 public:
  virtual ~SeaStateModel() = default;
  /// The criterion's statistic [SI] in the sea state (heading, spectrum at its Hs), or
  /// std::nullopt when this model does not handle the criterion. Messages (a fallback taken, a
  /// device saturated) are appended to `messages`.
  [[nodiscard]] virtual std::optional<double> statistic(const Criterion& criterion, double heading_rad,
                                                        const waves::Spectrum& spectrum,
                                                        std::vector<std::string>& messages) const = 0;
};
using SeaStateModels = std::vector<std::shared_ptr<const SeaStateModel>>;

/// A model from a function (for tests and small adapters).
[[nodiscard]] std::shared_ptr<const SeaStateModel> sea_state_model(
    std::function<std::optional<double>(const Criterion&, double heading_rad, const waves::Spectrum&)> statistic);

/// Sea-state-dependent RAOs (nonlinear roll damping, a U-tank): the RAO set linearised for the
/// given sea state, containing `heading_rad` among its headings, and the messages raised when it
/// was computed (none when it came from a cache). With it, every linear RAO criterion is
/// evaluated on the RAOs of the sea state, and its limit is found by the ratio iteration
/// Hs_{n+1} = Hs_n * limit / value(Hs_n) (exact in one step for a linear response), with
/// bisection as the fallback.
struct SeaStateRaoResult {
  response::RaoSet raos;
  std::vector<std::string> messages;
};
using SeaStateRaos = std::function<SeaStateRaoResult(double heading_rad, const waves::Spectrum&)>;

/// Each criterion's statistic in the sea states of a grid of headings and periods, by the route
/// the limit search takes (docs/method.md section 4): the first sea-state model that handles the
/// criterion; else, for a linear RAO response, the RAOs of the sea state when the vessel has
/// sea-state-dependent RAOs; else the linear RAOs, whose statistic scales with Hs. The fine
/// frequency grid, the unit-Hs spectra and the |H|^2 of every criterion and heading are made once.
class CriterionStatistics {
 public:
  /// Throws std::invalid_argument for invalid options, InputError for an RAO set of fewer than
  /// two frequencies.
  CriterionStatistics(const response::RaoSet& raos, const CriteriaSet& set, std::vector<double> heading_rad,
                      std::vector<double> period_s, const LimitOptions& options = {}, SeaStateModels models = {},
                      SeaStateRaos sea_state_raos = {});

  enum class Route { model, sea_state_raos, linear, none };
  /// The route of criterion ic at (ih, ip), and the model for Route::model (probed at Hs 1 m, as
  /// the search does; its messages are appended).
  [[nodiscard]] Route route(std::size_t ic, std::size_t ih, std::size_t ip, const SeaStateModel** model,
                            std::vector<std::string>& messages) const;
  /// The statistic [SI] by a known route at Hs [m]; the sea state's RAO messages go to `messages`.
  [[nodiscard]] double value(Route route, const SeaStateModel* model, std::size_t ic, std::size_t ih, std::size_t ip,
                             double hs_m, std::vector<std::string>& messages) const;
  /// The same, the route found first; std::nullopt when no route evaluates the criterion.
  [[nodiscard]] std::optional<double> value(std::size_t ic, std::size_t ih, std::size_t ip, double hs_m,
                                            std::vector<std::string>& messages) const;

  [[nodiscard]] const CriteriaSet& criteria() const { return set_; }
  [[nodiscard]] const response::RaoSet& raos() const { return raos_; }
  [[nodiscard]] const SeaStateModels& models() const { return models_; }
  [[nodiscard]] const SeaStateRaos& sea_state_raos() const { return sea_state_raos_; }
  [[nodiscard]] const std::vector<double>& heading_rad() const { return heading_rad_; }
  [[nodiscard]] const std::vector<double>& period_s() const { return period_s_; }
  [[nodiscard]] const LimitOptions& options() const { return options_; }
  /// The unit-Hs spectrum of period ip.
  [[nodiscard]] const waves::Spectrum& unit_spectrum(std::size_t ip) const { return unit_spectra_[ip]; }
  /// Share of the wave energy m0 outside the RAO frequency range, period ip [-].
  [[nodiscard]] double energy_outside_raos(std::size_t ip) const { return energy_outside_[ip]; }

 private:
  response::RaoSet raos_;
  CriteriaSet set_;
  std::vector<double> heading_rad_, period_s_;
  LimitOptions options_;
  SeaStateModels models_;
  SeaStateRaos sea_state_raos_;
  std::vector<double> fine_;
  waves::MomentWeights weights_;
  std::vector<waves::Spectrum> unit_spectra_;
  std::vector<Eigen::VectorXd> unit_density_;
  std::vector<double> energy_outside_;
  std::vector<Eigen::VectorXd> g_fine_;  // |H|^2 on the fine grid, [ic * nh + ih] (linear criteria)
};

/// Limiting Hs per heading x period x criterion. Storage [(ih * np + ip) * nc + ic].
struct LimitTable {
  std::vector<double> heading_rad;
  std::vector<double> period_s;           ///< the periods (meaning: options.period_kind)
  std::vector<std::string> criteria;      ///< criterion names, in the set's order
  std::vector<double> stop_hs_m;          ///< limiting Hs for the stop limits [m]
  std::vector<double> resume_hs_m;        ///< limiting Hs for the resume limits [m]
  std::vector<CellStatus> status;
  std::vector<std::string> status_reason; ///< per criterion: why it is not evaluated ("" if it is)
  /// Fraction of the wave energy m0 outside the RAO frequency range, per period [-]: the part
  /// of the sea the responses do not see. Reported in notes when above 1 %.
  std::vector<double> energy_outside_raos;
  /// What the sea-state-dependent responses said while the table was computed.
  LimitDiagnostics diagnostics;

  [[nodiscard]] std::size_t index(std::size_t ih, std::size_t ip, std::size_t ic) const {
    return (ih * period_s.size() + ip) * criteria.size() + ic;
  }
  /// The set's limit: the smallest over the evaluated criteria [m]; and which one governs.
  [[nodiscard]] double set_stop_hs_m(std::size_t ih, std::size_t ip) const;
  [[nodiscard]] double set_resume_hs_m(std::size_t ih, std::size_t ip) const;
  [[nodiscard]] std::size_t governing(std::size_t ih, std::size_t ip) const;
};

/// The limits for the given headings [rad] and periods [s]. Headings must lie within the RAO
/// set's heading range (RAOs are interpolated linearly; no extrapolation).
[[nodiscard]] LimitTable limiting_hs(const response::RaoSet& raos, const operability::CriteriaSet& set,
                                     const std::vector<double>& heading_rad, const std::vector<double>& period_s,
                                     const LimitOptions& options = {}, const SeaStateModels& models = {},
                                     const SeaStateRaos& sea_state_raos = {});

}  // namespace workability::operability
