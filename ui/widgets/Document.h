#pragma once
// The GUI's document: owns core's Workspace and the current posture, and tells views when they
// change. Views subscribe to its signals; they never own models.
#include <memory>

#include <QObject>
#include <QString>

#include <Eigen/Core>

#include "planner/Workspace.h"

namespace graspbox::ui {

class Document : public QObject
{
  Q_OBJECT
public:
  explicit Document(QObject* parent = nullptr);

  const Workspace& workspace() const { return ws_; }
  bool hasWorkspace() const { return static_cast<bool>(ws_.robot); }
  const Eigen::VectorXd& posture() const { return q_; }

  /// Loads what the request names. On failure throws (graspbox::Error) and keeps the current
  /// workspace untouched.
  void load(const WorkspaceRequest& request);
  /// Replaces only the object. Throws on failure, keeping the current one.
  void loadObject(const QString& file);
  /// Sets the posture (clamped to the limits, mimic joints derived).
  void setPosture(const Eigen::VectorXd& q);

signals:
  void workspaceChanged();
  void postureChanged();

private:
  Workspace ws_;
  Eigen::VectorXd q_;
};

}  // namespace graspbox::ui
