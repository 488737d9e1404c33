// Whether the tracer's x86 vector code is compiled in: with POVC_SIMD set (CMake's option of the
// same name, on by default) on a target with SSE2. Everywhere else the same code paths take a
// portable scalar form that does the same float operations in the same order, so both give the
// same trees, the same hits and the same pictures.
#pragma once

#if defined(POVC_SIMD) && POVC_SIMD && defined(__SSE2__)
#define POVC_X86_SIMD 1
#else
#define POVC_X86_SIMD 0
#endif
