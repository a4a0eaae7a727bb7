"""What the YCB benchmark scripts share (tools/bench_palm_samples.py, tools/bench_search_sections.py):
the ten YCB objects of the shared models, their common options and one `graspbox-cli plan --json`
run bounded by samples, not by the clock."""
import json
import os
import subprocess

OBJECTS = ["mustard_bottle", "cracker_box", "sugar_box", "gelatin_box", "tomato_soup_can",
           "banana", "mug", "power_drill", "scissors", "bowl"]
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def add_common_options(ap, seeds):
    """--scene (default iiwa7 + Allegro), --seeds, --shared."""
    ap.add_argument("--scene", default=os.path.join(ROOT, "resources/scenes/iiwa7_allegro.scene.yaml"))
    ap.add_argument("--seeds", type=int, default=seeds)
    ap.add_argument("--shared", default=os.path.join(ROOT, "..", "shared"))


def object_file(shared, name):
    return os.path.join(shared, "models/objects/ycb/ycb", name + ".urdf")


def plan(cli, scene, obj, seed, samples, extra=()):
    """The plan document of `graspbox-cli plan --samples N --time 600000 --json` plus `extra`."""
    out = subprocess.run([cli, "plan", "--scene", scene, "--object", obj, "--seed", str(seed),
                          "--samples", str(samples), "--time", "600000", "--json", *extra],
                         capture_output=True, text=True, check=False)
    return json.loads(out.stdout)
