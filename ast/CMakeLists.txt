add_library(povc_ast
  source.cpp
  diagnostics.cpp
  print.cpp)
target_include_directories(povc_ast PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(povc_ast PUBLIC fmt::fmt)
