#include "workability/limiting_hs.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "core/error.hpp"
#include "response/rao_interpolation.hpp"

namespace workability::operability {

const char* to_string(CellStatus s) {
  switch (s) {
    case CellStatus::ok: return "ok";
    case CellStatus::capped: return "capped";
    case CellStatus::not_evaluated: return "not evaluated";
  }
  return "?";
}

std::vector<std::string> validate(const LimitOptions& o) {
  std::vector<std::string> e;
  if (!(o.hs_max_m > 0.0)) e.push_back(fmt::format("hs_max_m = {} violates: > 0", o.hs_max_m));
  if (o.grid_points < 20) e.push_back(fmt::format("grid_points = {} violates: >= 20", o.grid_points));
  if (!(o.hs_tolerance_m > 0.0)) e.push_back(fmt::format("hs_tolerance_m = {} violates: > 0", o.hs_tolerance_m));
  for (const auto& m : waves::validate(o.spreading)) e.push_back(m);
  // The spectrum's own rule for its shape parameters (gamma), checked once here rather than
  // at the first sea state.
  waves::SpectrumParameters shape;
  shape.shape = o.shape;
  shape.gamma = o.gamma;
  for (const auto& m : waves::validate(shape)) e.push_back(m);
  return e;
}

double LimitTable::set_stop_hs_m(std::size_t ih, std::size_t ip) const {
  double m = std::numeric_limits<double>::infinity();
  for (std::size_t ic = 0; ic < criteria.size(); ++ic)
    if (status[index(ih, ip, ic)] != CellStatus::not_evaluated) m = std::min(m, stop_hs_m[index(ih, ip, ic)]);
  return m;
}

double LimitTable::set_resume_hs_m(std::size_t ih, std::size_t ip) const {
  double m = std::numeric_limits<double>::infinity();
  for (std::size_t ic = 0; ic < criteria.size(); ++ic)
    if (status[index(ih, ip, ic)] != CellStatus::not_evaluated) m = std::min(m, resume_hs_m[index(ih, ip, ic)]);
  return m;
}

std::size_t LimitTable::governing(std::size_t ih, std::size_t ip) const {
  std::size_t best = criteria.size();
  for (std::size_t ic = 0; ic < criteria.size(); ++ic) {
    if (status[index(ih, ip, ic)] == CellStatus::not_evaluated) continue;
    if (best == criteria.size() || stop_hs_m[index(ih, ip, ic)] < stop_hs_m[index(ih, ip, best)]) best = ic;
  }
  return best;
}

namespace {

// Linear interpolation of columns of a (nw x nb) matrix given on `omega` onto `fine`.
Eigen::VectorXd interpolate_column(const std::vector<double>& omega, const Eigen::VectorXd& values,
                                   const std::vector<double>& fine) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(fine.size()));
  std::size_t j = 0;
  for (std::size_t i = 0; i < fine.size(); ++i) {
    while (j + 2 < omega.size() && fine[i] > omega[j + 1]) ++j;
    const double t = std::clamp((fine[i] - omega[j]) / (omega[j + 1] - omega[j]), 0.0, 1.0);
    out(static_cast<Eigen::Index>(i)) = (1.0 - t) * values(static_cast<Eigen::Index>(j)) + t * values(static_cast<Eigen::Index>(j + 1));
  }
  return out;
}

// Bisection for the Hs at which an increasing response reaches `limit`.
double search_limit(const std::function<double(double)>& value_at, double limit, double hs_max, double tol,
                    CellStatus& status) {
  if (value_at(hs_max) <= limit) {
    status = CellStatus::capped;
    return hs_max;
  }
  double lo = 0.0, hi = hs_max;
  while (hi - lo > tol) {
    const double mid = 0.5 * (lo + hi);
    (value_at(mid) <= limit ? lo : hi) = mid;
  }
  status = CellStatus::ok;
  return lo;  // the largest Hs known to satisfy the limit
}

// The Hs at which value(Hs) = limit for a response that is close to linear in Hs:
// Hs <- Hs * limit / value(Hs), which is exact in one step for a linear response; bisection
// takes over if the iteration does not settle within 30 steps.
double ratio_iteration(const std::function<double(double)>& value_at, double limit, double hs_max, double tol,
                       CellStatus& status) {
  double hs = 1.0;
  for (int i = 0; i < 30; ++i) {
    const double v = value_at(hs);
    if (!(v > 0.0)) break;
    const double next = std::min(hs * limit / v, hs_max);
    if (std::abs(next - hs) < tol) {
      if (next >= hs_max && value_at(hs_max) <= limit) {
        status = CellStatus::capped;
        return hs_max;
      }
      status = CellStatus::ok;
      return next;
    }
    hs = next;
  }
  return search_limit(value_at, limit, hs_max, tol, status);
}

}  // namespace

namespace {

// Numbers vary from sea state to sea state, so a message's kind is its text up to the first digit.
std::string kind_of(const std::string& message) { return message.substr(0, message.find_first_of("0123456789")); }

}  // namespace

void LimitDiagnostics::add(const std::string& message) {
  // The first full message of a kind is kept as the example.
  auto& entry = by_kind[kind_of(message)];
  if (entry.first == 0) entry.second = message;
  ++entry.first;
}

void LimitDiagnostics::merge(const LimitDiagnostics& other) {
  for (const auto& [kind, entry] : other.by_kind) {
    auto& mine = by_kind[kind];
    if (mine.first == 0) mine.second = entry.second;
    mine.first += entry.first;
  }
}

namespace {

class FunctionModel final : public SeaStateModel {
 public:
  explicit FunctionModel(std::function<std::optional<double>(const Criterion&, double, const waves::Spectrum&)> f)
      : f_(std::move(f)) {}
  std::optional<double> statistic(const Criterion& c, double heading, const waves::Spectrum& s,
                                  std::vector<std::string>&) const override {
    return f_(c, heading, s);
  }

 private:
  std::function<std::optional<double>(const Criterion&, double, const waves::Spectrum&)> f_;
};

}  // namespace

std::shared_ptr<const SeaStateModel> sea_state_model(
    std::function<std::optional<double>(const Criterion&, double, const waves::Spectrum&)> statistic) {
  return std::make_shared<FunctionModel>(std::move(statistic));
}

CriterionStatistics::CriterionStatistics(const response::RaoSet& raos, const CriteriaSet& set,
                                         std::vector<double> heading_rad, std::vector<double> period_s,
                                         const LimitOptions& options, SeaStateModels models, SeaStateRaos sea_state_raos)
    : raos_(raos), set_(set), heading_rad_(std::move(heading_rad)), period_s_(std::move(period_s)), options_(options),
      models_(std::move(models)), sea_state_raos_(std::move(sea_state_raos)) {
  for (const auto& e : validate(options)) throw std::invalid_argument(e);
  if (raos.frequency_count() < 2) throw InputError(raos.source, "", "the RAO set needs at least two frequencies");
  // The fine grid spans the RAO frequencies; the spectrum outside them is not seen.
  const double w0 = raos.omega_rad_s.front(), w1 = raos.omega_rad_s.back();
  fine_.resize(static_cast<std::size_t>(options.grid_points));
  for (std::size_t i = 0; i < fine_.size(); ++i)
    fine_[i] = w0 * std::pow(w1 / w0, static_cast<double>(i) / static_cast<double>(fine_.size() - 1));
  weights_ = waves::moment_weights(fine_);

  // Unit-Hs spectra per period, and the share of their energy the RAO range misses.
  const auto wide = waves::frequency_grid({0.02, 40.0, 2000});
  const waves::MomentWeights wide_weights = waves::moment_weights(wide);
  for (double period : period_s_) {
    waves::SpectrumParameters p;
    p.shape = options.shape;
    p.gamma = options.gamma;
    p.hs_m = 1.0;
    p.period_s = period;
    p.period_kind = options.period_kind;
    const waves::Spectrum sp = waves::make_spectrum(p, fmt::format("sea state with period {} s", period));
    unit_spectra_.push_back(sp);
    unit_density_.push_back(waves::density(sp, fine_));
    const double inside = waves::moments(weights_, unit_density_.back()).m0;
    const double total = waves::moments(wide_weights, waves::density(sp, wide)).m0;
    energy_outside_.push_back(std::max(0.0, 1.0 - inside / total));
  }

  // RAOs at the requested headings (long-crested), or the RAO grid with folded spreading weights;
  // |H|^2 along the fine grid per criterion and heading (spread over directions if asked).
  const bool spread = options.spreading.kind != waves::SpreadingKind::long_crested;
  const response::RaoSet at_headings = spread ? raos : response::interpolate(raos, {}, heading_rad_);
  const std::size_t nh = heading_rad_.size();
  g_fine_.resize(set_.criteria.size() * nh);
  for (std::size_t ic = 0; ic < set_.criteria.size(); ++ic) {
    const Criterion& c = set_.criteria[ic];
    if (!is_linear_rao_response(c.response)) continue;
    const Eigen::MatrixXd h2 = transfer_function_squared(c, at_headings, options.g_m_s2);
    for (std::size_t ih = 0; ih < nh; ++ih) {
      Eigen::VectorXd g_coarse;
      if (spread) {
        const auto w = waves::folded_direction_weights(options.spreading, heading_rad_[ih], raos.heading_rad);
        g_coarse = waves::spread_rao_squared(h2, w);
      } else {
        g_coarse = h2.col(static_cast<Eigen::Index>(ih));
      }
      g_fine_[ic * nh + ih] = interpolate_column(raos.omega_rad_s, g_coarse, fine_);
    }
  }
}

CriterionStatistics::Route CriterionStatistics::route(std::size_t ic, std::size_t ih, std::size_t ip,
                                                      const SeaStateModel** model, std::vector<std::string>& messages) const {
  const Criterion& c = set_.criteria[ic];
  *model = nullptr;
  // The first sea-state model that handles the criterion gives its statistic.
  for (const auto& m : models_)
    if (m && m->statistic(c, heading_rad_[ih], waves::with_hs(unit_spectra_[ip], 1.0), messages)) {
      *model = m.get();
      return Route::model;
    }
  if (!is_linear_rao_response(c.response)) return Route::none;
  return sea_state_raos_ ? Route::sea_state_raos : Route::linear;
}

double CriterionStatistics::value(Route route, const SeaStateModel* model, std::size_t ic, std::size_t ih, std::size_t ip,
                                  double hs, std::vector<std::string>& messages) const {
  const Criterion& c = set_.criteria[ic];
  switch (route) {
    case Route::model: return *model->statistic(c, heading_rad_[ih], waves::with_hs(unit_spectra_[ip], hs), messages);
    case Route::sea_state_raos: {
      // RAOs of the sea state: evaluate the criterion on them at this heading.
      const waves::Spectrum sp = waves::with_hs(unit_spectra_[ip], hs);
      const SeaStateRaoResult result = sea_state_raos_(heading_rad_[ih], sp);
      messages.insert(messages.end(), result.messages.begin(), result.messages.end());
      const response::RaoSet& r = result.raos;
      std::size_t jb = r.heading_count();
      for (std::size_t b = 0; b < r.heading_count(); ++b)
        if (std::abs(r.heading_rad[b] - heading_rad_[ih]) < 1e-6) jb = b;
      if (jb == r.heading_count()) throw std::logic_error("sea-state RAOs lack the requested heading");
      Eigen::VectorXd g(static_cast<Eigen::Index>(r.frequency_count()));
      for (std::size_t iw = 0; iw < r.frequency_count(); ++iw)
        g(static_cast<Eigen::Index>(iw)) = std::norm(transfer_function(c, r, iw, jb, options_.g_m_s2));
      const Eigen::VectorXd gf = interpolate_column(r.omega_rad_s, g, fine_);
      const waves::SpectralMoments m = waves::response_moments(weights_, gf, waves::density(sp, fine_));
      return m.m0 > 0.0 ? waves::statistic_value(c.statistic, m) : 0.0;
    }
    case Route::linear: {
      // The statistic scales with Hs at a fixed spectral shape: evaluate at 1 m.
      const waves::SpectralMoments m =
          waves::response_moments(weights_, g_fine_[ic * heading_rad_.size() + ih], unit_density_[ip]);
      return hs * (m.m0 > 0.0 ? waves::statistic_value(c.statistic, m) : 0.0);
    }
    case Route::none: break;
  }
  throw std::logic_error("CriterionStatistics::value: no route");
}

std::optional<double> CriterionStatistics::value(std::size_t ic, std::size_t ih, std::size_t ip, double hs,
                                                 std::vector<std::string>& messages) const {
  const SeaStateModel* model = nullptr;
  const Route r = route(ic, ih, ip, &model, messages);
  if (r == Route::none) return std::nullopt;
  return value(r, model, ic, ih, ip, hs, messages);
}

LimitTable limiting_hs(const response::RaoSet& raos, const operability::CriteriaSet& set,
                       const std::vector<double>& heading_rad, const std::vector<double>& period_s,
                       const LimitOptions& options, const SeaStateModels& models,
                       const SeaStateRaos& sea_state_raos) {
  const CriterionStatistics statistics(raos, set, heading_rad, period_s, options, models, sea_state_raos);
  LimitTable table;
  table.heading_rad = heading_rad;
  table.period_s = period_s;
  for (const auto& c : set.criteria) table.criteria.push_back(c.name);
  const std::size_t nh = heading_rad.size(), np = period_s.size(), nc = set.criteria.size();
  table.stop_hs_m.assign(nh * np * nc, 0.0);
  table.resume_hs_m.assign(nh * np * nc, 0.0);
  table.status.assign(nh * np * nc, CellStatus::ok);
  table.status_reason.assign(nc, "");
  for (std::size_t ip = 0; ip < np; ++ip) table.energy_outside_raos.push_back(statistics.energy_outside_raos(ip));

  for (std::size_t ic = 0; ic < nc; ++ic) {
    const operability::Criterion& c = set.criteria[ic];
    for (std::size_t ih = 0; ih < nh; ++ih) {
      for (std::size_t ip = 0; ip < np; ++ip) {
        const std::size_t k = table.index(ih, ip, ic);
        const SeaStateModel* model = nullptr;
        std::vector<std::string> said;
        const auto route = statistics.route(ic, ih, ip, &model, said);
        if (route == CriterionStatistics::Route::model) {
          auto value_at = [&](double h) { return statistics.value(route, model, ic, ih, ip, h, said); };
          for (int which = 0; which < 2; ++which) {
            CellStatus st = CellStatus::ok;
            const double limit = which == 0 ? c.stop_limit : c.resume_limit;
            const double hs = search_limit(value_at, limit, options.hs_max_m, options.hs_tolerance_m, st);
            (which == 0 ? table.stop_hs_m : table.resume_hs_m)[k] = hs;
            if (which == 0) table.status[k] = st;
          }
          // One count per sea-state cell and kind of message, however often the search asked.
          std::sort(said.begin(), said.end());
          said.erase(std::unique(said.begin(), said.end(), [](const std::string& a, const std::string& b) {
                       return kind_of(a) == kind_of(b);
                     }), said.end());
          for (const auto& m : said) table.diagnostics.add(m);
          continue;
        }
        if (route == CriterionStatistics::Route::sea_state_raos) {
          auto value_at = [&](double h) {
            std::vector<std::string> messages;
            const double v = statistics.value(route, model, ic, ih, ip, h, messages);
            for (const auto& m : messages) table.diagnostics.add(m);
            return v;
          };
          for (int which = 0; which < 2; ++which) {
            CellStatus st = CellStatus::ok;
            const double hs = ratio_iteration(value_at, which == 0 ? c.stop_limit : c.resume_limit, options.hs_max_m,
                                              options.hs_tolerance_m, st);
            (which == 0 ? table.stop_hs_m : table.resume_hs_m)[k] = hs;
            if (which == 0) table.status[k] = st;
          }
          continue;
        }
        if (route == CriterionStatistics::Route::none) {
          table.status[k] = CellStatus::not_evaluated;
          table.status_reason[ic] = fmt::format("{}: no model for this response in this study", operability::to_string(c.response));
          continue;
        }
        // Linear: the statistic scales with Hs, so Hs_lim = limit / value(Hs = 1 m).
        const double v1 = statistics.value(route, model, ic, ih, ip, 1.0, said);
        auto limit_for = [&](double limit) {
          if (!(v1 > 0.0) || limit / v1 >= options.hs_max_m) {
            table.status[k] = CellStatus::capped;
            return options.hs_max_m;
          }
          return limit / v1;
        };
        table.stop_hs_m[k] = limit_for(c.stop_limit);
        const CellStatus stop_status = table.status[k];
        table.resume_hs_m[k] = limit_for(c.resume_limit);
        table.status[k] = stop_status;
      }
    }
  }
  return table;
}

}  // namespace workability::operability
