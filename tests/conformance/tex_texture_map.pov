#version 3.7;
// tex_texture_map: `texture { PATTERN texture_map { [v TEXTURE] ... } }` with the pattern's
// modifiers: entries blended as lit (a shiny and a dull texture), turbulence, frequency and a
// wave, a warp, a layered declared texture as an entry, a normal in an entry under a scaled and
// rotated map, and a transparent entry over the floor's reflection.
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.6, -6.5> look_at <0, 0.8, 0> }
light_source { <-4, 7, -6> color rgb <1, 1, 1> }
light_source { <5, 4, -3> color rgb <0.3, 0.3, 0.4> }
#declare Shiny = texture { pigment { color rgb <0.9, 0.2, 0.1> } finish { phong 1 phong_size 80 reflection 0.2 } }
#declare Dull = texture { pigment { color rgb <0.2, 0.5, 0.9> } finish { diffuse 0.9 ambient 0.05 } }
#declare Layered = texture { pigment { color rgb <0.9, 0.9, 0.2> } }
  texture { pigment { checker color rgbt <1, 1, 1, 1> color rgb <0.1, 0.1, 0.1> scale 0.15 } };
plane { y, 0 texture { gradient x texture_map { [0 Dull] [0.5 Layered] [1 Shiny] } scale 3 } }
sphere { <-2.1, 1, 0>, 0.95
  texture { bozo texture_map { [0.3 Shiny] [0.7 Dull] } scale 0.4 turbulence 0.3 octaves 4 }
}
sphere { <0, 1, 0>, 0.95
  texture { gradient y texture_map { [0 Dull] [0.5 Layered] [0.5 Shiny] [1 Shiny] } frequency 2 sine_wave
    warp { turbulence 0.3 } scale 0.8 }
}
sphere { <2.1, 1, 0>, 0.95
  texture { radial texture_map {
      [0.5 pigment { color rgb <0.9, 0.9, 0.9> } normal { bumps 0.8 scale 0.1 } finish { phong 0.5 }]
      [0.5 pigment { color rgbt <0.2, 0.9, 0.3, 0.7> } finish { reflection 0.3 }]
    } frequency 6 scale <1, 2, 1> rotate x*30 }
}
