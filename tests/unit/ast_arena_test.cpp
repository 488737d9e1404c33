// ast/arena: an AST made under an ArenaScope lives in the arena, whole and valid, until the arena
// is released; releasing it runs no destructor and hands its chunks to the next arena.
#include <doctest/doctest.h>

#include <cstdint>
#include <cstring>
#include <memory>
#include <set>
#include <string>

#include "ast/arena.h"
#include "ast/chunk_cache.h"
#include "ast/node_pool.h"
#include "ast/printer.h"
#include "grammar/parser.h"

using namespace povc;

namespace {

uintptr_t chunk_of(const void* p) {
  return reinterpret_cast<uintptr_t>(p) & ~(uintptr_t{ast::kChunkBytes} - 1);
}

struct Counted {
  static inline int destroyed = 0;
  int value = 0;
  explicit Counted(int v) : value(v) {}
  Counted(Counted&& o) noexcept : value(o.value) {}
  ~Counted() { ++destroyed; }
};

constexpr const char* kScene =
    "#declare R = 0.5;\n"
    "#declare Long_Name_Of_A_Pigment_That_Does_Not_Fit_In_A_Small_String = pigment { rgb <1, 0, 0> }\n"
    "sphere { <1, 2, 3>, R pigment { Long_Name_Of_A_Pigment_That_Does_Not_Fit_In_A_Small_String }\n"
    "  finish { phong 0.5 reflection 0.1 } translate x rotate y*30 scale 2 translate -z }\n"
    "camera { location <0, 1, -5> look_at 0 }\n";

}  // namespace

TEST_CASE("arena: a scene parsed in an arena lives there and reads as one parsed outside") {
  auto file = std::make_shared<const SourceFile>("arena.pov", kScene);
  Diagnostics plain_diags;
  const auto plain = grammar::parse(file, plain_diags, 1);
  REQUIRE(plain);

  ast::Arena arena;
  const ast::Scene* scene = nullptr;
  {
    ast::ArenaScope scope(arena);
    Diagnostics diags;
    auto parsed = grammar::parse(file, diags, 1);
    REQUIRE(parsed);
    scene = &arena.keep(std::move(*parsed));
  }
  // Everything the scene owns is the arena's: its statement list, an object, a List grown past
  // the size classes (the sphere's five modifiers, 120 bytes each) and an Optional.
  CHECK(arena.owns(scene->statements.data()));
  const auto& object = std::get<ast::ObjectPtr>(scene->statements[2]);
  CHECK(arena.owns(object.get()));
  REQUIRE(object->modifiers.size() == 6);
  CHECK(object->modifiers.capacity() * sizeof(ast::Modifier) > ast::Arena::kMaxBlock);
  CHECK(arena.owns(object->modifiers.data()));
  const auto& finish = std::get<ast::Finish>(object->modifiers[1]);
  REQUIRE(finish.phong);
  CHECK(arena.owns(&*finish.phong));
  // Names are views into the source text, not copies.
  const auto& declare = std::get<ast::Declare>(scene->statements[1]);
  CHECK(declare.name.name.data() >= file->text().data());
  CHECK(declare.name.name.data() < file->text().data() + file->text().size());
  // And the tree is intact: it prints exactly as the one parsed without an arena.
  CHECK(ast::print_text(*scene, *file) == ast::print_text(*plain, *file));
}

TEST_CASE("arena: released chunks are reused by the next arena") {
  std::set<uintptr_t> first_chunks;
  ast::release_recycled_chunks();  // so that the first arena's chunks are all fresh
  CHECK(ast::recycled_chunk_count() == 0);
  size_t chunks = 0;
  {
    ast::Arena a;
    for (int i = 0; i < 100000; ++i) {  // 6.4 MB of 64-byte blocks: several chunks
      void* p = a.allocate(64);
      std::memset(p, 0xab, 64);
      first_chunks.insert(chunk_of(p));
    }
    chunks = a.chunk_count();
    CHECK(chunks >= 4);
    CHECK(first_chunks.size() == chunks);
  }
  CHECK(ast::recycled_chunk_count() == chunks);

  ast::Arena b;
  std::set<uintptr_t> second_chunks;
  for (int i = 0; i < 100000; ++i) {
    void* p = b.allocate(64);
    std::memset(p, 0xcd, 64);
    second_chunks.insert(chunk_of(p));
  }
  // The second arena took the same memory back from the recycle list, and no more.
  CHECK(ast::recycled_chunk_count() == 0);
  for (uintptr_t c : second_chunks) CHECK(first_chunks.count(c) == 1);
}

TEST_CASE("arena: scopes nest and outside them the thread's own pool is used") {
  CHECK(ast::ArenaScope::current() == nullptr);
  ast::Arena outer, inner;
  void* in_outer = nullptr;
  void* in_inner = nullptr;
  {
    ast::ArenaScope a(outer);
    CHECK(ast::ArenaScope::current() == &outer);
    {
      ast::ArenaScope b(inner);
      CHECK(ast::ArenaScope::current() == &inner);
      in_inner = ast::pool_allocate(32);
    }
    CHECK(ast::ArenaScope::current() == &outer);
    in_outer = ast::pool_allocate(32);
  }
  CHECK(ast::ArenaScope::current() == nullptr);
  void* outside = ast::pool_allocate(32);
  CHECK(inner.owns(in_inner));
  CHECK(outer.owns(in_outer));
  CHECK_FALSE(outer.owns(in_inner));
  CHECK_FALSE(outer.owns(outside));
  CHECK_FALSE(inner.owns(outside));
  ast::pool_free(outside, 32);
}

TEST_CASE("arena: a kept list is released without destroying its elements") {
  int destroyed_while_filling = 0;
  {
    ast::Arena arena;
    {
      ast::ArenaScope scope(arena);
      ast::List<Counted> list;
      for (int i = 0; i < 10000; ++i) list.emplace_back(i);  // growth destroys moved-from copies
      ast::List<Counted>& kept = arena.keep(std::move(list));
      CHECK(kept.size() == 10000);
      CHECK(kept[9999].value == 9999);
      CHECK(arena.owns(kept.data()));
      destroyed_while_filling = Counted::destroyed;
    }
  }
  CHECK(Counted::destroyed == destroyed_while_filling);
}

TEST_CASE("arena: freed blocks are reused by their size class and large blocks have room") {
  ast::Arena arena;
  void* p = arena.allocate(48);
  arena.free(p, 48);
  CHECK(arena.allocate(40) == p);  // 40 and 48 are one class
  CHECK(arena.allocate(48) != p);
  // Past a chunk: a mapping of its own, writable to its last byte.
  const size_t big = 3 * ast::kChunkBytes + 100;
  auto* q = static_cast<char*>(arena.allocate(big));
  q[0] = 1;
  q[big - 1] = 2;
  CHECK(arena.owns(q + big - 1));
  CHECK(reinterpret_cast<uintptr_t>(arena.allocate(300)) % ast::Arena::kAlign == 0);
}
