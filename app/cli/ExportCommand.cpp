// graspbox-cli export: planned grasps in another program's format (docs/moveit.md).
#include "Commands.h"
#include "io/MoveItExport.h"
#include "planner/GraspPlanner.h"
#include "util/AtomicFile.h"
#include "util/Error.h"

#include <fstream>
#include <iostream>
#include <iterator>

namespace graspbox::cli
{

void Commands::addExportCommand(CLI::App& app)
{
  CLI::App* e = app.add_subcommand("export",
    "write planned grasps (a plan --json file or a batch file) as moveit_msgs/Grasp YAML");
  exportModels_.add(e);
  // Only the robot and its hand are loaded: the object's options do not apply.
  for (const char* o : { "--object", "--mass", "--scale", "--object-pose", "--object-rest" })
    e->remove_option(e->get_option(o));
  auto* plan = e->add_option("--plan", export_.plan, "a plan --json file (its grasps, best first)");
  auto* batch = e->add_option("--batch", export_.batch, "a batch JSON-lines file (every grasp)");
  plan->excludes(batch);
  e->add_option("--format", export_.format, "output format")->check(CLI::IsMember({ "moveit" }));
  e->add_option("--frame", export_.frame,
     "world (grasp_pose in the world frame) or object (in the object's frame)")
    ->check(CLI::IsMember({ "world", "object" }));
  e->add_option("--world-frame", export_.request.worldFrame, "frame_id of the world frame")
    ->capture_default_str();
  e->add_option("--object-frame", export_.request.objectFrame,
     "frame_id of the object with --plan (a batch uses each object's file name)")
    ->capture_default_str();
  e->add_option("--retreat", export_.request.retreatDistance, "post_grasp_retreat distance, m")
    ->check(CLI::PositiveNumber)
    ->capture_default_str();
  e->add_option("--ros", export_.ros, "message layout: 1 (ROS 1) or 2 (ROS 2)")
    ->check(CLI::IsMember({ 1, 2 }))
    ->capture_default_str();
  e->add_option("--out", export_.out, "the YAML file (written atomically); default: stdout");
  handlers_.push_back({ e, [this] { return this->exportGrasps(); } });
}

int Commands::exportGrasps()
{
  if (export_.plan.empty() == export_.batch.empty())
    throw InvalidArgument("export needs --plan FILE or --batch FILE");
  WorkspaceRequest wr = exportModels_.request();
  wr.noEnvironment = true; // the hand is all the export needs; the poses are in the plans
  wr.buildModels = false;
  const Workspace ws = loadWorkspace(wr);
  MoveItExportRequest r = export_.request;
  r.frame = export_.frame == "object" ? MoveItExportRequest::Frame::Object
                                      : MoveItExportRequest::Frame::World;
  r.ros = export_.ros == 1 ? RosVersion::Ros1 : RosVersion::Ros2;
  std::vector<MoveItGrasp> grasps;
  if (!export_.plan.empty())
  {
    std::ifstream in(export_.plan, std::ios::binary);
    if (!in)
      throw LoadError(export_.plan, "no such file");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    grasps = moveItGraspsOfPlan(text, export_.plan, planContextOf(ws), r);
  }
  else
  {
    grasps = moveItGraspsOfBatch(export_.batch, planContextOf(ws), r);
  }
  const std::string yaml = moveItGraspsToYaml(grasps, r.ros);
  if (export_.out.empty())
    std::cout << yaml;
  else
    writeFileAtomically(export_.out, yaml);
  std::cerr << "graspbox-cli: " << grasps.size() << " grasps exported\n";
  return 0;
}

} // namespace graspbox::cli
