cmake_minimum_required(VERSION 3.20)
project(povc VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()
add_compile_options(-Wall -Wextra)

# POVC_SIMD=OFF builds the tracer's portable scalar code instead of its x86 vector code
# (trace/simd.h): the same arithmetic, so the same pictures on any target. AVX2 is used where the
# build host has it, since povc is built where it runs (POVC_AVX2=OFF builds for any x86-64), and
# for the whole program, so that inline code is the same in every file. No fused multiply-adds
# anywhere: they round differently from POV-Ray's separate operations.
option(POVC_SIMD "Use the x86 vector code paths (SSE2, and AVX where POVC_AVX2 is on)" ON)
add_compile_definitions(POVC_SIMD=$<BOOL:${POVC_SIMD}>)
add_compile_options(-ffp-contract=off)
include(CheckCXXSourceRuns)
check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"avx2\") ? 0 : 1; }" POVC_HOST_HAS_AVX2)
option(POVC_AVX2 "Use AVX2 (if the build host has it); only with POVC_SIMD" ${POVC_HOST_HAS_AVX2})
if(POVC_SIMD AND POVC_AVX2)
  add_compile_options(-mavx2 -mno-fma)
  message(STATUS "povc: x86 vector code with AVX2")
elseif(POVC_SIMD)
  message(STATUS "povc: x86 vector code with SSE2 (where the target has it)")
else()
  message(STATUS "povc: no x86 vector code (POVC_SIMD=OFF)")
endif()

# povc's own global operator new (tools/large_pages.cpp) hides every large block from a
# sanitizer's and a leak checker's view, so AUTO leaves it out wherever one is built in (and
# off Linux, whose mremap it needs).
set(POVC_LARGE_PAGES AUTO CACHE STRING "Link povc's large-page operator new: AUTO (not with sanitizers or the fuzzer), ON, OFF")
set_property(CACHE POVC_LARGE_PAGES PROPERTY STRINGS AUTO ON OFF)
set(POVC_SANITIZED OFF)
if("${CMAKE_CXX_FLAGS} ${CMAKE_EXE_LINKER_FLAGS}" MATCHES "-fsanitize=")
  set(POVC_SANITIZED ON)
endif()
if(POVC_LARGE_PAGES STREQUAL "AUTO")
  if(POVC_SANITIZED OR POVC_FUZZ OR NOT CMAKE_SYSTEM_NAME STREQUAL "Linux")
    set(POVC_USE_LARGE_PAGES OFF)
  else()
    set(POVC_USE_LARGE_PAGES ON)
  endif()
else()
  set(POVC_USE_LARGE_PAGES ${POVC_LARGE_PAGES})
  if(POVC_USE_LARGE_PAGES AND POVC_SANITIZED)
    message(WARNING "POVC_LARGE_PAGES=ON with sanitizers: they will not see povc's large blocks")
  endif()
endif()
message(STATUS "povc: large-page operator new ${POVC_USE_LARGE_PAGES}")

find_package(pegtl 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(glm REQUIRED)
find_package(doctest REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PNG REQUIRED)
# Scenes' JPEG images: libjpeg(-turbo), as a JPEG decoder of our own would be large and risky.
find_package(JPEG REQUIRED)
find_package(Freetype REQUIRED)  # the text object's TrueType fonts: a well-kept font reader, not our own
find_package(Threads REQUIRED)

# One library per stage; data flows one way: grammar -> ast -> lower -> trace.
add_subdirectory(ast)
add_subdirectory(grammar)
add_subdirectory(trace)
add_subdirectory(lower)
add_subdirectory(tools)

enable_testing()
add_subdirectory(tests)
