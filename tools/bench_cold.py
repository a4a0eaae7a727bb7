#!/usr/bin/env python3
"""Cold-start benchmark: one `graspbox-cli plan --seed N --json` process per call.

usage: tools/bench_cold.py [--seeds N] [--scene FILE] CLI [CLI ...]

For seeds 1..N, each CLI is run in turn (the calls of two builds interleave, so that a ratio is
measured side by side on the same machine state). Printed per CLI: the medians of the planner's
`timing_ms.total`, of the process wall time (start to exit, as this script sees it), and of the
set-up (`ocp` + `robot_world` + `object_world`), palm-pose and finger-closing stages.
The self-collision cache (GRASPBOX_CACHE_DIR) is used as a plan call uses it; run each CLI once
before to write it. Figures: docs/PERFORMANCE.md, "Cold start".
"""
import argparse
import json
import statistics
import subprocess
import time


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=20)
    ap.add_argument("--scene")
    ap.add_argument("cli", nargs="+")
    args = ap.parse_args()
    keys = ("total", "wall", "setup", "palm_pose", "finger")
    rec = {c: {k: [] for k in keys} for c in args.cli}
    for seed in range(1, args.seeds + 1):
        for cli in args.cli:
            cmd = [cli, "plan", "--seed", str(seed), "--json"]
            if args.scene:
                cmd += ["--scene", args.scene]
            t0 = time.perf_counter()
            out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
            wall = (time.perf_counter() - t0) * 1000.0
            t = json.loads(out)["timing_ms"]
            r = rec[cli]
            r["total"].append(t["total"])
            r["wall"].append(wall)
            r["setup"].append(t["ocp"] + t.get("robot_world", 0.0) + t.get("object_world", 0.0))
            r["palm_pose"].append(t["palm_pose"])
            r["finger"].append(t["finger"])
    for cli in args.cli:
        m = {k: statistics.median(v) for k, v in rec[cli].items()}
        print(f"{cli}: median of {args.seeds}: planner total {m['total']:.1f} ms, "
              f"process wall {m['wall']:.1f} ms (set-up {m['setup']:.1f}, palm poses "
              f"{m['palm_pose']:.1f}, finger closing {m['finger']:.1f})")


if __name__ == "__main__":
    main()
