// A whole climate folder (climate/io/climate_reader.hpp, read_climate): the input is split on
// "\n====\n" lines into climate.toml, states.csv, transition_matrix.csv,
// monthly_transition_matrices.csv, persistence.csv and scatter.csv, so the manifest and the
// tables it names are mutated together (scripts/fuzz.sh builds such seeds from climates/).
#include "climate/io/climate_reader.hpp"
#include "fuzz_support.hpp"

namespace wf = workability::fuzz;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto folder = wf::sub_dir("climate");
  static const char* const names[] = {"climate.toml", "states.csv", "transition_matrix.csv",
                                      "monthly_transition_matrices.csv", "persistence.csv", "scatter.csv"};
  const auto parts = wf::split_parts(wf::as_text(data, size), std::size(names));
  for (std::size_t k = 0; k < parts.size(); ++k) wf::write_file(folder / names[k], parts[k]);
  wf::expect_value_or_input_error([&] { (void)workability::climate::read_climate(folder.string()); });
  return 0;
}
