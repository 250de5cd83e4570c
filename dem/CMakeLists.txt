# fe2dem_dem: the DEM engine. Eigen and HDF5 only, never deal.II.
add_library(fe2dem_dem
  contact_parameters.cc
  contact_table.cc
  generate.cc
  initial_scene.cc
  kernel_isa.cc
  kicks.cc
  material_regions.cc
  neighbour_list.cc
  observables.cc
  pair_kernels.cc
  pair_kernels_species.cc
  pair_threads.cc
  particles.cc
  periodic_cell.cc
  progress.cc
  runner.cc
  stability.cc
  system.cc
  wall_kernels.cc
  walls.cc
  protocols/damage.cc
  protocols/healing.cc
  protocols/relaxation.cc
  protocols/sintering.cc
  protocols/stage.cc
  protocols/stage_order.cc
  protocols/uniaxial.cc
  rve/contact_stiffness.cc
  rve/material_point.cc
  rve/preparation.cc
  rve/sample_recipe.cc
  io/csv_rows.cc
  io/curve_writer.cc
  io/hdf5_file.cc
  io/particles_csv.cc
  io/state_file.cc
  io/vtu_writer.cc
)
target_include_directories(fe2dem_dem PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(fe2dem_dem SYSTEM PUBLIC ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_link_libraries(fe2dem_dem PUBLIC Eigen3::Eigen ${HDF5_C_LIBRARIES} MPI::MPI_C)
target_compile_definitions(fe2dem_dem PUBLIC ${HDF5_C_DEFINITIONS})
# The force loops' units: their square roots inline without the errno branch (results are
# unchanged), and GCC may grow a unit of 256 loops by inlining as far as the loops need (its
# default budget, 40 %, ran out and turned Eigen's small operations into calls:
# docs/performance.md); OpenMP only there, so that the deal.II units stay without -fopenmp.
set(FE2DEM_KERNEL_OPTIONS -fno-math-errno)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # -Wno-psabi: the four-pair loop's helpers (pair_lanes.h) take and return vector types; they
  # are always inlined, so the ABI GCC warns about (AVX vectors in baseline functions) never
  # applies, and the warning cannot be silenced by a pragma at the point of instantiation.
  list(APPEND FE2DEM_KERNEL_OPTIONS --param=inline-unit-growth=1000 -Wno-psabi)
endif()
set_source_files_properties(pair_kernels.cc pair_kernels_species.cc PROPERTIES
                            COMPILE_OPTIONS "${OpenMP_CXX_FLAGS};${FE2DEM_KERNEL_OPTIONS}")
set_source_files_properties(wall_kernels.cc PROPERTIES COMPILE_OPTIONS "${FE2DEM_KERNEL_OPTIONS}")
target_link_libraries(fe2dem_dem PUBLIC ${OpenMP_CXX_LIBRARIES})
