add_library(povc_grammar parser.cpp read_source.cpp runs.cpp stream.cpp report.cpp keywords.cpp fast_expr.cpp)
target_link_libraries(povc_grammar PUBLIC povc_ast taocpp::pegtl)
