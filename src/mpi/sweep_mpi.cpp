// workability-sweep-mpi SWEEP.toml [--threads N] [--precision full] [--quiet] --out OUT
// The sweep of `workability sweep` (docs/sweep.md) over the ranks of an MPI job, built only
// when CMake finds MPI (WORKABILITY_MPI). Every rank reads the sweep and computes the vessels'
// responses (deterministic, so every rank holds the same); site i runs on rank i mod size; each
// rank sends its sites' outcomes, encoded exactly (doubles as their bytes), to rank 0, which
// puts them in site order and writes the same tables as the single-process command, byte for
// byte. Exit status as `workability sweep`: 0, 2 (the sweep itself is bad), 3 (internal fault),
// 4 (some sites failed).
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <mpi.h>

#include "core/csv.hpp"
#include "core/error.hpp"
#include "core/output_folder.hpp"
#include "report/sweep_report.hpp"
#include "study/sweep.hpp"

namespace {

using namespace workability;

// ---- an exact byte encoding of site outcomes --------------------------------------------------

template <class T>
void put(std::string& b, const T& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  b.append(reinterpret_cast<const char*>(&v), sizeof v);
}
void put_text(std::string& b, const std::string& s) {
  put(b, static_cast<std::uint64_t>(s.size()));
  b += s;
}

struct Reader {
  const std::string& b;
  std::size_t at = 0;
  template <class T>
  T get() {
    if (at + sizeof(T) > b.size()) throw std::logic_error("sweep-mpi: a rank's message ends early");
    T v;
    std::memcpy(&v, b.data() + at, sizeof v);
    at += sizeof v;
    return v;
  }
  std::string text() {
    const auto n = get<std::uint64_t>();
    if (at + n > b.size()) throw std::logic_error("sweep-mpi: a rank's message ends early");
    std::string s = b.substr(at, n);
    at += n;
    return s;
  }
};

std::string encode(const std::vector<std::size_t>& sites, const std::vector<study::SiteOutcome>& outcomes) {
  std::string b;
  put(b, static_cast<std::uint64_t>(sites.size()));
  for (std::size_t k = 0; k < sites.size(); ++k) {
    put(b, static_cast<std::uint64_t>(sites[k]));
    put_text(b, outcomes[k].failure);
    put(b, static_cast<std::uint64_t>(outcomes[k].rows.size()));
    for (const auto& r : outcomes[k].rows) {
      put(b, static_cast<std::uint64_t>(r.site));
      put(b, static_cast<std::uint64_t>(r.vessel));
      put(b, static_cast<std::int32_t>(r.policy));
      put(b, r.heading_deg);
      put(b, r.start_month);
      put(b, static_cast<std::int32_t>(r.method));
      for (double v : {r.mean_h, r.p10_h, r.p50_h, r.p90_h, r.unresolved_tail, r.job_limit_hs_m}) put(b, v);
      put_text(b, r.limit_criterion);
    }
    put(b, static_cast<std::uint64_t>(outcomes[k].operation_rows.size()));
    for (const auto& r : outcomes[k].operation_rows) {
      put(b, static_cast<std::uint64_t>(r.site));
      put(b, static_cast<std::uint64_t>(r.vessel));
      put(b, r.start_month);
      put(b, static_cast<std::int32_t>(r.method));
      put(b, static_cast<std::int32_t>(r.rule));
      for (double v : {r.mean_h, r.p10_h, r.p50_h, r.p90_h, r.failed, r.unresolved}) put(b, v);
      put(b, static_cast<std::uint64_t>(r.step_limit_hs_m.size()));
      for (double v : r.step_limit_hs_m) put(b, v);
    }
  }
  return b;
}

void decode(const std::string& b, std::vector<study::SiteOutcome>& all) {
  Reader in{b};
  const auto sites = in.get<std::uint64_t>();
  for (std::uint64_t k = 0; k < sites; ++k) {
    const auto i = in.get<std::uint64_t>();
    if (i >= all.size()) throw std::logic_error("sweep-mpi: a site index out of range");
    study::SiteOutcome& o = all[i];
    o.failure = in.text();
    const auto rows = in.get<std::uint64_t>();
    for (std::uint64_t j = 0; j < rows; ++j) {
      study::SweepRow r;
      r.site = in.get<std::uint64_t>();
      r.vessel = in.get<std::uint64_t>();
      r.policy = static_cast<operability::HeadingPolicy>(in.get<std::int32_t>());
      r.heading_deg = in.get<double>();
      r.start_month = in.get<unsigned>();
      r.method = static_cast<jobs::JobMethod>(in.get<std::int32_t>());
      r.mean_h = in.get<double>();
      r.p10_h = in.get<double>();
      r.p50_h = in.get<double>();
      r.p90_h = in.get<double>();
      r.unresolved_tail = in.get<double>();
      r.job_limit_hs_m = in.get<double>();
      r.limit_criterion = in.text();
      o.rows.push_back(std::move(r));
    }
    const auto operation_rows = in.get<std::uint64_t>();
    for (std::uint64_t j = 0; j < operation_rows; ++j) {
      study::SweepOperationRow r;
      r.site = in.get<std::uint64_t>();
      r.vessel = in.get<std::uint64_t>();
      r.start_month = in.get<unsigned>();
      r.method = static_cast<operations::OperationMethod>(in.get<std::int32_t>());
      r.rule = static_cast<operations::WindowRule>(in.get<std::int32_t>());
      r.mean_h = in.get<double>();
      r.p10_h = in.get<double>();
      r.p50_h = in.get<double>();
      r.p90_h = in.get<double>();
      r.failed = in.get<double>();
      r.unresolved = in.get<double>();
      const auto steps = in.get<std::uint64_t>();
      for (std::uint64_t q = 0; q < steps; ++q) r.step_limit_hs_m.push_back(in.get<double>());
      o.operation_rows.push_back(std::move(r));
    }
  }
}

// Gathers every rank's bytes on rank 0 (in rank order).
std::vector<std::string> gather(const std::string& mine, int rank, int size) {
  const long long length = static_cast<long long>(mine.size());
  std::vector<long long> lengths(static_cast<std::size_t>(size));
  MPI_Gather(&length, 1, MPI_LONG_LONG, lengths.data(), 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
  std::vector<int> counts(static_cast<std::size_t>(size)), offsets(static_cast<std::size_t>(size));
  long long total = 0;
  for (int r = 0; r < size; ++r) {
    if (rank == 0 && lengths[static_cast<std::size_t>(r)] > (1LL << 30))
      throw std::runtime_error("sweep-mpi: a rank's results exceed 1 GiB; use more ranks");
    counts[static_cast<std::size_t>(r)] = static_cast<int>(lengths[static_cast<std::size_t>(r)]);
    offsets[static_cast<std::size_t>(r)] = static_cast<int>(total);
    total += lengths[static_cast<std::size_t>(r)];
  }
  std::string all(rank == 0 ? static_cast<std::size_t>(total) : 0, '\0');
  MPI_Gatherv(mine.data(), static_cast<int>(mine.size()), MPI_CHAR, all.data(), counts.data(), offsets.data(), MPI_CHAR, 0,
              MPI_COMM_WORLD);
  std::vector<std::string> parts;
  if (rank == 0)
    for (int r = 0; r < size; ++r)
      parts.push_back(all.substr(static_cast<std::size_t>(offsets[static_cast<std::size_t>(r)]),
                                 static_cast<std::size_t>(counts[static_cast<std::size_t>(r)])));
  return parts;
}

int run(int argc, char** argv, int rank, int size) {
  CLI::App app{"workability-sweep-mpi: a sweep over the ranks of an MPI job (docs/sweep.md)"};
  std::string file, out, precision_text = "engineering";
  int threads = 1;
  bool quiet = false;
  app.add_option("file", file, "Sweep file (docs/sweep.md)")->required();
  app.add_option("--out", out, "Output folder (written by rank 0)")->required();
  app.add_option("--threads", threads, "Threads per rank (default 1: one rank per core)")->check(CLI::Range(0, 1024));
  app.add_option("--precision", precision_text, "engineering (default) or full");
  app.add_flag("-q,--quiet", quiet, "No progress on stderr");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (rank == 0) return app.exit(e);
    return e.get_exit_code() == 0 ? 0 : 2;
  }
  try {
    const csv::Precision precision = csv::parse_precision(precision_text, "--precision");
    const study::SweepSpec spec = study::read_sweep(file);
    const Progress progress{quiet || rank != 0};
    const Progress site_progress{quiet};  // every rank says which of its sites finished
    const study::SweepVessels vessels = study::sweep_vessels(spec, progress);
    std::vector<std::size_t> mine;
    for (std::size_t i = static_cast<std::size_t>(rank); i < spec.sites.size(); i += static_cast<std::size_t>(size)) mine.push_back(i);
    const auto outcomes = study::sweep_sites(spec, vessels, mine, threads, mine.size(), site_progress);
    const std::vector<std::string> parts = gather(encode(mine, outcomes), rank, size);
    if (rank != 0) return 0;
    std::vector<study::SiteOutcome> all(spec.sites.size());
    for (const auto& p : parts) decode(p, all);
    const study::SweepResult result = study::assemble_sweep(spec, vessels, std::move(all));
    OutputFolder folder(out);
    report::add_sweep_tables(spec, result, folder, precision);
    folder.commit();
    progress.say(fmt::format("sweep-mpi: {} sites on {} ranks: {} rows, {} failed sites; written to {}", spec.sites.size(), size,
                             result.rows.size(), result.failures.size(), out));
    if (!result.failures.empty()) {
      std::fprintf(stderr, "workability-sweep-mpi: finished with failures: %zu of %zu sites failed (see %s/sweep_errors.csv)\n",
                   result.failures.size(), spec.sites.size(), out.c_str());
      return 4;
    }
    return 0;
  } catch (const InputError& e) {
    // The sweep file, the study and the vessels are read alike on every rank: all fail together.
    if (rank == 0) std::fprintf(stderr, "workability-sweep-mpi: error: %s\n", e.what());
    return 2;
  }
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  int status = 0;
  try {
    status = run(argc, argv, rank, size);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "workability-sweep-mpi: internal error on rank %d: %s\n", rank, e.what());
    MPI_Abort(MPI_COMM_WORLD, 3);
  }
  // Every rank returns rank 0's status: mpirun reports the first non-zero one.
  MPI_Bcast(&status, 1, MPI_INT, 0, MPI_COMM_WORLD);
  MPI_Finalize();
  return status;
}
