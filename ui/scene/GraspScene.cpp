#include "scene/GraspScene.h"

#include "scene/Palette.h"
#include "scene/PolyDataCache.h"
#include "scene/VtkMesh.h"
#include "scene/WindowCapture.h"
#include "util/Error.h"

#include <vtkActor.h>
#include <vtkArrowSource.h>
#include <vtkAxesActor.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellPicker.h>
#include <vtkCubeSource.h>
#include <vtkFloatArray.h>
#include <vtkLight.h>
#include <vtkMatrix4x4.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProp3DCollection.h>
#include <vtkProperty.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkTextProperty.h>
#include <vtkTransform.h>
#include <vtkTranslucentPass.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <map>

namespace graspbox::ui
{

namespace
{

const char* const kLayerNames[] = { "robot", "object", "environment", "ocps", "grcs", "contacts",
  "cones", "ellipsoids", "collisions", "roadmap", "axes", "wrench", "reachability" };

vtkSmartPointer<vtkActor> meshActor(const vtkSmartPointer<vtkPolyData>& poly)
{
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(poly);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  return actor;
}

void setPose(vtkActor* actor, const Eigen::Isometry3d& T)
{
  double m[16];
  toVtkMatrix(T, m);
  if (vtkMatrix4x4* mat = actor->GetUserMatrix())
  {
    mat->DeepCopy(m); // marks the matrix modified: the actor redraws at its new pose
    return;
  }
  auto mat = vtkSmartPointer<vtkMatrix4x4>::New();
  mat->DeepCopy(m);
  actor->SetUserMatrix(mat);
}

void setColor(vtkActor* actor, const Eigen::Vector3d& c, double opacity = 1.0)
{
  actor->GetProperty()->SetColor(c.x(), c.y(), c.z());
  actor->GetProperty()->SetOpacity(opacity);
}

/// Lines from pairs of points.
vtkSmartPointer<vtkPolyData> lines(
  const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>& segs)
{
  auto pts = vtkSmartPointer<vtkPoints>::New();
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  for (const auto& [a, b] : segs)
  {
    const vtkIdType ia = pts->InsertNextPoint(a.data());
    const vtkIdType ib = pts->InsertNextPoint(b.data());
    const vtkIdType ids[2] = { ia, ib };
    cells->InsertNextCell(2, ids);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(pts);
  poly->SetLines(cells);
  return poly;
}

/// Any unit vector perpendicular to n.
Eigen::Vector3d perpendicular(const Eigen::Vector3d& n)
{
  const Eigen::Vector3d a =
    std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return n.cross(a).normalized();
}

/// Transform taking the +x axis to direction d (for VTK's arrow source, which points along +x).
Eigen::Isometry3d alongX(const Eigen::Vector3d& origin, const Eigen::Vector3d& d, double length)
{
  const Eigen::Vector3d x = d.normalized();
  const Eigen::Vector3d y = perpendicular(x);
  const Eigen::Vector3d z = x.cross(y);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = x * length;
  T.linear().col(1) = y * length;
  T.linear().col(2) = z * length;
  T.translation() = origin;
  return T;
}

void setAffine(vtkActor* actor, const Eigen::Isometry3d& T)
{
  // Isometry3d may carry a scaled linear part here (alongX); VTK takes any 4x4.
  setPose(actor, T);
}

} // namespace

const char* layerName(Layer layer)
{
  const int i = static_cast<int>(layer);
  return i >= 0 && i < static_cast<int>(Layer::Count) ? kLayerNames[i] : "?";
}

Layer layerFromName(const std::string& name)
{
  for (int i = 0; i < static_cast<int>(Layer::Count); ++i)
    if (name == kLayerNames[i])
      return static_cast<Layer>(i);
  return Layer::Count;
}

namespace
{
/// The iso view's direction from the focal point towards the camera.
Eigen::Vector3d isoDirection()
{
  return Eigen::Vector3d(1.0, -0.8, 0.6).normalized();
}

/// Looks at `c` from direction `dir` with `up`, 30 degrees wide, moved back to frame `bounds`
/// (x0 x1 y0 y1 z0 z1), or everything visible when null; clipping covers everything visible.
void aim(vtkRenderer* renderer, const Eigen::Vector3d& c, const Eigen::Vector3d& dir,
  const Eigen::Vector3d& up, double* bounds)
{
  vtkCamera* cam = renderer->GetActiveCamera();
  cam->SetFocalPoint(c.data());
  const Eigen::Vector3d pos = c + dir;
  cam->SetPosition(pos.data());
  cam->SetViewUp(up.data());
  cam->SetViewAngle(30.0);
  if (bounds)
    renderer->ResetCamera(bounds);
  else
    renderer->ResetCamera();
  renderer->ResetCameraClippingRange();
}
} // namespace

CameraPreset cameraPresetFromName(const std::string& name)
{
  static const std::map<std::string, CameraPreset> names = { { "front", CameraPreset::Front },
    { "top", CameraPreset::Top }, { "side", CameraPreset::Side }, { "iso", CameraPreset::Iso },
    { "fit", CameraPreset::FitAll }, { "hand", CameraPreset::Hand } };
  const auto it = names.find(name);
  if (it == names.end())
    throw InvalidArgument("unknown camera preset '" + name + "' (front, top, side, iso, fit)");
  return it->second;
}

struct GraspScene::Impl
{
  vtkSmartPointer<vtkRenderer> renderer = vtkSmartPointer<vtkRenderer>::New();
  vtkSmartPointer<vtkRenderer> wrench = vtkSmartPointer<vtkRenderer>::New();
  bool wrenchHasData = false;
  Mesh wrenchHull;
  Eigen::Vector3d wrenchHolding = Eigen::Vector3d::Zero();
  std::string wrenchTitle;
  std::shared_ptr<const RobotModel> robot;
  struct LinkActor
  {
    int link;
    Eigen::Isometry3d origin;
    Eigen::Vector3d color;
    vtkSmartPointer<vtkActor> actor;
  };
  std::vector<LinkActor> robotActors;
  int robotShown = -1; ///< setRobotActorsShown: the first n of robotActors drawn, -1 all
  std::vector<Eigen::Isometry3d> robotPoses;
  std::vector<int> highlighted;
  std::array<std::vector<vtkSmartPointer<vtkProp>>, static_cast<size_t>(Layer::Count)> props;
  /// What each pickable prop shows (props of labels, arrows and cones are not pickable).
  struct Owner
  {
    PickResult::Kind kind;
    int index;
    std::string name;
    Eigen::Isometry3d boxPose = Eigen::Isometry3d::Identity();
    Eigen::Vector3d boxEdges = Eigen::Vector3d::Zero();
  };
  std::map<vtkProp*, Owner> owners;
  std::array<bool, static_cast<size_t>(Layer::Count)> visible{};
  std::vector<ScenePalmMark> palmMarks;

  Impl()
  {
    visible.fill(true);
    visible[static_cast<size_t>(Layer::Ellipsoids)] = false;
    visible[static_cast<size_t>(Layer::Axes)] = false;
    visible[static_cast<size_t>(Layer::Wrench)] = false;
    wrench->SetViewport(0.66, 0.02, 0.98, 0.42);
    wrench->SetBackground(palette::kWrenchBackground.vec().data());
    wrench->SetDraw(false);
    renderer->SetBackground(palette::kBackgroundTop.vec().data());
    renderer->SetBackground2(palette::kBackgroundBottom.vec().data());
    renderer->GradientBackgroundOn();
    // FXAA off: llvmpipe renders it, but it blurs thin lines and labels.
    // Translucent overlays (OCP boxes, marked faces) by plain alpha blending in VTK's standard
    // steps: the default order-independent translucency adds full-window passes that cost 4 to
    // 6 ms a frame on software OpenGL, and a few convex boxes at 25% opacity need no sorting.
    auto steps = vtkSmartPointer<vtkRenderStepsPass>::New();
    steps->SetTranslucentPass(vtkSmartPointer<vtkTranslucentPass>::New());
    renderer->SetPass(steps);
    auto axes = vtkSmartPointer<vtkAxesActor>::New();
    axes->SetTotalLength(0.2, 0.2, 0.2);
    axes->SetAxisLabels(false);
    add(Layer::Axes, axes);
  }

  void add(Layer layer, const vtkSmartPointer<vtkProp>& prop)
  {
    props[static_cast<size_t>(layer)].push_back(prop);
    prop->SetVisibility(visible[static_cast<size_t>(layer)]);
    renderer->AddViewProp(prop);
  }

  /// Adds a prop that picking reports as `owner`.
  void add(Layer layer, const vtkSmartPointer<vtkProp>& prop, Owner owner)
  {
    owners[prop.GetPointer()] = std::move(owner);
    add(layer, prop);
  }

  void clear(Layer layer)
  {
    for (auto& p : props[static_cast<size_t>(layer)])
    {
      owners.erase(p.GetPointer());
      renderer->RemoveViewProp(p);
    }
    props[static_cast<size_t>(layer)].clear();
    if (auto it = shownBoxes.find(layer); it != shownBoxes.end())
    {
      it->second.first.clear();
      it->second.second.clear();
    }
    if (layer == Layer::Contacts || layer == Layer::FrictionCones || layer == Layer::Ellipsoids)
    {
      contactActors.clear(); // the next setContacts builds them again
      normalsActor = nullptr;
    }
  }

  void addModel(Layer layer, const RobotModel& model, const std::vector<Eigen::Isometry3d>& poses,
    std::vector<LinkActor>* keep)
  {
    for (int l = 0; l < static_cast<int>(model.links().size()); ++l)
    {
      for (const Geometry& g : model.link(l).visuals)
      {
        vtkSmartPointer<vtkPolyData> poly;
        if (g.kind == Geometry::Kind::Mesh && g.mesh)
          poly = sharedPolyData(g.mesh);
        else
        {
          poly = toPolyData(g.toMesh(), g.kind != Geometry::Kind::Box);
        }
        auto actor = meshActor(poly);
        const Eigen::Vector3d color = g.rgba.head<3>();
        setColor(actor, color, g.rgba[3]);
        actor->GetProperty()->SetSpecular(0.3);
        actor->GetProperty()->SetSpecularPower(20);
        if (l < static_cast<int>(poses.size()))
          setPose(actor, poses[l] * g.origin);
        add(layer, actor,
          { layer == Layer::Robot ? PickResult::Kind::Link : PickResult::Kind::Environment, l,
            model.link(l).name });
        if (keep)
          keep->push_back({ l, g.origin, color, actor });
      }
    }
  }

  /// The actors of one overlay box (an OCP or a GRC), placed by placeBox.
  struct BoxActors
  {
    vtkSmartPointer<vtkActor> fill; ///< only for solid boxes
    vtkSmartPointer<vtkActor> edges;
    std::vector<vtkSmartPointer<vtkActor>> faces; ///< the marked faces, in the box's frame
    vtkSmartPointer<vtkActor> arrow;
    vtkSmartPointer<vtkBillboardTextActor3D> text;
  };
  /// The actors of one contact (dot, friction cone, ellipsoid), on shared canonical geometry.
  struct ContactActors
  {
    vtkSmartPointer<vtkActor> dot, cone, ellipsoid;
  };
  std::vector<ContactActors> contactActors;
  vtkSmartPointer<vtkActor> normalsActor; ///< every contact's normal, one actor
  double contactMu = -1;
  int contactK = -1;
  vtkSmartPointer<vtkPolyData> dotPoly, ellipsoidPoly; ///< a dot at the origin, the unit sphere
  /// The boxes shown in the Ocps and Grcs layers, and their actors.
  std::map<Layer, std::pair<std::vector<SceneBox>, std::vector<BoxActors>>> shownBoxes;

  /// Same geometry, colours and label: only the pose and the arrow's direction may differ.
  static bool sameShape(const SceneBox& a, const SceneBox& b)
  {
    return a.edges == b.edges && a.color == b.color && a.label == b.label &&
      a.markedFaces == b.markedFaces && a.arrow.norm() == b.arrow.norm();
  }

  /// Puts a box's actors at its pose; picking reports that pose.
  void placeBox(BoxActors& actors, const SceneBox& b)
  {
    for (vtkActor* a : { actors.fill.GetPointer(), actors.edges.GetPointer() })
      if (a)
      {
        setPose(a, b.pose);
        owners[a].boxPose = b.pose;
      }
    for (auto& f : actors.faces)
      setPose(f, b.pose);
    if (actors.arrow)
      setAffine(actors.arrow, alongX(b.pose.translation(), b.arrow, b.arrow.norm()));
    if (actors.text)
    {
      const Eigen::Vector3d p = b.pose * Eigen::Vector3d(0, 0, b.edges.z() / 2 + 0.01);
      actors.text->SetPosition(p.x(), p.y(), p.z());
    }
  }

  void boxes(Layer layer, const std::vector<SceneBox>& list, bool solid)
  {
    auto& [shown, shownActors] = shownBoxes[layer];
    // Only moved (a GRC following the palm as the posture changes): the same actors, placed anew.
    bool moved = shown.size() == list.size() && shownActors.size() == list.size();
    for (std::size_t i = 0; moved && i < list.size(); ++i)
      moved = sameShape(shown[i], list[i]);
    if (moved)
    {
      for (std::size_t i = 0; i < list.size(); ++i)
        placeBox(shownActors[i], list[i]);
      shown = list;
      return;
    }
    clear(layer);
    shown = list;
    shownActors.assign(list.size(), {});
    const PickResult::Kind kind =
      layer == Layer::Ocps ? PickResult::Kind::Ocp : PickResult::Kind::Grc;
    for (std::size_t i = 0; i < list.size(); ++i)
    {
      const SceneBox& b = list[i];
      BoxActors& actors = shownActors[i];
      const Owner owner{ kind, static_cast<int>(i), b.label, b.pose, b.edges };
      auto cube = vtkSmartPointer<vtkCubeSource>::New();
      cube->SetXLength(std::max(b.edges.x(), 1e-4));
      cube->SetYLength(std::max(b.edges.y(), 1e-4));
      cube->SetZLength(std::max(b.edges.z(), 1e-4));
      cube->Update();
      vtkSmartPointer<vtkPolyData> poly = cube->GetOutput();
      if (solid)
      {
        actors.fill = meshActor(poly);
        setColor(actors.fill, b.color, 0.25);
        add(layer, actors.fill, owner);
      }
      actors.edges = meshActor(poly);
      setColor(actors.edges, b.color, 1.0);
      actors.edges->GetProperty()->SetRepresentationToWireframe();
      actors.edges->GetProperty()->SetLineWidth(2.0);
      actors.edges->GetProperty()->LightingOff();
      add(layer, actors.edges, owner);
      for (int f : b.markedFaces)
      {
        const int axis = f / 2;
        const double sign = (f % 2 == 0) ? 1.0 : -1.0;
        auto face = vtkSmartPointer<vtkCubeSource>::New();
        Eigen::Vector3d e = b.edges;
        e[axis] = 1e-4;
        face->SetXLength(std::max(e.x(), 1e-4));
        face->SetYLength(std::max(e.y(), 1e-4));
        face->SetZLength(std::max(e.z(), 1e-4));
        Eigen::Vector3d c = Eigen::Vector3d::Zero();
        c[axis] = sign * b.edges[axis] / 2;
        face->SetCenter(c.data());
        face->Update();
        auto fa = meshActor(face->GetOutput());
        setColor(fa, palette::kMarkedFace.vec(), 0.55);
        add(layer, fa);
        actors.faces.push_back(fa);
      }
      if (b.arrow.norm() > 0)
      {
        auto arrowSrc = vtkSmartPointer<vtkArrowSource>::New();
        arrowSrc->SetTipResolution(24);
        arrowSrc->SetShaftResolution(24);
        arrowSrc->Update();
        actors.arrow = meshActor(arrowSrc->GetOutput());
        setColor(actors.arrow, b.color);
        add(layer, actors.arrow);
      }
      if (!b.label.empty())
      {
        actors.text = vtkSmartPointer<vtkBillboardTextActor3D>::New();
        actors.text->SetInput(b.label.c_str());
        actors.text->GetTextProperty()->SetFontSize(14);
        actors.text->GetTextProperty()->SetColor(palette::kBoxLabel.vec().data());
        actors.text->GetTextProperty()->SetBold(true);
        add(layer, actors.text);
      }
      placeBox(actors, b);
    }
  }

  void applyRobotPose()
  {
    for (auto& la : robotActors)
    {
      if (la.link < static_cast<int>(robotPoses.size()))
        setPose(la.actor, robotPoses[la.link] * la.origin);
      const bool red =
        std::find(highlighted.begin(), highlighted.end(), la.link) != highlighted.end();
      setColor(la.actor, red ? palette::kHighlightedLink.vec() : la.color);
    }
  }
};

GraspScene::GraspScene()
  : d_(std::make_unique<Impl>())
{
}
GraspScene::~GraspScene() = default;

vtkRenderer* GraspScene::renderer() const
{
  return d_->renderer;
}

void GraspScene::setRobot(std::shared_ptr<const RobotModel> robot)
{
  d_->clear(Layer::Robot);
  d_->robotActors.clear();
  d_->robotShown = -1;
  d_->robot = std::move(robot);
  if (d_->robot)
    d_->addModel(Layer::Robot, *d_->robot, d_->robotPoses, &d_->robotActors);
}

void GraspScene::setRobotPose(const std::vector<Eigen::Isometry3d>& linkPoses)
{
  d_->robotPoses = linkPoses;
  d_->applyRobotPose();
}

void GraspScene::addEnvironment(
  const RobotModel& model, const std::vector<Eigen::Isometry3d>& linkPoses)
{
  d_->addModel(Layer::Environment, model, linkPoses, nullptr);
}

void GraspScene::clearEnvironment()
{
  d_->clear(Layer::Environment);
}

void GraspScene::setObject(const ObjectModel& object)
{
  d_->clear(Layer::Object);
  if (object.mesh.empty())
    return;
  auto actor = meshActor(toPolyData(object.mesh));
  setColor(actor, palette::kObject.vec());
  actor->GetProperty()->SetSpecular(0.4);
  actor->GetProperty()->SetSpecularPower(30);
  setPose(actor, object.pose);
  d_->add(Layer::Object, actor, { PickResult::Kind::Object, 0, object.name });
}

void GraspScene::setObjectPose(const Eigen::Isometry3d& pose)
{
  for (const vtkSmartPointer<vtkProp>& prop : d_->props[static_cast<size_t>(Layer::Object)])
    if (auto* actor = vtkActor::SafeDownCast(prop))
      setPose(actor, pose);
}

void GraspScene::setPalmMarks(const std::vector<ScenePalmMark>& marks)
{
  Impl& d = *d_;
  d.clear(Layer::Reachability);
  d.palmMarks = marks;
  if (marks.empty())
    return;
  constexpr double cube = 0.012, axis = 0.04; // m
  auto cubePoly = toPolyData(makeBox(Eigen::Vector3d::Constant(cube)), false);
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  auto colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colors->SetNumberOfComponents(3);
  for (int i = 0; i < static_cast<int>(marks.size()); ++i)
  {
    const ScenePalmMark& m = marks[i];
    auto actor = meshActor(cubePoly);
    setColor(actor, m.color);
    setPose(actor, m.pose);
    d.add(Layer::Reachability, actor, { PickResult::Kind::PalmPose, i, m.label, m.pose });
    const Eigen::Vector3d o = m.pose.translation();
    for (int a = 0; a < 3; ++a)
    {
      const Eigen::Vector3d tip = o + axis * m.pose.linear().col(a);
      const vtkIdType ids[2] = { points->InsertNextPoint(o.data()),
        points->InsertNextPoint(tip.data()) };
      lines->InsertNextCell(2, ids);
      const unsigned char c[3] = { static_cast<unsigned char>(255 * m.color.x()),
        static_cast<unsigned char>(255 * m.color.y()),
        static_cast<unsigned char>(255 * m.color.z()) };
      colors->InsertNextTypedTuple(c);
    }
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetLines(lines);
  poly->GetCellData()->SetScalars(colors);
  auto triads = meshActor(poly);
  triads->GetProperty()->SetLineWidth(2.0);
  d.add(Layer::Reachability, triads);
}

const std::vector<ScenePalmMark>& GraspScene::palmMarks() const
{
  return d_->palmMarks;
}

void GraspScene::setOcps(const std::vector<SceneBox>& boxes)
{
  d_->boxes(Layer::Ocps, boxes, true);
}

void GraspScene::setGrcs(const std::vector<SceneBox>& boxes)
{
  d_->boxes(Layer::Grcs, boxes, false);
}

void GraspScene::setContacts(const std::vector<SceneContact>& contacts, double mu, int k)
{
  const double coneLength = 0.04;
  Impl& d = *d_;
  // The same number of contacts with the same cone (the stepper going from sample to sample):
  // the same actors, placed anew. Otherwise new actors on shared canonical geometry.
  const bool reuse = !contacts.empty() && contacts.size() == d.contactActors.size() &&
    mu == d.contactMu && k == d.contactK;
  if (!reuse)
  {
    d.clear(Layer::Contacts);
    d.clear(Layer::FrictionCones);
    d.clear(Layer::Ellipsoids);
    if (contacts.empty())
      return;
    d.contactMu = mu;
    d.contactK = k;
    if (!d.dotPoly)
    {
      auto sphere = vtkSmartPointer<vtkSphereSource>::New();
      sphere->SetRadius(0.005);
      sphere->SetThetaResolution(16);
      sphere->SetPhiResolution(12);
      sphere->Update();
      d.dotPoly = sphere->GetOutput();
      auto ell = vtkSmartPointer<vtkSphereSource>::New();
      ell->SetThetaResolution(24);
      ell->SetPhiResolution(16);
      ell->Update();
      d.ellipsoidPoly = ell->GetOutput();
    }
    // Polyhedral friction cone in the contact frame (t1, t2, n): apex at the origin, opening
    // outward (against the inward normal: the finger pushes along n, the cone of admissible forces
    // is drawn on the finger's side).
    auto pts = vtkSmartPointer<vtkPoints>::New();
    auto tris = vtkSmartPointer<vtkCellArray>::New();
    pts->InsertNextPoint(0.0, 0.0, 0.0);
    for (int j = 0; j < k; ++j)
    {
      const double a = 2 * M_PI * j / k;
      const Eigen::Vector3d edge(mu * std::cos(a), mu * std::sin(a), 1.0);
      const Eigen::Vector3d p = -edge.normalized() * coneLength;
      pts->InsertNextPoint(p.data());
    }
    for (int j = 0; j < k; ++j)
    {
      const vtkIdType ids[3] = { 0, 1 + j, 1 + (j + 1) % k };
      tris->InsertNextCell(3, ids);
    }
    auto cone = vtkSmartPointer<vtkPolyData>::New();
    cone->SetPoints(pts);
    cone->SetPolys(tris);
    for (std::size_t i = 0; i < contacts.size(); ++i)
    {
      Impl::ContactActors actors;
      actors.dot = meshActor(d.dotPoly);
      setColor(actors.dot, palette::kContact.vec());
      d.add(Layer::Contacts, actors.dot);
      actors.cone = meshActor(cone);
      setColor(actors.cone, palette::kFrictionCone.vec(), 0.35);
      d.add(Layer::FrictionCones, actors.cone);
      actors.ellipsoid = meshActor(d.ellipsoidPoly);
      setColor(actors.ellipsoid, palette::kForceEllipsoid.vec(), 0.3);
      d.add(Layer::Ellipsoids, actors.ellipsoid);
      d.contactActors.push_back(actors);
    }
    d.normalsActor = meshActor(vtkSmartPointer<vtkPolyData>::New());
    setColor(d.normalsActor, palette::kContactNormal.vec());
    d.normalsActor->GetProperty()->SetLineWidth(3.0);
    d.normalsActor->GetProperty()->LightingOff();
    d.add(Layer::Contacts, d.normalsActor);
  }
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> normals;
  for (std::size_t i = 0; i < contacts.size(); ++i)
  {
    const SceneContact& c = contacts[i];
    Impl::ContactActors& actors = d.contactActors[i];
    const Eigen::Vector3d n = c.normal.normalized();
    const Eigen::Vector3d t1 = perpendicular(n);
    const Eigen::Vector3d t2 = n.cross(t1);
    Eigen::Isometry3d frame = Eigen::Isometry3d::Identity(); // the contact frame (t1, t2, n)
    frame.linear().col(0) = t1;
    frame.linear().col(1) = t2;
    frame.linear().col(2) = n;
    frame.translation() = c.position;
    setPose(actors.dot, Eigen::Isometry3d(Eigen::Translation3d(c.position)));
    setPose(actors.cone, frame);
    // Ellipsoid approximation (eq. 2) drawn in the same scale: centre at f_max n, semi-axes mu
    // f_max (tangential) and alpha f_max (normal), with f_max mapped to the cone length and alpha =
    // 0.5.
    Eigen::Isometry3d E = Eigen::Isometry3d::Identity();
    E.linear().col(0) = t1 * mu * coneLength;
    E.linear().col(1) = t2 * mu * coneLength;
    E.linear().col(2) = n * 0.5 * coneLength;
    E.translation() = c.position - n * coneLength;
    setAffine(actors.ellipsoid, E);
    normals.push_back({ c.position, c.position - n * coneLength * 1.2 });
  }
  vtkPolyDataMapper::SafeDownCast(d.normalsActor->GetMapper())->SetInputData(lines(normals));
}

void GraspScene::setHighlightedLinks(const std::vector<int>& links)
{
  d_->highlighted = links;
  d_->applyRobotPose();
}

void GraspScene::setRoadmap(const std::vector<Eigen::Vector3d>& vertices,
  const std::vector<std::pair<int, int>>& edges, const std::vector<Eigen::Vector3d>& path)
{
  d_->clear(Layer::Roadmap);
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> segs;
  for (const auto& [a, b] : edges)
    if (a >= 0 && b >= 0 && a < static_cast<int>(vertices.size()) &&
      b < static_cast<int>(vertices.size()))
      segs.push_back({ vertices[a], vertices[b] });
  if (!segs.empty())
  {
    auto ea = meshActor(lines(segs));
    setColor(ea, palette::kRoadmapEdge.vec(), 0.6);
    ea->GetProperty()->LightingOff();
    d_->add(Layer::Roadmap, ea);
  }
  if (!vertices.empty())
  {
    // One sphere per vertex, all in one actor: a roadmap of thousands of vertices stays one draw.
    auto s = vtkSmartPointer<vtkSphereSource>::New();
    s->SetRadius(0.004);
    s->Update();
    vtkPolyData* sphere = s->GetOutput();
    vtkDataArray* sphereNormals = sphere->GetPointData()->GetNormals();
    const vtkIdType n = sphere->GetNumberOfPoints();
    auto pts = vtkSmartPointer<vtkPoints>::New();
    auto normals = vtkSmartPointer<vtkFloatArray>::New();
    normals->SetNumberOfComponents(3);
    normals->SetName("Normals");
    auto polys = vtkSmartPointer<vtkCellArray>::New();
    for (std::size_t k = 0; k < vertices.size(); ++k)
    {
      const vtkIdType offset = static_cast<vtkIdType>(k) * n;
      for (vtkIdType i = 0; i < n; ++i)
      {
        double p[3];
        sphere->GetPoint(i, p);
        pts->InsertNextPoint(
          p[0] + vertices[k].x(), p[1] + vertices[k].y(), p[2] + vertices[k].z());
        if (sphereNormals)
          normals->InsertNextTuple(sphereNormals->GetTuple(i));
      }
      vtkCellArray* cells = sphere->GetPolys();
      cells->InitTraversal();
      vtkIdType count;
      const vtkIdType* ids;
      std::vector<vtkIdType> shifted;
      while (cells->GetNextCell(count, ids))
      {
        shifted.assign(ids, ids + count);
        for (vtkIdType& id : shifted)
          id += offset;
        polys->InsertNextCell(count, shifted.data());
      }
    }
    auto merged = vtkSmartPointer<vtkPolyData>::New();
    merged->SetPoints(pts);
    merged->SetPolys(polys);
    if (sphereNormals)
      merged->GetPointData()->SetNormals(normals);
    auto a = meshActor(merged);
    setColor(a, palette::kRoadmapVertex.vec());
    d_->add(Layer::Roadmap, a);
  }
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> psegs;
  for (std::size_t i = 1; i < path.size(); ++i)
    psegs.push_back({ path[i - 1], path[i] });
  if (!psegs.empty())
  {
    auto pa = meshActor(lines(psegs));
    setColor(pa, palette::kPath.vec());
    pa->GetProperty()->SetLineWidth(4.0);
    pa->GetProperty()->LightingOff();
    d_->add(Layer::Roadmap, pa);
  }
}

void GraspScene::attachTo(vtkRenderWindow* window) const
{
  window->AddRenderer(d_->renderer);
  window->AddRenderer(d_->wrench);
}

void GraspScene::detachFrom(vtkRenderWindow* window) const
{
  window->RemoveRenderer(d_->wrench);
  window->RemoveRenderer(d_->renderer);
}

void GraspScene::setWrenchView(
  const Mesh& hull, const Eigen::Vector3d& holding, const std::string& title)
{
  d_->wrench->RemoveAllViewProps();
  d_->wrenchHasData = !hull.empty();
  d_->wrenchHull = hull;
  d_->wrenchHolding = holding;
  d_->wrenchTitle = d_->wrenchHasData ? title : std::string();
  d_->wrench->SetDraw(d_->wrenchHasData && layerVisible(Layer::Wrench));
  if (!d_->wrenchHasData)
    return;
  auto fill = meshActor(toPolyData(hull, false));
  setColor(fill, palette::kWrenchHull.vec(), 0.45);
  d_->wrench->AddViewProp(fill);
  auto edges = meshActor(toPolyData(hull, false));
  setColor(edges, palette::kWrenchHullEdges.vec());
  edges->GetProperty()->SetRepresentationToWireframe();
  edges->GetProperty()->LightingOff();
  d_->wrench->AddViewProp(edges);
  const Eigen::AlignedBox3d b = hull.bounds();
  const double size = (b.max() - b.min()).norm();
  auto dot = vtkSmartPointer<vtkSphereSource>::New();
  dot->SetRadius(0.03 * size);
  dot->SetCenter(holding.data());
  dot->SetThetaResolution(16);
  dot->SetPhiResolution(12);
  dot->Update();
  auto da = meshActor(dot->GetOutput());
  setColor(da, palette::kWrenchOrigin.vec());
  d_->wrench->AddViewProp(da);
  auto origin = vtkSmartPointer<vtkAxesActor>::New();
  origin->SetTotalLength(0.25 * size, 0.25 * size, 0.25 * size);
  origin->SetAxisLabels(false);
  d_->wrench->AddViewProp(origin);
  auto text = vtkSmartPointer<vtkBillboardTextActor3D>::New();
  text->SetInput(title.c_str());
  text->SetPosition(b.min().x(), b.min().y(), b.max().z());
  text->GetTextProperty()->SetFontSize(12);
  text->GetTextProperty()->SetColor(palette::kWrenchTitle.vec().data());
  d_->wrench->AddViewProp(text);
  vtkCamera* cam = d_->wrench->GetActiveCamera();
  const Eigen::Vector3d c = 0.5 * (b.min() + b.max());
  const Eigen::Vector3d pos = c + Eigen::Vector3d(1.0, -0.8, 0.6).normalized() * size;
  cam->SetFocalPoint(c.data());
  cam->SetPosition(pos.data());
  cam->SetViewUp(0, 0, 1);
  d_->wrench->ResetCamera();
}

const Mesh& GraspScene::wrenchHull() const
{
  return d_->wrenchHull;
}

const Eigen::Vector3d& GraspScene::wrenchHolding() const
{
  return d_->wrenchHolding;
}

const std::string& GraspScene::wrenchTitle() const
{
  return d_->wrenchTitle;
}

void GraspScene::setLayerVisible(Layer layer, bool visible)
{
  const auto i = static_cast<size_t>(layer);
  if (i >= d_->visible.size())
    return;
  d_->visible[i] = visible;
  if (layer == Layer::Wrench)
    d_->wrench->SetDraw(visible && d_->wrenchHasData);
  for (auto& p : d_->props[i])
    p->SetVisibility(visible);
  if (layer == Layer::Robot)
    setRobotActorsShown(d_->robotShown);
}

void GraspScene::setRobotActorsShown(int count)
{
  d_->robotShown = count;
  const bool layer = d_->visible[static_cast<size_t>(Layer::Robot)];
  for (int k = 0; k < static_cast<int>(d_->robotActors.size()); ++k)
    d_->robotActors[k].actor->SetVisibility(layer && (count < 0 || k < count));
}

std::vector<std::size_t> GraspScene::robotActorTriangles() const
{
  std::vector<std::size_t> out;
  for (const auto& la : d_->robotActors)
  {
    auto* data = vtkPolyData::SafeDownCast(la.actor->GetMapper()->GetInput());
    out.push_back(data ? static_cast<std::size_t>(data->GetNumberOfPolys()) : 0);
  }
  return out;
}

bool GraspScene::layerVisible(Layer layer) const
{
  const auto i = static_cast<size_t>(layer);
  return i < d_->visible.size() && d_->visible[i];
}

const char* pickKindName(PickResult::Kind kind)
{
  switch (kind)
  {
    case PickResult::Kind::None:
      return "none";
    case PickResult::Kind::Link:
      return "link";
    case PickResult::Kind::Object:
      return "object";
    case PickResult::Kind::Ocp:
      return "ocp";
    case PickResult::Kind::Grc:
      return "grc";
    case PickResult::Kind::Environment:
      return "environment";
    case PickResult::Kind::PalmPose:
      return "palm_pose";
  }
  return "none";
}

PickResult GraspScene::pick(double x, double y) const
{
  PickResult r;
  auto picker = vtkSmartPointer<vtkCellPicker>::New();
  picker->SetTolerance(0.002);
  picker->PickFromListOn();
  for (const auto& [prop, owner] : d_->owners)
    picker->AddPickList(prop);
  if (!picker->Pick(x, y, 0.0, d_->renderer))
    return r;
  const auto it = d_->owners.find(picker->GetViewProp());
  if (it == d_->owners.end())
    return r;
  const Impl::Owner& o = it->second;
  r.kind = o.kind;
  r.index = o.index;
  r.name = o.name;
  r.boxPose = o.boxPose;
  r.boxEdges = o.boxEdges;
  double p[3];
  picker->GetPickPosition(p);
  r.point = Eigen::Vector3d(p[0], p[1], p[2]);
  return r;
}

Eigen::Vector2d GraspScene::worldToDisplay(const Eigen::Vector3d& p) const
{
  d_->renderer->SetWorldPoint(p.x(), p.y(), p.z(), 1.0);
  d_->renderer->WorldToDisplay();
  double d[3];
  d_->renderer->GetDisplayPoint(d);
  return { d[0], d[1] };
}

std::array<double, 6> GraspScene::visibleBounds() const
{
  std::array<double, 6> b{};
  d_->renderer->ComputeVisiblePropBounds(b.data());
  return b;
}

void GraspScene::setCamera(CameraPreset preset)
{
  const auto b = visibleBounds();
  const bool valid = b[0] <= b[1];
  const Eigen::Vector3d c = valid
    ? Eigen::Vector3d((b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2)
    : Eigen::Vector3d::Zero();
  Eigen::Vector3d dir(1, 0, 0), up(0, 0, 1);
  switch (preset)
  {
    case CameraPreset::Front:
      dir = { 1, 0, 0 };
      break;
    case CameraPreset::Top:
      dir = { 0, 0, 1 };
      up = { 1, 0, 0 };
      break;
    case CameraPreset::Side:
      dir = { 0, -1, 0 };
      break;
    case CameraPreset::Iso:
    case CameraPreset::FitAll:
    case CameraPreset::Hand:
      dir = isoDirection();
      break;
  }
  aim(d_->renderer, c, dir, up, nullptr);
}

void GraspScene::frameBox(const Eigen::AlignedBox3d& box)
{
  if (box.isEmpty())
  {
    setCamera(CameraPreset::Iso);
    return;
  }
  double b[6] = { box.min().x(), box.max().x(), box.min().y(), box.max().y(), box.min().z(),
    box.max().z() };
  aim(d_->renderer, box.center(), isoDirection(), Eigen::Vector3d::UnitZ(), b);
}

void GraspScene::setCamera(const Eigen::Vector3d& position, const Eigen::Vector3d& focalPoint,
  const Eigen::Vector3d& up, double viewAngleDeg)
{
  vtkCamera* cam = d_->renderer->GetActiveCamera();
  cam->SetPosition(position.data());
  cam->SetFocalPoint(focalPoint.data());
  cam->SetViewUp(up.data());
  cam->SetViewAngle(viewAngleDeg);
  d_->renderer->ResetCameraClippingRange();
}

bool GraspScene::renderToPng(
  const std::string& file, int width, int height, std::string* error) const
{
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
  {
    if (error)
      *error =
        "no X display (DISPLAY is not set): offscreen rendering needs an X server such as Xvfb";
    return false;
  }
  if (width <= 0 || height <= 0 || width > 8192 || height > 8192)
  {
    if (error)
      *error = "image size must be between 1 and 8192 pixels";
    return false;
  }
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  window->SetOffScreenRendering(1);
  window->SetSize(width, height);
  window->SetMultiSamples(0);
  attachTo(window);
  d_->renderer->ResetCameraClippingRange();
  const bool ok = writeWindowPng(window, file);
  detachFrom(window);
  if (!ok && error)
    *error = "cannot write " + file;
  return ok;
}

} // namespace graspbox::ui
