// A vessel manifest (vessel.toml) with the hull sections of vessels/dsv-80 fixed beside it:
// read_vessel, then the readers of the tables it leaves to others (roll devices, moonpool) on
// the manifest it parsed, as the study does.
#include "fuzz_support.hpp"
#include "hydro/io/vessel_reader.hpp"
#include "response/moonpool/moonpool_io.hpp"
#include "response/roll/io/roll_devices_reader.hpp"

namespace wf = workability::fuzz;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto folder = [] {
    const auto dir = wf::sub_dir("vessel");
    wf::write_file(dir / "sections.csv", wf::read_text(wf::source_dir() / "vessels" / "dsv-80" / "sections.csv"));
    return dir;
  }();
  wf::write_file(folder / "vessel.toml", wf::as_text(data, size));
  wf::expect_value_or_input_error([&] {
    const auto vessel = workability::hydro::read_vessel(folder.string());
    (void)workability::response::roll::read_roll_devices(*vessel.manifest);
    (void)workability::response::moonpool::read_moonpool(*vessel.manifest, vessel.draught_m);
  });
  // The readers of the other tables also run on a manifest the vessel reader refused.
  wf::expect_value_or_input_error([&] { (void)workability::response::roll::read_roll_devices(folder.string()); });
  return 0;
}
