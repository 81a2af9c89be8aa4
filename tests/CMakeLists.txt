# tests/: GoogleTest. Labels: unit (in-process), integration (real processes, real sockets).
find_package(GTest REQUIRED)
include(GoogleTest)

add_library(hydrofrac_test_support
  support/subprocess.cpp
  support/h5_reader.cpp
  support/lattice_flows.cpp
  support/sneddon_crack.cpp
  support/kgd_comparison.cpp
  support/lefm_prenotch.cpp)
target_include_directories(hydrofrac_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${HDF5_INCLUDE_DIRS})
target_link_libraries(hydrofrac_test_support PUBLIC hydrofrac_solid hydrofrac_fluid tomlplusplus::tomlplusplus ${HDF5_C_LIBRARIES})
target_compile_definitions(hydrofrac_test_support PUBLIC
  HYDROFRAC_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  HYDROFRAC_TEST_SCRATCH="${CMAKE_BINARY_DIR}/test-scratch"
  HYDROFRAC_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs"
  HYDROFRAC_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts")

add_executable(hydrofrac_unit_tests
  unit/messages/codec_test.cpp
  unit/messages/message_validation_test.cpp
  unit/messages/scene_table_test.cpp
  unit/messages/wall_geometry_test.cpp
  unit/messages/state_file_test.cpp
  unit/coupler/run_settings_test.cpp
  unit/coupler/serial_explicit_scheme_test.cpp
  unit/coupler/implicit_schemes_test.cpp
  unit/coupler/acceleration_test.cpp
  unit/coupler/convergence_monitor_test.cpp
  unit/coupler/explicit_stability_watch_test.cpp
  unit/coupler/run_file_test.cpp
  unit/coupler/wall_snapshots_test.cpp
  unit/coupler/load_relaxation_test.cpp
  unit/coupler/session_test.cpp
  unit/coupler/process_launcher_test.cpp
  unit/solid/t3_element_test.cpp
  unit/solid/topology_test.cpp
  unit/solid/insertion_test.cpp
  unit/solid/heterogeneity_test.cpp
  unit/solid/gmres_test.cpp
  unit/solid/gmsh_mesh_test.cpp
  unit/solid/thinned_grid_test.cpp
  unit/solid/crack_measures_test.cpp
  unit/solid/crack_front_test.cpp
  unit/solid/solid_participant_test.cpp
  unit/fluid/fluid_participant_test.cpp
  unit/fluid/injection_cells_test.cpp
  unit/fluid/wall_rasterizer_test.cpp
  unit/fluid/auto_time_step_test.cpp
  unit/fluid/lubrication_test.cpp
  unit/fluid/crack_compliance_test.cpp)
target_link_libraries(hydrofrac_unit_tests PRIVATE
  hydrofrac_coupler hydrofrac_solid hydrofrac_solid_participant hydrofrac_fluid hydrofrac_reference_solid hydrofrac_reference_fluid hydrofrac_lubrication hydrofrac_test_support OpenMP::OpenMP_CXX GTest::gtest_main)
target_compile_definitions(hydrofrac_unit_tests PRIVATE HYDROFRAC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(hydrofrac_unit_tests PROPERTIES LABELS unit ENVIRONMENT OMP_NUM_THREADS=1 DISCOVERY_TIMEOUT 30)

# Verification: against analytic solutions or independent computations, each with a stated
# tolerance (PPR energy, DR against a direct solve, Sneddon).
add_executable(hydrofrac_verification_tests
  verification/solid/ppr_law_test.cpp
  verification/solid/dynamic_relaxation_test.cpp
  verification/solid/newton_solver_test.cpp
  verification/solid/sneddon_test.cpp
  verification/solid/initial_stress_test.cpp
  verification/fluid/lattice_test.cpp
  verification/fluid/wellbore_pressure_test.cpp)
target_link_libraries(hydrofrac_verification_tests PRIVATE hydrofrac_solid hydrofrac_fluid hydrofrac_test_support
  OpenMP::OpenMP_CXX GTest::gtest_main)
# One OpenMP thread per test process: ctest runs tests in parallel already.
gtest_discover_tests(hydrofrac_verification_tests PROPERTIES LABELS verification ENVIRONMENT OMP_NUM_THREADS=1
  DISCOVERY_TIMEOUT 30)

# The independent KGD reference at any toughness (scripts/kgd_reference.py, numpy only): its own
# checks against Sneddon's crack, both vertices and the M-vertex tip asymptote. Debian's python3
# (which has python3-numpy from scripts/setup.sh) first: a user's PATH may hold another one.
find_program(HYDROFRAC_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(HYDROFRAC_PYTHON3 NAMES python3)
add_test(NAME KgdReference.AgreesWithSneddonBothVerticesAndTheTipAsymptote
  COMMAND ${HYDROFRAC_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/kgd_reference.py --self-test)
set_tests_properties(KgdReference.AgreesWithSneddonBothVerticesAndTheTipAsymptote PROPERTIES LABELS verification TIMEOUT 120)
# The exact cohesive crack under a pressure of any shape (scripts/cohesive_crack_reference.py):
# Dugdale's closed forms with and without a notch and a non-uniform load, the LEFM limit.
add_test(NAME CohesiveCrackReference.AgreesWithDugdaleAndTendsToLefmAsTheZoneShrinks
  COMMAND ${HYDROFRAC_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/cohesive_crack_reference.py --self-test)
set_tests_properties(CohesiveCrackReference.AgreesWithDugdaleAndTendsToLefmAsTheZoneShrinks PROPERTIES LABELS verification TIMEOUT 120)
# The KGD comparison's measured load shape (scripts/compare_kgd.py): binned by |x| over the wetted
# segments, a dry branch left out.
add_test(NAME CompareKgd.TheMeasuredLoadShapeLeavesOutDrySegments
  COMMAND ${HYDROFRAC_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/compare_kgd.py --self-test)
set_tests_properties(CompareKgd.TheMeasuredLoadShapeLeavesOutDrySegments PROPERTIES LABELS verification TIMEOUT 60)

add_executable(hydrofrac_integration_tests
  integration/reference_run.cpp
  integration/coupled_reference_test.cpp
  integration/implicit_coupling_test.cpp
  integration/rogue_frames_test.cpp
  integration/curve_test.cpp
  integration/determinism_test.cpp
  integration/restart_test.cpp
  integration/solid_scenes_test.cpp
  integration/fluid_scenes_test.cpp
  integration/coupled_solvers_test.cpp
  integration/coupled_kgd_test.cpp
  integration/separate_hosts_test.cpp
  integration/paper_scenes_test.cpp
  integration/stability_guards_test.cpp
  integration/kgd_verification_test.cpp
  integration/lefm_prenotch_test.cpp
  integration/lubrication_scenes_test.cpp)
target_link_libraries(hydrofrac_integration_tests PRIVATE hydrofrac_test_support cppzmq GTest::gtest_main)
# The processes under test must be built before the tests run.
add_dependencies(hydrofrac_integration_tests hydrofrac-coupler hydrofrac-keygen hydrofrac-compliant-slot hydrofrac-compressible-reservoir hydrofrac-incompressible-reservoir
  hydrofrac-solid hydrofrac-fluid hydrofrac-lubrication)
target_compile_definitions(hydrofrac_integration_tests PRIVATE HYDROFRAC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Heartbeat detection is timed against the protocol's rule (last message + timeout): these
# tests run alone (RUN_SERIAL), not beside the CPU-heavy coupled runs that could starve a
# heartbeat thread and make a correct detection look late.
add_executable(hydrofrac_peer_failure_tests integration/reference_run.cpp integration/peer_failure_test.cpp)
target_link_libraries(hydrofrac_peer_failure_tests PRIVATE hydrofrac_test_support cppzmq GTest::gtest_main)
add_dependencies(hydrofrac_peer_failure_tests hydrofrac-coupler hydrofrac-compliant-slot hydrofrac-compressible-reservoir)
target_compile_definitions(hydrofrac_peer_failure_tests PRIVATE HYDROFRAC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(hydrofrac_peer_failure_tests PROPERTIES LABELS integration RUN_SERIAL TRUE
  ENVIRONMENT OMP_NUM_THREADS=1 TIMEOUT 120 DISCOVERY_TIMEOUT 30)

# TIMEOUT: the reduced kgd_verification takes 167 s alone and 195-228 s beside other tests.
gtest_discover_tests(hydrofrac_integration_tests PROPERTIES LABELS integration ENVIRONMENT OMP_NUM_THREADS=1 TIMEOUT 400
  DISCOVERY_TIMEOUT 30)

# The error-against-run-time study (not a test: it measures; scripts/study.sh runs it).
add_executable(hydrofrac-ladder-study study/ladder_study.cpp)
target_link_libraries(hydrofrac-ladder-study PRIVATE hydrofrac_test_support)

# Verification studies too long for the default test command (label study: `ctest -L study`;
# scripts/test.sh leaves them out).
add_executable(hydrofrac_study_tests study/kgd_verification_study.cpp study/kgd_implicit_study.cpp study/kgd_rock_study.cpp study/lefm_prenotch_study.cpp
  study/lubrication_implicit_study.cpp)
target_link_libraries(hydrofrac_study_tests PRIVATE hydrofrac_test_support GTest::gtest_main)
add_dependencies(hydrofrac_study_tests hydrofrac-coupler hydrofrac-solid hydrofrac-fluid hydrofrac-incompressible-reservoir hydrofrac-lubrication)
gtest_discover_tests(hydrofrac_study_tests PROPERTIES LABELS study TIMEOUT 5400 DISCOVERY_TIMEOUT 30)
