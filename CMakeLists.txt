# Top-level build of the SPH solver: the sph library, the sph executable, tests and benchmarks.
cmake_minimum_required(VERSION 3.18)
project(sph VERSION 0.1.0 LANGUAGES CXX C)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SPH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SPH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SPH_WERROR "Treat compiler warnings as errors (switch off for compilers that warn differently)" ON)

# The warning flags of every target of this project (library, executable, tests, benchmarks):
# link sph_warnings PRIVATE to each new target.
add_library(sph_warnings INTERFACE)
target_compile_options(sph_warnings INTERFACE -Wall -Wextra $<$<BOOL:${SPH_WERROR}>:-Werror>)

if(SPH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
# The libFuzzer targets of fuzz/ (clang only; tools/fuzz.sh): everything compiled with coverage
# instrumentation for the fuzzer and with ASan/UBSan.
option(SPH_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang; see tools/fuzz.sh)" OFF)
if(SPH_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(MPI REQUIRED COMPONENTS CXX C)
set(HDF5_PREFER_PARALLEL ON)
find_package(HDF5 REQUIRED COMPONENTS C)
if(NOT HDF5_IS_PARALLEL)
  message(FATAL_ERROR "The HDF5 found (${HDF5_C_INCLUDE_DIRS}) is not parallel: install libhdf5-openmpi-dev")
endif()
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_path(METIS_INCLUDE_DIR metis.h REQUIRED)
find_library(METIS_LIBRARY metis REQUIRED)

file(GLOB_RECURSE SPH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*.cpp)
list(REMOVE_ITEM SPH_SOURCES ${CMAKE_SOURCE_DIR}/src/main.cpp)

add_library(sphlib STATIC ${SPH_SOURCES})
target_include_directories(sphlib PUBLIC ${CMAKE_SOURCE_DIR}/include ${HDF5_C_INCLUDE_DIRS} ${METIS_INCLUDE_DIR})
target_compile_definitions(sphlib PUBLIC SPH_VERSION="${PROJECT_VERSION}" ${HDF5_C_DEFINITIONS})
target_link_libraries(sphlib PRIVATE sph_warnings)
target_link_libraries(sphlib PUBLIC MPI::MPI_CXX ${HDF5_C_LIBRARIES} Eigen3::Eigen yaml-cpp ${METIS_LIBRARY})

add_executable(sph src/main.cpp)
target_link_libraries(sph PRIVATE sphlib sph_warnings)
# `sph --version` names the git commit the build was configured from (none outside a git checkout).
execute_process(COMMAND git -C ${CMAKE_SOURCE_DIR} rev-parse --short=12 HEAD
                OUTPUT_VARIABLE SPH_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
target_compile_definitions(sph PRIVATE SPH_GIT_COMMIT="${SPH_GIT_COMMIT}")

if(SPH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(benchmarks)
if(SPH_FUZZ)
  add_subdirectory(fuzz)
endif()

# Every compiled target of this project must carry the warning flags: fail the configure step
# when one does not link sph_warnings.
function(sph_check_warnings dir)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(target IN LISTS targets)
    get_target_property(type ${target} TYPE)
    if(type MATCHES "^(EXECUTABLE|STATIC_LIBRARY|SHARED_LIBRARY|MODULE_LIBRARY|OBJECT_LIBRARY)$")
      get_target_property(libs ${target} LINK_LIBRARIES)
      if(NOT "sph_warnings" IN_LIST libs)
        message(FATAL_ERROR "target ${target} does not link sph_warnings (-Wall -Wextra -Werror)")
      endif()
    endif()
  endforeach()
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(subdir IN LISTS subdirs)
    sph_check_warnings(${subdir})
  endforeach()
endfunction()
sph_check_warnings(${CMAKE_SOURCE_DIR})
