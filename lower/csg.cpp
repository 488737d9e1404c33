// CSG: union, merge, intersection and difference read as objects of objects, `inverse` and
// `clipped_by` on any object, and the placing of an object tree in the IR. A union at the top
// of the scene is placed as its children, each an object of its own, so the tracer's hierarchy
// reaches into it; every other CSG object becomes an ir::Csg node over its children.
#include <fmt/format.h>

#include "grammar/keywords.h"
#include "lower/interp.h"
#include "lower/scene_builder.h"
#include "lower/transform.h"

namespace povc::lower {

using grammar::kw;

namespace {

// Deeper nodes than this are refused: the tracer walks a node's children recursively.
constexpr int kMaxCsgDepth = 200;

constexpr std::string_view kCsgItems[] = {
    "sphere",          "box",       "cylinder", "cone",       "plane",        "quadric",    "triangle",
    "smooth_triangle", "object",    "union",    "merge",      "intersection", "difference", "pigment",
    "finish",          "texture",   "interior", "translate",  "rotate",       "scale",      "matrix",
    "transform",       "no_shadow", "inverse",  "clipped_by", "light_source", "normal", "no_image", "no_reflection", "double_illuminate"};

// A light among a CSG's children, moved with them: its points and axes.
void move_light(LightValue& light, const Xform& xf) {
  light.position = transform_point(xf.to_world, light.position);
  light.light.point_at = transform_point(xf.to_world, light.light.point_at);
  light.light.axis1 = transform_direction(xf.to_world, light.light.axis1);
  light.light.axis2 = transform_direction(xf.to_world, light.light.axis2);
  if (light.looks_like) {
    ObjectValue moved = *light.looks_like;
    transform_object(moved, xf);
    light.looks_like = std::make_shared<const ObjectValue>(std::move(moved));
  }
}

ir::CsgOp op_of(CsgKind k) {
  switch (k) {
    case CsgKind::Merge: return ir::CsgOp::Merge;
    case CsgKind::Intersection:
    case CsgKind::Difference: return ir::CsgOp::Intersection;
    case CsgKind::Union: break;
  }
  return ir::CsgOp::Union;
}

}  // namespace

bool is_csg_keyword(uint16_t id) {
  return id == kw("union") || id == kw("merge") || id == kw("intersection") || id == kw("difference");
}

std::optional<ObjectValue> Interpreter::read_csg(const Tok& keyword, const Tok& open,
                                                 std::optional<Unsupported>& unsupported) {
  check_stack(keyword.range);
  auto csg = std::make_shared<CsgValue>();
  csg->kind = keyword.id == kw("merge")          ? CsgKind::Merge
              : keyword.id == kw("intersection") ? CsgKind::Intersection
              : keyword.id == kw("difference")   ? CsgKind::Difference
                                                 : CsgKind::Union;
  ObjectValue o;
  o.shape = ir::Csg{};
  bool failed = false;
  // The children come first, then the CSG's own modifiers (as POV-Ray reads them).
  for (;;) {
    const Tok t = peek();
    if (macro_item(t)) continue;  // children (or the CSG's modifiers), read as if written here
    if (t.is_kw(kw("light_source"))) {
      item(failed, kCsgItems, [&] {
        if (auto light = read_light(unsupported)) csg->lights.push_back(*light);
      });
      continue;
    }
    if (!starts_object(t)) break;
    item(failed, kCsgItems, [&] {
      if (auto child = read_object(unsupported)) csg->children.push_back(std::move(*child));
    });
  }
  failed |= !read_object_modifiers(o, keyword, open, unsupported);
  if (failed) throw StatementFailed{};
  if (unsupported) return std::nullopt;
  o.origin = {keyword.range.file, keyword.range.begin, last_range_.end};
  if (csg->children.empty() && csg->lights.empty()) {
    warning(o.origin, fmt::format("this {} has no objects: it is left out", keyword.text));
    return std::nullopt;
  }
  // A union of lights only (a light bank moved as one) places its lights.
  o.csg = std::move(csg);
  return o;
}

std::vector<ObjectValue> Interpreter::read_bound_clip(const ObjectValue& o, const Tok& open,
                                                      std::string_view block,
                                                      std::optional<Unsupported>& unsupported) {
  // Written in the space the object has reached: held in the object's own space, they move with
  // the transforms written after the block only.
  const Xform back{o.transform.to_local, o.transform.to_world};
  std::vector<ObjectValue> out;
  std::optional<Unsupported> inner;
  bool failed = false;
  while (!at_punct('}')) {
    const Tok t = peek();
    if (t.is_end()) fail_unclosed(open, block);
    if (!starts_object(t) && !t.is(ast::TokenKind::Identifier))
      fail(t.range, fmt::format("expected an object in {} but found {}", block, describe(t)),
           fmt::format("write {} {{ sphere {{ 0, 1 }} }}", block));
    item(failed, kCsgItems, [&] {
      auto clip = starts_object(t) ? read_object(inner) : read_object_reference_or_inline(inner);
      if (!clip) return;
      clip->transform = then(clip->transform, back);
      out.push_back(std::move(*clip));
    });
  }
  skip();
  if (failed) throw StatementFailed{};
  if (inner && !unsupported) unsupported = std::move(inner);
  return out;
}

void Interpreter::read_clipped_by(ObjectValue& o, std::optional<Unsupported>& unsupported) {
  const Tok open = open_block("clipped_by");
  auto clips = o.clips ? std::make_shared<std::vector<ObjectValue>>(*o.clips)
                       : std::make_shared<std::vector<ObjectValue>>();
  if (at_kw(kw("bounded_by"))) {
    // `clipped_by { bounded_by }`: the object's bounds clip it too.
    const Tok word = next();
    if (o.bounds) clips->insert(clips->end(), o.bounds->begin(), o.bounds->end());
    if (!o.bounds) warning(word.range, "'clipped_by { bounded_by }' before any bounded_by clips nothing");
    expect_closing('}', open, "expected '}' after 'clipped_by { bounded_by'");
  } else {
    std::vector<ObjectValue> more = read_bound_clip(o, open, "clipped_by", unsupported);
    clips->insert(clips->end(), std::make_move_iterator(more.begin()), std::make_move_iterator(more.end()));
  }
  o.clips = std::move(clips);
}

void Interpreter::read_bounded_by(ObjectValue& o, std::optional<Unsupported>& unsupported) {
  const Tok open = open_block("bounded_by");
  auto bounds = o.bounds ? std::make_shared<std::vector<ObjectValue>>(*o.bounds)
                         : std::make_shared<std::vector<ObjectValue>>();
  if (at_kw(kw("clipped_by"))) {
    // `bounded_by { clipped_by }`: the clipping shapes bound it too.
    const Tok word = next();
    if (o.clips) bounds->insert(bounds->end(), o.clips->begin(), o.clips->end());
    if (!o.clips) warning(word.range, "'bounded_by { clipped_by }' before any clipped_by bounds nothing");
    expect_closing('}', open, "expected '}' after 'bounded_by { clipped_by'");
  } else {
    std::vector<ObjectValue> more = read_bound_clip(o, open, "bounded_by", unsupported);
    bounds->insert(bounds->end(), std::make_move_iterator(more.begin()), std::make_move_iterator(more.end()));
  }
  o.bounds = std::move(bounds);
}

// ---- placing an object tree in the IR --------------------------------------------------------

// Whether `v`'s bounded_by is kept: POV-Ray drops it from an object of the scene's top level
// (its "Remove bounds" option, on by default) unless the object is CSG or a poly.
bool Interpreter::keeps_bounds(const ObjectValue& v, const Inherited& from, bool part) {
  if (part || from.in_csg || v.csg) return true;
  const auto* model = std::get_if<ir::ModelRef>(&v.shape);
  if (!model || !*model) return false;
  const std::string_view k = (*model)->keyword();
  return k == "poly" || k == "cubic" || k == "quartic";
}

// The texture `v` is placed with, in world space: its own, moved by the transforms above it (its
// own transforms moved it as they were read), or the one it inherits, which is in world space.
const TextureValue& Interpreter::world_texture(const ObjectValue& v, const Xform& parent,
                                               const Inherited& from, TextureValue& storage) {
  if (!v.has_texture) return *from.texture;
  // A plain colour does not move.
  if (!v.texture.pigment.pattern && !v.texture.normal && !v.texture.pattern && !v.texture.layered())
    return v.texture;
  storage = v.texture;
  transform_texture(storage, parent.to_local);
  return storage;
}

std::optional<Interpreter::Placed> Interpreter::place(SceneBuilder& to, const ObjectValue& v,
                                                      const Xform& parent, const Inherited& from, bool part,
                                                      bool flip, int depth, bool with_lights) {
  check_stack(v.origin);
  const Xform xf = then(v.transform, parent);
  TextureValue moved;
  const TextureValue& texture = world_texture(v, parent, from, moved);
  const InteriorValue& interior = v.interior.ior ? v.interior : *from.interior;
  const bool no_shadow = v.no_shadow || from.no_shadow;
  const uint8_t flags = v.flags | from.flags;
  const bool inverse = v.inverse != flip;
  const bool clipped = v.clips && !v.clips->empty();
  const bool bounded = v.bounds && !v.bounds->empty() && keeps_bounds(v, from, part);
  if (!v.csg && !clipped && !bounded) {
    ObjectValue leaf = v;
    leaf.transform = xf;
    leaf.texture = texture;
    leaf.interior = interior;
    leaf.no_shadow = no_shadow;
    leaf.flags = flags;
    leaf.inverse = inverse;
    if (!object_in_range(leaf)) return std::nullopt;
    clamp_surface(leaf.texture, leaf.interior, leaf.origin);
    const ir::Material m = make_material(leaf.texture, leaf.interior);
    const uint32_t index = to.add_object(leaf, part);
    if (!part) share_medium(to, index, v, from);
    return Placed{index, m.ior};
  }
  Inherited mine{&texture, &interior, no_shadow, flags, v.interior.ior ? nullptr : from.medium,
                 from.in_csg || v.csg};
  if (v.csg && with_lights) {
    for (LightValue light : v.csg->lights) {
      move_light(light, xf);
      add_light(light);
    }
  }
  // A union at the top, as it is: its children are objects of the scene.
  if (v.csg && v.csg->kind == CsgKind::Union && !part && !inverse && !clipped && !bounded) {
    std::optional<uint32_t> medium;
    if (v.interior.ior) mine.medium = &medium;
    std::optional<Placed> first;
    for (const ObjectValue& c : v.csg->children) {
      auto p = place(to, c, xf, mine, false, false, depth, with_lights);
      if (!first) first = p;
    }
    return first;
  }
  if (depth >= kMaxCsgDepth) {
    error(v.origin, fmt::format("CSG objects nested more than {} deep: povc stops here", kMaxCsgDepth));
    throw StatementFailed{};
  }
  mine.medium = nullptr;  // a node is one medium already
  ir::Csg node;
  node.op = v.csg ? op_of(v.csg->kind) : ir::CsgOp::Union;
  std::optional<double> child_ior;
  // Children of the same kind of node, not inverted or clipped, are the node's own children:
  // union, merge and intersection are associative (a difference is an intersection).
  auto add_children = [&](auto& self, const ObjectValue& of, const Xform& at, const Inherited& inh) -> void {
    const auto& children = of.csg->children;
    for (size_t i = 0; i < children.size(); ++i) {
      const ObjectValue& c = children[i];
      const bool c_flip = of.csg->kind == CsgKind::Difference && i > 0;
      const bool same = c.csg && !c_flip && !c.inverse && !(c.clips && !c.clips->empty()) &&
                        !(c.bounds && !c.bounds->empty()) && op_of(c.csg->kind) == node.op;
      if (same) {
        const Xform cx = then(c.transform, at);
        TextureValue c_moved;
        const Inherited ci{&world_texture(c, at, inh, c_moved), c.interior.ior ? &c.interior : inh.interior,
                           c.no_shadow || inh.no_shadow, static_cast<uint8_t>(c.flags | inh.flags), nullptr,
                           true};
        if (with_lights)
          for (LightValue light : c.csg->lights) {
            move_light(light, cx);
            add_light(light);
          }
        self(self, c, cx, ci);
        continue;
      }
      if (auto p = place(to, c, at, inh, true, c_flip, depth + 1, with_lights)) {
        node.children.push_back(p->index);
        if (!child_ior) child_ior = p->ior;
      }
    }
  };
  if (v.csg) {
    add_children(add_children, v, xf, mine);
  } else {
    // A clipped shape: a node of one child.
    ObjectValue bare = v;
    bare.clips.reset();
    bare.bounds.reset();
    bare.transform = Xform{};
    bare.inverse = false;
    bare.has_texture = false;  // `mine` holds its texture, in world space already
    bare.interior = interior;
    bare.no_shadow = no_shadow;
    bare.flags = flags;
    if (auto p = place(to, bare, xf, mine, true, false, depth + 1, with_lights)) {
      node.children.push_back(p->index);
      child_ior = p->ior;
    }
  }
  if (clipped)
    for (const ObjectValue& c : *v.clips)
      if (auto p = place(to, c, xf, mine, true, false, depth + 1, false)) node.clips.push_back(p->index);
  if (bounded)
    for (const ObjectValue& c : *v.bounds)
      if (auto p = place(to, c, xf, mine, true, false, depth + 1, false)) node.bounds.push_back(p->index);
  if (node.children.empty()) return std::nullopt;
  const double ior = interior.ior ? make_material(texture, interior).ior : child_ior.value_or(1.0);
  TextureValue surface = texture;  // only shown by --dump-ir: the children have their own
  InteriorValue unused = interior;
  clamp_surface(surface, unused, v.origin);
  const uint32_t index = to.add_csg(std::move(node), surface, ior, no_shadow, inverse, part, v.origin);
  to.set_flags(index, flags);
  if (!part) share_medium(to, index, v, from);
  return Placed{index, ior};
}

void Interpreter::share_medium(SceneBuilder& to, uint32_t index, const ObjectValue& v,
                               const Inherited& from) {
  if (!from.medium || v.interior.ior) return;
  if (*from.medium) {
    to.share_medium(index, **from.medium);
  } else {
    *from.medium = index;
  }
}

void Interpreter::place_object(const ObjectValue& v) {
  const InteriorValue none;
  place(out_, v, Xform{}, Inherited{&default_texture_, &none, false}, false, false, 0, true);
}

}  // namespace povc::lower
