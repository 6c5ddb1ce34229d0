// A Capytaine dataset built from the input through the netCDF library: which dimensions exist
// and their lengths, which variables exist, their type, dimensions and values. The file is
// always well-formed netCDF, so every input reaches read_capytaine's own checks (the shapes,
// labels and values a dataset may hold) instead of stopping in the HDF5 parser, which the raw
// target fuzz_capytaine exercises.
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <fuzzer/FuzzedDataProvider.h>
#include <netcdf.h>

#include "fuzz_support.hpp"
#include "hydro/io/capytaine.hpp"

namespace wf = workability::fuzz;

namespace {

constexpr std::array<const char*, 6> dimension_names{"omega", "wave_direction", "radiating_dof", "influenced_dof", "complex", "other"};
constexpr std::array<const char*, 16> variable_names{
    "omega", "wave_direction", "radiating_dof", "influenced_dof", "complex", "added_mass", "radiation_damping",
    "excitation_force", "Froude_Krylov_force", "diffraction_force", "inertia_matrix", "hydrostatic_stiffness", "rho", "g",
    "water_depth", "forward_speed"};
constexpr std::array<const char*, 10> labels{"Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw", "re", "im", "x", ""};

double value(FuzzedDataProvider& in) {
  switch (in.ConsumeIntegralInRange<int>(0, 7)) {
    case 0: return 0.0;
    case 1: return 1.0;
    case 2: return -1.0;
    case 3: return 3.141592653589793;
    case 4: return std::numeric_limits<double>::infinity();
    case 5: return std::numeric_limits<double>::quiet_NaN();
    case 6: return 1e300;
    default: return in.ConsumeFloatingPointInRange<double>(-10.0, 10.0);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto path = (wf::temp_dir() / "dataset.nc").string();
  FuzzedDataProvider in(data, size);
  int id = 0;
  if (nc_create(path.c_str(), NC_CLOBBER | NC_NETCDF4, &id) != NC_NOERR) std::abort();
  std::vector<int> dims;
  std::vector<std::size_t> lengths;
  for (const char* name : dimension_names) {
    if (!in.ConsumeBool()) continue;
    const auto length = in.ConsumeIntegralInRange<std::size_t>(0, 8);
    int d = 0;
    if (nc_def_dim(id, name, length, &d) != NC_NOERR) std::abort();
    dims.push_back(d);
    lengths.push_back(length);
  }
  struct Variable {
    int id;
    bool text;
    std::size_t count;
  };
  std::vector<Variable> variables;
  for (const char* name : variable_names) {
    if (!in.ConsumeBool()) continue;
    const bool text = in.ConsumeIntegralInRange<int>(0, 3) == 0;
    const int rank = dims.empty() ? 0 : in.ConsumeIntegralInRange<int>(0, 4);
    std::vector<int> own;
    std::size_t count = 1;
    for (int k = 0; k < rank; ++k) {
      const auto pick = in.ConsumeIntegralInRange<std::size_t>(0, dims.size() - 1);
      own.push_back(dims[pick]);
      count *= lengths[pick];
    }
    int v = 0;
    if (nc_def_var(id, name, text ? NC_STRING : NC_DOUBLE, rank, own.data(), &v) != NC_NOERR) std::abort();
    variables.push_back({v, text, count});
  }
  if (nc_enddef(id) != NC_NOERR) std::abort();
  for (const auto& v : variables) {
    if (v.count == 0) continue;
    if (v.text) {
      std::vector<const char*> strings(v.count);
      for (auto& s : strings) s = labels[in.ConsumeIntegralInRange<std::size_t>(0, labels.size() - 1)];
      if (nc_put_var_string(id, v.id, strings.data()) != NC_NOERR) std::abort();
    } else {
      std::vector<double> values(v.count);
      for (auto& x : values) x = value(in);
      if (nc_put_var_double(id, v.id, values.data()) != NC_NOERR) std::abort();
    }
  }
  if (nc_close(id) != NC_NOERR) std::abort();
  wf::expect_value_or_input_error([&] { (void)workability::hydro::read_capytaine(path); });
  return 0;
}
