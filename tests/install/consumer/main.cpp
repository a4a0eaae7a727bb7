// Plans on the built-in scene through the installed library and prints what the CLI's plan --json
// says for the same seed and budget: found, style, epsilon (check_consumer.sh compares them).
#include <graspbox/graspbox.h>

#include <cstdio>

int main()
{
  try
  {
    const graspbox::Workspace ws = graspbox::loadWorkspace({});
    graspbox::PlanRequest request;
    request.search.seed = 1;
    request.search.maxSamples = 40;
    request.search.timeBudgetMs = 900000;
    const graspbox::PlanResult r = graspbox::planGrasp(ws, request);
    if (!r.search.found())
    {
      std::printf("found 0\n");
      return 0;
    }
    std::printf("found 1 style %d epsilon %.17g version %s\n", r.search.grasps.front().styleId,
      r.search.grasps.front().closure.epsilon, graspbox::kVersion);
  }
  catch (const graspbox::Error& e)
  {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 1;
  }
  return 0;
}
