cmake_minimum_required(VERSION 3.16)

# deal.II 9.4 defaults to Debug; fe2dem is a simulation code, so Release unless asked otherwise.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

project(fe2dem LANGUAGES CXX C)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
endif()
option(FE2DEM_NATIVE "Compile for the build machine's CPU (-march=native)" OFF)
if(FE2DEM_NATIVE)
  add_compile_options(-march=native)
endif()
add_compile_options(-Wall -Wextra)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
set(HDF5_PREFER_PARALLEL ON)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(MPI REQUIRED COMPONENTS CXX C)
# threads over one large system's pair loop (dem/pair_threads.h); GCC's own libgomp
find_package(OpenMP REQUIRED COMPONENTS CXX)
option(FE2DEM_WITH_DEALII "Build the deal.II parts (fem/, apps/); OFF builds the DEM engine alone" ON)
if(FE2DEM_WITH_DEALII)
  find_package(deal.II 9.4 REQUIRED HINTS ${DEAL_II_DIR} $ENV{DEAL_II_DIR})
endif()
find_package(GTest REQUIRED)

enable_testing()

add_subdirectory(dem)
if(FE2DEM_WITH_DEALII)
  add_subdirectory(fem)
  add_subdirectory(coupling)
  add_subdirectory(apps)
endif()
add_subdirectory(tests)
add_subdirectory(bench)
