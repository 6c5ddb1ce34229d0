# Command-line tests of the climate and jobs commands: good runs write the
# contracted columns, bad input exits 2 with one line and no output folder.
set(WK $<TARGET_FILE:workability>)
set(NS ${PROJECT_SOURCE_DIR}/climates/northsea-marin1986)
set(CLI_OUT ${CMAKE_BINARY_DIR}/cli_test_output)
set(EXPECT_ERROR ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_error.sh)

add_test(NAME cli.climate_writes_characteristics
         COMMAND sh -c "${WK} --quiet climate --climate ${NS} --out ${CLI_OUT}/climate && head -2 ${CLI_OUT}/climate/climate_characteristics.csv")
set_tests_properties(cli.climate_writes_characteristics PROPERTIES PASS_REGULAR_EXPRESSION
  "threshold_state,workable_fraction,mean_workable_period_h,std_workable_period_h,workable_periods_per_year,mean_downtime_period_h[^\n]*\n1,0\\.2105")

add_test(NAME cli.jobs_both_methods
         COMMAND sh -c "${WK} -q jobs --climate ${NS} --workable-states 3 --job-hours 240 --penalty lost-work:24 --method both --realisations 20000 --out ${CLI_OUT}/jobs && cat ${CLI_OUT}/jobs/job_duration_summary.csv && head -1 ${CLI_OUT}/jobs/job_duration_cdf.csv")
set_tests_properties(cli.jobs_both_methods PROPERTIES PASS_REGULAR_EXPRESSION
  "method,mean_h,std_h,p10_h,p50_h,p90_h,mean_interruptions,mean_waiting_h[^\n]*\nexact,382\\.1,[0-9]+\\.[0-9],[^\n]*\nmonte-carlo,[^\n]*\nduration_h,probability_not_exceeded")

add_test(NAME cli.jobs_progress_on_stderr_only_without_quiet
         COMMAND sh -c "${WK} jobs --climate ${NS} --workable-states 3 --job-hours 24 --out ${CLI_OUT}/jobs_progress 2>&1 >/dev/null")
set_tests_properties(cli.jobs_progress_on_stderr_only_without_quiet PROPERTIES PASS_REGULAR_EXPRESSION "report written to")

function(workability_cli_error name pattern)
  add_test(NAME cli.error_${name} COMMAND ${EXPECT_ERROR} "${pattern}" ${CLI_OUT}/error_${name} -- ${WK} ${ARGN} --out ${CLI_OUT}/error_${name})
endfunction()
workability_cli_error(unknown_state "--workable-states: unknown state 9" jobs --climate ${NS} --workable-states 9 --job-hours 240)
workability_cli_error(resume_wider "--resume-states: resume limit 4 must not exceed" jobs --climate ${NS} --workable-states 3 --resume-states 4 --job-hours 240)
workability_cli_error(penalty_not_whole_steps "--penalty: .*whole number of 2 h climate steps" jobs --climate ${NS} --workable-states 3 --job-hours 240 --penalty lost-work:5)
workability_cli_error(penalty_syntax "--penalty: expected none, lost-work:P or restart-delay:P" jobs --climate ${NS} --workable-states 3 --job-hours 240 --penalty late)
workability_cli_error(missing_climate "nowhere/climate.toml: no climate manifest" jobs --climate ${CMAKE_BINARY_DIR}/nowhere --workable-states 3 --job-hours 240)
workability_cli_error(scatter_only_climate "has no transition matrix" jobs --climate ${PROJECT_SOURCE_DIR}/climates/northatlantic-iacs-rec34 --workable-states 3 --job-hours 240)
workability_cli_error(negative_hours "--job-hours: must be > 0" jobs --climate ${NS} --workable-states 3 --job-hours -5)
workability_cli_error(missing_option "--workable-states: give exactly one of --workable-states K, --limiting-hs H or --limits FILE" jobs --climate ${NS} --job-hours 5)

# Bad climate files, written by the test itself.
set(BAD ${CMAKE_BINARY_DIR}/cli_bad_climates)
file(MAKE_DIRECTORY ${BAD}/rowsum ${BAD}/negative ${BAD}/persistence)
file(WRITE ${BAD}/rowsum/climate.toml "name='rowsum'\ntime_step_h=3\n[states]\nfile='s.csv'\n[transition_matrix]\nfile='m.csv'\n")
file(WRITE ${BAD}/rowsum/s.csv "state,hs_lower_m,hs_upper_m\n1,0,1\n2,1,\n")
file(WRITE ${BAD}/rowsum/m.csv "state,1,2\n1,0.9,0.09\n2,0.5,0.5\n")
file(WRITE ${BAD}/negative/climate.toml "name='neg'\ntime_step_h=3\n[states]\nfile='s.csv'\n[transition_matrix]\nfile='m.csv'\n")
file(WRITE ${BAD}/negative/s.csv "state,hs_lower_m,hs_upper_m\n1,0,1\n2,1,\n")
file(WRITE ${BAD}/negative/m.csv "state,1,2\n1,1.2,-0.2\n2,0.5,0.5\n")
file(WRITE ${BAD}/persistence/climate.toml "name='p'\ntime_step_h=3\n[states]\nfile='s.csv'\n[persistence]\nfile='p.csv'\n")
file(WRITE ${BAD}/persistence/s.csv "state,hs_lower_m,hs_upper_m,frequency\n1,0,1,0.9\n2,1,,0.1\n")
file(WRITE ${BAD}/persistence/p.csv "threshold_state,mean_workable_period_h\n1,2\n")
workability_cli_error(row_sum "m.csv: row 1 \\(from state 1\\): probabilities sum to 0.99" jobs --climate ${BAD}/rowsum --workable-states 1 --job-hours 24)
workability_cli_error(negative_probability "m.csv: row 1 \\(from state 1\\), column 1: probability 1.2 is outside" climate --climate ${BAD}/negative)
workability_cli_error(inconsistent_persistence "p.csv: state 1: persistence inconsistent" climate --climate ${BAD}/persistence)

# The study and limits commands.
add_test(NAME cli.study_default_runs_the_whole_chain
         COMMAND sh -c "${WK} -q study ${PROJECT_SOURCE_DIR}/reports/default.toml --out ${CLI_OUT}/study && cat ${CLI_OUT}/study/study_summary.csv ${CLI_OUT}/study/study_ranking.csv && head -1 ${CLI_OUT}/study/dsv-80/limiting_hs.csv ${CLI_OUT}/study/dsv-80/workability.csv && ls ${CLI_OUT}/study/report.html ${CLI_OUT}/study/plots/job_duration_cdf.svg")
# The documented column order, numbers at engineering precision (durations 0.1 h, % 0.1, Hs 0.01 m).
set_tests_properties(cli.study_default_runs_the_whole_chain PROPERTIES TIMEOUT 600 PASS_REGULAR_EXPRESSION
  "vessel,policy,heading_deg,workability_pct,mean_h,std_h,p10_h,p50_h,p90_h,mean_interruptions,mean_waiting_h,mean_penalty_h,job_limit_hs_m[^\n]*\ndsv-80,fixed,180\\.0,[0-9]+\\.[0-9],[0-9]+\\.[0-9],[^\n]*,[0-9]+\\.[0-9][0-9],[0-9]+\\.[0-9][0-9],[0-9]+\\.[0-9][0-9],[a-z_]+,[^\n]*\n.*dsv-110,fixed over headings,,.*\nrank,vessel,policy,objective,value_h,margin_to_next_h.*heading_deg,tz_s,criterion,limiting_hs_m.*heading_deg,criterion,workability_pct.*report.html")
add_test(NAME cli.limits_on_a_scatter_diagram
         COMMAND sh -c "${WK} -q limits --vessel ${PROJECT_SOURCE_DIR}/vessels/dsv-110 --criteria ${PROJECT_SOURCE_DIR}/criteria/sea21-bulk-carrier.toml --scatter ${PROJECT_SOURCE_DIR}/climates/northatlantic-iacs-rec34 --headings 180,90 --out ${CLI_OUT}/limits && grep -c . ${CLI_OUT}/limits/limiting_hs.csv && grep '^90.0,all' ${CLI_OUT}/limits/workability.csv")
# 2 headings x 18 periods x (6 criteria + all) rows + header = 253 lines
set_tests_properties(cli.limits_on_a_scatter_diagram PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "^253\n90\\.0,all,[0-9]+\\.[0-9],ok")

set(BADC ${CMAKE_BINARY_DIR}/cli_bad_criteria)
file(WRITE ${BADC}/unit.toml "operation='x'\n[[criterion]]\nname='roll'\nresponse='roll'\nstatistic='mpm-n'\nstop=6\nunit='m'\n")
file(WRITE ${BADC}/study.toml "name='bad'\ncriteria='unit.toml'\nheadings_deg=[180]\n[[vessel]]\nname='v'\nfolder='${PROJECT_SOURCE_DIR}/vessels/dsv-80'\n[scatter]\nclimate='${PROJECT_SOURCE_DIR}/climates/northatlantic-iacs-rec34'\n")
file(WRITE ${BADC}/weights.toml "name='bad'\ncriteria='unit.toml'\nheadings_deg=[180, 90]\nheading_weights=[0.5, 0.6]\n[[vessel]]\nname='v'\nfolder='x'\n[scatter]\nclimate='y'\n")
workability_cli_error(bad_criteria_unit "unit.toml: criterion roll, field unit: unit 'm' does not fit" study ${BADC}/study.toml)
workability_cli_error(bad_heading_weights "weights.toml: field heading_weights: weights sum to 1.1" study ${BADC}/weights.toml)
file(WRITE ${BADC}/method.toml "name='bad'\ncriteria='unit.toml'\nheadings_deg=[180]\n[[vessel]]\nname='v'\nfolder='${PROJECT_SOURCE_DIR}/vessels/dsv-80'\nhydrodynamics='lewis'\n[scatter]\nclimate='y'\n")
workability_cli_error(bad_hydrodynamics_method "method.toml: field vessel\\[0\\]\\.hydrodynamics: expected \"strip-theory\" or \"panel-method\", got \"lewis\"" study ${BADC}/method.toml)

# The same hull by strip theory and by the panel method, side by side in one study.
add_test(NAME cli.study_strip_theory_against_the_panel_method
         COMMAND sh -c "${WK} -q study ${PROJECT_SOURCE_DIR}/reports/dsv-hydrodynamics.toml --out ${CLI_OUT}/study_hydro && cat ${CLI_OUT}/study_hydro/study_summary.csv && grep -c '3-D panel method on 48 frequencies' ${CLI_OUT}/study_hydro/notes.txt")
set_tests_properties(cli.study_strip_theory_against_the_panel_method PROPERTIES TIMEOUT 600 PASS_REGULAR_EXPRESSION
  "dsv-80-strip,fixed,180\\.0,[0-9.]+,[^\n]*\n.*dsv-80-panel,fixed,90\\.0,[0-9.]+,[^\n]*\n.*1\n")
workability_cli_error(missing_criteria "nowhere.toml: no such file \\(expected a criteria file here\\)" limits --vessel ${PROJECT_SOURCE_DIR}/vessels/dsv-80 --criteria ${BADC}/nowhere.toml --scatter ${PROJECT_SOURCE_DIR}/climates/northatlantic-iacs-rec34)
# limits as careful as a study (docs/formats/limits.md, "The scatter diagram's Hs labels"):
# the Hs label convention from the data, never assumed; --gamma only with JONSWAP; one heading syntax.
set(LIMITS_V --vessel ${PROJECT_SOURCE_DIR}/vessels/dsv-80 --criteria ${PROJECT_SOURCE_DIR}/criteria/marin-dsv.toml)
set(LIMITS_V_SH "--vessel ${PROJECT_SOURCE_DIR}/vessels/dsv-80 --criteria ${PROJECT_SOURCE_DIR}/criteria/marin-dsv.toml")
workability_cli_error(limits_scatter_without_convention "scatter.csv: header: first cell 'hs_m.tz_s' does not state whether the Hs labels are class centres or upper limits \\(hs_centre_m or hs_upper_m\\); give --hs-labels class-centre or class-upper" limits ${LIMITS_V} --scatter ${PROJECT_SOURCE_DIR}/climates/northatlantic-iacs-rec34/scatter.csv)
workability_cli_error(limits_hs_labels_contradict_the_file "--hs-labels: .*northsea-nora3-2000/scatter.csv states class-upper Hs labels \\(header 'hs_upper_m'\\), not class-centre" limits ${LIMITS_V} --scatter ${PROJECT_SOURCE_DIR}/climates/northsea-nora3-2000/scatter.csv --hs-labels class-centre)
workability_cli_error(limits_hs_labels_with_a_climate_folder "--hs-labels: .*northatlantic-iacs-rec34 is a climate folder: its climate.toml states the Hs labels; drop --hs-labels" limits ${LIMITS_V} --scatter ${PROJECT_SOURCE_DIR}/climates/northatlantic-iacs-rec34 --hs-labels class-centre)
workability_cli_error(limits_gamma_3_3_with_pierson_moskowitz "--gamma: applies to --spectrum jonswap only" limits ${LIMITS_V} --scatter ${PROJECT_SOURCE_DIR}/climates/northatlantic-iacs-rec34 --spectrum pierson-moskowitz --gamma 3.3)
workability_cli_error(limits_heading_above_360 "--headings: expected headings in 0..360 deg, got 400" limits ${LIMITS_V} --scatter ${PROJECT_SOURCE_DIR}/climates/northatlantic-iacs-rec34 --headings 180,400)
workability_cli_error(limits_heading_0_and_360 "--headings: headings 0 and 360 deg are the same direction; give one of them" limits ${LIMITS_V} --scatter ${PROJECT_SOURCE_DIR}/climates/northatlantic-iacs-rec34 --headings 0:90:360)
workability_cli_error(limits_heading_twice "--headings: heading 90 deg is given twice" limits ${LIMITS_V} --scatter ${PROJECT_SOURCE_DIR}/climates/northatlantic-iacs-rec34 --headings 90,180,90)
# A CSV that states its convention needs no --hs-labels; a range of headings; the notes a study gives.
add_test(NAME cli.limits_heading_range_on_a_stated_csv
         COMMAND sh -c "${WK} -q limits ${LIMITS_V_SH} --scatter ${PROJECT_SOURCE_DIR}/climates/northsea-nora3-2000/scatter.csv --headings 90:45:180 --out ${CLI_OUT}/limits_range && cut -d, -f1 ${CLI_OUT}/limits_range/limiting_hs.csv | uniq | tr '\\n' ' ' && echo && grep -c 'of the wave energy lies outside the RAO frequencies' ${CLI_OUT}/limits_range/notes.txt && grep -e '^headings' -e '^spectrum' -e '^criterion roll' ${CLI_OUT}/limits_range/notes.txt")
set_tests_properties(cli.limits_heading_range_on_a_stated_csv PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION
  "^heading_deg 90\\.0 135\\.0 180\\.0 \n[1-9][0-9]*\nheadings 90, 135, 180 deg relative to the bow \\(180 head seas\\). RAOs interpolated linearly between their headings, never extrapolated\nspectrum pierson-moskowitz on the scatter's tz classes. long-crested \\(no spreading\\)\ncriterion roll: statistic mpm-n \\(most probable maximum in N = 1000 oscillations\\)\n$")
# The same heading syntax in raos and moonpool (docs/formats.md, "Heading lists").
add_test(NAME cli.raos_heading_range
         COMMAND sh -c "${WK} -q raos --vessel ${PROJECT_SOURCE_DIR}/vessels/dsv-80 --headings 90:45:180 --out ${CLI_OUT}/raos_range && grep -v '^#' ${CLI_OUT}/raos_range/raos.csv | cut -d, -f3 | sort -un | tr '\\n' ' ' && echo end")
set_tests_properties(cli.raos_heading_range PROPERTIES PASS_REGULAR_EXPRESSION "^heading_deg 90 135 180 end")
workability_cli_error(raos_heading_above_360 "--headings: expected headings in 0..360 deg, got 361" raos --vessel ${PROJECT_SOURCE_DIR}/vessels/dsv-80 --headings 90:271:361)
workability_cli_error(moonpool_heading_twice "--heading-deg: heading 180 deg is given twice" moonpool --vessel ${PROJECT_SOURCE_DIR}/vessels/dsv-80 --heading-deg 180,90,180 --amplitude-m 1)
add_test(NAME cli.limits_jonswap_gamma_in_the_notes
         COMMAND sh -c "${WK} -q limits ${LIMITS_V_SH} --scatter ${PROJECT_SOURCE_DIR}/climates/northatlantic-iacs-rec34/scatter.csv --hs-labels class-centre --spectrum jonswap --gamma 2 --headings 180 --out ${CLI_OUT}/limits_jonswap && grep '^spectrum' ${CLI_OUT}/limits_jonswap/notes.txt")
set_tests_properties(cli.limits_jonswap_gamma_in_the_notes PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION
  "^spectrum jonswap \\(gamma 2\\) on the scatter's tz classes. long-crested \\(no spreading\\)\n$")

# Jobs at a limiting Hs (docs/method.md, "Job limits"): on a class edge the chain's own answer;
# between edges, with a resume limit, by both methods.
add_test(NAME cli.jobs_at_a_limit_on_a_class_edge_equals_the_states_answer
         COMMAND sh -c "${WK} -q jobs --climate ${NS} --workable-states 2 --job-hours 240 --precision full --out ${CLI_OUT}/jobs_states2 && ${WK} -q jobs --climate ${NS} --limiting-hs 2 --job-hours 240 --precision full --out ${CLI_OUT}/jobs_limit2 && cat ${CLI_OUT}/jobs_states2/job_duration_summary.csv ${CLI_OUT}/jobs_limit2/job_duration_summary.csv")
set_tests_properties(cli.jobs_at_a_limit_on_a_class_edge_equals_the_states_answer PROPERTIES PASS_REGULAR_EXPRESSION
  "\nexact,432\\.360158[^\n]*\nmethod,[^\n]*\nexact,432\\.360158")
add_test(NAME cli.jobs_between_class_edges_with_a_resume_limit
         COMMAND sh -c "${WK} -q jobs --climate ${NS} --limiting-hs 1.63 --resume-limiting-hs 1.3 --job-hours 240 --penalty restart-delay:24 --method both --realisations 20000 --out ${CLI_OUT}/jobs_limit163 && cat ${CLI_OUT}/jobs_limit163/job_duration_summary.csv && grep -c 'refined at 1.63 m (stop) and 1.3 m (resume)' ${CLI_OUT}/jobs_limit163/notes.txt")
set_tests_properties(cli.jobs_between_class_edges_with_a_resume_limit PROPERTIES PASS_REGULAR_EXPRESSION
  "\nexact,[0-9.]+,[^\n]*\nmonte-carlo,[0-9.]+,[^\n]*\n1\n")

# A hand-written series climate (1 h steps, two classes) and limit tables for the bad-input cases.
file(MAKE_DIRECTORY ${BAD}/series ${BAD}/series_no_tz)
foreach(folder series series_no_tz)
  file(WRITE ${BAD}/${folder}/climate.toml "name='${folder}'\ntime_step_h=1\n[states]\nfile='s.csv'\n[transition_matrix]\nfile='m.csv'\n[series]\nfile='series.csv'\n")
  file(WRITE ${BAD}/${folder}/s.csv "state,hs_lower_m,hs_upper_m,tz_s\n1,0,1,4\n2,1,,5\n")
  file(WRITE ${BAD}/${folder}/m.csv "state,1,2\n1,0.8,0.2\n2,0.3,0.7\n")
endforeach()
file(WRITE ${BAD}/series/series.csv "time_utc,hs_m,tz_s,tp_s,direction_deg\n2000-01-01 00:00,0.5,4,,\n2000-01-01 01:00,1.5,5,,\n2000-01-01 02:00,0.7,4,,\n2000-01-01 03:00,0.4,4.5,,\n")
file(WRITE ${BAD}/series_no_tz/series.csv "time_utc,hs_m,tz_s,tp_s,direction_deg\n2000-01-01 00:00,0.5,,,\n2000-01-01 01:00,1.5,,,\n")
set(LIMITS_HEADER "heading_deg,tz_s,criterion,limiting_hs_m,resume_limiting_hs_m,status,governing_criterion\n")
file(WRITE ${BAD}/limits.csv "${LIMITS_HEADER}180,3,all,1.2,1.1,ok,roll\n180,8,all,2,1.8,ok,roll\n")
file(WRITE ${BAD}/narrow.csv "${LIMITS_HEADER}180,5,all,1.2,1.1,ok,roll\n180,6,all,2,1.8,ok,roll\n")
add_test(NAME cli.jobs_per_step_limits_on_a_series_climate
         COMMAND sh -c "${WK} -q jobs --climate ${BAD}/series --limits ${BAD}/limits.csv --heading-deg 180 --job-hours 2 --method exact+replay --out ${CLI_OUT}/jobs_series && cat ${CLI_OUT}/jobs_series/job_duration_summary.csv")
set_tests_properties(cli.jobs_per_step_limits_on_a_series_climate PROPERTIES PASS_REGULAR_EXPRESSION
  "start_month,method,[^\n]*\nall,exact,[0-9.]+,[^\n]*\nall,replay,[0-9.]+,")
workability_cli_error(limiting_hs_zero "--limiting-hs: must be > 0 m, got 0" jobs --climate ${NS} --limiting-hs 0 --job-hours 240)
workability_cli_error(resume_above_stop "--resume-limiting-hs: must be > 0 m and not above the stop limit 2 m, got 3" jobs --climate ${NS} --limiting-hs 2 --resume-limiting-hs 3 --job-hours 240)
workability_cli_error(two_kinds_of_limit "--workable-states: give exactly one of" jobs --climate ${NS} --limiting-hs 2 --workable-states 2 --job-hours 240)
workability_cli_error(limits_on_a_chain_climate "northsea-marin1986/climate.toml: field series: --limits .* needs a series climate" jobs --climate ${NS} --limits ${BAD}/limits.csv --heading-deg 180 --job-hours 240)
workability_cli_error(limits_heading_missing "limits.csv: column heading_deg: no heading 90 deg in the table \\(it has 180\\)" jobs --climate ${BAD}/series --limits ${BAD}/limits.csv --heading-deg 90 --job-hours 2)
workability_cli_error(series_without_tz "series.csv: column tz_s: the series has no Tz values" jobs --climate ${BAD}/series_no_tz --limits ${BAD}/limits.csv --heading-deg 180 --job-hours 2)
workability_cli_error(limit_outside_the_tables_periods "narrow.csv: column tz_s: the series has Tz 4 s at 2000-01-01 00:00, outside the table's periods 5..6 s" jobs --climate ${BAD}/series --limits ${BAD}/narrow.csv --heading-deg 180 --job-hours 2)
workability_cli_error(start_state_zero "--start-state: states are numbered from 1" jobs --climate ${NS} --workable-states 2 --start-state 0 --job-hours 240)
workability_cli_error(start_state_at_a_limit "--start-state: goes with --workable-states" jobs --climate ${NS} --limiting-hs 2 --start-state 1 --job-hours 240)

# Study [job] fields are typed when the study is read: a typo fails before any hydrodynamics.
file(WRITE ${BADC}/job_method.toml "name='bad'\ncriteria='unit.toml'\nheadings_deg=[180]\n[[vessel]]\nname='v'\nfolder='${PROJECT_SOURCE_DIR}/vessels/dsv-80'\n[job]\nclimate='${NS}'\nhours=240\nmethod='fast'\n")
file(WRITE ${BADC}/job_month.toml "name='bad'\ncriteria='unit.toml'\nheadings_deg=[180]\n[[vessel]]\nname='v'\nfolder='${PROJECT_SOURCE_DIR}/vessels/dsv-80'\n[job]\nclimate='${NS}'\nhours=240\nstart_month=[1, 13]\n")
workability_cli_error(study_job_method "job_method.toml: field job.method: expected exact, monte-carlo, both, replay or exact\\+replay, got 'fast'" study ${BADC}/job_method.toml)
workability_cli_error(study_job_start_month "job_month.toml: field job.start_month: expected a month 1..12" study ${BADC}/job_month.toml)

# A study vessel from a Capytaine database (the same reader as `raos --capytaine`).
set(CAPYTAINE_BOX ${PROJECT_SOURCE_DIR}/../shared/data/hydro/capytaine-box-barge/box.nc)
if(EXISTS ${CAPYTAINE_BOX})
  file(WRITE ${BADC}/capytaine_study.toml "name='box'\ncriteria='${PROJECT_SOURCE_DIR}/criteria/sea21-bulk-carrier.toml'\nheadings_deg=[180, 90]\n[[vessel]]\nname='box'\ncapytaine='${CAPYTAINE_BOX}'\n[scatter]\nclimate='${PROJECT_SOURCE_DIR}/climates/northatlantic-iacs-rec34'\n")
  add_test(NAME cli.study_with_a_capytaine_vessel
           COMMAND sh -c "${WK} -q study ${BADC}/capytaine_study.toml --out ${CLI_OUT}/study_capytaine && cat ${CLI_OUT}/study_capytaine/study_summary.csv && grep -c 'Capytaine database' ${CLI_OUT}/study_capytaine/notes.txt")
  set_tests_properties(cli.study_with_a_capytaine_vessel PROPERTIES PASS_REGULAR_EXPRESSION
    "\nbox,fixed,180\\.0,[0-9.]+,[^\n]*\nbox,fixed,90\\.0,[0-9.]+,[^\n]*\n.*1\n")
endif()

# Hostile names: a name from a study file becomes a folder name only when it is safe.
set(HOSTILE ${CMAKE_BINARY_DIR}/cli_hostile)
set(HOSTILE_HEAD "criteria='${PROJECT_SOURCE_DIR}/criteria/marin-dsv.toml'\n[scatter]\nclimate='${PROJECT_SOURCE_DIR}/climates/northatlantic-iacs-rec34'\n")
set(HOSTILE_VESSEL "folder='${PROJECT_SOURCE_DIR}/vessels/dsv-80'\n")
file(WRITE ${HOSTILE}/escape.toml "name='bad'\nheadings_deg=[180]\n${HOSTILE_HEAD}[[vessel]]\nname='../../x'\n${HOSTILE_VESSEL}")
file(WRITE ${HOSTILE}/empty.toml "name='bad'\nheadings_deg=[180]\n${HOSTILE_HEAD}[[vessel]]\nname=''\n${HOSTILE_VESSEL}")
file(WRITE ${HOSTILE}/below.toml "name='bad'\nheadings_deg=[180]\n${HOSTILE_HEAD}[[vessel]]\nname='a/b'\n${HOSTILE_VESSEL}")
file(WRITE ${HOSTILE}/study_escape.toml "name='../../x'\nheadings_deg=[180]\n${HOSTILE_HEAD}[[vessel]]\nname='v'\n${HOSTILE_VESSEL}")
file(WRITE ${HOSTILE}/twice.toml "name='bad'\nheadings_deg=[180]\n${HOSTILE_HEAD}[[vessel]]\nname='v'\n${HOSTILE_VESSEL}[[vessel]]\nname='v'\n${HOSTILE_VESSEL}")
file(WRITE ${HOSTILE}/headings.toml "name='bad'\nheadings_deg=[180, 180]\n${HOSTILE_HEAD}[[vessel]]\nname='v'\n${HOSTILE_VESSEL}")
workability_cli_error(vessel_name_escapes "escape.toml: field vessel\\[0\\]\\.name: '../../x' cannot name an output folder" study ${HOSTILE}/escape.toml)
workability_cli_error(vessel_name_empty "empty.toml: field vessel\\[0\\]\\.name: '' cannot name an output folder" study ${HOSTILE}/empty.toml)
workability_cli_error(vessel_name_with_a_separator "below.toml: field vessel\\[0\\]\\.name: 'a/b' cannot name an output folder" study ${HOSTILE}/below.toml)
workability_cli_error(study_name_escapes "study_escape.toml: field name: '../../x' cannot name an output folder" study ${HOSTILE}/study_escape.toml)
workability_cli_error(vessel_named_twice "twice.toml: field vessel\\[1\\]\\.name: vessel 'v' is named twice" study ${HOSTILE}/twice.toml)
workability_cli_error(heading_given_twice "headings.toml: field headings_deg: heading 180 deg is given twice" study ${HOSTILE}/headings.toml)
workability_cli_error(job_hours_tiny "--job-hours: the work, 1e-09 h, is less than a thousandth of the 2 h climate step" jobs --climate ${NS} --workable-states 2 --job-hours 1e-9)
workability_cli_error(job_hours_huge "--job-hours: the work, 1e\\+12 h, is more than 100000 climate steps" jobs --climate ${NS} --workable-states 2 --job-hours 1e12)
workability_cli_error(penalty_huge "--penalty: the penalty, 1e\\+12 h, is more than 10000 climate steps" jobs --climate ${NS} --workable-states 2 --job-hours 240 --penalty lost-work:1e12)
workability_cli_error(realisations_huge "--realisations: Value 1000000000000000 not in range" jobs --climate ${NS} --workable-states 2 --job-hours 240 --method monte-carlo --realisations 1000000000000000)
file(MAKE_DIRECTORY ${HOSTILE}/step)
file(WRITE ${HOSTILE}/step/climate.toml "name='step'\ntime_step_h=1e300\n[states]\nfile='s.csv'\n[transition_matrix]\nfile='m.csv'\n")
file(WRITE ${HOSTILE}/step/s.csv "state,hs_lower_m,hs_upper_m\n1,0,1\n2,1,\n")
file(WRITE ${HOSTILE}/step/m.csv "state,1,2\n1,0.9,0.1\n2,0.5,0.5\n")
workability_cli_error(time_step_huge "step/climate.toml: field time_step_h: 1e\\+300 h is outside 1/60 .. 744 h" jobs --climate ${HOSTILE}/step --workable-states 1 --job-hours 24)
# A reducible chain (identity matrix) and a chain that never returns to the workable state.
file(MAKE_DIRECTORY ${HOSTILE}/identity ${HOSTILE}/transient)
foreach(folder identity transient)
  file(WRITE ${HOSTILE}/${folder}/climate.toml "name='${folder}'\ntime_step_h=2\n[states]\nfile='s.csv'\n[transition_matrix]\nfile='m.csv'\n")
  file(WRITE ${HOSTILE}/${folder}/s.csv "state,hs_lower_m,hs_upper_m\n1,0,1\n2,1,2\n3,2,\n")
endforeach()
file(WRITE ${HOSTILE}/identity/m.csv "state,1,2,3\n1,1,0,0\n2,0,1,0\n3,0,0,1\n")
file(WRITE ${HOSTILE}/transient/m.csv "state,1,2,3\n1,0,1,0\n2,0,0.9,0.1\n3,0,0.2,0.8\n")
workability_cli_error(reducible_chain_in_jobs "identity/m.csv: .*reducible.*no one climate to start a job from" jobs --climate ${HOSTILE}/identity --workable-states 1 --job-hours 24)
workability_cli_error(reducible_chain_in_climate "identity/m.csv: .*reducible" climate --climate ${HOSTILE}/identity)
workability_cli_error(job_that_can_never_start "--job-hours: the job can never start" jobs --climate ${HOSTILE}/transient --workable-states 1 --job-hours 24)

# SIGTERM (as SIGINT) stops a long run within a block of work: exit status 130, one line, and
# no output folder (core/interrupt.hpp).
add_test(NAME cli.interrupted_run_leaves_no_output
         COMMAND sh -c "rm -rf ${CLI_OUT}/interrupted; ${WK} -q jobs --climate ${NS} --workable-states 3 --job-hours 240 --method monte-carlo --realisations 100000000 --out ${CLI_OUT}/interrupted & pid=$!; sleep 1; kill -TERM $pid; wait $pid; echo status=$?; if [ -e ${CLI_OUT}/interrupted ]; then echo left-behind; else echo clean; fi")
set_tests_properties(cli.interrupted_run_leaves_no_output PROPERTIES PASS_REGULAR_EXPRESSION
  "interrupted; no output was written\nstatus=130\nclean")

# A response table (docs/response_table.md): 2 headings x 2 periods x 2 heights x the DSV's six
# motion criteria, its header, its rows and its manifest's criteria.
add_test(NAME cli.response_table_dsv80
         COMMAND sh -c "${WK} -q response-table --vessel ${PROJECT_SOURCE_DIR}/vessels/dsv-80 --criteria ${PROJECT_SOURCE_DIR}/criteria/marin-dsv-motions.toml --headings 90,180 --tz 6,8 --hs 1,2 --out ${CLI_OUT}/response_table && head -1 ${CLI_OUT}/response_table/response_table.csv && grep -c , ${CLI_OUT}/response_table/response_table.csv && grep '^criteria_names' ${CLI_OUT}/response_table/manifest.toml")
set_tests_properties(cli.response_table_dsv80 PROPERTIES PASS_REGULAR_EXPRESSION
                     "^heading_deg,tz_s,hs_m,criterion,value,unit,stop_limit,utilisation\n49\ncriteria_names = \\[\"heave\", \"pitch\", \"roll\"")

# A forecast against a small dsv-80 table (docs/forecast.md): its header, the step above the
# table reported per step and never a go, two windows around it.
add_test(NAME cli.forecast_dsv80
         COMMAND sh -c "${WK} -q response-table --vessel ${PROJECT_SOURCE_DIR}/vessels/dsv-80 --criteria ${PROJECT_SOURCE_DIR}/criteria/marin-dsv-motions.toml --headings 90,180 --tz 6,8 --hs 1,2 --check-points 0 --out ${CLI_OUT}/forecast_table && ${WK} -q forecast --forecast ${PROJECT_SOURCE_DIR}/tests/forecast/data/head_seas_6h.csv --wind-column wind_speed_m_s --table ${CLI_OUT}/forecast_table --vessel ${PROJECT_SOURCE_DIR}/vessels/dsv-80 --criteria ${PROJECT_SOURCE_DIR}/criteria/marin-dsv-motions.toml --vessel-heading-deg 0 --alpha 0.9 --out ${CLI_OUT}/forecast && head -1 ${CLI_OUT}/forecast/forecast_operability.csv && grep -o 'outside-table,Hs 2.50 m above the table.s largest 2 m' ${CLI_OUT}/forecast/forecast_operability.csv && cut -d, -f1-5 ${CLI_OUT}/forecast/forecast_windows.csv && grep -c workable.window ${CLI_OUT}/forecast/forecast_timeline.svg")
set_tests_properties(cli.forecast_dsv80 PROPERTIES PASS_REGULAR_EXPRESSION
                     "^time_utc,lead_h,hs_m,tz_s,relative_heading_deg,alpha,heave_m,heave_utilisation,[^\n]*,governing,max_utilisation,decision,reason\noutside-table,Hs 2.50 m above the table.s largest 2 m\nwindow,start_utc,end_utc,length_h,steps\n1,2000-01-01 00:00,2000-01-01 02:00,2,2\n2,2000-01-01 03:00,2000-01-01 06:00,3,3\n1\n$")

# A berthed ship's response table (docs/response_table.md): dsv-80 at its quay, every criterion
# from time-domain runs on the table's grid (2 periods x 2 heights, 0.2 h runs), and the manifest
# holding the berth's digest beside the vessel's.
add_test(NAME cli.response_table_berthed
         COMMAND sh -c "${WK} -q response-table --vessel ${PROJECT_SOURCE_DIR}/vessels/dsv-80 --berth ${PROJECT_SOURCE_DIR}/berths/dsv80-quay.toml --criteria ${PROJECT_SOURCE_DIR}/criteria/sea21-container.toml --headings 150 --tz 5,7 --hs 0.5,1 --check-points 0 --moored-duration-h 0.2 --out ${CLI_OUT}/response_table_berthed && grep -c , ${CLI_OUT}/response_table_berthed/response_table.csv && grep '^vessel_digest' ${CLI_OUT}/response_table_berthed/manifest.toml && grep -c 'moored grid' ${CLI_OUT}/response_table_berthed/manifest.toml")
set_tests_properties(cli.response_table_berthed PROPERTIES PASS_REGULAR_EXPRESSION
                     "^25\nvessel_digest = \"[0-9a-f]+\\+[0-9a-f]+\"\n[1-9]")

# A sweep with a failed site (docs/sweep.md): it completes, writes every table, lists the failed
# site with its reason, and exits with status 4.
add_test(NAME cli.sweep_with_a_bad_site
         COMMAND sh -c "${WK} -q sweep ${PROJECT_SOURCE_DIR}/tests/study/data/sweep_with_a_bad_site.toml --out ${CLI_OUT}/sweep; echo status $?; cut -d, -f1-6 ${CLI_OUT}/sweep/sweep_results.csv | head -2; grep -c '^marin,' ${CLI_OUT}/sweep/sweep_results.csv; cut -c1-40 ${CLI_OUT}/sweep/sweep_errors.csv")
set_tests_properties(cli.sweep_with_a_bad_site PROPERTIES PASS_REGULAR_EXPRESSION
                     "status 4\nsite,vessel,heading_policy,heading_deg,start_month,method\nmarin,dsv-80,fixed,180.0,all,exact\n9\nsite,reason\nscatter-only,")
