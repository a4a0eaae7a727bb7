// graspbox-cli hand init | suggest-grc (docs/hand-file.md, "A first hand file").
#include "Commands.h"
#include "geometry/Rpy.h"
#include "hand/HandStarter.h"
#include "io/HandFile.h"
#include "io/UrdfLoader.h"
#include "model/RobotComposition.h"
#include "util/Error.h"
#include "util/Format.h"

#include <filesystem>
#include <iostream>

namespace graspbox::cli
{

namespace
{

std::string vec(const Eigen::Vector3d& v)
{
  return "[" + formatExact(v.x()) + ", " + formatExact(v.y()) + ", " + formatExact(v.z()) + "]";
}

} // namespace

void Commands::addHandCommands(CLI::App& app)
{
  CLI::App* hand = app.add_subcommand("hand", "start or check a hand description file");
  hand->require_subcommand(1);
  CLI::App* init = hand->add_subcommand("init",
    "write a starter hand file from the kinematic tree: arm joints, fingers, contact links, "
    "closing joints, open posture, and styles with reference postures and suggested GRCs");
  init->add_option("--robot", handInit_.robot, "the hand's URDF (or a whole robot's)")->required();
  init->add_option("--arm", handInit_.arm, "an arm URDF the hand is mounted on (--mount)");
  init->add_option("--mount", handInit_.mount, "with --arm: the arm link the hand goes on");
  init->add_option("--mount-xyz", handInit_.mountXyz, "with --arm: m")->expected(3);
  init->add_option("--mount-rpy", handInit_.mountRpy, "with --arm: rad")->expected(3);
  init->add_option("--palm", handInit_.palm, "the palm link (its frame is the GRCs' frame)")
    ->required();
  init->add_option("--out", handInit_.out, "the hand file to write")->required();
  init->add_option("--styles", handInit_.styles, "style kinds: power, pinch, tripod, lateral")
    ->delimiter(',');
  handlers_.push_back({ init, [this] { return this->handInit(); } });
  CLI::App* grc = hand->add_subcommand(
    "suggest-grc", "recompute a style's GRC from its reference posture (prints it)");
  handModels_.add(grc);
  grc->add_option("--style", handInit_.style, "the style's id")->required();
  handlers_.push_back({ grc, [this] { return this->handSuggestGrc(); } });
}

int Commands::handInit()
{
  const HandInitOptions& o = handInit_;
  const RobotModel hand = loadUrdf(o.robot);
  RobotModel robot = hand;
  if (!o.arm.empty())
  {
    if (o.mount.empty())
      throw InvalidArgument("--arm needs --mount LINK");
    robot = composeRobots(loadUrdf(o.arm), o.arm, hand, o.robot,
      { o.mount, poseFromValues(o.mountXyz, o.mountRpy, "--mount-xyz/--mount-rpy") });
  }
  HandStarterRequest request;
  request.palmLink = o.palm;
  request.styles = o.styles;
  HandStarter starter = startHand(robot, request);
  namespace fs = std::filesystem;
  const fs::path outDir = fs::absolute(o.out).parent_path();
  starter.hand.robotFile =
    fs::absolute(o.robot).lexically_normal().lexically_relative(outDir).string();
  saveHandFile(starter.hand, o.out);
  for (const std::string& note : starter.notes)
    std::cout << note << "\n";
  for (const GraspStyle& s : starter.hand.styles)
    std::cout << "style " << s.id << " (" << s.name << "): grc position " << vec(s.grc.position)
              << ", edges " << vec(s.grc.edges) << ", approach " << vec(s.grc.approach) << "\n";
  std::cout << "wrote " << o.out
            << (o.arm.empty() ? "" : " (compose it with the arm in a scene file: docs/scenes.md)")
            << "; check m_max and the postures (docs/hand-file.md)\n";
  return 0;
}

int Commands::handSuggestGrc()
{
  WorkspaceRequest wr = handModels_.request();
  wr.buildModels = false; // the hand's styles and postures are all it reads
  const Workspace ws = loadWorkspace(wr);
  if (!ws.hand)
    throw InvalidArgument("suggest-grc needs a hand file (--hand FILE or a scene with one)");
  const GraspStyle* style = ws.hand->style(handInit_.style);
  if (!style)
    throw InvalidArgument("the hand file has no style " + std::to_string(handInit_.style));
  const Eigen::Vector3d n = detectPalmNormal(*ws.robot, *ws.hand);
  const GraspRectangularConvex grc = suggestGrc(*ws.robot, *ws.hand, *style, n);
  std::cout << "grc: {position: " << vec(grc.position) << ", edges: " << vec(grc.edges)
            << ", approach: " << vec(grc.approach) << "}\n";
  std::cout << "# the file has: position " << vec(style->grc.position) << ", edges "
            << vec(style->grc.edges) << ", approach " << vec(style->grc.approach) << "\n";
  return 0;
}

} // namespace graspbox::cli
