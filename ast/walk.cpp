// One walk over the AST for both printers: each node's kind, attributes and children in a fixed
// order.
#include "ast/overloaded.h"
#include "ast/tree_writer.h"

namespace povc::ast {

namespace {

class Walker {
 public:
  explicit Walker(TreeWriter& out) : out_(out) {}

  void expr(std::string_view label, const ExprPtr& e) {
    if (!e) return;
    const SourceRange r = e->range;
    std::visit(overloaded{
                   [&](const Number& n) {
                     out_.open(label, "number", r);
                     out_.attr("value", n.value);
                   },
                   [&](const Name& n) {
                     out_.open(label, "name", r);
                     out_.attr("name", n.name);
                   },
                   [&](const Unary& u) {
                     out_.open(label, "unary", r);
                     out_.attr("op", std::string_view(&u.op, 1));
                     expr("operand", u.operand);
                   },
                   [&](const Binary& b) {
                     out_.open(label, "binary", r);
                     out_.attr("op", std::string_view(&b.op, 1));
                     expr("lhs", b.lhs);
                     expr("rhs", b.rhs);
                   },
                   [&](const Call& c) {
                     out_.open(label, "call", r);
                     out_.attr("function", c.function);
                     exprs("args", c.args);
                   },
                   [&](const VectorLiteral& v) {
                     out_.open(label, "vector", r);
                     exprs("components", v.components);
                   },
                   [&](const Member& m) {
                     out_.open(label, "member", r);
                     out_.attr("member", m.member);
                     expr("object", m.object);
                   },
                   [&](const ColorLiteral& c) {
                     out_.open(label, "color", r);
                     out_.attr("form", std::string_view(to_string(c.form)));
                     expr("value", c.value);
                   },
                   [&](const ColorChannels& c) {
                     out_.open(label, "channels", r);
                     expr("base", c.base);
                     out_.list_open("channels");
                     for (const auto& ch : c.channels) {
                       out_.open("", "channel",
                                 {ch.keyword_range.file, ch.keyword_range.begin, ch.value->range.end});
                       out_.attr("channel", std::string_view(to_string(ch.channel)));
                       expr("value", ch.value);
                       out_.close();
                     }
                     out_.list_close();
                   },
               },
               e->node);
    out_.close();
  }

  void exprs(std::string_view label, const List<ExprPtr>& list) {
    out_.list_open(label);
    for (const auto& e : list) expr("", e);
    out_.list_close();
  }

  void item(std::string_view label, const Optional<Item>& i) {
    if (!i) return;
    out_.open(label, "item", i->range);
    expr("value", i->value);
    out_.close();
  }

  void ident(std::string_view label, const Optional<Ident>& i) {
    if (!i) return;
    out_.open(label, "name", i->range);
    out_.attr("name", i->name);
    out_.close();
  }

  void color(std::string_view label, const PigmentColor& c) {
    out_.open(label, "color_item", c.range);
    out_.attr("color_keyword", c.color_keyword);
    expr("value", c.value);
    out_.close();
  }

  void transform(std::string_view label, const Transform& t) {
    static constexpr const char* kinds[] = {"translate", "rotate", "scale", "matrix"};
    out_.open(label, kinds[static_cast<int>(t.kind)], t.range);
    expr("value", t.value);
    out_.close();
  }

  void pigment(std::string_view label, const Pigment& p) {
    out_.open(label, "pigment", p.range);
    out_.list_open("colors");
    for (const auto& c : p.colors) color("", c);
    out_.list_close();
    out_.close();
  }

  void finish(std::string_view label, const Finish& f) {
    out_.open(label, "finish", f.range);
    ident("base", f.base);
    item("ambient", f.ambient);
    item("diffuse", f.diffuse);
    item("brilliance", f.brilliance);
    item("phong", f.phong);
    item("phong_size", f.phong_size);
    item("specular", f.specular);
    item("roughness", f.roughness);
    if (f.metallic) {
      out_.open("metallic", "metallic", f.metallic->range);
      expr("amount", f.metallic->amount);
      out_.close();
    }
    item("reflection", f.reflection);
    item("refraction", f.refraction);
    item("ior", f.ior);
    out_.close();
  }

  void texture(std::string_view label, const Texture& t) {
    out_.open(label, "texture", t.range);
    ident("base", t.base);
    out_.list_open("items");
    for (const auto& i : t.items) {
      std::visit(
          overloaded{[&](const Pigment& p) { pigment("", p); }, [&](const Finish& f) { finish("", f); }}, i);
    }
    out_.list_close();
    out_.close();
  }

  void interior(std::string_view label, const Interior& i) {
    out_.open(label, "interior", i.range);
    ident("base", i.base);
    item("ior", i.ior);
    out_.close();
  }

  void object(std::string_view label, const Object& o) {
    out_.open(label, shape_keyword(o.shape), o.range);
    std::visit(overloaded{
                   [&](const Sphere& s) {
                     expr("center", s.center);
                     expr("radius", s.radius);
                   },
                   [&](const Box& b) {
                     expr("corner1", b.corner1);
                     expr("corner2", b.corner2);
                   },
                   [&](const Cylinder& c) {
                     expr("base", c.base);
                     expr("cap", c.cap);
                     expr("radius", c.radius);
                   },
                   [&](const Cone& c) {
                     expr("base", c.base);
                     expr("base_radius", c.base_radius);
                     expr("cap", c.cap);
                     expr("cap_radius", c.cap_radius);
                   },
                   [&](const Plane& p) {
                     expr("normal", p.normal);
                     expr("distance", p.distance);
                   },
                   [&](const Quadric& q) {
                     expr("abc", q.abc);
                     expr("def", q.def);
                     expr("ghi", q.ghi);
                     expr("j", q.j);
                   },
                   [&](const Triangle& t) {
                     expr("corner1", t.corners[0]);
                     expr("corner2", t.corners[1]);
                     expr("corner3", t.corners[2]);
                   },
                   [&](const SmoothTriangle& t) {
                     expr("corner1", t.corners[0]);
                     expr("normal1", t.normals[0]);
                     expr("corner2", t.corners[1]);
                     expr("normal2", t.normals[1]);
                     expr("corner3", t.corners[2]);
                     expr("normal3", t.normals[2]);
                   },
                   [&](const ObjectRef& r) { ident("ref", r.name); },
                   [&](const ObjectWrap& w) { object("inner", *w.inner); },
               },
               o.shape);
    out_.list_open("modifiers");
    for (const auto& m : o.modifiers) {
      std::visit(overloaded{
                     [&](const Pigment& p) { pigment("", p); },
                     [&](const Finish& f) { finish("", f); },
                     [&](const Texture& t) { texture("", t); },
                     [&](const Interior& i) { interior("", i); },
                     [&](const Transform& t) { transform("", t); },
                     [&](const OpenFlag& f) {
                       out_.open("", "open", f.range);
                       out_.close();
                     },
                     [&](const NoShadowFlag& f) {
                       out_.open("", "no_shadow", f.range);
                       out_.close();
                     },
                 },
                 m);
    }
    out_.list_close();
    out_.close();
  }

  void statement(const Statement& s) {
    std::visit(overloaded{
                   [&](const Camera& c) {
                     out_.open("", "camera", c.range);
                     out_.list_open("items");
                     for (const auto& i : c.items) {
                       std::visit(overloaded{
                                      [&](const CameraItem& ci) {
                                        static constexpr const char* kinds[] = {
                                            "location",  "look_at", "up",    "right",
                                            "direction", "sky",     "angle", "perspective"};
                                        out_.open("", kinds[static_cast<int>(ci.kind)], ci.range);
                                        expr("value", ci.value);
                                        out_.close();
                                      },
                                      [&](const Transform& t) { transform("", t); },
                                  },
                                  i);
                     }
                     out_.list_close();
                     out_.close();
                   },
                   [&](const LightSource& l) {
                     out_.open("", "light_source", l.range);
                     expr("location", l.location);
                     if (l.color) color("color", *l.color);
                     out_.list_open("transforms");
                     for (const auto& t : l.transforms) transform("", t);
                     out_.list_close();
                     out_.close();
                   },
                   [&](const GlobalSettings& g) {
                     out_.open("", "global_settings", g.range);
                     item("ambient_light", g.ambient_light);
                     item("max_trace_level", g.max_trace_level);
                     item("adc_bailout", g.adc_bailout);
                     item("assumed_gamma", g.assumed_gamma);
                     out_.close();
                   },
                   [&](const Background& b) {
                     out_.open("", "background", b.range);
                     color("color", b.color);
                     out_.close();
                   },
                   [&](const Declare& d) {
                     out_.open("", d.local ? "local" : "declare", d.range);
                     out_.attr("name", d.name.name);
                     std::visit(overloaded{
                                    [&](const ExprPtr& e) { expr("value", e); },
                                    [&](const Pigment& p) { pigment("value", p); },
                                    [&](const Finish& f) { finish("value", f); },
                                    [&](const Texture& t) { texture("value", t); },
                                    [&](const Interior& i) { interior("value", i); },
                                    [&](const ObjectPtr& o) { object("value", *o); },
                                },
                                d.value);
                     out_.close();
                   },
                   [&](const Version& v) {
                     out_.open("", "version", v.range);
                     expr("value", v.value);
                     out_.close();
                   },
                   [&](const ObjectPtr& o) { object("", *o); },
               },
               s);
  }

 private:
  TreeWriter& out_;
};

}  // namespace

void walk(const Scene& scene, TreeWriter& out) {
  out.open("", "scene", {scene.file, 0, 0});
  out.list_open("statements");
  Walker w(out);
  for (const auto& s : scene.statements) w.statement(s);
  out.list_close();
  out.close();
}

}  // namespace povc::ast
