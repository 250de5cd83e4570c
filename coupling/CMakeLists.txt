# fe2dem_coupling: the FE^2 glue, the one place where dem/ and fem/ (deal.II) meet: the
# RVE-backed fem material (registered by name with fem's material registry), its parallel
# evaluation and per-point healing, and the .prm pieces of DEM samples shared by the commands.
# An OBJECT library, as fem's: the material registers itself at static initialisation.
add_library(fe2dem_coupling OBJECT
  dem_parameters.cc
  elastic_range.cc
  sample_set.cc
  rve_material.cc
  rve_material_model.cc
  shared_points.cc)
target_include_directories(fe2dem_coupling INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(fe2dem_coupling fe2dem_dem fe2dem_fem)
deal_ii_setup_target(fe2dem_coupling)
