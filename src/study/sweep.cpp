#include "study/sweep.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <mutex>
#include <numbers>
#include <set>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "core/output_folder.hpp"
#include "core/parallel.hpp"
#include "core/toml_file.hpp"
#include "study/job_durations.hpp"
#include "study/vessel_responses.hpp"
#include "workability/io/criteria_reader.hpp"

namespace workability::study {

namespace {

// A site's name is a cell of every table and may name a folder of per-site files: the rule of
// checked_file_name (core/output_folder.hpp), said for a site.
void check_site_name(const std::string& name, const std::string& file, const std::string& where) {
  try {
    (void)checked_file_name(name, file, where);
  } catch (const InputError&) {
    throw InputError(file, where, fmt::format("'{}': a site's name uses 1 to 64 letters, digits, '.', '_' or '-', not starting "
                                              "with '.'", name));
  }
}

double quantile_or_nan(const jobs::DurationDistribution& d, double p) {
  try {
    return jobs::quantile_h(d, p);
  } catch (const std::domain_error&) {
    return std::numeric_limits<double>::quiet_NaN();  // in the unresolved tail: reported empty
  }
}

}  // namespace

SweepSpec read_sweep(const std::string& path) {
  const TomlTable t = TomlTable::read_file(path);
  t.check_keys({"name", "description", "study", "sites_folder", "site"});
  SweepSpec s;
  s.file = path;
  s.name = t.optional_string("name").value_or(std::filesystem::path(path).stem().string());
  s.study = read_study(t.resolve(t.string("study")));
  if (s.study.job_climate.empty())
    throw InputError(path, t.field("study"), "the study has no [job]: a sweep runs the study's job at every site");
  for (std::size_t v = 0; v < s.study.vessels.size(); ++v)
    if (!s.study.vessels[v].berth.empty())
      throw InputError(path, t.field("study"),
                       fmt::format("vessel '{}' lies at a berth: a berth's grid belongs to its site, not to a sweep of sites",
                                   s.study.vessels[v].name));
  std::set<std::string> names;
  const auto add = [&](std::string name, std::string climate, std::string where) {
    if (s.sites.size() >= max_sweep_sites)
      throw InputError(path, where, fmt::format("more than {} sites; split the sweep", max_sweep_sites));
    check_site_name(name, path, where + ".name");
    if (!names.insert(name).second) throw InputError(path, where + ".name", "site '" + name + "' is named twice");
    s.sites.push_back({std::move(name), std::move(climate), std::move(where)});
  };
  if (auto folder = t.optional_string("sites_folder")) {
    // Every sub-folder holding a climate.toml, in name order (so the rows do not depend on the
    // file system's listing order).
    const std::string root = t.resolve(*folder);
    std::error_code ec;
    if (!std::filesystem::is_directory(root, ec)) throw InputError(path, t.field("sites_folder"), root + " is not a folder");
    std::vector<std::string> found;
    for (const auto& e : std::filesystem::directory_iterator(root, ec))
      if (e.is_directory(ec) && std::filesystem::exists(e.path() / "climate.toml", ec)) found.push_back(e.path().filename().string());
    if (ec) throw InputError(path, t.field("sites_folder"), "cannot list " + root + ": " + ec.message());
    std::sort(found.begin(), found.end());
    for (const auto& f : found) add(f, (std::filesystem::path(root) / f).string(), t.field("sites_folder") + " " + f);
  }
  const auto sites = t.tables("site");
  for (std::size_t i = 0; i < sites.size(); ++i) {
    const TomlTable& site = sites[i];
    site.check_keys({"name", "climate"});
    add(site.string("name"), site.resolve(site.string("climate")), fmt::format("site[{}]", i));
  }
  if (s.sites.empty()) throw InputError(path, "site", "no sites: give [[site]] entries or sites_folder");
  return s;
}

SweepVessels sweep_vessels(const SweepSpec& spec, const Progress& progress) {
  const StudySpec& study = spec.study;
  SweepVessels v;
  const operability::CriteriaSet base = operability::read_criteria(study.criteria_file);
  const bool spread = study.limits.spreading.kind != waves::SpreadingKind::long_crested;
  for (const auto& vs : study.vessels) {
    progress.say(fmt::format("sweep: {}: responses ...", vs.name));
    v.responses.push_back(vessel_responses(vs, study.heading_rad, spread));
    v.sets.push_back(base);
    operability::resolve_points(v.sets.back(), v.responses.back().points);
    if (vs.heading_policy != operability::HeadingPolicy::fixed)
      v.notes.push_back(fmt::format("{}: its heading policy ({}) is not applied: a sweep reports every heading", vs.name,
                                    operability::to_string(vs.heading_policy)));
  }
  v.notes.push_back(fmt::format("the study's own job climate ({}) is replaced by each site's", study.job_climate));
  return v;
}

std::vector<SiteOutcome> sweep_sites(const SweepSpec& spec, const SweepVessels& vessels, const std::vector<std::size_t>& sites,
                                     int threads, std::size_t of, const Progress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  const StudySpec& study = spec.study;
  std::vector<SiteOutcome> out(sites.size());
  std::atomic<std::size_t> done{0};
  std::mutex say;
  parallel_for(sites.size(), threads, [&](std::size_t k) {
    throw_if_interrupted();
    const std::size_t i = sites[k];
    SiteOutcome& o = out[k];
    try {
      const JobClimate climate = read_job_climate(spec.sites[i].climate, spec.file, spec.sites[i].where + ".climate");
      const std::vector<double> periods = job_limit_periods(climate);
      for (std::size_t v = 0; v < study.vessels.size(); ++v) {
        const VesselResponses& r = vessels.responses[v];
        const operability::LimitTable table =
            operability::limiting_hs(r.raos, vessels.sets[v], study.heading_rad, periods, study.limits, r.models, r.sea_state_raos);
        const std::vector<HeadingJob> jobs = job_durations(study.job, climate, table, spec.file, std::nullopt, 1);
        for (const HeadingJob& h : jobs)
          for (const jobs::JobRun& run : h.runs)
            o.rows.push_back({i, v, h.heading_rad * 180.0 / std::numbers::pi, run.start_month, run.method, run.mean_h,
                              quantile_or_nan(run.distribution, 0.1), quantile_or_nan(run.distribution, 0.5),
                              quantile_or_nan(run.distribution, 0.9), run.unresolved_tail,
                              h.unlimited ? std::numeric_limits<double>::quiet_NaN() : h.limit.stop_hs_m,
                              h.unlimited ? std::string() : h.limit_criterion});
      }
    } catch (const InputError& e) {
      o.rows.clear();
      o.failure = e.what();
    }
    const std::size_t count = ++done;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::lock_guard lock(say);
    progress.say(fmt::format("sweep: {} of {} sites ({}: {}), {:.1f} s, about {:.0f} s left", count, of, spec.sites[i].name,
                             o.failure.empty() ? "done" : "failed", elapsed,
                             elapsed / static_cast<double>(count) * static_cast<double>(sites.size() - count)));
  });
  return out;
}

SweepResult assemble_sweep(const SweepSpec& spec, const SweepVessels& vessels, std::vector<SiteOutcome> outcomes) {
  const StudySpec& study = spec.study;
  SweepResult out;
  for (const auto& s : spec.sites) out.site_names.push_back(s.name);
  for (const auto& v : study.vessels) out.vessel_names.push_back(v.name);
  out.notes = vessels.notes;
  const std::size_t n = outcomes.size();
  // Vessels whose rows agree everywhere: the same criterion governs their limits at every site
  // (e.g. a roll tank that does not touch the moonpool that limits the job). A site's rows are
  // by vessel, each vessel's block in the same order of heading, month and method.
  const std::size_t nv = study.vessels.size();
  for (std::size_t a = 0; a < nv; ++a)
    for (std::size_t b = a + 1; b < nv; ++b) {
      bool same = true, any = false;
      std::set<std::string> governing;
      for (std::size_t i = 0; i < n && same; ++i) {
        const auto& rows = outcomes[i].rows;
        if (rows.empty()) continue;
        const std::size_t k = rows.size() / nv;
        for (std::size_t j = 0; j < k; ++j) {
          const SweepRow &ra = rows[a * k + j], &rb = rows[b * k + j];
          same = same && ra.mean_h == rb.mean_h && ra.p90_h == rb.p90_h && ra.limit_criterion == rb.limit_criterion;
          governing.insert(ra.limit_criterion);
          any = true;
        }
      }
      if (same && any)
        out.notes.push_back(fmt::format("{} and {} give the same durations at every site: the same criterion governs both job "
                                        "limits ({}); what differs between them does not act on it",
                                        study.vessels[a].name, study.vessels[b].name, fmt::join(governing, ", ")));
    }
  for (std::size_t i = 0; i < n; ++i) {
    for (auto& r : outcomes[i].rows) out.rows.push_back(std::move(r));
    if (!outcomes[i].failure.empty()) out.failures.push_back({i, outcomes[i].failure});
  }
  if (!out.failures.empty())
    out.notes.push_back(fmt::format("{} of {} sites failed: see sweep_errors.csv; the others are complete", out.failures.size(), n));
  return out;
}

SweepResult run_sweep(const SweepSpec& spec, int threads, const Progress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  const SweepVessels vessels = sweep_vessels(spec, progress);
  std::vector<std::size_t> all(spec.sites.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  SweepResult out = assemble_sweep(spec, vessels, sweep_sites(spec, vessels, all, threads, all.size(), progress));
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace workability::study
