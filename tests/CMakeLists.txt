# Unit tests: every tests/unit/*.cpp in one doctest binary, on povc's own allocator where povc
# has it, run by ctest case by case.
file(GLOB unit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
if(NOT POVC_USE_LARGE_PAGES)
  list(FILTER unit_sources EXCLUDE REGEX "/large_pages_test\\.cpp$")
endif()
add_executable(povc_unit ${unit_sources})
target_link_libraries(povc_unit PRIVATE povc_grammar povc_lower povc_trace povc_allocator doctest::doctest)
include(${doctest_DIR}/doctest.cmake)
doctest_discover_tests(povc_unit)

# Corpora: a new case is a new file pair; each folder's CMakeLists adds its cases.
foreach(corpus grammar conformance cli samples hostile sanitizer)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${corpus}/CMakeLists.txt)
    add_subdirectory(${corpus})
  endif()
endforeach()

# The fuzz target, only where asked for (it needs clang's libFuzzer): tools/fuzz.sh.
option(POVC_FUZZ "Build the libFuzzer target tests/fuzz (clang only)" OFF)
if(POVC_FUZZ)
  add_subdirectory(fuzz)
endif()
