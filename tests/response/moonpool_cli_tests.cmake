# Command-line tests of `workability moonpool`. Included from cli_tests.cmake of this
# folder (one include line); bad input exits 2 with one line and leaves no output folder.
set(MP_WK $<TARGET_FILE:workability>)
set(MP_OUT ${CMAKE_BINARY_DIR}/cli_test_output/moonpool)
set(MP_EXPECT_ERROR ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_error.sh)

add_test(NAME cli.moonpool_dsv80_head_seas
         COMMAND sh -c "${MP_WK} -q moonpool --vessel ${PROJECT_SOURCE_DIR}/vessels/dsv-80 --heading-deg 180 --amplitude-m 1 --periods 5.25,8 --out ${MP_OUT}/dsv80 && cat ${MP_OUT}/dsv80/moonpool_response.csv ${MP_OUT}/dsv80/notes.txt")
set_tests_properties(cli.moonpool_dsv80_head_seas PROPERTIES PASS_REGULAR_EXPRESSION
  "period_s,omega_rad_s,heading_deg,amplitude_m,relative_motion_rao_m_per_m,phase_deg[^\n]*\n5\\.25,1\\.196[^\n]*,180,1,3\\.[0-9]+,[^\n]*time_domain\n8,[^\n]*\n.*T0 = 5\\.250 s")

add_test(NAME cli.error_moonpool_no_table
         COMMAND ${MP_EXPECT_ERROR} "box-barge-100x20x5/vessel.toml: field moonpool: missing table \\[moonpool\\]" ${MP_OUT}/error_no_table --
                 ${MP_WK} moonpool --vessel ${PROJECT_SOURCE_DIR}/vessels/box-barge-100x20x5 --heading-deg 180 --amplitude-m 1 --out ${MP_OUT}/error_no_table)
add_test(NAME cli.error_moonpool_bad_amplitude
         COMMAND ${MP_EXPECT_ERROR} "--amplitude-m: wave amplitudes must be > 0 m, got -1" ${MP_OUT}/error_amplitude --
                 ${MP_WK} moonpool --vessel ${PROJECT_SOURCE_DIR}/vessels/dsv-80 --heading-deg 180 --amplitude-m -1 --out ${MP_OUT}/error_amplitude)
add_test(NAME cli.error_moonpool_bad_periods
         COMMAND ${MP_EXPECT_ERROR} "--periods: expected FROM:STEP:TO" ${MP_OUT}/error_periods --
                 ${MP_WK} moonpool --vessel ${PROJECT_SOURCE_DIR}/vessels/dsv-80 --heading-deg 180 --amplitude-m 1 --periods 3:x:9 --out ${MP_OUT}/error_periods)
# Bad moonpool data in a vessel folder: a copy of dsv-80 with a negative diameter.
add_test(NAME cli.error_moonpool_bad_table
         COMMAND sh -c "rm -rf ${MP_OUT}/bad-vessel && mkdir -p ${MP_OUT} && cp -r ${PROJECT_SOURCE_DIR}/vessels/dsv-80 ${MP_OUT}/bad-vessel && sed -i 's/^diameter_m = 6.0/diameter_m = -6.0/' ${MP_OUT}/bad-vessel/vessel.toml && ${MP_EXPECT_ERROR} 'bad-vessel/vessel.toml: field moonpool.diameter_m: diameter_m = -6 violates diameter_m > 0' ${MP_OUT}/error_bad_table -- ${MP_WK} moonpool --vessel ${MP_OUT}/bad-vessel --heading-deg 180 --amplitude-m 1 --out ${MP_OUT}/error_bad_table")
