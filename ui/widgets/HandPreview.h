#pragma once
// The New Hand wizard's view of the robot being described (NewHandWizard's side widget): the
// robot at its neutral posture, framed; the links the wizard names (the palm, the selected
// finger) highlighted; a click on a link reports it (the wizard takes it as the palm link). Its
// own GraspScene in its own VTK window: the main window's workspace stays as it is until Finish.
#include "model/RobotModel.h"

#include <QImage>
#include <QPoint>
#include <QWidget>

#include <memory>
#include <vector>

class QVTKOpenGLWindow;

namespace graspbox::ui
{

class GraspScene;

class HandPreview : public QWidget
{
  Q_OBJECT
public:
  explicit HandPreview(QWidget* parent = nullptr);
  ~HandPreview() override;

  /// Shows `robot` at its neutral posture and frames it; nullptr clears the view.
  void setRobot(std::shared_ptr<const RobotModel> robot);
  /// Highlights these RobotModel links (none: an empty list), frames them (their origins, 10 cm
  /// around) and redraws.
  void setHighlightedLinks(const std::vector<int>& links);
  const std::vector<int>& highlightedLinks() const
  {
    return highlighted_;
  }
  /// Picks at a point of the view (widget pixels), as a click does; the link index or -1.
  int pickAt(const QPoint& pos);
  /// The view's current frame, drawn now (empty before the view is shown).
  QImage frameImage();

signals:
  /// A click hit link `link` of the robot (a RobotModel link index).
  void linkPicked(int link);

protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

private:
  void redraw();

  QVTKOpenGLWindow* window_ = nullptr;
  QWidget* container_ = nullptr;
  std::unique_ptr<GraspScene> scene_;
  std::shared_ptr<const RobotModel> robot_;
  std::vector<int> highlighted_;
  QPoint pressPos_;
  bool pressed_ = false;
};

} // namespace graspbox::ui
