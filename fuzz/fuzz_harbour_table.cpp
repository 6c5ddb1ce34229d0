// A harbour amplification table (waves::parse_harbour_table, CSV) from a file, then applied to
// a site spectrum: every input gives an amplified spectrum or an InputError.
#include "fuzz_support.hpp"
#include "waves/site_transformation.hpp"

namespace wf = workability::fuzz;
using namespace workability;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto path = (wf::temp_dir() / "harbour.csv").string();
  wf::write_file(path, wf::as_text(data, size));
  wf::expect_value_or_input_error([&] {
    const waves::HarbourTable table = waves::read_harbour_table(path);
    waves::OffshoreSea sea;
    sea.spectrum.hs_m = 1.5;
    sea.spectrum.period_s = 8.0;
    waves::SiteGrid grid;
    grid.frequencies = {0.3, 2.0, 40};
    grid.direction_count = 24;
    (void)waves::amplify(waves::offshore_spectrum(sea, grid), table, waves::HarbourOptions{1.0});
  });
  return 0;
}
