# The hostile-input suite (tests/hostile/README.md): one CTest test per case of cases.txt, named
# hostile.<case>, each run by run_case.sh against the built executable. Cases that need the
# team's reference data skip (exit 77) when ../shared/data is absent.
set(HOSTILE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/hostile)
set(HOSTILE_SCRATCH ${CMAKE_BINARY_DIR}/hostile_scratch)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${HOSTILE_DIR}/cases.txt)
file(STRINGS ${HOSTILE_DIR}/cases.txt hostile_lines REGEX "^[A-Za-z0-9_.+-]+ ;; ")
foreach(line IN LISTS hostile_lines)
  string(REGEX MATCH "^[A-Za-z0-9_.+-]+" case_name "${line}")
  add_test(NAME hostile.${case_name}
           COMMAND ${HOSTILE_DIR}/run_case.sh ${HOSTILE_DIR}/cases.txt ${case_name} $<TARGET_FILE:workability>
                   ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/../shared/data ${HOSTILE_SCRATCH})
  set_tests_properties(hostile.${case_name} PROPERTIES SKIP_RETURN_CODE 77 LABELS hostile)
endforeach()

# The mechanisms above are the only way in and out (one_way_in_and_out.sh).
add_test(NAME hostile.files_are_read_and_written_in_one_place
         COMMAND ${HOSTILE_DIR}/one_way_in_and_out.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(hostile.files_are_read_and_written_in_one_place PROPERTIES LABELS hostile)
