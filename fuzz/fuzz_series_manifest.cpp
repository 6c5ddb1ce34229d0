// A series manifest (read_series_manifest, TOML).
#include "climate/io/series_reader.hpp"
#include "fuzz_support.hpp"

namespace wf = workability::fuzz;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto manifest = (wf::temp_dir() / "series.toml").string();
  wf::write_file(manifest, wf::as_text(data, size));
  wf::expect_value_or_input_error([&] { (void)workability::climate::series::read_series_manifest(manifest); });
  return 0;
}
