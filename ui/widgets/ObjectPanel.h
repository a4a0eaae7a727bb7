#pragma once
// The object dock: the object's pose (position in m, roll-pitch-yaw in degrees), mass and mesh
// units as fields, its stable rests on the support (core's) with "Place on support", and the
// switches of the view's transform widget (shown; kept resting on the support while dragged). Every
// change is one of the Document's undoable object edits; the fields follow the Document.
#include <QWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QPushButton;
class QVBoxLayout;

namespace graspbox::ui
{

class Document;
class SceneView;

class ObjectPanel : public QWidget
{
  Q_OBJECT
public:
  ObjectPanel(Document* doc, SceneView* view, QWidget* parent = nullptr);

  /// The rest chooser: item 0 is "nearest", item i + 1 is core's rest i.
  QComboBox* restBox() const
  {
    return rests_;
  }
  /// Puts the object on its support in the chosen rest (one undoable edit); the reason in the
  /// panel and false when core cannot.
  bool placeOnSupport();

signals:
  /// A message for the status bar and the log.
  void message(const QString& text);

private:
  void buildPoseFields(QFormLayout* form);
  void buildRestRow(QVBoxLayout* layout);
  /// The fields from the Document's object (without recording edits).
  void refresh();
  /// The rest list from core's rests of the object.
  void refreshRests();
  /// A pose field changed: the object moves to the fields' pose (merging with the same field's
  /// next change).
  void onPoseField(int field);
  void onUnits(int index);
  void showError(const QString& text);

  Document* doc_;
  SceneView* view_;
  QLabel* name_ = nullptr;
  QDoubleSpinBox* pose_[6] = {}; ///< x, y, z (m), roll, pitch, yaw (deg)
  QDoubleSpinBox* mass_ = nullptr;
  QComboBox* units_ = nullptr;
  QComboBox* rests_ = nullptr;
  QPushButton* place_ = nullptr;
  QCheckBox* widget_ = nullptr;
  QCheckBox* keep_ = nullptr;
  QLabel* error_ = nullptr;
  bool updating_ = false;
};

} // namespace graspbox::ui
