# bench-A entry point (docs/performance.md); built with the project, run by hand or by
# bench/run_peers.sh, never by ctest.
add_executable(bench_a bench_a.cc)
target_link_libraries(bench_a fe2dem_dem)
add_executable(dt_accuracy dt_accuracy.cc)
target_link_libraries(dt_accuracy fe2dem_dem)
add_executable(rve_accuracy rve_accuracy.cc)
target_link_libraries(rve_accuracy fe2dem_dem)
add_executable(vtu_write vtu_write.cc)
target_link_libraries(vtu_write fe2dem_dem)
