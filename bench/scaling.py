#!/usr/bin/env python3
"""How cost grows: wall time of `smcverify` against the work it is given, fitted and drawn.

Measures, on scenarios/siso_constrained.yaml (8000 steps per run, dt = 1 ms):
  campaign  `verify --runs N` for N = 1e2 ... max_runs, on 1 and 2 threads (runs.jsonl written: the store included)
  ranks     the same campaign over 2 and 3 MPI ranks of one thread each (rank 0 coordinates: 1 and 2 workers)
  reach     `reach --steps S` against the horizon, and against the grid (the scenario's cell sizes divided by g)
  report    `report --runs N` of the same scenario
Each series is fitted by t = a + b x (least squares on the measured points); the constant b, the intercept a and
the largest relative residual say whether the cost is linear in x. Writes scaling.json and scaling.svg (gnuplot)
into --out. Every program runs with an argument vector; nothing read from the output reaches a shell.

Usage: bench/scaling.py [--max-runs N] [--out DIR] [--smcverify PATH]
"""
import argparse
import json
import math
import os
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent
SCENARIO = ROOT / "scenarios" / "siso_constrained.yaml"
STEPS = int(re.search(r"steps:\s*(\d+)", SCENARIO.read_text().split("simulation:", 1)[1]).group(1))   # per run


def timed(argv, env=None):
    """Wall seconds of one program run; exits 2 naming the program when it fails."""
    start = time.perf_counter()
    done = subprocess.run(argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, env=env, check=False)
    seconds = time.perf_counter() - start
    if done.returncode not in (0, 1):   # 1: a claim failed, still a measurement of the work
        sys.exit(f"scaling: {argv[0]} exited {done.returncode}: {done.stderr.decode(errors='replace')[-400:]}")
    return seconds


def fit(xs, ts):
    """t = a + b x by least squares on the relative residuals (weights 1 / t^2: the small campaigns count as much as
    the large), the largest |residual| / t over the points, and the growth exponent: the slope of log t against log x
    over the two largest points (1: linear once the fixed cost a is small against b x)."""
    w = [1 / (t * t) for t in ts]
    sw, sx, st = sum(w), sum(wi * x for wi, x in zip(w, xs)), sum(wi * t for wi, t in zip(w, ts))
    sxx, sxt = sum(wi * x * x for wi, x in zip(w, xs)), sum(wi * x * t for wi, x, t in zip(w, xs, ts))
    det = sw * sxx - sx * sx
    b = (sw * sxt - sx * st) / det if det > 0 else 0.0
    a = (st - b * sx) / sw
    worst = max(abs(a + b * x - t) / t for x, t in zip(xs, ts))
    exponent = math.log(ts[-1] / ts[-2]) / math.log(xs[-1] / xs[-2])
    return {"intercept_s": a, "per_unit_s": b, "max_relative_residual": worst, "exponent_last_two": exponent}


def series(name, unit, xs, measure):
    points = []
    for x in xs:
        t = measure(x)
        points.append({"x": x, "seconds": t})
        print(f"  {name:<44} {unit} = {x:<9g} {t:9.3f} s", flush=True)
    out = {"name": name, "unit": unit, "points": points}
    out["fit"] = fit([p["x"] for p in points], [p["seconds"] for p in points])
    return out


def scenario_with_grid(tmp, g):
    """A copy of the scenario with its reach cells divided by g (the keys are the scenario's own)."""
    text = SCENARIO.read_text()
    lines = []
    for line in text.splitlines():
        stripped = line.strip()
        for key in ("cell_er:", "cell_ydot:"):
            if stripped.startswith(key):
                value = float(stripped.split(":", 1)[1].split("#")[0])
                line = line[: line.index(key)] + f"{key} {value / g:.6g}"
        lines.append(line)
    path = pathlib.Path(tmp) / f"siso_grid_{g:g}.yaml"
    path.write_text("\n".join(lines) + "\n")
    return path


def draw(results, out):
    gnuplot = shutil.which("gnuplot")
    if gnuplot is None:
        print("scaling: gnuplot not found, scaling.svg not drawn", file=sys.stderr)
        return
    blocks, plots = [], []
    for i, s in enumerate(results["series"]):
        data = out / f"scaling_{i}.dat"
        data.write_text("".join(f"{p['x']} {p['seconds']}\n" for p in s["points"]))
        blocks.append((s, data))
    panels = {"campaign": [], "reach": [], "report": []}
    for s, data in blocks:
        panels[s["panel"]].append(f"'{data.name}' u 1:2 w lp lw 1.5 pt 7 t '{s['name']}'")
    script = ["set terminal svg size 1200,380 dynamic font 'sans,11'", f"set output '{(out / 'scaling.svg').name}'",
              "set multiplot layout 1,3", "set logscale xy", "set key top left", "set ylabel 'wall time [s]'"]
    for panel, title, xlabel in (("campaign", "campaign (verify)", "runs"), ("reach", "reachability", "horizon steps / grid x"),
                                 ("report", "report", "--runs")):
        if not panels[panel]:
            continue
        script += [f"set title '{title}'", f"set xlabel '{xlabel}'", "plot " + ", ".join(panels[panel])]
    script.append("unset multiplot")
    subprocess.run([gnuplot], input="\n".join(script).encode(), cwd=out, check=True)
    for _, data in blocks:
        data.unlink()


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--max-runs", type=int, default=100000, help="largest campaign, a power of ten in [1e3, 1e6]")
    ap.add_argument("--out", default=str(ROOT / "build" / "scaling"), help="directory for scaling.json and scaling.svg")
    ap.add_argument("--smcverify", default=str(ROOT / "build" / "release" / "smcverify"))
    ap.add_argument("--refit", metavar="JSON", help="no measurement: fit and draw the series of an earlier scaling.json")
    args = ap.parse_args()
    if args.refit:
        results = json.loads(pathlib.Path(args.refit).read_text())
        for s in results["series"]:
            s["fit"] = fit([p["x"] for p in s["points"]], [p["seconds"] for p in s["points"]])
        return finish(results, pathlib.Path(args.out))
    if args.max_runs not in (1000, 10000, 100000, 1000000):
        sys.exit(f"scaling: --max-runs = {args.max_runs}, must be one of 1000, 10000, 100000, 1000000 (at most 1e6 runs)")
    exe = pathlib.Path(args.smcverify)
    if not exe.is_file():
        sys.exit(f"scaling: {exe} not built (make build)")
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    runs = [10 ** k for k in range(2, 7) if 10 ** k <= args.max_runs]
    results = {"scenario": "scenarios/siso_constrained.yaml", "cores": os.cpu_count(), "series": []}
    with tempfile.TemporaryDirectory() as tmp:
        def campaign(threads, launcher=(), env=None):
            def run(n):
                d = pathlib.Path(tmp) / f"c{threads}_{len(launcher)}_{n}"
                t = timed([*launcher, str(exe), "verify", str(SCENARIO), "--runs", str(n), "--threads", str(threads),
                           "--out", str(d), "--quiet", "--max-steps", str(STEPS * n)], env)
                shutil.rmtree(d, ignore_errors=True)
                return t
            return run
        print("campaign", flush=True)
        for threads in (1, 2):
            s = series(f"verify, {threads} thread(s)", "runs", runs, campaign(threads))
            s["panel"] = "campaign"
            results["series"].append(s)
        mpirun = shutil.which("mpirun")
        if mpirun:
            env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
            for ranks in (2, 3):   # rank 0 hands out chunks and writes the store: N ranks are N - 1 workers
                s = series(f"verify, {ranks} MPI ranks ({ranks - 1} worker(s) x 1 thread)", "runs", runs,
                           campaign(1, (mpirun, "--oversubscribe", "-n", str(ranks)), env))
                s["panel"] = "campaign"
                results["series"].append(s)
        print("reach", flush=True)
        s = series("reach, horizon", "steps", [100, 200, 400, 800],
                   lambda n: timed([str(exe), "reach", str(SCENARIO), "--steps", str(n), "--quiet", "--json",
                                    str(pathlib.Path(tmp) / "reach.json")]))
        s["panel"] = "reach"
        results["series"].append(s)
        s = series("reach, grid (cells / g, 200 steps)", "g", [1, 2, 4],
                   lambda g: timed([str(exe), "reach", str(scenario_with_grid(tmp, g)), "--steps", "200", "--quiet",
                                    "--json", str(pathlib.Path(tmp) / "reach.json")]))
        s["panel"] = "reach"
        results["series"].append(s)
        print("report", flush=True)
        s = series("report", "runs", [10, 100, 1000, 10000],   # 2 N + 9 runs of STEPS each
                   lambda n: timed([str(exe), "report", str(SCENARIO), "--runs", str(n), "--quiet", "--out",
                                    str(pathlib.Path(tmp) / f"report_{n}"), "--max-steps", str(STEPS * (2 * n + 9))]))
        s["panel"] = "report"
        results["series"].append(s)
    finish(results, out)


def finish(results, out):
    out.mkdir(parents=True, exist_ok=True)
    (out / "scaling.json").write_text(json.dumps(results, indent=2) + "\n")
    draw(results, out)
    print("\nfits t = a + b x:")
    for s in results["series"]:
        f = s["fit"]
        print(f"  {s['name']:<40} a = {f['intercept_s']:8.3f} s  b = {f['per_unit_s']:.3e} s per {s['unit']}"
              f"  max residual {100 * f['max_relative_residual']:5.1f} %  exponent {f['exponent_last_two']:.2f}")
    print(f"\nwrote {out / 'scaling.json'} and {out / 'scaling.svg'}")


if __name__ == "__main__":
    main()
