include(GoogleTest)

# mpirun refuses to run as root and to start more ranks than cores unless told to.
set(FE2DEM_MPIEXEC_FLAGS --oversubscribe)
execute_process(COMMAND id -u OUTPUT_VARIABLE _uid OUTPUT_STRIP_TRAILING_WHITESPACE)
if(_uid STREQUAL "0")
  list(APPEND FE2DEM_MPIEXEC_FLAGS --allow-run-as-root)
endif()

# fe2dem_add_mpi_test(NAME RANKS COMMAND...): a ctest that runs COMMAND on RANKS MPI ranks.
function(fe2dem_add_mpi_test name ranks)
  add_test(NAME ${name}
           COMMAND ${MPIEXEC_EXECUTABLE} ${FE2DEM_MPIEXEC_FLAGS} ${MPIEXEC_NUMPROC_FLAG} ${ranks}
                   ${ARGN})
  set_tests_properties(${name} PROPERTIES PROCESSORS ${ranks})
endfunction()

add_subdirectory(dem)
if(FE2DEM_WITH_DEALII)
  add_subdirectory(fem)
  add_subdirectory(coupling)
  add_subdirectory(apps)
endif()
