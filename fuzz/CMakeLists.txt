# libFuzzer targets, one per file reader (fuzz/README.md; run them with scripts/fuzz.sh).
# The top-level WORKABILITY_FUZZ option compiles every library with -fsanitize=fuzzer-no-link;
# the targets add libFuzzer's main with -fsanitize=fuzzer. Build them with
# WORKABILITY_SANITIZE=ON as well, so a memory or undefined-behaviour fault is a finding.
set(WORKABILITY_FUZZ_TARGETS
  climate_folder transition_matrix states scatter series_csv ndbc series_manifest state_series
  wamit_1 wamit_3 wamit_4 wamit_9 wamit_hst wamit_frc wamit_out capytaine capytaine_dataset
  vessel_toml hull_sections criteria study rao_csv operation response_table harbour_table alpha_table)

if(NOT WORKABILITY_FUZZ)
  # Without libFuzzer (the normal and the sanitizer builds): each target with stored crashers
  # becomes replay_<name>, a plain program over files, and a test hostile.fuzz_crashers.<name>.
  foreach(name IN LISTS WORKABILITY_FUZZ_TARGETS)
    file(GLOB crashers ${PROJECT_SOURCE_DIR}/tests/hostile/fuzz-crashers/${name}/*)
    if(NOT crashers)
      continue()
    endif()
    add_executable(replay_${name} fuzz_${name}.cpp replay_main.cpp)
    target_compile_features(replay_${name} PRIVATE cxx_std_20)
    target_include_directories(replay_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(replay_${name} PRIVATE WORKABILITY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    target_link_libraries(replay_${name} PRIVATE workability::workability)
    add_test(NAME hostile.fuzz_crashers.${name} COMMAND replay_${name} ${crashers})
    set_tests_properties(hostile.fuzz_crashers.${name} PROPERTIES LABELS hostile)
  endforeach()
  return()
endif()

foreach(name IN LISTS WORKABILITY_FUZZ_TARGETS)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_compile_features(fuzz_${name} PRIVATE cxx_std_20)
  target_include_directories(fuzz_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # Companion files of the multi-file readers come from the source tree (climates/, vessels/).
  target_compile_definitions(fuzz_${name} PRIVATE WORKABILITY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${name} PRIVATE workability::workability workability_warnings)
endforeach()
# This one writes its dataset through the netCDF library itself.
target_link_libraries(fuzz_capytaine_dataset PRIVATE netCDF::netcdf)

# The list, for scripts/fuzz.sh.
file(WRITE ${CMAKE_BINARY_DIR}/fuzz-targets.txt "")
foreach(name IN LISTS WORKABILITY_FUZZ_TARGETS)
  file(APPEND ${CMAKE_BINARY_DIR}/fuzz-targets.txt "fuzz_${name}\n")
endforeach()
