find_package(GTest REQUIRED)
include(GoogleTest)

# The tests' temporary files go to <build>/test-tmp, never to the system's: TMPDIR is honoured by
# std::filesystem::temp_directory_path, Python's tempfile and mktemp. A first test empties the folder, a last
# one fails if any test left something in it (fixture test_tmp, tests/test_tmp.sh).
set(DPM_TEST_TMPDIR ${CMAKE_BINARY_DIR}/test-tmp)
file(MAKE_DIRECTORY ${DPM_TEST_TMPDIR})

# Unit and integration tests of the library, in one GoogleTest binary.
file(GLOB DPM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/integration/*.cpp)
add_executable(dpm_tests ${DPM_TEST_SOURCES})
target_link_libraries(dpm_tests PRIVATE dpm GTest::gtest_main VTK::CommonCore VTK::CommonDataModel VTK::IOXML
                      ${HDF5_C_LIBRARIES})
# The restart tests read HDF5 files back with the plain C API.
target_include_directories(dpm_tests PRIVATE ${HDF5_C_INCLUDE_DIRS})
target_compile_definitions(dpm_tests PRIVATE DPM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(dpm_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit" ENVIRONMENT "TMPDIR=${DPM_TEST_TMPDIR}"
                     FIXTURES_REQUIRED test_tmp)

find_package(Python3 REQUIRED COMPONENTS Interpreter)

# Every deliberately bad case file gets its expected message (file, line, key, suggestion).
add_test(NAME bad_case_corpus
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bad_cases/run_bad_cases.py $<TARGET_FILE:dpmapp>)
set_tests_properties(bad_case_corpus PROPERTIES LABELS "cli" TIMEOUT 600)

# The JSON Schema points at the right key for every YAML bad case (check-jsonschema, as in CI and editors);
# tests/bad_cases/schema_errors.txt lists the keys, and why the others are beyond a schema.
add_test(NAME bad_case_schema_errors
         COMMAND ${PROJECT_SOURCE_DIR}/.venv/bin/python ${CMAKE_CURRENT_SOURCE_DIR}/bad_cases/check_schema_errors.py
                 ${PROJECT_SOURCE_DIR}/schema/case.schema.json)
set_tests_properties(bad_case_schema_errors PROPERTIES LABELS "cli" TIMEOUT 300)

# What editors read from the schema: $id, descriptions with SI units, defaults the schema accepts, unit patterns.
add_test(NAME schema_annotations
         COMMAND ${PROJECT_SOURCE_DIR}/.venv/bin/python ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_schema_annotations.py
                 ${PROJECT_SOURCE_DIR}/schema/case.schema.json)
set_tests_properties(schema_annotations PROPERTIES LABELS "cli" TIMEOUT 300)

# Every case in cases/ passes `dpmapp check` and an independent JSON Schema validator.
add_test(NAME cases_validate
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/validate_cases.sh $<TARGET_FILE:dpmapp> ${PROJECT_SOURCE_DIR})
set_tests_properties(cases_validate PROPERTIES LABELS "cli" TIMEOUT 600)

# The command-line contract: exit codes, the schema on stdout, a short run end to end.
add_test(NAME cli_contract
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cli.py $<TARGET_FILE:dpmapp> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_contract PROPERTIES LABELS "cli" TIMEOUT 600)

# The 'hdf5' output read back by h5py (an independent reader): layout, units, shapes, values.
add_test(NAME hdf5_layout
         COMMAND ${PROJECT_SOURCE_DIR}/.venv/bin/python ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_hdf5_layout.py
                 $<TARGET_FILE:dpmapp> ${PROJECT_SOURCE_DIR})
set_tests_properties(hdf5_layout PROPERTIES LABELS "cli" TIMEOUT 300)

# `mpirun -np 1 dpmapp case.yaml` works (the executable is an MPI program): judged by mpirun's exit status
# and by the summary line, both (expect_output.py; PASS_REGULAR_EXPRESSION alone would ignore the status).
# Under AddressSanitizer, Open MPI's unloaded components hide their one-off leaks from the suppressions:
# the ranks get a preloaded dlclose that keeps them mapped (sanitizer/keep_plugins_loaded.c, lsan.supp).
set(DPM_MPIEXEC_SANITIZER_ENV)
if(CMAKE_CXX_FLAGS MATCHES "fsanitize=[^ ]*address")
  add_library(keep_plugins_loaded SHARED sanitizer/keep_plugins_loaded.c)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE DPM_LIBASAN
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(DPM_MPIEXEC_SANITIZER_ENV -x "LD_PRELOAD=${DPM_LIBASAN}:$<TARGET_FILE:keep_plugins_loaded>")
endif()
add_test(NAME mpirun_one_rank
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_output.py "stopped at step 50 .*8000 particles"
                 ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 1 ${DPM_MPIEXEC_SANITIZER_ENV} $<TARGET_FILE:dpmapp> run
                 ${PROJECT_SOURCE_DIR}/cases/bench_b1.yaml --steps 50 -o ${CMAKE_CURRENT_BINARY_DIR}/mpirun_one_rank
                 --overwrite)
set_tests_properties(mpirun_one_rank PROPERTIES LABELS "cli" TIMEOUT 120
                     ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# The parallel pieces under mpirun on 1 to 4 ranks (--oversubscribe: this machine has 2 cores).
add_executable(dpm_mpi_tests mpi/test_communicator.cpp)
target_link_libraries(dpm_mpi_tests PRIVATE dpm MPI::MPI_CXX GTest::gtest)
target_compile_definitions(dpm_mpi_tests PRIVATE OMPI_SKIP_MPICXX=1)
foreach(ranks 1 2 3 4)
  add_test(NAME mpi_np${ranks}
           COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${ranks} --oversubscribe ${DPM_MPIEXEC_SANITIZER_ENV}
                   $<TARGET_FILE:dpm_mpi_tests>)
  set_tests_properties(mpi_np${ranks} PROPERTIES LABELS "unit;mpi" TIMEOUT 120
                       ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endforeach()

# The fast tier of the validation suite (validation/run_validation.py): analytic and published references.
# Figures and the summary go to the build folder; `validation/results/` holds the committed copy.
add_test(NAME validation_fast
         COMMAND ${PROJECT_SOURCE_DIR}/.venv/bin/python ${PROJECT_SOURCE_DIR}/validation/run_validation.py
                 $<TARGET_FILE:dpmapp> --tier fast --results ${CMAKE_BINARY_DIR}/validation_results
                 --workdir ${CMAKE_BINARY_DIR}/validation_work)
set_tests_properties(validation_fast PROPERTIES LABELS "validation" TIMEOUT 1200)

# The long tier of the validation suite: the timed speed-accuracy table, Haff's law with 2,000 particles and
# the hopper discharge (Beverloo). Minutes of runs: label 'long', which `scripts/test.sh` (ctest -LE long)
# and CI leave out; run it with `ctest --test-dir build -L long`.
add_test(NAME validation_long
         COMMAND ${PROJECT_SOURCE_DIR}/.venv/bin/python ${PROJECT_SOURCE_DIR}/validation/run_validation.py
                 $<TARGET_FILE:dpmapp> --tier long --results ${CMAKE_BINARY_DIR}/validation_results_long
                 --workdir ${CMAKE_BINARY_DIR}/validation_work_long)
set_tests_properties(validation_long PROPERTIES LABELS "long" TIMEOUT 7200)  # fingering alone: ~30 min

# Checkpoint and restart end to end: restart with a later end time, SIGKILL + resume, SIGTERM, damaged files.
add_test(NAME restart_end_to_end
         COMMAND ${PROJECT_SOURCE_DIR}/.venv/bin/python ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_restart.py $<TARGET_FILE:dpmapp>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(restart_end_to_end PROPERTIES LABELS "cli" TIMEOUT 900)

# Command-line overrides (--set KEY=VALUE): free fall with an overridden gravity and end time, kept on resume.
add_test(NAME case_overrides
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_overrides.py $<TARGET_FILE:dpmapp>)
set_tests_properties(case_overrides PROPERTIES LABELS "cli" TIMEOUT 300)

# One run per folder (the lock), the cost of a draining run, progress after a restart, batch logs.
add_test(NAME run_sessions
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_sessions.py $<TARGET_FILE:dpmapp> ${PROJECT_SOURCE_DIR})
set_tests_properties(run_sessions PROPERTIES LABELS "cli" TIMEOUT 600)

# The Python reader (python/dpmapp) on a run, against the case, summary.json, free fall and the documented
# units; its offline pip install into a throwaway venv; and, where ParaView's pvpython is found, the ParaView
# script rendering a run off screen.
add_test(NAME python_reader
         COMMAND ${PROJECT_SOURCE_DIR}/.venv/bin/python ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_python_reader.py
                 $<TARGET_FILE:dpmapp> ${PROJECT_SOURCE_DIR})
add_test(NAME python_reader_install
         COMMAND ${PROJECT_SOURCE_DIR}/.venv/bin/python ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_python_install.py
                 ${PROJECT_SOURCE_DIR})
set(dpm_python_tests python_reader python_reader_install)
# -DDPM_PVPYTHON=/path/to/pvpython names one that is not on the PATH. A ParaView built for X (Debian's) needs
# a display even off screen: xvfb-run, where there is one, gives it a virtual one (24-bit: GLX needs it).
find_program(DPM_PVPYTHON pvpython)
find_program(DPM_XVFB_RUN xvfb-run)
if(DPM_PVPYTHON)
  set(dpm_virtual_display)
  if(DPM_XVFB_RUN)
    set(dpm_virtual_display ${DPM_XVFB_RUN} -a -s "-screen 0 1280x1024x24")
  endif()
  add_test(NAME paraview_show
           COMMAND ${dpm_virtual_display} ${PROJECT_SOURCE_DIR}/.venv/bin/python
                   ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_paraview_show.py $<TARGET_FILE:dpmapp> ${DPM_PVPYTHON}
                   ${PROJECT_SOURCE_DIR})
  list(APPEND dpm_python_tests paraview_show)
else()
  message(STATUS "pvpython not found: the test paraview_show (python/dpmapp/paraview_show.py in ParaView) is not registered")
endif()
set_tests_properties(${dpm_python_tests} PROPERTIES LABELS "cli" TIMEOUT 300)

# The repository stands alone: nothing tracked refers to files outside it; the project has its LICENSE.
add_test(NAME repository_stands_alone COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_standalone.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(repository_stands_alone PROPERTIES LABELS "cli" TIMEOUT 60)

# The example scenes of cases/ (drum, drum with lifters, hopper, chute, shear cell, fingering) at reduced length
# (--steps): they build, stop cleanly and keep every particle they insert (their full runs: README, 'Cases').
add_test(NAME examples_short
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_examples.py $<TARGET_FILE:dpmapp> ${PROJECT_SOURCE_DIR})
set_tests_properties(examples_short PROPERTIES LABELS "cli" TIMEOUT 300)

# Every column of every CSV output has its SI unit in the header ('time [s]'), the one the docs give.
add_test(NAME csv_units
         COMMAND ${PROJECT_SOURCE_DIR}/.venv/bin/python ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_csv_units.py $<TARGET_FILE:dpmapp>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(csv_units PROPERTIES LABELS "cli" TIMEOUT 120)

# Starting a run from another's hdf5 output: what its folder records (run.yaml, summary.json started_from), read
# back with h5py and an independent FNV-1a; a pinned checksum, a missing source.
add_test(NAME start_from_run
         COMMAND ${PROJECT_SOURCE_DIR}/.venv/bin/python ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_start_from.py $<TARGET_FILE:dpmapp>)
set_tests_properties(start_from_run PROPERTIES LABELS "cli" TIMEOUT 300)

# The coarse-graining stage end to end: mass and virial identities against particles.h5 (h5py), in-line against
# `dpmapp cg --from`, a stopped-and-resumed run against one that ran through, contact fields without contacts.
add_test(NAME cg_stage
         COMMAND ${PROJECT_SOURCE_DIR}/.venv/bin/python ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cg_stage.py $<TARGET_FILE:dpmapp>)
set_tests_properties(cg_stage PROPERTIES LABELS "cli" TIMEOUT 300)

# Every test above runs with TMPDIR=<build>/test-tmp, after test_tmp_reset and before test_tmp_clean: ctest
# adds both to any selection of tests and starts the cleanup only once all of them are done, also under -j.
get_property(dpm_script_tests DIRECTORY PROPERTY TESTS)
foreach(dpm_test IN LISTS dpm_script_tests)
  set_property(TEST ${dpm_test} APPEND PROPERTY ENVIRONMENT "TMPDIR=${DPM_TEST_TMPDIR}")
  set_property(TEST ${dpm_test} APPEND PROPERTY FIXTURES_REQUIRED test_tmp)
endforeach()
add_test(NAME test_tmp_reset COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_tmp.sh reset ${DPM_TEST_TMPDIR})
add_test(NAME test_tmp_clean COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_tmp.sh check ${DPM_TEST_TMPDIR})
set_tests_properties(test_tmp_reset PROPERTIES FIXTURES_SETUP test_tmp TIMEOUT 60)
set_tests_properties(test_tmp_clean PROPERTIES FIXTURES_CLEANUP test_tmp TIMEOUT 60)
