#pragma once
// A first hand description from the kinematic tree (`graspbox-cli hand init`, docs/hand-file.md,
// "A first hand file"): the arm joints, the fingers, their contact links, closing joints and
// signs, an open posture, and for each style kind asked a reference posture and a suggested GRC.
// The rules are documented there; what they cannot know (m_max, the exact postures of a grasp) is
// left to be edited.
#include "hand/HandDescription.h"
#include "model/RobotModel.h"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace graspbox
{

struct HandStarterRequest
{
  std::string palmLink;
  /// Style kinds to suggest: "power" (229, every finger and the palm), "pinch" (213, thumb and
  /// index, soft fingers), "tripod" (221, thumb, index and middle), "lateral" (214, the thumb tip
  /// against the side of the index's middle phalanx, soft fingers; not asked by default).
  std::vector<std::string> styles = { "power", "pinch", "tripod" };
  /// The palm's inner normal in the palm frame; default: detected (HandStarter::palmNormal).
  std::optional<Eigen::Vector3d> palmNormal;
  double closure = 0.4; ///< reference postures: this fraction of each flexion range, from open
};

struct HandStarter
{
  HandDescription hand;           ///< resolved against the robot it was made from
  Eigen::Vector3d palmNormal;     ///< the palm frame axis the fingers close towards (unit, +-x/y/z)
  std::vector<std::string> notes; ///< one line per choice made, for the user to check
};

/// Throws InvalidArgument for an unknown palm link, a palm with no finger below it, or an
/// unknown style kind.
HandStarter startHand(const RobotModel& robot, const HandStarterRequest& request);

/// The GRC of `style`'s reference posture: the box, axis-aligned in the palm frame, that the palm's
/// inner face and the style's contact links enclose, at least three palm widths across the thumb's
/// opposition (docs/hand-file.md), d_r = +palmNormal.
GraspRectangularConvex suggestGrc(const RobotModel& robot, const HandDescription& hand,
  const GraspStyle& style, const Eigen::Vector3d& palmNormal);

/// The palm's inner normal of a resolved hand: the palm axis its fingers' closing joints move the
/// contact links towards, from the open posture (docs/hand-file.md).
Eigen::Vector3d detectPalmNormal(const RobotModel& robot, const HandDescription& hand);

} // namespace graspbox
