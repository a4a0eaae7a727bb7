#include "widgets/SceneView.h"

#include <QVBoxLayout>
#include <QVTKOpenGLNativeWidget.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>

#include "scene/GraspScene.h"
#include "scene/WindowCapture.h"
#include "scene/WorkspaceScene.h"
#include "widgets/Document.h"

namespace graspbox::ui {

SceneView::SceneView(Document* doc, QWidget* parent)
  : QWidget(parent), doc_(doc), scene_(std::make_unique<GraspScene>())
{
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  widget_ = new QVTKOpenGLNativeWidget(this);
  auto window = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  widget_->setRenderWindow(window);
  scene_->attachTo(window);
  layout->addWidget(widget_);
  connect(doc_, &Document::workspaceChanged, this, &SceneView::onWorkspaceChanged);
  connect(doc_, &Document::postureChanged, this, &SceneView::onPostureChanged);
}

SceneView::~SceneView() = default;

void SceneView::onWorkspaceChanged()
{
  showWorkspace(*scene_, doc_->workspace());
  try
  {
    showOcps(*scene_, doc_->workspace(), workspaceOcps(doc_->workspace()));
  }
  catch (const std::exception&)
  {
    scene_->setOcps({});  // an object that cannot be split: no OCPs to show
  }
  scene_->setGrcs({});
  scene_->setContacts({});
  scene_->setCamera(CameraPreset::Iso);
  render();
}

void SceneView::onPostureChanged()
{
  showPosture(*scene_, doc_->workspace(), doc_->posture());
  render();
}

void SceneView::setCamera(CameraPreset preset)
{
  scene_->setCamera(preset);
  render();
}

void SceneView::setLayerVisible(Layer layer, bool visible)
{
  scene_->setLayerVisible(layer, visible);
  render();
}

void SceneView::render()
{
  if (widget_->renderWindow())
    widget_->renderWindow()->Render();
  widget_->update();
}

bool SceneView::grab(const QString& file, QString* error)
{
  render();
  if (!writeWindowPng(widget_->renderWindow(), file.toLocal8Bit().constData()))
  {
    if (error)
      *error = "cannot write " + file;
    return false;
  }
  return true;
}

}  // namespace graspbox::ui
