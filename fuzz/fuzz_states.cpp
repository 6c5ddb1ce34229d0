// A sea-state table (states.csv), read through read_climate with the manifest and the
// transition matrix of climates/northsea-marin1986 fixed: the states reader is not public, and
// the checks that follow it (frequency sums, the matrix's state count) belong to it.
#include "climate/io/climate_reader.hpp"
#include "fuzz_support.hpp"

namespace wf = workability::fuzz;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto folder = [] {
    const auto dir = wf::sub_dir("climate");
    const auto from = wf::source_dir() / "climates" / "northsea-marin1986";
    wf::write_file(dir / "climate.toml", wf::read_text(from / "climate.toml"));
    wf::write_file(dir / "transition_matrix.csv", wf::read_text(from / "transition_matrix.csv"));
    return dir;
  }();
  wf::write_file(folder / "states.csv", wf::as_text(data, size));
  wf::expect_value_or_input_error([&] { (void)workability::climate::read_climate(folder.string()); });
  return 0;
}
