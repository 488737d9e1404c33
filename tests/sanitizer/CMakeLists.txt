# The sanitizer build's self-test (selftest.cpp), only in a build with AddressSanitizer, which
# is what it tests: each deliberate error must come out as AddressSanitizer's report. Linked
# as povc is, so that an allocator that blinds the sanitizers there fails these tests too.
if(NOT "${CMAKE_CXX_FLAGS} ${CMAKE_EXE_LINKER_FLAGS}" MATCHES "-fsanitize=[^ ]*address")
  return()
endif()
add_executable(sanitizer_selftest selftest.cpp)
target_link_libraries(sanitizer_selftest PRIVATE povc_allocator)

add_test(NAME sanitizer/use_after_free_of_4_mib COMMAND sanitizer_selftest use-after-free)
set_tests_properties(sanitizer/use_after_free_of_4_mib PROPERTIES
  PASS_REGULAR_EXPRESSION "AddressSanitizer: heap-use-after-free.*inside of 4194304-byte region")
add_test(NAME sanitizer/leak_of_4_mib COMMAND sanitizer_selftest leak)
set_tests_properties(sanitizer/leak_of_4_mib PROPERTIES
  PASS_REGULAR_EXPRESSION "LeakSanitizer: detected memory leaks.*Direct leak of 4194304 byte")
# The same allocations without the errors: no report, so the two above answer to the errors.
add_test(NAME sanitizer/clean COMMAND sanitizer_selftest clean)
set_tests_properties(sanitizer/clean PROPERTIES FAIL_REGULAR_EXPRESSION "Sanitizer")
