#include "search/SearchTracer.h"

namespace graspbox
{

SearchTracer::Event& SearchTracer::Event::delta(const Eigen::Vector3d& d)
{
  if (e_)
    e_->delta = d;
  return *this;
}

SearchTracer::Event& SearchTracer::Event::posture(const Eigen::VectorXd& q)
{
  if (e_)
    e_->q = q;
  return *this;
}

SearchTracer::Event& SearchTracer::Event::contacts(const std::vector<Contact>& c)
{
  if (e_)
    e_->contacts = c;
  return *this;
}

SearchTracer::Event& SearchTracer::Event::value(double v)
{
  if (e_)
    e_->value = v;
  return *this;
}

SearchTracer::Event SearchTracer::emit(
  SearchStage stage, bool ok, std::string reason, EventSite site)
{
  if (!trace_.enabled())
    return Event(nullptr);
  SearchEvent e;
  e.stage = stage;
  e.ok = ok;
  e.reason = std::move(reason);
  e.style = style_;
  e.sample = site.sample;
  e.candidate = site.candidate;
  e.finger = site.finger;
  return Event(trace_.add(std::move(e)));
}

} // namespace graspbox
