"""The Python module against graspbox-cli: the same documents for the same options, the GIL
released while planning, and the CLI's errors as exceptions."""

import json
import os
import signal
import subprocess
import sys
import threading

import numpy
import pytest

import graspbox

CLI = os.environ["GRASPBOX_CLI"]
RESOURCES = os.environ["GRASPBOX_DATA_DIR"]
PHONE = os.path.join(RESOURCES, "objects", "cellular_phone.object.yaml")
# Plans are bounded by their sample budget; the wall-clock budgets are a far safety net (as in
# tests/unit/BoundedRequests.h), so that no verdict depends on the machine's speed.
NET_MS = 900000
NET_S = 900


def cli_json(*args):
    out = subprocess.run([CLI, *args, "--json"], capture_output=True, text=True)
    assert out.returncode in (0, 3), out.stderr
    return json.loads(out.stdout)


def without_timing(doc):
    """The document without its wall-clock figures (timing_ms anywhere, time_ms and t_ms of
    trace events)."""
    if isinstance(doc, dict):
        return {k: without_timing(v) for k, v in doc.items() if k not in ("timing_ms", "time_ms", "t_ms")}
    if isinstance(doc, list):
        return [without_timing(v) for v in doc]
    return doc


def test_plan_equals_cli_plan_json():
    for seed in (1, 2):
        expected = cli_json("plan", "--seed", str(seed), "--samples", "40", "--time", str(NET_MS))
        got = graspbox.plan(seed=seed, samples=40, time_ms=NET_MS)
        assert set(got) == set(expected)
        assert without_timing(got) == without_timing(expected)
    assert expected["found"], "the comparison should cover a found grasp"


def test_plan_options_reach_the_search_as_on_the_cli():
    args = ["--object", PHONE, "--seed", "3", "--samples", "30", "--count", "2", "--final-test",
            "hull", "--mu", "0.7", "--k", "6", "--styles", "best", "--palm-candidates", "paper",
            "--time", str(NET_MS)]
    expected = cli_json("plan", *args)
    got = graspbox.plan(object=PHONE, seed=3, samples=30, count=2, final_test="hull", mu=0.7, k=6,
                        styles="best", palm_candidates="paper", time_ms=NET_MS)
    assert without_timing(got) == without_timing(expected)
    assert got["closure_parameters"]["mu"] == pytest.approx(0.7)
    assert got["closure_parameters"]["k"] == 6


def test_the_palm_ranking_reaches_the_search_as_on_the_cli():
    args = ["--object", PHONE, "--seed", "2", "--samples", "30", "--palm-ranking", "score",
            "--approach-from-base", "--time", str(NET_MS)]
    expected = cli_json("plan", *args)
    got = graspbox.plan(object=PHONE, seed=2, samples=30, palm_ranking="score",
                        approach_from_base=True, time_ms=NET_MS)
    assert without_timing(got) == without_timing(expected)
    usable = [c["score"] for c in got["palm_candidates"] if c["ik"]]
    assert usable, "the phone has reachable palm poses"
    # The usable candidates of each style's OCP come lowest score first.
    for key in {(c["style"], c["ocp"]) for c in got["palm_candidates"]}:
        scores = [c["score"] for c in got["palm_candidates"]
                  if (c["style"], c["ocp"]) == key and c["ik"]]
        assert scores == sorted(scores)
    with pytest.raises(graspbox.Error, match="palm ranking: unknown value 'best'"):
        graspbox.plan(palm_ranking="best")


def test_workspace_plans_repeatedly_as_fresh_loads():
    ws = graspbox.Workspace()
    for seed in (4, 5):
        assert without_timing(ws.plan(seed=seed, samples=30, time_ms=NET_MS)) == without_timing(
            graspbox.plan(seed=seed, samples=30, time_ms=NET_MS))


def test_path_equals_cli_path_json(tmp_path):
    grasp = graspbox.plan(seed=1, samples=40, time_ms=NET_MS)
    assert grasp["found"]
    grasp_file = tmp_path / "grasp.json"
    grasp_file.write_text(json.dumps(grasp))
    # RRT-Connect ends when it connects (its seed decides the tree); the simplifier when nothing
    # improves: both limits are the safety net.
    expected = cli_json("path", "--grasp", str(grasp_file), "--seed", "2", "--planner",
                        "rrtconnect", "--time", str(NET_S), "--simplify-time", str(NET_S))
    got = graspbox.Workspace().path(grasp=grasp, seed=2, planner="rrtconnect", time=NET_S,
                                    simplify_time=NET_S)
    assert got["status"] == expected["status"] == "found"
    assert without_timing(got) == without_timing(expected)


def test_path_moves_on_when_the_best_grasps_approach_is_blocked():
    # iiwa7 + Allegro, seed 2: the best grasp's approach runs the wrist into the table; with the
    # default three grasp tries the path reaches another grasp, as graspbox-cli path does.
    scene = os.path.join(RESOURCES, "scenes", "iiwa7_allegro.scene.yaml")
    ws = graspbox.Workspace(scene=scene)
    args = dict(seed=2, planner="rrtconnect", time=NET_S, simplify_time=NET_S)
    assert ws.path(grasp_tries=1, **args)["status"] == "invalid_goal"
    got = ws.path(**args)
    expected = cli_json("path", "--scene", scene, "--seed", "2", "--planner", "rrtconnect",
                        "--time", str(NET_S), "--simplify-time", str(NET_S))
    assert got["status"] == expected["status"] == "found"
    assert without_timing(got) == without_timing(expected)


def test_closure_equals_cli_closure_json(tmp_path):
    # Four contacts on a unit cube's faces (docs/closure.md's format): force closure.
    contacts = {
        "mu": 0.5, "k": 8, "f_max": 10.0,
        "contacts": [
            {"position": [0.5, 0, 0], "normal": [-1, 0, 0]},
            {"position": [-0.5, 0.1, 0], "normal": [1, 0, 0]},
            {"position": [0, 0.5, 0.1], "normal": [0, -1, 0]},
            {"position": [0.1, -0.5, -0.1], "normal": [0, 1, 0]},
        ],
    }
    f = tmp_path / "contacts.json"
    f.write_text(json.dumps(contacts))
    expected = cli_json("closure", "--contacts", str(f))
    assert without_timing(graspbox.closure(contacts)) == without_timing(expected)
    assert without_timing(graspbox.closure(str(f))) == without_timing(expected)
    hull = cli_json("closure", "--contacts", str(f), "--final-test", "hull")
    assert without_timing(graspbox.closure(contacts, final_test="hull")) == without_timing(hull)


def test_info_equals_cli_info_json():
    assert graspbox.Workspace(object=PHONE).info() == cli_json("info", "--object", PHONE)


def test_numpy_views_of_a_plan():
    ws = graspbox.Workspace()
    plan = ws.plan(seed=1, samples=40, time_ms=NET_MS)
    q = ws.q_array(plan["joints"])
    assert isinstance(q, numpy.ndarray) and q.shape == (len(ws.joint_names),)
    for name, value in plan["joints"].items():
        assert q[ws.joint_names.index(name)] == value
    T = graspbox.pose_matrix(plan["palm_pose"])
    assert T.shape == (4, 4)
    numpy.testing.assert_allclose(T[:3, 3], plan["palm_pose"]["position"])
    numpy.testing.assert_allclose(T[:3, :3] @ T[:3, :3].T, numpy.eye(3), atol=1e-12)
    # The quaternion gives the same rotation as the matrix (an independent conversion).
    R = graspbox.pose_matrix({"position": [0, 0, 0],
                              "quaternion_wxyz": plan["palm_pose"]["quaternion_wxyz"]})
    numpy.testing.assert_allclose(R[:3, :3], T[:3, :3], atol=1e-12)


def test_errors_carry_the_cli_message(tmp_path):
    missing = str(tmp_path / "missing.urdf")
    out = subprocess.run([CLI, "plan", "--object", missing], capture_output=True, text=True)
    assert out.returncode == 1
    message = out.stderr.strip().removeprefix("graspbox-cli: error: ")
    with pytest.raises(graspbox.Error) as e:
        graspbox.plan(object=missing)
    assert str(e.value) == message
    assert missing in str(e.value)
    with pytest.raises(graspbox.Error, match="final test: unknown value 'quick'"):
        graspbox.plan(final_test="quick")
    with pytest.raises(TypeError, match="unexpected keyword argument 'sampels'"):
        graspbox.plan(sampels=3)


def test_threads_plan_at_once_as_one_thread_would():
    ws = graspbox.Workspace()
    seeds = [1, 2, 3, 4]
    alone = [without_timing(ws.plan(seed=s, samples=40, time_ms=NET_MS)) for s in seeds]
    results = [None] * len(seeds)

    def work(i):
        results[i] = without_timing(ws.plan(seed=seeds[i], samples=40, time_ms=NET_MS))

    workers = [threading.Thread(target=work, args=(i,)) for i in range(len(seeds))]
    for w in workers:
        w.start()
    for w in workers:
        w.join()
    assert results == alone


def test_the_gil_is_released_while_planning_and_ctrl_c_cancels():
    """Another Python thread runs while a plan is in C++, and its Ctrl-C (SIGINT) ends the plan.
    With a switch interval of 100 s Python never takes the GIL from a thread by itself: the helper
    thread can run during the plan only if the plan released the GIL. If it did not, the plan would
    run to its end and return, the helper would find it ended and send nothing, and the test
    fails."""
    # A long search (the iiwa7 + Allegro's mesh arm, every grasp it can find: some 20 s), so that
    # the helper always finds it running.
    ws = graspbox.Workspace(scene=os.path.join(RESOURCES, "scenes", "iiwa7_allegro.scene.yaml"))
    in_plan = threading.Event()
    sent = []

    def interrupt():
        in_plan.wait()
        if in_plan.is_set() and planning[0]:
            sent.append(True)
            os.kill(os.getpid(), signal.SIGINT)

    planning = [False]
    helper = threading.Thread(target=interrupt)
    helper.start()
    old = sys.getswitchinterval()
    sys.setswitchinterval(100.0)
    try:
        planning[0] = True
        in_plan.set()
        with pytest.raises(KeyboardInterrupt):
            ws.plan(seed=1, samples=10**6, count=10**6, time_ms=NET_MS)
        planning[0] = False
    finally:
        planning[0] = False
        sys.setswitchinterval(old)
        helper.join()
    assert sent == [True]


def test_with_object_shares_the_robot_and_plans_as_a_fresh_workspace():
    base = graspbox.Workspace(no_object=True)
    assert "object" not in base.info()
    for obj in (PHONE, os.path.join(RESOURCES, "objects", "vase.object.yaml")):
        added = base.with_object(obj)
        fresh = graspbox.Workspace(object=obj)
        assert without_timing(added.plan(seed=2, samples=30, time_ms=NET_MS)) == without_timing(
            fresh.plan(seed=2, samples=30, time_ms=NET_MS))
    with pytest.raises(graspbox.Error, match="no such file"):
        base.with_object("/no/such.stl")
