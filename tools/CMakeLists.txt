add_executable(povc povc.cpp)
target_link_libraries(povc PRIVATE povc_grammar povc_lower povc_trace CLI11::CLI11)
