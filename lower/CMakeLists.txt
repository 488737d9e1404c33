add_library(povc_lower lower.cpp)
target_link_libraries(povc_lower PUBLIC povc_ast povc_trace)
