// graspbox._graspbox: the C++ side of the Python module. Thin, as graspbox-cli is: keyword
// arguments become core's requests (the same names and defaults as the CLI's options), core plans,
// and the documents come back as the JSON text the CLI prints; graspbox/__init__.py turns them
// into dicts. The GIL is released while core works; core's errors become graspbox.Error with the
// CLI's one-line message.
#include "closure/ClosureTest.h"
#include "geometry/Rpy.h"
#include "io/BatchFile.h"
#include "io/ContactsFile.h"
#include "io/PathJson.h"
#include "io/TraceJson.h"
#include "planner/GraspPlanner.h"
#include "planner/InfoReport.h"
#include "planner/MotionPlanner.h"
#include "planner/RequestOptions.h"
#include "planner/Workspace.h"
#include "util/Error.h"
#include "util/Version.h"

#include <atomic>
#include <cmath>
#include <functional>
#include <memory>
#include <optional>
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <string>
#include <vector>

namespace py = pybind11;
using namespace graspbox;

namespace
{

using OptStr = std::optional<std::string>;
using Triple = std::optional<std::vector<double>>;

Eigen::Isometry3d poseOf(const Triple& xyz, const Triple& rpy, const char* what)
{
  return poseFromValues(
    xyz.value_or(std::vector<double>{}), rpy.value_or(std::vector<double>{}), what);
}

// The model options of graspbox-cli (ModelOptions), by keyword.
struct ModelArgs
{
  OptStr scene, robot, hand, object, arm, mount;
  Triple mountXyz, mountRpy, baseXyz, baseRpy;
  std::optional<double> mass, scale;
  std::optional<std::vector<double>> objectPose;
  std::optional<int> objectRest;
  std::vector<std::string> packagePaths;
  bool noObject = false;

  WorkspaceRequest request() const
  {
    if (arm && (!robot || !mount))
      throw InvalidArgument("arm needs robot (the hand URDF) and mount (the arm link)");
    if (!arm && (mount || mountXyz || mountRpy))
      throw InvalidArgument("mount, mount_xyz and mount_rpy need arm");
    if (!robot && (baseXyz || baseRpy))
      throw InvalidArgument("base_xyz and base_rpy need robot");
    if (objectPose && objectPose->size() != 6)
      throw InvalidArgument("object_pose: X Y Z ROLL PITCH YAW, 6 values");
    if (objectRest && *objectRest < 0)
      throw InvalidArgument("object_rest: a rest index >= 0");
    WorkspaceRequest r;
    r.sceneFile = scene.value_or("");
    r.robotFile = robot.value_or("");
    r.handFile = hand.value_or("");
    r.objectFile = object.value_or("");
    r.armFile = arm.value_or("");
    r.mount.link = mount.value_or("");
    r.mount.transform = poseOf(mountXyz, mountRpy, "mount_xyz/mount_rpy");
    if (baseXyz || baseRpy)
      r.basePose = poseOf(baseXyz, baseRpy, "base_xyz/base_rpy");
    r.mass = mass;
    r.unitScale = scale;
    if (objectPose)
      r.objectPose = poseOf(std::vector<double>(objectPose->begin(), objectPose->begin() + 3),
        std::vector<double>(objectPose->begin() + 3, objectPose->end()), "object_pose");
    r.objectRest = objectRest;
    r.packagePaths = packagePaths;
    r.noObject = noObject;
    return r;
  }
};

// The search options of `plan` and `path`, by keyword; unset ones keep SearchRequest's and
// ClosureParameters' defaults (as the CLI's do).
struct SearchArgs
{
  std::uint64_t seed = 1;
  int count = 1;
  std::optional<int> style, samples;
  std::optional<double> timeMs;
  OptStr finalTest, prefilter, styles, palmCandidates, palmRanking, contactModel;
  bool approachFromBase = false;
  std::optional<double> torsionalFriction, mu, fMax, alpha, deltaF;
  std::optional<int> k;

  SearchRequest request() const
  {
    SearchRequest r;
    r.seed = seed;
    r.count = count;
    r.style = style;
    if (count < 1 || (samples && *samples < 1) || (timeMs && !(*timeMs > 0)))
      throw InvalidArgument("count, samples and time_ms must be positive");
    if (samples)
      r.maxSamples = *samples;
    if (timeMs)
      r.timeBudgetMs = *timeMs;
    setFinalTest(r.closure, finalTest.value_or("fast"));
    setPrefilter(r, prefilter.value_or("none"));
    setStyleOrder(r, styles.value_or("in-turn"));
    setPalmCandidates(r, palmCandidates.value_or("extended"));
    setPalmRanking(r, palmRanking.value_or("wrist-norm"));
    r.palmScoring.approachFromBase = approachFromBase;
    if (contactModel)
      setContactModel(r, *contactModel);
    if (torsionalFriction && !(*torsionalFriction > 0))
      throw InvalidArgument("torsional_friction must be > 0");
    r.torsionalFriction = torsionalFriction;
    closure(r);
    return r;
  }

private:
  void closure(SearchRequest& r) const
  {
    auto set = [](const std::optional<double>& v, double& field, bool& given, bool positive,
                 const char* name)
    {
      if (!v)
        return;
      if (!std::isfinite(*v) || (positive && !(*v > 0)))
        throw InvalidArgument(std::string(name) + (positive ? " must be > 0" : " must be finite"));
      field = *v;
      given = true;
    };
    set(mu, r.closure.mu, r.closureGiven.mu, true, "mu");
    set(fMax, r.closure.f_max, r.closureGiven.fMax, true, "f_max");
    set(alpha, r.closure.alpha, r.closureGiven.alpha, true, "alpha");
    set(deltaF, r.closure.delta_f, r.closureGiven.deltaF, false, "delta_f");
    if (k)
    {
      if (*k < 3 || *k > 64)
        throw InvalidArgument("k must be in [3, 64]");
      r.closure.k = *k;
      r.closureGiven.k = true;
    }
  }
};

// Runs `work` without the GIL, polling Ctrl-C (on the main thread) through the plan's cancel
// hook: an interrupted plan raises KeyboardInterrupt instead of running to its budget.
struct Interruptible
{
  std::atomic<bool> interrupted{ false };
  std::function<bool()> hook()
  {
    return [this]
    {
      if (!interrupted)
      {
        py::gil_scoped_acquire gil;
        if (PyErr_CheckSignals() != 0)
          interrupted = true;
      }
      return interrupted.load();
    };
  }
  void raiseIfInterrupted() const
  {
    if (interrupted)
      throw py::error_already_set();
  }
};

class PyWorkspace
{
public:
  explicit PyWorkspace(std::shared_ptr<const Workspace> ws)
    : ws_(std::move(ws))
  {
  }

  explicit PyWorkspace(const ModelArgs& args)
  {
    const WorkspaceRequest r = args.request();
    py::gil_scoped_release release;
    ws_ = std::make_shared<const Workspace>(loadWorkspace(r));
  }

  /// This workspace's robot, hand and environment with another object (core's withObject).
  PyWorkspace withObjectOf(const ModelArgs& args) const
  {
    if (!args.object)
      throw InvalidArgument("with_object needs an object file");
    const WorkspaceRequest r = args.request();
    py::gil_scoped_release release;
    return PyWorkspace(std::make_shared<const Workspace>(withObject(*ws_, r)));
  }

  std::string info() const
  {
    py::gil_scoped_release release;
    return toJson(makeInfoReport(*ws_));
  }

  std::string plan(const SearchArgs& args) const
  {
    PlanRequest request;
    request.search = args.request();
    Interruptible stop;
    request.cancelled = stop.hook();
    std::string json;
    {
      py::gil_scoped_release release;
      json = planResultToJson(*ws_, planGrasp(*ws_, request), true);
    }
    stop.raiseIfInterrupted();
    return json;
  }

  std::string path(const SearchArgs& args, const OptStr& graspJson, const std::string& planner,
    double timeS, double simplifyS, const OptStr& startScene, int graspTries) const
  {
    if (!(timeS > 0) || !(simplifyS > 0))
      throw InvalidArgument("time and simplify_time must be > 0");
    if (graspTries < 1 || graspTries > 100)
      throw InvalidArgument("grasp_tries must be in 1..100");
    PathRequest request;
    request.planner = parsePlanner(planner);
    request.timeLimit = timeS;
    request.simplifyTimeLimit = simplifyS;
    request.seed = args.seed;
    PlanRequest planRequest;
    planRequest.search = args.request();
    Interruptible stop;
    planRequest.cancelled = stop.hook();
    request.cancelled = stop.hook();
    std::string json;
    {
      py::gil_scoped_release release;
      json = pathJson(planRequest, graspJson, startScene, request, graspTries);
    }
    stop.raiseIfInterrupted();
    return json;
  }

  /// The batch line of (object, seed): this workspace's plan, or the error planning raised.
  std::string planLine(const std::string& object, const SearchArgs& args, bool withTiming) const
  {
    PlanRequest request;
    request.search = args.request();
    py::gil_scoped_release release;
    try
    {
      return batchPlanLine(
        object, args.seed, planResultToJson(*ws_, planGrasp(*ws_, request), withTiming));
    }
    catch (const Error& e)
    {
      return batchErrorLine(object, args.seed, e.what());
    }
  }

  std::vector<std::string> jointNames() const
  {
    std::vector<std::string> names;
    for (int v = 0; v < ws_->robot->dof(); ++v)
      names.push_back(ws_->robot->joint(ws_->robot->variableJoint(v)).name);
    return names;
  }

  Eigen::VectorXd initialPosture() const
  {
    return ws_->initialPosture;
  }

private:
  std::string pathJson(const PlanRequest& planRequest, const OptStr& graspJson,
    const OptStr& startScene, const PathRequest& request, int graspTries) const
  {
    Eigen::VectorXd start = ws_->initialPosture;
    if (startScene)
    {
      WorkspaceRequest sr;
      sr.sceneFile = *startScene;
      sr.buildModels = false; // only its posture is taken
      start = loadWorkspace(sr).initialPosture;
      if (start.size() != ws_->robot->dof())
        throw Error(*startScene + ": its robot does not match");
    }
    if (graspJson)
      return pathResultToJson(*ws_->robot,
        planGraspPath(*ws_, graspFromJson(*graspJson, "grasp", *ws_), start, request), true);
    // As graspbox-cli path: a blocked approach moves on to the next grasps.
    const GraspPathResult r = planGraspWithPath(*ws_, planRequest, start, request, graspTries);
    if (!r.plan.search.found())
      throw Error(
        std::string("no grasp found (") + statusName(r.plan.search.status) + "), so no path");
    return pathResultToJson(*ws_->robot, r.path, true);
  }

  std::shared_ptr<const Workspace> ws_;
};

std::string closureJson(const std::string& contactsJson, const OptStr& finalTest)
{
  ContactsProblem problem = parseContactsJson(contactsJson, "contacts");
  if (finalTest)
    setFinalTest(problem.params, *finalTest);
  py::gil_scoped_release release;
  return closureReportToJson(evaluateClosure(problem.contacts, problem.params), true);
}

} // namespace

PYBIND11_MODULE(_graspbox, m)
{
  m.doc() = "Graspbox's planner (Harada, Kaneko & Kanehiro, ICRA 2008); use the graspbox package.";
  m.attr("__version__") = kVersion;
  py::register_exception<Error>(m, "Error", PyExc_RuntimeError);

  py::class_<ModelArgs>(m, "ModelArgs")
    .def(py::init<>())
    .def_readwrite("scene", &ModelArgs::scene)
    .def_readwrite("robot", &ModelArgs::robot)
    .def_readwrite("hand", &ModelArgs::hand)
    .def_readwrite("object", &ModelArgs::object)
    .def_readwrite("arm", &ModelArgs::arm)
    .def_readwrite("mount", &ModelArgs::mount)
    .def_readwrite("mount_xyz", &ModelArgs::mountXyz)
    .def_readwrite("mount_rpy", &ModelArgs::mountRpy)
    .def_readwrite("base_xyz", &ModelArgs::baseXyz)
    .def_readwrite("base_rpy", &ModelArgs::baseRpy)
    .def_readwrite("mass", &ModelArgs::mass)
    .def_readwrite("scale", &ModelArgs::scale)
    .def_readwrite("object_pose", &ModelArgs::objectPose)
    .def_readwrite("object_rest", &ModelArgs::objectRest)
    .def_readwrite("package_paths", &ModelArgs::packagePaths)
    .def_readwrite("no_object", &ModelArgs::noObject);

  py::class_<SearchArgs>(m, "SearchArgs")
    .def(py::init<>())
    .def_readwrite("seed", &SearchArgs::seed)
    .def_readwrite("count", &SearchArgs::count)
    .def_readwrite("style", &SearchArgs::style)
    .def_readwrite("samples", &SearchArgs::samples)
    .def_readwrite("time_ms", &SearchArgs::timeMs)
    .def_readwrite("final_test", &SearchArgs::finalTest)
    .def_readwrite("prefilter", &SearchArgs::prefilter)
    .def_readwrite("styles", &SearchArgs::styles)
    .def_readwrite("palm_candidates", &SearchArgs::palmCandidates)
    .def_readwrite("palm_ranking", &SearchArgs::palmRanking)
    .def_readwrite("approach_from_base", &SearchArgs::approachFromBase)
    .def_readwrite("contact_model", &SearchArgs::contactModel)
    .def_readwrite("torsional_friction", &SearchArgs::torsionalFriction)
    .def_readwrite("mu", &SearchArgs::mu)
    .def_readwrite("f_max", &SearchArgs::fMax)
    .def_readwrite("k", &SearchArgs::k)
    .def_readwrite("alpha", &SearchArgs::alpha)
    .def_readwrite("delta_f", &SearchArgs::deltaF);

  py::class_<PyWorkspace>(m, "Workspace")
    .def(py::init<const ModelArgs&>())
    .def("info_json", &PyWorkspace::info)
    .def("with_object", &PyWorkspace::withObjectOf)
    .def("plan_json", &PyWorkspace::plan)
    .def("path_json", &PyWorkspace::path, py::arg("search"), py::arg("grasp_json"),
      py::arg("planner"), py::arg("time"), py::arg("simplify_time"), py::arg("start_scene"),
      py::arg("grasp_tries"))
    .def("plan_line", &PyWorkspace::planLine, py::arg("object"), py::arg("search"),
      py::arg("with_timing"))
    .def_property_readonly("joint_names", &PyWorkspace::jointNames)
    .def_property_readonly("initial_posture", &PyWorkspace::initialPosture);

  py::class_<BatchFile>(m, "BatchFile")
    .def(py::init<const std::string&>())
    .def("written", &BatchFile::written)
    .def("append_line", &BatchFile::appendLine)
    .def_property_readonly("resumed_lines", &BatchFile::resumedLines)
    .def("summary_text",
      [](const BatchFile& f, const std::vector<std::string>& objects)
      { return batchSummaryText(f.summary(objects)); });
  m.def(
    "batch_error_line", &batchErrorLine, py::arg("object"), py::arg("seed"), py::arg("message"));

  m.def("closure_json", &closureJson, py::arg("contacts_json"), py::arg("final_test"));
}
