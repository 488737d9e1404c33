add_library(povc_lower
  builtins.cpp
  camera.cpp
  compile.cpp
  csg.cpp
  declare.cpp
  expr.cpp
  features.cpp
  fileio.cpp
  normal.cpp
  texture.cpp
  files.cpp
  functions.cpp
  interp.cpp
  expr_cache.cpp
  objects.cpp
  ranges.cpp
  scene.cpp
  scene_builder.cpp
  shape/blob.cpp
  shape/disc.cpp
  shape/font.cpp
  shape/height_field.cpp
  shape/lathe.cpp
  shape/poly.cpp
  shape/prism.cpp
  shape/shapes.cpp
  shape/superellipsoid.cpp
  shape/text.cpp
  shape/torus.cpp
  surface.cpp
  symbols.cpp
  transform.cpp)
target_link_libraries(povc_lower PUBLIC povc_grammar povc_ast povc_trace Threads::Threads)
# The text object reads TrueType fonts with FreeType.
target_link_libraries(povc_lower PRIVATE Freetype::Freetype)
