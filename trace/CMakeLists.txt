add_library(povc_trace ir_dump.cpp render.cpp image_file.cpp)
target_include_directories(povc_trace PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(povc_trace PUBLIC glm::glm fmt::fmt PNG::PNG Threads::Threads)
