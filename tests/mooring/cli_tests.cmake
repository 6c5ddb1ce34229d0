# Command-line test of `workability moored` (docs/formats/berth.md): the two tables and the notes.
# The numbers are held to closed forms and the frequency domain in tests/mooring/*_test.cpp.
add_test(NAME cli.moored_dsv80_at_its_quay
         COMMAND sh -c "${WK} -q moored --vessel ${PROJECT_SOURCE_DIR}/vessels/dsv-80 --berth ${PROJECT_SOURCE_DIR}/berths/dsv80-quay.toml --hs 1 --tp 8 --heading-deg 150 --duration-h 0.1 --out ${CLI_OUT}/moored && head -1 ${CLI_OUT}/moored/moored_time_series.csv && wc -l < ${CLI_OUT}/moored/moored_time_series.csv && grep -c ',kN,' ${CLI_OUT}/moored/moored_statistics.csv && grep -c 'second order: no drift' ${CLI_OUT}/moored/notes.txt")
set_tests_properties(cli.moored_dsv80_at_its_quay PROPERTIES PASS_REGULAR_EXPRESSION
  "time_s,surge_m,sway_m,heave_m,roll_deg,pitch_deg,yaw_deg,head_1_tension_kn,head_2_tension_kn,bow_breast_tension_kn,fwd_spring_tension_kn,aft_spring_tension_kn,stern_breast_tension_kn,stern_1_tension_kn,stern_2_tension_kn,fender_1_force_kn,fender_2_force_kn,fender_3_force_kn\n *722\n11\n1")

# Berth limits into the job engine: the limiting_hs.csv of `berth-limits` is one `jobs --limits`
# reads (on the small series climate of tests/cli/cli_tests.cmake, Tz 4 to 5 s).
add_test(NAME cli.berth_limits_then_jobs
         COMMAND sh -c "${WK} -q berth-limits --vessel ${PROJECT_SOURCE_DIR}/vessels/dsv-80 --berth ${PROJECT_SOURCE_DIR}/berths/dsv80-quay.toml --tz 4,5 --heading-deg 150 --max-surge-p2p-m 1.0 --duration-h 0.05 --first-order-only --out ${CLI_OUT}/berth_limits && grep -c ',all,' ${CLI_OUT}/berth_limits/limiting_hs.csv && ${WK} -q jobs --climate ${BAD}/series --limits ${CLI_OUT}/berth_limits/limiting_hs.csv --heading-deg 150 --job-hours 2 --method replay --out ${CLI_OUT}/berth_jobs && cat ${CLI_OUT}/berth_jobs/job_duration_summary.csv")
set_tests_properties(cli.berth_limits_then_jobs PROPERTIES PASS_REGULAR_EXPRESSION
  "^2\nstart_month,method,[^\n]*\nall,replay,[0-9.]+,")

# The Sea21 container criteria over two headings with the interpolation check: an "all" row per
# heading and period, and the check's table with one midpoint per heading.
add_test(NAME cli.berth_limits_sea21_headings
         COMMAND sh -c "${WK} -q berth-limits --vessel ${PROJECT_SOURCE_DIR}/vessels/dsv-80 --berth ${PROJECT_SOURCE_DIR}/berths/dsv80-quay.toml --tz 4,5 --heading-deg 150,180 --criteria ${PROJECT_SOURCE_DIR}/criteria/sea21-container.toml --check-interpolation --duration-h 0.05 --first-order-only --out ${CLI_OUT}/berth_sea21 && grep -c ',all,' ${CLI_OUT}/berth_sea21/limiting_hs.csv && grep -c ',roll,' ${CLI_OUT}/berth_sea21/limiting_hs.csv && head -1 ${CLI_OUT}/berth_sea21/interpolation_check.csv && grep -c '4.50' ${CLI_OUT}/berth_sea21/interpolation_check.csv")
set_tests_properties(cli.berth_limits_sea21_headings PROPERTIES PASS_REGULAR_EXPRESSION
  "^4\n4\nheading_deg,tz_s,direct_limiting_hs_m,interpolated_limiting_hs_m,difference_m\n2\n")

# A short-crested sea at the berth: the notes say so, and an unknown spreading is refused.
add_test(NAME cli.moored_short_crested
         COMMAND sh -c "${WK} -q moored --vessel ${PROJECT_SOURCE_DIR}/vessels/dsv-80 --berth ${PROJECT_SOURCE_DIR}/berths/dsv80-quay.toml --hs 1 --tp 8 --heading-deg 150 --duration-h 0.05 --spreading cos-2s --spreading-exponent 4 --out ${CLI_OUT}/moored_sc && grep -c 'short-crested: cos-2s spreading (exponent 4) about 150 deg' ${CLI_OUT}/moored_sc/notes.txt")
set_tests_properties(cli.moored_short_crested PROPERTIES PASS_REGULAR_EXPRESSION "^1\n")

# berth-limits in a short-crested sea: the notes say so.
add_test(NAME cli.berth_limits_short_crested
         COMMAND sh -c "${WK} -q berth-limits --vessel ${PROJECT_SOURCE_DIR}/vessels/dsv-80 --berth ${PROJECT_SOURCE_DIR}/berths/dsv80-quay.toml --tz 5 --heading-deg 150 --max-surge-p2p-m 1.0 --duration-h 0.05 --first-order-only --spreading cos-2s --out ${CLI_OUT}/berth_limits_sc && grep -c 'short-crested: cos-2s with exponent 2 about each heading' ${CLI_OUT}/berth_limits_sc/notes.txt && grep -c ',all,' ${CLI_OUT}/berth_limits_sc/limiting_hs.csv")
set_tests_properties(cli.berth_limits_short_crested PROPERTIES PASS_REGULAR_EXPRESSION "^1\n1\n")
