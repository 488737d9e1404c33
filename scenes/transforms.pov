#version 3.7;
// transforms.pov: one declared slab, turned a little more on each level of a twisted tower
// (rotate, then translate); a spiral staircase of one declared step (translate out, lift,
// rotate about the axis, move into place); spheres made into ellipsoids by non-uniform scale;
// a box and a ball sheared with matrix; the order of transforms matters throughout.
// Meant for 512x512.
global_settings { assumed_gamma 1.0 }

camera { location <0, 4, -10> look_at <0, 1.4, 0> right x up y angle 52 }
light_source { <-6, 10, -7> color rgb <1, 1, 1> }
light_source { <7, 4, -5> color rgb <0.3, 0.3, 0.35> }
background { color rgb <0.1, 0.12, 0.18> }

#declare Slab = box { <-0.9, 0, -0.9>, <0.9, 0.2, 0.9> finish { phong 0.4 phong_size 20 } }
object { Slab rotate y*0 translate <-0.6, 0.05, 1> pigment { color rgb <0.90, 0.30, 0.25> } }
object { Slab rotate y*7 translate <-0.6, 0.27, 1> pigment { color rgb <0.85, 0.40, 0.30> } }
object { Slab rotate y*14 translate <-0.6, 0.49, 1> pigment { color rgb <0.81, 0.49, 0.35> } }
object { Slab rotate y*21 translate <-0.6, 0.71, 1> pigment { color rgb <0.76, 0.57, 0.40> } }
object { Slab rotate y*28 translate <-0.6, 0.93, 1> pigment { color rgb <0.72, 0.63, 0.45> } }
object { Slab rotate y*35 translate <-0.6, 1.15, 1> pigment { color rgb <0.67, 0.67, 0.50> } }
object { Slab rotate y*42 translate <-0.6, 1.37, 1> pigment { color rgb <0.62, 0.70, 0.55> } }
object { Slab rotate y*49 translate <-0.6, 1.59, 1> pigment { color rgb <0.58, 0.70, 0.60> } }
object { Slab rotate y*56 translate <-0.6, 1.81, 1> pigment { color rgb <0.53, 0.67, 0.65> } }
object { Slab rotate y*63 translate <-0.6, 2.03, 1> pigment { color rgb <0.48, 0.63, 0.70> } }
object { Slab rotate y*70 translate <-0.6, 2.25, 1> pigment { color rgb <0.44, 0.57, 0.75> } }
object { Slab rotate y*77 translate <-0.6, 2.47, 1> pigment { color rgb <0.39, 0.49, 0.80> } }
object { Slab rotate y*84 translate <-0.6, 2.69, 1> pigment { color rgb <0.35, 0.40, 0.85> } }
object { Slab rotate y*91 translate <-0.6, 2.91, 1> pigment { color rgb <0.30, 0.30, 0.90> } }

#declare Step = box { <-0.8, 0, -0.25>, <0.8, 0.08, 0.25> pigment { color rgb <0.85, 0.7, 0.5> } finish { phong 0.3 } }
object { Step translate <0.85, 0.00, 0> rotate y*0 translate <2.6, 0, 2.2> }
object { Step translate <0.85, 0.18, 0> rotate y*-22.5 translate <2.6, 0, 2.2> }
object { Step translate <0.85, 0.36, 0> rotate y*-45 translate <2.6, 0, 2.2> }
object { Step translate <0.85, 0.54, 0> rotate y*-67.5 translate <2.6, 0, 2.2> }
object { Step translate <0.85, 0.72, 0> rotate y*-90 translate <2.6, 0, 2.2> }
object { Step translate <0.85, 0.90, 0> rotate y*-112.5 translate <2.6, 0, 2.2> }
object { Step translate <0.85, 1.08, 0> rotate y*-135 translate <2.6, 0, 2.2> }
object { Step translate <0.85, 1.26, 0> rotate y*-157.5 translate <2.6, 0, 2.2> }
object { Step translate <0.85, 1.44, 0> rotate y*-180 translate <2.6, 0, 2.2> }
object { Step translate <0.85, 1.62, 0> rotate y*-202.5 translate <2.6, 0, 2.2> }
object { Step translate <0.85, 1.80, 0> rotate y*-225 translate <2.6, 0, 2.2> }
object { Step translate <0.85, 1.98, 0> rotate y*-247.5 translate <2.6, 0, 2.2> }
object { Step translate <0.85, 2.16, 0> rotate y*-270 translate <2.6, 0, 2.2> }
object { Step translate <0.85, 2.34, 0> rotate y*-292.5 translate <2.6, 0, 2.2> }
object { Step translate <0.85, 2.52, 0> rotate y*-315 translate <2.6, 0, 2.2> }
object { Step translate <0.85, 2.70, 0> rotate y*-337.5 translate <2.6, 0, 2.2> }
cylinder { <2.6, 0, 2.2>, <2.6, 3.1, 2.2>, 0.12 pigment { color rgb <0.5, 0.5, 0.55> } }

sphere { <0, 0, 0>, 1 scale <0.9, 0.35, 0.5> rotate z*25 translate <-3.4, 0.9, -1.5> pigment { color rgb <0.2, 0.7, 0.9> } finish { phong 0.8 phong_size 30 } }
sphere { <0, 0, 0>, 1 scale <0.25, 0.8, 0.25> translate <-2.4, 0.8, -2.6> pigment { color rgb <0.9, 0.8, 0.2> } finish { phong 0.8 phong_size 30 } }
box { <-0.5, 0, -0.5>, <0.5, 1.4, 0.5> matrix < 1, 0, 0,  0.45, 1, 0,  0, 0, 1,  0, 0, 0 > translate <-3.9, 0, 2.6>
  pigment { color rgb <0.9, 0.4, 0.3> } finish { phong 0.4 } }
sphere { <0, 0, 0>, 0.55 matrix < 1, 0, 0,  0.6, 1, 0,  0, 0, 1,  0, 0, 0 > translate <1.6, 0.55, -2.6>
  pigment { color rgb <0.5, 0.85, 0.4> } finish { phong 0.8 phong_size 30 } }

plane { y, 0 pigment { color rgb <0.6, 0.6, 0.62> } finish { reflection 0.15 } }
