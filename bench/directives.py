#!/usr/bin/env python3
"""The directive language's cost: povc --check against POV-Ray's own Parse Time.

Scenes (written into a scratch folder): 100,000 calls of a macro with #local, rand() and an
object (macro_heavy); the three most included files (colors.inc, textures.inc, shapes.inc) and a
sphere (includes); the same sphere with no include (bare, the start-up cost). Each runs REPS
times (default 7), povc and POV-Ray alternately; figures are medians. POV-Ray's times are its
"Parse Time" statistics of a 1x1 render (wall and CPU), povc's the whole process's (wall and
user + system CPU), so povc's figure includes its start-up and POV-Ray's does not.

  python3 bench/directives.py [POVC]      # writes bench/directives.md
"""
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

MACRO_HEAVY = """#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 60, -120> look_at <0, 0, 0> }
light_source { <100, 200, -100> color rgb 1 }
#declare S = seed(1234);
#macro Ball(I)
  #local A = I * 0.001;
  #local R = 0.1 + 0.2 * rand(S);
  #local P = <50 * cos(A * 7), 0.5 + 10 * rand(S), 50 * sin(A * 11)>;
  sphere { P, R pigment { rgb <rand(S), rand(S), rand(S)> } finish { phong 0.5 } }
#end
#declare I = 0;
#while (I < 100000)
  Ball(I)
  #declare I = I + 1;
#end
"""
TAIL = """camera { location -5 look_at 0 } light_source { <5, 5, -5> rgb 1 }
sphere { 0, 1 pigment { rgb 1 } }
"""
SCENES = {
    "macro_heavy": MACRO_HEAVY,
    "includes": '#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n#include "colors.inc"\n'
                '#include "textures.inc"\n#include "shapes.inc"\n' + TAIL,
    "bare": "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n" + TAIL,
}


def timed(cmd, cwd):
    start = time.perf_counter()
    proc = subprocess.Popen(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    _, _, ru = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - start
    err = proc.stderr.read()
    return wall, ru.ru_utime + ru.ru_stime, ru.ru_maxrss / 1024, err


def main():
    root = Path(__file__).resolve().parent.parent
    povc = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else root / "build/tools/povc")
    reps = int(os.environ.get("REPS", "7"))
    work = Path(tempfile.mkdtemp(prefix="povc_directives_"))
    rows = []
    for name, text in SCENES.items():
        (work / f"{name}.pov").write_text(text)
        p_wall, p_cpu, p_mb, r_wall, r_cpu = [], [], [], [], []
        for _ in range(reps):
            w, c, mb, err = timed([povc, "--check", f"{name}.pov"], work)
            if err.strip():
                sys.exit(f"povc: {name}.pov: {err}")
            p_wall.append(w), p_cpu.append(c), p_mb.append(mb)
            _, _, _, err = timed(["povray", f"+I{name}.pov", "+Oout.png", "+W1", "+H1", "-D", "-A",
                                  "File_Gamma=1.0", "+WT2"], work)
            m = re.search(r"Parse Time:.*?\(([0-9.]+) seconds\)\s*using \d+ thread\(s\) with ([0-9.]+) CPU",
                          err, re.S)
            if not m:
                sys.exit(f"povray: {name}.pov: no Parse Time in its output:\n{err[-2000:]}")
            r_wall.append(float(m.group(1))), r_cpu.append(float(m.group(2)))
        med = statistics.median
        rows.append((name, med(p_wall), med(p_cpu), med(p_mb), med(r_wall), med(r_cpu)))
    load = open("/proc/loadavg").read().split()[:3]
    rev = subprocess.run(["git", "-C", str(root), "rev-parse", "--short", "HEAD"], capture_output=True,
                         text=True).stdout.strip()
    povray = subprocess.run(["povray", "--version"], capture_output=True, text=True).stderr.split("\n")[0]
    out = [
        "# The directive language's cost: povc against POV-Ray's parser",
        "",
        f"Made by `python3 bench/directives.py` on {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}; povc "
        f"{rev}; {povray}; {reps} runs each, medians; load average at the end {' '.join(load)}.",
        "povc: the whole `povc --check` process (start-up, reading, directives, IR). POV-Ray: its own *Parse "
        "Time* statistics from a 1x1 render (its parser builds the objects as it reads).",
        "",
        "| scene | povc wall s | povc CPU s | povc peak MB | povc beyond the bare scene s | POV-Ray parse s | "
        "POV-Ray parse CPU s | POV-Ray parse / povc beyond the bare scene |",
        "|---|---|---|---|---|---|---|---|",
    ]
    bare = next(r[1] for r in rows if r[0] == "bare")
    for name, pw, pc, mb, rw, rc in rows:
        extra = pw - bare
        ratio = f"{rw / extra:.1f}x" if name != "bare" and extra > 0 else "–"
        out.append(f"| {name} | {pw:.4f} | {pc:.4f} | {mb:.0f} | {extra:.4f} | {rw:.4f} | {rc:.4f} | {ratio} |")
    out += ["", "*Beyond the bare scene* is povc's wall time less the bare scene's: the cost of the includes or "
            "the macro calls themselves, without povc's start-up, which POV-Ray's parse time does not count.",
            "", "Scenes: macro_heavy, 100,000 calls of a macro with three #local, five rand() and a sphere; "
            "includes, colors.inc + textures.inc + shapes.inc and one sphere; bare, that sphere alone.", ""]
    (root / "bench/directives.md").write_text("\n".join(out))
    print("\n".join(out))


if __name__ == "__main__":
    main()
