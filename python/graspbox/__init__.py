"""Graspbox from Python: fast grasp planning for hand/arm systems based on convex models.

The functions mirror ``graspbox-cli``: ``plan`` returns the dict that ``graspbox-cli plan --json``
prints for the same options (the same keys and values; ``timing_ms`` measures this call),
``Workspace(...).path`` the one of ``path --json``, ``closure`` the one of ``closure --json``,
``Workspace(...).info`` the one of ``info --json``. Keyword names are the CLI's option names with
``_`` for ``-`` (``time_ms`` for ``plan --time``). Options left at None keep the CLI's defaults.

The GIL is released while planning, so several Python threads can plan at once on one Workspace
(each call has its own state and seed; the results are those of one thread). Errors raise
``graspbox.Error`` with the CLI's one-line message, e.g. ``"x.urdf: no such file"``.

Joint vectors and poses as numpy arrays: ``Workspace.q_array(plan["joints"])``,
``pose_matrix(plan["palm_pose"])``.
"""

import json as _json
import os as _os
import sys as _sys


def _find_resources():
    """Point core at Graspbox's resources when GRASPBOX_DATA_DIR is not set: the build tree
    (build/python/graspbox -> build/share/graspbox), the prefix the package is installed in
    (PREFIX/lib/python3/dist-packages/graspbox -> PREFIX/share/graspbox), or Python's prefix."""
    if _os.environ.get("GRASPBOX_DATA_DIR"):
        return
    here = _os.path.dirname(_os.path.abspath(__file__))
    for candidate in (
        _os.path.join(here, "..", "..", "share", "graspbox"),
        _os.path.join(here, "..", "..", "..", "..", "share", "graspbox"),
        _os.path.join(_sys.prefix, "share", "graspbox"),
    ):
        if _os.path.isfile(_os.path.join(candidate, "scenes", "default.scene.yaml")):
            _os.environ["GRASPBOX_DATA_DIR"] = _os.path.realpath(candidate)
            return


_find_resources()

from . import _graspbox  # noqa: E402  (after the resource folder is known)
from ._graspbox import Error  # noqa: E402,F401

__version__ = _graspbox.__version__

_MODEL_KEYS = (
    "scene", "robot", "hand", "object", "arm", "mount", "mount_xyz", "mount_rpy", "base_xyz",
    "base_rpy", "mass", "scale", "object_pose", "object_rest", "package_paths", "no_object",
)
_SEARCH_KEYS = (
    "seed", "count", "style", "samples", "time_ms", "final_test", "prefilter", "styles",
    "palm_candidates", "palm_ranking", "approach_from_base", "contact_model",
    "torsional_friction", "mu", "f_max", "k", "alpha", "delta_f",
)


def _fill(target, keys, values, what):
    for key, value in values.items():
        if key not in keys:
            raise TypeError(f"{what}: unexpected keyword argument '{key}'")
        if value is None:
            continue
        if key == "package_paths":
            value = [str(p) for p in value]
        elif isinstance(value, _os.PathLike):
            value = _os.fspath(value)
        elif key in ("mount_xyz", "mount_rpy", "base_xyz", "base_rpy", "object_pose"):
            value = [float(v) for v in value]
        setattr(target, key, value)
    return target


def _search_args(options, what):
    return _fill(_graspbox.SearchArgs(), _SEARCH_KEYS, options, what)


class Workspace:
    """Everything loaded for planning (robot, hand, environment, object), loaded once.

    Takes the CLI's model options: scene, robot, hand, object, arm, mount, mount_xyz, mount_rpy,
    base_xyz, base_rpy, mass, scale, object_pose (x y z roll pitch yaw), object_rest,
    package_paths. No option: the built-in scene. Its methods may be called from several threads
    at once."""

    def __init__(self, scene=None, robot=None, hand=None, object=None, no_object=False,
                 **options):
        """no_object: the scene's robot, hand and environment without its object (a base for
        with_object)."""
        options.update(scene=scene, robot=robot, hand=hand, object=object)
        if no_object:
            options["no_object"] = True
        self._ws = _graspbox.Workspace(
            _fill(_graspbox.ModelArgs(), _MODEL_KEYS, options, "Workspace"))

    def plan(self, seed=1, count=1, style=None, samples=None, time_ms=None, final_test=None,
             **options):
        """The ``plan --json`` dict. Further options: prefilter, styles, palm_candidates,
        palm_ranking, approach_from_base, contact_model, torsional_friction, mu, f_max, k, alpha, delta_f."""
        options.update(seed=seed, count=count, style=style, samples=samples, time_ms=time_ms,
                       final_test=final_test)
        return _json.loads(self._ws.plan_json(_search_args(options, "plan")))

    def path(self, grasp=None, seed=1, planner="prm", time=2.0, simplify_time=1.0, start=None,
             grasp_tries=3, **options):
        """The ``path --json`` dict: the approach to ``grasp`` (a plan dict, or None to plan one
        with the search options, as ``path`` does), with OMPL's ``planner`` (prm, lazyprm,
        rrtconnect) limited to ``time`` s and its simplification to ``simplify_time`` s (the
        CLI's --time and --simplify-time); ``start``: a scene file whose initial posture starts;
        ``grasp_tries``: as --grasp-tries, the grasps whose approaches are tried when the best
        one's is blocked (planning a grasp only)."""
        options.update(seed=seed)
        grasp_json = None if grasp is None else _json.dumps(grasp)
        start = None if start is None else _os.fspath(start)
        return _json.loads(self._ws.path_json(
            _search_args(options, "path"), grasp_json, planner, float(time), float(simplify_time),
            start, int(grasp_tries)))

    def with_object(self, object, **options):
        """This workspace's robot, hand and environment (shared, not loaded again) with another
        object, placed as a fresh Workspace(object=...) would place it: plans are the same.
        Options: mass, scale, object_pose, object_rest, package_paths."""
        options.update(object=object)
        for key in options:
            if key not in ("object", "mass", "scale", "object_pose", "object_rest",
                           "package_paths"):
                raise TypeError(f"with_object: unexpected keyword argument '{key}'")
        other = Workspace.__new__(Workspace)
        other._ws = self._ws.with_object(
            _fill(_graspbox.ModelArgs(), _MODEL_KEYS, options, "with_object"))
        return other

    def info(self):
        """The ``info --json`` dict."""
        return _json.loads(self._ws.info_json())

    @property
    def joint_names(self):
        """The robot's joint variables in order (the order of q_array)."""
        return self._ws.joint_names

    @property
    def initial_posture(self):
        """The start posture as a numpy vector in joint_names' order."""
        return self._ws.initial_posture

    def q_array(self, joints):
        """A name -> angle dict (a plan's "joints") as a numpy vector in joint_names' order;
        joints it does not name keep the initial posture's values."""
        import numpy

        q = numpy.array(self.initial_posture, dtype=float)
        index = {name: i for i, name in enumerate(self.joint_names)}
        for name, value in joints.items():
            if name not in index:
                raise Error(f"joint '{name}' is not a joint of the robot")
            q[index[name]] = value
        return q


def plan(scene=None, robot=None, hand=None, object=None, mass=None, seed=1, count=1, style=None,
         samples=None, time_ms=None, final_test=None, **options):
    """Loads the models and plans: the dict ``graspbox-cli plan --json`` prints for the same
    options. Other model and search options as for Workspace and Workspace.plan."""
    model = {k: options.pop(k) for k in list(options) if k in _MODEL_KEYS}
    ws = Workspace(scene=scene, robot=robot, hand=hand, object=object, mass=mass, **model)
    return ws.plan(seed=seed, count=count, style=style, samples=samples, time_ms=time_ms,
                   final_test=final_test, **options)


def closure(contacts, final_test=None):
    """The ``closure --json`` dict of a contacts document (docs/closure.md): a dict, or the path
    of a contacts file. final_test overrides the document's (fast, hull, combination)."""
    if isinstance(contacts, (str, _os.PathLike)):
        with open(contacts, "rb") as f:
            text = f.read().decode("utf-8")
    else:
        text = _json.dumps(contacts)
    return _json.loads(_graspbox.closure_json(text, final_test))


def pose_matrix(pose):
    """A pose of the plan JSON ({"position": [x, y, z], "rotation": [[...], ...]} or
    {"xyz":..., "quaternion_wxyz":...}) as a 4x4 numpy matrix."""
    import numpy

    T = numpy.eye(4)
    if "rotation" in pose:
        T[:3, :3] = numpy.array(pose["rotation"], dtype=float)
    elif "quaternion_wxyz" in pose:
        w, x, y, z = (float(v) for v in pose["quaternion_wxyz"])
        T[:3, :3] = [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    else:
        raise Error("pose: needs 'rotation' or 'quaternion_wxyz'")
    T[:3, 3] = pose.get("position", pose.get("xyz"))
    return T
