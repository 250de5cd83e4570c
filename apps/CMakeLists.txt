# The fe2dem command. The only place that knows .prm names: each subcommand file declares its
# parameters and turns them into the config structs of the library it drives.
set(_app_sources fe2dem.cc rve.cc prm_dem.cc prm_includes.cc prm_protocol.cc macro.cc
  curves.cc prm_curves.cc curve_path.cc curves_output.cc)
add_executable(fe2dem ${_app_sources})
target_link_libraries(fe2dem fe2dem_dem fe2dem_fem fe2dem_coupling)
deal_ii_setup_target(fe2dem)
set_target_properties(fe2dem PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
