"""python3 -m graspbox.batch against graspbox-cli batch: the same bytes in process, on threads and
on a Dask LocalCluster of 2 workers; resume; bad input."""

import os
import subprocess
import sys

import pytest

from graspbox import batch, Error

CLI = os.environ["GRASPBOX_CLI"]
OBJECTS = [os.path.join(os.environ["GRASPBOX_DATA_DIR"], "objects", name)
           for name in ("vase.object.yaml", "cellular_phone.object.yaml")]
SEEDS = [1, 2]
# Bounded by samples; the time budget is a far safety net (no verdict depends on speed).
SEARCH = {"samples": 30, "time_ms": 900000}


@pytest.fixture(scope="module")
def cli_lines(tmp_path_factory):
    out = tmp_path_factory.mktemp("cli") / "cli.jsonl"
    run = subprocess.run([CLI, "batch", "--objects", *OBJECTS, "/no/such.stl", "--seeds",
                          *map(str, SEEDS), "--samples", "30", "--time", "900000", "--out",
                          str(out)],
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    text = out.read_text()
    assert text.count("\n") == 6
    return text


def test_in_process_threads_equal_the_cli_batch(tmp_path, cli_lines):
    out = tmp_path / "py.jsonl"
    summary = batch.run(OBJECTS + ["/no/such.stl"], SEEDS, out, search=SEARCH, workers=2)
    assert out.read_text() == cli_lines
    assert "total: 3 objects, 4 plans" in summary


def test_local_cluster_of_two_workers_equals_the_cli_batch(tmp_path, cli_lines):
    out = tmp_path / "dask.jsonl"
    batch.run(OBJECTS + ["/no/such.stl"], SEEDS, out, search=SEARCH, scheduler="local",
              workers=2)
    assert out.read_text() == cli_lines


def test_a_rerun_resumes(tmp_path, cli_lines):
    out = tmp_path / "resume.jsonl"
    first = cli_lines.splitlines(keepends=True)
    out.write_text("".join(first[:2]) + first[2][:25])  # killed while writing line 3
    summary = batch.run(OBJECTS + ["/no/such.stl"], SEEDS, out, search=SEARCH)
    assert out.read_text() == cli_lines
    assert summary.startswith("4 plans written, 2 lines already in")


def test_bad_input_gives_clear_messages(tmp_path):
    notes = tmp_path / "notes.jsonl"
    notes.write_text("not json\n")
    with pytest.raises(Error, match="line 1 is not a batch line"):
        batch.run(OBJECTS, SEEDS, notes, search=SEARCH)
    assert notes.read_text() == "not json\n"
    with pytest.raises(Error, match="unknown value 'quick'"):
        batch.run(OBJECTS, SEEDS, tmp_path / "x.jsonl", search={"final_test": "quick"})
    # An unreachable scheduler: the command's one-line message and exit status 1.
    run = subprocess.run([sys.executable, "-m", "graspbox.batch", "--objects", OBJECTS[0],
                          "--seeds", "1", "--out", str(tmp_path / "y.jsonl"), "--scheduler",
                          "tcp://127.0.0.1:9"], capture_output=True, text=True)
    assert run.returncode == 1
    assert "cannot reach the Dask scheduler at tcp://127.0.0.1:9" in run.stderr
    assert (tmp_path / "y.jsonl").read_text() == ""


def test_a_killed_worker_loses_no_line(tmp_path, cli_lines):
    """A worker killed in the middle of the batch: Dask runs its task again on another worker
    (the nanny restarts the dead one); the file is still the whole batch, line for line."""
    import signal
    import threading
    import time

    import distributed

    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                       dashboard_address=None)
    client = distributed.Client(cluster)
    try:
        pids = list(client.run(os.getpid).values())
        out = tmp_path / "killed.jsonl"
        done = {}

        def run():
            done["summary"] = batch.run(OBJECTS + ["/no/such.stl"], SEEDS, out, search=SEARCH,
                                        scheduler=cluster.scheduler_address)

        t = threading.Thread(target=run)
        t.start()
        # Kill a worker while the first object's task runs (its line is not written yet).
        deadline = time.monotonic() + 60
        while not client.processing() or not any(client.processing().values()):
            assert time.monotonic() < deadline, "no task started"
            time.sleep(0.01)
        busy = [w for w, tasks in client.processing().items() if tasks]
        pid = client.run(os.getpid, workers=busy[:1])[busy[0]]
        os.kill(pid, signal.SIGKILL)
        t.join(timeout=300)
        assert not t.is_alive()
        assert pid in pids
        assert out.read_text() == cli_lines
    finally:
        client.close()
        cluster.close()
