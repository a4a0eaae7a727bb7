#pragma once
// A grasping style of the paper (Sec. III-A, Table I): a reference posture of the hand, its
// grasping rectangular convex (GRC: pose p_r, R_r in the palm frame, edge lengths e_r, approach
// vector d_r) and the maximum object mass m_max. File format and conventions: docs/hand-file.md.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace graspbox
{

/// Fingertip styles compare only the two GRC edges of the face d_r is normal to (against the two
/// largest OCP edges); enveloping styles compare all three (paper, eq. 1 and below).
enum class GraspType
{
  Fingertip,
  Enveloping
};

/// "fingertip" / "enveloping".
const char* graspTypeName(GraspType type);

/// The GRC of one style, in the palm frame.
struct GraspRectangularConvex
{
  Eigen::Vector3d position = Eigen::Vector3d::Zero(); ///< p_r: box centre in the palm frame, m
  /// R_r as roll, pitch, yaw (rad), URDF convention: R_r = Rz(yaw) Ry(pitch) Rx(roll).
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();
  Eigen::Vector3d edges = Eigen::Vector3d::Zero(); ///< e_r along the GRC's x, y, z, m, each > 0
  /// d_r in the GRC frame: the outer unit normal of the GRC face that meets the object first when
  /// the palm approaches it (the face opposite the palm for most styles); one of +-x, +-y, +-z.
  Eigen::Vector3d approach = Eigen::Vector3d::UnitZ();

  /// R_r (GRC axes as columns, in the palm frame).
  Eigen::Matrix3d rotation() const;
  /// The GRC frame in the palm frame: (p_r, R_r).
  Eigen::Isometry3d pose() const;
  /// 0, 1 or 2: the GRC axis d_r lies along. Throws InvalidArgument when d_r is not an axis vector.
  int approachAxis() const;
  /// +1 or -1: d_r's sign along approachAxis().
  double approachSign() const;
  /// d_r expressed in the palm frame (R_r d_r), unit.
  Eigen::Vector3d approachInPalm() const;
  /// e_r sorted in decreasing order (the paper's sort(e_r)).
  Eigen::Vector3d sortedEdges() const;
  /// The two edges of the face whose normal is d_r, in decreasing order (what a fingertip style
  /// compares against the two largest OCP edges).
  Eigen::Vector2d approachFaceEdges() const;
  /// Euclidean distance (m) from a palm-frame point to the box; 0 inside or on it.
  double distance(const Eigen::Vector3d& pointInPalm) const;
  /// True when the palm-frame point lies in the box grown by `tolerance` (m) on every side
  /// (distance() <= tolerance).
  bool contains(const Eigen::Vector3d& pointInPalm, double tolerance = 0.0) const;
};

/// Checks a GRC: finite values, every edge > 0, d_r an axis unit vector (+-x, +-y or +-z, within
/// 1e-9; it is snapped to exact). Throws InvalidArgument("<what>: ...") otherwise.
void validateGrc(GraspRectangularConvex& grc, const std::string& what);

/// One finger as used by one style: which link(s) must touch the object and which joint closes
/// the finger onto it (paper Sec. IV-A). Indices are filled by resolveHandDescription.
struct StyleFinger
{
  std::string finger;                    ///< a HandDescription finger name
  std::vector<std::string> contactLinks; ///< default: the finger's contact links
  std::string closingJoint; ///< default: the finger's closing joint; never a mimic joint
  /// +1: increasing the closing joint closes the finger onto the object; -1: decreasing it does.
  double closingSign = 1.0;

  int fingerIndex = -1;                ///< into HandDescription::fingers
  std::vector<int> contactLinkIndices; ///< RobotModel link indices
  int closingJointIndex = -1;          ///< RobotModel joint index
  int closingVariable = -1;            ///< index into q
};

/// How a style's contacts resist the object (docs/hand-file.md, "Contact model"): Point = the
/// paper's point contact with friction; SoftFinger = also torsional friction about the normal.
enum class ContactModel
{
  Point,
  SoftFinger
};
const char* contactModelName(ContactModel model); ///< "point" or "soft_finger"

/// Closure parameters a hand file may set for its styles (`closure: {mu, f_max, k, alpha,
/// delta_f}`); unset fields fall back to the hand's, then to the planner's (docs/hand-file.md).
struct ClosureDefaults
{
  std::optional<double> mu, fMax, alpha, deltaF;
  std::optional<int> k;
  bool empty() const
  {
    return !mu && !fMax && !alpha && !deltaF && !k;
  }
  bool operator==(const ClosureDefaults& o) const
  {
    return mu == o.mu && fMax == o.fMax && alpha == o.alpha && deltaF == o.deltaF && k == o.k;
  }
};

struct GraspStyle
{
  int id = 0;       ///< Kapandji's number (213, 229, ...); unique within a hand
  std::string name; ///< e.g. "full palmar prehension"
  GraspType type = GraspType::Enveloping;
  double m_max = 0.0; ///< kg, > 0: heavier objects do not select this style
  GraspRectangularConvex grc;
  std::vector<StyleFinger> fingers; ///< fingers that take part, in file order
  /// Joint name -> angle (rad or m): every hand joint's value in the reference posture (mimic
  /// joints may be listed and must then agree with their leaders).
  std::map<std::string, double> referencePosture;
  /// Joint name -> angle: the hand opened for this style, used for the approach path's
  /// intermediate goal (Sec. V) and when a closing finger backs off. Joints not listed take the
  /// hand's open_posture (HandDescription::openPostureOf merges the two). Typically the reference
  /// posture with the flexion joints straightened, so that the thumb stays in opposition and the
  /// closing motion is short; empty: the hand's open_posture as it is.
  std::map<std::string, double> openPosture;
  /// The style's contact model and torsional friction gamma (m); unset: the hand's.
  std::optional<ContactModel> contactModel;
  std::optional<double> torsionalFriction;
  ClosureDefaults closure; ///< unset fields: the hand's

  /// The StyleFinger of finger `name`, nullptr when the style does not use it.
  const StyleFinger* finger(const std::string& name) const;
};

bool operator==(const GraspRectangularConvex& a, const GraspRectangularConvex& b);
bool operator==(const StyleFinger& a, const StyleFinger& b);
bool operator==(const GraspStyle& a, const GraspStyle& b);
inline bool operator!=(const GraspStyle& a, const GraspStyle& b)
{
  return !(a == b);
}

} // namespace graspbox
