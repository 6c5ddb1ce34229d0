# Tests mirror src/: tests/<stage>/*_test.cpp become one GoogleTest executable per stage,
# test_<stage>, registered with CTest test by test. A stage folder may add command-line tests
# (add_test with PASS_REGULAR_EXPRESSION) in tests/<stage>/cli_tests.cmake.
find_package(GTest REQUIRED)
include(GoogleTest)

add_library(workability_test_support STATIC support/test_support.cpp support/xml_check.cpp)
target_include_directories(workability_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(workability_test_support PUBLIC workability_core GTest::gtest)
# The team's reference data: ../shared/data beside the checkout. Tests that need it skip
# with a clear message when it is absent.
target_compile_definitions(workability_test_support PUBLIC
  WORKABILITY_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data"
  WORKABILITY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

function(workability_add_stage_tests stage)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(test_${stage} ${sources})
  # A stage's tests link that stage (and what it depends on) only; tests of the command
  # line and of the whole chain link everything.
  if(TARGET workability_${stage})
    target_link_libraries(test_${stage} PRIVATE workability_${stage})
  else()
    target_link_libraries(test_${stage} PRIVATE workability_lib)
  endif()
  target_link_libraries(test_${stage} PRIVATE workability_test_support GTest::gtest_main workability_warnings)
  gtest_discover_tests(test_${stage} TEST_PREFIX "${stage}." DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS ${stage})
endfunction()

file(GLOB stage_dirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(stage IN LISTS stage_dirs)
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${stage} AND NOT stage STREQUAL "support")
    workability_add_stage_tests(${stage})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/cli_tests.cmake)
      include(${CMAKE_CURRENT_SOURCE_DIR}/${stage}/cli_tests.cmake)
    endif()
  endif()
endforeach()
