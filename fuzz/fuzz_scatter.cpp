// A scatter diagram CSV (read_scatter), with both Hs label conventions.
#include "climate/io/climate_reader.hpp"
#include "fuzz_support.hpp"

namespace wf = workability::fuzz;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto path = (wf::temp_dir() / "scatter.csv").string();
  wf::write_file(path, wf::as_text(data, size));
  for (const char* labels : {"class-centre", "class-upper"})
    wf::expect_value_or_input_error([&] {
      std::vector<std::string> notes;
      (void)workability::climate::read_scatter(path, labels, notes);
    });
  return 0;
}
