#pragma once
// The 3-D scene of Graspbox, in VTK and without Qt: actors for the robot's links, the object, the
// environment (table), and the planner's overlays. The window (ui/widgets) and the headless mode
// (offscreen screenshots) both show this same scene.
#include "geometry/ObjectModel.h"
#include "model/RobotModel.h"
#include "scene/Palette.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <memory>
#include <string>
#include <vector>

class vtkRenderer;
class vtkRenderWindow;

namespace graspbox::ui
{

enum class Layer
{
  Robot,
  Object,
  Environment,
  Ocps,
  Grcs,
  Contacts,
  FrictionCones,
  Ellipsoids,
  Collisions,
  Roadmap,
  Axes,
  Wrench,       ///< the wrench view (Fig. 10(d)), in an inset of the window
  Reachability, ///< the selected style's nominal palm poses coloured by outcome
  Count
};
const char* layerName(Layer layer);
/// Layer by name ("ocps", "grcs", ...); Layer::Count when unknown.
Layer layerFromName(const std::string& name);

enum class CameraPreset
{
  Front,
  Top,
  Side,
  Iso,
  FitAll,
  Hand ///< the palm, the fingers and the selected style's GRC (frameBox on handBounds)
};
/// Preset by name ("front", "top", "side", "iso", "fit", "hand"); throws InvalidArgument when
/// unknown.
CameraPreset cameraPresetFromName(const std::string& name);

/// An overlay box (an OCP or a GRC): world pose of its centre frame and its edge lengths.
struct SceneBox
{
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  Eigen::Vector3d edges = Eigen::Vector3d::Zero();
  Eigen::Vector3d color = palette::kBox.vec();
  std::string label;
  std::vector<int> markedFaces; ///< faces (+x,-x,+y,-y,+z,-z) drawn in a warning colour
  Eigen::Vector3d arrow = Eigen::Vector3d::Zero(); ///< world direction from the centre; 0: none
};

/// A contact point with its inward normal; with a friction cone (mu, k) and ellipsoid when asked.
struct SceneContact
{
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ(); ///< inward unit normal (into the object)
};

/// A nominal palm pose of the reachability view: a small frame at the palm pose (a cube at its
/// origin, its x, y and z axes as short lines), all in the outcome's colour; `label` is what a pick
/// reports (PickResult::name).
struct ScenePalmMark
{
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  Eigen::Vector3d color = Eigen::Vector3d::Ones();
  std::string label;
};

/// What a click in the view hit (GraspScene::pick).
struct PickResult
{
  enum class Kind
  {
    None,
    Link,        ///< a link of the robot: index is the RobotModel link index
    Object,      ///< the object
    Ocp,         ///< an OCP box: index into the boxes given to setOcps
    Grc,         ///< a GRC box: index into the boxes given to setGrcs
    Environment, ///< a link of an environment model (e.g. the table)
    PalmPose,    ///< a mark of the reachability view: index into the marks given to setPalmMarks
  };
  Kind kind = Kind::None;
  int index = -1;
  std::string name;                                ///< link name, object name, or the box's label
  Eigen::Vector3d point = Eigen::Vector3d::Zero(); ///< the picked point, world frame (m)
  /// For OCP and GRC boxes: the box's world pose and edges, as given to setOcps / setGrcs.
  Eigen::Isometry3d boxPose = Eigen::Isometry3d::Identity();
  Eigen::Vector3d boxEdges = Eigen::Vector3d::Zero();
};
/// "none", "link", "object", "ocp", "grc", "environment", "palm_pose".
const char* pickKindName(PickResult::Kind kind);

class GraspScene
{
public:
  GraspScene();
  ~GraspScene();
  GraspScene(const GraspScene&) = delete;
  GraspScene& operator=(const GraspScene&) = delete;

  vtkRenderer* renderer() const;
  /// Adds the scene's renderers (the 3-D view and the wrench-view inset) to a window, or takes them
  /// out again.
  void attachTo(vtkRenderWindow* window) const;
  void detachFrom(vtkRenderWindow* window) const;

  /// Shows the robot's visual geometry; call setRobotPose after it.
  void setRobot(std::shared_ptr<const RobotModel> robot);
  /// Draws only the first `count` of the robot's actors (link order; -1: all, as setRobot leaves
  /// it): a robot shown over several frames, since an actor's triangles go to the graphics card in
  /// the first frame that draws it.
  void setRobotActorsShown(int count);
  /// The triangles of each of the robot's actors, in link order.
  std::vector<std::size_t> robotActorTriangles() const;
  /// World poses of every link (forwardKinematics' output).
  void setRobotPose(const std::vector<Eigen::Isometry3d>& linkPoses);
  /// Adds a static model (e.g. the table) with its link poses.
  void addEnvironment(const RobotModel& model, const std::vector<Eigen::Isometry3d>& linkPoses);
  void clearEnvironment();
  void setObject(const ObjectModel& object);
  /// Moves the object's actor to world `pose` (its mesh as setObject was given it).
  void setObjectPose(const Eigen::Isometry3d& pose);
  void setOcps(const std::vector<SceneBox>& boxes);
  void setGrcs(const std::vector<SceneBox>& boxes);
  /// Contacts with normals; cones are drawn as k-sided polyhedral cones of half-angle atan(mu).
  void setContacts(const std::vector<SceneContact>& contacts, double mu = 0.5, int k = 8);
  /// The reachability view's marks (Layer::Reachability); empty clears it.
  void setPalmMarks(const std::vector<ScenePalmMark>& marks);
  /// The marks shown (as given to setPalmMarks).
  const std::vector<ScenePalmMark>& palmMarks() const;
  /// Links drawn in red (collisions).
  void setHighlightedLinks(const std::vector<int>& links);
  /// Roadmap: vertex points and edges (pairs of vertex indices), and a highlighted path.
  void setRoadmap(const std::vector<Eigen::Vector3d>& vertices,
    const std::vector<std::pair<int, int>>& edges, const std::vector<Eigen::Vector3d>& path);

  /// The wrench view: a convex set in 3-D (the force or torque part of the applicable wrench set)
  /// with the holding wrench as a red point, in an inset at the lower right; shown with
  /// Layer::Wrench. An empty hull clears it.
  void setWrenchView(const Mesh& hull, const Eigen::Vector3d& holding, const std::string& title);
  /// What the wrench view shows (empty hull when nothing), and its title.
  const Mesh& wrenchHull() const;
  const Eigen::Vector3d& wrenchHolding() const;
  const std::string& wrenchTitle() const;

  void setLayerVisible(Layer layer, bool visible);
  bool layerVisible(Layer layer) const;

  /// Looks at everything visible from the preset's direction. Hand needs a box to frame (the
  /// scene does not know the hand): here it looks as Iso does; callers use frameBox.
  void setCamera(CameraPreset preset);
  /// Looks at `box` (world) from the Iso direction, framing it; clipping still covers the scene.
  void frameBox(const Eigen::AlignedBox3d& box);
  void setCamera(const Eigen::Vector3d& position, const Eigen::Vector3d& focalPoint,
    const Eigen::Vector3d& up, double viewAngleDeg);
  /// The visible link, object, OCP or GRC under display point (x, y) of the 3-D view (pixels, VTK
  /// display coordinates: origin at the lower left), nearest to the camera; Kind::None when the
  /// point shows only the background. Needs the scene attached to a window that has rendered.
  PickResult pick(double x, double y) const;
  /// The display point (pixels, origin lower left) where world point p is drawn.
  Eigen::Vector2d worldToDisplay(const Eigen::Vector3d& p) const;

  /// Bounds of everything visible: (xmin, xmax, ymin, ymax, zmin, zmax).
  std::array<double, 6> visibleBounds() const;

  /// Renders offscreen at width x height into a PNG (needs an X display: Debian's VTK is X only).
  /// Returns false and sets *error on failure.
  bool renderToPng(const std::string& file, int width, int height, std::string* error) const;

private:
  struct Impl;
  std::unique_ptr<Impl> d_;
};

} // namespace graspbox::ui
