#!/usr/bin/env python3
"""Success of the search for real hands, section by section (docs/PERFORMANCE.md, "The search
for real hands, section by section").

The ten YCB objects of the shared models on a scene (default: iiwa7 + Allegro), seeds 1..N, with
the issue's sections switched on one after the other:
  paper        --styles best --palm-candidates paper --contact-model point
  +in turn     --palm-candidates paper --contact-model point
  +soft        --palm-candidates paper            (each style's contact model from the hand file)
  +candidates  (the defaults: every section on)
Each plan: `graspbox-cli plan --samples 400 --time 600000 --json` (bounded by samples, not by the
clock). Prints per object the plans that found a grasp in each configuration.

usage: tools/bench_search_sections.py [--scene FILE] [--seeds N] [--shared DIR] [--cli CLI]
"""
import argparse
import os

from ycb_plans import OBJECTS, ROOT, add_common_options, object_file, plan

CONFIGS = [
    ("paper", ["--styles", "best", "--palm-candidates", "paper", "--contact-model", "point"]),
    ("+in turn", ["--palm-candidates", "paper", "--contact-model", "point"]),
    ("+soft", ["--palm-candidates", "paper"]),
    ("+candidates", []),
]


def found(cli, scene, obj, seed, extra):
    return bool(plan(cli, scene, obj, seed, samples=400, extra=extra).get("found"))


def main():
    ap = argparse.ArgumentParser()
    add_common_options(ap, seeds=20)
    ap.add_argument("--cli", default=os.path.join(ROOT, "build/bin/graspbox-cli"))
    a = ap.parse_args()
    print("| object | " + " | ".join(name for name, _ in CONFIGS) + " |")
    print("|---" * (len(CONFIGS) + 1) + "|")
    totals = [0] * len(CONFIGS)
    for name in OBJECTS:
        row = []
        for k, (_, extra) in enumerate(CONFIGS):
            n = sum(found(a.cli, a.scene, object_file(a.shared, name), s, extra)
                    for s in range(1, a.seeds + 1))
            totals[k] += n
            row.append(f"{n}/{a.seeds}")
        print(f"| {name} | " + " | ".join(row) + " |", flush=True)
    print("| all | " + " | ".join(f"{t}/{a.seeds * len(OBJECTS)}" for t in totals) + " |")


if __name__ == "__main__":
    main()
