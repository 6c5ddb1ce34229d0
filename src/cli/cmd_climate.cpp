// workability climate --climate DIR --out OUT
// Climate characteristics for every threshold, exactly from the chain:
//   OUT/climate_characteristics.csv   one row per threshold state k (states 1..k workable)
//   OUT/workable_period_distribution.csv   P(workable period = duration) per threshold
#include <fmt/format.h>

#include "cli/command.hpp"
#include "climate/io/climate_reader.hpp"
#include "climate/rothkopf.hpp"
#include "core/csv.hpp"
#include "core/output_folder.hpp"

namespace {

struct ClimateOptions {
  std::string climate;
  std::string out;
};

void run_climate(const ClimateOptions& o, const workability::Progress& progress) {
  using namespace workability;
  const climate::Climate c = climate::read_climate(o.climate);
  const climate::MarkovChain& chain = c.require_chain();
  OutputFolder out(o.out);
  for (const auto& n : c.notes) out.note(n);
  out.note(fmt::format("chain: {} (time step {} h)", c.chain_origin, chain.time_step_h));

  csv::Writer table({"threshold_state", "workable_fraction", "mean_workable_period_h", "std_workable_period_h",
                     "workable_periods_per_year", "mean_downtime_period_h", "std_downtime_period_h", "hs_limit_m"});
  csv::Writer periods({"threshold_state", "duration_h", "probability"});
  for (const auto& t : climate::threshold_characteristics(chain)) {
    table.cell(t.threshold_state).cell(t.workable_fraction).cell(t.mean_workable_period_h).cell(t.std_workable_period_h)
        .cell(t.workable_periods_per_year).cell(t.mean_downtime_period_h).cell(t.std_downtime_period_h)
        .cell(c.states.at(t.threshold_state - 1).hs_upper_m);
    table.end_row();
    if (!t.mean_workable_period_h)
      out.note(fmt::format("climate_characteristics.csv: threshold {} is {} workable: the chain never crosses it, so "
                           "its period columns are empty", t.threshold_state,
                           t.workable_fraction > 0.5 ? "always" : "never"));
    const auto d = climate::workable_period_distribution(chain, t.threshold_state);
    for (std::size_t m = 1; m <= d.pmf.size(); ++m) {
      periods.cell(t.threshold_state).cell(static_cast<double>(m) * d.time_step_h).cell(d.pmf[m - 1]);
      periods.end_row();
    }
    if (d.tail_mass > 0.0)
      out.note(fmt::format("workable_period_distribution.csv: threshold {} lists periods up to {} h; "
                           "longer ones have probability {:.3g} in all", t.threshold_state,
                           static_cast<double>(d.pmf.size()) * d.time_step_h, d.tail_mass));
  }
  out.add("climate_characteristics.csv", table.text());
  out.add("workable_period_distribution.csv", periods.text());
  out.commit();
  progress.say(fmt::format("climate: characteristics of {} written to {}/climate_characteristics.csv", c.name, o.out));
}

const bool registered = workability::cli::register_command(
    "climate", "Climate characteristics per threshold (workable fraction, period durations) from a climate's chain",
    [](CLI::App& sub, const workability::cli::GlobalOptions& globals) -> std::function<void()> {
      auto o = std::make_shared<ClimateOptions>();
      sub.add_option("--climate", o->climate, "Climate folder (climates/<site>)")->required();
      sub.add_option("--out", o->out, "Output folder")->required();
      return [o, &globals] { run_climate(*o, globals.progress()); };
    });

}  // namespace
