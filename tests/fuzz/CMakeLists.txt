# The libFuzzer target (clang only): tools/fuzz.sh configures build-fuzz/ with POVC_FUZZ=ON and
# the sanitizers, then runs it. Not part of the default build.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "POVC_FUZZ needs clang++ (libFuzzer): CXX=clang++ cmake -DPOVC_FUZZ=ON ...")
endif()
add_executable(fuzz_scene fuzz_scene.cpp)
target_compile_options(fuzz_scene PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_scene PRIVATE -fsanitize=fuzzer)
target_link_libraries(fuzz_scene PRIVATE povc_grammar povc_lower povc_trace)
