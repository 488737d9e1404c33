# The process's allocation policy (global operator new and delete): an object library, so that
# the unit tests run on it too.
add_library(povc_large_pages OBJECT large_pages.cpp)

add_executable(povc povc.cpp $<TARGET_OBJECTS:povc_large_pages>)
target_link_libraries(povc PRIVATE povc_grammar povc_lower povc_trace CLI11::CLI11)

# imgcompare: pixel comparison of two PNGs, used by the conformance tests.
add_executable(imgcompare imgcompare.cpp)
target_link_libraries(imgcompare PRIVATE PNG::PNG fmt::fmt)
