// The IR listing: a small scene, written out line by line.
#include <doctest/doctest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "trace/ir.h"

using namespace povc;

TEST_CASE("dump: settings, camera, lights, finishes, objects with their pigments") {
  ir::Scene s;
  s.settings.compat = ir::Compat::Povray37;
  s.settings.ambient_light = ir::Vec3(1.0);
  s.camera.location = {0, 1, -5};
  s.lights.push_back({{1, 2, 3}, {1, 0.5, 0.25}, {}});
  ir::Finish f;
  f.phong = 0.5;
  s.finishes.push_back(f);
  ir::Object sphere;
  sphere.shape = ir::Sphere{{0, 0, 0}, 2};
  sphere.pigment.color = {1, 0, 0};
  s.objects.push_back(sphere);
  ir::Object plane;
  plane.shape = ir::Plane{{0, 1, 0}, -1};
  plane.finite = false;
  plane.no_shadow = true;
  plane.pigment.filter = 0.25;
  plane.pigment.transmit = 0.5;
  const ir::Mat4 to_world = glm::translate(ir::Mat4(1.0), ir::Vec3(0, -0.5, 0));
  plane.transform = ir::Transform{false, to_world, glm::inverse(to_world)};
  s.objects.push_back(plane);
  CHECK(ir::dump(s) ==
        "settings\n"
        "  compat povray37\n"
        "  ambient_light <1, 1, 1>\n"
        "  background <0, 0, 0>\n"
        "  max_depth 5\n"
        "  min_weight 0.00392157\n"
        "camera\n"
        "  location <0, 1, -5>\n"
        "  direction <0, 0, 1>\n"
        "  up <0, 1, 0>\n"
        "  right <1.33, 0, 0>\n"
        "lights 1\n"
        "  light 0 position <1, 2, 3> color <1, 0.5, 0.25>\n"
        "finishes 1\n"
        "  finish 0\n"
        "    ambient <0.1, 0.1, 0.1> diffuse 0.6 brilliance 1\n"
        "    phong 0.5 phong_size 40 specular 0 roughness 0.05 metallic 0\n"
        "    reflection <0, 0, 0> ior 1\n"
        "objects 2\n"
        "  object 0 sphere center <0, 0, 0> radius 2\n"
        "    color <1, 0, 0> filter 0 transmit 0 finish 0\n"
        "    world_box <-2, -2, -2> <2, 2, 2>\n"
        "  object 1 plane normal <0, 1, 0> distance -1\n"
        "    color <0, 0, 0> filter 0.25 transmit 0.5 finish 0 no_shadow infinite\n"
        "    to_world [[1, 0, 0, 0], [0, 1, 0, -0.5], [0, 0, 1, 0]]\n");
}
