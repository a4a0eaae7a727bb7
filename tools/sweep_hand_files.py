#!/usr/bin/env python3
"""How often a hand file grasps the ten YCB objects, placed on the table by core.

    tools/sweep_hand_files.py CLI SCENE HAND_FILE [HAND_FILE ...] [--shared DIR] [--seeds N]
                              [--samples N]

Each hand file is planned in SCENE in place of the scene's own (`plan --scene SCENE --hand FILE`:
a hand file of the scene's hand URDF keeps its composition), on the ten YCB objects of
DIR/models/objects/ycb/ycb x seeds 1..N, `--samples` palm samples each, without a time budget.
Prints found/N and the styles used per object, and the totals, one block per hand file: the
figures of docs/hand-file.md ("A first hand file") and docs/PERFORMANCE.md ("hand init's own
files"). Two plans run at a time.
"""
import argparse
import concurrent.futures
import json
import os
import subprocess
import sys

OBJECTS = ["bowl", "cracker_box", "gelatin_box", "mug", "mustard_bottle", "sugar_box",
           "tomato_soup_can", "banana", "scissors", "power_drill"]


def plan(cli, scene, hand, obj, seed, samples):
    out = subprocess.run(
        [cli, "plan", "--scene", scene, "--hand", hand, "--object", obj, "--seed", str(seed),
         "--samples", str(samples), "--time", "1e9", "--json"],
        capture_output=True, text=True)
    try:
        doc = json.loads(out.stdout)
    except ValueError:
        return False, None, out.stderr.strip().splitlines()[-1:] or ["no output"]
    style = (doc.get("selected_style") or {}).get("id")
    return bool(doc.get("found")), style, None


def sweep(args, hand):
    folder = os.path.join(args.shared, "models", "objects", "ycb", "ycb")
    jobs = [(o, s) for o in OBJECTS for s in range(1, args.seeds + 1)]
    with concurrent.futures.ThreadPoolExecutor(2) as pool:
        results = list(pool.map(
            lambda job: plan(args.cli, args.scene, hand, os.path.join(folder, job[0] + ".urdf"),
                             job[1], args.samples), jobs))
    print(f"{hand}:")
    total, every = 0, 0
    for k, obj in enumerate(OBJECTS):
        rows = results[k * args.seeds:(k + 1) * args.seeds]
        found = sum(1 for f, _, _ in rows if f)
        styles = sorted({s for f, s, _ in rows if f})
        errors = {e[0] for _, _, e in rows if e}
        total += found
        every += found == args.seeds
        note = f"  error: {sorted(errors)[0]}" if errors else ""
        print(f"  {obj:16s} {found}/{args.seeds}  styles {styles}{note}")
    print(f"  total {total}/{len(OBJECTS) * args.seeds}, objects grasped on every seed: {every}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("cli")
    parser.add_argument("scene")
    parser.add_argument("hands", nargs="+")
    parser.add_argument("--shared", default=os.environ.get("GRASPBOX_SHARED_DIR", "../shared"))
    parser.add_argument("--seeds", type=int, default=5)
    parser.add_argument("--samples", type=int, default=200)
    args = parser.parse_args()
    for hand in args.hands:
        sweep(args, hand)
    return 0


if __name__ == "__main__":
    sys.exit(main())
