#include "scene/WorkspaceScene.h"

#include "closure/WrenchProjection.h"
#include "geometry/ObjectSplitter.h"
#include "model/Kinematics.h"
#include "scene/Palette.h"
#include "search/MissReport.h"
#include "util/Format.h"

#include <algorithm>
#include <string>

namespace graspbox::ui
{

void showWorkspace(GraspScene& scene, const Workspace& ws)
{
  scene.clearEnvironment();
  for (const EnvironmentModel& env : ws.environment)
    scene.addEnvironment(*env.model, env.linkPoses);
  scene.setRobot(ws.robot);
  showPosture(scene, ws, ws.initialPosture);
  if (ws.object)
    scene.setObject(*ws.object);
  else
    scene.setObject(ObjectModel{});
}

void showPosture(GraspScene& scene, const Workspace& ws, const Eigen::VectorXd& q)
{
  if (ws.robot)
    scene.setRobotPose(forwardKinematics(*ws.robot, q));
}

std::vector<ObjectConvexPolygon> workspaceOcps(const Workspace& ws)
{
  if (!ws.object)
    return {};
  if (!ws.object->splitPlanes.empty())
    return splitByPlanes(ws.object->mesh, ws.object->splitPlanes);
  return splitAutomatically(ws.object->mesh);
}

void showOcps(GraspScene& scene, const Workspace& ws, const std::vector<ObjectConvexPolygon>& ocps)
{
  std::vector<SceneBox> boxes;
  const Eigen::Isometry3d T = ws.object ? ws.object->pose : Eigen::Isometry3d::Identity();
  for (std::size_t i = 0; i < ocps.size(); ++i)
  {
    const ObjectConvexPolygon& o = ocps[i];
    SceneBox b;
    Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
    local.linear() = o.R_o;
    local.translation() = o.p_o;
    b.pose = T * local;
    b.edges = o.e_o;
    b.color = palette::kOcp[i % 3].vec();
    b.label = std::string(1, static_cast<char>('A' + (i % 26)));
    for (int f = 0; f < 6; ++f)
      if (o.faceTouchesOther[f])
        b.markedFaces.push_back(f);
    boxes.push_back(b);
  }
  scene.setOcps(boxes);
}

void showGrcs(GraspScene& scene, const Workspace& ws, const Eigen::VectorXd& q,
  const std::vector<int>& styleIds, const GraspRectangularConvex* ghost)
{
  std::vector<SceneBox> boxes;
  if (!ws.hand || !ws.robot || ws.hand->palmLinkIndex < 0)
  {
    scene.setGrcs(boxes);
    return;
  }
  const Eigen::Isometry3d palm = linkPose(*ws.robot, q, ws.hand->palmLinkIndex);
  for (const GraspStyle& s : ws.hand->styles)
  {
    if (!styleIds.empty() && std::find(styleIds.begin(), styleIds.end(), s.id) == styleIds.end())
      continue;
    SceneBox b;
    b.pose = palm * s.grc.pose();
    b.edges = s.grc.edges;
    b.color = palette::kGrc.vec();
    b.label = std::to_string(s.id);
    b.arrow = b.pose.linear() * s.grc.approach * 0.06;
    boxes.push_back(b);
  }
  if (ghost)
  {
    SceneBox b;
    b.pose = palm * ghost->pose();
    b.edges = ghost->edges;
    b.color = palette::kSuggestedGrc.vec();
    b.label = "suggested";
    b.arrow = b.pose.linear() * ghost->approach * 0.06;
    boxes.push_back(b);
  }
  scene.setGrcs(boxes);
}

Eigen::Vector3d palmOutcomeColor(PalmOutcome o)
{
  switch (o)
  {
    case PalmOutcome::Ok:
      return palette::kReachOk.vec();
    case PalmOutcome::TouchingFace:
      return palette::kReachTouchingFace.vec();
    case PalmOutcome::Containment:
      return palette::kReachContainment.vec();
    case PalmOutcome::ArmIk:
      return palette::kReachArmIk.vec();
    case PalmOutcome::Collision:
      return palette::kReachCollision.vec();
  }
  return Eigen::Vector3d::Ones();
}

std::string palmMarkLabel(const PalmCandidate& c)
{
  const std::string where = "OCP " + std::to_string(c.ocp) + ", face " + ocpFaceName(c.face) +
    ", rotation " + std::to_string(c.rotation);
  if (c.reason.empty())
    return where + ": ok, wrist norm " + formatNumber(c.wristNorm, 3);
  return where + ": " + c.reason;
}

void showReachability(GraspScene& scene, const ReachabilityMap& map)
{
  std::vector<ScenePalmMark> marks;
  for (const PalmCandidate& c : map.candidates)
    marks.push_back({ c.palmPose, palmOutcomeColor(palmOutcome(c)), palmMarkLabel(c) });
  scene.setPalmMarks(marks);
}

void showWrenchView(GraspScene& scene, const Workspace& ws, const SearchResult& result,
  const Grasp& grasp, const ClosureParameters& params, WrenchSubspace subspace)
{
  showWrenchView(scene, ws, grasp, result.centerOfMass, result.rho, params, subspace);
}

void showWrenchView(GraspScene& scene, const Workspace& ws, const Grasp& grasp,
  const Eigen::Vector3d& centerOfMass, double rho, const ClosureParameters& params,
  WrenchSubspace subspace)
{
  ClosureParameters p = params;
  p.mass = ws.object ? ws.object->mass : p.mass;
  p.centerOfMass = centerOfMass;
  p.rho = rho;
  const WrenchProjection w = projectWrenchSet(grasp.contacts, p, subspace);
  scene.setWrenchView(w.valid ? w.hull : Mesh{}, w.holding,
    subspace == WrenchSubspace::Force ? "force subspace (N), w_hold in red"
                                      : "torque subspace (torque / rho, N), w_hold in red");
}

std::vector<SceneContact> sceneContacts(const std::vector<Contact>& cs)
{
  std::vector<SceneContact> out;
  for (const Contact& c : cs)
    out.push_back({ c.position, c.normal });
  return out;
}

} // namespace graspbox::ui
