// Benchmark of the arm IK (model/InverseKinematics.h; docs/PERFORMANCE.md, "Arm IK"): the built-in
// 7-dof arm, N reachable palm poses (forward kinematics of arm joint vectors drawn uniformly within
// the limits, hand in the open posture), each solved from the open posture with the default request
// (8 restarts). Prints the success rate and the median / p95 / max time per solve, and the same for
// the attempts without restarts. Not a test: it asserts nothing.
//
//   graspbox_bench_ik [--targets N]
#include "Quantile.h"
#include "model/InverseKinematics.h"
#include "model/Kinematics.h"
#include "planner/Workspace.h"
#include "util/Random.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace graspbox;
using bench::quantile;

int main(int argc, char** argv)
{
  int targets = 200;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--targets" && i + 1 < argc)
      targets = std::atoi(argv[++i]);
    else
    {
      std::fprintf(stderr, "usage: %s [--targets N]\n", argv[0]);
      return 2;
    }
  }
  const Workspace ws = loadWorkspace({});
  const RobotModel& robot = *ws.robot;
  const HandDescription& hand = *ws.hand;
  const Eigen::VectorXd open = applyPosture(robot, robot.neutral(), hand.openPosture);
  Random solver(7);
  std::printf(
    "built-in arm, %d reachable palm poses, position 0.1 mm / orientation 1 mrad\n", targets);
  std::printf("%-12s %8s %10s %10s %10s\n", "restarts", "solved", "median", "p95", "max");
  for (int restarts : { 8, 0 })
  {
    Random targetsRng(42);
    std::vector<double> times;
    int solved = 0;
    for (int k = 0; k < targets; ++k)
    {
      Eigen::VectorXd q = open;
      for (int v : hand.arm.variables)
      {
        const Joint& j = robot.joint(robot.variableJoint(v));
        q[v] = targetsRng.uniform(j.lower, j.upper);
      }
      robot.applyMimic(q);
      IkRequest req;
      req.tipLink = hand.palmLinkIndex;
      req.variables = hand.arm.variables;
      req.target = linkPose(robot, q, hand.palmLinkIndex);
      req.restarts = restarts;
      const auto t0 = std::chrono::steady_clock::now();
      const IkResult r = solveIk(robot, open, req, solver);
      times.push_back(
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
      solved += r.success ? 1 : 0;
    }
    std::printf("%-12d %4d/%-4d %8.0f us %8.0f us %8.0f us\n", restarts, solved, targets,
      quantile(times, 0.5), quantile(times, 0.95), quantile(times, 1.0));
  }
  return 0;
}
