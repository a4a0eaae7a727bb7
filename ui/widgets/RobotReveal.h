#pragma once
// A robot's actors shown over several frames: the first frame that draws an actor sends its
// triangles to the graphics card, and an arm with a hand at once (the iiwa7 and the Allegro, 29
// actors, 102k triangles) made one frame of 14 ms in the New Hand wizard's preview and 37 ms in
// the main view on software OpenGL. start() hides all but a first batch of about
// kTrianglesPerFrame triangles (GraspScene::setRobotActorsShown), draws, and shows the next batch
// in each following turn of the event loop, so the window's thread is free between frames.
#include <QObject>

#include <cstddef>
#include <functional>
#include <vector>

namespace graspbox::ui
{

class GraspScene;

class RobotReveal : public QObject
{
  Q_OBJECT
public:
  static constexpr std::size_t kTrianglesPerFrame = 20000;

  /// `draw` renders the scene's view (called once per batch).
  RobotReveal(GraspScene& scene, std::function<void()> draw, QObject* parent = nullptr);

  /// Starts showing the scene's current robot (after GraspScene::setRobot): its actors hidden, the
  /// first batch drawn in the event loop's next turn; a reveal under way is dropped. finished()
  /// follows the last batch.
  void start();
  /// Batches are still to be shown.
  bool running() const
  {
    return running_;
  }
  /// Shows every actor now (before a picture or a pick of the view); finished() if running.
  void finishNow();

signals:
  void finished();

private:
  void show(std::size_t batch, int generation);

  GraspScene& scene_;
  std::function<void()> draw_;
  std::vector<int> ends_; ///< the robot's actors shown after each batch
  int generation_ = 0;
  bool running_ = false;
};

} // namespace graspbox::ui
