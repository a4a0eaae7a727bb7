#include "closure/WrenchProjection.h"

#include "geometry/ConvexHull.h"
#include "util/Error.h"

namespace graspbox
{

WrenchProjection projectWrenchSet(
  const std::vector<Contact>& contacts, const ClosureParameters& params, WrenchSubspace subspace)
{
  validateClosureInput(contacts, params);
  WrenchProjection out;
  const int row = subspace == WrenchSubspace::Force ? 0 : 3;
  out.holding = holdingWrench(params).segment<3>(row);
  if (contacts.empty())
  {
    out.reason = "no contacts";
    return out;
  }
  const double rho = effectiveRho(contacts, params);
  if (!(rho > 0.0))
  {
    out.reason = "every contact lies at the centre of mass";
    return out;
  }
  const WrenchMatrix W = primitiveWrenches(contacts, params, rho);
  const int g = generatorsPerContact(params);
  std::vector<Eigen::Vector3d> sum{ Eigen::Vector3d::Zero() };
  for (std::size_t i = 0; i < contacts.size(); ++i)
  {
    std::vector<Eigen::Vector3d> next;
    next.reserve(sum.size() * (g + 1));
    for (const auto& s : sum)
    {
      next.push_back(s);
      for (int j = 0; j < g; ++j)
        next.push_back(s + params.f_max * W.block<3, 1>(row, static_cast<int>(i) * g + j));
    }
    try
    {
      const Mesh h = convexHull(next);
      sum = h.vertices;
      out.hull = h;
    }
    catch (const Error&)
    {
      sum = next; // still flat (one or two contacts): carry every point on
      out.hull = Mesh{};
    }
  }
  if (out.hull.empty())
  {
    out.reason = "the projected wrench set is flat";
    return out;
  }
  out.valid = true;
  return out;
}

} // namespace graspbox
