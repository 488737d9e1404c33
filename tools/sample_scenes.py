#!/usr/bin/env python3
"""The sample-scene yardstick: runs povc over POV-Ray's sample scenes and records how far each
gets (rejected, and at which missing feature or error; rendered, and how close to POV-Ray's own
picture). Run it through tools/sample-scenes.sh; bench/README.md describes it.
Python 3 standard library only."""
import argparse
import concurrent.futures
import fnmatch
import hashlib
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

# Outcomes, from the best to the worst; the summary counts them in this order.
OUTCOMES = ["match", "close", "differs", "no reference", "error", "missing feature", "hang", "crash"]

# The conformance bounds (tests/conformance/run-test.sh): a "match".
MATCH_TOLERANCE = 2          # levels (of 255) a channel may be off before its pixel is bad
MATCH_BAD_FRACTION = 0.005
MATCH_MEAN = 0.1             # levels
# "close": not a match, but at most 5 % of the pixels bad and a mean difference of at most 1
# level: the same picture with small local differences (an edge, a highlight, a noisy texture).
CLOSE_BAD_FRACTION = 0.05
CLOSE_MEAN = 1.0

# The summary's lists of the commonest details: (outcome, how many, their name). An error's
# message often names a feature too, in other words ("unknown keyword 'radiosity'").
TOP_LISTS = [("missing feature", 25, "missing features"), ("error", 10, "errors")]

TSV_COLUMNS = ["scene", "outcome", "detail", "where", "check_s", "render_s", "povray_s",
               "povray_cached", "bad_percent", "mean_diff", "max_diff"]


@dataclass
class SceneOptions:
    povc: list = field(default_factory=list)
    povray: list = field(default_factory=list)


def scene_options(scene):
    """Extra command-line options for one scene, for both renderers. None yet: every scene is
    rendered at frame 0 (clock 0) without its .ini. A scene's .ini or header options go here;
    POV-Ray's options are part of its cache key, so a change re-renders the reference."""
    return SceneOptions()


@dataclass
class Result:
    scene: str                   # relative to the examples folder
    outcome: str = ""
    detail: str = ""             # the missing feature, or the error message
    where: str = ""              # FILE:LINE of povc's first error
    check_s: float = None
    render_s: float = None
    povray_s: float = None
    povray_cached: bool = False
    bad_percent: float = None
    mean_diff: float = None
    max_diff: float = None


@dataclass
class Run:
    status: int                  # exit status; negative: killed by that signal; None: timed out
    seconds: float
    stderr: str


class Stopped(Exception):
    """The script was interrupted: no scene is to be started or classified any more."""


class Processes:
    """The child processes running now, so that an interrupted script ends them (they run in
    sessions of their own, which a terminal's Ctrl-C does not reach)."""

    def __init__(self):
        self.lock = threading.Lock()
        self.running = set()
        self.stopping = False

    def run(self, cmd, cwd, limit):
        start = time.monotonic()
        with self.lock:
            if self.stopping:
                raise Stopped
            proc = subprocess.Popen(cmd, cwd=cwd, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                                    stderr=subprocess.PIPE, start_new_session=True)
            self.running.add(proc)
        try:
            try:
                _, err = proc.communicate(timeout=limit)
                status = proc.returncode
            except subprocess.TimeoutExpired:
                os.killpg(proc.pid, signal.SIGKILL)
                _, err = proc.communicate()
                status = None
        finally:
            with self.lock:
                self.running.discard(proc)
        if self.stopping:
            raise Stopped
        return Run(status, time.monotonic() - start, err.decode("utf-8", "replace"))

    def stop(self):
        with self.lock:
            self.stopping = True
            for proc in self.running:
                try:
                    os.killpg(proc.pid, signal.SIGKILL)
                except ProcessLookupError:
                    pass


PROCESSES = Processes()

ERROR_LINE = re.compile(r"^(?P<file>.+?):(?P<line>\d+):(?P<col>\d+): error: (?P<message>.*)$")
SYSTEM_ERROR_LINE = re.compile(r"^povc: error: (?P<message>.*)$")
NOT_SUPPORTED = re.compile(r"^(?P<subject>.+?) (?:is|are) not (?:yet )?supported\b")
# A declared value used where its missing feature matters ('Object' cannot be used: it needs ...).
NEEDS_UNSUPPORTED = re.compile(r"\bit needs (?P<subject>.+?), which povc does not support yet")


def first_error(stderr):
    """(where, message) of the first error diagnostic povc printed, where being FILE:LINE."""
    for line in stderr.splitlines():
        if m := ERROR_LINE.match(line):
            return f"{Path(m['file']).name}:{m['line']}", m["message"]
        if m := SYSTEM_ERROR_LINE.match(line):
            return "", m["message"]
    last = stderr.strip().splitlines()
    return "", f"no error message ({last[-1]})" if last else "no error message"


def missing_feature(message):
    """The feature that a 'X is not supported' message names ('torus', "pattern 'bozo'"), or
    None when the message is another error."""
    m = NOT_SUPPORTED.match(message) or NEEDS_UNSUPPORTED.search(message)
    if not m:
        return None
    subject = m["subject"]
    quoted = re.fullmatch(r"'([^' ]+)'", subject)
    return quoted[1] if quoted else subject


def signal_name(number):
    try:
        return signal.Signals(number).name
    except ValueError:
        return f"signal {number}"


def classify_povc(result, run, stage, limit):
    """Fills result's outcome from a failed povc run; False when the run succeeded."""
    if run.status is None:
        result.outcome, result.detail = "hang", f"{stage}: no result after {limit:g} s"
    elif run.status < 0 or run.status > 3:
        where, message = first_error(run.stderr)
        how = f"killed by {signal_name(-run.status)}" if run.status < 0 else f"exit status {run.status}"
        result.outcome, result.where = "crash", where
        result.detail = f"{stage}: {how}" + (f": {message}" if run.status > 0 else "")
    elif run.status != 0:
        result.where, message = first_error(run.stderr)
        feature = missing_feature(message)
        result.outcome = "missing feature" if feature else "error"
        result.detail = feature or message
        if stage != "check":
            result.detail = f"{stage}: {result.detail}"
    else:
        return False
    return True


def povray_reason(stderr):
    """The lines of POV-Ray's messages that say why it stopped ('Parse Error: ...')."""
    lines = stderr.replace("\r", "\n").splitlines()
    start = next((i for i, l in enumerate(lines)
                  if re.search(r"\berror\b", l, re.I) and not l.startswith("Possible")), None)
    if start is None:
        return "no image and no error message"
    picked = []
    for line in lines[start:start + 4]:
        if picked and re.match(r"(Fatal error|Render failed)", line):
            break
        picked.append(line.strip())
    return " ".join(picked)


def sha256_file(path):
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


class Yardstick:
    def __init__(self, args):
        self.args = args
        self.library = Path(args.include)
        self.library_option = library_option(args.povc, args.include)
        self.cache = Path(args.cache)
        self.work = Path(tempfile.mkdtemp(prefix="povc-samples."))

    def povray_command(self, scene, out, extra):
        a = self.args
        return ([a.povray, f"+I{scene}", f"+O{out}", f"+W{a.width}", f"+H{a.height}", "-D", "-A", "-GA",
                 "File_Gamma=1.0", "+WT1", f"+L{scene.parent}", f"+L{self.library}", "Output_File_Type=N"]
                + extra)

    def reference(self, scene, rel, result, extra):
        """POV-Ray's picture of the scene, from the cache or rendered now (and cached): its path,
        or None with the reason in result.detail."""
        a = self.args
        key_command = self.povray_command(scene, "<out>", extra)
        key = hashlib.sha256(json.dumps({
            "scene": rel, "sha256": sha256_file(scene), "command": key_command,
            "size": [a.width, a.height]}).encode()).hexdigest()
        png, meta_path = self.cache / f"{key}.png", self.cache / f"{key}.json"
        meta = json.loads(meta_path.read_text()) if meta_path.exists() else None
        # A cached time-out counts only for a time limit no longer than the one it ran with.
        if meta and (meta["status"] != "timeout" or meta["limit"] >= a.povray_timeout) and (
                meta["status"] != "ok" or png.exists()):
            result.povray_s, result.povray_cached = meta["seconds"], True
            if meta["status"] == "ok":
                return png
            result.detail = meta["reason"]
            return None

        scratch = Path(tempfile.mkdtemp(dir=self.work))
        out = scratch / "ref.png"
        run = PROCESSES.run(self.povray_command(scene, out, extra), scratch, a.povray_timeout)
        result.povray_s = run.seconds
        meta = {"scene": rel, "command": key_command, "size": [a.width, a.height],
                "seconds": run.seconds, "limit": a.povray_timeout}
        if run.status is None:
            meta["status"], meta["reason"] = "timeout", f"POV-Ray: no image after {a.povray_timeout:g} s"
        elif run.status == 0 and out.exists() and out.stat().st_size > 0:
            meta["status"] = "ok"
        else:
            # With -GA POV-Ray prints no messages: run it again with them to learn why it failed.
            again = PROCESSES.run([c for c in self.povray_command(scene, out, extra) if c != "-GA"],
                                  scratch, a.povray_timeout)
            how = f"killed by {signal_name(-run.status)}" if run.status < 0 else f"exit status {run.status}"
            meta["status"] = "failed"
            meta["reason"] = f"POV-Ray ({how}): {povray_reason(again.stderr)}"
        self.cache.mkdir(parents=True, exist_ok=True)
        if meta["status"] == "ok":
            shutil.copyfile(out, png.with_suffix(".tmp.png"))
            os.replace(png.with_suffix(".tmp.png"), png)
        tmp = meta_path.with_suffix(".tmp")
        tmp.write_text(json.dumps(meta, indent=1) + "\n")
        os.replace(tmp, meta_path)
        shutil.rmtree(scratch, ignore_errors=True)
        if meta["status"] == "ok":
            return png
        result.detail = meta["reason"]
        return None

    def compare(self, image, ref, result, diff):
        a = self.args
        cmd = [a.imgcompare, str(image), str(ref), "--max-bad-fraction", str(MATCH_BAD_FRACTION),
               "--max-mean", str(MATCH_MEAN), "--tolerance", str(MATCH_TOLERANCE)]
        if diff:
            cmd += ["--diff", str(diff)]
        proc = subprocess.run(cmd, capture_output=True, text=True)
        m = re.search(r"bad pixels [0-9.]+% \((\d+) of (\d+)\), mean abs diff ([0-9.]+) levels, max ([0-9.]+)",
                      proc.stdout)
        if proc.returncode == 2 or (not m and "size mismatch" not in proc.stdout):
            result.outcome = "error"
            result.detail = f"imgcompare: {(proc.stderr or proc.stdout).strip()}"
            return
        if not m:
            result.outcome, result.detail = "differs", proc.stdout.strip()
            return
        bad, total = int(m[1]), int(m[2])
        result.bad_percent = 100.0 * bad / total
        result.mean_diff, result.max_diff = float(m[3]), float(m[4])
        if proc.returncode == 0:
            result.outcome = "match"
        elif bad / total <= CLOSE_BAD_FRACTION and result.mean_diff <= CLOSE_MEAN:
            result.outcome = "close"
        else:
            result.outcome = "differs"

    def scene(self, scene, rel):
        a = self.args
        result = Result(rel)
        opts = scene_options(scene)
        povc = [a.povc] + self.library_option + ["--compat", "povray37", "-t", "1"] + opts.povc
        # Scenes include files beside them: povc runs in the scene's folder. The output image,
        # and so what a scene's #fopen writes, goes to a scratch folder.
        scratch = Path(tempfile.mkdtemp(dir=self.work))
        try:
            check = PROCESSES.run(povc + ["--check", scene.name, "-o", str(scratch / "povc.png")], scene.parent,
                                  a.check_timeout)
            result.check_s = check.seconds
            if classify_povc(result, check, "check", a.check_timeout):
                return result

            image = scratch / "povc.png"
            render = PROCESSES.run(povc + ["--render", scene.name, "-o", str(image), "-W", str(a.width),
                                           "-H", str(a.height)], scene.parent, a.render_timeout)
            result.render_s = render.seconds
            if classify_povc(result, render, "render", a.render_timeout):
                return result
            if not image.exists():
                result.outcome, result.detail = "error", "render: povc wrote no image"
                return result
            ref = self.reference(scene, rel, result, opts.povray)
            if ref is None:
                result.outcome = "no reference"
                return result
            keep = Path(a.images) / Path(rel).with_suffix("") if a.images else None
            if keep:
                keep.parent.mkdir(parents=True, exist_ok=True)
                shutil.copyfile(image, f"{keep}.povc.png")
                shutil.copyfile(ref, f"{keep}.povray.png")
            self.compare(image, ref, result, f"{keep}.diff.png" if keep else None)
            return result
        finally:
            shutil.rmtree(scratch, ignore_errors=True)


def library_option(povc, include):
    """--library-path INCLUDE when this povc has that option (it reads #include files from there)."""
    try:
        help_text = subprocess.run([povc, "--help"], capture_output=True, text=True, timeout=30).stdout
    except (OSError, subprocess.TimeoutExpired) as e:
        sys.exit(f"sample-scenes: cannot run {povc} --help: {e}")
    return ["--library-path", include] if "--library-path" in help_text else []


def find_scenes(examples, filters):
    scenes = []
    for dirpath, dirnames, filenames in os.walk(examples, followlinks=True):
        dirnames.sort()
        for name in filenames:
            if name.endswith(".pov"):
                path = Path(dirpath) / name
                rel = path.relative_to(examples).as_posix()
                if not filters or any(fnmatch.fnmatchcase(rel, f) if re.search(r"[*?[]", f) else f in rel
                                      for f in filters):
                    scenes.append((path, rel))
    return sorted(scenes, key=lambda s: s[1])


def seconds(v):
    return "" if v is None else f"{v:.2f}"


def number(v, digits=3):
    return "" if v is None else f"{v:.{digits}f}"


def write_tsv(path, results):
    lines = ["\t".join(TSV_COLUMNS)]
    for r in results:
        row = {"scene": r.scene, "outcome": r.outcome, "detail": r.detail, "where": r.where,
               "check_s": seconds(r.check_s), "render_s": seconds(r.render_s), "povray_s": seconds(r.povray_s),
               "povray_cached": "yes" if r.povray_cached else "", "bad_percent": number(r.bad_percent, 2),
               "mean_diff": number(r.mean_diff), "max_diff": number(r.max_diff, 2)}
        lines.append("\t".join(re.sub(r"\s+", " ", row[c]) for c in TSV_COLUMNS))
    path.write_text("\n".join(lines) + "\n")


def read_tsv(path):
    lines = Path(path).read_text().splitlines()
    head = lines[0].split("\t")
    return {row["scene"]: row for row in (dict(zip(head, l.split("\t"))) for l in lines[1:] if l)}


def counts(outcomes):
    return {o: sum(1 for x in outcomes if x == o) for o in OUTCOMES}


def top_details(results, outcome, n):
    """The n commonest details (missing features, error messages) of an outcome, each with its
    scenes, the commonest first."""
    tally = {}
    for r in results:
        if r.outcome == outcome:
            tally.setdefault(r.detail, []).append(r.scene)
    return sorted(tally.items(), key=lambda kv: (-len(kv[1]), kv[0]))[:n]


def short(text, limit=90):
    return text if len(text) <= limit else text[:limit - 1] + "…"


def cell(text):
    """Text as a Markdown table cell: in a code span, so that names with _ or * stay as written."""
    return f"`{text.replace('`', chr(39)).replace('|', chr(92) + '|')}`" if text else ""


def summary_lines(results, header):
    c = counts([r.outcome for r in results])
    lines = header + ["", "outcomes: " + ", ".join(f"{o} {c[o]}" for o in OUTCOMES)]
    for outcome, n, what in TOP_LISTS:
        if top := top_details(results, outcome, n):
            lines += ["", f"top {len(top)} {what} (scenes that stop at each):"]
            lines += [f"  {len(scenes):4d}  {short(detail, 100)}" for detail, scenes in top]
    return lines


def write_markdown(path, results, header):
    c = counts([r.outcome for r in results])
    out = ["# povc on POV-Ray's sample scenes", "",
           "Made by `tools/sample-scenes.sh` (see bench/README.md). " + " ".join(header), "",
           "| outcome | scenes |", "|---|---:|"]
    out += [f"| {o} | {c[o]} |" for o in OUTCOMES]
    out += [f"| total | {len(results)} |", ""]
    for outcome, n, what in TOP_LISTS:
        if top := top_details(results, outcome, n):
            out += [f"## The top {len(top)} {what}", "",
                    "Each scene counts once, at the first one it stops at.", "",
                    f"| {outcome} | scenes | for example |", "|---|---:|---|"]
            out += [f"| {cell(short(detail))} | {len(scenes)} | {', '.join(scenes[:3])} |" for detail, scenes in top]
            out.append("")
    out += ["## Every scene", "",
            "Times are wall seconds; *POV-Ray* is the reference render's own time, also when it came from "
            "the cache. *bad %* is the share of pixels off by more than "
            f"{MATCH_TOLERANCE} levels in a channel, *mean* and *max* the mean and largest difference in "
            f"levels of 255. A *match* is within the conformance bounds (at most {100 * MATCH_BAD_FRACTION:g} % "
            f"bad, mean at most {MATCH_MEAN:g}); *close* is at most {100 * CLOSE_BAD_FRACTION:g} % bad with a mean "
            f"of at most {CLOSE_MEAN:g}.", "",
            "| scene | outcome | missing feature or error | where | check s | render s | POV-Ray s | bad % "
            "| mean | max |",
            "|---|---|---|---|---:|---:|---:|---:|---:|---:|"]
    for r in results:
        out.append(f"| {r.scene} | {r.outcome} | {cell(short(r.detail))} | {r.where} | {seconds(r.check_s)} "
                   f"| {seconds(r.render_s)} | {seconds(r.povray_s)} | {number(r.bad_percent, 2)} "
                   f"| {number(r.mean_diff)} | {number(r.max_diff, 2)} |")
    path.write_text("\n".join(out) + "\n")


def compare_lines(old_path, results, filtered):
    """What changed against an earlier run's TSV: the outcome counts, and each scene whose outcome
    or detail changed (scenes only in one run too, unless a filter picked this run's scenes)."""
    old = read_tsv(old_path)
    new = {r.scene: r for r in results}
    shared = [s for s in sorted(new) if s in old]
    before = counts([old[s]["outcome"] for s in shared])
    after = counts([new[s].outcome for s in shared])
    lines = [f"against {old_path} ({len(shared)} scenes in both):",
             "  " + ", ".join(f"{o} {before[o]} -> {after[o]}" for o in OUTCOMES if before[o] or after[o])]

    def state(outcome, detail):
        return f"{outcome} ({short(detail, 60)})" if detail else outcome

    changed = [f"  {s}: {state(old[s]['outcome'], old[s]['detail'])} -> {state(new[s].outcome, new[s].detail)}"
               for s in shared if (old[s]["outcome"], old[s]["detail"]) != (new[s].outcome, new[s].detail)]
    lines += changed or ["  no scene changed its outcome or message"]
    if not filtered:
        lines += [f"  new: {s}: {state(new[s].outcome, new[s].detail)}" for s in sorted(new) if s not in old]
        lines += [f"  gone: {s}" for s in sorted(old) if s not in new]
    return lines


def describe_povc(povc):
    """povc's commit, when the binary lies in a git checkout (as build/tools/povc does)."""
    try:
        rev = subprocess.run(["git", "-C", str(Path(povc).resolve().parent), "describe", "--always", "--dirty"],
                             capture_output=True, text=True, timeout=30)
    except (OSError, subprocess.TimeoutExpired):
        return ""
    return f" (checkout at {rev.stdout.strip()})" if rev.returncode == 0 else ""


def povray_version(povray):
    try:
        text = subprocess.run([povray, "--version"], capture_output=True, text=True, timeout=30)
    except (OSError, subprocess.TimeoutExpired) as e:
        sys.exit(f"sample-scenes: cannot run {povray}: {e}")
    first = (text.stdout + text.stderr).strip().splitlines()
    return first[0] if first else povray


def parse_args(argv):
    p = argparse.ArgumentParser(
        prog="sample-scenes.sh",
        description="Runs povc over POV-Ray's sample scenes: --check each, render those it reads and "
                    "compare them with POV-Ray's render; writes a Markdown table and a TSV.")
    p.add_argument("filters", nargs="*", metavar="FILTER",
                   help="run only scenes whose path (relative to the examples) contains FILTER, or matches "
                        "it as a glob when it has * ? or [")
    p.add_argument("--examples", metavar="DIR", default="/usr/share/povray-3.7/scenes",
                   help="the sample scenes, every .pov below it (default: %(default)s)")
    p.add_argument("--include", metavar="DIR", default="/usr/share/povray-3.7/include",
                   help="POV-Ray's include files (default: %(default)s)")
    p.add_argument("--povc", metavar="PATH", default=str(ROOT / "build/tools/povc"), help="default: build/tools/povc")
    p.add_argument("--imgcompare", metavar="PATH", default=str(ROOT / "build/tools/imgcompare"),
                   help="default: build/tools/imgcompare")
    p.add_argument("--povray", metavar="PATH", default="povray", help="default: %(default)s")
    p.add_argument("-j", "--jobs", metavar="N", type=int, default=2,
                   help="scenes at once, each renderer on one thread (default: %(default)s)")
    p.add_argument("-o", "--output", metavar="FILE.md",
                   help="the Markdown table; the TSV goes beside it as FILE.tsv (default: bench/sample-scenes.md; "
                        "with a FILTER, none)")
    p.add_argument("--cache", metavar="DIR",
                   default=str(Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "povc-samples"),
                   help="POV-Ray's renders (default: %(default)s)")
    p.add_argument("--images", metavar="DIR", help="keep povc's image, POV-Ray's and their difference for each scene here")
    p.add_argument("--compare", metavar="OLD.tsv", help="also print what changed against an earlier run's TSV")
    p.add_argument("-W", "--width", metavar="PIXELS", type=int, default=320, help="default: %(default)s")
    p.add_argument("-H", "--height", metavar="PIXELS", type=int, default=240, help="default: %(default)s")
    p.add_argument("--check-timeout", metavar="S", type=float, default=60,
                   help="povc --check's time limit (default: %(default)s)")
    p.add_argument("--render-timeout", metavar="S", type=float, default=120,
                   help="povc --render's time limit (default: %(default)s)")
    p.add_argument("--povray-timeout", metavar="S", type=float, default=300,
                   help="POV-Ray's time limit (default: %(default)s)")
    args = p.parse_args(argv)
    if args.jobs < 1 or args.width < 1 or args.height < 1:
        p.error("--jobs, --width and --height must be at least 1")
    return args


def interrupted(signum, frame):
    raise KeyboardInterrupt


def shown(path):
    """A path as the report shows it: relative to the repository when it lies inside."""
    p = Path(path)
    return str(p.relative_to(ROOT)) if p.is_relative_to(ROOT) else str(p)


def main(argv):
    args = parse_args(argv)
    # The renderers run in other folders than this one.
    for name in ("examples", "include", "povc", "imgcompare", "cache", "images"):
        if getattr(args, name):
            setattr(args, name, os.path.abspath(getattr(args, name)))
    if "/" in args.povray:
        args.povray = os.path.abspath(args.povray)
    examples = Path(args.examples)
    if not examples.is_dir():
        sys.exit(f"sample-scenes: no examples folder {examples}")
    for tool in (args.povc, args.imgcompare):
        if not os.access(tool, os.X_OK):
            sys.exit(f"sample-scenes: {tool} is missing: build it with tools/setup.sh")
    if args.compare and not Path(args.compare).is_file():
        sys.exit(f"sample-scenes: no file {args.compare}")
    output = Path(args.output) if args.output else None if args.filters else ROOT / "bench/sample-scenes.md"

    scenes = find_scenes(examples, args.filters)
    if not scenes:
        sys.exit(f"sample-scenes: no scene in {examples} matches {' '.join(args.filters) or '*.pov'}")
    yardstick = Yardstick(args)
    header = [f"{len(scenes)} scenes of {examples}" + (f" matching {' '.join(args.filters)}" if args.filters else "")
              + f", {time.strftime('%Y-%m-%d')}; povc {shown(args.povc)}{describe_povc(args.povc)}; "
              f"{povray_version(args.povray)}; {args.width}x{args.height}, {args.jobs} at once; "
              f"load average {os.getloadavg()[0]:.2f} at the start."]

    signal.signal(signal.SIGTERM, interrupted)
    results = []
    start = time.monotonic()
    pool = concurrent.futures.ThreadPoolExecutor(args.jobs)
    try:
        futures = [pool.submit(yardstick.scene, path, rel) for path, rel in scenes]
        for n, future in enumerate(concurrent.futures.as_completed(futures), 1):
            r = future.result()
            results.append(r)
            print(f"[{n}/{len(scenes)}] {r.scene}: {r.outcome}" + (f" ({short(r.detail, 100)})" if r.detail else ""),
                  file=sys.stderr, flush=True)
    except BaseException:
        # Interrupted, or a fault of this script: no renderer is left running.
        PROCESSES.stop()
        pool.shutdown(wait=True, cancel_futures=True)
        raise
    finally:
        shutil.rmtree(yardstick.work, ignore_errors=True)
    pool.shutdown()
    results.sort(key=lambda r: r.scene)
    header[0] += f" The run took {time.monotonic() - start:.0f} s; load average {os.getloadavg()[0]:.2f} at the end."

    lines = summary_lines(results, header)
    if output:
        output.parent.mkdir(parents=True, exist_ok=True)
        write_markdown(output, results, header)
        write_tsv(output.with_suffix(".tsv"), results)
        lines += ["", f"written: {output} and {output.with_suffix('.tsv')}"]
    if args.compare:
        lines += [""] + compare_lines(args.compare, results, bool(args.filters))
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except KeyboardInterrupt:
        sys.exit("sample-scenes: interrupted; nothing written")
