#include "Commands.h"

#include <iostream>

#include "io/ContactsFile.h"
#include "planner/InfoReport.h"

namespace graspbox::cli {

void ModelOptions::add(CLI::App* cmd)
{
  cmd->add_option("--scene", scene, "scene file (*.scene.yaml); default: the built-in scene");
  cmd->add_option("--robot", robot, "robot URDF (replaces the scene's robot)");
  cmd->add_option("--hand", hand, "hand description file (*.yaml) for the robot");
  cmd->add_option("--object", object, "object: mesh file, *.object.yaml sidecar, or one-link URDF");
  cmd->add_option("--mass", mass, "object mass in kg (overrides the file's)");
  cmd->add_option("--scale", scale, "object mesh units to metres, e.g. 0.001 for millimetres");
  cmd->add_option("--package-path", packagePaths, "folder searched for package://NAME/... (repeatable)");
}

WorkspaceRequest ModelOptions::request() const
{
  WorkspaceRequest r;
  r.sceneFile = scene;
  r.robotFile = robot;
  r.handFile = hand;
  r.objectFile = object;
  r.mass = mass;
  r.unitScale = scale;
  r.packagePaths = packagePaths;
  return r;
}

Commands::Commands(CLI::App& app) : app_(app)
{
  CLI::App* info = app.add_subcommand("info", "print the robot's joints and links, the object's "
                                              "solid properties, and a collision check");
  models_.add(info);
  info->add_flag("--json", json_, "print one JSON object (keys in docs/cli.md)");
  handlers_.push_back({info, [this] { return this->info(); }});

  CLI::App* closure = app.add_subcommand("closure", "force-closure tests of a contact set "
                                                    "(ellipsoid eq. 3, qhull wrench hull, holding test)");
  closure->add_option("--contacts", contactsFile_, "contacts file (JSON, docs/closure.md)")->required();
  closure->add_flag("--json", json_, "print one JSON object");
  handlers_.push_back({closure, [this] { return this->closure(); }});
}

int Commands::run()
{
  for (auto& [cmd, handler] : handlers_)
    if (cmd->parsed())
      return handler();
  return 2;
}

int Commands::info()
{
  const Workspace ws = loadWorkspace(models_.request());
  const InfoReport report = makeInfoReport(ws);
  std::cout << (json_ ? toJson(report) : toText(report));
  return 0;
}

int Commands::closure()
{
  const ContactsProblem problem = loadContactsFile(contactsFile_);
  const ClosureReport report = evaluateClosure(problem.contacts, problem.params);
  if (json_)
  {
    std::cout << closureReportToJson(report, true);
    return 0;
  }
  std::cout << "contacts: " << problem.contacts.size() << "\n"
            << "ellipsoid (eq. 3): n - f = " << report.ellipsoid.value
            << (report.ellipsoid.ok ? "  ok" : "  rejected") << "\n"
            << "force closure: " << (report.forceClosure ? "yes" : "no") << "\n"
            << "holds: " << (report.holds ? "yes" : "no") << "\n"
            << "epsilon: " << report.epsilon << "\n";
  if (!report.reason.empty())
    std::cout << "reason: " << report.reason << "\n";
  return 0;
}

}  // namespace graspbox::cli
