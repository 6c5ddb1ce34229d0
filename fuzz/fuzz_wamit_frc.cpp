// A WAMIT .frc file (force control): read_wamit_frc with the form detected, 1 and 2, with and
// without the volume and centre of buoyancy that form 1 takes from the .out; then read_wamit
// with the other files of a minimal case fixed.
#include "fuzz_support.hpp"
#include "hydro/io/wamit.hpp"
#include "wamit_case.hpp"

namespace wf = workability::fuzz;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string prefix = wf::write_wamit_case("frc");
  const std::string path = prefix + ".frc";
  wf::write_file(path, wf::as_text(data, size));
  for (const int form : {0, 1, 2}) {
    wf::expect_value_or_input_error([&] { (void)workability::hydro::read_wamit_frc(path, form, 1025.0, std::nullopt); });
    wf::expect_value_or_input_error(
        [&] { (void)workability::hydro::read_wamit_frc(path, form, 1025.0, 5000.0, Eigen::Vector3d(0.0, 0.0, -2.0)); });
  }
  wf::expect_value_or_input_error([&] { (void)workability::hydro::read_wamit(prefix); });
  return 0;
}
