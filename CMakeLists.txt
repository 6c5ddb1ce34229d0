cmake_minimum_required(VERSION 3.25)
project(workability VERSION 0.1.0 LANGUAGES CXX)

# Workability: workability and downtime planning for offshore vessels.
# One library (all stages under src/), a thin executable, GoogleTest tests, optional benchmarks.
# Every dependency comes from Debian packages (scripts/install-deps.sh); nothing is downloaded.

option(WORKABILITY_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(WORKABILITY_BUILD_TESTS "Build the GoogleTest suite" ON)
option(WORKABILITY_BUILD_BENCH "Build the Google Benchmark programs when Google Benchmark is found" ON)
option(WORKABILITY_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer (scripts/sanitize.sh)" OFF)
option(WORKABILITY_FUZZ "Build the libFuzzer targets in fuzz/ (clang only; scripts/fuzz.sh)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Sanitizers apply to every target, dependencies' headers included, so that a fault anywhere in
# our code stops the run (no recovery: a UBSan finding fails the test that hit it).
if(WORKABILITY_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()
# The fuzz targets need every library instrumented for coverage (libFuzzer's -fsanitize=fuzzer
# on the targets themselves, fuzzer-no-link on the rest).
if(WORKABILITY_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "WORKABILITY_FUZZ needs clang (CXX=clang++-14)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)                      # header-only Boost.Random
find_package(SUNDIALS 6.4 REQUIRED)                    # CVODE / ARKODE (SUNContext API)
find_package(NLopt 2.7 REQUIRED)                       # nlopt.hpp is a header over the C library
find_package(CLI11 REQUIRED)
find_package(toml11 REQUIRED)
find_package(fmt REQUIRED)
find_package(netCDF REQUIRED)
find_package(Threads REQUIRED)

# Warnings live in their own interface target so that consumers do not inherit them.
add_library(workability_warnings INTERFACE)
target_compile_options(workability_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Wunused
                       -Woverloaded-virtual -Wconversion -Wno-sign-conversion -Wdouble-promotion)
if(WORKABILITY_WERROR)
  target_compile_options(workability_warnings INTERFACE -Werror)
endif()

# The library: one static library per stage folder under src/, linked only to the stages it
# may use, so that the one-way flow of architecture.md is enforced by the linker (a stage
# cannot call a stage below it) and a stage's tests build without the rest.
# workability::workability is the umbrella over all of them.
add_library(workability_lib INTERFACE)
add_library(workability::workability ALIAS workability_lib)
function(workability_stage name)
  cmake_parse_arguments(STAGE "" "" "DEPENDS;PRIVATE_LIBS" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${name}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_library(workability_${name} STATIC ${sources})
  target_compile_features(workability_${name} PUBLIC cxx_std_20)
  target_include_directories(workability_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(workability_${name} PUBLIC Eigen3::Eigen Boost::headers fmt::fmt Threads::Threads
                        PRIVATE workability_warnings ${STAGE_PRIVATE_LIBS})
  foreach(dep IN LISTS STAGE_DEPENDS)
    if(TARGET workability_${dep})
      target_link_libraries(workability_${name} PUBLIC workability_${dep})
    endif()
  endforeach()
  target_compile_definitions(workability_${name} PUBLIC WORKABILITY_VERSION="${PROJECT_VERSION}")
  target_link_libraries(workability_lib INTERFACE workability_${name})
endfunction()

# Stages, top of the flow first (architecture.md). DEPENDS lists the stages a stage may use.
workability_stage(core PRIVATE_LIBS toml11::toml11)
workability_stage(plot DEPENDS core)
workability_stage(climate DEPENDS core)
workability_stage(jobs DEPENDS climate core)
workability_stage(waves DEPENDS core)
workability_stage(hydro DEPENDS waves core PRIVATE_LIBS netCDF::netcdf)
workability_stage(response DEPENDS hydro waves core
                  PRIVATE_LIBS NLopt::nlopt SUNDIALS::cvode_shared SUNDIALS::arkode_shared SUNDIALS::nvecserial_shared)
# Dynamic positioning (docs/dp.md): loads, thrusters, NLopt thrust allocation, capability.
workability_stage(dp DEPENDS hydro waves core PRIVATE_LIBS NLopt::nlopt SUNDIALS::arkode_shared SUNDIALS::nvecserial_shared)
workability_stage(workability DEPENDS response dp waves climate jobs core)
# Moored vessels in the time domain (docs/mooring.md): retardation functions, the Cummins
# equation; a criteria set (workability) becomes berth criteria.
workability_stage(mooring DEPENDS workability hydro waves core PRIVATE_LIBS SUNDIALS::arkode_shared SUNDIALS::nvecserial_shared)
workability_stage(operations DEPENDS workability jobs climate core)
workability_stage(study DEPENDS workability response dp mooring hydro waves operations jobs climate core)
workability_stage(report DEPENDS study workability operations dp jobs climate plot core)
# Operability forecasts (docs/forecast.md): a forecast judged against a built response table.
workability_stage(forecast DEPENDS study workability mooring operations waves climate plot core)

# The executable: src/cli/*.cpp, one file per command; each file registers itself.
file(GLOB WORKABILITY_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(workability ${WORKABILITY_CLI_SOURCES})
target_link_libraries(workability PRIVATE workability_lib CLI11::CLI11 toml11::toml11 workability_warnings)

# The sweep over the ranks of an MPI job (docs/sweep.md): an extra program, built only when CMake
# finds MPI; the rest of the build does not change either way.
option(WORKABILITY_MPI "Build workability-sweep-mpi when MPI is found" ON)
set(WORKABILITY_HAVE_MPI OFF)
if(WORKABILITY_MPI)
  find_package(MPI COMPONENTS CXX QUIET)
  if(MPI_CXX_FOUND)
    set(WORKABILITY_HAVE_MPI ON)
    add_executable(workability-sweep-mpi src/mpi/sweep_mpi.cpp)
    target_link_libraries(workability-sweep-mpi PRIVATE workability_lib MPI::MPI_CXX CLI11::CLI11 workability_warnings)
  else()
    message(STATUS "MPI not found: workability-sweep-mpi is not built")
  endif()
endif()

if(WORKABILITY_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
# fuzz/: the libFuzzer targets (WORKABILITY_FUZZ), or with the tests their replay over the
# stored crashers.
if(WORKABILITY_FUZZ OR WORKABILITY_BUILD_TESTS)
  add_subdirectory(fuzz)
endif()

if(WORKABILITY_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "Google Benchmark not found: bench/ is not built")
  endif()
endif()
