#include "widgets/NewHandWizard.h"

#include "geometry/Rpy.h"
#include "hand/HandStarter.h"
#include "io/UrdfLoader.h"
#include "model/Kinematics.h"
#include "model/RobotComposition.h"
#include "scene/PolyDataCache.h"
#include "widgets/ErrorLabel.h"
#include "widgets/HandPreview.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QTableWidget>
#include <QThread>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <utility>

namespace graspbox::ui
{

namespace
{
const char* const kKinds[4] = { "power", "pinch", "tripod", "lateral" };
const char* const kKindLabels[4] = { "power (229: every finger and the palm)",
  "pinch (213: thumb and index, soft fingers)", "tripod (221: thumb, index and middle)",
  "lateral (214: the thumb against the side of the index)" };
constexpr int kKindCount = 4;

/// A line edit with a "..." button that picks a URDF.
QWidget* fileRow(QWidget* parent, QLineEdit*& edit, const char* name)
{
  auto* row = new QWidget(parent);
  auto* h = new QHBoxLayout(row);
  h->setContentsMargins(0, 0, 0, 0);
  edit = new QLineEdit(row);
  edit->setObjectName(name);
  auto* browse = new QPushButton("...", row);
  h->addWidget(edit, 1);
  h->addWidget(browse);
  QLineEdit* e = edit;
  QObject::connect(browse, &QPushButton::clicked, row,
    [row, e]
    {
      const QString f = QFileDialog::getOpenFileName(
        row, "Choose a URDF", e->text(), "URDF (*.urdf);;All files (*)");
      if (!f.isEmpty())
      {
        e->setText(f);
        emit e->editingFinished();
      }
    });
  return row;
}

/// Six spin boxes (x, y, z in m; roll, pitch, yaw in degrees) in a row.
QWidget* poseRow(QWidget* parent, QDoubleSpinBox* boxes[6], const QString& name)
{
  auto* row = new QWidget(parent);
  auto* g = new QGridLayout(row);
  g->setContentsMargins(0, 0, 0, 0);
  for (int i = 0; i < 6; ++i)
  {
    auto* b = boxes[i] = new QDoubleSpinBox(row);
    b->setObjectName(QString("%1_%2").arg(name).arg(i));
    b->setDecimals(i < 3 ? 4 : 2);
    b->setRange(i < 3 ? -10.0 : -180.0, i < 3 ? 10.0 : 180.0);
    b->setSuffix(i < 3 ? " m" : " deg");
    g->addWidget(b, i / 3, i % 3);
  }
  return row;
}

Eigen::Isometry3d poseOf(QDoubleSpinBox* const boxes[6])
{
  Eigen::Vector3d xyz, rpy;
  for (int i = 0; i < 3; ++i)
  {
    xyz[i] = boxes[i]->value();
    rpy[i] = boxes[i + 3]->value() * M_PI / 180.0;
  }
  return poseFromXyzRpy(xyz, rpy);
}

void setPose(QDoubleSpinBox* boxes[6], const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpyDeg)
{
  for (int i = 0; i < 3; ++i)
  {
    boxes[i]->setValue(xyz[i]);
    boxes[i + 3]->setValue(rpyDeg[i]);
  }
}

QStringList names(const std::vector<std::string>& v)
{
  QStringList out;
  for (const std::string& s : v)
    out << QString::fromStdString(s);
  return out;
}
} // namespace

NewHandWizard::NewHandWizard(QWidget* parent)
  : QWizard(parent)
{
  setWindowTitle("New Hand");
  setObjectName("newHandWizard");
  setOption(QWizard::NoBackButtonOnStartPage);
  resize(1100, 620); // the preview, the fingers table's five columns and core's reasons in full
  setPage(RobotPage, buildRobotPage());
  setPage(PalmPage, buildPalmPage());
  setPage(FingersPage, buildFingersPage());
  preview_ = new HandPreview(this);
  setSideWidget(preview_);
  connect(this, &QWizard::currentIdChanged, this,
    [this](int id)
    {
      if (id != RobotPage)
        preview_->hideMountWidget(); // the mount is set on the robot page only
      if (id == PalmPage)
        fillPalmPage();
      else if (id == FingersPage)
        fillFingersPage();
    });
  connect(links_, &QListWidget::currentRowChanged, this, [this] { highlightPalm(); });
  connect(
    fingers_, &QTableWidget::currentCellChanged, this, [this](int row) { highlightFinger(row); });
  connect(preview_, &HandPreview::linkPicked, this, &NewHandWizard::takePickedLink);
  connect(preview_, &HandPreview::robotDrawn, this,
    [this]
    {
      if (finishing_)
        QTimer::singleShot(0, this, &NewHandWizard::finishComposition);
    });
}

void NewHandWizard::highlightPalm()
{
  const int link = robot_ && links_->currentItem()
    ? robot_->linkIndex(links_->currentItem()->text().toStdString())
    : -1;
  preview_->setHighlightedLinks(link >= 0 ? std::vector<int>{ link } : std::vector<int>{});
}

void NewHandWizard::highlightFinger(int row)
{
  // The links the finger's joints move (its phalanges) and its contact links, as core found them.
  std::vector<int> links;
  if (robot_ && row >= 0 && row < static_cast<int>(hand_.fingers.size()))
  {
    const FingerDescription& f = hand_.fingers[row];
    for (int j : f.jointIndices)
      links.push_back(robot_->joint(j).childLink);
    for (const std::string& name : f.contactLinks)
      if (const int l = robot_->linkIndex(name);
          l >= 0 && std::find(links.begin(), links.end(), l) == links.end())
        links.push_back(l);
  }
  preview_->setHighlightedLinks(links);
}

void NewHandWizard::takePickedLink(int link)
{
  if (currentId() != PalmPage || !robot_ || link < 0 ||
    link >= static_cast<int>(robot_->links().size()))
    return;
  setPalmLink(QString::fromStdString(robot_->link(link).name));
}

NewHandWizard::~NewHandWizard()
{
  if (composer_)
  {
    composer_->wait(); // its queued result goes nowhere once this is gone
    delete composer_;
  }
}

QWizardPage* NewHandWizard::buildRobotPage()
{
  auto* page = new QWizardPage(this);
  page->setTitle("The robot");
  page->setSubTitle("One URDF of the arm with its hand, or an arm URDF and a hand URDF mounted on "
                    "one of the arm's links.");
  auto* form = new QFormLayout(page);
  single_ = new QRadioButton("One URDF", page);
  composed_ = new QRadioButton("An arm and a hand", page);
  single_->setObjectName("singleUrdf");
  composed_->setObjectName("composedUrdf");
  composed_->setChecked(true);
  form->addRow(single_, fileRow(page, robotFile_, "robotUrdf"));
  form->addRow(composed_);
  form->addRow("Arm URDF", fileRow(page, armFile_, "armUrdf"));
  form->addRow("Hand URDF", fileRow(page, handFile_, "handUrdf"));
  mountLink_ = new QComboBox(page);
  mountLink_->setObjectName("mountLink");
  mountLink_->setToolTip("The arm link the hand's root link is mounted on");
  form->addRow("Mounted on", mountLink_);
  form->addRow("Mount (parent frame)", poseRow(page, mount_, "mount"));
  auto* show = new QPushButton("Show in the view", page);
  show->setObjectName("previewRobot");
  show->setToolTip("Compose the robot and show it; drag the box around the hand to set the mount");
  connect(show, &QPushButton::clicked, this, [this] { previewComposition(); });
  form->addRow(QString(), show);
  form->addRow("Arm base (world)", poseRow(page, base_, "base"));
  robotError_ = makeErrorLabel(page, "robotError");
  form->addRow(robotError_);
  robotBusy_ = new QLabel("Core is composing the robot...", page);
  robotBusy_->setObjectName("robotBusy");
  robotBusy_->hide();
  form->addRow(robotBusy_);
  connect(armFile_, &QLineEdit::editingFinished, this, &NewHandWizard::fillArmLinks);
  return page;
}

QWizardPage* NewHandWizard::buildPalmPage()
{
  auto* page = new QWizardPage(this);
  page->setTitle("The palm");
  page->setSubTitle("The palm link (its frame is the GRCs' frame) and the grasp styles to start "
                    "with; core finds the fingers below the palm.");
  auto* layout = new QVBoxLayout(page);
  links_ = new QListWidget(page);
  links_->setObjectName("palmLinks");
  layout->addWidget(links_, 1);
  for (int i = 0; i < kKindCount; ++i)
  {
    kinds_[i] = new QCheckBox(kKindLabels[i], page);
    kinds_[i]->setObjectName(QString("kind_%1").arg(kKinds[i]));
    kinds_[i]->setChecked(std::string(kKinds[i]) != "lateral"); // as hand init's default
    layout->addWidget(kinds_[i]);
  }
  palmError_ = makeErrorLabel(page, "palmError");
  layout->addWidget(palmError_);
  return page;
}

QWizardPage* NewHandWizard::buildFingersPage()
{
  auto* page = new QWizardPage(this);
  page->setTitle("What core found");
  page->setSubTitle("The arm joints, the fingers with their contact links, closing joints and "
                    "signs. Edit what is wrong; Finish opens the hand, unsaved.");
  auto* layout = new QVBoxLayout(page);
  armInfo_ = new QLabel(page);
  armInfo_->setObjectName("armInfo");
  armInfo_->setWordWrap(true);
  layout->addWidget(armInfo_);
  fingers_ = new QTableWidget(0, 5, page);
  fingers_->setObjectName("fingerTable");
  fingers_->setHorizontalHeaderLabels(
    { "Finger", "Joints", "Contact links", "Closing joint", "Sign" });
  fingers_->horizontalHeader()->setStretchLastSection(true);
  layout->addWidget(fingers_, 1);
  notes_ = new QPlainTextEdit(page);
  notes_->setObjectName("starterNotes");
  notes_->setReadOnly(true);
  notes_->setMaximumHeight(110);
  layout->addWidget(notes_);
  fingersError_ = makeErrorLabel(page, "fingersError");
  layout->addWidget(fingersError_);
  return page;
}

void NewHandWizard::fillArmLinks()
{
  const QString keep = mountLink_->currentText();
  mountLink_->clear();
  robotError_->hide();
  if (armFile_->text().isEmpty())
    return;
  try
  {
    const RobotModel arm = loadUrdf(armFile_->text().toStdString());
    for (const Link& l : arm.links())
      mountLink_->addItem(QString::fromStdString(l.name));
    // The link farthest down the chain is the usual flange: the last one listed.
    const int k = mountLink_->findText(keep);
    mountLink_->setCurrentIndex(k >= 0 ? k : mountLink_->count() - 1);
  }
  catch (const std::exception& e)
  {
    showError(robotError_, e.what());
  }
}

void NewHandWizard::setSingleUrdf(const QString& urdf)
{
  single_->setChecked(true);
  robotFile_->setText(urdf);
}

void NewHandWizard::setComposed(const QString& arm, const QString& hand, const QString& mountLink,
  const Eigen::Vector3d& mountXyz, const Eigen::Vector3d& mountRpyDeg,
  const Eigen::Vector3d& baseXyz, const Eigen::Vector3d& baseRpyDeg)
{
  composed_->setChecked(true);
  armFile_->setText(arm);
  handFile_->setText(hand);
  fillArmLinks();
  const int k = mountLink_->findText(mountLink);
  if (k >= 0)
    mountLink_->setCurrentIndex(k);
  else
  {
    mountLink_->addItem(mountLink); // core will say it is not an arm link
    mountLink_->setCurrentIndex(mountLink_->count() - 1);
  }
  setPose(mount_, mountXyz, mountRpyDeg);
  setPose(base_, baseXyz, baseRpyDeg);
}

bool NewHandWizard::setPalmLink(const QString& link)
{
  const auto items = links_->findItems(link, Qt::MatchExactly);
  if (items.isEmpty())
    return false;
  links_->setCurrentItem(items.front());
  return true;
}

void NewHandWizard::setStyleKinds(const QStringList& kinds)
{
  for (int i = 0; i < kKindCount; ++i)
    kinds_[i]->setChecked(kinds.contains(kKinds[i]));
}

QString NewHandWizard::errorText() const
{
  for (QLabel* l : { robotError_, palmError_, fingersError_ })
    if (!l->isHidden() && !l->text().isEmpty() && currentPage() && currentPage()->isAncestorOf(l))
      return l->text();
  return {};
}

bool NewHandWizard::validateCurrentPage()
{
  switch (currentId())
  {
    case RobotPage:
      if (composedFromFields())
        return true;
      // Core composes on a worker thread; Next goes on when it is done (takeComposition).
      startComposition(AfterComposing::Next);
      return false;
    case PalmPage:
      return startHand();
    case FingersPage:
      return applyTable();
    default:
      return true;
  }
}

void NewHandWizard::showError(QLabel* label, const QString& text)
{
  label->setText(text);
  label->setVisible(!text.isEmpty());
}

bool NewHandWizard::previewComposition()
{
  return startComposition(AfterComposing::Show);
}

void NewHandWizard::showMountWidget()
{
  const int mount = robot_ && !request_.armFile.empty() ? robot_->jointIndex(kMountJointName) : -1;
  if (mount >= 0)
    preview_->showMountWidget(robot_->joint(mount).childLink,
      [this](const Eigen::Isometry3d& rootPose, bool) { takeMountDrag(rootPose); });
}

Eigen::Isometry3d NewHandWizard::mountTransform() const
{
  return poseOf(mount_);
}

void NewHandWizard::takeMountDrag(const Eigen::Isometry3d& rootPose)
{
  const int mount = robot_ ? robot_->jointIndex(kMountJointName) : -1;
  if (mount < 0)
    return;
  // The fixed mount joint puts the hand's root at parent pose x mount transform.
  const Eigen::Isometry3d parent =
    forwardKinematics(*robot_, robot_->neutral())[robot_->joint(mount).parentLink];
  const Eigen::Isometry3d t = parent.inverse() * rootPose;
  setPose(mount_, t.translation(), rpyFromRotation(t.linear()) * (180.0 / M_PI));
}

std::optional<WorkspaceRequest> NewHandWizard::requestFromFields()
{
  WorkspaceRequest r;
  if (single_->isChecked())
    r.robotFile = robotFile_->text().toStdString();
  else
  {
    r.armFile = armFile_->text().toStdString();
    r.robotFile = handFile_->text().toStdString();
    r.mount.link = mountLink_->currentText().toStdString();
    r.mount.transform = poseOf(mount_);
    r.basePose = poseOf(base_);
    if (r.armFile.empty())
    {
      showError(robotError_, "Choose the arm's URDF (or One URDF).");
      return std::nullopt;
    }
  }
  if (r.robotFile.empty())
  {
    showError(
      robotError_, single_->isChecked() ? "Choose the robot's URDF." : "Choose the hand's URDF.");
    return std::nullopt;
  }
  return r;
}

namespace
{
/// The same robot composition (files, mount, base): what the wizard composed is still current.
bool sameComposition(const WorkspaceRequest& a, const WorkspaceRequest& b)
{
  const auto samePose =
    [](const std::optional<Eigen::Isometry3d>& x, const std::optional<Eigen::Isometry3d>& y)
  { return x.has_value() == y.has_value() && (!x || x->matrix() == y->matrix()); };
  return a.robotFile == b.robotFile && a.armFile == b.armFile && a.mount.link == b.mount.link &&
    a.mount.transform.matrix() == b.mount.transform.matrix() && samePose(a.basePose, b.basePose);
}
} // namespace

bool NewHandWizard::composedFromFields()
{
  if (!robot_ || composer_)
    return false;
  const std::optional<WorkspaceRequest> r = requestFromFields();
  return r && sameComposition(*r, request_);
}

bool NewHandWizard::startComposition(AfterComposing then)
{
  std::optional<WorkspaceRequest> r = requestFromFields();
  if (!r)
    return false;
  then_ = std::max(then_, then);
  if (composer_)
  {
    fieldsChanged_ = fieldsChanged_ || !sameComposition(*r, composing_);
    return true;
  }
  if (robot_ && sameComposition(*r, request_))
  {
    takeComposition(robot_, {}, request_); // composed already: only what comes after
    return true;
  }
  r->noEnvironment = true;
  r->buildModels = false; // only the composed robot is taken
  composing_ = *r;
  showError(robotError_, {});
  robotBusy_->show();
  // Core composes and places the robot; its meshes become VTK data there too, so the window's
  // thread only makes the preview's actors.
  composer_ = QThread::create(
    [this, request = *r]
    {
      std::shared_ptr<const RobotModel> robot;
      QString error;
      try
      {
        robot = loadWorkspace(request).robot;
        preparePolyData(*robot);
      }
      catch (const std::exception& e)
      {
        error = e.what();
      }
      QMetaObject::invokeMethod(
        this, [this, robot, error, request] { takeComposition(robot, error, request); },
        Qt::QueuedConnection);
    });
  composer_->start();
  return true;
}

void NewHandWizard::takeComposition(
  std::shared_ptr<const RobotModel> robot, const QString& error, const WorkspaceRequest& request)
{
  if (composer_)
  {
    composer_->wait();
    composer_->deleteLater();
    composer_ = nullptr;
  }
  const AfterComposing then = std::exchange(then_, AfterComposing::Nothing);
  if (std::exchange(fieldsChanged_, false))
  {
    startComposition(then); // the fields changed meanwhile: this robot is stale
    return;
  }
  robotBusy_->hide();
  if (!error.isEmpty())
  {
    showError(robotError_, error);
    return;
  }
  showError(robotError_, {});
  // What comes after runs once the preview has drawn the robot (HandPreview::robotDrawn), in a
  // turn of the event loop of its own: each of these turns draws a frame.
  finishing_ = true;
  afterComposing_ = then;
  if (robot != robot_)
  {
    robot_ = std::move(robot);
    request_ = request;
    request_.noEnvironment = false;
    preview_->setRobot(robot_);
  }
  else
    QTimer::singleShot(0, this, &NewHandWizard::finishComposition);
}

void NewHandWizard::finishComposition()
{
  if (!finishing_)
    return;
  finishing_ = false;
  if (afterComposing_ == AfterComposing::Show)
    showMountWidget();
  if (afterComposing_ == AfterComposing::Next && currentId() == RobotPage)
    next();
}

void NewHandWizard::fillPalmPage()
{
  const QString keep = links_->currentItem() ? links_->currentItem()->text() : QString();
  links_->clear();
  showError(palmError_, {});
  if (!robot_)
    return;
  for (const Link& l : robot_->links())
    links_->addItem(QString::fromStdString(l.name));
  // A hand URDF's root is usually its palm: the link core mounted on the arm (read from the
  // composed robot, not by loading the hand's URDF again).
  QString guess = keep;
  const int mount = robot_->jointIndex(kMountJointName);
  if (guess.isEmpty() && mount >= 0)
    guess = QString::fromStdString(robot_->link(robot_->joint(mount).childLink).name);
  if (!guess.isEmpty())
    setPalmLink(guess);
}

bool NewHandWizard::startHand()
{
  if (!robot_ || !links_->currentItem())
  {
    showError(palmError_, "Choose the palm link.");
    return false;
  }
  HandStarterRequest req;
  req.palmLink = links_->currentItem()->text().toStdString();
  req.styles.clear();
  for (int i = 0; i < kKindCount; ++i)
    if (kinds_[i]->isChecked())
      req.styles.push_back(kKinds[i]);
  try
  {
    const HandStarter st = graspbox::startHand(*robot_, req);
    hand_ = st.hand;
    palmNormal_ = st.palmNormal;
    QStringList notes;
    for (const std::string& n : st.notes)
      notes << QString::fromStdString(n);
    notes_->setPlainText(notes.join("\n"));
  }
  catch (const std::exception& e)
  {
    showError(palmError_, e.what());
    return false;
  }
  showError(palmError_, {});
  return true;
}

namespace
{
/// The sign the fingers table shows for finger `r`: the one its styles close it with (the last
/// style's where they differ), +1 when no style uses it.
double tableSign(const HandDescription& hand, int r)
{
  double s = 1.0;
  for (const GraspStyle& st : hand.styles)
    for (const StyleFinger& sf : st.fingers)
      if (sf.finger == hand.fingers[r].name)
        s = sf.closingSign;
  return s;
}
} // namespace

void NewHandWizard::fillFingersPage()
{
  showError(fingersError_, {});
  armInfo_->setText(hand_.floating ? QString("No arm joints above the palm: a free-floating hand.")
                                   : QString("Arm: %1 joints from %2 (%3); wrist %4.")
                                       .arg(hand_.arm.joints.size())
                                       .arg(QString::fromStdString(hand_.arm.baseLink))
                                       .arg(names(hand_.arm.joints).join(", "))
                                       .arg(names(hand_.arm.wristJoints).join(", ")));
  fingers_->setRowCount(static_cast<int>(hand_.fingers.size()));
  for (int r = 0; r < static_cast<int>(hand_.fingers.size()); ++r)
  {
    const FingerDescription& f = hand_.fingers[r];
    fingers_->setItem(r, 0, new QTableWidgetItem(QString::fromStdString(f.name)));
    auto* joints = new QTableWidgetItem(names(f.joints).join(", "));
    joints->setFlags(joints->flags() & ~Qt::ItemIsEditable);
    fingers_->setItem(r, 1, joints);
    fingers_->setItem(r, 2, new QTableWidgetItem(names(f.contactLinks).join(", ")));
    auto* closing = new QComboBox(fingers_);
    closing->addItems(names(f.joints));
    closing->setCurrentText(QString::fromStdString(f.closingJoint));
    fingers_->setCellWidget(r, 3, closing);
    auto* sign = new QComboBox(fingers_);
    sign->addItems({ "+1", "-1" });
    sign->setCurrentIndex(tableSign(hand_, r) < 0 ? 1 : 0);
    fingers_->setCellWidget(r, 4, sign);
  }
  fingers_->resizeColumnsToContents();
}

bool NewHandWizard::applyTable()
{
  HandDescription h = hand_;
  for (int r = 0; r < fingers_->rowCount() && r < static_cast<int>(h.fingers.size()); ++r)
  {
    FingerDescription& f = h.fingers[r];
    const std::string old = f.name;
    f.name = fingers_->item(r, 0)->text().trimmed().toStdString();
    const std::vector<std::string> oldLinks = f.contactLinks;
    f.contactLinks.clear();
    for (const QString& l : fingers_->item(r, 2)->text().split(',', Qt::SkipEmptyParts))
      f.contactLinks.push_back(l.trimmed().toStdString());
    f.closingJoint =
      qobject_cast<QComboBox*>(fingers_->cellWidget(r, 3))->currentText().toStdString();
    const double sign =
      qobject_cast<QComboBox*>(fingers_->cellWidget(r, 4))->currentIndex() == 1 ? -1.0 : 1.0;
    // A closing joint or sign the user changed applies to every style; one left as core found it
    // keeps each style's own (a style may close a finger by another joint than the hand's).
    const bool edited =
      f.closingJoint != hand_.fingers[r].closingJoint || sign != tableSign(hand_, r);
    for (GraspStyle& st : h.styles)
      for (StyleFinger& sf : st.fingers)
        if (sf.finger == old)
        {
          sf.finger = f.name;
          if (sf.contactLinks == oldLinks)
            sf.contactLinks = f.contactLinks;
          if (edited)
          {
            sf.closingJoint = f.closingJoint;
            sf.closingSign = sign;
          }
        }
  }
  try
  {
    resolveHandDescription(h, h.floating ? floatingRobot(*robot_) : *robot_);
  }
  catch (const std::exception& e)
  {
    showError(fingersError_, e.what());
    return false;
  }
  hand_ = std::move(h);
  showError(fingersError_, {});
  return true;
}

} // namespace graspbox::ui
