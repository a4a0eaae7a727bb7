#pragma once
// The colours of the window and of the headless renderer, in one place and named by what they
// show. The 3-D scene (ui/scene) takes them as Eigen vectors, the Qt panels (ui/widgets) as
// QColor through qcolor() in widgets/PaletteQt.h. Changing one changes the golden images
// (tests/baselines) that show it.
#include <Eigen/Core>

namespace graspbox::ui::palette
{

/// A colour, each channel 0..1.
struct Rgb
{
  double r = 0.0, g = 0.0, b = 0.0;
  Eigen::Vector3d vec() const
  {
    return { r, g, b };
  }
};

/// A colour given in 8-bit channels.
constexpr Rgb bytes(int r, int g, int b)
{
  return { r / 255.0, g / 255.0, b / 255.0 };
}

// ---- the 3-D view
constexpr Rgb kBackgroundTop{ 0.93, 0.94, 0.96 };    ///< gradient, top
constexpr Rgb kBackgroundBottom{ 0.70, 0.74, 0.80 }; ///< gradient, bottom
constexpr Rgb kObject{ 0.85, 0.62, 0.35 };
/// OCP boxes, in turn (OCP i takes kOcp[i % 3]).
constexpr Rgb kOcp[3] = { { 0.15, 0.45, 0.95 }, { 0.1, 0.7, 0.45 }, { 0.75, 0.3, 0.8 } };
constexpr Rgb kGrc{ 0.95, 0.55, 0.05 };             ///< a style's GRC box, its widget's outline
constexpr Rgb kGrcSelectedOutline{ 1.0, 0.8, 0.2 }; ///< the GRC widget's outline while dragged
constexpr Rgb kGrcSelectedHandle{ 1.0, 0.2, 0.1 };  ///< the GRC widget's handle while dragged
constexpr Rgb kSuggestedGrc{ 0.75, 0.75, 0.80 };    ///< the ghost of "Suggest GRC from posture"
constexpr Rgb kBox{ 0.2, 0.6, 1.0 };                ///< a box without a colour of its own
constexpr Rgb kMarkedFace{ 1.0, 0.55, 0.1 };        ///< an OCP face marked (approachable)
constexpr Rgb kBoxLabel{ 0.05, 0.05, 0.1 };         ///< the letters and ids on boxes
constexpr Rgb kHighlightedLink{ 0.9, 0.1, 0.1 };    ///< links picked out (the wizard's finger)

// ---- contacts and the wrench space
constexpr Rgb kContact{ 0.9, 0.1, 0.1 };
constexpr Rgb kFrictionCone{ 0.1, 0.7, 0.3 };
constexpr Rgb kForceEllipsoid{ 0.6, 0.3, 0.8 };
constexpr Rgb kContactNormal{ 0.8, 0.0, 0.0 };
constexpr Rgb kWrenchBackground{ 0.16, 0.18, 0.22 }; ///< the wrench inset's viewport
constexpr Rgb kWrenchHull{ 0.3, 0.7, 1.0 };
constexpr Rgb kWrenchHullEdges{ 0.8, 0.9, 1.0 };
constexpr Rgb kWrenchOrigin{ 1.0, 0.15, 0.1 };
constexpr Rgb kWrenchTitle{ 1.0, 1.0, 1.0 };

// ---- the approach path
constexpr Rgb kRoadmapEdge{ 0.4, 0.4, 0.5 };
constexpr Rgb kRoadmapVertex{ 0.2, 0.2, 0.3 };
constexpr Rgb kPath{ 1.0, 0.5, 0.0 };

// ---- widgets in the view
constexpr Rgb kObjectMover{ 0.95, 0.75, 0.2 };
constexpr Rgb kPalmTarget{ 0.1, 0.75, 0.85 };
constexpr Rgb kPalmTargetUnreachable{ 0.9, 0.1, 0.1 };

// ---- the reachability view's outcomes (planner/Reachability.h)
constexpr Rgb kReachOk{ 0.10, 0.70, 0.20 };
constexpr Rgb kReachTouchingFace{ 0.55, 0.55, 0.55 };
constexpr Rgb kReachContainment{ 0.95, 0.60, 0.05 };
constexpr Rgb kReachArmIk{ 0.85, 0.10, 0.10 };
constexpr Rgb kReachCollision{ 0.60, 0.15, 0.80 };

// ---- panels
constexpr Rgb kErrorText = bytes(0xb0, 0x00, 0x20);
constexpr Rgb kPlotPass = bytes(30, 140, 60);    ///< an ellipsoid test passed
constexpr Rgb kPlotFail = bytes(200, 40, 40);    ///< failed, and the δ_f line
constexpr Rgb kPlotLine = bytes(120, 120, 140);  ///< the margins' polyline
constexpr Rgb kPlotCurrent = bytes(255, 140, 0); ///< the test the stepper is at

} // namespace graspbox::ui::palette
