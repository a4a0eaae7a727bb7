// graspbox-cli batch: grasp plans for a list of objects and seeds on threads, into a resumable
// JSON-lines file (docs/batch.md).
#include "Commands.h"
#include "batch/BatchRunner.h"

#include <cstdio>
#include <iostream>
#include <unistd.h>

namespace graspbox::cli
{

namespace
{

// "[#####.....]  12/50  3.1 plans/s  found 9  ETA 12 s", redrawn on one terminal line.
void drawProgress(const BatchProgress& p)
{
  const int width = 30;
  const int filled = p.total > 0 ? width * p.done / p.total : width;
  const double rate = p.elapsedS > 0 ? p.done / p.elapsedS : 0.0;
  const double eta = rate > 0 ? (p.total - p.done) / rate : 0.0;
  std::fprintf(stderr, "\r[%s%s] %d/%d  %.2f plans/s  found %d  ETA %.0f s ",
    std::string(filled, '#').c_str(), std::string(width - filled, '.').c_str(), p.done, p.total,
    rate, p.found, eta);
  if (p.done == p.total)
    std::fprintf(stderr, "\n");
  std::fflush(stderr);
}

} // namespace

void Commands::addBatchCommand(CLI::App& app)
{
  CLI::App* batch = app.add_subcommand("batch",
    "plan grasps for every object and seed on threads, one JSON line per (object, seed) "
    "(resumable: pairs already in --out are skipped)");
  batchModels_.add(batch);
  batch->remove_option(batch->get_option("--object"));
  batch->add_option("--objects", batch_.objects, "object files (as for plan --object)")
    ->required();
  batch->add_option("--seeds", batch_.seeds, "seeds, one plan per object and seed")->required();
  batch->add_option("--out", batch_.out, "JSON-lines file appended to (docs/batch.md)")->required();
  batch->add_option("--threads", batch_.threads, "planning threads")->check(CLI::PositiveNumber);
  batch->add_option("--style", plan_.style, "force a grasp style");
  batch->add_option("--count", plan_.count, "grasps per plan")->check(CLI::PositiveNumber);
  batch->add_option("--samples", plan_.maxSamples, "palm sample budget per plan")
    ->check(CLI::PositiveNumber);
  batch->add_option("--time", plan_.timeBudgetMs, "time budget per plan in ms")
    ->check(CLI::PositiveNumber);
  batch->add_flag("--timing", batch_.timing,
    "keep each plan's timing_ms (lines then differ from run to run)");
  addClosureOptions(batch);
  handlers_.push_back({ batch, [this] { return this->batch(); } });
}

int Commands::batch()
{
  BatchRequest request;
  request.models = batchModels_.request();
  request.objects = batch_.objects;
  request.seeds = batch_.seeds;
  request.plan.search = searchRequest();
  request.threads = batch_.threads;
  request.withTiming = batch_.timing;
  if (::isatty(STDERR_FILENO))
    request.progress = drawProgress;
  BatchFile out(batch_.out);
  const BatchRunResult run = runBatch(request, out);
  std::cout << run.planned << " plans written, " << run.skipped << " already in " << batch_.out
            << "\n"
            << batchSummaryText(out.summary(batch_.objects));
  return 0;
}

} // namespace graspbox::cli
