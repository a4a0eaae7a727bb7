#include "widgets/Document.h"

#include "io/HandFile.h"
#include "io/ObjectLoader.h"
#include "util/Error.h"
#include "widgets/UndoCommands.h"

#include <QUndoStack>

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
  undo_->clear();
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
  const bool m = ws_.hand && ws_.hand->styles != savedStyles_;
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
  saveHandFile(*ws_.hand, f); // atomic; throws, leaving the file as it was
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

} // namespace graspbox::ui
