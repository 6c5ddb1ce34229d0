# Command-line tests of `workability raos`: a good run on the WAMIT tanker
# and the Capytaine box barge (when ../shared is present), and bad input that must exit 2 with
# one line and leave no output folder.
set(RAOS_WK $<TARGET_FILE:workability>)
set(RAOS_OUT ${CMAKE_BINARY_DIR}/cli_test_output/raos)
set(RAOS_EXPECT_ERROR ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_error.sh)
set(RAOS_HYDRO ${PROJECT_SOURCE_DIR}/../shared/data/hydro)

if(EXISTS ${RAOS_HYDRO}/wamit-tanker/tanker.1)
  # Long-wave limit in head seas: heave 1 m/m at phase 0, pitch k = w^2/g = 1.499e-4 rad/m =
  # 0.00859 deg/m at phase -90 deg (e^{+iwt}; WAMIT -90.25, ours -91.3 at T = 164 s).
  add_test(NAME cli.raos_wamit_tanker
           COMMAND sh -c "${RAOS_WK} -q raos --wamit ${RAOS_HYDRO}/wamit-tanker/tanker --out ${RAOS_OUT}/tanker && grep -v '^#' ${RAOS_OUT}/tanker/raos.csv | head -1 && grep '^163.88,[^,]*,180,' ${RAOS_OUT}/tanker/raos.csv")
  set_tests_properties(cli.raos_wamit_tanker PROPERTIES PASS_REGULAR_EXPRESSION
    "period_s,omega_rad_s,heading_deg,dof,amplitude,phase_deg\n.*163\\.88,0\\.0383401593[0-9]*,180,heave,(1\\.0000|0\\.9999)[0-9]*,-?[0-9.e-]*\n163\\.88,[^,]*,180,roll,[^\n]*\n163\\.88,[^,]*,180,pitch,0\\.0085[0-9]*,-9[01]\\.")
  add_test(NAME cli.raos_capytaine_box_on_headings
           COMMAND sh -c "${RAOS_WK} -q raos --capytaine ${RAOS_HYDRO}/capytaine-box-barge/box.nc --headings 90,180 --out ${RAOS_OUT}/box && grep -c ',heave,' ${RAOS_OUT}/box/raos.csv")
  set_tests_properties(cli.raos_capytaine_box_on_headings PROPERTIES PASS_REGULAR_EXPRESSION "^54\n")
  add_test(NAME cli.error_raos_heading_outside_database
           COMMAND ${RAOS_EXPECT_ERROR} "tanker: heading = 270 deg: outside the available range 0 \\.\\. 180 deg; refusing to extrapolate"
                   ${RAOS_OUT}/error_heading -- ${RAOS_WK} raos --wamit ${RAOS_HYDRO}/wamit-tanker/tanker --headings 180,270 --out ${RAOS_OUT}/error_heading)
endif()

file(WRITE ${CMAKE_BINARY_DIR}/cli_test_input/raos/not_netcdf.nc "not a netCDF file\n")
add_test(NAME cli.error_raos_missing_wamit_files
         COMMAND ${RAOS_EXPECT_ERROR} "nowhere/tanker\\.frc: no such file" ${RAOS_OUT}/error_missing --
                 ${RAOS_WK} raos --wamit ${CMAKE_BINARY_DIR}/nowhere/tanker --out ${RAOS_OUT}/error_missing)
add_test(NAME cli.error_raos_not_netcdf
         COMMAND ${RAOS_EXPECT_ERROR} "not_netcdf\\.nc: cannot open as netCDF" ${RAOS_OUT}/error_nc --
                 ${RAOS_WK} raos --capytaine ${CMAKE_BINARY_DIR}/cli_test_input/raos/not_netcdf.nc --out ${RAOS_OUT}/error_nc)
add_test(NAME cli.error_raos_needs_a_database
         COMMAND ${RAOS_EXPECT_ERROR} "give one source: --wamit PREFIX, --capytaine FILE\\.nc or --vessel DIR" ${RAOS_OUT}/error_none --
                 ${RAOS_WK} raos --out ${RAOS_OUT}/error_none)
add_test(NAME cli.error_raos_bad_headings
         COMMAND ${RAOS_EXPECT_ERROR} "--headings: expected comma-separated numbers in degrees, got 'x'" ${RAOS_OUT}/error_headings --
                 ${RAOS_WK} raos --capytaine ${CMAKE_BINARY_DIR}/cli_test_input/raos/not_netcdf.nc --headings 0,x --out ${RAOS_OUT}/error_headings)

# ---- `workability roll-damping` ------------------------------
set(ROLL_WK $<TARGET_FILE:workability>)
set(ROLL_OUT ${CMAKE_BINARY_DIR}/cli_test_output/roll_damping)
set(ROLL_EXPECT_ERROR ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_error.sh)
add_test(NAME cli.roll_damping_ikeda_dsv80
         COMMAND sh -c "${ROLL_WK} -q roll-damping --vessel ${PROJECT_SOURCE_DIR}/vessels/dsv-80 --roll-amplitude-deg 5 --period-s 9.6 --out ${ROLL_OUT}/ikeda && cat ${ROLL_OUT}/ikeda/roll_damping.csv")
set_tests_properties(cli.roll_damping_ikeda_dsv80 PROPERTIES PASS_REGULAR_EXPRESSION
  "component,b44_N_m_s,b44_hat,b1_N_m_s,b2_N_m_s2\nfriction,[^\n]*\neddy,[^\n]*\nbilge_keel_normal,[^\n]*\nbilge_keel_hull_pressure,[^\n]*\nwave,[^\n]*\ntotal,[0-9.e+]+,0\\.00[0-9]+,")
add_test(NAME cli.roll_damping_simplified_dsv110
         COMMAND sh -c "${ROLL_WK} -q roll-damping --vessel ${PROJECT_SOURCE_DIR}/vessels/dsv-110 --roll-amplitude-deg 8 --omega-rad-s 0.48 --method simplified-ikeda --out ${ROLL_OUT}/simplified && cat ${ROLL_OUT}/simplified/roll_damping.csv")
set_tests_properties(cli.roll_damping_simplified_dsv110 PROPERTIES PASS_REGULAR_EXPRESSION
  "component,b44_N_m_s,b44_hat,b1_N_m_s,b2_N_m_s2\nfriction,[^\n]*\nwave,[^\n]*\neddy,[^\n]*\nbilge_keel,[^\n]*\ntotal,")
add_test(NAME cli.error_roll_damping_unknown_method
         COMMAND ${ROLL_EXPECT_ERROR} "--method: unknown roll damping method \"fast\"; expected one of ikeda, simplified-ikeda, none" ${ROLL_OUT}/error_method --
                 ${ROLL_WK} -q roll-damping --vessel ${PROJECT_SOURCE_DIR}/vessels/dsv-80 --roll-amplitude-deg 5 --period-s 9.6 --method fast --out ${ROLL_OUT}/error_method)
add_test(NAME cli.error_roll_damping_needs_a_frequency
         COMMAND ${ROLL_EXPECT_ERROR} "--omega-rad-s: give exactly one of --omega-rad-s and --period-s, positive" ${ROLL_OUT}/error_frequency --
                 ${ROLL_WK} -q roll-damping --vessel ${PROJECT_SOURCE_DIR}/vessels/dsv-80 --roll-amplitude-deg 5 --out ${ROLL_OUT}/error_frequency)
include(${CMAKE_CURRENT_SOURCE_DIR}/response/moonpool_cli_tests.cmake)

# --vessel: strip theory (instead of the box's own panel method), with the database written in
# WAMIT format and read back by the reader.
add_test(NAME cli.raos_vessel_strip_theory_and_wamit_round_trip
         COMMAND sh -c "${RAOS_WK} -q raos --vessel ${PROJECT_SOURCE_DIR}/vessels/box-barge-100x20x5 --hydrodynamics strip-theory --headings 90,180 --write-wamit --out ${RAOS_OUT}/box_strip && ${RAOS_WK} -q raos --wamit ${RAOS_OUT}/box_strip/box-barge-100x20x5 --out ${RAOS_OUT}/box_strip_back && grep -c ',heave,' ${RAOS_OUT}/box_strip/raos.csv ${RAOS_OUT}/box_strip_back/raos.csv")
set_tests_properties(cli.raos_vessel_strip_theory_and_wamit_round_trip PROPERTIES PASS_REGULAR_EXPRESSION "raos.csv:96\n.*raos.csv:96")

# --vessel with the folder's own method: the box barge asks for the 3-D panel method.
add_test(NAME cli.raos_vessel_panel_method
         COMMAND sh -c "${RAOS_WK} -q raos --vessel ${PROJECT_SOURCE_DIR}/vessels/box-barge-100x20x5 --headings 180 --out ${RAOS_OUT}/box_panel && grep -c ',heave,' ${RAOS_OUT}/box_panel/raos.csv && grep -c '3-D panel method on 48 frequencies' ${RAOS_OUT}/box_panel/notes.txt")
set_tests_properties(cli.raos_vessel_panel_method PROPERTIES PASS_REGULAR_EXPRESSION "^48\n1\n")
add_test(NAME cli.raos_bad_hydrodynamics_method
         COMMAND ${RAOS_EXPECT_ERROR} "--hydrodynamics: expected \"strip-theory\" or \"panel-method\", got \"lewis\"" ${RAOS_OUT}/error_method --
                 ${RAOS_WK} -q raos --vessel ${PROJECT_SOURCE_DIR}/vessels/dsv-80 --hydrodynamics lewis --out ${RAOS_OUT}/error_method)
