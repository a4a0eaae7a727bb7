#include "widgets/Document.h"

#include "io/HandFile.h"
#include "io/ObjectLoader.h"
#include "io/SceneFile.h"
#include "util/Error.h"
#include "widgets/UndoCommands.h"

#include <QUndoStack>

#include <cmath>
#include <filesystem>
#include <set>

namespace graspbox::ui
{

Document::Document(QObject* parent)
  : QObject(parent)
  , undo_(new QUndoStack(this))
{
  connect(undo_, &QUndoStack::indexChanged, this, [this] { updateModified(); });
}

void Document::load(const WorkspaceRequest& request)
{
  Workspace ws = loadWorkspace(request); // throws before anything changes
  ws_ = std::move(ws);
  request_ = request;
  q_ = ws_.initialPosture;
  savedStyles_ = ws_.hand ? ws_.hand->styles : std::vector<GraspStyle>{};
  selected_ = -1;
  ++meshGeneration_;
  ++objectIdentity_;
  undo_->clear();
  markSceneSaved();
  updateModified();
  emit workspaceChanged();
  emit postureChanged();
  emit handChanged();
  emit selectedStyleChanged(selected_);
}

void Document::adoptNewHand(const WorkspaceRequest& robot, HandDescription hand,
  std::shared_ptr<const RobotModel> loaded)
{
  // Throws before anything changes.
  adoptNewHandWorkspace(robot, withNewHand(ws_, robot, std::move(hand), std::move(loaded)));
}

void Document::adoptNewHandWorkspace(const WorkspaceRequest& robot, Workspace ws)
{
  ws_ = std::move(ws);
  WorkspaceRequest r = robotRequestOf(robot);
  r.objectFile = ws_.objectFile;
  r.mass = request_.mass;
  r.unitScale = request_.unitScale;
  if (ws_.object)
    r.objectPose = ws_.object->pose;
  request_ = r;
  q_ = ws_.initialPosture;
  savedStyles_.clear(); // never saved: modified while it has styles
  selected_ = ws_.hand->styles.empty() ? -1 : 0;
  ++objectIdentity_;
  undo_->clear();
  markSceneSaved();
  modified_ = false;
  updateModified();
  emit workspaceChanged();
  emit postureChanged();
  emit handChanged();
  emit selectedStyleChanged(selected_);
}

void Document::reload()
{
  std::vector<std::string> joints;
  if (ws_.robot)
    for (int v = 0; v < ws_.robot->dof(); ++v)
      joints.push_back(ws_.robot->joint(ws_.robot->variableJoint(v)).name);
  const Eigen::VectorXd q = q_;
  load(request_);
  bool same = static_cast<int>(joints.size()) == ws_.robot->dof();
  for (int v = 0; same && v < ws_.robot->dof(); ++v)
    same = ws_.robot->joint(ws_.robot->variableJoint(v)).name == joints[v];
  if (same)
    applyPosture(q);
}

void Document::loadObject(
  const QString& file, std::optional<double> mass, std::optional<double> unitScale)
{
  // Core loads and places it as loadWorkspace would (a pose-less object at rest on the scene's
  // support, not at the world origin), on the loaded robot (planner/Workspace.h withObject).
  WorkspaceRequest r = request_;
  r.objectFile = file.toStdString();
  r.mass = mass;
  r.unitScale = unitScale;
  r.objectPose.reset();
  r.objectRest.reset();
  ws_ = withObject(ws_, r);
  request_.objectFile = ws_.objectFile;
  request_.mass = mass;
  request_.unitScale = unitScale;
  request_.objectPose.reset();
  request_.objectRest.reset();
  ++meshGeneration_;
  // Another object is not an edit of this one: the edits of the old one on the stack become inert
  // (the style edits stay undoable), and the new one counts as saved.
  ++objectIdentity_;
  markSceneSaved();
  emit workspaceChanged();
}

void Document::setPosture(const Eigen::VectorXd& q)
{
  if (!ws_.robot || q.size() != ws_.robot->dof())
    return;
  applyPosture(q);
}

void Document::applyPosture(const Eigen::VectorXd& q)
{
  Eigen::VectorXd c = ws_.robot->clamp(q);
  ws_.robot->applyMimic(c);
  q_ = c;
  emit postureChanged();
}

void Document::moveJoint(int v, double value)
{
  if (!ws_.robot || v < 0 || v >= q_.size())
    return;
  Eigen::VectorXd q = q_;
  q[v] = value;
  q = ws_.robot->clamp(q);
  ws_.robot->applyMimic(q);
  if (q == q_)
    return;
  const std::string name = ws_.robot->joint(ws_.robot->variableJoint(v)).name;
  undo_->push(
    new PostureCommand(this, q_, q, v, QString("Move %1").arg(QString::fromStdString(name))));
}

void Document::commitPosture(const Eigen::VectorXd& before, const QString& text)
{
  if (!ws_.robot || before.size() != q_.size() || before == q_)
    return;
  undo_->push(new PostureCommand(this, before, q_, -1, text));
}

void Document::setSelectedStyle(int index)
{
  const int n = ws_.hand ? static_cast<int>(ws_.hand->styles.size()) : 0;
  if (index < 0 || index >= n)
    index = -1;
  if (index == selected_)
    return;
  selected_ = index;
  emit selectedStyleChanged(selected_);
}

std::vector<GraspStyle> Document::resolvedStyles(std::vector<GraspStyle> styles) const
{
  if (!ws_.hand || !ws_.robot)
    throw InvalidArgument("no hand description loaded");
  HandDescription h = *ws_.hand;
  h.styles = std::move(styles);
  resolveHandDescription(h, *ws_.robot); // throws with core's one-line reason
  return std::move(h.styles);
}

void Document::editStyles(
  std::vector<GraspStyle> styles, const QString& text, const QString& mergeKey)
{
  std::vector<GraspStyle> resolved = resolvedStyles(std::move(styles));
  if (resolved == ws_.hand->styles)
    return;
  undo_->push(new StylesCommand(this, ws_.hand->styles, std::move(resolved), text, mergeKey));
}

void Document::applyPostureToStyle(int index)
{
  if (!ws_.hand || index < 0 || index >= static_cast<int>(ws_.hand->styles.size()))
    throw InvalidArgument("no style selected");
  const RobotModel& robot = *ws_.robot;
  std::vector<GraspStyle> styles = ws_.hand->styles;
  GraspStyle& s = styles[index];
  // Every non-mimic hand joint, and the mimic ones the posture listed already.
  std::set<std::string> keys;
  for (const auto& kv : s.referencePosture)
    keys.insert(kv.first);
  std::map<std::string, double> posture = handPosture();
  for (int v : ws_.hand->handVariables())
  {
    const Joint& j = robot.joint(robot.variableJoint(v));
    if (j.isMimic() && keys.count(j.name))
      posture[j.name] = q_[v];
  }
  s.referencePosture = posture;
  editStyles(std::move(styles), QString("Apply posture to style %1").arg(s.id));
}

std::map<std::string, double> Document::handPosture() const
{
  std::map<std::string, double> posture;
  if (!ws_.hand || !ws_.robot)
    return posture;
  for (int v : ws_.hand->handVariables())
  {
    const Joint& j = ws_.robot->joint(ws_.robot->variableJoint(v));
    if (!j.isMimic())
      posture[j.name] = q_[v];
  }
  return posture;
}

bool Document::isModified() const
{
  return modified_;
}

void Document::updateModified()
{
  const bool m = ws_.hand && (ws_.hand->styles != savedStyles_ || ws_.handFile.empty());
  if (m == modified_)
    return;
  modified_ = m;
  emit modifiedChanged(m);
}

void Document::applyStyles(const std::vector<GraspStyle>& styles)
{
  auto h = std::make_shared<HandDescription>(*ws_.hand);
  h->styles = styles;
  ws_.hand = std::move(h);
  if (selected_ >= static_cast<int>(styles.size()))
  {
    selected_ = static_cast<int>(styles.size()) - 1;
    emit selectedStyleChanged(selected_);
  }
  emit handChanged();
}

void Document::saveHand(const QString& file)
{
  if (!ws_.hand || !ws_.robot)
    throw InvalidArgument("no hand description to save");
  const std::string f = file.toStdString();
  HandDescription toSave = *ws_.hand;
  if (toSave.sourceFile.empty())
  {
    // A new hand: its robot key names the (hand's) URDF relative to the new file.
    const std::filesystem::path dir = std::filesystem::absolute(f).parent_path();
    toSave.robotFile =
      std::filesystem::absolute(ws_.robotFile).lexically_normal().lexically_relative(dir).string();
  }
  saveHandFile(toSave, f); // atomic; throws, leaving the file as it was
  // Read back what was written: the robot path is now relative to the new file's folder.
  HandDescription h = loadHandFile(f, *ws_.robot);
  h.styles = ws_.hand->styles;
  ws_.hand = std::make_shared<HandDescription>(std::move(h));
  ws_.handFile = f;
  request_.robotFile = ws_.robotFile;
  request_.handFile = f;
  savedStyles_ = ws_.hand->styles;
  updateModified();
}

// ------------------------------------------------------------------------------------ the object

ObjectState Document::objectState() const
{
  return ObjectState{ ws_.object, ws_.placement, request_.mass, request_.unitScale };
}

void Document::applyObject(const ObjectState& state)
{
  const bool reshaped = state.object.has_value() != ws_.object.has_value() ||
    (state.object && state.object->mesh.vertices != ws_.object->mesh.vertices);
  ws_.object = state.object;
  ws_.placement = state.placement;
  request_.mass = state.mass;
  request_.unitScale = state.unitScale;
  // reload() keeps the object where the user put it; a placed one is placed again.
  if (ws_.object && !ws_.placement)
    request_.objectPose = ws_.object->pose;
  else
    request_.objectPose.reset();
  request_.objectRest.reset();
  if (reshaped)
    ++meshGeneration_;
  updateSceneModified();
  emit objectChanged(reshaped);
}

void Document::setObjectPose(const Eigen::Isometry3d& pose)
{
  if (!ws_.object)
    return;
  ObjectState s = objectState();
  s.object->pose = pose;
  s.object->poseGiven = true;
  s.placement.reset(); // the user's pose, no longer core's placement
  applyObject(s);
}

void Document::commitObject(const ObjectState& before, const QString& text)
{
  const ObjectState after = objectState();
  const bool same = before.object.has_value() == after.object.has_value() &&
    (!after.object ||
      (before.object->pose.matrix() == after.object->pose.matrix() &&
        before.object->mass == after.object->mass &&
        before.object->mesh.vertices == after.object->mesh.vertices)) &&
    before.mass == after.mass && before.unitScale == after.unitScale;
  if (same)
    return;
  undo_->push(new ObjectCommand(this, before, after, text, {}));
}

void Document::moveObject(const Eigen::Isometry3d& pose, const QString& text, const QString& mergeKey)
{
  if (!ws_.object || pose.matrix() == ws_.object->pose.matrix())
    return;
  const ObjectState before = objectState();
  ObjectState after = before;
  after.object->pose = pose;
  after.object->poseGiven = true;
  after.placement.reset();
  undo_->push(new ObjectCommand(this, before, std::move(after), text, mergeKey));
}

void Document::setObjectMass(double mass, const QString& mergeKey)
{
  if (!ws_.object)
    return;
  if (!std::isfinite(mass) || mass <= 0.0)
    throw InvalidArgument("the object's mass must be > 0 kg");
  if (mass == ws_.object->mass)
    return;
  const ObjectState before = objectState();
  ObjectState after = before;
  after.object->mass = mass;
  after.mass = mass;
  undo_->push(new ObjectCommand(this, before, std::move(after), "Set object mass", mergeKey));
}

void Document::setObjectUnitScale(std::optional<double> unitScale)
{
  if (!ws_.object || unitScale == request_.unitScale)
    return;
  WorkspaceRequest r = request_;
  r.objectFile = ws_.objectFile;
  r.unitScale = unitScale;
  r.objectPose.reset();
  r.objectRest.reset();
  const Workspace w = withObject(ws_, r); // throws before anything changes
  const ObjectState before = objectState();
  ObjectState after{ w.object, w.placement, request_.mass, unitScale };
  undo_->push(new ObjectCommand(this, before, std::move(after), "Set object units", {}));
}

const ObjectPlacement* Document::objectSupport(QString* reason) const
{
  if (!ws_.object)
  {
    if (reason)
      *reason = "no object";
    return nullptr;
  }
  if (supportGeneration_ != meshGeneration_)
  {
    supportGeneration_ = meshGeneration_;
    support_.reset();
    supportError_.clear();
    try
    {
      support_ = graspbox::objectSupport(ws_);
    }
    catch (const std::exception& e)
    {
      supportError_ = e.what();
    }
  }
  if (!support_ && reason)
    *reason = supportError_;
  return support_ ? &*support_ : nullptr;
}

Eigen::Isometry3d Document::settledPose(const Eigen::Isometry3d& pose, int rest) const
{
  const ObjectPlacement* support = objectSupport();
  if (!support || rest >= static_cast<int>(support->rests.size()))
    return pose;
  return settleOnSupport(*support, pose, rest);
}

void Document::placeObjectOnSupport(int rest)
{
  QString reason;
  const ObjectPlacement* support = objectSupport(&reason);
  if (!support)
    throw InvalidArgument(reason.toStdString());
  const Eigen::Isometry3d pose = settleOnSupport(*support, ws_.object->pose, rest); // may throw
  moveObject(pose, rest < 0 ? QString("Place object on support")
                            : QString("Place object on support (rest %1)").arg(rest));
}

void Document::markSceneSaved()
{
  savedObjectPose_.reset();
  if (ws_.object)
    savedObjectPose_ = ws_.object->pose;
  savedMass_ = request_.mass;
  savedUnitScale_ = request_.unitScale;
  updateSceneModified();
}

void Document::updateSceneModified()
{
  const std::optional<Eigen::Isometry3d> pose =
    ws_.object ? std::optional<Eigen::Isometry3d>(ws_.object->pose) : std::nullopt;
  const bool m = pose.has_value() != savedObjectPose_.has_value() ||
    (pose && pose->matrix() != savedObjectPose_->matrix()) || request_.mass != savedMass_ ||
    request_.unitScale != savedUnitScale_;
  if (m == sceneModified_)
    return;
  sceneModified_ = m;
  emit sceneModifiedChanged(m);
}

void Document::saveScene(const QString& file)
{
  if (!ws_.robot)
    throw InvalidArgument("no scene to save");
  // The loaded scene's keys (support, initial posture) stay; the parts are the workspace's.
  SceneDescription s = ws_.sceneFile.empty() ? SceneDescription{} : loadSceneFile(ws_.sceneFile);
  if (!request_.robotFile.empty())
  {
    s.armFile = request_.armFile;
    s.mount = request_.mount;
    s.basePose = request_.basePose;
    s.initialPosture.clear();
  }
  else if (!request_.handFile.empty())
  {
    s.armFile.clear();
    s.basePose.reset();
    s.initialPosture.clear();
  }
  s.robotFile = ws_.robotFile;
  s.handFile = ws_.handFile;
  s.environmentFiles.clear();
  for (const EnvironmentModel& e : ws_.environment)
    s.environmentFiles.push_back(e.sourceFile);
  // The scene's own mass and units stay with its object unless the user changed them.
  if (request_.objectFile.empty() && s.objectFile == ws_.objectFile)
  {
    s.objectMass = request_.mass ? request_.mass : s.objectMass;
    s.objectUnitScale = request_.unitScale ? request_.unitScale : s.objectUnitScale;
  }
  else
  {
    s.objectMass = request_.mass;
    s.objectUnitScale = request_.unitScale;
  }
  s.objectFile = ws_.objectFile;
  s.objectPose.reset();
  if (ws_.object)
    s.objectPose = ws_.object->pose;
  const std::string f = file.toStdString();
  saveSceneFile(s, f); // atomic; throws, leaving the file as it was
  ws_.sceneFile = std::filesystem::absolute(f).lexically_normal().string();
  // What reload() loads now: the saved scene, as written.
  WorkspaceRequest r;
  r.sceneFile = ws_.sceneFile;
  r.packagePaths = request_.packagePaths;
  request_ = r;
  markSceneSaved();
}

} // namespace graspbox::ui
