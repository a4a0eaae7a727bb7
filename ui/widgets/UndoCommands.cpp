#include "widgets/UndoCommands.h"

#include "widgets/Document.h"

namespace graspbox::ui
{

PostureCommand::PostureCommand(
  Document* doc, Eigen::VectorXd before, Eigen::VectorXd after, int variable, const QString& text)
  : doc_(doc)
  , before_(std::move(before))
  , after_(std::move(after))
  , variable_(variable)
{
  setText(text);
}

void PostureCommand::undo()
{
  doc_->applyPosture(before_);
}

void PostureCommand::redo()
{
  doc_->applyPosture(after_);
}

bool PostureCommand::mergeWith(const QUndoCommand* other)
{
  const auto* o = dynamic_cast<const PostureCommand*>(other);
  if (!o || variable_ < 0 || o->variable_ != variable_ || o->before_.size() != after_.size() ||
    o->before_ != after_)
    return false;
  after_ = o->after_;
  return true;
}

StylesCommand::StylesCommand(Document* doc, std::vector<GraspStyle> before,
  std::vector<GraspStyle> after, const QString& text, const QString& mergeKey)
  : doc_(doc)
  , before_(std::move(before))
  , after_(std::move(after))
  , mergeKey_(mergeKey)
{
  setText(text);
}

void StylesCommand::undo()
{
  doc_->applyStyles(before_);
}

void StylesCommand::redo()
{
  doc_->applyStyles(after_);
}

bool StylesCommand::mergeWith(const QUndoCommand* other)
{
  const auto* o = dynamic_cast<const StylesCommand*>(other);
  if (!o || mergeKey_.isEmpty() || o->mergeKey_ != mergeKey_ || o->before_ != after_)
    return false;
  after_ = o->after_;
  return true;
}

ObjectCommand::ObjectCommand(Document* doc, ObjectState before, ObjectState after,
  const QString& text, const QString& mergeKey)
  : doc_(doc)
  , before_(std::move(before))
  , after_(std::move(after))
  , mergeKey_(mergeKey)
  , identity_(doc->objectIdentity())
{
  setText(text);
}

void ObjectCommand::undo()
{
  if (doc_->objectIdentity() == identity_)
    doc_->applyObject(before_);
}

void ObjectCommand::redo()
{
  if (doc_->objectIdentity() == identity_)
    doc_->applyObject(after_);
}

bool ObjectCommand::mergeWith(const QUndoCommand* other)
{
  const auto* o = dynamic_cast<const ObjectCommand*>(other);
  if (!o || mergeKey_.isEmpty() || o->mergeKey_ != mergeKey_ || o->identity_ != identity_)
    return false;
  after_ = o->after_;
  return true;
}

} // namespace graspbox::ui
