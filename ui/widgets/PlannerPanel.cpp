#include "widgets/PlannerPanel.h"

#include "scene/GraspScene.h"
#include "scene/WorkspaceScene.h"
#include "widgets/Document.h"
#include "widgets/EllipsoidPlot.h"
#include "widgets/SceneView.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QTableWidget>
#include <QThread>
#include <QTimer>
#include <QVBoxLayout>

#include <cmath>

namespace graspbox::ui
{

PlannerPanel::PlannerPanel(Document* doc, SceneView* view, QWidget* parent)
  : QWidget(parent)
  , doc_(doc)
  , view_(view)
{
  auto* layout = new QVBoxLayout(this);
  auto* form = new QFormLayout;
  seed_ = new QSpinBox(this);
  seed_->setObjectName("seed");
  seed_->setRange(0, 1000000000);
  seed_->setValue(1);
  samples_ = new QSpinBox(this);
  samples_->setObjectName("samples");
  samples_->setRange(1, 100000);
  samples_->setValue(SearchRequest{}.maxSamples); // the request's default, as the CLI's
  style_ = new QComboBox(this);
  style_->setObjectName("style");
  form->addRow("Seed", seed_);
  form->addRow("Palm samples", samples_);
  form->addRow("Style", style_);
  addSearchOptions(form);
  layout->addLayout(form);
  auto* buttons = new QHBoxLayout;
  planButton_ = new QPushButton("Plan", this);
  planButton_->setObjectName("planButton");
  cancelButton_ = new QPushButton("Cancel", this);
  cancelButton_->setObjectName("cancelButton");
  cancelButton_->setEnabled(false);
  buttons->addWidget(planButton_);
  buttons->addWidget(cancelButton_);
  layout->addLayout(buttons);
  progress_ = new QProgressBar(this);
  progress_->setRange(0, 1);
  progress_->setValue(0);
  progress_->setTextVisible(false);
  layout->addWidget(progress_);

  addResultTables(layout);
  addStepper(layout);

  connect(planButton_, &QPushButton::clicked, this, &PlannerPanel::plan);
  connect(cancelButton_, &QPushButton::clicked, this, &PlannerPanel::cancel);
  connect(grasps_, &QTableWidget::currentCellChanged, this,
    [this](int row, int, int, int) { showGrasp(row); });
  connect(wrench_, qOverload<int>(&QComboBox::currentIndexChanged), this,
    [this] { showGrasp(grasps_->currentRow()); });
  auto fillStyles = [this]
  {
    const int current = style_->currentData().toInt();
    style_->clear();
    style_->addItem("automatic (eq. 1)", 0);
    if (doc_->hasWorkspace() && doc_->workspace().hand)
      for (const GraspStyle& s : doc_->workspace().hand->styles)
        style_->addItem(QString("%1 %2").arg(s.id).arg(QString::fromStdString(s.name)), s.id);
    style_->setCurrentIndex(std::max(0, style_->findData(current)));
  };
  connect(doc_, &Document::workspaceChanged, this, fillStyles);
  connect(doc_, &Document::handChanged, this, fillStyles);
}

PlannerPanel::~PlannerPanel()
{
  if (worker_)
  {
    cancel();
    worker_->wait();
  }
}

// The style-selection and grasp tables and the wrench view's subspace.
void PlannerPanel::addResultTables(QVBoxLayout* layout)
{
  styles_ = new QTableWidget(0, 3, this);
  styles_->setObjectName("styleTable");
  styles_->setHorizontalHeaderLabels({ "Style", "Kept", "Reason" });
  styles_->horizontalHeader()->setStretchLastSection(true);
  styles_->verticalHeader()->hide();
  styles_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  layout->addWidget(new QLabel("Style selection (eq. 1)", this));
  layout->addWidget(styles_, 2);

  grasps_ = new QTableWidget(0, 4, this);
  grasps_->setObjectName("graspTable");
  grasps_->setHorizontalHeaderLabels({ "Epsilon", "n - f", "Face", "Sample" });
  grasps_->verticalHeader()->hide();
  grasps_->setSelectionBehavior(QAbstractItemView::SelectRows);
  grasps_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  layout->addWidget(new QLabel("Grasps (ranked by epsilon)", this));
  layout->addWidget(grasps_, 1);
  auto* wrenchRow = new QHBoxLayout;
  wrenchRow->addWidget(new QLabel("Wrench view (Fig. 10(d)):", this));
  wrench_ = new QComboBox(this);
  wrench_->setObjectName("wrenchSubspace");
  wrench_->addItem("force subspace", static_cast<int>(WrenchSubspace::Force));
  wrench_->addItem("torque subspace", static_cast<int>(WrenchSubspace::Torque));
  wrench_->setToolTip("Which three coordinates of the wrench space the view projects onto (View > "
                      "Layers > wrench shows it)");
  wrenchRow->addWidget(wrench_, 1);
  layout->addLayout(wrenchRow);
}

// The search stepper: its buttons, slider, playing speed, event label and n - f plot.
void PlannerPanel::addStepper(QVBoxLayout* layout)
{
  layout->addWidget(new QLabel("Search stepper", this));
  auto* step = new QHBoxLayout;
  auto* first = new QPushButton("|<", this);
  auto* prev = new QPushButton("<", this);
  auto* next = new QPushButton(">", this);
  auto* last = new QPushButton(">|", this);
  stepper_ = new QSlider(Qt::Horizontal, this);
  stepper_->setObjectName("stepper");
  stepper_->setRange(0, 0);
  step->addWidget(first);
  step->addWidget(prev);
  step->addWidget(next);
  step->addWidget(last);
  playButton_ = new QPushButton("Play", this);
  playButton_->setObjectName("stepperPlay");
  playButton_->setToolTip("Play the search's events from the current one (again: pause)");
  speed_ = new QDoubleSpinBox(this);
  speed_->setObjectName("stepperSpeed");
  speed_->setRange(0.5, 100.0);
  speed_->setValue(10.0);
  speed_->setSuffix(" events/s");
  speed_->setToolTip("Playing speed of the stepper");
  playTimer_ = new QTimer(this);
  auto* play = new QHBoxLayout;
  play->addWidget(playButton_);
  play->addWidget(speed_, 1);
  layout->addWidget(stepper_);
  layout->addLayout(step);
  layout->addLayout(play);
  eventLabel_ = new QLabel("no trace", this);
  eventLabel_->setObjectName("eventLabel");
  eventLabel_->setWordWrap(true);
  layout->addWidget(eventLabel_);
  plot_ = new EllipsoidPlot(this);
  plot_->setObjectName("ellipsoidPlot");
  plot_->setTrace({}, deltaF_);
  layout->addWidget(plot_, 1);
  summary_ = new QPlainTextEdit(this);
  summary_->setReadOnly(true);
  layout->addWidget(summary_, 2);


  connect(stepper_, &QSlider::valueChanged, this, &PlannerPanel::showEvent);
  // Dragging the slider over the events is a moving sequence of frames, like playing.
  connect(stepper_, &QSlider::sliderPressed, this,
    [this] { view_->setMoving(SceneView::Motion::Stepper, true); });
  connect(stepper_, &QSlider::sliderReleased, this,
    [this] { view_->setMoving(SceneView::Motion::Stepper, playing()); });
  connect(plot_, &EllipsoidPlot::eventClicked, this, [this](int e) { stepper_->setValue(e); });
  connect(first, &QPushButton::clicked, this, [this] { stepper_->setValue(stepper_->minimum()); });
  connect(prev, &QPushButton::clicked, this, [this] { stepper_->setValue(stepper_->value() - 1); });
  connect(next, &QPushButton::clicked, this, [this] { stepper_->setValue(stepper_->value() + 1); });
  connect(last, &QPushButton::clicked, this, [this] { stepper_->setValue(stepper_->maximum()); });
  connect(playButton_, &QPushButton::clicked, this, &PlannerPanel::togglePlay);
  connect(speed_, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
    [this](double v) { playTimer_->setInterval(static_cast<int>(std::lround(1000.0 / v))); });
  connect(playTimer_, &QTimer::timeout, this,
    [this]
    {
      if (stepper_->value() >= stepper_->maximum())
      {
        togglePlay(); // reached the last event: stop
        return;
      }
      stepper_->setValue(stepper_->value() + 1);
    });
}

void PlannerPanel::addSearchOptions(QFormLayout* form)
{
  palm_ = new QCheckBox("Palm contact in enveloping styles", this);
  palm_->setObjectName("palmContact");
  palm_->setChecked(true);
  palm_->setToolTip(
    "Take the palm as a contact in enveloping styles (227-229), as the paper describes; "
    "off: fingertips only, as in its numerical example");
  form->addRow(palm_);
  prefilter_ = new QCheckBox("Ellipsoid test gates (the paper's pipeline)", this);
  prefilter_->setObjectName("ellipsoidPrefilter");
  prefilter_->setChecked(false);
  prefilter_->setToolTip("Reject a sample whose ellipsoid test (eq. 3) fails before the exact final "
                         "test, as the paper does. Off: eq. 3 is computed and plotted but rejects "
                         "nothing (docs/search.md).");
  form->addRow(prefilter_);
}

void PlannerPanel::plan()
{
  if (playTimer_->isActive())
    togglePlay();
  if (worker_ || !doc_->hasWorkspace())
    return;
  PlanRequest request;
  request.search.seed = static_cast<std::uint64_t>(seed_->value());
  request.search.maxSamples = samples_->value();
  if (const int id = style_->currentData().toInt(); id > 0)
    request.search.style = id;
  request.search.palmContact = palm_->isChecked();
  request.search.prefilter = prefilter_->isChecked() ? SearchRequest::Prefilter::Ellipsoid
                                                     : SearchRequest::Prefilter::None;
  request.trace = true;
  deltaF_ = request.search.closure.delta_f;
  cancelFlag_ = std::make_shared<std::atomic<bool>>(false);
  auto flag = cancelFlag_;
  request.cancelled = [flag] { return flag->load(); };
  // The worker gets its own copy of the workspace, so edits in the window cannot race with it.
  auto ws = std::make_shared<Workspace>(doc_->workspace());
  planButton_->setEnabled(false);
  cancelButton_->setEnabled(true);
  progress_->setRange(0, 0); // busy
  worker_ = QThread::create(
    [this, ws, request]
    {
      std::shared_ptr<PlanResult> result;
      QString error;
      try
      {
        result = std::make_shared<PlanResult>(planGrasp(*ws, request));
      }
      catch (const std::exception& e)
      {
        error = e.what();
      }
      QMetaObject::invokeMethod(
        this, [this, result, error] { onFinished(result, error); }, Qt::QueuedConnection);
    });
  worker_->start();
}

void PlannerPanel::cancel()
{
  if (cancelFlag_)
    cancelFlag_->store(true);
}

void PlannerPanel::onFinished(std::shared_ptr<PlanResult> result, QString error)
{
  if (worker_)
  {
    worker_->wait();
    worker_->deleteLater();
    worker_ = nullptr;
  }
  planButton_->setEnabled(true);
  cancelButton_->setEnabled(false);
  progress_->setRange(0, 1);
  progress_->setValue(1);
  if (!result)
  {
    summary_->setPlainText("Planning failed: " + error);
    emit planFinished(false);
    return;
  }
  result_ = result;
  const Workspace& ws = doc_->workspace();
  const SearchResult& s = result_->search;
  styles_->setRowCount(0);
  for (const StyleVerdict& v : s.selection.verdicts)
  {
    const int r = styles_->rowCount();
    styles_->insertRow(r);
    styles_->setItem(r, 0, new QTableWidgetItem(QString::number(v.styleId)));
    styles_->setItem(r, 1, new QTableWidgetItem(v.kept ? "yes" : "no"));
    styles_->setItem(r, 2, new QTableWidgetItem(QString::fromStdString(v.reason)));
  }
  grasps_->setRowCount(0);
  for (const Grasp& g : s.grasps)
  {
    const int r = grasps_->rowCount();
    grasps_->insertRow(r);
    grasps_->setItem(r, 0, new QTableWidgetItem(QString::number(g.closure.epsilon, 'g', 4)));
    grasps_->setItem(
      r, 1, new QTableWidgetItem(QString::number(g.closure.ellipsoid.value, 'g', 4)));
    grasps_->setItem(r, 2, new QTableWidgetItem(QString("%1/%2").arg(g.face).arg(g.rotation)));
    grasps_->setItem(r, 3, new QTableWidgetItem(QString::number(g.sample)));
  }
  summary_->setPlainText(QString::fromStdString(planResultToText(ws, *result_)));
  showOcps(view_->scene(), ws, s.ocps);
  plot_->setTrace(result_->trace, deltaF_);
  stepper_->setRange(0, std::max(0, static_cast<int>(result_->trace.size()) - 1));
  if (!s.grasps.empty())
    grasps_->selectRow(0);
  else if (!result_->trace.empty())
    stepper_->setValue(stepper_->maximum());
  view_->render();
  emit planFinished(s.found());
}

const Grasp* PlannerPanel::selectedGrasp() const
{
  const int row = grasps_->currentRow();
  if (!result_ || row < 0 || row >= static_cast<int>(result_->search.grasps.size()))
    return nullptr;
  return &result_->search.grasps[row];
}

std::uint64_t PlannerPanel::seed() const
{
  return static_cast<std::uint64_t>(seed_->value());
}

void PlannerPanel::showGrasp(int index)
{
  if (!result_ || index < 0 || index >= static_cast<int>(result_->search.grasps.size()))
    return;
  const Grasp& g = result_->search.grasps[index];
  // The grasp's style becomes the selected one: the view draws its GRC on the palm.
  if (const HandDescription* hand = doc_->hand())
    for (int i = 0; i < static_cast<int>(hand->styles.size()); ++i)
      if (hand->styles[i].id == g.styleId)
        doc_->setSelectedStyle(i);
  doc_->setPosture(g.q);
  view_->scene().setContacts(sceneContacts(g.contacts));
  showWrenchView(view_->scene(), doc_->workspace(), result_->search, g, ClosureParameters{},
    static_cast<WrenchSubspace>(wrench_->currentData().toInt()));
  view_->render();
  emit graspSelected(index);
}

bool PlannerPanel::playing() const
{
  return playTimer_->isActive();
}

void PlannerPanel::togglePlay()
{
  if (playTimer_->isActive())
  {
    playTimer_->stop();
    view_->setMoving(SceneView::Motion::Stepper, false);
    playButton_->setText("Play");
    return;
  }
  if (!result_ || result_->trace.empty())
    return;
  if (stepper_->value() >= stepper_->maximum())
    stepper_->setValue(stepper_->minimum()); // at the end: play from the start
  playTimer_->start(static_cast<int>(std::lround(1000.0 / speed_->value())));
  view_->setMoving(SceneView::Motion::Stepper, true);
  playButton_->setText("Pause");
}

void PlannerPanel::showEvent(int index)
{
  if (!result_ || index < 0 || index >= static_cast<int>(result_->trace.size()))
    return;
  event_ = index;
  const SearchEvent& e = result_->trace[index];
  if (e.q.size() == doc_->workspace().robot->dof())
    doc_->setPosture(e.q);
  view_->scene().setContacts(sceneContacts(e.contacts));
  QString text = QString("%1 / %2  [%3] %4: %5")
                   .arg(index + 1)
                   .arg(result_->trace.size())
                   .arg(stageName(e.stage))
                   .arg(e.ok ? "ok" : "rejected")
                   .arg(QString::fromStdString(e.reason));
  if (e.sample >= 0)
    text += QString("\nsample %1, offset (%2, %3, %4) mm")
              .arg(e.sample)
              .arg(e.delta.x() * 1000, 0, 'f', 1)
              .arg(e.delta.y() * 1000, 0, 'f', 1)
              .arg(e.delta.z() * 1000, 0, 'f', 1);
  if (e.stage == SearchStage::Ellipsoid)
    text += QString("\nn - f = %1 (δ_f = %2)").arg(e.value, 0, 'g', 4).arg(deltaF_);
  eventLabel_->setText(text);
  plot_->setCurrentEvent(index);
  view_->renderStep(SceneView::Motion::Stepper);
}

} // namespace graspbox::ui
