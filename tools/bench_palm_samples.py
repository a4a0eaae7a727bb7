#!/usr/bin/env python3
"""Cost per palm sample of the grasp search (docs/PERFORMANCE.md, "Cost per palm sample").

For each CLI given (e.g. the previous commit's build and this one's, side by side in one run), plans
the ten YCB objects of the shared models on a scene (default: iiwa7 + Allegro) for seeds 1..N,
`plan --samples 100 --time 600000 --json`, and reports per plan with at least 5 palm samples the
time of the sampling stages (arm IK of the samples, fingers, collision checks, ellipsoid, final
test: timing_ms) divided by the samples drawn; then the median and p90 over those plans, and the
median of each stage per sample. The set-up (OCPs, collision models, nominal palm poses) is not
per sample and is left out.

usage: tools/bench_palm_samples.py [--scene FILE] [--seeds N] [--shared DIR] CLI [CLI...]
"""
import argparse
import statistics
import sys

from ycb_plans import OBJECTS, add_common_options, object_file, plan

STAGES = ["ik", "finger", "collision", "ellipsoid", "final_test"]


def main():
    ap = argparse.ArgumentParser()
    add_common_options(ap, seeds=5)
    ap.add_argument("cli", nargs="+")
    a = ap.parse_args()
    for cli in a.cli:
        per, stages, found, plans = [], {s: [] for s in STAGES}, 0, 0
        for name in OBJECTS:
            for seed in range(1, a.seeds + 1):
                j = plan(cli, a.scene, object_file(a.shared, name), seed, samples=100)
                plans += 1
                found += 1 if j.get("found") else 0
                n, t = j.get("samples", 0), j["timing_ms"]
                if n >= 5:
                    per.append(sum(t.get(s, 0.0) for s in STAGES) / n)
                    for s in STAGES:
                        stages[s].append(t.get(s, 0.0) / n)
        per.sort()
        print(f"{cli}: {found}/{plans} plans found a grasp; per palm sample over the {len(per)} plans"
              f" with >= 5 samples: median {statistics.median(per):.2f} ms,"
              f" p90 {per[int(0.9 * (len(per) - 1))]:.2f} ms; stage medians per sample: "
              + ", ".join(f"{s} {statistics.median(v):.2f}" for s, v in stages.items()))
        sys.stdout.flush()


if __name__ == "__main__":
    main()
