add_library(povc_ast
  source.cpp
  diagnostics.cpp
  names.cpp
  arena.cpp
  chunk_cache.cpp
  node_pool.cpp
  walk.cpp
  print_text.cpp
  print_json.cpp)
target_include_directories(povc_ast PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(povc_ast PUBLIC fmt::fmt)
