add_library(povc_lower
  builtins.cpp
  camera.cpp
  eval.cpp
  lower.cpp
  objects.cpp
  surface.cpp
  symbols.cpp
  transform.cpp)
target_link_libraries(povc_lower PUBLIC povc_ast povc_trace Threads::Threads)
