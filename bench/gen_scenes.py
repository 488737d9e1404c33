#!/usr/bin/env python3
"""Writes the benchmark scenes, deterministically (same arguments, same bytes), on stdout.

    gen_scenes.py sphereflake          # 7,381 reflective metallic spheres over a mirror plane
    gen_scenes.py field COUNT          # COUNT spheres, boxes, cylinders, cones on a mirror floor
    gen_scenes.py glass COUNT          # COUNT glass spheres and boxes, ior 1.5
    gen_scenes.py csg COUNT            # COUNT differences (a box minus a sphere) on a mirror floor

Plain SDL (no loops or macros: every object is written out), so that povc
and POV-Ray 3.7 read the same file. Objects never overlap and never share a face with the
floor or with each other, so the two renderers' images can be compared pixel by pixel.
Python 3 standard library only.
"""
import math
import random
import sys

HEADER = "#version 3.7;\n"


def num(v, digits=3):
    """A float with 3 decimals and no redundant zeros (keeps the big files small)."""
    s = f"{v:.{digits}f}".rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


def vec(*c, sep=", "):
    return "<" + sep.join(num(v) for v in c) + ">"


def cvec(*c):
    """A compact vector, for the field's one-line objects."""
    return vec(*c, sep=",")


# --- (a) sphereflake ------------------------------------------------------------------------

def sphereflake(out):
    """Eric Haines' sphereflake: every sphere carries 9 children of a third of its radius,
    6 around its equator and 3 above it, relative to the direction it grew in; 4 generations
    below the root give 1 + 9 + 81 + 729 + 6561 = 7,381 spheres."""
    out.write(HEADER)
    out.write("global_settings { assumed_gamma 1.0 max_trace_level 5 }\n")
    out.write("camera { location <3.4, 4.4, -6.4> look_at <0, 1.25, 0> angle 45 }\n")
    out.write("light_source { <-6, 9, -7> color rgb <0.85, 0.85, 0.8> }\n")
    out.write("light_source { <7, 5, -3> color rgb <0.35, 0.38, 0.45> }\n")
    out.write("background { color rgb <0.25, 0.35, 0.55> }\n")
    out.write("plane { y, 0 pigment { color rgb <0.35, 0.32, 0.3> } "
              "finish { diffuse 0.7 reflection 0.4 } }\n")
    out.write("#declare Metal = finish { ambient 0.05 diffuse 0.35 specular 0.8 roughness 0.01 "
              "metallic reflection 0.55 }\n")

    # Child directions in the parent's frame (w = the direction the parent grew in).
    kids = []
    for i in range(6):  # equator, slightly below it
        a = math.radians(60 * i)
        e = math.radians(-10)
        kids.append((math.cos(a) * math.cos(e), math.sin(e), math.sin(a) * math.cos(e)))
    for i in range(3):  # above
        a = math.radians(30 + 120 * i)
        e = math.radians(55)
        kids.append((math.cos(a) * math.cos(e), math.sin(e), math.sin(a) * math.cos(e)))

    def frame(w):
        # Two unit vectors u, v perpendicular to unit w (u, w, v right-handed enough for us).
        h = (1.0, 0.0, 0.0) if abs(w[0]) < 0.9 else (0.0, 0.0, 1.0)
        u = (h[1] * w[2] - h[2] * w[1], h[2] * w[0] - h[0] * w[2], h[0] * w[1] - h[1] * w[0])
        n = math.sqrt(sum(c * c for c in u))
        u = tuple(c / n for c in u)
        v = (w[1] * u[2] - w[2] * u[1], w[2] * u[0] - w[0] * u[2], w[0] * u[1] - w[1] * u[0])
        return u, v

    colours = [(0.95, 0.75, 0.35), (0.8, 0.82, 0.85), (0.9, 0.55, 0.4), (0.7, 0.8, 0.6),
               (0.75, 0.7, 0.9)]
    spheres = []

    def grow(c, r, w, depth):
        spheres.append((c, r, depth))
        if depth == 4:
            return
        u, v = frame(w)
        rc = r / 3
        for k in kids:
            d = tuple(k[0] * u[i] + k[1] * w[i] + k[2] * v[i] for i in range(3))
            # A small gap (2 % of the child's radius) so that no two spheres touch.
            dist = r + rc * 1.02
            grow(tuple(c[i] + d[i] * dist for i in range(3)), rc, d, depth + 1)

    grow((0.0, 1.05, 0.0), 1.0, (0.0, 1.0, 0.0), 0)
    for c, r, depth in spheres:
        col = colours[depth]
        out.write(f"sphere {{ <{c[0]:.5f}, {c[1]:.5f}, {c[2]:.5f}>, {r:.6f} "
                  f"pigment {{ color rgb {vec(*col)} }} finish {{ Metal }} }}\n")


# --- (b, c) field ---------------------------------------------------------------------------

def grid_view(out, side):
    """The header, camera, lights and sky of a square grid SIDE units wide (field, csg)."""
    out.write(HEADER)
    out.write("global_settings { assumed_gamma 1.0 max_trace_level 5 }\n")
    out.write(f"camera {{ location {vec(0, side * 0.35, -side * 0.62)} "
              f"look_at {vec(0, 0, side * 0.02)} angle 62 right x*4/3 up y }}\n")
    out.write(f"light_source {{ {vec(side * 0.8, side * 1.2, -side * 0.9)} color rgb <1, 1, 0.95> }}\n")
    out.write(f"light_source {{ {vec(-side, side * 0.7, -side * 0.4)} color rgb <0.35, 0.35, 0.45> }}\n")
    out.write("background { color rgb <0.3, 0.4, 0.6> }\n")


def field(out, count):
    """COUNT objects on a jittered square grid (one per 1.2 x 1.2 cell, none overlapping), on a
    mirror floor, seen from above the front edge. The field's side grows with sqrt(COUNT) and
    the camera with it, so that every size looks alike. About 129 bytes per object (one line)."""
    rng = random.Random(20261213)
    cols = max(1, math.ceil(math.sqrt(count)))
    rows = math.ceil(count / cols)
    cell = 1.2
    side = cols * cell
    grid_view(out, side)
    out.write("plane { y, 0 pigment { color rgb <0.2, 0.2, 0.22> } finish { reflection 0.6 } }\n")
    x0 = -side / 2
    z0 = -rows * cell / 2
    n = 0
    for row in range(rows):
        for col in range(cols):
            if n == count:
                break
            s = rng.uniform(0.2, 0.48)           # half-size
            j = cell / 2 - s - 0.02              # jitter that keeps it inside its cell
            x = x0 + (col + 0.5) * cell + rng.uniform(-j, j)
            z = z0 + (row + 0.5) * cell + rng.uniform(-j, j)
            y0 = 0.003                           # lifted off the floor: no shared face
            kind = n % 4
            if kind == 0:
                obj = f"sphere {{ {cvec(x, y0 + s, z)}, {num(s)}"
            elif kind == 1:
                obj = f"box {{ {cvec(x - s, y0, z - s)}, {cvec(x + s, y0 + 2 * s, z + s)}"
            elif kind == 2:
                obj = f"cylinder {{ {cvec(x, y0, z)}, {cvec(x, y0 + 3 * s, z)}, {num(0.6 * s)}"
            else:
                obj = f"cone {{ {cvec(x, y0, z)}, {num(s)}, {cvec(x, y0 + 3 * s, z)}, 0"
            rgb = ",".join(num(rng.random(), 2) for _ in range(3))
            phong, refl = num(rng.uniform(0.2, 1), 2), num(rng.uniform(0, 0.3), 2)
            out.write(f"{obj} pigment {{ rgb <{rgb}> }} finish {{ phong {phong} reflection {refl} }} }}\n")
            n += 1


# --- (d) glass ------------------------------------------------------------------------------

def glass(out, count):
    """COUNT glass spheres and boxes (ior 1.5, filtering colour) in a jittered 3-D grid, in
    front of a coloured wall, over a floor: most camera rays go through several of them."""
    rng = random.Random(15)
    nx, ny = 10, 5
    nz = math.ceil(count / (nx * ny))
    cell = 1.0
    out.write(HEADER)
    out.write("global_settings { assumed_gamma 1.0 max_trace_level 8 }\n")
    cx, cy = 0.0, ny * cell / 2
    out.write(f"camera {{ location {vec(cx + 2.0, cy + 3.5, -9.5)} look_at {vec(cx, cy - 0.3, nz * cell * 0.35)} "
              f"angle 58 right x*4/3 up y }}\n")
    out.write("light_source { <-8, 14, -12> color rgb <1, 1, 1> }\n")
    out.write("light_source { <10, 8, -6> color rgb <0.4, 0.4, 0.45> }\n")
    out.write("background { color rgb <0.15, 0.15, 0.2> }\n")
    out.write("plane { y, -0.5 pigment { color rgb <0.8, 0.75, 0.6> } finish { diffuse 0.8 } }\n")
    # A back wall of coloured stripes (thin boxes), so that refraction shows.
    wall_z = nz * cell + 3
    for i in range(-12, 12):
        col = [(0.9, 0.2, 0.2), (0.95, 0.9, 0.2), (0.2, 0.5, 0.9), (0.2, 0.8, 0.3)][i % 4]
        out.write(f"box {{ {vec(i * 1.0, -0.5, wall_z)}, {vec(i * 1.0 + 0.999, 12, wall_z + 0.5)} "
                  f"pigment {{ color rgb {vec(*col)} }} }}\n")
    n = 0
    for k in range(nz):
        for j in range(ny):
            for i in range(nx):
                if n == count:
                    break
                box = n % 2 == 1
                s = rng.uniform(0.2, 0.32) if box else rng.uniform(0.22, 0.42)
                reach = s * math.sqrt(2) if box else s   # a box turns about y
                jit = cell / 2 - reach - 0.03
                x = cx + (i - nx / 2 + 0.5) * cell + rng.uniform(-jit, jit)
                y = (j + 0.5) * cell + rng.uniform(-jit, jit)
                z = (k + 0.5) * cell + rng.uniform(-jit, jit)
                r, g, b = (0.7 + 0.3 * rng.random() for _ in range(3))
                mat = (f"pigment {{ color rgbf {vec(r, g, b, 0.92)} }} "
                       "finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 80 reflection 0.08 } "
                       "interior { ior 1.5 }")
                if box:
                    out.write(f"box {{ {vec(-s, -s, -s)}, {vec(s, s, s)} rotate {vec(0, rng.uniform(0, 90), 0)} "
                              f"translate {vec(x, y, z)} {mat} }}\n")
                else:
                    out.write(f"sphere {{ {vec(x, y, z)}, {num(s)} {mat} }}\n")
                n += 1


# --- (e) csg --------------------------------------------------------------------------------

def csg(out, count):
    """COUNT differences on the field's jittered grid: a box with a sphere taken out of its top
    corner, turned about y, so that camera and shadow rays meet the cut surfaces. Two lines per
    object."""
    rng = random.Random(20261220)
    cols = max(1, math.ceil(math.sqrt(count)))
    rows = math.ceil(count / cols)
    cell = 1.2
    side = cols * cell
    grid_view(out, side)
    out.write("plane { y, 0 pigment { color rgb <0.2, 0.2, 0.22> } finish { reflection 0.3 } }\n")
    x0 = -side / 2
    z0 = -rows * cell / 2
    n = 0
    for row in range(rows):
        for col in range(cols):
            if n == count:
                break
            s = rng.uniform(0.2, 0.36)           # half-size: the turned box stays in its cell
            j = cell / 2 - 1.42 * s - 0.02
            x = x0 + (col + 0.5) * cell + rng.uniform(-j, j)
            z = z0 + (row + 0.5) * cell + rng.uniform(-j, j)
            rgb = ",".join(num(rng.random(), 2) for _ in range(3))
            cut = ",".join(num(rng.random(), 2) for _ in range(3))
            r = num(s * rng.uniform(0.8, 1.2))
            out.write(f"difference {{ box {{ {cvec(-s, 0, -s)}, {cvec(s, 2 * s, s)} pigment {{ rgb <{rgb}> }} }} "
                      f"sphere {{ {cvec(s, 2 * s, -s)}, {r} pigment {{ rgb <{cut}> }} }}\n"
                      f"  finish {{ phong 0.5 }} rotate {num(rng.uniform(0, 90), 1)}*y "
                      f"translate {cvec(x, 0.003, z)} }}\n")
            n += 1


def main(argv):
    if len(argv) < 2 or argv[1] not in ("sphereflake", "field", "glass", "csg"):
        sys.exit(__doc__)
    out = sys.stdout
    if argv[1] == "sphereflake":
        sphereflake(out)
    else:
        if len(argv) != 3 or not argv[2].isdigit() or int(argv[2]) < 1:
            sys.exit(f"usage: gen_scenes.py {argv[1]} COUNT")
        {"field": field, "glass": glass, "csg": csg}[argv[1]](out, int(argv[2]))


if __name__ == "__main__":
    main(sys.argv)
