#include "Commands.h"

#include "geometry/Rpy.h"
#include "io/ContactsFile.h"
#include "io/PathJson.h"
#include "io/TraceJson.h"
#include "planner/GraspPlanner.h"
#include "planner/InfoReport.h"
#include "planner/MotionPlanner.h"
#include "planner/RequestOptions.h"
#include "util/Error.h"

#include <fstream>
#include <iostream>

namespace graspbox::cli
{

void ModelOptions::add(CLI::App* cmd)
{
  cmd->add_option("--scene", scene, "scene file (*.scene.yaml); default: the built-in scene");
  cmd->add_option("--robot", robot, "robot URDF (replaces the scene's robot)");
  cmd->add_option("--hand", hand, "hand description file (*.yaml) for the robot");
  cmd->add_option("--arm", arm,
    "arm URDF: the robot is then --robot (a hand URDF) mounted on the arm's --mount link");
  cmd->add_option("--mount", mountLink, "with --arm: the arm link the hand's root is fixed to");
  cmd->add_option("--mount-xyz", mountXyz, "with --arm: the hand root in the mount link, m")
    ->expected(3);
  cmd->add_option("--mount-rpy", mountRpy, "with --arm: the hand root's roll pitch yaw, rad")
    ->expected(3);
  cmd->add_option("--base-xyz", baseXyz, "with --robot: the robot's base in the world, m")
    ->expected(3);
  cmd->add_option("--base-rpy", baseRpy, "with --robot: the base's roll pitch yaw, rad")
    ->expected(3);
  cmd->add_option("--object", object, "object: mesh file, *.object.yaml sidecar, or one-link URDF");
  cmd->add_option("--mass", mass, "object mass in kg (overrides the file's)");
  cmd->add_option("--scale", scale, "object mesh units to metres, e.g. 0.001 for millimetres");
  cmd
    ->add_option("--object-pose", objectPose,
      "object frame in the world: X Y Z ROLL PITCH YAW (m, rad); default: the file's pose, else "
      "at rest on the support")
    ->expected(6);
  cmd
    ->add_option("--object-rest", objectRest,
      "rest the object on the support in its N-th stable rest (info --json: object.rest_poses)")
    ->check(CLI::NonNegativeNumber);
  cmd->add_option(
    "--package-path", packagePaths, "folder searched for package://NAME/... (repeatable)");
}

WorkspaceRequest ModelOptions::request() const
{
  WorkspaceRequest r;
  if (!arm.empty() && (robot.empty() || mountLink.empty()))
    throw InvalidArgument("--arm needs --robot (the hand URDF) and --mount LINK");
  if (arm.empty() && (!mountLink.empty() || !mountXyz.empty() || !mountRpy.empty()))
    throw InvalidArgument("--mount, --mount-xyz and --mount-rpy need --arm");
  if (robot.empty() && (!baseXyz.empty() || !baseRpy.empty()))
    throw InvalidArgument("--base-xyz and --base-rpy need --robot");
  r.armFile = arm;
  r.mount.link = mountLink;
  r.mount.transform = poseFromValues(mountXyz, mountRpy, "--mount-xyz/--mount-rpy");
  if (!baseXyz.empty() || !baseRpy.empty())
    r.basePose = poseFromValues(baseXyz, baseRpy, "--base-xyz/--base-rpy");
  r.sceneFile = scene;
  r.robotFile = robot;
  r.handFile = hand;
  r.objectFile = object;
  r.mass = mass;
  r.unitScale = scale;
  r.packagePaths = packagePaths;
  if (objectPose.size() == 6)
    r.objectPose = poseFromValues({ objectPose.begin(), objectPose.begin() + 3 },
      { objectPose.begin() + 3, objectPose.end() }, "--object-pose");
  r.objectRest = objectRest;
  return r;
}

Commands::Commands(CLI::App& app)
  : app_(app)
{
  CLI::App* info = app.add_subcommand("info",
    "print the robot's joints and links, the object's "
    "solid properties, and a collision check");
  models_.add(info);
  info->add_flag("--json", json_, "print one JSON object (keys in docs/cli.md)");
  handlers_.push_back({ info, [this] { return this->info(); } });

  CLI::App* closure = app.add_subcommand("closure",
    "force-closure tests of a contact set "
    "(ellipsoid eq. 3, qhull wrench hull, holding test)");
  closure->add_option("--contacts", contactsFile_, "contacts file (JSON, docs/closure.md)")
    ->required();
  closure
    ->add_option("--final-test", closureFinalTest_,
      "override the file's final_test: fast (expanding polytope + LP), hull (qhull union hull + "
      "LP, the reference) or combination (union hull + the paper's combination hull)")
    ->check(CLI::IsMember({ "fast", "hull", "combination" }));
  closure->add_flag("--json", json_, "print one JSON object");
  handlers_.push_back({ closure, [this] { return this->closure(); } });

  CLI::App* plan = app.add_subcommand("plan",
    "plan a grasp (style selection, nominal palm pose, "
    "sampling search, both force-closure tests)");
  models_.add(plan);
  plan->add_option("--style", plan_.style, "force a grasp style (Kapandji number, e.g. 229)");
  plan->add_option("--seed", plan_.seed, "seed of every random choice (same seed, same result)");
  plan->add_option("--count", plan_.count, "find up to N grasps, ranked by epsilon")
    ->check(CLI::PositiveNumber);
  plan->add_option("--samples", plan_.maxSamples, "palm sample budget")
    ->check(CLI::PositiveNumber)
    ->capture_default_str();
  plan->add_option("--time", plan_.timeBudgetMs, "time budget in ms")
    ->check(CLI::PositiveNumber)
    ->capture_default_str();
  addClosureOptions(plan);
  plan->add_option("--trace", plan_.trace, "write every step of the search to this JSON file");
  plan->add_flag("--json", json_, "print one JSON object (keys in docs/cli.md)");
  handlers_.push_back({ plan, [this] { return this->plan(); } });

  CLI::App* path = app.add_subcommand("path",
    "plan a grasp (or read one) and the motion to it: intermediate "
    "goal, OMPL planner around the table, approach, closing");
  models_.add(path);
  path->add_option(
    "--grasp", path_.grasp, "a `plan --json` file to use instead of planning a grasp");
  path->add_option(
    "--start", path_.start, "start posture: a scene file whose initial_posture is used");
  path->add_option("--planner", path_.planner, "prm, lazyprm or rrtconnect")
    ->check(CLI::IsMember({ "prm", "lazyprm", "rrtconnect" }));
  path->add_option("--time", path_.time, "planning time limit in s")
    ->check(CLI::PositiveNumber)
    ->capture_default_str();
  path
    ->add_option("--simplify-time", path_.simplifyTime,
      "time limit of the path simplification in s (it ends earlier when nothing improves)")
    ->check(CLI::PositiveNumber)
    ->capture_default_str();
  path
    ->add_option("--grasp-tries", path_.graspTries,
      "grasps whose approaches are tried when the best grasp's is blocked (invalid_goal): the "
      "search goes on for this many grasps and their approaches are planned best first")
    ->check(CLI::Range(1, 100))
    ->capture_default_str();
  path->add_option("--seed", plan_.seed, "seed of the grasp search and the path planner");
  path->add_option("--style", plan_.style, "force a grasp style");
  addClosureOptions(path);
  path->add_option("--trajectory", path_.trajectory, "write the trajectory as CSV to this file");
  path->add_flag("--json", json_, "print one JSON object (keys in docs/path.md)");
  handlers_.push_back({ path, [this] { return this->path(); } });
  addHandCommands(app);
  addBatchCommand(app);
  addExportCommand(app);
}

void Commands::addClosureOptions(CLI::App* cmd)
{
  cmd
    ->add_option("--styles", plan_.styles,
      "in-turn (every kept style, best first, each with its share of the budgets; default) or "
      "best (the paper's single best style)")
    ->check(CLI::IsMember({ "in-turn", "best" }));
  cmd
    ->add_option("--palm-candidates", plan_.palmCandidates,
      "extended (the paper's nominal palm poses, then slid, tilted and raised variants; "
      "default) or paper")
    ->check(CLI::IsMember({ "extended", "paper" }));
  cmd
    ->add_option("--palm-ranking", plan_.palmRanking,
      "wrist-norm (the paper's centred palm poses by wrist norm, then the variants; default) or "
      "score (all by wrist norm + clearance to the support + the approach side; docs/search.md)")
    ->check(CLI::IsMember({ "wrist-norm", "score" }));
  cmd->add_flag("--approach-from-base", plan_.approachFromBase,
    "with --palm-ranking score: prefer palm poses on the robot's side of the object");
  cmd
    ->add_option("--contact-model", plan_.contactModel,
      "point or soft_finger (torsional friction about the normal) for every style; default: "
      "each style's from the hand file, else point")
    ->check(CLI::IsMember({ "point", "soft_finger" }));
  cmd
    ->add_option("--torsional-friction", plan_.torsionalFriction,
      "gamma of soft-finger contacts, m (> 0; default: the hand file's, else 0.005)")
    ->check(CLI::PositiveNumber);
  cmd
    ->add_option("--final-test", plan_.finalTest,
      "final test: fast (expanding polytope + LP, exact), hull (qhull union hull + LP, the "
      "reference) or combination (union hull + the paper's combination hull)")
    ->check(CLI::IsMember({ "fast", "hull", "combination" }));
  cmd
    ->add_option("--prefilter", plan_.prefilter,
      "none (only exact tests reject; default) or ellipsoid (the paper's eq. 3 rejects first)")
    ->check(CLI::IsMember({ "none", "ellipsoid" }));
  // Defaults are ClosureParameters' own (closure/WrenchSpace.h); CLI11 shows them in --help.
  // A value given here overrides the hand file's `closure` defaults of every style.
  ClosureParameters& c = plan_.closure;
  ClosureOptions o;
  o.mu = cmd->add_option("--mu", c.mu, "Coulomb friction coefficient (> 0)")
           ->check(CLI::PositiveNumber)
           ->capture_default_str();
  o.fMax = cmd->add_option("--f-max", c.f_max, "largest normal force of one contact, N (> 0)")
             ->check(CLI::PositiveNumber)
             ->capture_default_str();
  o.k = cmd->add_option("--k", c.k, "edges of each polyhedral friction cone (>= 3)")
          ->check(CLI::Range(3, 64))
          ->capture_default_str();
  o.alpha =
    cmd->add_option("--alpha", c.alpha, "ellipsoid normal semi-axis as a fraction of f_max (> 0)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  o.deltaF =
    cmd
      ->add_option("--delta-f", c.delta_f, "margin of the ellipsoid test: accepts n - f >= delta_f")
      ->capture_default_str();
  closureOptions_.push_back(o);
}

namespace
{
void writeFileOrThrow(const std::string& file, const std::string& text)
{
  std::ofstream out(file, std::ios::binary);
  out << text;
  if (!out)
    throw Error(file + ": cannot write");
}
} // namespace

int Commands::run()
{
  for (auto& [cmd, handler] : handlers_)
    if (cmd->parsed())
      return handler();
  return 2;
}

int Commands::info()
{
  const Workspace ws = loadWorkspace(models_.request());
  const InfoReport report = makeInfoReport(ws);
  std::cout << (json_ ? toJson(report) : toText(report));
  return 0;
}

SearchRequest Commands::searchRequest() const
{
  SearchRequest r;
  r.seed = plan_.seed;
  r.style = plan_.style;
  r.count = plan_.count;
  r.maxSamples = plan_.maxSamples;
  r.timeBudgetMs = plan_.timeBudgetMs;
  r.closure = plan_.closure;
  setFinalTest(r.closure, plan_.finalTest);
  for (const ClosureOptions& o : closureOptions_)
  {
    r.closureGiven.mu |= o.mu->count() > 0;
    r.closureGiven.fMax |= o.fMax->count() > 0;
    r.closureGiven.k |= o.k->count() > 0;
    r.closureGiven.alpha |= o.alpha->count() > 0;
    r.closureGiven.deltaF |= o.deltaF->count() > 0;
  }
  setPrefilter(r, plan_.prefilter);
  if (!plan_.contactModel.empty())
    setContactModel(r, plan_.contactModel);
  r.torsionalFriction = plan_.torsionalFriction;
  setPalmCandidates(r, plan_.palmCandidates);
  setPalmRanking(r, plan_.palmRanking);
  r.palmScoring.approachFromBase = plan_.approachFromBase;
  setStyleOrder(r, plan_.styles);
  return r;
}

int Commands::plan()
{
  const Workspace ws = loadWorkspace(models_.request());
  PlanRequest request;
  request.search = searchRequest();
  request.trace = !plan_.trace.empty();
  const PlanResult result = planGrasp(ws, request);
  if (!plan_.trace.empty())
    writeFileOrThrow(plan_.trace, traceToJson(*ws.robot, result.trace, true));
  std::cout << (json_ ? planResultToJson(ws, result, true) : planResultToText(ws, result));
  if (!result.search.found())
  {
    std::cerr << "graspbox-cli: no grasp found (" << statusName(result.search.status) << ")\n";
    return 3;
  }
  return 0;
}

int Commands::path()
{
  const Workspace ws = loadWorkspace(models_.request());
  Eigen::VectorXd start = ws.initialPosture;
  if (!path_.start.empty())
  {
    WorkspaceRequest sr;
    sr.sceneFile = path_.start;
    sr.buildModels = false; // only its posture is taken
    start = loadWorkspace(sr).initialPosture;
    if (start.size() != ws.robot->dof())
      throw Error(path_.start + ": its robot does not match");
  }
  PathRequest request;
  request.planner = parsePlanner(path_.planner);
  request.timeLimit = path_.time;
  request.simplifyTimeLimit = path_.simplifyTime;
  request.seed = plan_.seed;
  PathResult result;
  if (!path_.grasp.empty())
    result = planGraspPath(ws, loadGraspJson(path_.grasp, ws), start, request);
  else
  {
    PlanRequest planRequest;
    planRequest.search = searchRequest();
    const GraspPathResult r = planGraspWithPath(ws, planRequest, start, request, path_.graspTries);
    if (!r.plan.search.found())
    {
      std::cerr << "graspbox-cli: no grasp found (" << statusName(r.plan.search.status)
                << "), so no path\n";
      return 3;
    }
    if (r.approachesTried > 1)
    {
      const std::string reached = r.path.status == PathStatus::Found
        ? "grasp " + std::to_string(r.grasp + 1) + " of " +
          std::to_string(r.plan.search.grasps.size()) + " reached"
        : std::string("none reached");
      std::cerr << "graspbox-cli: the best grasp's approach is blocked; " << r.approachesTried
                << " grasps' approaches tried, " << reached << "\n";
    }
    result = r.path;
  }
  if (!path_.trajectory.empty())
    writeFileOrThrow(path_.trajectory, trajectoryToCsv(*ws.robot, result.trajectory));
  if (json_)
  {
    std::cout << pathResultToJson(*ws.robot, result, true);
  }
  else
  {
    std::cout << "planner: " << path_.planner << "\nstatus: " << pathStatusName(result.status)
              << "\n";
    if (!result.reason.empty())
      std::cout << "reason: " << result.reason << "\n";
    for (const PathSegment& s : result.segments)
      std::cout << "segment " << s.name << ": " << s.waypoints.size() << " waypoints\n";
    if (!result.trajectory.empty())
      std::cout << "trajectory: " << result.trajectory.size() << " points, "
                << result.trajectory.back().t << " s\n";
    std::cout << "roadmap: " << result.roadmap.vertices.size() << " vertices, "
              << result.roadmap.edges.size() << " edges\n";
  }
  if (result.status != PathStatus::Found)
  {
    std::cerr << "graspbox-cli: no path (" << pathStatusName(result.status)
              << "): " << result.reason << "\n";
    return result.status == PathStatus::InvalidStart || result.status == PathStatus::InvalidGoal
      ? 1
      : 3;
  }
  return 0;
}

int Commands::closure()
{
  ContactsProblem problem = loadContactsFile(contactsFile_);
  if (!closureFinalTest_.empty())
    setFinalTest(problem.params, closureFinalTest_);
  const ClosureReport report = evaluateClosure(problem.contacts, problem.params);
  if (json_)
  {
    std::cout << closureReportToJson(report, true);
    return 0;
  }
  std::cout << "contacts: " << problem.contacts.size() << "\n"
            << "ellipsoid (eq. 3): n - f = " << report.ellipsoid.value
            << (report.ellipsoid.ok ? "  ok" : "  rejected") << "\n"
            << "force closure: " << (report.forceClosure ? "yes" : "no") << "\n"
            << "holds: " << (report.holds ? "yes" : "no") << "\n"
            << "epsilon: " << report.epsilon << "\n";
  if (!report.reason.empty())
    std::cout << "reason: " << report.reason << "\n";
  return 0;
}

} // namespace graspbox::cli
