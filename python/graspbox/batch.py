"""Grasp sets for object collections: python3 -m graspbox.batch (docs/batch.md).

    python3 -m graspbox.batch --scene S --objects FILE... --seeds N... --out FILE.jsonl
        [--scheduler local|ADDRESS] [--workers N] [--count N] [--samples N] [--time MS]

One JSON line per (object, seed), the same bytes as ``graspbox-cli batch`` writes (core's
BatchFile): ``{"object": path, "seed": s, "plan": <plan JSON>}``, or ``"error"`` for an object
that cannot be loaded. Resumable: pairs already in --out are skipped. Lines are written in job
order (objects as listed, then seeds), so the file is the same whatever runs the jobs:

- no --scheduler: this process, on --workers threads (the GIL is released while planning);
- --scheduler local: a Dask LocalCluster of --workers processes, one thread each;
- --scheduler ADDRESS: a running Dask scheduler (tcp://host:8786) and its workers, each with
  graspbox installed and the object files at the same paths.

On Dask, one task plans all the seeds of one object, so each object is loaded once, by the worker
that plans it; each worker keeps one Workspace per (models, object) for the last few objects.
Dask retries the tasks of a worker that dies on another worker; lines already written stay valid.
"""

import argparse
import collections
import concurrent.futures
import json
import sys
import threading
import time

from . import Error, Workspace, _graspbox, _MODEL_KEYS, _search_args

# Per worker process (and per in-process batch): the workspaces last used, by (models, object).
_WORKSPACES = collections.OrderedDict()
_WORKSPACES_KEPT = 4
_WORKSPACES_LOCK = threading.Lock()


_BASES = {}  # models -> the robot, hand and environment without an object (or its Error)


def _base(models, key):
    if key not in _BASES:
        try:
            _BASES[key] = Workspace(no_object=True, **models)
        except Error as e:
            _BASES[key] = e
    return _BASES[key]


def _workspace(models, obj):
    """The cached Workspace of (models, object), or the Error its loading raised. The robot is
    loaded once per worker (Workspace.with_object)."""
    models_key = json.dumps(models, sort_keys=True)
    key = (models_key, obj)
    with _WORKSPACES_LOCK:
        if key in _WORKSPACES:
            _WORKSPACES.move_to_end(key)
            return _WORKSPACES[key]
        base = _base(models, models_key)
        try:
            if isinstance(base, Error):
                raise base
            ws = base.with_object(obj)
        except Error as e:
            ws = e
        _WORKSPACES[key] = ws
        while len(_WORKSPACES) > _WORKSPACES_KEPT:
            _WORKSPACES.popitem(last=False)
        return ws


def plan_line(models, obj, seed, search, with_timing=False):
    """The batch line of one (object, seed): a plain function of picklable arguments, run on a
    Dask worker or in this process."""
    ws = _workspace(models, obj)
    if isinstance(ws, Error):
        return _graspbox.batch_error_line(obj, seed, str(ws))
    args = _search_args(dict(search, seed=seed), "batch")
    return ws._ws.plan_line(obj, args, with_timing)


class _Progress:
    """A bar with rate and ETA on a terminal; silent otherwise."""

    def __init__(self, total, stream=sys.stderr):
        self.total, self.done, self.found = total, 0, 0
        self.start = time.monotonic()
        self.stream = stream
        self.active = stream.isatty() and total > 0

    def line_written(self, line):
        self.done += 1
        if not self.active:
            return
        self.found += bool(json.loads(line).get("plan", {}).get("found", False))
        elapsed = time.monotonic() - self.start
        rate = self.done / elapsed if elapsed > 0 else 0.0
        eta = (self.total - self.done) / rate if rate > 0 else 0.0
        width = 30
        filled = width * self.done // self.total
        self.stream.write(f"\r[{'#' * filled}{'.' * (width - filled)}] {self.done}/{self.total}"
                          f"  {rate:.2f} plans/s  found {self.found}  ETA {eta:.0f} s ")
        if self.done == self.total:
            self.stream.write("\n")
        self.stream.flush()


def _jobs(out, objects, seeds):
    jobs, seen = [], set()
    for obj in objects:
        for seed in seeds:
            if (obj, seed) not in seen and not out.written(obj, seed):
                seen.add((obj, seed))
                jobs.append((obj, seed))
    return jobs


def plan_lines(models, obj, seeds, search, with_timing=False):
    """The batch lines of one object's seeds, in order: one Dask task per object, so that its
    workspace is loaded once, on the worker that plans all its seeds."""
    return [plan_line(models, obj, seed, search, with_timing) for seed in seeds]


def _write_in_order(out, futures, progress, result_of):
    """Writes the lines of the futures (each a list of lines) in their order as they complete."""
    ready, next_future = {}, 0
    index = {f: i for i, f in enumerate(futures)}
    for f in result_of(futures):
        try:
            ready[index[f]] = f.result()
        except Error:
            raise
        except Exception as e:  # a task that failed on a worker, e.g. graspbox not installed there
            raise Error(f"a planning task failed on a worker: {type(e).__name__}: {e} (lines "
                        f"written so far stay; every worker needs graspbox installed)") from None
        while next_future in ready:
            for line in ready.pop(next_future):
                out.append_line(line)
                progress.line_written(line)
            next_future += 1


def _run_in_process(models, jobs, search, with_timing, workers, out, progress):
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, workers)) as pool:
        futures = [pool.submit(plan_lines, models, o, [s], search, with_timing) for o, s in jobs]
        _write_in_order(out, futures, progress, concurrent.futures.as_completed)


def _distributed():
    try:
        import distributed
    except ImportError:
        raise Error("--scheduler needs Dask distributed (Debian package python3-distributed)") \
            from None
    return distributed


def _client(scheduler, workers):
    distributed = _distributed()

    if scheduler == "local":
        import dask

        # Dask's nanny starts workers with MALLOC_TRIM_THRESHOLD_=65536 (to give memory back to
        # the system): glibc then trims and regrows the heap on every large free, and loading a
        # workspace (meshes, BVHs) takes about 6x longer (0.29 s -> 1.84 s for a YCB mug on the
        # iiwa7 + Allegro, docs/PERFORMANCE.md). Our own cluster's workers keep glibc's default.
        environ = dict(dask.config.get("distributed.nanny.pre-spawn-environ", {}))
        environ.pop("MALLOC_TRIM_THRESHOLD_", None)
        with dask.config.set({"distributed.nanny.pre-spawn-environ": environ}):
            cluster = distributed.LocalCluster(n_workers=max(1, workers), threads_per_worker=1,
                                               processes=True, dashboard_address=None)
        return distributed.Client(cluster), cluster
    try:
        return distributed.Client(scheduler, timeout="10s"), None
    except (OSError, TimeoutError) as e:
        raise Error(f"cannot reach the Dask scheduler at {scheduler}: {e}") from None


def _run_on_dask(models, jobs, search, with_timing, scheduler, workers, out, progress):
    distributed = _distributed()

    client, cluster = _client(scheduler, workers)
    try:
        groups = []  # consecutive jobs of one object (jobs are object-major)
        for o, s in jobs:
            if groups and groups[-1][0] == o:
                groups[-1][1].append(s)
            else:
                groups.append((o, [s]))
        futures = [client.submit(plan_lines, models, o, seeds, search, with_timing, pure=False,
                                 key=f"graspbox-plan-{i}")
                   for i, (o, seeds) in enumerate(groups)]
        _write_in_order(out, futures, progress, distributed.as_completed)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


def run(objects, seeds, out, models=None, search=None, scheduler=None, workers=1,
        with_timing=False, progress_stream=sys.stderr):
    """Plans every (object, seed) not yet in `out` and appends their lines; returns the summary
    table (text). models: Workspace's keyword options; search: Workspace.plan's."""
    models = {k: v for k, v in (models or {}).items() if v is not None}
    for key in models:
        if key not in _MODEL_KEYS or key == "object":
            raise TypeError(f"batch: unexpected model option '{key}'")
    search = {k: v for k, v in (search or {}).items() if v is not None}
    _search_args(dict(search), "batch")  # bad options fail here, not on every worker
    if not objects or not seeds:
        raise Error("batch: no objects or no seeds")
    f = _graspbox.BatchFile(str(out))
    jobs = _jobs(f, [str(o) for o in objects], [int(s) for s in seeds])
    progress = _Progress(len(jobs), progress_stream)
    if jobs:
        # A scene or robot that cannot be loaded ends the batch here, as graspbox-cli batch does,
        # instead of giving every line its error.
        base = _base(models, json.dumps(models, sort_keys=True))
        if isinstance(base, Error):
            raise base
    if scheduler is None:
        _run_in_process(models, jobs, search, with_timing, workers, f, progress)
    else:
        _run_on_dask(models, jobs, search, with_timing, scheduler, workers, f, progress)
    return (f"{len(jobs)} plans written, {f.resumed_lines} lines already in {out}\n"
            + f.summary_text([str(o) for o in objects]))


def main(argv=None):
    p = argparse.ArgumentParser(prog="python3 -m graspbox.batch", description=__doc__.split("\n")[0])
    p.add_argument("--scene", help="scene file; default: the built-in scene")
    p.add_argument("--robot")
    p.add_argument("--hand")
    p.add_argument("--objects", nargs="+", required=True, help="object files")
    p.add_argument("--seeds", nargs="+", type=int, required=True)
    p.add_argument("--out", required=True, help="JSON-lines file appended to")
    p.add_argument("--scheduler", help="local (a LocalCluster) or a Dask scheduler's address")
    p.add_argument("--workers", type=int, default=1, help="threads, or LocalCluster processes")
    p.add_argument("--count", type=int)
    p.add_argument("--samples", type=int)
    p.add_argument("--time", type=float, dest="time_ms", help="time budget per plan in ms")
    p.add_argument("--style", type=int)
    p.add_argument("--final-test", choices=("fast", "hull", "combination"))
    p.add_argument("--timing", action="store_true", help="keep each plan's timing_ms")
    a = p.parse_args(argv)
    if a.workers < 1:
        p.error("--workers must be >= 1")
    models = {"scene": a.scene, "robot": a.robot, "hand": a.hand}
    search = {"count": a.count, "samples": a.samples, "time_ms": a.time_ms, "style": a.style,
              "final_test": a.final_test}
    try:
        print(run(a.objects, a.seeds, a.out, models, search, a.scheduler, a.workers, a.timing),
              end="")
    except Error as e:
        print(f"graspbox.batch: error: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    # Run as graspbox.batch, not __main__: Dask then sends plan_line to the workers by name
    # (they import graspbox.batch) instead of pickling this module's globals.
    from graspbox import batch as _batch

    sys.exit(_batch.main())
