add_executable(dem_tests
  collision_test.cc
  contact_law_test.cc
  friction_test.cc
  integrator_test.cc
  io_test.cc
  kernel_isa_test.cc
  pair_lanes_test.cc
  local_healing_test.cc
  packing_test.cc
  periodic_test.cc
  protocol_test.cc
  rve_test.cc
  pair_threads_test.cc
  species_test.cc
)
target_link_libraries(dem_tests fe2dem_dem GTest::gtest_main)
target_compile_definitions(dem_tests PRIVATE FE2DEM_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
gtest_discover_tests(dem_tests PROPERTIES LABELS dem DISCOVERY_TIMEOUT 60)
