#pragma once
// The reachability view: for the selected grasp style and the object, core's reachability map
// (planner/Reachability.h: every OCP face x 4 rotations with the search's verdict) drawn in the
// 3-D view as small palm frames coloured by outcome, the reason on pick. Computed by core on a
// worker thread, again whenever the style, its GRC, the object or its pose change; a change while
// one computes starts the next when it ends, and only the newest map is shown.
#include "planner/Reachability.h"

#include <Eigen/Core>
#include <QObject>
#include <QString>

#include <cstdint>
#include <memory>

class QThread;

namespace graspbox::ui
{

class Document;
class SceneView;

class ReachabilityOverlay : public QObject
{
  Q_OBJECT
public:
  ReachabilityOverlay(Document* doc, SceneView* view, QObject* parent = nullptr);
  /// Waits for a computation still running.
  ~ReachabilityOverlay() override;

  bool enabled() const
  {
    return enabled_;
  }
  /// The map shown, nullptr when none (off, no style selected, no object, or core refused).
  const ReachabilityMap* map() const
  {
    return map_.get();
  }
  /// A computation is running or waiting to run.
  bool busy() const
  {
    return worker_ != nullptr || dirty_;
  }

public slots:
  /// Shows (computing it) or hides the view.
  void setEnabled(bool enabled);

signals:
  /// A map was shown or cleared: the legend with each outcome's count (rich text), or why none.
  void updated(const QString& summary);

private:
  /// Something the map depends on changed: compute again (now, or after the running one).
  void invalidate();
  void start();
  void onFinished(std::shared_ptr<ReachabilityMap> map, const QString& error);
  void show();

  Document* doc_;
  SceneView* view_;
  bool enabled_ = false;
  QThread* worker_ = nullptr;
  bool dirty_ = false; ///< changed while the worker ran
  std::shared_ptr<ReachabilityMap> map_;
};

} // namespace graspbox::ui
