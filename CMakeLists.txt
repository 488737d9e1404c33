cmake_minimum_required(VERSION 3.20)
project(povc VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()
add_compile_options(-Wall -Wextra)

find_package(pegtl 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(glm REQUIRED)
find_package(doctest REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)

# One library per stage; data flows one way: grammar -> ast -> lower -> trace.
add_subdirectory(ast)
add_subdirectory(grammar)
add_subdirectory(trace)
add_subdirectory(lower)
add_subdirectory(tools)

enable_testing()
add_subdirectory(tests)
