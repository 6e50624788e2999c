# fuzz/: the libFuzzer targets (clang only), built with -DSPH_FUZZ=ON in a build directory of their
# own (tools/fuzz.sh); the sph library is then compiled with coverage instrumentation and ASan/UBSan.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SPH_FUZZ=ON needs clang (libFuzzer): configure with CC=clang CXX=clang++")
endif()
foreach(target fuzz_scene_loader fuzz_snapshot_reader)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE sphlib sph_warnings)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
