# The sweep over MPI ranks against the single-process sweep (docs/sweep.md): two ranks on this
# machine (loopback only), the same tables byte for byte. Only when the build has MPI.
if(WORKABILITY_HAVE_MPI AND MPIEXEC_EXECUTABLE)
  set(SWEEP_OUT ${CMAKE_BINARY_DIR}/cli_test_output/sweep_mpi)
  add_test(NAME study.sweep_mpi_matches_single_process
           COMMAND sh -c "rm -rf ${SWEEP_OUT} && mkdir -p ${SWEEP_OUT} && ${MPIEXEC_EXECUTABLE} --oversubscribe --mca btl self,vader -np 2 $<TARGET_FILE:workability-sweep-mpi> -q ${PROJECT_SOURCE_DIR}/tests/study/data/sweep_three_sites.toml --out ${SWEEP_OUT}/mpi >/dev/null 2>&1; echo mpi $?; $<TARGET_FILE:workability> -q sweep ${PROJECT_SOURCE_DIR}/tests/study/data/sweep_three_sites.toml --out ${SWEEP_OUT}/one 2>/dev/null; echo one $?; for f in sweep_results.csv sweep_sites.csv sweep_errors.csv notes.txt; do cmp ${SWEEP_OUT}/one/$f ${SWEEP_OUT}/mpi/$f && echo same $f; done; grep -c , ${SWEEP_OUT}/mpi/sweep_results.csv")
  set_tests_properties(study.sweep_mpi_matches_single_process PROPERTIES
                       ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
                       PASS_REGULAR_EXPRESSION "mpi 4\none 4\nsame sweep_results.csv\nsame sweep_sites.csv\nsame sweep_errors.csv\nsame notes.txt\n19\n"
                       LABELS study)
  # The same with the study's [operation]: its own table crosses the ranks too.
  set(SWEEP_OP_OUT ${CMAKE_BINARY_DIR}/cli_test_output/sweep_mpi_operation)
  add_test(NAME study.sweep_mpi_with_an_operation_matches_single_process
           COMMAND sh -c "rm -rf ${SWEEP_OP_OUT} && mkdir -p ${SWEEP_OP_OUT} && ${MPIEXEC_EXECUTABLE} --oversubscribe --mca btl self,vader -np 2 $<TARGET_FILE:workability-sweep-mpi> -q ${PROJECT_SOURCE_DIR}/tests/study/data/sweep_operation_three_sites.toml --out ${SWEEP_OP_OUT}/mpi >/dev/null 2>&1; echo mpi $?; $<TARGET_FILE:workability> -q sweep ${PROJECT_SOURCE_DIR}/tests/study/data/sweep_operation_three_sites.toml --out ${SWEEP_OP_OUT}/one 2>/dev/null; echo one $?; for f in sweep_results.csv sweep_sites.csv sweep_operation_results.csv sweep_errors.csv notes.txt; do cmp ${SWEEP_OP_OUT}/one/$f ${SWEEP_OP_OUT}/mpi/$f && echo same $f; done; grep -c , ${SWEEP_OP_OUT}/mpi/sweep_operation_results.csv")
  set_tests_properties(study.sweep_mpi_with_an_operation_matches_single_process PROPERTIES
                       ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
                       PASS_REGULAR_EXPRESSION "mpi 4\none 4\nsame sweep_results.csv\nsame sweep_sites.csv\nsame sweep_operation_results.csv\nsame sweep_errors.csv\nsame notes.txt\n3\n"
                       LABELS study)
endif()
