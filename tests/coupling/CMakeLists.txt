# Tests of the FE^2 coupling (coupling/): the RVE material against the standalone material point,
# threads, ranks, restart, refusal, healing per point, the elastic range, the consistent tangent,
# bad input.
# the fem tests' main: MPI once, deal.II's own work on one thread
add_executable(coupling_tests
  ${PROJECT_SOURCE_DIR}/tests/fem/main.cc
  elastic_range_test.cc
  rve_adaptivity_test.cc
  rve_material_test.cc
  rve_parallel_test.cc
  rve_sharing_test.cc
  rve_tangent_test.cc
  rve_bad_input_test.cc)
target_link_libraries(coupling_tests fe2dem_dem fe2dem_fem fe2dem_coupling GTest::gtest)
target_compile_definitions(coupling_tests PRIVATE FE2DEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
deal_ii_setup_target(coupling_tests)

gtest_discover_tests(coupling_tests TEST_PREFIX "coupling." TEST_FILTER "-Ranks.*"
                     PROPERTIES LABELS coupling DISCOVERY_TIMEOUT 60)
fe2dem_add_mpi_test(coupling.Ranks 2 $<TARGET_FILE:coupling_tests> --gtest_filter=Ranks.*)
set_tests_properties(coupling.Ranks PROPERTIES LABELS coupling)
