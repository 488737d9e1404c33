#!/usr/bin/env python3
"""povc short of resources: every scene of the corpora, and the reproducers of issue 22, under
each of these, one at a time:

  stack     a 256 KiB stack (ulimit -s): the tracer stops short of the stack's end
  threads   1,024 threads asked for under 100 MB of address space: as many as have room start
            (a scene over 1 MB may run out of memory: status 4, said so)
  filesize  a 1 KiB file-size limit (ulimit -f): status 3, "cannot write 'm.png': File too
            large", nothing left behind
  files     five file descriptors (ulimit -n)
  signal    SIGINT or SIGTERM a few milliseconds in, wherever povc is: status 128 + n, or a
            run that ended first
  stdin     the scene on the standard input ("-"): the same status as from the file, its
            diagnostics in the file's bounds

A run fails as in mutate.py (a crash, a status that cannot come of it, no end, a position
outside the file, something left behind), or if it ends other than its limit allows.

Under the sanitizers (their shadow memory fits no address-space limit, and they need file
descriptors of their own) the threads scenario has no limit, and the files scenario is left out.

Usage: resources.py POVC [--shard K/N] [--every N] FILE_OR_DIR...
"""
import argparse
import os
import random
import resource
import shutil
import signal
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mutate  # noqa: E402  (its checks of positions and of what is left behind)


def reproducers():
    """The scenes of issue 22 whose resources matter: name -> text. The nested spheres are 2,100
    (4,200 crossings, beyond the tracer's 1,024 nested rays), and rendered smaller: each ray
    tests most of them at each of its crossings."""
    head = b"camera { location <0,0,-3> look_at 0 }\nlight_source { <3,5,-6> color rgb 1 }\n"
    onion = b"global_settings { adc_bailout 0 }\ncamera { location <0,0,-100> look_at 0 }\n" + b"".join(
        b"sphere { 0, %g pigment { rgbf 1 } }\n" % (k * 0.04) for k in range(1, 2101))
    mirrors = (b"global_settings { max_trace_level 100000 adc_bailout 0 }\n" + head +
               b"plane { z, 1 pigment { rgb 0 } finish { reflection 1 } }\n"
               b"plane { z, -5 pigment { rgb 0 } finish { reflection 1 } }\n")
    return {
        "issue_ior.pov": head + b"sphere { 0, 1 pigment { color rgbf 1 } interior { ior 1e200 } }\n",
        "issue_mirrors.pov": mirrors,
        "issue_onion.pov": onion,
        "issue_camera.pov": b"camera { location <0,0,1e308> look_at 0 }\nsphere { 0, 1 }\n",
        "issue_long_name.pov": b"#declare X = " + b"a" * 10_000_000 + b";\n",
        "issue_parens.pov": b"#declare X = " + b"(" * 2000 + b"1" + b")" * 2000 + b";\n",
    }


def run(povc, args, work, limits, stdin=None, signal_after=None, timeout=60):
    """povc ARGS in `work`: (status, stderr); status None if it had to be killed."""
    def set_limits():
        os.setsid()
        for kind, value in limits:
            resource.setrlimit(kind, (value, value))
        resource.setrlimit(resource.RLIMIT_CORE, (0, 0))

    proc = subprocess.Popen([povc] + args, cwd=work, stdin=stdin if stdin is not None else subprocess.DEVNULL,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, preexec_fn=set_limits)
    if signal_after is not None:
        time.sleep(signal_after[0])
        if proc.poll() is None:
            proc.send_signal(signal_after[1])
    try:
        _, stderr = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.communicate()
        return None, b""
    return proc.returncode, stderr


def check(scenario, rc, stderr, text, work, sig=None):
    """What went wrong in one run of a scenario, or None."""
    if rc is None:
        return "no end within 60 s"
    allowed = {0, 1}
    if scenario == "filesize":
        allowed.add(3)
    if scenario == "files":
        allowed |= {3, 4}
    if scenario == "threads" and len(text) > 1 << 20:
        allowed.add(4)  # 100 MB is not enough for every large scene; it must be said so
    if sig is not None:
        allowed |= {-sig, 128 + sig}
    if rc not in allowed:
        return f"status {rc}, expected one of {sorted(allowed)}: {stderr[-300:]!r}"
    if rc == 4 and b"povc: error: out of memory" not in stderr:
        return f"status 4 without saying so: {stderr[-300:]!r}"
    if scenario == "filesize" and rc == 3 and b"cannot write 'm.png': File too large" not in stderr:
        return f"status 3 without the file and the cause: {stderr[-300:]!r}"
    where = mutate.check_positions(stderr, "<stdin>" if scenario == "stdin" else "m.pov", text)
    if where:
        return where
    left = sorted(set(os.listdir(work)) - {"m.pov", "m.png"})
    if left:
        return f"left behind: {left}"
    image = os.path.join(work, "m.png")
    if os.path.exists(image):
        # Only a whole image is ever there: a signal may come after it was renamed into place.
        if rc != 0 and (sig is None or rc not in (-sig, 128 + sig)):
            return f"status {rc} with an image written"
        with open(image, "rb") as f:
            data = f.read()
        if not (data.startswith(b"\x89PNG\r\n\x1a\n") and data.endswith(b"IEND\xaeB`\x82")):
            return "an image that is not a whole PNG"
    elif rc == 0:
        return "status 0 without an image"
    return None


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("povc")
    ap.add_argument("corpus", nargs="+")
    ap.add_argument("--shard", default="1/1")
    ap.add_argument("--every", type=int, default=1, help="only every N-th scene (for slow builds)")
    a = ap.parse_args()
    povc = os.path.abspath(a.povc)
    k, n = (int(v) for v in a.shard.split("/"))
    scenes = [(os.path.basename(f), open(f, "rb").read()) for f in mutate.corpus_files(a.corpus)]
    scenes += sorted(reproducers().items())
    scenes = [s for i, s in enumerate(scenes) if i % n == k - 1][::a.every]
    asan = mutate.asan_build(povc)
    scenarios = {
        "stack": [(resource.RLIMIT_STACK, 256 << 10)],
        "threads": [] if asan else [(resource.RLIMIT_AS, 100 << 20)],
        "filesize": [(resource.RLIMIT_FSIZE, 1 << 10)],
        "files": [(resource.RLIMIT_NOFILE, 5)],
        "signal": [],
        "stdin": [],
    }
    if asan:
        # The sanitizers need descriptors of their own (UBSan checks that memory is readable
        # through a pipe, and without one takes every object for a bad one).
        del scenarios["files"]
    rng = random.Random(22)
    work = tempfile.mkdtemp(prefix="povc_resources_")
    failures = runs = 0
    start = time.monotonic()
    try:
        for name, text in scenes:
            size = ["-W", "6", "-H", "4"] if name == "issue_onion.pov" else ["-W", "40", "-H", "30"]
            for scenario, limits in scenarios.items():
                args = ["--render", "-" if scenario == "stdin" else "m.pov", "-o", "m.png"] + size
                if scenario == "threads":
                    args += ["--threads", "1024"]
                for entry in os.listdir(work):
                    os.remove(os.path.join(work, entry))
                with open(os.path.join(work, "m.pov"), "wb") as f:
                    f.write(text)
                sig = rng.choice([signal.SIGINT, signal.SIGTERM])
                when = (rng.uniform(0, 0.03), sig) if scenario == "signal" else None
                if scenario == "stdin":
                    with open(os.path.join(work, "m.pov"), "rb") as scene:
                        rc, stderr = run(povc, args, work, limits, stdin=scene)
                else:
                    rc, stderr = run(povc, args, work, limits, signal_after=when)
                runs += 1
                problem = check(scenario, rc, stderr, text, work, sig if scenario == "signal" else None)
                if problem:
                    failures += 1
                    print(f"FAIL {name} under '{scenario}': {problem}", flush=True)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    print(f"resources.py: {runs} runs of {len(scenes)} scenes (shard {k}/{n}) in "
          f"{time.monotonic() - start:.1f} s: {failures} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
