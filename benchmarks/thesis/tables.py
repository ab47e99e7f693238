#!/usr/bin/env python3
"""Writes thesis-tables.md: our runs of the thesis' boxes-doors experiments beside its figures.

usage: tables.py --tables DIR --family DIR --out DIR [--family-kept]
  --tables  a `suite run` results folder over simple.pddl and hard.pddl (Tables 5.1, 5.2)
  --family  a `suite run` results folder over the n-box family (Fig. 5.5), after `suite report`
  --out     where thesis-tables.md, the two Fig. 5.5 plots and the results CSVs go
  --family-kept  the family results are the committed ones of an earlier run (run.sh with
            PARTS=tables): said so, and the plots already in --out are kept
"""
import argparse
import datetime
import json
import os
import platform
import shutil
import subprocess

# Thesis Section 5.1.3 (pyperplan): nodes expanded, search time (s), plan length.
THESIS_SIMPLE = {
    "bfs-blind": (37, "0.0018 s", 11), "astar-hmax": (21, "0.023 s", 11),
    "astar-hadd": (22, "0.021 s", 11), "astar-ff": (19, "0.021 s", 11),
    "gbf-hmax": (18, "0.020 s", 13), "gbf-hadd": (16, "0.016 s", 15),
    "gbf-ff": (17, "0.019 s", 15)}
THESIS_HARD = {
    "bfs-blind": (70485, "5.7 s", 50), "astar-hmax": (40245, "190 s", 50),
    "astar-hadd": (2881, "13 s", 58), "astar-ff": (17401, "79 s", 50),
    "gbf-hmax": (4591, "22 s", 90), "gbf-hadd": (441, "1.9 s", 102),
    "gbf-ff": (699, "3.0 s", 82)}
LABELS = {
    "bfs-blind": "BFS", "astar-hmax": "A* hMax", "astar-hadd": "A* hAdd", "astar-ff": "A* FF",
    "gbf-hmax": "GBF hMax", "gbf-hadd": "GBF hAdd", "gbf-ff": "GBF FF",
    "astar-lmcut": "A* LM-cut (ours only)", "default": "our default (ours only)"}


def load(folder):
    records = []
    path = os.path.join(folder, "results.jsonl")
    if not os.path.exists(path):
        return records
    with open(path) as f:
        for line in f:
            line = line.strip()
            if line:
                try:
                    records.append(json.loads(line))
                except json.JSONDecodeError:
                    pass  # a torn last line of an interrupted run
    return records


def config_order(folder, records):
    names = []
    try:
        with open(os.path.join(folder, "configs.json")) as f:
            names = [c["name"] for c in json.load(f)]
    except (OSError, ValueError, KeyError):
        pass
    for r in records:
        if r["config"] not in names:
            names.append(r["config"])
    present = {r["config"] for r in records}
    return [n for n in names if n in present]


def fmt_time(t):
    if t is None:
        return "-"
    if t < 0.01:
        return f"{t:.4f} s"
    if t < 10:
        return f"{t:.2f} s"
    return f"{t:.1f} s"


def fmt_int(v):
    return "-" if v is None else f"{v:,}"


def table_section(title, problem, thesis, records, configs):
    lines = [f"### {title}", "",
             "| configuration | thesis nodes | ours expanded | thesis search time | ours search time "
             "| ours wall time | thesis length | ours length | status |",
             "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- |"]
    for c in configs:
        r = next((x for x in records if x["problem"] == problem and x["config"] == c), None)
        t = thesis.get(c)
        row = [LABELS.get(c, c),
               fmt_int(t[0]) if t else "-",
               fmt_int(r["expansions"]) if r else "not run",
               t[1] if t else "-",
               fmt_time(r["search_time"]) if r else "-",
               fmt_time(r["wall_time"]) if r else "-",
               str(t[2]) if t else "-",
               str(r["plan_length"]) if r and r["plan_length"] is not None else "-",
               r["status"] if r else "-"]
        lines.append("| " + " | ".join(row) + " |")
    return lines + [""]


def family_section(records, configs, time_limit):
    by = {}
    sizes = set()
    for r in records:
        if r.get("size") is None:
            continue
        by[(r["config"], r["size"])] = r
        sizes.add(r["size"])
    lines = ["### Fig. 5.5: the n-box family", "",
             f"Each configuration ran n = 1, 2, ... under a {time_limit:g} s limit until its first "
             "failure. Thesis (pyperplan): most configurations stopped at 6 or 7 boxes; only GBF "
             "reached 9.", "",
             "| configuration | largest n solved (all below too) | its wall time | its plan length "
             "| first failure |", "| --- | ---: | ---: | ---: | --- |"]
    for c in configs:
        n = 0
        while (c, n + 1) in by and by[(c, n + 1)]["status"] == "solved":
            n += 1
        best = by.get((c, n))
        fail = by.get((c, n + 1))
        lines.append("| " + " | ".join([
            LABELS.get(c, c), str(n) if n else "none",
            fmt_time(best["wall_time"]) if best else "-",
            str(best["plan_length"]) if best else "-",
            f"n = {n + 1}: {fail['status']}" if fail else "none yet (n = {} not run)".format(n + 1)]) + " |")
    lines += ["", "Per n: wall time (plan length), or the status of the failed run.", "",
              "| n | " + " | ".join(LABELS.get(c, c) for c in configs) + " |",
              "| ---: | " + " | ".join("---:" for _ in configs) + " |"]
    for n in sorted(sizes):
        cells = []
        for c in configs:
            r = by.get((c, n))
            if r is None:
                cells.append("")
            elif r["status"] == "solved":
                cells.append(f"{fmt_time(r['wall_time'])} ({r['plan_length']})")
            else:
                cells.append(r["status"])
        lines.append(f"| {n} | " + " | ".join(cells) + " |")
    return lines + [""]


def machine():
    cpu = "unknown CPU"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    mem = ""
    try:
        with open("/proc/meminfo") as f:
            kb = int(f.readline().split()[1])
            mem = f", {kb / 1024 / 1024:.0f} GiB RAM"
    except (OSError, ValueError, IndexError):
        pass
    return f"{platform.system()} {platform.release()}, {cpu}, {os.cpu_count()} cores{mem}"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--tables", required=True)
    ap.add_argument("--family", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--family-kept", action="store_true")
    args = ap.parse_args()
    tables = load(args.tables)
    family = load(args.family)
    os.makedirs(args.out, exist_ok=True)
    limits = {r["time_limit"] for r in tables + family}
    time_limit = max(limits) if limits else 300
    md = ["# The thesis' planning experiments, rerun with our planner", "",
          f"Written by `benchmarks/thesis/run.sh` (tables.py) on "
          f"{datetime.datetime.now(datetime.timezone.utc).strftime('%Y-%m-%d %H:%M UTC')}; "
          f"machine: {machine()}. Limits per run: {time_limit:g} s, "
          f"{max((r['memory_limit_mb'] for r in tables + family), default=0)} MB. Times are ours "
          "(C++) against the thesis' pyperplan (Python) on different hardware: compare orders of "
          "magnitude, not digits. Search time is the planner's own; wall time is the whole run "
          "(process start, parse, ground, search, plan output) measured by `suite`.", "",
          "Node counts are not expected to match the thesis': `hard.pddl` is a problem in the "
          "spirit of Fig. 5.4 (its optimal plan has 46 steps, the thesis' had 50), not the "
          "thesis' own file, and two planners break ties and test goals differently. "
          "`simple.pddl` is rebuilt from the thesis' text on Fig. 5.3: one optimal plan of 11 "
          "steps (B1 put down at L1, the door opened, B2 carried to L4); the layout, which the "
          "text leaves open, is chosen as its comment explains.", ""]
    if args.family_kept:
        md += ["Fig. 5.5 below is from the committed results of an earlier, longer run "
               "(`results/family.csv`): this run redid Tables 5.1 and 5.2 only "
               "(`PARTS=tables benchmarks/thesis/run.sh`). \"Our default\" is the planner's "
               "default search of each run: lama-first with type-based exploration since "
               "2026-12-22, lazy GBF with FF and preferred operators before, and so in the "
               "committed Fig. 5.5 results.", ""]
    if tables:
        configs = config_order(args.tables, tables)
        md += table_section("Table 5.1: the simple problem (simple.pddl)", "simple.pddl",
                            THESIS_SIMPLE, tables, configs)
        md += table_section("Table 5.2: the hard problem (hard.pddl)", "hard.pddl",
                            THESIS_HARD, tables, configs)
    else:
        md += ["Tables 5.1 and 5.2: no results yet.", ""]
    if family:
        md += family_section(family, config_order(args.family, family), time_limit)
        for src, dst, caption in [
                ("boxes-doors-family-runtime.png", "fig-5-5a-runtime.png", "(a) wall time against n"),
                ("boxes-doors-family-length.png", "fig-5-5b-length.png", "(b) plan length against n")]:
            path = os.path.join(args.family, "plots", src)
            if os.path.exists(path):
                shutil.copyfile(path, os.path.join(args.out, dst))
            if os.path.exists(os.path.join(args.out, dst)):
                md.append(f"![Fig. 5.5{caption[:3]} {caption[4:]}]({dst})")
        md.append("")
    else:
        md += ["Fig. 5.5: no results yet.", ""]
    results = os.path.join(args.out, "results")
    os.makedirs(results, exist_ok=True)
    for folder, name in [(args.tables, "tables"), (args.family, "family")]:
        for ext in ("csv", "jsonl"):
            src = os.path.join(folder, f"results.{ext}")
            if os.path.exists(src):
                shutil.copyfile(src, os.path.join(results, f"{name}.{ext}"))
    md += ["Raw results: `results/tables.csv`, `results/family.csv` (and `.jsonl`).", ""]
    with open(os.path.join(args.out, "thesis-tables.md"), "w") as f:
        f.write("\n".join(md))


if __name__ == "__main__":
    main()
