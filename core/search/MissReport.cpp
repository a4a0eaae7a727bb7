#include "search/MissReport.h"

#include "util/Format.h"

#include <algorithm>
#include <limits>
#include <vector>

namespace graspbox
{

const char* ocpFaceName(int face)
{
  static const char* const names[] = { "+x", "-x", "+y", "-y", "+z", "-z" };
  return face >= 0 && face < 6 ? names[face] : "?";
}

const char* variantName(PalmCandidate::Variant variant)
{
  switch (variant)
  {
    case PalmCandidate::Variant::Slid:
      return "slid";
    case PalmCandidate::Variant::Tilted:
      return "tilted";
    case PalmCandidate::Variant::Raised:
      return "raised";
    case PalmCandidate::Variant::Centred:
      break;
  }
  return "centred";
}

PalmPoseCauses palmPoseCauses(const SearchResult& result, int styleId)
{
  PalmPoseCauses c;
  for (std::size_t i = 0; i < result.palmCandidates.size(); ++i)
  {
    const PalmCandidate& p = result.palmCandidates[i];
    switch (styleId >= 0 && p.styleId != styleId ? PalmCandidate::Rejection::None : p.rejection)
    {
      case PalmCandidate::Rejection::None:
        break;
      case PalmCandidate::Rejection::TouchingFace:
        ++c.touchingFace;
        break;
      case PalmCandidate::Rejection::Containment:
        ++c.containment;
        if (c.closestGrcEdge < 0.0 ||
          p.ocpExtent - p.grcEdge < c.closestOcpExtent - c.closestGrcEdge)
        {
          c.closestGrcEdge = p.grcEdge;
          c.closestOcpExtent = p.ocpExtent;
        }
        break;
      case PalmCandidate::Rejection::ArmIk:
        ++c.armIk;
        if (c.closestIkResidual < 0.0 || p.ikError < c.closestIkResidual)
        {
          c.closestIkResidual = p.ikError;
          c.closestIkCandidate = static_cast<int>(i);
        }
        break;
      case PalmCandidate::Rejection::Collision:
        ++c.collision;
        ++c.collisionPairs[p.collisionPair];
        break;
    }
  }
  return c;
}

namespace
{

std::string palmPoseSentence(const SearchResult& r, int styleId)
{
  const PalmPoseCauses c = palmPoseCauses(r, styleId);
  const auto count = std::count_if(r.palmCandidates.begin(), r.palmCandidates.end(),
    [&](const PalmCandidate& p) { return p.styleId == styleId; });
  std::string s = "style " + std::to_string(styleId) + ": none of its " + std::to_string(count) +
    " nominal palm poses is usable (" + std::to_string(c.touchingFace) +
    " on a face touching another OCP, " + std::to_string(c.containment) +
    " where the GRC cannot contain the OCP, " + std::to_string(c.armIk) + " without arm IK, " +
    std::to_string(c.collision) + " in collision)";
  if (c.containment > 0)
    s += "; the closest containment miss needs a GRC edge > " +
      formatNumber(c.closestOcpExtent, 4) + " m (the OCP's extent), the GRC has " +
      formatNumber(c.closestGrcEdge, 4) + " m";
  if (c.armIk > 0)
  {
    const PalmCandidate& p = r.palmCandidates[c.closestIkCandidate];
    s += "; the closest arm IK miss is the palm pose on face " + std::string(ocpFaceName(p.face)) +
      " of OCP " + std::to_string(p.ocp) + " (rotation " + std::to_string(p.rotation) + ", " +
      variantName(p.variant) + "): the IK's best posture leaves the palm " +
      formatNumber(c.closestIkResidual, 3) + " m from it";
  }
  if (!c.collisionPairs.empty())
  {
    const auto most = std::max_element(c.collisionPairs.begin(), c.collisionPairs.end(),
      [](const auto& a, const auto& b) { return a.second < b.second; });
    s += "; most often the robot hits " + most->first.first + " - " + most->first.second + " (" +
      std::to_string(most->second) + " poses)";
  }
  return s;
}

std::string rejectionSentence(const SearchResult& r)
{
  const Rejections& j = r.rejections;
  // Without the ellipsoid pre-filter eq. (3) rejects nothing: its count is not a cause.
  const std::vector<std::pair<int, const char*>> stages = { { j.ik, "the arm IK of the samples" },
    { j.finger, "a finger finding no contact" }, { j.collision, "collisions" },
    { r.ellipsoidPrefilter ? j.ellipsoid : 0, "the ellipsoid test" },
    { j.qhull, "the final test" } };
  const auto most = std::max_element(
    stages.begin(), stages.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  return std::string("most were rejected by ") + most->second + " (" + std::to_string(most->first) +
    ")";
}

/// No style kept: the GRC that missed an OCP by the least (its reason), then the styles the
/// object's mass rules out.
std::string noStyleSentence(const StyleSelection& selection)
{
  const StyleVerdict* closest = nullptr;
  double closestB = -std::numeric_limits<double>::infinity();
  std::string heavy;
  for (const StyleVerdict& v : selection.verdicts)
  {
    if (v.rejection == StyleVerdict::Rejection::Mass)
      heavy += (heavy.empty() ? "" : ", ") + std::to_string(v.styleId);
    if (v.rejection != StyleVerdict::Rejection::NoFit)
      continue;
    double b = -std::numeric_limits<double>::infinity();
    for (const StyleFit& f : v.fits)
      b = std::max(b, f.b.minCoeff());
    if (!closest || b > closestB)
    {
      closest = &v;
      closestB = b;
    }
  }
  std::string s = "no style fits";
  if (closest)
    s += ": style " + std::to_string(closest->styleId) + " " + closest->reason;
  if (!heavy.empty())
    s += std::string(closest ? "; " : ": ") + "the object's mass exceeds the m_max of style" +
      (heavy.find(',') != std::string::npos ? "s " : " ") + heavy;
  return closest || !heavy.empty() ? s : "no style fits the object";
}

} // namespace

std::string whyNoGrasp(const SearchResult& result)
{
  if (result.found())
    return "";
  if (result.status == SearchStatus::NoStyle)
    return noStyleSentence(result.selection);
  std::string why;
  bool sampled = false;
  for (const StyleAttempt& a : result.attempts)
  {
    why += why.empty() ? "" : "; then ";
    if (a.status == SearchStatus::NoPalmPose)
      why += palmPoseSentence(result, a.styleId);
    else
    {
      why += std::string(statusName(a.status)) + " after " + std::to_string(a.samples) +
        " palm samples of style " + std::to_string(a.styleId);
      sampled = true;
    }
  }
  if (sampled)
    why += "; " + rejectionSentence(result);
  return why;
}

} // namespace graspbox
