#include "widgets/StyleTools.h"

#include "hand/HandStarter.h"
#include "planner/StyleTrial.h"
#include "scene/GraspScene.h"
#include "scene/WorkspaceScene.h"
#include "util/Format.h"
#include "widgets/Document.h"
#include "widgets/ErrorLabel.h"
#include "widgets/SceneView.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

namespace graspbox::ui
{

namespace
{
QString mm(const Eigen::Vector3d& v)
{
  return QString("(%1, %2, %3) mm")
    .arg(v.x() * 1000, 0, 'f', 1)
    .arg(v.y() * 1000, 0, 'f', 1)
    .arg(v.z() * 1000, 0, 'f', 1);
}

QString yesNo(bool b)
{
  return b ? "yes" : "no";
}
} // namespace

StyleTools::StyleTools(Document* doc, SceneView* view, QWidget* parent)
  : QWidget(parent)
  , doc_(doc)
  , view_(view)
{
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  auto* buttons = new QHBoxLayout;
  suggest_ = new QPushButton("Suggest GRC from posture", this);
  suggest_->setObjectName("suggestGrcButton");
  suggest_->setToolTip("The box the palm's inner face and the style's contact links enclose in "
                       "its reference posture (core's rule), shown in grey before it is applied");
  try_ = new QPushButton("Try on a box", this);
  try_->setObjectName("tryOnBoxButton");
  try_->setToolTip("Closes the style's fingers on a box of the GRC's size where the GRC is, and "
                   "runs the final test on the contacts (the box weighs m_max)");
  buttons->addWidget(suggest_);
  buttons->addWidget(try_);
  layout->addLayout(buttons);
  pendingRow_ = new QWidget(this);
  auto* row = new QHBoxLayout(pendingRow_);
  row->setContentsMargins(0, 0, 0, 0);
  pendingText_ = new QLabel(pendingRow_);
  pendingText_->setObjectName("suggestionText");
  pendingText_->setWordWrap(true);
  auto* apply = new QPushButton("Apply", pendingRow_);
  apply->setObjectName("applySuggestion");
  auto* discard = new QPushButton("Discard", pendingRow_);
  discard->setObjectName("discardSuggestion");
  row->addWidget(pendingText_, 1);
  row->addWidget(apply);
  row->addWidget(discard);
  pendingRow_->hide();
  layout->addWidget(pendingRow_);
  report_ = new QLabel(this);
  report_->setObjectName("trialReport");
  report_->setWordWrap(true);
  report_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(report_);
  error_ = makeErrorLabel(this, "styleToolsError");
  layout->addWidget(error_);
  connect(suggest_, &QPushButton::clicked, this, [this] { suggest(); });
  connect(try_, &QPushButton::clicked, this, [this] { tryOnBox(); });
  connect(apply, &QPushButton::clicked, this, [this] { applySuggestion(); });
  connect(discard, &QPushButton::clicked, this, &StyleTools::discardSuggestion);
  connect(doc_, &Document::selectedStyleChanged, this, &StyleTools::onSelectionChanged);
  connect(doc_, &Document::workspaceChanged, this, &StyleTools::onSelectionChanged);
  onSelectionChanged();
}

QString StyleTools::trialReport() const
{
  return report_->text();
}

void StyleTools::onSelectionChanged()
{
  discardSuggestion();
  report_->clear();
  error_->hide();
  const bool usable = doc_->hand() && doc_->selectedStyle() >= 0;
  suggest_->setEnabled(usable);
  try_->setEnabled(usable);
}

bool StyleTools::suggest()
{
  const HandDescription* hand = doc_->hand();
  const int sel = doc_->selectedStyle();
  if (!hand || sel < 0)
    return false;
  try
  {
    const RobotModel& robot = *doc_->workspace().robot;
    pending_ = suggestGrc(robot, *hand, hand->styles[sel], detectPalmNormal(robot, *hand));
  }
  catch (const std::exception& e)
  {
    showError(QString("No GRC suggested: %1").arg(e.what()));
    return false;
  }
  pendingStyle_ = sel;
  const GraspRectangularConvex& g = *pending_;
  const GraspRectangularConvex& now = hand->styles[sel].grc;
  pendingText_->setText(QString("Suggested: p_r %1, e_r %2 (now %3, %4)")
                          .arg(mm(g.position), mm(g.edges), mm(now.position), mm(now.edges)));
  pendingRow_->show();
  error_->hide();
  view_->setGhostGrc(pending_);
  return true;
}

bool StyleTools::applySuggestion()
{
  const HandDescription* hand = doc_->hand();
  if (!pending_ || !hand || pendingStyle_ != doc_->selectedStyle())
    return false;
  std::vector<GraspStyle> styles = hand->styles;
  styles[pendingStyle_].grc = *pending_;
  const int id = styles[pendingStyle_].id;
  try
  {
    doc_->editStyles(std::move(styles), QString("Suggest GRC (style %1)").arg(id));
  }
  catch (const std::exception& e)
  {
    showError(QString("GRC not applied: %1").arg(e.what()));
    return false;
  }
  discardSuggestion();
  return true;
}

void StyleTools::discardSuggestion()
{
  pending_.reset();
  pendingStyle_ = -1;
  pendingRow_->hide();
  if (view_->ghostGrc())
    view_->setGhostGrc(std::nullopt);
}

bool StyleTools::tryOnBox()
{
  const HandDescription* hand = doc_->hand();
  const int sel = doc_->selectedStyle();
  if (!hand || sel < 0)
    return false;
  StyleTrial t;
  try
  {
    t = tryStyleOnBox(doc_->workspace().robot, *hand, hand->styles[sel].id, doc_->posture());
  }
  catch (const std::exception& e)
  {
    showError(QString("Not tried: %1").arg(e.what()));
    return false;
  }
  QStringList lines;
  lines << QString("Style %1 on a box of %2, %3 kg:")
             .arg(t.styleId)
             .arg(mm(t.boxEdges))
             .arg(t.mass, 0, 'g', 3);
  for (const StyleTrial::Finger& f : t.fingers)
    lines << (f.touched ? QString("%1 touches with %2").arg(QString::fromStdString(f.finger),
                            QString::fromStdString(f.link))
                        : QString("%1: no contact (%2)").arg(QString::fromStdString(f.finger),
                            QString::fromStdString(f.reason)));
  lines << QString("force closure: %1, epsilon %2, holds the box: %3")
             .arg(yesNo(t.closure.forceClosure))
             .arg(QString::fromStdString(formatNumber(t.closure.epsilon, 4)))
             .arg(yesNo(t.closure.holds));
  report_->setText(lines.join("\n"));
  error_->hide();
  // The closed fingers (shown, not an edit) and their contacts.
  doc_->setPosture(t.q);
  view_->scene().setContacts(sceneContacts(t.contacts));
  view_->requestRender();
  return true;
}

void StyleTools::showError(const QString& text)
{
  error_->setText(text);
  error_->show();
}

} // namespace graspbox::ui
