#pragma once
// Fills a GraspScene from core's Workspace: robot (at a posture), environment, object.
#include "closure/WrenchProjection.h"
#include "closure/WrenchSpace.h"
#include "geometry/ObjectConvexPolygon.h"
#include "planner/Reachability.h"
#include "planner/Workspace.h"
#include "scene/GraspScene.h"
#include "search/GraspSearch.h"

#include <Eigen/Core>

#include <vector>

namespace graspbox::ui
{

/// Replaces the scene's robot, environment and object with the workspace's.
void showWorkspace(GraspScene& scene, const Workspace& ws);
/// Moves the robot's actors to posture q (forward kinematics in core).
void showPosture(GraspScene& scene, const Workspace& ws, const Eigen::VectorXd& q);

/// The object's OCPs as translucent labelled boxes ("A", "B", ...) in the world, faces that touch
/// another OCP marked. `ocps` are in the object frame (core's convention).
void showOcps(GraspScene& scene, const Workspace& ws, const std::vector<ObjectConvexPolygon>& ocps);
/// The OCPs core computes for the workspace's object (hand-made split planes, else automatic).
std::vector<ObjectConvexPolygon> workspaceOcps(const Workspace& ws);
/// The GRC of each listed style (all styles when `styleIds` is empty) on the palm at posture q,
/// as wireframe boxes with the approach vector d_r as an arrow; with `ghost` (palm frame), a
/// suggested GRC too, in grey, labelled "suggested".
void showGrcs(GraspScene& scene, const Workspace& ws, const Eigen::VectorXd& q,
  const std::vector<int>& styleIds = {}, const GraspRectangularConvex* ghost = nullptr);

/// The colour of a nominal palm pose's outcome in the reachability view: green ok, orange
/// containment, red arm IK, purple collision, grey a face touching another OCP.
Eigen::Vector3d palmOutcomeColor(PalmOutcome outcome);
/// "OCP 1, face -z, rotation 2: REASON" ("...: ok, wrist norm W" when usable).
std::string palmMarkLabel(const PalmCandidate& candidate);
/// The reachability map's nominal palm poses as the scene's palm marks (Layer::Reachability),
/// coloured by outcome and labelled with the reason.
void showReachability(GraspScene& scene, const ReachabilityMap& map);

/// The wrench view of a grasp (the force or the torque part of the set its contacts can apply, with
/// the holding wrench), computed by core (closure/WrenchProjection) with the search's mass, c and
/// rho.
void showWrenchView(GraspScene& scene, const Workspace& ws, const SearchResult& result,
  const Grasp& grasp, const ClosureParameters& params,
  WrenchSubspace subspace = WrenchSubspace::Force);
/// The same with the centre of mass (world) and rho given, for a grasp read from a file.
void showWrenchView(GraspScene& scene, const Workspace& ws, const Grasp& grasp,
  const Eigen::Vector3d& centerOfMass, double rho, const ClosureParameters& params,
  WrenchSubspace subspace = WrenchSubspace::Force);
/// A grasp's contacts as the scene draws them.
std::vector<SceneContact> sceneContacts(const std::vector<Contact>& contacts);

} // namespace graspbox::ui
