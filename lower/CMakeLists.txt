add_library(povc_lower
  builtins.cpp
  camera.cpp
  compile.cpp
  declare.cpp
  expr.cpp
  features.cpp
  fileio.cpp
  files.cpp
  functions.cpp
  interp.cpp
  objects.cpp
  scene.cpp
  scene_builder.cpp
  surface.cpp
  symbols.cpp
  transform.cpp)
target_link_libraries(povc_lower PUBLIC povc_grammar povc_ast povc_trace Threads::Threads)
