add_library(povc_trace
  bounds.cpp
  bvh.cpp
  csg.cpp
  noise.cpp
  pattern.cpp
  height_image.cpp
  image_file.cpp
  ir_dump.cpp
  ir_sdl.cpp
  primitive.cpp
  parallel.cpp
  progress.cpp
  render.cpp
  shape/blob.cpp
  shape/disc.cpp
  shape/height_field.cpp
  shape/lathe.cpp
  shape/polynomial.cpp
  shape/prism.cpp
  shape/sor.cpp
  shape/spline2d.cpp
  shape/torus.cpp
  tracer.cpp
  world.cpp)
target_include_directories(povc_trace PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(povc_trace PUBLIC glm::glm fmt::fmt PNG::PNG Threads::Threads)
