#pragma once
// The undoable edits of the Document: a posture change (joint moves), a replacement of the grasp
// styles, and an edit of the object (its pose, mass or units). Each keeps the state before and after; consecutive commands of the same kind and key
// merge (QUndoCommand::mergeWith) when the second starts where the first ended.
#include "hand/GraspStyle.h"
#include "widgets/Document.h"

#include <Eigen/Core>
#include <QString>
#include <QUndoCommand>

#include <vector>

namespace graspbox::ui
{


/// Moves the robot from posture `before` to `after`; merges with the next move of the same joint
/// variable. A negative variable (a move of several joints, e.g. a palm-target drag) never merges.
class PostureCommand : public QUndoCommand
{
public:
  /// `variable` is the joint variable moved (the merge key); `text` names it in the history.
  PostureCommand(Document* doc, Eigen::VectorXd before, Eigen::VectorXd after, int variable,
    const QString& text);
  void undo() override;
  void redo() override;
  int id() const override
  {
    return 1;
  }
  /// Takes over `other`'s end posture when it moves the same variable on from this one's end.
  bool mergeWith(const QUndoCommand* other) override;
  int variable() const
  {
    return variable_;
  }

private:
  Document* doc_;
  Eigen::VectorXd before_, after_;
  int variable_;
};

/// Replaces the hand's styles `before` by `after` (both already checked by core); merges with the
/// next command of the same non-empty key.
class StylesCommand : public QUndoCommand
{
public:
  StylesCommand(Document* doc, std::vector<GraspStyle> before, std::vector<GraspStyle> after,
    const QString& text, const QString& mergeKey);
  void undo() override;
  void redo() override;
  int id() const override
  {
    return mergeKey_.isEmpty() ? -1 : 2;
  }
  /// Takes over `other`'s end state when its key is the same and it starts from this one's end.
  bool mergeWith(const QUndoCommand* other) override;

private:
  Document* doc_;
  std::vector<GraspStyle> before_, after_;
  QString mergeKey_;
};

/// Changes the object from `before` to `after` (pose, mass, units; Document::objectState); merges
/// with the next command of the same non-empty key. Inert (undo and redo do nothing) once another
/// object has replaced the one it was made on (Document::objectIdentity).
class ObjectCommand : public QUndoCommand
{
public:
  ObjectCommand(Document* doc, ObjectState before, ObjectState after, const QString& text,
    const QString& mergeKey);
  void undo() override;
  void redo() override;
  int id() const override
  {
    return mergeKey_.isEmpty() ? -1 : 3;
  }
  /// Takes over `other`'s end state when its key is the same.
  bool mergeWith(const QUndoCommand* other) override;

private:
  Document* doc_;
  ObjectState before_, after_;
  QString mergeKey_;
  std::uint64_t identity_;
};

} // namespace graspbox::ui
