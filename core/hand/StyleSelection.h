#pragma once
// Grasping style selection, paper Sec. III-B, eq. (1): b_ij = sort(e_ri) - sort(e_oj).
//  - An enveloping style fits OCP j when every component of b_ij is > 0.
//  - A fingertip style compares only the two edges of its GRC face whose normal is d_r
//    (sorted, decreasing) with the two largest OCP edges.
//  - A style whose m_max is below the object's mass is rejected.
// Among the styles that fit some OCP, the one whose reference posture needs the least
// modification is chosen. We measure that expected modification by the slack between the GRC and
// the OCP over the compared edges, ||b_ij|| (the fingers of the reference posture wrap the GRC;
// the more room around the OCP, the further they must close), as the authors' own implementation
// does (score = ||sort(GRC) - sort(e_o)||, smallest wins). Ties go to the lower style id.
// Beyond the paper, only when no style fits any OCP by eq. (1): a fingertip style is kept "at an
// end" when its approach face holds the OCP's smallest face (the two smallest edges, sorted), the
// OCP being deeper along d_r than the hand can enclose; its fingertips then hold the OCP's near
// end (docs/search.md, "Styles at an end"). A box standing 0.21 m tall and 0.16 m wide is held so
// across its 0.07 m. The paper's objects all fit a style by eq. (1), so their selection is theirs.
#include "geometry/ObjectConvexPolygon.h"
#include "hand/HandDescription.h"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace graspbox
{

/// One style against one OCP.
struct StyleFit
{
  int ocp = -1;
  Eigen::VectorXd b;  ///< b_ij over the compared edges (3 for enveloping, 2 for fingertip)
  bool fits = false;  ///< every component > 0
  double score = 0.0; ///< ||b_ij||, m
};

struct StyleVerdict
{
  int styleId = 0;
  std::string name;
  bool kept = false;  ///< fits at least one OCP and the mass is within m_max
  bool atEnd = false; ///< kept by the end rule (no style fitting by eq. 1), header comment
  /// Why it was rejected (None when kept): not the forced style, the mass above m_max, or no OCP
  /// inside its GRC (eq. 1).
  enum class Rejection
  {
    None,
    NotForced,
    Mass,
    NoFit
  } rejection = Rejection::None;
  std::string reason;         ///< why kept or rejected, one line
  double score = 0.0;         ///< best (smallest) ||b_ij|| over the fitting OCPs
  int bestOcp = -1;           ///< the OCP of that score
  std::vector<StyleFit> fits; ///< per OCP
};

struct StyleSelection
{
  std::vector<StyleVerdict> verdicts; ///< every style of the hand, in file order
  int selected = -1;                  ///< index into verdicts, -1 when no style is kept
  /// The kept styles, best first (their indices into verdicts).
  std::vector<int> ranking;
};

/// b_ij and whether style `style` fits `ocp`.
StyleFit fitStyle(const GraspStyle& style, const ObjectConvexPolygon& ocp, int ocpIndex);

/// A fingertip style's approach face against the OCP's two smallest edges (sorted, decreasing):
/// b = approach face edges - (e_o2, e_o3). Throws InvalidArgument for an enveloping style.
StyleFit fitStyleAtEnd(const GraspStyle& style, const ObjectConvexPolygon& ocp, int ocpIndex);

/// Runs eq. (1) for every style and OCP, then the end rule when it keeps no style. With
/// `forcedStyle`, only that style may be selected (it is still selected when its fit fails, with
/// the reason recorded as "forced"); throws InvalidArgument when the hand has no style of that id.
/// Throws InvalidArgument when mass <= 0.
StyleSelection selectStyle(const HandDescription& hand,
  const std::vector<ObjectConvexPolygon>& ocps, double mass,
  std::optional<int> forcedStyle = std::nullopt);

} // namespace graspbox
