#include "scene/ScenarioRunner.h"

#include "collision/CollisionModel.h"
#include "hand/HandBounds.h"
#include "hand/HandDescription.h"
#include "model/Kinematics.h"
#include "path/ApproachPlanner.h"
#include "planner/GraspPlanner.h"
#include "planner/MotionPlanner.h"
#include "planner/Workspace.h"
#include "scene/GraspScene.h"
#include "scene/WindowCapture.h"
#include "scene/WorkspaceScene.h"
#include "search/GraspSearch.h"

#include <vtkCamera.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkWindowToImageFilter.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <sstream>

namespace graspbox::ui
{
namespace fs = std::filesystem;

std::vector<std::string> scenarioLayerNames()
{
  std::vector<std::string> out;
  for (int i = 0; i < static_cast<int>(Layer::Count); ++i)
    out.push_back(layerName(static_cast<Layer>(i)));
  return out;
}

namespace
{

constexpr double kPi = 3.14159265358979323846;

std::string joined(const std::vector<std::string>& names)
{
  std::string s;
  for (const auto& n : names)
    s += (s.empty() ? "" : ", ") + n;
  return s;
}

/// The state a scenario's steps change, and the scene that shows it.
class Runner
{
public:
  Runner(const Scenario& sc, const ScenarioRunOptions& options)
    : sc_(sc)
    , options_(options)
  {
  }
  Runner(const Runner&) = delete;
  Runner& operator=(const Runner&) = delete;
  ~Runner()
  {
    if (window_)
    {
      scene_.detachFrom(window_);
      window_->Finalize();
    }
  }

  ScenarioRunResult run()
  {
    load();
    camera_ = sc_.camera;
    // Without a `layers` list: the models and whatever a plan adds (contacts, friction cones).
    layers_ = sc_.layersGiven
      ? sc_.layers
      : std::vector<std::string>{ "robot", "object", "environment", "contacts", "cones" };
    checkCamera(camera_, 0);
    if (layers_)
      checkLayers(*layers_, 0);
    for (const ScenarioStep& s : sc_.steps)
    {
      if (s.camera)
        checkCamera(*s.camera, s.line);
      if (s.layers)
        checkLayers(*s.layers, s.line);
    }
    ScenarioRunResult result;
    if (sc_.steps.empty())
    {
      result.images.push_back(screenshot(sc_.screenshots().front()));
      return result;
    }
    for (const ScenarioStep& s : sc_.steps)
    {
      step(s);
      if (s.camera)
        camera_ = *s.camera;
      if (s.layers)
        layers_ = *s.layers;
      if (!s.screenshot.empty())
        result.images.push_back(screenshot(s.screenshot));
    }
    return result;
  }

private:
  [[noreturn]] void fail(int line, const std::string& fault) const
  {
    throw LoadError(sc_.sourceFile.empty() ? sc_.name : sc_.sourceFile,
      line > 0 ? "line " + std::to_string(line) + ": " + fault : fault);
  }

  void log(const std::string& line) const
  {
    if (options_.log)
      options_.log(line);
  }

  void load()
  {
    WorkspaceRequest req;
    req.sceneFile = sc_.sceneFile;
    req.robotFile = sc_.robotFile;
    req.handFile = sc_.handFile;
    req.objectFile = sc_.objectFile;
    req.mass = sc_.mass;
    ws_ = loadWorkspace(req);
    if (sc_.objectPose)
    {
      if (!ws_.object)
        fail(0, "'object_pose' given but the scenario has no object");
      ws_.object->pose = *sc_.objectPose;
    }
    q_ = ws_.initialPosture;
    showWorkspace(scene_, ws_);
  }

  void checkCamera(const ScenarioCamera& c, int line) const
  {
    if (!c.preset.empty())
    {
      try
      {
        cameraPresetFromName(c.preset);
      }
      catch (const InvalidArgument& e)
      {
        fail(line, std::string("camera: ") + e.what());
      }
    }
    if (!c.focalTarget.empty() && c.focalTarget != "object" && c.focalTarget != "palm" &&
      c.focalTarget != "grc" && ws_.robot->linkIndex(c.focalTarget) < 0)
      fail(line,
        "camera focal_point '" + c.focalTarget +
          "' is neither 'object', 'palm', 'grc' nor a link of " + ws_.robot->name());
    if (c.focalTarget == "object" && !ws_.object)
      fail(line, "camera focal_point 'object' but the scenario has no object");
    if ((c.focalTarget == "palm" || c.focalTarget == "grc") &&
      (!ws_.hand || ws_.hand->palmLinkIndex < 0))
      fail(
        line, "camera focal_point '" + c.focalTarget + "' but the robot has no hand description");
  }

  void checkLayers(const std::vector<std::string>& names, int line) const
  {
    for (const auto& n : names)
      if (layerFromName(n) == Layer::Count)
        fail(line, "unknown layer '" + n + "' (known: " + joined(scenarioLayerNames()) + ")");
  }

  Eigen::Vector3d focalPoint(const ScenarioCamera& c) const
  {
    if (c.focalPoint)
      return *c.focalPoint;
    if (c.focalTarget == "object")
      return ws_.object->pose * ws_.object->mesh.bounds().center();
    if (c.focalTarget == "palm" || c.focalTarget == "grc")
    {
      const Eigen::Isometry3d palm = linkPose(*ws_.robot, q_, ws_.hand->palmLinkIndex);
      // "grc": the centre of the one GRC shown (a style step, or the planned style), else the palm.
      const GraspStyle* style =
        grcStyles_.size() == 1 ? ws_.hand->style(grcStyles_.front()) : nullptr;
      if (c.focalTarget == "grc" && style)
        return palm * style->grc.position;
      return palm.translation();
    }
    return linkPose(*ws_.robot, q_, ws_.robot->linkIndex(c.focalTarget)).translation();
  }

  void applyCamera()
  {
    const ScenarioCamera& c = camera_;
    if (c.preset == "hand" && ws_.hand && ws_.hand->palmLinkIndex >= 0)
    {
      // The palm, the fingers and the one GRC shown (a style step, or the planned style).
      const GraspStyle* style =
        grcStyles_.size() == 1 ? ws_.hand->style(grcStyles_.front()) : nullptr;
      scene_.frameBox(handBounds(*ws_.robot, *ws_.hand, q_, style));
    }
    else if (!c.preset.empty())
    {
      scene_.setCamera(cameraPresetFromName(c.preset));
    }
    else
    {
      const Eigen::Vector3d focal = focalPoint(c);
      const Eigen::Vector3d pos = c.position ? *c.position : focal + *c.offset;
      const Eigen::Vector3d view = (focal - pos).normalized();
      if (view.cross(c.up.normalized()).norm() < 1e-6)
        fail(0, "camera: the up vector is parallel to the viewing direction");
      scene_.setCamera(pos, focal, c.up.normalized(), c.viewAngleDeg);
      scene_.renderer()->GetActiveCamera()->OrthogonalizeViewUp();
    }
    if (c.zoom != 1.0)
      scene_.renderer()->GetActiveCamera()->Zoom(c.zoom);
    scene_.renderer()->ResetCameraClippingRange();
  }

  void applyLayers()
  {
    if (!layers_)
      return;
    for (int i = 0; i < static_cast<int>(Layer::Count); ++i)
    {
      const auto layer = static_cast<Layer>(i);
      bool on = false;
      for (const auto& n : *layers_)
        on = on || layerFromName(n) == layer;
      scene_.setLayerVisible(layer, on);
    }
  }

  /// Overlays that are computed only when shown: OCPs and GRCs.
  void updateOverlays()
  {
    if (scene_.layerVisible(Layer::Ocps) && !ocpsShown_ && ws_.object)
    {
      if (ocps_.empty())
        ocps_ = workspaceOcps(ws_);
      showOcps(scene_, ws_, ocps_);
      ocpsShown_ = true;
    }
    if (scene_.layerVisible(Layer::Grcs))
      showGrcs(scene_, ws_, q_, grcStyles_);
  }

  std::string screenshot(const std::string& name)
  {
    std::error_code ec;
    fs::create_directories(options_.outputDir, ec);
    if (ec)
      throw RenderError(
        "cannot create the output folder " + options_.outputDir + ": " + ec.message());
    showPosture(scene_, ws_, q_);
    applyLayers();
    updateOverlays();
    applyCamera();
    const std::string file = (fs::path(options_.outputDir) / name).string();
    render(file);
    log("wrote " + file);
    return file;
  }

  /// One offscreen window for the whole scenario (one X connection), as GraspScene::renderToPng
  /// draws: no multisampling, no FXAA, the back buffer read as RGB.
  void render(const std::string& file)
  {
    if (!window_)
    {
      const char* display = std::getenv("DISPLAY");
      if (!options_.displayId && (!display || !*display))
        throw RenderError(
          "no X display (DISPLAY is not set): offscreen rendering needs an X server such as Xvfb");
      window_ = vtkSmartPointer<vtkRenderWindow>::New();
      if (options_.displayId)
        window_->SetDisplayId(options_.displayId);
      window_->SetOffScreenRendering(1);
      window_->SetMultiSamples(0);
      window_->SetSize(sc_.width, sc_.height);
      scene_.attachTo(window_);
    }
    scene_.renderer()->ResetCameraClippingRange();
    if (!writeWindowPng(window_, file))
      throw RenderError("cannot write " + file);
  }

  void step(const ScenarioStep& s)
  {
    switch (s.action)
    {
      case ScenarioAction::Show:
        break;
      case ScenarioAction::Plan:
        plan(s);
        break;
      case ScenarioAction::SearchEvent:
        searchEvent(s);
        break;
      case ScenarioAction::PathTime:
        pathTime(s);
        break;
      case ScenarioAction::Style:
        style(s);
        break;
      case ScenarioAction::Joints:
        joints(s);
        break;
      case ScenarioAction::Reachability:
        reachabilityOf(s);
        break;
    }
  }

  void plan(const ScenarioStep& s)
  {
    if (!ws_.hand || !ws_.object)
      fail(s.line, "plan: the scenario needs a hand description and an object");
    PlanRequest req;
    req.search.seed = s.seed;
    req.search.style = s.planStyle;
    if (s.maxSamples)
      req.search.maxSamples = *s.maxSamples;
    // A generous wall-clock budget: a search cut short by time is not reproducible.
    req.search.timeBudgetMs = 600000.0;
    req.trace = true;
    try
    {
      plan_ = planGrasp(ws_, req);
    }
    catch (const Error& e)
    {
      fail(s.line, std::string("plan: ") + e.what());
    }
    planSeed_ = s.seed;
    path_.reset();
    scene_.setRoadmap({}, {}, {});
    mu_ = req.search.closure.mu;
    coneEdges_ = req.search.closure.k;
    const SearchResult& r = plan_->search;
    ocps_ = r.ocps;
    ocpsShown_ = false;
    if (!r.found())
    {
      std::ostringstream msg;
      msg << "plan (seed " << s.seed << "): no grasp found, status " << statusName(r.status)
          << " after " << r.samples << " samples";
      if (s.requireGrasp)
        fail(s.line, msg.str() + " (set require_grasp: false to go on)");
      log(msg.str());
      grcStyles_ = { r.styleId };
      showContacts({});
      return;
    }
    const Grasp& g = r.grasps.front();
    q_ = g.q;
    grcStyles_ = { g.styleId };
    showContacts(g.contacts);
    showWrenchView(scene_, ws_, r, g, ClosureParameters{});
    std::ostringstream msg;
    msg << "plan (seed " << s.seed << "): style " << g.styleId << ", sample " << g.sample << ", "
        << g.contacts.size() << " contacts, " << plan_->trace.size() << " trace events";
    log(msg.str());
  }

  void searchEvent(const ScenarioStep& s)
  {
    if (!plan_)
      fail(s.line, "search_event: needs a 'plan' step before it");
    const SearchTrace& trace = plan_->trace;
    const long n = static_cast<long>(trace.size());
    const long k = s.event < 0 ? n + s.event : s.event;
    if (k < 0 || k >= n)
      fail(s.line,
        "search_event " + std::to_string(s.event) + " is out of range: the trace has " +
          std::to_string(n) + " events");
    // Events without a posture (style selection) show the last posture before them.
    for (long i = k; i >= 0; --i)
      if (trace[i].q.size() == ws_.robot->dof())
      {
        q_ = trace[i].q;
        break;
      }
    const SearchEvent& ev = trace[k];
    showContacts(ev.contacts);
    grcStyles_ = { plan_->search.styleId };
    log("search_event " + std::to_string(k) + ": " + stageName(ev.stage) +
      (ev.ok ? " ok" : " failed") + (ev.reason.empty() ? "" : " (" + ev.reason + ")"));
  }

  void pathTime(const ScenarioStep& s)
  {
    if (!plan_ || !plan_->search.found())
      fail(s.line, "path_time: needs a 'plan' step that found a grasp before it");
    if (!path_)
    {
      const Grasp& g = plan_->search.grasps.front();
      const PathProblem problem = pathProblemFor(ws_, g, ws_.initialPosture);
      PathRequest req;
      req.seed = planSeed_;
      // Bounded by the roadmap size and the simplifier's rounds; the clock is only a safety net
      // (a planner or a simplification stopped by it is not reproducible).
      req.timeLimit = 600.0;
      req.simplifyTimeLimit = 600.0;
      try
      {
        path_ = planApproach(problem, req);
      }
      catch (const Error& e)
      {
        fail(s.line, std::string("path_time: ") + e.what());
      }
      if (!path_->found())
        fail(s.line,
          std::string("path_time: no approach path (") + pathStatusName(path_->status) + ": " +
            path_->reason + ")");
      // The roadmap (palm positions) and the path of the palm, for the roadmap layer.
      std::vector<Eigen::Vector3d> palmPath;
      for (const TrajectoryPoint& p : path_->trajectory)
        palmPath.push_back(linkPose(*ws_.robot, p.q, ws_.hand->palmLinkIndex).translation());
      scene_.setRoadmap(path_->roadmap.palmPositions, path_->roadmap.edges, palmPath);
      log("path: " + path_->planner + ", " + std::to_string(path_->trajectory.size()) +
        " points, " + std::to_string(path_->trajectory.back().t) + " s");
    }
    const std::vector<TrajectoryPoint>& traj = path_->trajectory;
    const double t = std::min(s.time, traj.back().t);
    std::size_t i = 1;
    while (i < traj.size() && traj[i].t < t)
      ++i;
    if (i >= traj.size())
      q_ = traj.back().q;
    else
    {
      const double span = traj[i].t - traj[i - 1].t;
      const double a = span > 0 ? (t - traj[i - 1].t) / span : 1.0;
      q_ = (1 - a) * traj[i - 1].q + a * traj[i].q;
      ws_.robot->applyMimic(q_);
    }
    showContacts(
      t >= traj.back().t ? plan_->search.grasps.front().contacts : std::vector<Contact>{});
  }

  void showContacts(const std::vector<Contact>& contacts)
  {
    std::vector<SceneContact> list;
    for (const Contact& c : contacts)
    {
      SceneContact sc;
      sc.position = c.position;
      sc.normal = c.normal;
      list.push_back(sc);
    }
    scene_.setContacts(list, mu_, coneEdges_);
  }

  /// The hand's style named by s.style (a Kapandji id or a name); fails naming the ids.
  const GraspStyle& findStyle(const ScenarioStep& s, const char* action)
  {
    if (!ws_.hand)
      fail(s.line, std::string(action) + ": the robot has no hand description");
    for (const GraspStyle& st : ws_.hand->styles)
      if (std::to_string(st.id) == s.style || st.name == s.style)
        return st;
    std::vector<std::string> ids;
    for (const GraspStyle& st : ws_.hand->styles)
      ids.push_back(std::to_string(st.id));
    fail(s.line,
      std::string(action) + " '" + s.style + "' is not a style of the hand (ids: " + joined(ids) +
        ")");
  }

  void style(const ScenarioStep& s)
  {
    const GraspStyle& found = findStyle(s, "style");
    q_ = applyPosture(*ws_.robot, q_, found.referencePosture);
    grcStyles_ = { found.id };
    showContacts({});
  }

  void reachabilityOf(const ScenarioStep& s)
  {
    const GraspStyle& found = findStyle(s, "reachability");
    if (!ws_.object)
      fail(s.line, "reachability: the scenario has no object");
    try
    {
      showReachability(scene_, reachability(ws_, found.id, ws_.initialPosture));
    }
    catch (const Error& e)
    {
      fail(s.line, std::string("reachability: ") + e.what());
    }
  }

  void joints(const ScenarioStep& s)
  {
    std::map<std::string, double> posture;
    for (const auto& [name, value] : s.joints)
    {
      const int j = ws_.robot->jointIndex(name);
      if (j < 0 || !ws_.robot->joint(j).movable())
        fail(s.line, "joints: '" + name + "' is not a movable joint of " + ws_.robot->name());
      const Joint& joint = ws_.robot->joint(j);
      if (joint.isMimic())
        fail(s.line, "joints: '" + name + "' is a mimic joint; set its leader instead");
      const bool prismatic = joint.type == JointType::Prismatic;
      const double v = prismatic ? value : value * kPi / 180.0;
      if (joint.type != JointType::Continuous && (v < joint.lower - 1e-9 || v > joint.upper + 1e-9))
      {
        std::ostringstream msg;
        const double scale = prismatic ? 1.0 : 180.0 / kPi;
        msg << "joints: " << name << " = " << value << (prismatic ? " m" : " deg")
            << " is outside its limits [" << joint.lower * scale << ", " << joint.upper * scale
            << "]";
        fail(s.line, msg.str());
      }
      posture[name] = v;
    }
    q_ = applyPosture(*ws_.robot, q_, posture);
  }

  const Scenario& sc_;
  const ScenarioRunOptions& options_;
  Workspace ws_;
  GraspScene scene_;
  Eigen::VectorXd q_;
  ScenarioCamera camera_;
  std::optional<std::vector<std::string>> layers_;
  std::vector<ObjectConvexPolygon> ocps_;
  bool ocpsShown_ = false;
  vtkSmartPointer<vtkRenderWindow> window_; ///< created at the first screenshot
  std::vector<int> grcStyles_;              ///< GRCs shown: these styles; empty: every style
  double mu_ = 0.5;
  int coneEdges_ = 8;
  std::uint64_t planSeed_ = 1;
  std::optional<PlanResult> plan_;
  std::optional<PathResult> path_;
};

} // namespace

ScenarioRunResult runScenario(const Scenario& scenario, const ScenarioRunOptions& options)
{
  return Runner(scenario, options).run();
}

} // namespace graspbox::ui
