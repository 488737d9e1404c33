#include "ast/node_pool.h"

#include <mutex>
#include <new>
#include <vector>

namespace povc::ast {

namespace {

thread_local Arena* scoped = nullptr;

// The pools of the threads that have ended. A pool is never released, since the nodes a thread
// made may outlive it (the parser's workers make the statements the main thread lowers), but
// the next thread takes it over: the process holds one pool per thread running at once, not
// one per thread it ever started, and each stays reachable, as a leak checker must see it.
struct IdlePools {
  std::mutex mutex;
  std::vector<Arena*> pools;
};

IdlePools& idle_pools() {
  static IdlePools* idle = new IdlePools;  // never destroyed: threads end after statics do
  return *idle;
}

// Owns the thread's pool while the thread runs, and hands it on when the thread ends.
struct PoolOwner {
  Arena* pool = nullptr;

  ~PoolOwner() {
    if (!pool) return;
    IdlePools& idle = idle_pools();
    std::lock_guard lock(idle.mutex);
    try {
      idle.pools.push_back(pool);
    } catch (const std::bad_alloc&) {
      // No room to list it: it stays allocated, as every pool did before.
    }
  }
};

Arena* take_pool() {
  IdlePools& idle = idle_pools();
  {
    std::lock_guard lock(idle.mutex);
    if (!idle.pools.empty()) {
      Arena* pool = idle.pools.back();
      idle.pools.pop_back();
      return pool;
    }
  }
  return new Arena;
}

// The thread's own pool for small blocks, outside any scope. A block freed on another thread
// joins that thread's free list, which is harmless for blocks of one size; a pool is only ever
// used by the one thread that owns it.
Arena& thread_pool() {
  thread_local PoolOwner owner;
  if (!owner.pool) owner.pool = take_pool();
  return *owner.pool;
}

}  // namespace

ArenaScope::ArenaScope(Arena& arena) : previous_(scoped) { scoped = &arena; }

ArenaScope::~ArenaScope() { scoped = previous_; }

Arena* ArenaScope::current() { return scoped; }

void* pool_allocate(std::size_t size) {
  if (scoped) return scoped->allocate(size);
  // A large block outside a scope (a long list) is the heap's, and freed back to it.
  if (size == 0 || size > Arena::kMaxBlock) return ::operator new(size);
  return thread_pool().allocate(size);
}

void pool_free(void* p, std::size_t size) noexcept {
  if (!p) return;
  if (scoped) {
    scoped->free(p, size);
    return;
  }
  if (size == 0 || size > Arena::kMaxBlock) {
    ::operator delete(p);
    return;
  }
  thread_pool().free(p, size);
}

}  // namespace povc::ast
