# The process's allocation policy (global operator new and delete). povc, the unit tests and
# the sanitizer self-test all link povc_allocator, so that they run on whatever povc runs on;
# without POVC_USE_LARGE_PAGES it is empty and they run on the C++ library's own.
add_library(povc_allocator INTERFACE)
if(POVC_USE_LARGE_PAGES)
  add_library(povc_large_pages OBJECT large_pages.cpp)
  target_sources(povc_allocator INTERFACE $<TARGET_OBJECTS:povc_large_pages>)
endif()

add_executable(povc povc.cpp)
target_link_libraries(povc PRIVATE povc_grammar povc_lower povc_trace povc_allocator CLI11::CLI11)

# imgcompare: pixel comparison of two PNGs, used by the conformance tests.
add_executable(imgcompare imgcompare.cpp)
target_link_libraries(imgcompare PRIVATE PNG::PNG fmt::fmt)
