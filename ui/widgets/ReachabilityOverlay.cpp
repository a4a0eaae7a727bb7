#include "widgets/ReachabilityOverlay.h"

#include "scene/GraspScene.h"
#include "scene/WorkspaceScene.h"
#include "widgets/Document.h"
#include "widgets/SceneView.h"

#include <QThread>

namespace graspbox::ui
{

namespace
{
constexpr PalmOutcome kOutcomes[] = { PalmOutcome::Ok, PalmOutcome::Containment,
  PalmOutcome::ArmIk, PalmOutcome::Collision, PalmOutcome::TouchingFace };

const char* outcomeLabel(PalmOutcome o)
{
  switch (o)
  {
    case PalmOutcome::Ok:
      return "ok";
    case PalmOutcome::TouchingFace:
      return "face touches another OCP";
    case PalmOutcome::Containment:
      return "GRC cannot contain the OCP";
    case PalmOutcome::ArmIk:
      return "arm IK failed";
    case PalmOutcome::Collision:
      return "collision";
  }
  return "?";
}
} // namespace

ReachabilityOverlay::ReachabilityOverlay(Document* doc, SceneView* view, QObject* parent)
  : QObject(parent)
  , doc_(doc)
  , view_(view)
{
  connect(doc_, &Document::workspaceChanged, this, &ReachabilityOverlay::invalidate);
  connect(doc_, &Document::handChanged, this, &ReachabilityOverlay::invalidate);
  connect(doc_, &Document::selectedStyleChanged, this, &ReachabilityOverlay::invalidate);
  connect(doc_, &Document::objectChanged, this, &ReachabilityOverlay::invalidate);
}

ReachabilityOverlay::~ReachabilityOverlay()
{
  if (worker_)
  {
    worker_->wait();
    delete worker_;
  }
}

void ReachabilityOverlay::setEnabled(bool enabled)
{
  if (enabled == enabled_)
    return;
  enabled_ = enabled;
  if (enabled_)
    invalidate();
  else
  {
    map_.reset();
    show();
  }
}

void ReachabilityOverlay::invalidate()
{
  if (!enabled_)
    return;
  if (worker_)
  {
    dirty_ = true;
    return;
  }
  start();
}

void ReachabilityOverlay::start()
{
  dirty_ = false;
  const int sel = doc_->selectedStyle();
  if (!doc_->hand() || sel < 0 || !doc_->workspace().object)
  {
    map_.reset();
    show();
    emit updated(!doc_->workspace().object ? "Reachability: no object." : "Reachability: select a grasp style.");
    return;
  }
  const int styleId = doc_->hand()->styles[sel].id;
  // The worker plans on its own copy: edits in the window cannot race with it.
  auto ws = std::make_shared<Workspace>(doc_->workspace());
  worker_ = QThread::create(
    [this, ws, styleId]
    {
      std::shared_ptr<ReachabilityMap> map;
      QString error;
      try
      {
        map = std::make_shared<ReachabilityMap>(reachability(*ws, styleId, ws->initialPosture));
      }
      catch (const std::exception& e)
      {
        error = e.what();
      }
      QMetaObject::invokeMethod(
        this, [this, map, error] { onFinished(map, error); }, Qt::QueuedConnection);
    });
  worker_->start();
}

void ReachabilityOverlay::onFinished(std::shared_ptr<ReachabilityMap> map, const QString& error)
{
  worker_->wait();
  worker_->deleteLater();
  worker_ = nullptr;
  if (!enabled_)
    return;
  if (dirty_)
  {
    start(); // something changed meanwhile: this map is stale
    return;
  }
  map_ = std::move(map);
  show();
  if (!map_)
  {
    emit updated("Reachability: " + error.toHtmlEscaped());
    return;
  }
  QStringList parts;
  for (PalmOutcome o : kOutcomes)
  {
    const Eigen::Vector3d c = palmOutcomeColor(o) * 255.0;
    parts << QString("<span style=\"color: rgb(%1, %2, %3)\">&#9632;</span> %4: %5")
               .arg(static_cast<int>(c.x()))
               .arg(static_cast<int>(c.y()))
               .arg(static_cast<int>(c.z()))
               .arg(outcomeLabel(o))
               .arg(map_->counts[static_cast<int>(o)]);
  }
  emit updated(QString("Style %1, %2 nominal palm poses:<br>%3")
                 .arg(map_->styleId)
                 .arg(map_->candidates.size())
                 .arg(parts.join("<br>")));
}

void ReachabilityOverlay::show()
{
  showReachability(view_->scene(), map_ ? *map_ : ReachabilityMap{});
  view_->requestRender();
}

} // namespace graspbox::ui
