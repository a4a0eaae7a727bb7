#include "planner/Workspace.h"

#include "collision/CollisionWorld.h"
#include "collision/SelfCollisionCache.h"
#include "collision/SelfCollisionFilter.h"
#include "io/HandFile.h"
#include "io/ObjectLoader.h"
#include "io/SceneFile.h"
#include "io/UrdfLoader.h"
#include "model/Kinematics.h"
#include "search/GraspSearch.h"
#include "util/Elapsed.h"
#include "util/Error.h"
#include "util/Format.h"
#include "util/Paths.h"
#include "util/Random.h"

#include <filesystem>
#include <limits>
#include <mutex>
#include <optional>

namespace graspbox
{

struct WorkspaceModels
{
  // The key: the robot and environment models they were built from (held, so that their
  // addresses stay unique while these live).
  std::shared_ptr<const RobotModel> robot;
  std::vector<std::shared_ptr<const RobotModel>> environment;
  std::shared_ptr<const CollisionModel> robotModel; // robot, environment, allowed pairs; no object
  // With an object: the object as it was (its mesh and split planes are the key), its OCPs and
  // its collision model (robotModel + the object with its convex pieces, at object->pose).
  std::optional<ObjectModel> object;
  std::vector<ObjectConvexPolygon> ocps;
  std::shared_ptr<const CollisionModel> objectModel;
};

std::string defaultSceneFile()
{
  return resourcePath("scenes/default.scene.yaml");
}

namespace
{

/// Whether two paths name the same file (either may be relative to the working directory).
bool sameFile(const std::string& a, const std::string& b)
{
  std::error_code ea, eb;
  const std::filesystem::path ca = std::filesystem::weakly_canonical(a, ea);
  const std::filesystem::path cb = std::filesystem::weakly_canonical(b, eb);
  return !ea && !eb && ca == cb;
}

/// A given pose must not sink the object into the support surface (by more than 1 mm): the
/// object crossing the surface's plane above its extent has no vertex below it there.
void requireAboveSupport(const Workspace& ws, const SceneDescription* scene)
{
  const std::optional<SupportSurface> support = findSupportSurface(
    ws.environment, scene ? scene->supportLink : std::string(), armBasePosition(ws));
  if (!support)
    return;
  double depth = 0.0, top = -std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& v : ws.object->mesh.vertices)
  {
    const Eigen::Vector3d w = ws.object->pose * v;
    top = std::max(top, w.z());
    if (support->extent.contains(w.head<2>()) && w.z() < support->z)
      depth = std::max(depth, support->z - w.z());
  }
  // An object wholly below the surface (under the table) does not cross it.
  if (depth > 1e-3 && top > support->z)
    throw LoadError(ws.objectFile,
      "the object's pose puts it " + formatNumber(depth, 3) + " m into the support surface of " +
        support->link + " (z = " + formatNumber(support->z, 4) + " m)");
}

/// The robot of the workspace's files: one URDF, or the arm and the hand composed by `mount`; at
/// `basePose` in the world; with the hand file's mimic couplings; with a floating base when the
/// hand file has no arm.
RobotModel loadRobot(const Workspace& ws, const RobotMount& mount,
  const std::optional<Eigen::Isometry3d>& basePose, const UrdfLoadOptions& options,
  const HandFileDraft* hand)
{
  const bool floatingHand = hand && hand->floating;
  RobotModel robot = loadUrdf(ws.robotFile, options);
  if (hand && !hand->hand.mimics.empty())
  {
    try
    {
      robot = withMimics(robot, hand->hand.mimics);
    }
    catch (const InvalidArgument& e)
    {
      throw LoadError(ws.handFile, e.what());
    }
  }
  const std::string where = !ws.sceneFile.empty() ? ws.sceneFile : ws.robotFile;
  try
  {
    if (!ws.armFile.empty())
      robot = composeRobots(loadUrdf(ws.armFile, options), ws.armFile, robot, ws.robotFile, mount,
        basePose.value_or(Eigen::Isometry3d::Identity()));
    else if (basePose)
      robot = placeRobot(robot, *basePose);
    if (floatingHand)
    {
      if (!ws.armFile.empty())
        throw InvalidArgument("the hand file has no arm, but the robot is composed with one");
      robot = floatingRobot(robot);
    }
  }
  catch (const InvalidArgument& e)
  {
    throw LoadError(where, e.what());
  }
  return robot;
}

/// The object's pose: the caller's, else the file's, else at rest on the environment's support
/// (planner/ObjectPlacement.h), as the scene's `support` key says; objectRest asks for a rest
/// even when the file gives a pose. An object with no environment to rest on keeps its file pose.
void placeObject(Workspace& ws, const WorkspaceRequest& request, const SceneDescription* scene)
{
  ObjectModel& object = *ws.object;
  if (request.objectPose)
  {
    object.pose = *request.objectPose;
    object.poseGiven = true;
  }
  if (request.objectPose || (object.poseGiven && !request.objectRest) || ws.environment.empty())
  {
    requireAboveSupport(ws, scene);
    return;
  }
  ObjectPlacementRequest placement;
  if (scene)
  {
    placement.supportLink = scene->supportLink;
    placement.spot = scene->supportSpot;
  }
  placement.rest = request.objectRest.value_or(-1);
  try
  {
    ws.placement = placeOnSupport(object, ws.environment, armBasePosition(ws), placement);
  }
  catch (const Error& e)
  {
    throw LoadError(ws.objectFile, e.what());
  }
  object.pose = ws.placement->pose;
}

} // namespace

Workspace loadWorkspace(const WorkspaceRequest& request)
{
  Workspace ws;
  UrdfLoadOptions urdfOptions;
  urdfOptions.packagePaths = request.packagePaths;

  const bool namedParts = !request.robotFile.empty() || !request.objectFile.empty();
  SceneDescription scene;
  bool haveScene = false;
  if (!request.sceneFile.empty() || !namedParts || request.robotFile.empty())
  {
    ws.sceneFile = request.sceneFile.empty() ? defaultSceneFile() : request.sceneFile;
    scene = loadSceneFile(ws.sceneFile);
    haveScene = true;
  }

  std::optional<HandFileDraft> handDraft;
  RobotMount mount = scene.mount;
  std::optional<Eigen::Isometry3d> basePose = scene.basePose;
  ws.armFile = scene.armFile;
  if (!request.robotFile.empty())
  {
    ws.robotFile = request.robotFile;
    ws.handFile = request.handFile;
    ws.armFile = request.armFile;
    mount = request.mount;
    basePose = request.basePose;
  }
  else if (!request.handFile.empty())
  {
    // A hand file alone brings its own robot (its `robot` key); the scene's environment and
    // object stay, its initial posture (of the scene's robot) does not. A hand file of the scene's
    // own robot (or hand URDF) keeps the scene's composition, base and initial posture.
    ws.handFile = request.handFile;
    handDraft = readHandFile(ws.handFile);
    ws.robotFile = handDraft->robotPath;
    if (!haveScene || !sameFile(ws.robotFile, scene.robotFile))
    {
      ws.armFile.clear();
      basePose.reset();
    }
    else
      ws.robotFile = scene.robotFile;
  }
  else
  {
    ws.robotFile = scene.robotFile;
    ws.handFile = scene.handFile;
  }
  // The hand file is parsed once: which robot, whether it floats, then its checks on the robot.
  if (!ws.handFile.empty() && !handDraft)
    handDraft = readHandFile(ws.handFile);
  ws.robot = std::make_shared<const RobotModel>(
    loadRobot(ws, mount, basePose, urdfOptions, handDraft ? &*handDraft : nullptr));
  if (handDraft)
    ws.hand = std::make_shared<const HandDescription>(loadHandFile(*handDraft, *ws.robot));

  const bool useSceneExtras = haveScene && !request.noEnvironment && request.robotFile.empty();
  if (useSceneExtras)
  {
    for (const std::string& envFile : scene.environmentFiles)
    {
      EnvironmentModel env;
      env.sourceFile = envFile;
      env.model = std::make_shared<const RobotModel>(loadUrdf(envFile, urdfOptions));
      env.linkPoses = forwardKinematics(*env.model, env.model->neutral());
      ws.environment.push_back(std::move(env));
    }
  }

  const bool sceneObject = request.objectFile.empty() && useSceneExtras && !request.noObject;
  ws.objectFile = !request.objectFile.empty() ? request.objectFile
    : sceneObject                             ? scene.objectFile
                                              : std::string();
  if (!ws.objectFile.empty())
  {
    // The scene's object keys stand in for the request's where it names none.
    WorkspaceRequest objectRequest = request;
    if (sceneObject)
    {
      objectRequest.mass = request.mass ? request.mass : scene.objectMass;
      objectRequest.unitScale = request.unitScale ? request.unitScale : scene.objectUnitScale;
      if (!request.objectPose && !request.objectRest)
        objectRequest.objectPose = scene.objectPose;
    }
    ObjectLoadOptions objectOptions;
    objectOptions.mass = objectRequest.mass;
    objectOptions.unitScale = objectRequest.unitScale;
    objectOptions.packagePaths = request.packagePaths;
    ws.object = loadObject(ws.objectFile, objectOptions);
    placeObject(ws, objectRequest, haveScene ? &scene : nullptr);
  }

  Eigen::VectorXd q = ws.robot->neutral();
  if (haveScene && request.robotFile.empty() && ws.robotFile == scene.robotFile &&
    ws.armFile == scene.armFile && !scene.initialPosture.empty())
  {
    try
    {
      q = applyPosture(*ws.robot, q, scene.initialPosture);
    }
    catch (const InvalidArgument& e)
    {
      throw LoadError(ws.sceneFile, std::string("initial_posture: ") + e.what());
    }
    if (!ws.robot->withinLimits(q))
      throw LoadError(ws.sceneFile, "initial_posture is outside the joint limits");
  }
  ws.initialPosture = q;
  if (request.buildModels)
    buildModels(ws);
  return ws;
}

WorkspaceRequest robotRequestOf(const WorkspaceRequest& request)
{
  WorkspaceRequest r;
  r.robotFile = request.robotFile;
  r.armFile = request.armFile;
  r.mount = request.mount;
  r.basePose = request.basePose;
  r.packagePaths = request.packagePaths;
  return r;
}

Workspace withNewHand(const Workspace& base, const WorkspaceRequest& robotRequest,
  HandDescription hand, std::shared_ptr<const RobotModel> loaded)
{
  if (robotRequest.robotFile.empty())
    throw InvalidArgument("a new hand needs a robot URDF");
  Workspace parts;
  if (loaded)
  {
    parts.robot = std::move(loaded);
    parts.robotFile = robotRequest.robotFile;
    parts.armFile = robotRequest.armFile;
  }
  else
  {
    WorkspaceRequest r = robotRequestOf(robotRequest);
    r.noEnvironment = true;
    r.buildModels = false; // only the robot is taken, and it is floated or not below
    parts = loadWorkspace(r);
  }
  RobotModel robot = *parts.robot;
  if (hand.floating)
    robot = floatingRobot(robot);
  resolveHandDescription(hand, robot);
  Workspace ws;
  ws.robotFile = parts.robotFile;
  ws.armFile = parts.armFile;
  ws.robot = std::make_shared<const RobotModel>(std::move(robot));
  ws.hand = std::make_shared<const HandDescription>(std::move(hand));
  ws.environment = base.environment;
  ws.object = base.object;
  ws.objectFile = base.objectFile;
  ws.placement = base.placement;
  Eigen::VectorXd q = applyPosture(*ws.robot, ws.robot->neutral(), ws.hand->openPosture);
  ws.initialPosture = ws.robot->clamp(q);
  ws.robot->applyMimic(ws.initialPosture);
  buildModels(ws);
  return ws;
}

Eigen::Vector3d armBasePosition(const Workspace& ws)
{
  const int baseLink =
    ws.hand && ws.hand->arm.baseLinkIndex >= 0 ? ws.hand->arm.baseLinkIndex : ws.robot->rootLink();
  return linkPose(*ws.robot, ws.robot->neutral(), baseLink).translation();
}

ObjectPlacement objectSupport(const Workspace& ws)
{
  if (!ws.object)
    throw InvalidArgument("the workspace has no object");
  if (ws.placement)
    return *ws.placement;
  const std::string supportLink =
    ws.sceneFile.empty() ? std::string() : loadSceneFile(ws.sceneFile).supportLink;
  ObjectPlacement p =
    supportAndRests(*ws.object, ws.environment, supportLink, {}, armBasePosition(ws));
  p.restIndex = nearestRest(p.rests, ws.object->pose.linear());
  p.spot = (ws.object->pose * p.centerOfMass).head<2>();
  return p;
}

namespace
{
std::shared_ptr<const WorkspaceModels> modelsFor(const Workspace& ws, const WorkspaceModels* base);
}

Workspace withObject(const Workspace& base, const WorkspaceRequest& request)
{
  if (!base.robot)
    throw InvalidArgument("withObject: the base workspace has no robot");
  if (request.objectFile.empty())
    throw InvalidArgument("withObject: no object file");
  Workspace ws = base;
  ws.objectFile = request.objectFile;
  ws.placement.reset();
  ObjectLoadOptions objectOptions;
  objectOptions.mass = request.mass;
  objectOptions.unitScale = request.unitScale;
  objectOptions.packagePaths = request.packagePaths;
  ws.object = loadObject(ws.objectFile, objectOptions);
  SceneDescription scene;
  const bool haveScene = !base.sceneFile.empty();
  if (haveScene)
    scene = loadSceneFile(base.sceneFile);
  placeObject(ws, request, haveScene ? &scene : nullptr);
  // Models of its own (the object's OCPs and collision model), sharing base's robot model.
  ws.models = request.buildModels ? modelsFor(ws, base.models.get()) : nullptr;
  return ws;
}

namespace
{

std::shared_ptr<const CollisionModel> makeRobotModel(const Workspace& ws)
{
  auto world = std::make_shared<CollisionModel>(ws.robot);
  for (const EnvironmentModel& env : ws.environment)
    for (int l = 0; l < static_cast<int>(env.model->links().size()); ++l)
      for (const Geometry& g : env.model->link(l).collisions)
        world->addObstacle(env.model->name() + "/" + env.model->link(l).name, g, env.linkPoses[l]);
  world->setAllowedPairs(cachedAlwaysIgnoredPairs(*ws.robot, kSelfCollisionSeed));
  return world;
}

} // namespace

namespace
{

std::vector<std::shared_ptr<const RobotModel>> environmentKey(const Workspace& ws)
{
  std::vector<std::shared_ptr<const RobotModel>> env;
  for (const EnvironmentModel& e : ws.environment)
    env.push_back(e.model);
  return env;
}

bool robotMatches(const WorkspaceModels* m, const Workspace& ws)
{
  return m && m->robot == ws.robot && m->environment == environmentKey(ws);
}

/// Same mesh and split planes: the same OCPs and collision geometry, in the object frame.
bool sameShape(const ObjectModel& a, const ObjectModel& b)
{
  if (a.mesh.vertices != b.mesh.vertices || a.mesh.triangles != b.mesh.triangles ||
    a.splitPlanes.size() != b.splitPlanes.size())
    return false;
  for (std::size_t i = 0; i < a.splitPlanes.size(); ++i)
    if (a.splitPlanes[i].normal != b.splitPlanes[i].normal ||
      a.splitPlanes[i].offset != b.splitPlanes[i].offset)
      return false;
  return true;
}

bool objectMatches(const WorkspaceModels* m, const Workspace& ws)
{
  return robotMatches(m, ws) && m->objectModel && ws.object && sameShape(*m->object, *ws.object);
}

using Clock = SteadyClock;

/// The robot model with the object and the OCPs: the hand's and then the object's distance BVHs
/// on a second core, started as early as they can be (CollisionModel::prebuildDistanceGeometry):
/// while the OCPs, the convex pieces and the first style's palm poses are computed.
SearchModel buildSearchModel(
  const Workspace& ws, const CollisionModel& robotModel, bool useConvexPieces)
{
  const ObjectModel& object = *ws.object;
  SearchModel sm;
  if (ws.hand)
    robotModel.prebuildDistanceGeometry(ws.hand->handLinks(*ws.robot));
  auto t0 = Clock::now();
  sm.ocps = objectOcps(object);
  sm.ocpMs = msSince(t0);
  t0 = Clock::now();
  auto model = searchCollisionModel(robotModel, object, sm.ocps, useConvexPieces);
  model->prebuildDistanceGeometry({});
  sm.collision = std::move(model);
  sm.objectWorldMs = msSince(t0);
  return sm;
}

/// ws's models, sharing base's robot part when it was built for the same robot and environment.
/// An object whose OCPs or collision geometry cannot be built is left out: planning it then
/// builds them itself and reports the fault as it always did.
std::shared_ptr<const WorkspaceModels> modelsFor(const Workspace& ws, const WorkspaceModels* base)
{
  auto m = std::make_shared<WorkspaceModels>();
  m->robot = ws.robot;
  m->environment = environmentKey(ws);
  m->robotModel = robotMatches(base, ws) ? base->robotModel : makeRobotModel(ws);
  if (!ws.object)
    return m;
  try
  {
    SearchModel sm = buildSearchModel(ws, *m->robotModel, true);
    m->object = *ws.object;
    m->ocps = std::move(sm.ocps);
    m->objectModel = std::move(sm.collision);
  }
  catch (const Error&)
  {
  }
  return m;
}

} // namespace

void buildModels(Workspace& ws)
{
  if (!ws.robot)
    throw InvalidArgument("buildModels: the workspace has no robot");
  ws.models = modelsFor(ws, ws.models.get());
}

std::shared_ptr<const CollisionModel> makeCollisionModel(const Workspace& ws, bool withObject)
{
  if (!ws.robot)
    throw InvalidArgument("makeCollisionModel: the workspace has no robot");
  const std::shared_ptr<const CollisionModel> robotModel =
    robotMatches(ws.models.get(), ws) ? ws.models->robotModel : makeRobotModel(ws);
  if (!ws.object || !withObject)
    return robotModel;
  auto model = std::make_shared<CollisionModel>(*robotModel);
  model->setObject(ws.object->mesh, {}, ws.object->pose);
  return model;
}

std::unique_ptr<CollisionWorld> makeCollisionWorld(const Workspace& ws, bool withObject)
{
  auto world = std::make_unique<CollisionWorld>(makeCollisionModel(ws, withObject));
  world->setJointValues(ws.initialPosture);
  return world;
}

SearchModel makeSearchModel(const Workspace& ws, bool useConvexPieces)
{
  if (!ws.object)
    throw InvalidArgument("makeSearchModel: the workspace has no object");
  const WorkspaceModels* m = ws.models.get();
  if (useConvexPieces && objectMatches(m, ws))
  {
    SearchModel sm;
    sm.ocps = m->ocps;
    if (m->object->pose.isApprox(ws.object->pose, 0.0))
      sm.collision = m->objectModel;
    else
    {
      // Moved: the same built geometry at the new pose.
      auto moved = std::make_shared<CollisionModel>(*m->objectModel);
      moved->setObjectPose(ws.object->pose);
      sm.collision = std::move(moved);
    }
    return sm;
  }
  const auto t0 = Clock::now();
  const std::shared_ptr<const CollisionModel> robotModel = makeCollisionModel(ws, false);
  const double robotMs = robotMatches(m, ws) ? 0.0 : msSince(t0);
  SearchModel sm = buildSearchModel(ws, *robotModel, useConvexPieces);
  sm.robotWorldMs = robotMs;
  return sm;
}

} // namespace graspbox
