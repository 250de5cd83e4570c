# fe2dem_fem: deal.II macro solver (see issue 5 and docs/fem.md). Never includes dem/ headers.
# The heavy deal.II templates live in solid.cc, output.cc and checkpoint.cc (dim = 2, 3).
# An OBJECT library: the material models register themselves at static initialisation, which
# an archive would drop (nothing refers to their object files by name).
add_library(fe2dem_fem OBJECT
  loads.cc
  parameters.cc
  mesh.cc
  materials/elastic.cc
  materials/damage.cc
  materials/registry.cc
  ordered_system.cc
  opening_control.cc
  point_list.cc
  solid.cc
  output.cc
  checkpoint_manifest.cc
  checkpoint.cc)
target_include_directories(fe2dem_fem INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/..)
deal_ii_setup_target(fe2dem_fem)
# zlib's CRC-32 checks checkpoint files before a restart trusts them (fem/checkpoint_manifest.h).
find_package(ZLIB REQUIRED)
target_link_libraries(fe2dem_fem ZLIB::ZLIB)
