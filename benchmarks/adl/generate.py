#!/usr/bin/env python3
"""Larger problems of two pddl/adl domains, for measuring searches on conditional effects
(briefcase) and derived predicates (blocks-derived); benchmarks/RESULTS.md, session 13.

    benchmarks/adl/generate.py OUT_DIR

writes OUT_DIR/briefcase/ and OUT_DIR/blocks-derived/, each with the domain and ten problems
(seeded, so the same files every time), ready for `suite run --domains OUT_DIR/*/`.
"""
import pathlib
import random
import shutil
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]


def briefcase(out):
    sizes = [(6, 12), (8, 16), (8, 20), (10, 24), (10, 30), (12, 36), (12, 40), (14, 48),
             (15, 55), (16, 64)]
    for i, (locations, portables) in enumerate(sizes, 1):
        rng = random.Random(i)
        locs = [f"l{k}" for k in range(locations)]
        things = [f"o{k}" for k in range(portables)]
        init = ["(briefcase-at l0)"] + [f"(at {p} {rng.choice(locs)})" for p in things]
        goal = [f"(at {p} {rng.choice(locs)})" for p in things]
        (out / f"p{i:02d}.pddl").write_text(
            f"(define (problem bc-{i:02d}) (:domain briefcase)\n"
            f" (:objects {' '.join(locs)} - location {' '.join(things)} - portable)\n"
            f" (:init {' '.join(init)})\n"
            f" (:goal (and {' '.join(goal)} (forall (?p - portable) (not (in ?p))))))\n")


def towers(rng, blocks):
    blocks = blocks[:]
    rng.shuffle(blocks)
    result = []
    while blocks:
        k = rng.randint(1, min(4, len(blocks)))
        result.append(blocks[:k])
        blocks = blocks[k:]
    return result


def blocks_derived(out):
    for i, n in enumerate([6, 8, 10, 12, 14, 16, 18, 20, 24, 28], 1):
        rng = random.Random(100 + i)
        blocks = [f"b{k}" for k in range(n)]
        init = ["(handempty)"]
        for t in towers(rng, blocks):
            init.append(f"(ontable {t[0]})")
            init += [f"(on {t[j + 1]} {t[j]})" for j in range(len(t) - 1)]
        goal = []
        for t in towers(rng, blocks):
            if len(t) > 1:
                goal.append(f"(above {t[-1]} {t[0]})")
                goal += [f"(on {t[j + 1]} {t[j]})" for j in range(len(t) - 1)]
            goal.append(f"(ontable {t[0]})")
        (out / f"p{i:02d}.pddl").write_text(
            f"(define (problem bd-{i}) (:domain blocks-derived) (:objects {' '.join(blocks)} - block)\n"
            f" (:init {' '.join(init)})\n (:goal (and {' '.join(goal)})))\n")


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = pathlib.Path(sys.argv[1])
    for name, make in (("briefcase", briefcase), ("blocks-derived", blocks_derived)):
        folder = out / name
        folder.mkdir(parents=True, exist_ok=True)
        shutil.copy(ROOT / "pddl" / "adl" / name / "domain.pddl", folder / "domain.pddl")
        make(folder)


if __name__ == "__main__":
    main()
