// The driver: statements in order (declarations, camera, lights, settings, objects), then the
// IR: flat arrays, finishes deduplicated, each object's world box. The statements may come in
// runs (a streamed parse); nothing here depends on where the runs are cut.
#include "lower/lower.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstring>
#include <system_error>
#include <thread>
#include <vector>

#include "ast/overloaded.h"

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "lower/camera.h"
#include "lower/eval.h"
#include "lower/objects.h"
#include "lower/surface.h"
#include "lower/symbols.h"
#include "lower/transform.h"

namespace povc::lower {

namespace {

constexpr size_t kMaxErrors = 1000;

// Faults the pages of the objects' array in ahead of its filling, on another thread: on a
// virtual machine a first touch of fresh memory can cost more than everything lower/ computes
// for it (200,000 objects: 32 MB). The kernel fills the page tables and leaves the (zero)
// contents alone, so this races with nothing. It keeps at most kAhead bytes ahead of the
// filling, so that a run that stops early (errors) does not hold memory it never used, and when
// it stops it gives back what it faulted in past the filling (the array's size may be an
// estimate, made before a streamed scene is all parsed).
class Prefaulter {
 public:
  Prefaulter() = default;
  Prefaulter(const Prefaulter&) = delete;
  Prefaulter& operator=(const Prefaulter&) = delete;
  ~Prefaulter() { stop(); }

  void start([[maybe_unused]] const void* data, [[maybe_unused]] size_t bytes) {
#if defined(__linux__) && defined(MADV_POPULATE_WRITE)
    constexpr uintptr_t kPage = 4096;
    constexpr size_t kWorthIt = size_t{16} << 20;
    const uintptr_t begin = (reinterpret_cast<uintptr_t>(data) + kPage - 1) & ~(kPage - 1);
    const uintptr_t end = (reinterpret_cast<uintptr_t>(data) + bytes) & ~(kPage - 1);
    if (end <= begin || end - begin < kWorthIt) return;
    filled_.store(reinterpret_cast<uintptr_t>(data), std::memory_order_relaxed);
    try {
      thread_ = std::thread([this, begin, end] {
        constexpr uintptr_t kChunk = uintptr_t{2} << 20;  // in order, so as to stay ahead of the filling
        // Enough to stay ahead of a filling that waits on the parser; more is only held longer.
        constexpr uintptr_t kAhead = uintptr_t{8} << 20;
        for (uintptr_t p = begin; p < end; p += kChunk) {
          while (p > filled_.load(std::memory_order_relaxed) + kAhead) {
            if (stop_.load(std::memory_order_relaxed)) return;
            std::this_thread::sleep_for(std::chrono::microseconds(200));
          }
          if (stop_.load(std::memory_order_relaxed)) return;
          if (madvise(reinterpret_cast<void*>(p), std::min(kChunk, end - p), MADV_POPULATE_WRITE) != 0)
            return;
          faulted_ = p + std::min(kChunk, end - p);
        }
      });
    } catch (const std::system_error&) {
      // No thread to be had: the filling takes the faults itself.
    }
#endif
  }

  // The array is filled up to `end` (one past the last byte written).
  void filled(const void* end) { filled_.store(reinterpret_cast<uintptr_t>(end), std::memory_order_relaxed); }

  // Stops, and gives back the pages faulted in past the filling: they hold nothing, and the
  // array is not filled further while the prefaulter stands (it is stopped before the array
  // grows, and when lowering ends).
  void stop() {
    stop_.store(true, std::memory_order_relaxed);
    if (!thread_.joinable()) return;
    thread_.join();
#if defined(__linux__) && defined(MADV_DONTNEED)
    constexpr uintptr_t kPage = 4096;
    const uintptr_t unused = (filled_.load(std::memory_order_relaxed) + kPage - 1) & ~(kPage - 1);
    if (faulted_ > unused) madvise(reinterpret_cast<void*>(unused), faulted_ - unused, MADV_DONTNEED);
#endif
  }

 private:
  std::thread thread_;
  std::atomic<uintptr_t> filled_{0};
  std::atomic<bool> stop_{false};
  uintptr_t faulted_ = 0;  // the end of the pages faulted in; read after the thread is joined
};

// The finishes' deduplication: an open-addressing table of indices into the scene's finishes,
// keyed by the finishes' bits (+0 and -0 differ: harmless), with no allocation per finish.
// Each slot keeps the top 32 bits of its finish's hash, which also give its home slot: the
// table grows without hashing anything again.
//
// The table lists the first kMaxListed distinct finishes and then stops growing: a larger one
// no longer stays in a core's cache, and every probe became a miss (when whole materials were
// shared, field_200000 had one per object: 512,000 slots, 4 MB, about a third of lowering's own
// time; at 256 KB the probes still missed, next to the AST and arrays that lowering streams
// through). Sharing finishes is only a saving of memory, never a change to the picture; a
// scene with more distinct finishes than that keeps a copy per object for those past the
// listed ones, which is what it takes anyway when they are all different.
class FinishTable {
 public:
  static constexpr size_t kMaxListed = 4096;  // 8,192 slots of 8 bytes

  // What intern() looks `f` up by: its hash.
  static uint32_t tag_of(const ir::Finish& f) {
    Key key;
    key_of(f, key);
    return hash(key);
  }

  // Hints that the slot where `tag` starts its probe, then the finish listed there, are read
  // soon. Only hints: a table that grows in between moves the slots.
  void prefetch_slot(uint32_t tag) const {
    if (!slots_.empty()) __builtin_prefetch(&slots_[home(tag)]);
  }
  void prefetch_listed(uint32_t tag, const std::vector<ir::Finish>& finishes) const {
    if (slots_.empty()) return;
    const uint32_t index = slots_[home(tag)].index;
    if (index == kEmpty) return;
    const char* f = reinterpret_cast<const char*>(&finishes[index]);
    __builtin_prefetch(f);
    __builtin_prefetch(f + sizeof(ir::Finish) - 1);  // 112 bytes: two or three lines
  }

  // The index of `f` (whose tag_of() is `tag`) in `finishes`: that of a listed finish with the
  // same bits, else `f` appended (and listed, while there is room).
  uint32_t intern(const ir::Finish& f, uint32_t tag, std::vector<ir::Finish>& finishes) {
    const bool listing = listed_ < kMaxListed;
    if (listing && 2 * (listed_ + 1) > slots_.size()) grow();
    Key key;
    key_of(f, key);
    const size_t mask = slots_.size() - 1;
    for (size_t i = home(tag);; i = (i + 1) & mask) {
      Slot& s = slots_[i];
      if (s.index == kEmpty) {
        const auto index = static_cast<uint32_t>(finishes.size());
        finishes.push_back(f);
        if (listing) {
          s = {index, tag};
          ++listed_;
        }
        return index;
      }
      if (s.tag == tag) {
        Key other;
        key_of(finishes[s.index], other);
        if (std::memcmp(&key, &other, sizeof key) == 0) return s.index;
      }
    }
  }

 private:
  static constexpr uint32_t kEmpty = UINT32_MAX;
  using Key = std::array<double, 14>;
  struct Slot {
    uint32_t index = kEmpty;
    uint32_t tag = 0;
  };

  static void key_of(const ir::Finish& f, Key& k) {
    k = {f.ambient.x, f.ambient.y, f.ambient.z, f.diffuse,      f.brilliance,   f.phong,        f.phong_size,
         f.specular,  f.roughness, f.metallic,  f.reflection.x, f.reflection.y, f.reflection.z, f.ior};
  }

  static uint32_t hash(const Key& k) {
    uint64_t h = 1469598103934665603ull;  // FNV-1a over the values' bits, then a final mix
    for (double d : k) {
      uint64_t bits;
      std::memcpy(&bits, &d, sizeof bits);
      h = (h ^ bits) * 1099511628211ull;
    }
    h ^= h >> 29;
    h *= 0xbf58476d1ce4e5b9ull;
    h ^= h >> 32;
    return static_cast<uint32_t>(h >> 32);
  }

  size_t home(uint32_t tag) const { return static_cast<size_t>(tag) >> shift_; }

  void grow() {
    std::vector<Slot> old = std::move(slots_);
    const size_t size = old.empty() ? 64 : 2 * old.size();
    slots_.assign(size, Slot{});
    shift_ = 32 - std::countr_zero(size);
    const size_t mask = size - 1;
    for (const Slot& s : old) {
      if (s.index == kEmpty) continue;
      size_t i = home(s.tag);
      while (slots_[i].index != kEmpty) i = (i + 1) & mask;
      slots_[i] = s;
    }
  }

  std::vector<Slot> slots_;
  size_t listed_ = 0;
  int shift_ = 32;
};

}  // namespace

class Lowerer::Impl {
 public:
  Impl(const Options& options, Diagnostics& diags)
      : options_(options), reported_to_(diags), ev_(symbols_, diags_) {
    diags_.set_werror(diags.werror());
    earlier_diagnostics_ = diags.all().size();
    earlier_errors_ = diags.error_count();
  }

  void begin(size_t objects) {
    out_.objects.reserve(objects);
    prefault_.start(out_.objects.data(), objects * sizeof(ir::Object));
  }

  void add(std::span<const ast::Statement> statements) {
    for (const ast::Statement& st : statements) {
      if (!stopped_) statement(st);
      // Every declaration, lowered or not, settles the earlier uses of its name.
      if (const auto* d = std::get_if<ast::Declare>(&st))
        symbols_.note_declaration(diags_, d->name.name, d->name.range);
    }
    intern_pending();
  }

  std::optional<ir::Scene> finish() {
    finish_settings();
    prefault_.stop();
    reported_to_.append(std::move(diags_));
    if (reported_to_.has_errors()) return std::nullopt;
    return std::move(out_);
  }

 private:
  void statement(const ast::Statement& st) {
    // A scene made of errors stops after about a thousand of them (checked at doubling counts
    // of diagnostics, so that counting stays linear). The count takes in what the caller had
    // reported before.
    const size_t reported = earlier_diagnostics_ + diags_.all().size();
    if (reported >= next_check_) {
      next_check_ = 2 * reported;
      const size_t errors = earlier_errors_ + diags_.error_count();
      if (errors >= kMaxErrors) {
        diags_.error_unlocated(fmt::format("too many errors ({}); stopping here", errors));
        stopped_ = true;
        return;
      }
    }
    std::visit(overloaded{
                   [&](const ast::Camera& c) { camera(c); },
                   [&](const ast::LightSource& l) { light(l); },
                   [&](const ast::GlobalSettings& g) { global_settings(g); },
                   [&](const ast::Background& b) { background(b); },
                   [&](const ast::Declare& d) { declare(d); },
                   [&](const ast::Version& v) { version(v); },
                   [&](const ast::ObjectPtr& o) {
                     if (o) object(*o);
                   },
               },
               st);
  }

  void camera(const ast::Camera& c) {
    if (camera_range_) {
      diags_.warning(c.range, "this camera replaces the earlier one: the last camera wins")
          .with_note(*camera_range_, "the earlier camera is here");
    }
    camera_range_ = c.range;
    auto spec = eval_camera(ev_, c);
    if (!spec) return;
    if (auto cam = resolve_camera(*spec, diags_)) out_.camera = *cam;
  }

  void light(const ast::LightSource& l) {
    ir::Light out;
    out.origin = l.range;
    bool ok = true;
    if (l.location) {
      if (auto p = ev_.vector(*l.location)) {
        out.position = *p;
      } else {
        ok = false;
      }
    }
    if (l.color && l.color->value) {
      if (auto c = ev_.colour(*l.color->value)) {
        out.color = c->rgb();
      } else {
        ok = false;
      }
    } else if (options_.compat == ir::Compat::Povray37) {
      // POV-Ray 3.7.0.10 gives a light written without a colour none at all: black. The
      // assignment rules keep SEMANTICS.md's white.
      out.color = Vec3(0.0);
      diags_
          .warning(l.range,
                   "this light_source has no colour: as in POV-Ray 3.7, it is black and lights nothing")
          .with_help("write 'color rgb 1' for a white light");
    }
    Xform x;
    for (const ast::Transform& t : l.transforms) {
      if (auto tx = eval_transform(ev_, t)) {
        x = then(x, *tx);
      } else {
        ok = false;
      }
    }
    if (!ok) return;
    out.position = transform_point(x.to_world, out.position);
    out_.lights.push_back(out);
  }

  void global_settings(const ast::GlobalSettings& g) {
    if (g.ambient_light && g.ambient_light->value) {
      if (auto c = ev_.grey_or_colour(*g.ambient_light->value)) ambient_light_ = *c;
    }
    if (g.max_trace_level && g.max_trace_level->value) {
      if (auto v = ev_.scalar(*g.max_trace_level->value)) {
        int n = static_cast<int>(std::clamp(*v, -1e9, 1e9));
        if (n < 1) {
          diags_.warning(g.max_trace_level->value->range,
                         fmt::format("max_trace_level {} is less than 1; 1 is used", *v));
          n = 1;
        }
        max_trace_level_ = n;
      }
    }
    if (g.adc_bailout && g.adc_bailout->value) {
      if (auto v = ev_.scalar(*g.adc_bailout->value)) adc_bailout_ = *v;
    }
    if (g.assumed_gamma && g.assumed_gamma->value) {
      if (auto v = ev_.scalar(*g.assumed_gamma->value); v && *v != 1) {
        diags_
            .warning(g.assumed_gamma->range,
                     fmt::format("povc renders in linear colour: assumed_gamma {} is treated as 1", *v))
            .with_help("write 'assumed_gamma 1' to compare with POV-Ray");
      }
    }
  }

  void background(const ast::Background& b) {
    if (!b.color.value) return;
    if (auto c = ev_.colour(*b.color.value)) out_.settings.background = c->rgb();
  }

  void version(const ast::Version& v) {
    if (!v.value) return;
    if (auto f = ev_.scalar(*v.value)) version_ = *f;  // recorded; it changes nothing in povc
  }

  void declare(const ast::Declare& d) {
    Symbol sym;
    sym.declared = d.name.range;
    std::visit(overloaded{
                   [&](const ast::ExprPtr& e) {
                     if (!e) return;
                     // `#declare A = B;` with B a pigment, finish, ...: a copy of it.
                     if (const auto* n = std::get_if<ast::Name>(&e->node)) {
                       const Symbol* s = symbols_.find(n->name);
                       if (s && !std::holds_alternative<Value>(s->value) && s->kind != Kind::Invalid) {
                         sym.kind = s->kind;
                         sym.value = s->value;
                         return;
                       }
                     }
                     if (auto v = ev_.value(*e)) {
                       sym.kind = kind_of(*v);
                       sym.value = *v;
                     }
                   },
                   [&](const ast::Pigment& p) {
                     if (auto v = eval_pigment(ev_, p)) {
                       sym.kind = Kind::Pigment;
                       sym.value = *v;
                     }
                   },
                   [&](const ast::Finish& f) {
                     if (auto v = eval_finish(ev_, f)) {
                       sym.kind = Kind::Finish;
                       sym.value = *v;
                     }
                   },
                   [&](const ast::Texture& t) {
                     if (auto v = eval_texture(ev_, t)) {
                       sym.kind = Kind::Texture;
                       sym.value = *v;
                     }
                   },
                   [&](const ast::Interior& i) {
                     if (auto v = eval_interior(ev_, i)) {
                       sym.kind = Kind::Interior;
                       sym.value = *v;
                     }
                   },
                   [&](const ast::ObjectPtr& o) {
                     if (!o) return;
                     ObjectResult r = eval_object(ev_, *o);
                     if (r.object) {
                       sym.kind = Kind::Object;
                       sym.value = std::make_shared<const ObjectValue>(std::move(*r.object));
                     } else if (r.dropped) {
                       sym.kind = Kind::Object;  // a degenerate triangle: uses of it are dropped too
                       sym.value = std::shared_ptr<const ObjectValue>();
                     }
                   },
               },
               d.value);
    symbols_.declare(d.name.name, std::move(sym));
  }

  void object(const ast::Object& o) {
    ObjectValue v;  // evaluated in place, then copied once into the IR
    if (eval_object_into(ev_, o, v) != ObjectStatus::Ok) return;
    // More objects than begin() was told: the array moves, and the prefaulter must not follow
    // the old one.
    if (out_.objects.size() == out_.objects.capacity()) prefault_.stop();
    ir::Object& out = out_.objects.emplace_back();
    out.shape = v.shape;
    out.transform = to_ir(v.transform);
    const ir::Material m = make_material(v.texture, v.interior);
    out.pigment = m;
    pending_.push_back(m);  // out.finish is set by intern_pending()
    if (pending_.size() == kPendingBatch) intern_pending();
    out.no_shadow = v.no_shadow;
    out.finite = is_finite(out.shape);
    out.origin = v.origin;
    prefault_.filled(&out + 1);
  }

  // The pending objects' finishes, shared: each is looked up in the table by its hash, and in
  // a large scene both the slot and the finish it lists are cache misses when the parsing runs
  // on the same core (they are revisited only after the AST of hundreds of objects has
  // streamed through its cache). Looked up in a batch, with each slot's and finish's lines
  // asked for some lookups ahead, the misses overlap: field_200000 --check with 1 thread,
  // lowering 0.072 -> 0.046 s (30 alternating runs; the two misses had been 10% of its
  // samples). With 2 threads the parsing fills the other core's cache and lowering took
  // 0.060 s either way. The batch's objects are still in cache when their indices are
  // written; the finishes are listed in object order, as one at a time would list them.
  void intern_pending() {
    const size_t n = pending_.size();
    tags_.resize(n);
    for (size_t i = 0; i < n; ++i) {
      tags_[i] = FinishTable::tag_of(pending_[i]);
      finishes_.prefetch_slot(tags_[i]);
    }
    constexpr size_t kAhead = 8;
    ir::Object* objects = out_.objects.data() + (out_.objects.size() - n);
    for (size_t i = 0; i < n; ++i) {
      if (i + kAhead < n) finishes_.prefetch_listed(tags_[i + kAhead], out_.finishes);
      objects[i].finish = finishes_.intern(pending_[i], tags_[i], out_.finishes);
    }
    pending_.clear();
  }

  void finish_settings() {
    ir::Settings& s = out_.settings;
    s.compat = options_.compat;
    if (ambient_light_) {
      s.ambient_light = *ambient_light_;
    } else {
      s.ambient_light = options_.compat == ir::Compat::Povray37 ? Vec3(1.0) : Vec3(0.0);
    }
    s.max_depth = options_.max_depth.value_or(max_trace_level_.value_or(5));
    s.min_weight = options_.min_weight.value_or(adc_bailout_.value_or(1.0 / 255.0));
  }

  const Options& options_;
  Diagnostics& reported_to_;
  // This scene's diagnostics until finish(); the first two counts are reported_to_'s before.
  Diagnostics diags_;
  size_t earlier_diagnostics_ = 0;
  size_t earlier_errors_ = 0;
  size_t next_check_ = 256;
  bool stopped_ = false;  // too many errors: the rest is not lowered
  Symbols symbols_;
  Evaluator ev_;
  ir::Scene out_;
  FinishTable finishes_;
  // The finishes of the last objects made, whose indices are not set yet (they are the last
  // pending_.size() objects): interned in batches by intern_pending().
  static constexpr size_t kPendingBatch = 1024;
  std::vector<ir::Finish> pending_;
  std::vector<uint32_t> tags_;
  std::optional<SourceRange> camera_range_;
  std::optional<Vec3> ambient_light_;
  std::optional<int> max_trace_level_;
  std::optional<double> adc_bailout_;
  std::optional<double> version_;
  Prefaulter prefault_;  // the objects' array; stopped before the IR leaves finish()
};

Lowerer::Lowerer(const Options& options, Diagnostics& diags)
    : impl_(std::make_unique<Impl>(options, diags)) {}

Lowerer::~Lowerer() = default;

void Lowerer::begin(size_t objects) { impl_->begin(objects); }

void Lowerer::add(std::span<const ast::Statement> statements) { impl_->add(statements); }

std::optional<ir::Scene> Lowerer::finish() { return impl_->finish(); }

std::optional<ir::Scene> lower(const ast::Scene& scene, const Options& options, Diagnostics& diags) {
  Lowerer lowerer(options, diags);
  size_t objects = 0;
  for (const ast::Statement& st : scene.statements) objects += std::holds_alternative<ast::ObjectPtr>(st);
  lowerer.begin(objects);
  lowerer.add(scene.statements);
  return lowerer.finish();
}

}  // namespace povc::lower
