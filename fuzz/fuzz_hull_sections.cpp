// Hull sections CSV: read_hull_sections directly (Lpp 80 m, draught 4.4 m), then through
// read_vessel with the vessel.toml of vessels/dsv-80 fixed, which checks the displacement.
#include "fuzz_support.hpp"
#include "hydro/io/vessel_reader.hpp"

namespace wf = workability::fuzz;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto folder = [] {
    const auto dir = wf::sub_dir("vessel");
    wf::write_file(dir / "vessel.toml", wf::read_text(wf::source_dir() / "vessels" / "dsv-80" / "vessel.toml"));
    return dir;
  }();
  const auto path = (folder / "sections.csv").string();
  wf::write_file(path, wf::as_text(data, size));
  wf::expect_value_or_input_error([&] { (void)workability::hydro::read_hull_sections(path, 80.0, 4.4); });
  wf::expect_value_or_input_error([&] { (void)workability::hydro::read_vessel(folder.string()); });
  return 0;
}
