#include "planner/Workspace.h"

#include "io/HandFile.h"
#include "io/ObjectLoader.h"
#include "io/SceneFile.h"
#include "io/UrdfLoader.h"
#include "model/Kinematics.h"
#include "util/Error.h"
#include "util/Paths.h"

namespace graspbox {

std::string defaultSceneFile()
{
  return resourcePath("scenes/default.scene.yaml");
}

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

  if (!request.robotFile.empty())
  {
    ws.robotFile = request.robotFile;
    ws.handFile = request.handFile;
  }
  else
  {
    ws.robotFile = scene.robotFile;
    ws.handFile = request.handFile.empty() ? scene.handFile : request.handFile;
  }
  ws.robot = std::make_shared<const RobotModel>(loadUrdf(ws.robotFile, urdfOptions));
  if (!ws.handFile.empty())
    ws.hand = std::make_shared<const HandDescription>(loadHandFile(ws.handFile, *ws.robot));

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

  ws.objectFile = !request.objectFile.empty() ? request.objectFile
                  : (useSceneExtras ? scene.objectFile : std::string());
  if (!ws.objectFile.empty())
  {
    ObjectLoadOptions objectOptions;
    objectOptions.mass = request.mass;
    objectOptions.unitScale = request.unitScale;
    objectOptions.packagePaths = request.packagePaths;
    ws.object = loadObject(ws.objectFile, objectOptions);
  }

  Eigen::VectorXd q = ws.robot->neutral();
  if (haveScene && request.robotFile.empty() && !scene.initialPosture.empty())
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
  return ws;
}

}  // namespace graspbox

#include "collision/CollisionWorld.h"
#include "collision/SelfCollisionFilter.h"
#include "util/Random.h"

namespace graspbox {

std::unique_ptr<CollisionWorld> makeCollisionWorld(const Workspace& ws, std::uint64_t seed)
{
  auto world = std::make_unique<CollisionWorld>(ws.robot);
  for (const EnvironmentModel& env : ws.environment)
    for (int l = 0; l < static_cast<int>(env.model->links().size()); ++l)
      for (const Geometry& g : env.model->link(l).collisions)
        world->addObstacle(env.model->name() + "/" + env.model->link(l).name, g,
          env.linkPoses[l]);
  if (ws.object)
    world->setObject(ws.object->mesh, {}, ws.object->pose);
  Random rng(seed);
  world->setAllowedPairs(computeAlwaysIgnoredPairs(*ws.robot, rng));
  world->setJointValues(ws.initialPosture);
  return world;
}

}  // namespace graspbox
