// A Capytaine NetCDF dataset (read_capytaine): the bytes are written to a .nc file and opened
// through the netCDF library as the command does.
#include "fuzz_support.hpp"
#include "hydro/io/capytaine.hpp"

namespace wf = workability::fuzz;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto path = (wf::temp_dir() / "dataset.nc").string();
  wf::write_file(path, wf::as_text(data, size));
  wf::expect_value_or_input_error([&] { (void)workability::hydro::read_capytaine(path); });
  return 0;
}
