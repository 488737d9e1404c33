add_executable(povc povc.cpp large_pages.cpp)
target_link_libraries(povc PRIVATE povc_grammar povc_lower povc_trace CLI11::CLI11)

# imgcompare: pixel comparison of two PNGs, used by the conformance tests.
add_executable(imgcompare imgcompare.cpp)
target_link_libraries(imgcompare PRIVATE PNG::PNG fmt::fmt)
