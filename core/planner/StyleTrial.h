#pragma once
// "Try on a box": a grasp style's fingers closed, from its reference posture, on a test box of the
// GRC's size held where the GRC is, and the final test on the contacts they make. It tells an
// author whether the reference posture and the GRC fit each other before any object is planned:
// which fingers reach the box, with which link, and whether the contacts hold the box (of the
// style's m_max). The fingers close by core's own finger closing (hand/FingerCloser.h), each from
// the posture the previous ones left, as the search's fingers do with no fingertip offset Δp_i.
#include "closure/ClosureTest.h"
#include "closure/Contact.h"
#include "hand/HandDescription.h"
#include "model/RobotModel.h"
#include "search/GraspSearch.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <optional>
#include <string>
#include <vector>

namespace graspbox
{

struct StyleTrial
{
  int styleId = 0;
  Eigen::Isometry3d boxPose = Eigen::Isometry3d::Identity(); ///< the test box's centre, world
  Eigen::Vector3d boxEdges = Eigen::Vector3d::Zero();        ///< its edges (the GRC's e_r), m
  double mass = 0.0;  ///< the box's mass the hold test used, kg
  Eigen::VectorXd q;  ///< the posture with the fingers closed
  struct Finger
  {
    std::string finger;
    bool touched = false;
    std::string link;   ///< the contact link that touches ("" when none)
    std::string reason; ///< why not ("" when touched)
  };
  std::vector<Finger> fingers; ///< the style's fingers, in its order
  std::vector<Contact> contacts; ///< one per touching finger (world frame, inward normals)
  ClosureReport closure;        ///< the final test on the contacts (all false with < 2)
};

/// Tries style `styleId` of `hand` on its test box: the palm where posture `q` puts it, the fingers
/// in the style's reference posture, the box at the GRC's pose with the GRC's edges, of mass
/// `mass` (nullopt: the style's m_max) with its centre of mass at its centre. The closure
/// parameters are the search's for the style (styleClosureParameters of `request`). Only the hand
/// and the box are in the world: neither the environment nor the object. Throws InvalidArgument
/// for an unknown style or a posture of the wrong size.
StyleTrial tryStyleOnBox(const std::shared_ptr<const RobotModel>& robot,
  const HandDescription& hand, int styleId, const Eigen::VectorXd& q,
  std::optional<double> mass = std::nullopt, const SearchRequest& request = {});

} // namespace graspbox
