#!/usr/bin/env python3
"""The mutation harness: povc against scenes a hostile user might write.

Each scene of the corpora is mutated, deterministically (the seed and the file's name decide
every mutant), by byte flips, cuts, copies, truncation, tokens of the language dropped in,
numbers replaced by the edges of what a double holds, lines spliced from other scenes and runs
repeated. Each mutant goes through povc, under resource limits (address space, file size, CPU
time, a wall-clock timeout), as `--render` at 12x9 in either rule set, or as `--dump-ast
--json`. A run fails when povc

  - dies of a signal, or exits with a status other than 0 or 1 (2, 3 and 4 cannot come of a
    scene file here: the command line is fixed, and the limits leave room);
  - does not end within its timeout: it is then sent SIGINT, which povc must answer within
    seconds with status 130 (a render stopped so is fine only if povc warned that the ray tree
    grows without bound: the one way a small image takes that long);
  - reports a diagnostic at a line or column outside the file;
  - leaves anything behind but its image (a temporary file), or renders without one.

Usage: mutate.py POVC [--mutants N] [--seed S] [--shard K/N] [--out DIR] FILE_OR_DIR...
Every failing mutant is kept in DIR (default: a temporary folder) with what went wrong; the
exit status is 1 if any run failed. HOSTILE_MUTANTS and HOSTILE_SEED override --mutants and
--seed, for a longer or a different run than CI's. Python 3 standard library only.
"""
import argparse
import hashlib
import os
import random
import re
import resource
import shutil
import signal
import subprocess
import sys
import tempfile
import time

# Values at the edges of a double, and values that make others overflow or vanish.
EDGE_NUMBERS = [
    "0", "-0", "1", "-1", "1e308", "-1e308", "1.7976931348623157e308", "1e-308", "4.9e-324",
    "1e154", "1.35e154", "1e200", "-1e200", "1e17", "1e-17", "1e38", "3.5e38", "1e999", "0.0000001",
    "2147483647", "-2147483648", "4294967296", "1e308*10", "(1e308*10-1e308*10)", "1/0", "0/0",
    "-1e308*1e308", "100000", "256", "257", "1000000000",
]
# Fragments a user might put in, or that reach the tracer's extremes.
FRAGMENTS = [
    "global_settings { max_trace_level 100000 }", "global_settings { max_trace_level 256 adc_bailout 0 }",
    "global_settings { adc_bailout -1 }", "global_settings { adc_bailout 1e308 }",
    "interior { ior 1e200 }", "interior { ior 1e-300 }", "interior { ior 0 }", "finish { reflection 1e308 }",
    "finish { reflection -1 }", "finish { phong 1e308 phong_size 1e308 }", "finish { roughness 0 }",
    "finish { brilliance -1e308 }", "pigment { rgbf <1, 1, 1, 1e308> }", "pigment { rgbft <1,1,1,1,1> }",
    "scale 0", "scale 1e-300", "scale 1e300", "scale <1, 0, 1>", "rotate <1e308, 0, 0>",
    "translate <1e308, -1e308, 0>", "matrix <0,0,0, 0,0,0, 0,0,0, 0,0,0>",
    "matrix <1e308,0,0, 0,1e308,0, 0,0,1e308, 0,0,0>", "camera { location <0, 0, 1e308> look_at 0 }",
    "camera { location 0 look_at 0 }", "camera { up 0 right 0 }", "camera { angle 180 }",
    "light_source { <1e308, 1e308, 1e308> color rgb 1e308 }", "sphere { 0, 1e308 }", "sphere { <1e308,0,0>, 1 }",
    "box { -1e308, 1e308 }", "cylinder { 0, 0, 1 }", "cone { 0, 1e308, y, -1e308 }",
    "plane { 0, 0 }", "quadric { <0,0,0>, <0,0,0>, <0,0,0>, 0 }", "triangle { 0, 0, 0 }",
    "smooth_triangle { 0, 0, x, x, y, 0 }", "#declare A = A;", "#declare = ;", "#local X = 1e308 * 1e308;",
    "{" * 300, "}" * 300, "(" * 300, "<" * 300, "/*", "*/", "//", "\"", "\x00", "\xef\xbb\xbf", "\r", "\t",
]


def harvest_words(texts):
    """The corpora's own words and punctuation: the language's keywords among them."""
    words = set()
    for t in texts:
        words.update(re.findall(rb"#?[A-Za-z_][A-Za-z_0-9]*|[{}<>(),;=+\-*/.]", t))
    return sorted(words)


class Mutator:
    def __init__(self, texts, words):
        self.texts = texts
        self.words = words

    def mutate(self, text, rng):
        """1 to 4 mutations. Half the mutants get only values changed and fragments put in
        blocks, so that they mostly still read and their values reach the tracer (a flipped
        byte elsewhere would stop them at the parser); the others get any mutation."""
        data = bytearray(text)
        values_only = rng.random() < 0.5
        for _ in range(rng.randint(1, 4)):
            if values_only:
                op = rng.choice([10, 10, 0, 1])
            else:
                op = rng.choices(range(11), weights=[15, 15, 15, 10, 10, 10, 5, 5, 5, 5, 5])[0]
            n = len(data)
            at = rng.randrange(n + 1)
            if op == 10:  # a setting's value (ior 1.5, max_trace_level 5) at the edge of a double
                settings = outside_comments([m.span(2) for m in SETTING.finditer(bytes(data))], data)
                if settings:
                    a, b = rng.choice(settings)
                    data[a:b] = rng.choice(EDGE_NUMBERS).encode()
            elif op == 0:  # numbers at the edges of a double, in place of one to three of them
                numbers = outside_comments([m.span() for m in NUMBER.finditer(bytes(data))], data)
                for a, b in sorted(rng.sample(numbers, min(len(numbers), rng.randint(1, 3))), reverse=True):
                    data[a:b] = rng.choice(EDGE_NUMBERS).encode()
            elif op == 1:  # a fragment that reaches an extreme, just inside or after a block
                braces = [m.end() for m in re.finditer(rb"[{}]", bytes(data))]
                where = rng.choice(braces) if braces else at
                data[where:where] = b" " + rng.choice(FRAGMENTS).encode("latin-1") + b" "
            elif op == 2 and n:  # flip a byte
                data[rng.randrange(n)] = rng.randrange(256)
            elif op == 3 and n:  # cut a span
                del data[at:at + rng.randint(1, 40)]
            elif op == 4 and n:  # copy a span elsewhere
                start = rng.randrange(n)
                data[at:at] = data[start:start + rng.randint(1, 200)]
            elif op == 5:  # a word of the language
                data[at:at] = b" " + rng.choice(self.words) + b" "
            elif op == 6:  # a line of another scene
                data[at:at] = rng.choice(rng.choice(self.texts).split(b"\n")) + b"\n"
            elif op == 7 and n:  # cut short
                del data[rng.randrange(n):]
            elif op == 8 and n:  # a statement's worth, many times over
                start = rng.randrange(n)
                data[at:at] = data[start:start + rng.randint(1, 60)] * rng.randint(2, 200)
            elif op == 9:  # a fragment anywhere
                data[at:at] = b" " + rng.choice(FRAGMENTS).encode("latin-1") + b" "
        return bytes(data[:1 << 16])


def outside_comments(spans, data):
    """The spans that lie in no comment (where a changed value would change nothing)."""
    comments = [m.span() for m in COMMENT.finditer(bytes(data))]
    return [s for s in spans if not any(a <= s[0] < b for a, b in comments)]


COMMENT = re.compile(rb"//[^\n]*|/\*.*?\*/", re.S)
NUMBER = re.compile(rb"(?<![A-Za-z_0-9.])\d+(\.\d*)?([eE][-+]?\d+)?")
SETTING = re.compile(rb"\b([a-z_]+)\s+(-?\d+(\.\d*)?([eE][-+]?\d+)?)")


def asan_build(povc):
    """Whether povc runs under AddressSanitizer (whose shadow memory no address-space limit fits)."""
    try:
        out = subprocess.run(["ldd", povc], capture_output=True, text=True, timeout=30).stdout
    except (OSError, subprocess.SubprocessError):
        return False
    return "libasan" in out


LOCATED = re.compile(rb"^(.*?):(\d+):(\d+): (error|warning|note): ", re.M)


def check_positions(stderr, scene_name, text):
    """The first diagnostic of `stderr` placed outside `text`, as a message; None if none is."""
    lines = text.split(b"\n")
    for m in LOCATED.finditer(stderr):
        if m.group(1) != scene_name.encode():
            continue
        line, col = int(m.group(2)), int(m.group(3))
        if not 1 <= line <= len(lines):
            return f"a diagnostic at line {line} of a file of {len(lines)} lines"
        if not 1 <= col <= len(lines[line - 1]) + 1:
            return f"a diagnostic at {line}:{col}, where line {line} has {len(lines[line - 1])} bytes"
    return None


def run_one(povc, mode, text, work, limits, timeout, grace):
    """Runs povc on one mutant in the empty folder `work`; returns what went wrong (or None) and
    whether the run had to be stopped."""
    scene = os.path.join(work, "m.pov")
    with open(scene, "wb") as f:
        f.write(text)
    if mode == "ast":
        args = [povc, "--dump-ast", "--json", "m.pov"]
    else:
        args = [povc, "--render", "m.pov", "-W", "12", "-H", "9", "-o", "m.png", "--compat", mode]

    def set_limits():
        os.setsid()  # a process group of its own: a timeout signals povc, not the harness
        for kind, value in limits:
            resource.setrlimit(kind, (value, value))
        resource.setrlimit(resource.RLIMIT_CORE, (0, 0))

    proc = subprocess.Popen(args, cwd=work, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                            preexec_fn=set_limits)
    interrupted = False
    try:
        _, stderr = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        interrupted = True
        proc.send_signal(signal.SIGINT)
        try:
            _, stderr = proc.communicate(timeout=grace)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)  # and whatever it started, which may hold stderr
            proc.communicate()
            return f"no end {timeout:g} s after it started, nor {grace:g} s after SIGINT", True
    rc = proc.returncode
    problem = judge(rc, stderr, interrupted, mode, text, work, timeout)
    return problem, interrupted


def judge(rc, stderr, interrupted, mode, text, work, timeout):
    """What went wrong in a run that ended with status rc, or None."""
    if interrupted:
        if rc != -signal.SIGINT and rc != 130:
            return f"status {rc} after SIGINT (a run over {timeout} s), expected 130"
        if b"the ray tree is growing without bound" not in stderr:
            return f"over {timeout} s without the ray tree's growth warning: {stderr[-300:]!r}"
    elif rc < 0:
        return f"killed by signal {-rc} ({signal.Signals(-rc).name}): {stderr[-300:]!r}"
    elif rc not in (0, 1):
        return f"exit status {rc}: {stderr[-300:]!r}"
    where = check_positions(stderr, "m.pov", text)
    if where:
        return where
    left = sorted(set(os.listdir(work)) - {"m.pov", "m.png"})
    if left:
        return f"left behind: {left}"
    if mode != "ast" and rc == 0 and not interrupted:
        image = os.path.join(work, "m.png")
        if not os.path.exists(image):
            return "status 0 without an image"
        with open(image, "rb") as f:
            if f.read(8) != b"\x89PNG\r\n\x1a\n":
                return "status 0 without a PNG image"
    if mode != "ast" and (rc != 0 or interrupted) and os.path.exists(os.path.join(work, "m.png")):
        return f"status {rc} with an image written"
    return None


def corpus_files(paths):
    files = []
    for p in paths:
        if os.path.isdir(p):
            files += [os.path.join(p, n) for n in os.listdir(p) if n.endswith(".pov")]
        elif p.endswith(".pov"):
            files.append(p)
    return sorted(files)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("povc")
    ap.add_argument("corpus", nargs="+", help="scene files, or folders of them")
    ap.add_argument("--mutants", type=int, default=10, help="mutants of each scene")
    ap.add_argument("--seed", type=int, default=22)
    ap.add_argument("--shard", default="1/1", help="K/N: the K-th of N equal parts of the scenes")
    ap.add_argument("--out", help="where failing mutants are kept")
    ap.add_argument("--timeout", type=float, default=8, help="seconds a run may take")
    ap.add_argument("--grace", type=float, default=10, help="seconds a run may take to end after SIGINT")
    a = ap.parse_args()
    a.povc = os.path.abspath(a.povc)
    mutants = int(os.environ.get("HOSTILE_MUTANTS", a.mutants))
    seed = int(os.environ.get("HOSTILE_SEED", a.seed))
    k, n = (int(v) for v in a.shard.split("/"))

    files = corpus_files(a.corpus)
    if not files:
        print("mutate.py: no scenes found", file=sys.stderr)
        return 2
    texts = [open(f, "rb").read() for f in files]
    mutator = Mutator(texts, harvest_words(texts))
    mine = [(f, t) for i, (f, t) in enumerate(zip(files, texts)) if i % n == k - 1]

    # 2 GB of address space, 64 MB of output, 60 s of CPU: room for any scene of 64 KB here.
    limits = [(resource.RLIMIT_FSIZE, 64 << 20), (resource.RLIMIT_CPU, 60)]
    if not asan_build(a.povc):
        limits.append((resource.RLIMIT_AS, 2 << 30))
    out = a.out or tempfile.mkdtemp(prefix="povc_hostile_failures_")
    os.makedirs(out, exist_ok=True)
    work = tempfile.mkdtemp(prefix="povc_hostile_")
    failures = 0
    runs = 0
    stopped = 0
    start = time.monotonic()
    modes = ["assignment", "povray37", "ast"]
    try:
        for path, text in mine:
            name = os.path.basename(path)
            for i in range(mutants):
                digest = hashlib.sha256(f"{seed}:{name}:{i}".encode()).digest()
                rng = random.Random(int.from_bytes(digest[:8], "little"))
                mutant = mutator.mutate(text, rng)
                mode = modes[i % len(modes)]
                for entry in os.listdir(work):
                    os.remove(os.path.join(work, entry))
                problem, was_stopped = run_one(a.povc, mode, mutant, work, limits, a.timeout, a.grace)
                runs += 1
                stopped += was_stopped
                if problem is None:
                    continue
                failures += 1
                kept = os.path.join(out, f"{os.path.splitext(name)[0]}_{seed}_{i}.pov")
                shutil.copyfile(os.path.join(work, "m.pov"), kept)
                with open(kept + ".txt", "w") as f:
                    f.write(f"mode {mode}: {problem}\n")
                print(f"FAIL {kept} ({mode}): {problem}", flush=True)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    seconds = time.monotonic() - start
    print(f"mutate.py: {runs} runs of {len(mine)} scenes (shard {k}/{n}, seed {seed}) in {seconds:.1f} s: "
          f"{failures} failed, {stopped} stopped by SIGINT at {a.timeout:g} s"
          + (f"; failing mutants in {out}" if failures else ""))
    if not failures and not a.out:
        shutil.rmtree(out, ignore_errors=True)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
