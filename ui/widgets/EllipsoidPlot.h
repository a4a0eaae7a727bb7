#pragma once
// The search stepper's plot: the ellipsoid value n - f (eq. 3) of every traced ellipsoid test, in
// the order of the trace, with the margin δ_f drawn as a line (points below it were rejected), the
// event shown by the stepper marked. A click on a point asks to go to that event. QPainter only.
#include "search/SearchTrace.h"

#include <QWidget>

#include <vector>

namespace graspbox::ui
{

class EllipsoidPlot : public QWidget
{
  Q_OBJECT
public:
  explicit EllipsoidPlot(QWidget* parent = nullptr);

  /// Takes one point per SearchStage::Ellipsoid event of `trace` (its value n - f) and the margin
  /// δ_f; clears the mark.
  void setTrace(const SearchTrace& trace, double deltaF);
  /// Marks the point of trace event `event`; an event that is no ellipsoid test marks none.
  void setCurrentEvent(int event);

  int pointCount() const
  {
    return static_cast<int>(events_.size());
  }
  /// The trace index of point i, and its value n - f.
  int eventOf(int i) const
  {
    return events_.at(i);
  }
  double valueOf(int i) const
  {
    return values_.at(i);
  }
  double deltaF() const
  {
    return deltaF_;
  }
  /// The marked point, -1 when none.
  int currentPoint() const
  {
    return current_;
  }
  /// Where point i is drawn (widget coordinates), for clicks.
  QPoint pointPosition(int i) const;
  QSize sizeHint() const override
  {
    return { 240, 110 };
  }

signals:
  /// A point was clicked: go to this trace event.
  void eventClicked(int event);

protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;

private:
  /// The plot area inside the margins, and the value range shown (δ_f and 0 always inside).
  QRectF plotArea() const;
  double yOf(double value) const;
  double xOf(int i) const;

  std::vector<int> events_;
  std::vector<double> values_;
  double deltaF_ = 0.0;
  double lo_ = 0.0, hi_ = 1.0;
  int current_ = -1;
};

} // namespace graspbox::ui
