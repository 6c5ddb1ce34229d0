# Command-line tests of climate-from-series and the seasonal / replay variants of jobs.
# Good runs on the shared metocean files when they are present; bad input exits 2 with one
# line and leaves no output folder (tests/cli/expect_error.sh).
set(SERIES_WK $<TARGET_FILE:workability>)
set(SERIES_OUT ${CMAKE_BINARY_DIR}/cli_series_output)
set(SERIES_EXPECT_ERROR ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_error.sh)
set(SERIES_DATA ${PROJECT_SOURCE_DIR}/../shared/data/metocean)
set(SERIES_INPUT ${CMAKE_BINARY_DIR}/cli_series_input)
file(WRITE ${SERIES_INPUT}/tiny.csv "# hand-written\ntime,hs,tz\n2000-01-01 00:00,0.5,4\n2000-01-01 01:00,1.5,5\n2000-01-01 02:00,0.7,4\n2000-01-01 03:00,0.4,4\n")
file(WRITE ${SERIES_INPUT}/tiny.toml "file = \"tiny.csv\"\nhs_column = \"hs\"\ntz_column = \"tz\"\n")
file(WRITE ${SERIES_INPUT}/bad.toml "file = \"tiny.csv\"\nhs = \"hs\"\n")
file(WRITE ${SERIES_INPUT}/bad_value.csv "time,hs\n2000-01-01 00:00,0.5\n2000-01-01 01:00,high\n")

set(ERA5_FILE ${SERIES_DATA}/ERA5_lon109.94_lat15.51_20000101_20101231.csv)
if(EXISTS ${ERA5_FILE})
  # The folder written is accepted by climate and by jobs, with a start month and a replay.
  add_test(NAME cli.climate_from_series_era5_monthly_then_climate_and_seasonal_jobs
           COMMAND sh -c "${SERIES_WK} -q climate-from-series --input ${ERA5_FILE} --hs-column swh --tp-column pp1d --classes 0,0.5,1,1.5,2,2.5,3,4 --monthly --out ${SERIES_OUT}/era5 && ${SERIES_WK} -q climate --climate ${SERIES_OUT}/era5 --out ${SERIES_OUT}/era5_climate && head -4 ${SERIES_OUT}/era5_climate/climate_characteristics.csv && ${SERIES_WK} -q jobs --climate ${SERIES_OUT}/era5 --workable-states 3 --job-hours 240 --start-month 6 --method exact+replay --precision full --out ${SERIES_OUT}/era5_jobs && cat ${SERIES_OUT}/era5_jobs/job_duration_summary.csv")
  # Threshold 3 (Hs < 1.5 m): the all-months workable fraction 0.7047; June: replay over 7920 starts.
  set_tests_properties(cli.climate_from_series_era5_monthly_then_climate_and_seasonal_jobs PROPERTIES PASS_REGULAR_EXPRESSION
    "threshold_state,workable_fraction[^\n]*\n1,[^\n]*\n2,[^\n]*\n3,0\\.704[0-9]*,[^\n]*\nstart_month,method,mean_h,std_h,p10_h,p50_h,p90_h,mean_interruptions,mean_waiting_h,mean_penalty_h,standard_error_h,realisations,unresolved_tail_probability\n6,exact,25[0-9.]*,[^\n]*\n6,replay,252\\.589[0-9]*,[^\n]*,7920,0\n")
endif()

set(NDBC_FILE ${SERIES_DATA}/buoy_44005_2012.dat)
if(EXISTS ${NDBC_FILE})
  add_test(NAME cli.climate_from_series_ndbc_3h_rothkopf
           COMMAND sh -c "${SERIES_WK} -q climate-from-series --input ${NDBC_FILE} --classes 0,1,2,3,4 --dt 3h --chain rothkopf --out ${SERIES_OUT}/buoy && head -1 ${SERIES_OUT}/buoy/notes.txt && grep time_step_h ${SERIES_OUT}/buoy/climate.toml")
  set_tests_properties(cli.climate_from_series_ndbc_3h_rothkopf PROPERTIES PASS_REGULAR_EXPRESSION
    "8359 slots of 1 h, 12 records absent, 41 without Hs[^\n]*\ntime_step_h = 3")
endif()

function(workability_series_error name pattern)
  add_test(NAME cli.error_series_${name} COMMAND ${SERIES_EXPECT_ERROR} "${pattern}" ${SERIES_OUT}/error_${name} -- ${SERIES_WK} -q ${ARGN} --out ${SERIES_OUT}/error_${name})
endfunction()
workability_series_error(missing_input "nowhere.csv: input file not found" climate-from-series --input ${SERIES_INPUT}/nowhere.csv --hs-column hs --classes 0,1)
workability_series_error(classes_not_from_zero "--classes: the first class limit must be 0 m" climate-from-series --input ${SERIES_INPUT}/tiny.csv --hs-column hs --classes 1,2)
workability_series_error(no_hs_column "--hs-column: name the Hs column" climate-from-series --input ${SERIES_INPUT}/tiny.csv --classes 0,1)
workability_series_error(unknown_column "tiny.csv: .*swh" climate-from-series --input ${SERIES_INPUT}/tiny.csv --hs-column swh --classes 0,1)
workability_series_error(bad_value "bad_value.csv: line 3, column hs: expected a finite number, got 'high'" climate-from-series --input ${SERIES_INPUT}/bad_value.csv --hs-column hs --classes 0,1)
workability_series_error(thresholds_not_ascending "--thresholds: expected strictly ascending wave heights in m; '0.5' follows '1'" climate-from-series --input ${SERIES_INPUT}/tiny.csv --hs-column hs --classes 0,1 --thresholds 1,0.5)
workability_series_error(one_period_edge "--scatter-period-classes: expected at least two class edges" climate-from-series --input ${SERIES_INPUT}/tiny.csv --hs-column hs --classes 0,1 --scatter-period-classes 4)
workability_series_error(dt_not_a_multiple "--dt: the time step 1.5 h is not a whole multiple of the series' step 1 h" climate-from-series --input ${SERIES_INPUT}/tiny.csv --hs-column hs --classes 0,1 --dt 90min)
workability_series_error(start_month_without_monthly_chains "climate.toml: field monthly_transition_matrices: start months need monthly chains" jobs --climate ${PROJECT_SOURCE_DIR}/climates/northsea-marin1986 --workable-states 3 --job-hours 240 --start-month 3)
workability_series_error(replay_without_series "climate.toml: field state_series: replay needs the historical state series" jobs --climate ${PROJECT_SOURCE_DIR}/climates/northsea-marin1986 --workable-states 3 --job-hours 240 --method replay)
workability_series_error(start_month_unknown "--start-month: expected a month 1..12" jobs --climate ${PROJECT_SOURCE_DIR}/climates/northsea-marin1986 --workable-states 3 --job-hours 240 --start-month 13)

# A series manifest as --input; the folder is accepted by `climate` (two states, 0-1 m and 1+ m:
# the hand-written record is calm 3 of 4 hours).
add_test(NAME cli.climate_from_series_manifest_then_climate
         COMMAND sh -c "${SERIES_WK} -q climate-from-series --input ${SERIES_INPUT}/tiny.toml --classes 0,1 --out ${SERIES_OUT}/tiny && ${SERIES_WK} -q climate --climate ${SERIES_OUT}/tiny --out ${SERIES_OUT}/tiny_climate && cat ${SERIES_OUT}/tiny/states.csv ${SERIES_OUT}/tiny_climate/climate_characteristics.csv")
set_tests_properties(cli.climate_from_series_manifest_then_climate PROPERTIES PASS_REGULAR_EXPRESSION
  "state,hs_lower_m,hs_upper_m,frequency,tz_s\n1,0,1,0\\.6666[0-9]*,[0-9.]+\n2,1,,0\\.3333[0-9]*,[0-9.]+\n")
workability_series_error(manifest_unknown_key "bad.toml: .*unknown" climate-from-series --input ${SERIES_INPUT}/bad.toml --classes 0,1)
