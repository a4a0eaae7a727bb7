#include "widgets/EllipsoidPlot.h"

#include "widgets/PaletteQt.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace graspbox::ui
{

namespace
{
constexpr int kLeft = 52, kRight = 8, kTop = 18, kBottom = 8;
constexpr double kPickRadius = 8.0; ///< px: a click this close to a point selects it
} // namespace

EllipsoidPlot::EllipsoidPlot(QWidget* parent)
  : QWidget(parent)
{
  setMinimumHeight(90);
  setToolTip("Ellipsoid value n - f per traced test (eq. 3); the dashed line is δ_f. Click a point "
             "to go to it.");
}

void EllipsoidPlot::setTrace(const SearchTrace& trace, double deltaF)
{
  events_.clear();
  values_.clear();
  for (int i = 0; i < static_cast<int>(trace.size()); ++i)
    if (trace[i].stage == SearchStage::Ellipsoid)
    {
      events_.push_back(i);
      values_.push_back(trace[i].value);
    }
  deltaF_ = deltaF;
  lo_ = std::min(0.0, deltaF);
  hi_ = std::max(0.0, deltaF);
  for (double v : values_)
    if (std::isfinite(v))
    {
      lo_ = std::min(lo_, v);
      hi_ = std::max(hi_, v);
    }
  const double pad = 0.05 * std::max(hi_ - lo_, 1e-6);
  lo_ -= pad;
  hi_ += pad;
  current_ = -1;
  update();
}

void EllipsoidPlot::setCurrentEvent(int event)
{
  const auto it = std::lower_bound(events_.begin(), events_.end(), event);
  const int c = it != events_.end() && *it == event ? static_cast<int>(it - events_.begin()) : -1;
  if (c == current_)
    return;
  current_ = c;
  update();
}

QRectF EllipsoidPlot::plotArea() const
{
  return QRectF(
    kLeft, kTop, std::max(1, width() - kLeft - kRight), std::max(1, height() - kTop - kBottom));
}

double EllipsoidPlot::yOf(double value) const
{
  const QRectF a = plotArea();
  const double v = std::isfinite(value) ? value : lo_;
  return a.bottom() - (v - lo_) / (hi_ - lo_) * a.height();
}

double EllipsoidPlot::xOf(int i) const
{
  const QRectF a = plotArea();
  const int n = pointCount();
  return n <= 1 ? a.center().x() : a.left() + a.width() * i / (n - 1);
}

QPoint EllipsoidPlot::pointPosition(int i) const
{
  return QPointF(xOf(i), yOf(values_.at(i))).toPoint();
}

void EllipsoidPlot::paintEvent(QPaintEvent*)
{
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), palette().base());
  const QRectF a = plotArea();
  p.setPen(palette().color(QPalette::Mid));
  p.drawRect(a);
  p.setPen(palette().color(QPalette::Text));
  p.drawText(QRectF(4, 0, width() - 4, kTop), Qt::AlignLeft | Qt::AlignVCenter,
    QString("n - f per sample (%1 ellipsoid tests)").arg(pointCount()));
  QFont small = p.font();
  small.setPointSizeF(small.pointSizeF() * 0.85);
  p.setFont(small);
  const QString hiText = QString::number(hi_, 'g', 3), loText = QString::number(lo_, 'g', 3);
  p.drawText(QRectF(0, a.top(), kLeft - 4, 14), Qt::AlignRight | Qt::AlignTop, hiText);
  p.drawText(QRectF(0, a.bottom() - 14, kLeft - 4, 14), Qt::AlignRight | Qt::AlignBottom, loText);
  // δ_f: tests below the line were rejected.
  QPen dashed(palette::qcolor(palette::kPlotFail), 1.0, Qt::DashLine);
  p.setPen(dashed);
  const double yd = yOf(deltaF_);
  p.drawLine(QPointF(a.left(), yd), QPointF(a.right(), yd));
  // The label above the line, or below it when the line is near the top.
  const bool above = yd - 14 >= a.top();
  p.drawText(QRectF(a.left() + 2, above ? yd - 14 : yd, 80, 14),
    Qt::AlignLeft | (above ? Qt::AlignBottom : Qt::AlignTop),
    QString("δ_f = %1").arg(deltaF_, 0, 'g', 3));
  if (events_.empty())
  {
    p.setPen(palette().color(QPalette::Mid));
    p.drawText(a, Qt::AlignCenter, "no ellipsoid tests traced");
    return;
  }
  if (pointCount() > 1)
  {
    QPainterPath line;
    line.moveTo(xOf(0), yOf(values_[0]));
    for (int i = 1; i < pointCount(); ++i)
      line.lineTo(xOf(i), yOf(values_[i]));
    p.setPen(QPen(palette::qcolor(palette::kPlotLine), 1.0));
    p.drawPath(line);
  }
  for (int i = 0; i < pointCount(); ++i)
  {
    const bool pass = values_[i] >= deltaF_;
    p.setPen(Qt::NoPen);
    p.setBrush(palette::qcolor(pass ? palette::kPlotPass : palette::kPlotFail));
    p.drawEllipse(QPointF(xOf(i), yOf(values_[i])), 3.0, 3.0);
  }
  if (current_ >= 0)
  {
    p.setBrush(Qt::NoBrush);
    p.setPen(QPen(palette::qcolor(palette::kPlotCurrent), 2.0));
    p.drawEllipse(QPointF(xOf(current_), yOf(values_[current_])), 6.5, 6.5);
    p.drawLine(QPointF(xOf(current_), a.top()), QPointF(xOf(current_), a.bottom()));
  }
}

void EllipsoidPlot::mousePressEvent(QMouseEvent* event)
{
  int best = -1;
  double bestD = kPickRadius;
  for (int i = 0; i < pointCount(); ++i)
  {
    const double d = std::hypot(event->pos().x() - xOf(i), event->pos().y() - yOf(values_[i]));
    if (d <= bestD)
    {
      bestD = d;
      best = i;
    }
  }
  // Without a point under the mouse, the nearest one in x (points may sit on top of each other).
  if (best < 0 && pointCount() > 0 && plotArea().contains(event->pos()))
  {
    double bx = 1e300;
    for (int i = 0; i < pointCount(); ++i)
      if (std::abs(event->pos().x() - xOf(i)) < bx)
      {
        bx = std::abs(event->pos().x() - xOf(i));
        best = i;
      }
  }
  if (best >= 0)
    emit eventClicked(events_[best]);
}

} // namespace graspbox::ui
