#include "hand/StyleSelection.h"

#include "util/Error.h"
#include "util/Format.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <utility>

namespace graspbox
{

namespace
{

/// The OCP's edges, sorted decreasing.
Eigen::Vector3d sortedOcpEdges(const ObjectConvexPolygon& ocp)
{
  Eigen::Vector3d eo = ocp.e_o;
  std::sort(eo.data(), eo.data() + 3, std::greater<double>());
  return eo;
}

/// A fit of OCP `ocpIndex` with slack `b`.
StyleFit fitOf(int ocpIndex, Eigen::VectorXd b)
{
  StyleFit fit;
  fit.ocp = ocpIndex;
  fit.b = std::move(b);
  fit.fits = (fit.b.array() > 0.0).all();
  fit.score = fit.b.norm();
  return fit;
}

/// The end rule (header comment): keeps the fingertip styles within m_max whose approach face
/// holds some OCP's smallest face. Only called when eq. (1) kept no style and none is forced.
void keepStylesAtAnEnd(
  const HandDescription& hand, const std::vector<ObjectConvexPolygon>& ocps, StyleSelection& sel)
{
  for (std::size_t i = 0; i < hand.styles.size(); ++i)
  {
    const GraspStyle& style = hand.styles[i];
    StyleVerdict& v = sel.verdicts[i];
    if (style.type != GraspType::Fingertip || v.rejection != StyleVerdict::Rejection::NoFit)
      continue;
    std::optional<StyleFit> best;
    for (int j = 0; j < static_cast<int>(ocps.size()); ++j)
    {
      const StyleFit f = fitStyleAtEnd(style, ocps[j], j);
      if (f.fits && (!best || f.score < best->score))
        best = f;
    }
    if (!best)
      continue;
    v.kept = true;
    v.atEnd = true;
    v.rejection = StyleVerdict::Rejection::None;
    v.score = best->score;
    v.bestOcp = best->ocp;
    v.reason = "no style fits by eq. (1); holds the end of OCP " + std::to_string(best->ocp) +
      " (approach face around its smallest face) with ||b|| = " + formatNumber(best->score) + " m";
  }
}

} // namespace

StyleFit fitStyle(const GraspStyle& style, const ObjectConvexPolygon& ocp, int ocpIndex)
{
  const Eigen::Vector3d eo = sortedOcpEdges(ocp);
  if (style.type == GraspType::Enveloping)
    return fitOf(ocpIndex, style.grc.sortedEdges() - eo);
  return fitOf(ocpIndex, style.grc.approachFaceEdges() - eo.head<2>());
}

StyleFit fitStyleAtEnd(const GraspStyle& style, const ObjectConvexPolygon& ocp, int ocpIndex)
{
  if (style.type != GraspType::Fingertip)
    throw InvalidArgument(
      "style " + std::to_string(style.id) + ": only a fingertip style can hold an OCP's end");
  return fitOf(ocpIndex, style.grc.approachFaceEdges() - sortedOcpEdges(ocp).tail<2>());
}

StyleSelection selectStyle(const HandDescription& hand,
  const std::vector<ObjectConvexPolygon>& ocps, double mass, std::optional<int> forcedStyle)
{
  if (!(mass > 0.0) || !std::isfinite(mass))
    throw InvalidArgument("style selection: the object's mass must be > 0 kg");
  if (forcedStyle && !hand.style(*forcedStyle))
    throw InvalidArgument(
      "style " + std::to_string(*forcedStyle) + " is not in the hand description");
  StyleSelection sel;
  for (const GraspStyle& style : hand.styles)
  {
    StyleVerdict v;
    v.styleId = style.id;
    v.name = style.name;
    for (int j = 0; j < static_cast<int>(ocps.size()); ++j)
      v.fits.push_back(fitStyle(style, ocps[j], j));
    const StyleFit* best = nullptr;
    for (const StyleFit& f : v.fits)
      if (f.fits && (!best || f.score < best->score))
        best = &f;
    if (forcedStyle && *forcedStyle != style.id)
    {
      v.reason = "not the forced style " + std::to_string(*forcedStyle);
      v.rejection = StyleVerdict::Rejection::NotForced;
    }
    else if (style.m_max < mass)
    {
      v.reason = "object mass " + formatNumber(mass) + " kg exceeds m_max " +
        formatNumber(style.m_max) + " kg";
      v.rejection = StyleVerdict::Rejection::Mass;
    }
    else if (!best)
    {
      // Name the OCP that came closest and its worst component.
      const StyleFit* closest = nullptr;
      for (const StyleFit& f : v.fits)
        if (!closest || f.b.minCoeff() > closest->b.minCoeff())
          closest = &f;
      v.reason = std::string(style.type == GraspType::Enveloping ? "GRC" : "GRC approach face") +
        " does not contain any OCP";
      v.rejection = StyleVerdict::Rejection::NoFit;
      if (closest)
        v.reason += " (closest: OCP " + std::to_string(closest->ocp) +
          ", min b = " + formatNumber(closest->b.minCoeff()) + " m)";
    }
    else
    {
      v.kept = true;
      v.score = best->score;
      v.bestOcp = best->ocp;
      v.reason = "fits OCP " + std::to_string(best->ocp) +
        " with ||b|| = " + formatNumber(best->score) + " m";
    }
    if (forcedStyle && *forcedStyle == style.id && !v.kept)
    {
      v.reason = "forced, although " + v.reason;
      v.kept = true;
      v.rejection = StyleVerdict::Rejection::None;
      if (best)
      {
        v.score = best->score;
        v.bestOcp = best->ocp;
      }
      else
      {
        // Use the OCP that comes closest to fitting.
        for (const StyleFit& f : v.fits)
          if (v.bestOcp < 0 || f.b.minCoeff() > v.fits[v.bestOcp].b.minCoeff())
            v.bestOcp = f.ocp;
        v.score = v.bestOcp >= 0 ? v.fits[v.bestOcp].score : 0.0;
      }
    }
    sel.verdicts.push_back(std::move(v));
  }
  if (!forcedStyle &&
    std::none_of(
      sel.verdicts.begin(), sel.verdicts.end(), [](const StyleVerdict& v) { return v.kept; }))
    keepStylesAtAnEnd(hand, ocps, sel);
  for (int i = 0; i < static_cast<int>(sel.verdicts.size()); ++i)
    if (sel.verdicts[i].kept)
      sel.ranking.push_back(i);
  std::stable_sort(sel.ranking.begin(), sel.ranking.end(),
    [&](int a, int b)
    {
      const auto& va = sel.verdicts[a];
      const auto& vb = sel.verdicts[b];
      if (va.score != vb.score)
        return va.score < vb.score;
      return va.styleId < vb.styleId;
    });
  if (!sel.ranking.empty())
  {
    sel.selected = sel.ranking.front();
    sel.verdicts[sel.selected].reason = "selected: " + sel.verdicts[sel.selected].reason;
  }
  return sel;
}

} // namespace graspbox
