#pragma once
// The GUI's document: owns core's Workspace, the current posture and the undo stack of the user's
// edits (joint moves, grasp style edits, moves of the object and its mass and units), and tells
// views when they change. Views subscribe to its
// signals; they never own models. Edits of the hand description are validated by core
// (resolveHandDescription) before they reach the stack.
#include "planner/Workspace.h"

#include <Eigen/Core>
#include <QObject>
#include <QString>

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

class QUndoStack;

namespace graspbox::ui
{

class PostureCommand;
class StylesCommand;
class ObjectCommand;

/// What an object edit changes (ObjectCommand keeps one before and one after).
struct ObjectState
{
  std::optional<ObjectModel> object;
  std::optional<ObjectPlacement> placement;
  std::optional<double> mass, unitScale; ///< the overrides of the file's (WorkspaceRequest)
};

class Document : public QObject
{
  Q_OBJECT
public:
  /// An empty document (no workspace) with an empty undo stack.
  explicit Document(QObject* parent = nullptr);

  const Workspace& workspace() const
  {
    return ws_;
  }
  bool hasWorkspace() const
  {
    return static_cast<bool>(ws_.robot);
  }
  /// The hand description, nullptr when the robot has none.
  const HandDescription* hand() const
  {
    return ws_.hand.get();
  }
  const Eigen::VectorXd& posture() const
  {
    return q_;
  }
  /// The stack of the user's edits; cleared when another workspace is loaded.
  QUndoStack* undoStack() const
  {
    return undo_;
  }

  /// Loads what the request names. On failure throws (graspbox::Error) and keeps the current
  /// workspace untouched. Clears the undo stack on success.
  void load(const WorkspaceRequest& request);
  /// Loads the last request again (with the object replaced by loadObject, if any), e.g. after a
  /// file changed on disk; the posture is kept when the robot has the same joints. Throws like
  /// load().
  void reload();
  /// Makes a new hand the current workspace (core's withNewHand: the robot `robot` names, with the
  /// current environment and object), unsaved: no hand file, isModified() true until it is saved;
  /// the undo stack cleared, the first style selected. Throws with core's one-line reason,
  /// changing nothing.
  /// `loaded`: the robot already loaded for `robot` (core's withNewHand then skips the URDFs).
  void adoptNewHand(const WorkspaceRequest& robot, HandDescription hand,
    std::shared_ptr<const RobotModel> loaded = nullptr);
  /// The same with the workspace core's withNewHand made (on a worker thread, from a copy of
  /// workspace()): only the window's part.
  void adoptNewHandWorkspace(const WorkspaceRequest& robot, Workspace ws);
  /// Replaces only the object; `mass` (kg) and `unitScale` (mesh units -> m) override the file's
  /// (WorkspaceRequest mass, unitScale) and are kept for reload(). An object without a pose is put
  /// at rest on the scene's support, as loadWorkspace puts it (core's withObject). Throws on
  /// failure, keeping the current one.
  void loadObject(
    const QString& file, std::optional<double> mass = {}, std::optional<double> unitScale = {});
  /// The mass and unit scale the object was loaded with (none: the files').
  std::optional<double> objectMass() const
  {
    return request_.mass;
  }
  std::optional<double> objectUnitScale() const
  {
    return request_.unitScale;
  }

  /// Shows posture q (clamped to the limits, mimic joints derived) without recording an edit: for
  /// views of planner results (grasps, stepper events).
  void setPosture(const Eigen::VectorXd& q);
  /// The user moves joint variable v to `value` (rad or m): clamped, mimic joints derived, pushed
  /// on the undo stack; consecutive moves of the same joint merge into one command.
  void moveJoint(int variable, double value);
  /// Records the move from posture `before` to the current one (e.g. the end of a drag of the palm
  /// target, shown with setPosture while it went on) as one undoable edit named `text`; it never
  /// merges with another. No-op when the posture is `before`.
  void commitPosture(const Eigen::VectorXd& before, const QString& text);

  /// The style the editors work on (index into hand()->styles), -1 when none.
  int selectedStyle() const
  {
    return selected_;
  }
  /// Selects a style (-1: none); out-of-range indices select none. Not an edit.
  void setSelectedStyle(int index);
  /// Replaces the hand's styles with `styles` as one undoable edit named `text`. Consecutive edits
  /// with the same non-empty `mergeKey` (e.g. one field's spin box, one drag of the GRC widget)
  /// merge into one command. Throws InvalidArgument with core's reason (resolveHandDescription)
  /// when the styles are invalid; nothing changes then. No-op when the styles are unchanged.
  void editStyles(
    std::vector<GraspStyle> styles, const QString& text, const QString& mergeKey = {});
  /// Sets the reference posture of style `index` to the current posture's hand joints, as one
  /// undoable edit. Throws InvalidArgument when there is no such style or core rejects it.
  void applyPostureToStyle(int index);

  /// The current posture's hand joints by name (every non-mimic finger joint): what a reference
  /// posture taken from the posture editor holds. Empty without a hand.
  std::map<std::string, double> handPosture() const;

  // ---- the object: moves, mass and units as undoable edits; the scene they are saved in

  /// The object as it is now (what an object edit starts from).
  ObjectState objectState() const;
  /// Which loaded object the object edits apply to (see objectIdentity_).
  std::uint64_t objectIdentity() const
  {
    return objectIdentity_;
  }
  /// Shows the object at world `pose` without recording an edit (during a drag; commitObject
  /// records it at the end). No-op without an object.
  void setObjectPose(const Eigen::Isometry3d& pose);
  /// Records the change from `before` to the object as it is now (the end of a drag) as one
  /// undoable edit named `text`. No-op when nothing changed.
  void commitObject(const ObjectState& before, const QString& text);
  /// Moves the object to `pose` as one undoable edit; consecutive moves with the same non-empty
  /// `mergeKey` (one pose field's spin box) merge.
  void moveObject(const Eigen::Isometry3d& pose, const QString& text, const QString& mergeKey = {});
  /// Sets the object's mass (kg) as one undoable edit (merging like moveObject). Throws
  /// InvalidArgument unless mass is finite and > 0.
  void setObjectMass(double mass, const QString& mergeKey = {});
  /// Loads the object again with mesh units `unitScale` (m per unit; nullopt: the file's) and puts
  /// it at rest on the support as core places a pose-less object, as one undoable edit. Throws
  /// (core's LoadError) and changes nothing when core cannot load or place it.
  void setObjectUnitScale(std::optional<double> unitScale);
  /// The support under the object and its stable rests (core's objectSupport), computed once per
  /// object mesh; nullptr when there is none (no object, no support surface, no stable rest), with
  /// core's reason in *reason.
  const ObjectPlacement* objectSupport(QString* reason = nullptr) const;
  /// `pose` brought to rest on the support in rest `rest` (-1: the nearest), its yaw and its centre
  /// of mass's x-y kept (core's settleOnSupport); `pose` itself when there is no support.
  Eigen::Isometry3d settledPose(const Eigen::Isometry3d& pose, int rest = -1) const;
  /// Puts the object at rest on its support (settledPose of its pose) as one undoable edit.
  /// Throws InvalidArgument with core's reason when there is no support or no such rest.
  void placeObjectOnSupport(int rest = -1);

  /// The scene file the workspace was loaded from or last saved to ("" when none).
  QString sceneFile() const
  {
    return QString::fromStdString(ws_.sceneFile);
  }
  /// True when the object's pose, mass or units differ from those last loaded or saved (undoing
  /// back to them makes it unmodified again). Loading another object is not an edit.
  bool isSceneModified() const
  {
    return sceneModified_;
  }
  /// Writes the scene (core's atomic saveSceneFile): the robot (composition and base), hand file,
  /// environment, the object with its pose, mass and units, the scene's initial posture and
  /// support; then makes it the document's scene file, unmodified. Throws graspbox::Error on
  /// failure, changing nothing.
  void saveScene(const QString& file);

  /// The hand file the description was loaded from or last saved to ("" when none).
  QString handFile() const
  {
    return QString::fromStdString(ws_.handFile);
  }
  /// True when the styles differ from those last loaded or saved (undoing back to them makes the
  /// document unmodified again). Joint moves alone do not modify it: the posture is not saved.
  bool isModified() const;
  /// Writes the hand description to `file` (core's atomic saveHandFile) and makes it the
  /// document's hand file; then unmodified. Throws graspbox::Error on failure, changing nothing.
  void saveHand(const QString& file);

signals:
  void workspaceChanged();
  void postureChanged();
  /// The hand description (its styles) changed: an edit, an undo or a redo.
  void handChanged();
  void selectedStyleChanged(int index);
  void modifiedChanged(bool modified);
  /// The object was moved, or its mass or units changed (an edit, an undo, a redo, a drag);
  /// `reshaped`: its mesh changed too (new units), so its OCPs and rests did.
  void objectChanged(bool reshaped);
  void sceneModifiedChanged(bool modified);

private:
  friend class PostureCommand;
  friend class StylesCommand;
  friend class ObjectCommand;
  void applyPosture(const Eigen::VectorXd& q);
  void applyObject(const ObjectState& state);
  /// Marks the object as it is now as the saved one (after a load or a save).
  void markSceneSaved();
  void updateSceneModified();
  void applyStyles(const std::vector<GraspStyle>& styles);
  /// The styles resolved against the robot (core's checks); throws InvalidArgument.
  std::vector<GraspStyle> resolvedStyles(std::vector<GraspStyle> styles) const;
  void updateModified();

  Workspace ws_;
  WorkspaceRequest request_;
  Eigen::VectorXd q_;
  QUndoStack* undo_;
  std::vector<GraspStyle> savedStyles_;
  bool modified_ = false;
  int selected_ = -1;
  std::optional<Eigen::Isometry3d> savedObjectPose_;
  std::optional<double> savedMass_, savedUnitScale_;
  bool sceneModified_ = false;
  /// Changes when another object replaces the current one (a load, Open Object, New Hand): an
  /// object edit made before does nothing when undone or redone after that (ObjectCommand).
  std::uint64_t objectIdentity_ = 1;
  /// Counts the object meshes the document has shown (a load, new units, their undo).
  std::uint64_t meshGeneration_ = 1;
  mutable std::optional<ObjectPlacement> support_; ///< objectSupport's, for supportGeneration_
  mutable QString supportError_;
  mutable std::uint64_t supportGeneration_ = 0; ///< the mesh support_ belongs to
};

} // namespace graspbox::ui
