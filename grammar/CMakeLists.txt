add_library(povc_grammar keywords.cpp lexer.cpp structure.cpp runs.cpp stream.cpp read_source.cpp)
target_link_libraries(povc_grammar PUBLIC povc_ast taocpp::pegtl Threads::Threads)
