#include "jobs/job_runs.hpp"

#include <algorithm>
#include <array>

#include <fmt/format.h>

#include "climate/series/monthly_process.hpp"
#include "core/csv.hpp"
#include "core/error.hpp"
#include "core/parallel.hpp"
#include "jobs/replay.hpp"
#include "jobs/seasonal_start.hpp"

namespace workability::jobs {

const char* to_string(JobMethod m) {
  switch (m) {
    case JobMethod::exact: return "exact";
    case JobMethod::monte_carlo: return "monte-carlo";
    case JobMethod::replay: return "replay";
  }
  return "?";
}

std::vector<JobMethod> parse_job_methods(const std::string& text, const std::string& file, const std::string& where) {
  if (text == "exact") return {JobMethod::exact};
  if (text == "monte-carlo") return {JobMethod::monte_carlo};
  if (text == "both") return {JobMethod::exact, JobMethod::monte_carlo};
  if (text == "replay") return {JobMethod::replay};
  if (text == "exact+replay") return {JobMethod::exact, JobMethod::replay};
  throw InputError(file, where, "expected exact, monte-carlo, both, replay or exact+replay, got '" + text + "'");
}

std::vector<unsigned> parse_start_months(const std::string& text, const std::string& file, const std::string& where) {
  if (text.empty()) return {};
  static const std::array<const char*, 12> names{"jan", "feb", "mar", "apr", "may", "jun",
                                                 "jul", "aug", "sep", "oct", "nov", "dec"};
  std::vector<unsigned> months;
  for (const auto& item : csv::split_line(text)) {
    if (item == "all") {
      for (unsigned m = 1; m <= 12; ++m) months.push_back(m);
      continue;
    }
    unsigned found = 0;
    for (unsigned m = 1; m <= 12; ++m)
      if (item == names[m - 1] || item == std::to_string(m)) found = m;
    if (found == 0) throw InputError(file, where, "expected a month 1..12 (or jan..dec), a list of them, or 'all', got '" + item + "'");
    months.push_back(found);
  }
  std::sort(months.begin(), months.end());
  if (std::adjacent_find(months.begin(), months.end()) != months.end())
    throw InputError(file, where, "a start month is given twice in '" + text + "'");
  return months;
}

namespace {

JobRun run_of(unsigned month, JobMethod method, DurationDistribution d, double mean, double spread) {
  JobRun r;
  r.start_month = month;
  r.method = method;
  r.distribution = std::move(d);
  r.mean_h = mean;
  r.std_h = spread;
  return r;
}

Eigen::VectorXd start_probability_for(const JobWeather& weather, unsigned month, std::size_t start_state) {
  Eigen::VectorXd start = month == 0 ? climate::stationary_distribution(weather.chain.transition)
                                     : month_start_probability(*weather.monthly, month);
  if (start_state != 0) {
    start.setZero();
    start(static_cast<Eigen::Index>(start_state - 1)) = 1.0;
  }
  return start;
}

climate::SeaStateProcess process_for(const JobWeather& weather, unsigned month) {
  return month == 0 ? climate::stationary_process(weather.chain) : climate::monthly_process(*weather.monthly, month);
}

}  // namespace

SimulationResult simulate_on_weather(const JobModel& job, const JobWeather& weather, unsigned month,
                                     const SimulationOptions& options) {
  if (month != 0 && !weather.monthly) throw std::logic_error("simulate_on_weather: a start month without monthly chains");
  return simulate(job, process_for(weather, month), start_probability_for(weather, month, 0), options);
}

JobModel job_on_weather(JobModel job, const JobWeather& weather, const std::string& field) {
  job.stop_workable = weather.stop_workable;
  job.resume_workable = weather.resume_workable;
  throw_if_invalid(validate(job, weather.chain.time_step_h, weather.chain.state_count()), field);
  // A job must be able to start: some state within the resume limit must occur in the climate.
  const Eigen::VectorXd pi = climate::stationary_distribution(weather.chain.transition);
  double startable = 0.0;
  for (std::size_t s = 0; s < job.resume_workable.size(); ++s)
    if (job.resume_workable[s]) startable += pi(static_cast<Eigen::Index>(s));
  if (!(startable > 1e-12))
    throw InputError(field, "", fmt::format("the job can never start: the states where work may start ({}) never occur in "
                                            "the climate's chain (stationary probability {:.3g})", weather.description, startable));
  return job;
}

std::vector<JobRun> run_job(const JobModel& model, const JobWeather& weather, const JobRequest& request,
                            const Progress& progress, const std::string& source) {
  JobModel job = model;
  job.stop_workable = weather.stop_workable;
  job.resume_workable = weather.resume_workable;
  const std::size_t n = weather.chain.state_count();
  const bool seasonal = !request.start_months.empty();
  auto has = [&](JobMethod m) { return std::find(request.methods.begin(), request.methods.end(), m) != request.methods.end(); };
  const bool on_chain = has(JobMethod::exact) || has(JobMethod::monte_carlo);
  if (seasonal && on_chain && !weather.monthly)
    throw InputError(source, "field monthly_transition_matrices",
                     "start months need monthly chains: write the climate with climate-from-series --monthly "
                     "(docs/formats/climate.md, \"Monthly transition matrices\")");
  if (has(JobMethod::replay) && !weather.history)
    throw InputError(source, "field state_series", "replay needs the historical series: write the climate with climate-from-series");
  if (request.start_state > n)
    throw InputError("--start-state", "", fmt::format("unknown state {}: the climate has states 1..{}", request.start_state, n));
  if (request.start_state != 0 && has(JobMethod::replay))
    throw InputError("--start-state", "", "a replay starts in the observed states; drop --start-state");

  const std::vector<unsigned> months = seasonal ? request.start_months : std::vector<unsigned>{0};
  auto start_for = [&](unsigned month) { return start_probability_for(weather, month, request.start_state); };
  auto label = [](unsigned m) { return m == 0 ? std::string("all") : std::to_string(m); };

  std::vector<JobRun> runs;
  for (const JobMethod method : request.methods) {
    if (method == JobMethod::exact) {
      progress.say(fmt::format("jobs: exact distribution, {} start month(s) ...", months.size()));
      std::vector<JobRun> part(months.size());
      // One start month may use the cores itself (the time-step engine's two parts of the rows).
      ExactOptions options;
      options.threads = months.size() == 1 ? request.threads : 1;
      parallel_for(months.size(), request.threads, [&](std::size_t i) {
        DurationDistribution d = exact_distribution(job, process_for(weather, months[i]), start_for(months[i]), options);
        const double mean = mean_h(d), spread = std_h(d), tail = d.tail_mass;
        part[i] = run_of(months[i], JobMethod::exact, std::move(d), mean, spread);
        part[i].unresolved_tail = tail;
      });
      for (auto& r : part) runs.push_back(std::move(r));
    } else if (method == JobMethod::monte_carlo) {
      for (const unsigned m : months) {
        progress.say(fmt::format("jobs: Monte Carlo, {} realisations, start month {} ...", request.simulation.realisations, label(m)));
        const SimulationResult s = simulate(job, process_for(weather, m), start_for(m), request.simulation);
        JobRun r = run_of(m, JobMethod::monte_carlo, s.distribution, s.mean_h, s.std_h);
        r.standard_error_h = s.standard_error_h;
        r.realisations = s.realisations;
        runs.push_back(std::move(r));
      }
    } else {
      progress.say("jobs: replay of the historical series from every start ...");
      const ReplayResult rr = replay(job, *weather.history, ReplayOptions{request.threads});
      for (const unsigned m : months) {
        const ReplayStatistics& st = rr.by_month[m];
        if (st.starts == 0)
          throw InputError(source, "", fmt::format("no job started in month {} finishes within the record", label(m)));
        JobRun r = run_of(m, JobMethod::replay, st.distribution, st.mean_h, st.std_h);
        r.realisations = st.starts;
        r.unresolved_tail = static_cast<double>(st.censored) / static_cast<double>(st.starts + st.censored);
        runs.push_back(std::move(r));
      }
    }
  }
  std::stable_sort(runs.begin(), runs.end(), [](const JobRun& a, const JobRun& b) { return a.start_month < b.start_month; });
  return runs;
}

}  // namespace workability::jobs
