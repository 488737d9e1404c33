// The 2 MiB chunks that pooled AST memory is carved from, and the process-wide list of chunks
// given back by released arenas. A streamed parse frees a run's AST as soon as it is lowered;
// the next run's arena takes the same chunks, whose pages are already faulted in, instead of
// touching fresh memory (first touches cost more than the parsing on a virtual machine).
#pragma once

#include <cstddef>

namespace povc::ast {

inline constexpr std::size_t kChunkBytes = std::size_t{2} << 20;  // one huge page

// A chunk of kChunkBytes, aligned to its size: a recycled one if there is one, else a new one
// from operator new. Throws std::bad_alloc when memory runs out.
void* take_chunk();
// Puts a chunk from take_chunk() on the recycle list. Its contents are left as they are.
void recycle_chunk(void* chunk) noexcept;
// Deletes every chunk on the recycle list (when no more ASTs are coming).
void release_recycled_chunks() noexcept;
// How many chunks are on the recycle list (for tests).
std::size_t recycled_chunk_count();

}  // namespace povc::ast
