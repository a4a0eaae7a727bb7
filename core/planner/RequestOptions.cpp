#include "planner/RequestOptions.h"

#include "util/Error.h"

namespace graspbox
{

namespace
{
[[noreturn]] void unknown(const char* option, const std::string& name, const char* accepted)
{
  throw InvalidArgument(
    std::string(option) + ": unknown value '" + name + "' (accepted: " + accepted + ")");
}
} // namespace

void setFinalTest(ClosureParameters& p, const std::string& name)
{
  if (name != "fast" && name != "hull" && name != "combination")
    unknown("final test", name, "fast, hull, combination");
  p.forceClosureTest = name == "fast" ? ClosureParameters::ForceClosureTest::ExpandingPolytope
                                      : ClosureParameters::ForceClosureTest::UnionHull;
  p.finalTest = name == "combination" ? ClosureParameters::FinalTest::CombinationHull
                                      : ClosureParameters::FinalTest::FastExact;
}

void setPrefilter(SearchRequest& r, const std::string& name)
{
  if (name != "none" && name != "ellipsoid")
    unknown("prefilter", name, "none, ellipsoid");
  r.prefilter =
    name == "ellipsoid" ? SearchRequest::Prefilter::Ellipsoid : SearchRequest::Prefilter::None;
}

void setStyleOrder(SearchRequest& r, const std::string& name)
{
  if (name != "in-turn" && name != "best")
    unknown("styles", name, "in-turn, best");
  r.styleOrder =
    name == "best" ? SearchRequest::StyleOrder::Best : SearchRequest::StyleOrder::InTurn;
}

void setPalmCandidates(SearchRequest& r, const std::string& name)
{
  if (name != "extended" && name != "paper")
    unknown("palm candidates", name, "extended, paper");
  r.palmCandidates = name == "paper" ? SearchRequest::PalmCandidates::Paper
                                     : SearchRequest::PalmCandidates::Extended;
}

void setPalmRanking(SearchRequest& r, const std::string& name)
{
  if (name != "wrist-norm" && name != "score")
    unknown("palm ranking", name, "wrist-norm, score");
  r.palmRanking =
    name == "score" ? SearchRequest::PalmRanking::Score : SearchRequest::PalmRanking::WristNorm;
}

void setContactModel(SearchRequest& r, const std::string& name)
{
  if (name != "point" && name != "soft_finger")
    unknown("contact model", name, "point, soft_finger");
  r.contactModel = name == "soft_finger" ? ClosureParameters::ContactModel::SoftFinger
                                         : ClosureParameters::ContactModel::Point;
}

} // namespace graspbox
