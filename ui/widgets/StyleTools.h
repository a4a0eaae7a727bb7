#pragma once
// Checking the selected grasp style against its own hand, under the style editor: "Suggest GRC
// from posture" (core's suggestGrc on the reference posture: shown as a grey ghost box first,
// applied as one undoable edit or discarded) and "Try on a box" (core's tryStyleOnBox: the fingers
// closed on a box of the GRC's size; which fingers touched and the final test's verdicts, the
// contacts and the closed fingers shown in the view). The window only calls core for both.
#include "hand/GraspStyle.h"

#include <QWidget>

#include <optional>

class QLabel;
class QPushButton;

namespace graspbox::ui
{

class Document;
class SceneView;

class StyleTools : public QWidget
{
  Q_OBJECT
public:
  StyleTools(Document* doc, SceneView* view, QWidget* parent = nullptr);

  /// The GRC suggested for the selected style and not applied or discarded yet.
  const std::optional<GraspRectangularConvex>& pendingSuggestion() const
  {
    return pending_;
  }
  /// The last trial's report ("" when none since the selection changed).
  QString trialReport() const;

public slots:
  /// Core's GRC for the selected style's reference posture, shown as a ghost; false (the reason
  /// shown) when core cannot suggest one.
  bool suggest();
  /// Replaces the selected style's GRC by the suggestion as one undoable edit.
  bool applySuggestion();
  void discardSuggestion();
  /// Closes the selected style's fingers on its test box and reports; false when core refused.
  bool tryOnBox();

private:
  void onSelectionChanged();
  void showError(const QString& text);

  Document* doc_;
  SceneView* view_;
  QPushButton* suggest_ = nullptr;
  QPushButton* try_ = nullptr;
  QWidget* pendingRow_ = nullptr;
  QLabel* pendingText_ = nullptr;
  QLabel* report_ = nullptr;
  QLabel* error_ = nullptr;
  std::optional<GraspRectangularConvex> pending_;
  int pendingStyle_ = -1; ///< the style index the suggestion is for
};

} // namespace graspbox::ui
