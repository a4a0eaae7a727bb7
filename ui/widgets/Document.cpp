#include "widgets/Document.h"

#include "io/ObjectLoader.h"

namespace graspbox::ui {

Document::Document(QObject* parent) : QObject(parent) {}

void Document::load(const WorkspaceRequest& request)
{
  Workspace ws = loadWorkspace(request);  // throws before anything changes
  ws_ = std::move(ws);
  q_ = ws_.initialPosture;
  emit workspaceChanged();
  emit postureChanged();
}

void Document::loadObject(const QString& file)
{
  ObjectModel object = graspbox::loadObject(file.toStdString());
  ws_.object = std::move(object);
  ws_.objectFile = file.toStdString();
  emit workspaceChanged();
}

void Document::setPosture(const Eigen::VectorXd& q)
{
  if (!ws_.robot || q.size() != ws_.robot->dof())
    return;
  Eigen::VectorXd c = ws_.robot->clamp(q);
  ws_.robot->applyMimic(c);
  q_ = c;
  emit postureChanged();
}

}  // namespace graspbox::ui
