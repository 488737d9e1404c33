#!/usr/bin/env python3
"""Reads the runs that bench/run.sh recorded in WORK (manifest.tsv, measure's time files, povc's
--stats and POV-Ray's statistics) and prints the benchmark's tables as Markdown; with --out
FILE it also writes them there.   Usage: report.py WORK [--out FILE]
Python 3 standard library only."""
import math
import re
import statistics
import sys
from pathlib import Path

# The targets of the benchmark issue.
SPEEDUP_TARGET = 5.0       # povc's whole-process wall time >= 5x shorter than POV-Ray's
SETUP_TARGET_S = 1.0       # parse + lower + build of the 200,000-object scene
PARSE_TARGET_S = 1.0       # parse to an AST of the ~25 MB scene
THREADS_TARGET = 1.8       # 2 threads over 1
FIELD_SCENES = ["field_2000", "field_20000", "field_200000"]


def read_tsv(path):
    lines = Path(path).read_text().splitlines()
    head = lines[0].split("\t")
    return [dict(zip(head, line.split("\t"))) for line in lines[1:] if line]


def read_time(path):
    """bench/measure.cpp's line (GNU time's '%e %U %S %M', to the microsecond): wall s, CPU s (user +
    system), peak RSS in MB."""
    last = Path(path).read_text().strip().splitlines()[-1].split()
    wall, user, sys_, rss_kb = float(last[0]), float(last[1]), float(last[2]), int(last[3])
    return {"wall": wall, "cpu": user + sys_, "rss": rss_kb / 1024}


def read_povc_stats(path):
    text = Path(path).read_text()
    out = {}
    for key in ("parse", "lower", "build", "render", "write"):
        m = re.search(rf"^\s*{key}\s+([0-9.]+) s", text, re.M) or re.search(rf"{key} ([0-9.]+) s", text)
        if m:
            out[key] = float(m.group(1))
    m = re.search(r"rays: camera (\d+), reflected (\d+), refracted (\d+), shadow (\d+) \(total (\d+)", text)
    if m:
        out.update(zip(("camera", "reflected", "refracted", "shadow", "rays"), map(int, m.groups())))
    m = re.search(r"per ray: ([0-9.]+) box tests, ([0-9.]+) object tests", text)
    if m:
        out["box_tests"], out["object_tests"] = float(m.group(1)), float(m.group(2))
    return out


def read_povray_stats(path):
    text = Path(path).read_text()
    out = {}
    for key, label in (("parse", "Parse Time"), ("bounding", "Bounding Time")):
        m = re.search(label + r":.*?\(([0-9.]+) seconds\)\s*using \d+ thread\(s\) with ([0-9.]+) CPU", text, re.S)
        if m:
            out[key], out[key + "_cpu"] = float(m.group(1)), float(m.group(2))
    return out


def median(values):
    values = [v for v in values if v is not None]
    return statistics.median(values) if values else None


def f(v, fmt="{:.2f}"):
    return "–" if v is None else fmt.format(v)


def table(head, rows):
    lines = ["| " + " | ".join(head) + " |", "|" + "|".join("---" for _ in head) + "|"]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return "\n".join(lines)


def main(argv):
    if len(argv) < 2:
        sys.exit(__doc__)
    work = Path(argv[1])
    out_file = argv[argv.index("--out") + 1] if "--out" in argv else None

    machine = {r["key"]: r["value"] for r in read_tsv(work / "machine.tsv")}
    scenes = read_tsv(work / "scenes.tsv")
    runs = {}  # (kind, scene, tool, threads) -> list of records
    compare = {}
    for line in (work / "manifest.tsv").read_text().splitlines():
        kind, scene, tool, threads, rep, time_file, log_file = line.split("\t")
        if kind == "compare":
            text = (work / log_file).read_text().splitlines()
            compare[scene] = (text[0] if text else "?", text[-1] == "exit 0")
            continue
        rec = read_time(work / time_file)
        if tool == "povc":
            rec.update(read_povc_stats(work / log_file))
        elif kind == "parse":
            rec.update(read_povray_stats(work / log_file))
        runs.setdefault((kind, scene, tool, int(threads)), []).append(rec)

    def med(kind, scene, tool, threads, key):
        return median([r.get(key) for r in runs.get((kind, scene, tool, threads), [])])

    out = []
    say = out.append
    reps = len(runs.get(("render", scenes[0]["scene"], "povc", 2), []))
    say("# povc benchmark results\n")
    say(f"Machine: {machine.get('cpu')}, `nproc` = {machine.get('nproc')}, {machine.get('memory')} RAM. "
        f"{machine.get('date')}. povc {machine.get('povc')}; {machine.get('povray')}.  ")
    say(f"Run: `bash bench/run.sh` ({machine.get('mode')}; each figure is the median of the runs). "
        f"Load average (1, 5, 15 min) at the start {machine.get('load_start')}, "
        f"at the end {machine.get('load_end')}"
        + (f"; run at niceness {machine.get('niceness')}, autogroup niceness "
           f"{machine.get('autogroup_nice') or '0'} (see bench/README.md), to get the cores on a shared machine"
           if machine.get("niceness", "0") != "0" or machine.get("autogroup_nice", "0") not in ("0", "") else "")
        + ".\n")
    say("Both renderers use 2 threads (`--threads 2`, `+WT2`). Wall and CPU (user + system) times "
        "are of the whole process, to the microsecond (bench/measure.cpp); peak memory is its maximal resident set. "
        "POV-Ray runs as `povray +I<scene> +O<out.png> +W<w> +H<h> -D -A -GA File_Gamma=1.0 +WT2`, "
        "povc as `povc --render <scene> -o <out.png> -W <w> -H <h> --threads 2 --compat povray37 "
        "--quiet --stats`.\n")
    try:
        busy = float(machine.get("load_start", "0").split()[0]) > 0.5 * int(machine.get("nproc", "1"))
    except ValueError:
        busy = False
    if busy:
        say("**The machine was busy** (load average above half the cores at the start): wall times and "
            "thread speed-ups are distorted; the CPU times are the steadier comparison.\n")

    # 1. povc against POV-Ray.
    rows = []
    speedups = {}
    mem_ok = {}
    for s in scenes:
        name = s["scene"]
        pw, rw = med("render", name, "povc", 2, "wall"), med("render", name, "povray", 2, "wall")
        pc, rc = med("render", name, "povc", 2, "cpu"), med("render", name, "povray", 2, "cpu")
        pm, rm = med("render", name, "povc", 2, "rss"), med("render", name, "povray", 2, "rss")
        speedups[name] = rw / pw if pw and rw else None
        mem_ok[name] = pm is not None and rm is not None and pm < rm
        line, ok = compare.get(name, ("not compared", False))
        m = re.match(r"bad pixels ([0-9.]+%).*mean abs diff ([0-9.]+) levels, max (\d+)", line)
        check = (f"{'ok' if ok else 'FAIL'} ({m.group(1)} bad, mean {m.group(2)}, max {m.group(3)})"
                 if m else ("ok" if ok else "FAIL: " + line))
        rows.append([name, s["objects"], f"{int(s['bytes']) / 1e6:.1f} MB", f"{s['width']}x{s['height']}",
                     f(pw, "{:.3f}"), f(rw, "{:.3f}"), f(speedups[name], "{:.2f}x"), f(pc), f(rc),
                     f(rc / pc if pc and rc else None, "{:.2f}x"), f(pm, "{:.0f}"), f(rm, "{:.0f}"),
                     check])
    say("## povc against POV-Ray 3.7\n")
    say(table(["scene", "objects", "file", "image", "povc wall s", "POV-Ray wall s", "POV-Ray / povc",
               "povc CPU s", "POV-Ray CPU s", "CPU ratio", "povc peak MB", "POV-Ray peak MB", "image vs POV-Ray"], rows))
    say("")

    # 2. Where povc's time goes.
    rows = []
    for s in scenes:
        name = s["scene"]
        g = lambda key: med("render", name, "povc", 2, key)  # noqa: E731
        wall, rays, render = g("wall"), g("rays"), g("render")
        staged = sum(v for v in (g("parse"), g("lower"), g("build"), g("render"), g("write")) if v is not None)
        rows.append([name, f(g("parse"), "{:.3f}"), f(g("lower"), "{:.3f}"), f(g("build"), "{:.3f}"),
                     f(render, "{:.3f}"), f(g("write"), "{:.3f}"), f(wall - staged if wall else None, "{:.3f}"),
                     f(rays / 1e6 if rays else None), f(g("reflected") / 1e6 if g("reflected") is not None else None),
                     f(g("refracted") / 1e6 if g("refracted") is not None else None),
                     f(g("shadow") / 1e6 if g("shadow") is not None else None),
                     f(rays / render / 1e6 if rays and render else None),
                     f(rays / wall / 1e6 if rays and wall else None),
                     f(g("box_tests"), "{:.1f}"), f(g("object_tests"), "{:.2f}")])
    say("## Where povc's time goes (2 threads, `--stats`)\n")
    say("*write* is encoding and writing the PNG; *rest* is the process's wall time outside the five "
        "stages (start-up, exit). "
        "Rays count every kind (camera, reflected, refracted, shadow); M rays/s is over the render "
        "stage and over the whole process.\n")
    say(table(["scene", "parse s", "lower s", "build s", "render s", "write s", "rest s", "M rays", "M refl.",
               "M refr.", "M shadow", "M rays/s render", "M rays/s process", "box tests/ray",
               "object tests/ray"], rows))
    say("")

    # 3. Time per ray against the number of objects, from the fields' own runs (taken in turn).
    rows = []
    per_ray = {1: {}, 2: {}}
    box_tests = {}
    for name in FIELD_SCENES:
        n = int(name.split("_")[1])
        render, rays = {}, {}
        for threads in (2, 1):
            render[threads] = med("growth", name, "povc", threads, "render")
            rays[threads] = med("growth", name, "povc", threads, "rays")
            if render[threads] is not None and rays[threads]:
                per_ray[threads][n] = render[threads] * threads / rays[threads] * 1e9  # thread-ns per ray
        if n not in per_ray[2]:
            continue
        box_tests[n] = med("growth", name, "povc", 2, "box_tests")
        rows.append([f"{n:,}", f(render[2], "{:.3f}"), f"{rays[2] / 1e6:.2f}", f(per_ray[2][n], "{:.0f}"),
                     f(per_ray[1].get(n), "{:.0f}"), f(box_tests[n], "{:.1f}"),
                     f(med("growth", name, "povc", 2, "object_tests"), "{:.2f}")])
    log_ok = True
    growth = []
    ns = sorted(per_ray[2])
    for a, b in zip(ns, ns[1:]):
        ratio, bound = per_ray[2][b] / per_ray[2][a], math.log(b) / math.log(a)
        log_ok &= ratio <= bound
        one = per_ray[1]
        alone = f"; with 1 thread x{one[b] / one[a]:.2f}" if a in one and b in one else ""
        growth.append(f"{a:,} → {b:,} objects: time per ray x{ratio:.2f} (logarithmic growth allows "
                      f"at most x{bound:.2f}, the ratio of ln N){alone}; box tests per ray "
                      f"x{box_tests[b] / box_tests[a]:.2f}")
    say("## povc's time per ray against object count (field scenes)\n")
    say("Runs of their own: the three fields in turn, each with 2 threads and with 1, so that the "
        "host's drift over the minutes of the bench falls on each alike. Time per ray = render stage "
        "seconds x threads / rays; the verdict is on 2 threads. The field's side grows with sqrt(N) "
        "and the camera with it, so every size looks alike.\n")
    say(table(["objects", "render s, 2 threads", "M rays", "ns per ray, 2 threads", "ns per ray, 1 thread",
               "box tests/ray", "object tests/ray"], rows))
    say("")
    for line in growth:
        say(f"- {line}")
    say("")

    # 4. Threads.
    rows = []
    thread_speedups = {}
    bound_speedups = {}
    host_scaling = {}
    for s in scenes:
        name = s["scene"]
        if ("threads", name, "povc", 1) not in runs:
            continue
        w1, w2 = med("threads", name, "povc", 1, "wall"), med("threads", name, "povc", 2, "wall")
        r1, r2 = med("threads", name, "povc", 1, "render"), med("threads", name, "povc", 2, "render")
        thread_speedups[name] = w1 / w2
        wb, rb = med("bound", name, "povc", 2, "wall"), med("bound", name, "povc", 2, "render")
        if wb:
            bound_speedups[name] = w1 / wb
        used = med("threads", name, "povc", 2, "cpu") / w2
        # Each round's 1-thread run over the 2-thread run that followed it: how far one pair
        # strays shows how much of the machine's drift a median of them still carries.
        pairs = [a["wall"] / b["wall"] for a, b in zip(runs[("threads", name, "povc", 1)],
                                                       runs[("threads", name, "povc", 2)])]
        # The host's own scaling: each round's 1-thread run against the two 1-thread runs made at
        # once right after it (2 x alone / the later of the two to finish).
        ceilings = [2 * one["wall"] / max(a["wall"], b["wall"])
                    for one, a, b in zip(runs[("threads", name, "povc", 1)],
                                         runs.get(("pair_a", name, "povc", 1), []),
                                         runs.get(("pair_b", name, "povc", 1), []))]
        ceiling = median(ceilings) if ceilings else None
        if ceiling:
            host_scaling[name] = ceiling
        rows.append([name, f(w1, "{:.3f}"), f(w2, "{:.3f}"), f(w1 / w2, "{:.2f}x"),
                     f"{min(pairs):.2f}-{max(pairs):.2f}x", f(r1, "{:.3f}"), f(r2, "{:.3f}"),
                     f(r1 / r2, "{:.2f}x"), f(wb, "{:.3f}"), f(w1 / wb if wb else None, "{:.2f}x"),
                     f(r1 / rb if rb else None, "{:.2f}x"), f(used), f(ceiling, "{:.2f}x"),
                     f"{min(ceilings):.2f}-{max(ceilings):.2f}x" if ceilings else "–"])
    say("## povc with 1 thread against 2\n")
    say("Separate runs from the comparison above, 1 thread and 2 alternately. *Cores used* is the "
        "2-thread run's CPU time over its wall time: well under 2 means that the machine did not give "
        "povc two cores (other load), and the speed-up then says little. *Speed-up per round* is the "
        "lowest and highest of the rounds' own ratios (each 1-thread run over the 2-thread run right "
        "after it). *Bound* is the same 2-thread run with `--bind-threads` (each thread pinned to a "
        "core of the process's affinity mask), against the same 1-thread runs. *Host's scaling* is what the host gives two 1-thread povc runs made at once, as "
        "separate processes that share nothing: twice the 1-thread run's wall time over the later of "
        "the two to finish, median and range of the rounds. It is the ceiling of any program's "
        "2-thread speed-up on this host at the time; 2.00x on a machine whose two cores do not slow "
        "each other down.\n")
    say(table(["scene", "wall s, 1 thread", "wall s, 2 threads", "speed-up", "speed-up per round", "render s, 1 thread",
               "render s, 2 threads", "render speed-up", "wall s, 2 threads bound", "speed-up bound",
               "render speed-up bound", "cores used, 2 threads", "host's scaling",
               "host's scaling per round"], rows))
    say("")

    # 5. Parsing the ~25 MB scene.
    parse_scene = next((k[1] for k in runs if k[0] == "check"), None)
    parse_s = lower_s = setup_s = None
    if parse_scene:
        size = next(int(s["bytes"]) for s in scenes if s["scene"] == parse_scene) / 1e6
        parse_s = med("check", parse_scene, "povc", 2, "parse")
        lower_s = med("check", parse_scene, "povc", 2, "lower")
        check_wall = med("check", parse_scene, "povc", 2, "wall")
        check_rss = med("check", parse_scene, "povc", 2, "rss")
        pr = lambda key: med("parse", parse_scene, "povray", 2, key)  # noqa: E731
        g = lambda key: med("render", parse_scene, "povc", 2, key)  # noqa: E731
        if g("parse") is not None:
            setup_s = g("parse") + g("lower") + g("build")
        say(f"## Reading the {size:.1f} MB scene ({parse_scene})\n")
        say("povc: `povc --check --stats` (parse to the AST, then lower; nothing rendered). POV-Ray: its own "
            "*Parse Time* and *Bounding Time* statistics from a 1x1 render (its parser builds the objects "
            "as it reads, so its parse time covers povc's parse and lower).\n")
        say(table(["", "parse s", "lower / bounding s", "parse CPU s", "process wall s", "process CPU s",
                   "peak MB"], [
            ["povc --check", f(parse_s, "{:.3f}"), f(lower_s, "{:.3f}"), "–", f(check_wall, "{:.3f}"),
             f(med("check", parse_scene, "povc", 2, "cpu")), f(check_rss, "{:.0f}")],
            ["POV-Ray 1x1 render", f(pr("parse"), "{:.3f}"), f(pr("bounding"), "{:.3f}"), f(pr("parse_cpu"), "{:.3f}"),
             f(pr("wall")), f(pr("cpu")), f(pr("rss"), "{:.0f}")],
        ]))
        say("")
        say(f"povc's parse + lower + build in the render runs of {parse_scene}: {f(setup_s, '{:.3f}')} s.\n")

    # 6. Targets.
    def verdict(ok):
        return "met" if ok else "**not met**"
    worst = min((v for v in speedups.values() if v), default=None)
    rows = [
        ["povc wall time >= 5x shorter than POV-Ray's, every scene",
         ", ".join(f"{k} {f(v, '{:.2f}x')}" for k, v in speedups.items()),
         verdict(worst is not None and all(v and v >= SPEEDUP_TARGET for v in speedups.values()))],
        ["parse + lower + build of the 200,000-object scene < 1 s", f"{f(setup_s, '{:.3f}')} s",
         verdict(setup_s is not None and setup_s < SETUP_TARGET_S)],
        ["parse of the ~25 MB scene to an AST < 1 s", f"{f(parse_s, '{:.3f}')} s",
         verdict(parse_s is not None and parse_s < PARSE_TARGET_S)],
        ["time per ray grows at most logarithmically with object count",
         "; ".join(g.split(" (")[0] for g in growth), verdict(log_ok and bool(growth))],
        ["2 threads >= 1.8x over 1 (whole process)",
         ", ".join(f"{k} {v:.2f}x" + (f" (host's own {host_scaling[k]:.2f}x)" if k in host_scaling else "")
                   for k, v in thread_speedups.items())
         + ("; bound with --bind-threads: " + ", ".join(f"{k} {v:.2f}x" for k, v in bound_speedups.items())
            if bound_speedups else ""),
         verdict(bool(thread_speedups) and all(v >= THREADS_TARGET for v in thread_speedups.values()))],
        ["peak memory below POV-Ray's, every scene",
         ", ".join(f"{k} {'below' if v else 'above'}" for k, v in mem_ok.items()), verdict(all(mem_ok.values()))],
        ["povc's image within the conformance bounds, every scene",
         ", ".join(f"{k} {'ok' if compare.get(k, ('', False))[1] else 'FAIL'}" for k in speedups),
         verdict(all(compare.get(k, ("", False))[1] for k in speedups))],
    ]
    say("## Targets\n")
    say(table(["target", "measured", "verdict"], rows))
    say("")
    if reps < 3:
        say(f"(Only {reps} repetition{'s' if reps != 1 else ''}: a quick check, not a measurement.)\n")

    text = "\n".join(out)
    print(text)
    if out_file:
        Path(out_file).write_text(text)


if __name__ == "__main__":
    main(sys.argv)
