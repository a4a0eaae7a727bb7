#pragma once
// The subcommands of graspbox-cli, each a small function over core.
#include "closure/WrenchSpace.h"
#include "io/MoveItExport.h"
#include "path/ApproachPlanner.h"
#include "planner/Workspace.h"
#include "search/GraspSearch.h"

#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace graspbox::cli
{

/// Options shared by every command that loads models.
struct ModelOptions
{
  std::string scene, robot, hand, object;
  std::string arm, mountLink; ///< --arm URDF: --robot is then the hand URDF, on --mount LINK
  std::vector<double> mountXyz, mountRpy, baseXyz, baseRpy;
  std::optional<double> mass, scale;
  std::vector<double> objectPose; ///< X Y Z ROLL PITCH YAW (m, rad), empty when not given
  std::optional<int> objectRest;
  std::vector<std::string> packagePaths;
  void add(CLI::App* cmd);
  WorkspaceRequest request() const;
};

class Commands
{
public:
  explicit Commands(CLI::App& app);
  /// Runs the parsed subcommand; returns the exit code.
  int run();

private:
  int info();
  int closure();
  int plan();
  int path();
  int batch();
  int exportGrasps();

  void addClosureOptions(CLI::App* cmd);
  void addBatchCommand(CLI::App& app);  // BatchCommand.cpp
  void addExportCommand(CLI::App& app); // ExportCommand.cpp
  ModelOptions exportModels_;
  struct ExportOptions
  {
    std::string plan, batch, out;
    std::string format = "moveit";
    std::string frame = "world";
    int ros = 2;
    MoveItExportRequest request;
  } export_;
  ModelOptions batchModels_;
  struct BatchOptions
  {
    std::vector<std::string> objects;
    std::vector<std::uint64_t> seeds;
    std::string out;
    int threads = 1;
    bool timing = false;
  } batch_;
  /// The closure options of `plan` and `path`, to tell values given from defaults.
  struct ClosureOptions
  {
    CLI::Option *mu = nullptr, *fMax = nullptr, *k = nullptr, *alpha = nullptr, *deltaF = nullptr;
  };
  std::vector<ClosureOptions> closureOptions_;
  // `hand init` and `hand suggest-grc` (HandCommands.cpp).
  void addHandCommands(CLI::App& app);
  int handInit();
  int handSuggestGrc();
  struct HandInitOptions
  {
    std::string robot, arm, mount, palm, out;
    std::vector<double> mountXyz, mountRpy;
    std::vector<std::string> styles{ "power", "pinch", "tripod" };
    int style = 0;
  } handInit_;
  ModelOptions handModels_;
  /// The search request of `plan` and `path` from their options.
  SearchRequest searchRequest() const;
  CLI::App& app_;
  ModelOptions models_;
  bool json_ = false;
  std::string contactsFile_;
  std::string closureFinalTest_; ///< "" = the contacts file's final_test
  struct PlanOptions
  {
    // The defaults are the request structs' own (search/GraspSearch.h, path/ApproachPlanner.h).
    std::uint64_t seed = SearchRequest{}.seed;
    std::optional<int> style;
    int count = SearchRequest{}.count;
    int maxSamples = SearchRequest{}.maxSamples;
    double timeBudgetMs = SearchRequest{}.timeBudgetMs;
    std::string trace;
    std::string finalTest = "fast";
    std::string prefilter = "none";
    std::string styles = "in-turn";
    std::string palmCandidates = "extended";
    std::string palmRanking = "wrist-norm";
    bool approachFromBase = false;
    std::string contactModel; ///< "" = the hand file's
    std::optional<double> torsionalFriction;
    ClosureParameters closure; ///< mu, k, f_max, alpha, δ_f: the library's defaults
  } plan_;
  struct PathOptions
  {
    std::string planner = "prm";
    double time = PathRequest{}.timeLimit;
    double simplifyTime = PathRequest{}.simplifyTimeLimit;
    int graspTries = 3;
    std::string grasp, trajectory, start;
  } path_;
  std::vector<std::pair<CLI::App*, std::function<int()>>> handlers_;
};

} // namespace graspbox::cli
