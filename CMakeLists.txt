cmake_minimum_required(VERSION 3.25)
project(wetmix VERSION 0.1.0 LANGUAGES CXX C)

# wetmix: DEM for wet and dry concrete aggregates in mixers.
# One library target per folder; dependencies point down design.md's table.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(WETMIX_WERROR "Treat warnings as errors (on in CI)" OFF)
option(WETMIX_TSAN "Build with ThreadSanitizer" OFF)
option(WETMIX_NATIVE "Tune for the build machine (-march=native)" ON)
option(WETMIX_MPI "Build wetmix compare with MPI when OpenMPI is present" ON)

add_library(wetmix_warnings INTERFACE)
target_compile_options(wetmix_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       -Wno-missing-field-initializers)
if(WETMIX_WERROR)
  target_compile_options(wetmix_warnings INTERFACE -Werror)
endif()
if(WETMIX_TSAN)
  add_compile_options(-fsanitize=thread -g)
  add_link_options(-fsanitize=thread)
endif()
if(WETMIX_NATIVE AND NOT WETMIX_TSAN)
  add_compile_options(-march=native)
endif()

find_package(OpenMP REQUIRED)
# The OpenMP runtime under GCC's code: LLVM's libomp (Debian's libomp-14-dev) where it is
# installed, which implements libgomp's entry points. On the 2-vCPU bench machine the mixer step
# ran 1.3-1.4 % faster on two threads and 0.7 % on one than on libgomp, bit for bit the same
# (docs/performance.md, session 28). WETMIX_OPENMP=gomp keeps GCC's own runtime.
set(WETMIX_OPENMP "auto" CACHE STRING "OpenMP runtime of a GCC build: auto (libomp when found), llvm, gomp")
set_property(CACHE WETMIX_OPENMP PROPERTY STRINGS auto llvm gomp)
if(NOT WETMIX_OPENMP MATCHES "^(auto|llvm|gomp)$")
  message(FATAL_ERROR "WETMIX_OPENMP=${WETMIX_OPENMP}: expected auto, llvm or gomp")
endif()
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND NOT WETMIX_OPENMP STREQUAL "gomp")
  find_library(WETMIX_LIBOMP NAMES omp HINTS /usr/lib/llvm-14/lib)
  if(WETMIX_LIBOMP)
    find_package(Threads REQUIRED)
    # Compiled with -fopenmp as before; linked to libomp instead of libgomp.
    set_property(TARGET OpenMP::OpenMP_CXX PROPERTY INTERFACE_LINK_LIBRARIES ${WETMIX_LIBOMP}
                                                    Threads::Threads)
    message(STATUS "OpenMP runtime: ${WETMIX_LIBOMP}")
  elseif(WETMIX_OPENMP STREQUAL "llvm")
    message(FATAL_ERROR "WETMIX_OPENMP=llvm: libomp not found (package libomp-14-dev)")
  else()
    message(STATUS "OpenMP runtime: libgomp (libomp not found: package libomp-14-dev)")
  endif()
endif()
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
find_package(assimp REQUIRED)
find_package(embree 3 REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(GTest REQUIRED)

enable_testing()

# Each folder that exists joins the build; a folder owns its CMakeLists.txt.
# WETMIX_ONLY: a list of folders (relative to the root) to build, for working on
# one library without the rest; empty builds everything.
set(WETMIX_ONLY "" CACHE STRING "Build only these folders (e.g. geometry;tests/geometry)")
function(wetmix_wanted dir out)
  if(WETMIX_ONLY STREQUAL "" OR "${dir}" IN_LIST WETMIX_ONLY)
    set(${out} TRUE PARENT_SCOPE)
  else()
    set(${out} FALSE PARENT_SCOPE)
  endif()
endfunction()
macro(wetmix_add_if_present dir)
  wetmix_wanted(${dir} _wanted)
  if(_wanted AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endmacro()

wetmix_add_if_present(geometry)
foreach(sub moisture models core case io analysis)
  wetmix_add_if_present(src/${sub})
endforeach()
wetmix_add_if_present(render)
foreach(sub validate app)
  wetmix_add_if_present(src/${sub})
endforeach()
wetmix_add_if_present(cases)
add_subdirectory(tests)
wetmix_add_if_present(bench)
