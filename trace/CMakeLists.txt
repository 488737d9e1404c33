add_library(povc_trace
  bounds.cpp
  bvh.cpp
  csg.cpp
  noise.cpp
  normal.cpp
  pattern.cpp
  image_file.cpp
  ir_dump.cpp
  ir_sdl.cpp
  primitive.cpp
  parallel.cpp
  progress.cpp
  render.cpp
  tracer.cpp
  world.cpp)
target_include_directories(povc_trace PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(povc_trace PUBLIC glm::glm fmt::fmt PNG::PNG Threads::Threads)
