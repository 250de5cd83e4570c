# Tests of the macro solver (fe2dem_fem). One executable; each test file covers one concept.
add_executable(fem_tests
  main.cc
  loads_test.cc
  materials_test.cc
  patch_test.cc
  convergence_test.cc
  newton_test.cc
  parallel_test.cc
  restart_test.cc
  checkpoint_integrity_test.cc
  load_stepping_test.cc
  path_following_test.cc
  beam_test.cc
  refusal_test.cc
  output_test.cc
  batch_test.cc
  bad_input_test.cc)
target_link_libraries(fem_tests fe2dem_fem GTest::gtest)
target_compile_definitions(fem_tests PRIVATE FE2DEM_FEM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
deal_ii_setup_target(fem_tests)

# Serial tests (the Parallel suite needs 2 ranks and runs below).
gtest_discover_tests(fem_tests TEST_PREFIX "fem." TEST_FILTER "-Parallel.*"
                     PROPERTIES LABELS fem DISCOVERY_TIMEOUT 60)
fe2dem_add_mpi_test(fem.Parallel 2 $<TARGET_FILE:fem_tests> --gtest_filter=Parallel.*)
set_tests_properties(fem.Parallel PROPERTIES LABELS fem)

# End-to-end checks of the `fe2dem macro` command, when the whole program builds.
if(TARGET fe2dem)
  add_test(NAME fem.macro_print_parameters COMMAND fe2dem macro --print-parameters)
  set_tests_properties(fem.macro_print_parameters PROPERTIES LABELS fem
                       PASS_REGULAR_EXPRESSION "set Young's modulus *= *1e9")
  add_test(NAME fem.macro_unknown_parameter
           COMMAND fe2dem macro ${CMAKE_CURRENT_SOURCE_DIR}/data/unknown_parameter.prm)
  set_tests_properties(fem.macro_unknown_parameter PROPERTIES LABELS fem
                       PASS_REGULAR_EXPRESSION "fe2dem macro: error: .*Youngs modulus")
endif()
