#pragma once
// The 3-D view: a QVTKOpenGLNativeWidget showing a GraspScene that follows the Document.
#include <memory>

#include <QWidget>

class QVTKOpenGLNativeWidget;

namespace graspbox::ui {

class Document;
class GraspScene;
enum class CameraPreset;
enum class Layer;

class SceneView : public QWidget
{
  Q_OBJECT
public:
  SceneView(Document* doc, QWidget* parent = nullptr);
  ~SceneView() override;
  GraspScene& scene() { return *scene_; }
  void setCamera(CameraPreset preset);
  void setLayerVisible(Layer layer, bool visible);
  /// Renders the window's current frame into a PNG file.
  bool grab(const QString& file, QString* error);
  /// Re-renders now.
  void render();

private:
  void onWorkspaceChanged();
  void onPostureChanged();

  Document* doc_;
  std::unique_ptr<GraspScene> scene_;
  QVTKOpenGLNativeWidget* widget_ = nullptr;
};

}  // namespace graspbox::ui
