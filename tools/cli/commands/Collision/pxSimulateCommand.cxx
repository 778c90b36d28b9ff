// SPDX-License-Identifier: GPL-3.0-or-later
// `parallax simulate (--objects N | --scene FILE) --broadphase all|grid|octree|bsp|sap
// [--scheduling queue|recompute|exhaustive] [--budget-ms X] [--steps S] [--json]`: the
// time-critical detection loop on a generated scene or on a scene file's bodies.
#include "pxCliCommand.h"
#include "pxCollisionScene.h"
#include "pxCollisionSimulation.h"
#include "pxError.h"
#include "pxReporter.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <iomanip>
#include <memory>

namespace
{
class SimulateCommand : public parallax::CliCommand
{
public:
  CLI::App* setup(CLI::App& app) override
  {
    CLI::App* c = app.add_subcommand("simulate",
      "Run the time-critical collision loop on a generated scene of moving objects and print "
      "frame times, pairs tested and collisions");
    auto* objects =
      c->add_option("--objects", this->Objects, "Number of moving objects (generated scene)")
        ->check(CLI::Range(1, 10000000));
    c->add_option("--scene",
       this->ScenePath,
       "A scene file whose nodes are the bodies (extensions/collision sets them in motion)")
      ->excludes(objects);
    c->add_option("--scheduling",
       this->Schedule,
       "Which pairs a step examines: queue (Hubbard's priority queue), recompute (all bounds "
       "and the broad phase every step) or exhaustive (every pair)")
      ->check(CLI::IsMember({ "queue", "recompute", "exhaustive" }))
      ->capture_default_str();
    c->add_option("--restitution", this->Restitution, "Coefficient of restitution in [0, 1]")
      ->check(CLI::Range(0.0, 1.0));
    c->add_flag("--verify",
      this->Verify,
      "Also test every pair that was not examined and count collisions among them (slow)");
    c->add_option("--broadphase", this->Method, "Broad phase: all, grid, octree, bsp or sap")
      ->check(CLI::IsMember({ "all", "grid", "octree", "bsp", "sap" }))
      ->capture_default_str();
    c->add_option("--budget-ms",
       this->Budget,
       "Frame budget in ms for interruptible detection (default: none, every pair exact)")
      ->check(CLI::PositiveNumber);
    c->add_flag("--keep-budget",
      this->KeepBudget,
      "With --budget-ms: when a frame's detection would overrun the budget, advance less "
      "simulated time (the simulation runs slower than real time) instead");
    c->add_option("--steps", this->Frames, "Rendering steps (frames) to run")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
    c->add_option("--substeps", this->SubSteps, "Initial detection steps per frame (m)")
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
    c->add_flag("--fixed-step", this->Fixed, "Keep m detection steps (no adaptive dt_d)");
    c->add_option("--stagger",
       this->Stagger,
       "Queue: spread the horizon ends over [(1 - s) h, h] and renew each body's horizon box "
       "alone (0: rebuild all at once when the horizon ends)")
      ->check(CLI::Range(0.0, 0.999))
      ->capture_default_str();
    c->add_option("--seed", this->Seed, "Random seed of the scene")->capture_default_str();
    c->add_flag("--json", this->Json, "Print JSON");
    return c;
  }

  int run(std::ostream& out, std::ostream&, parallax::Reporter&) override
  {
    if (this->ScenePath.empty() && this->Objects <= 0)
    {
      throw parallax::Error("simulate", "give --objects N or --scene FILE");
    }
    parallax::SimulationOptions options;
    std::unique_ptr<parallax::CollisionScene> scene;
    if (!this->ScenePath.empty())
    {
      scene =
        std::make_unique<parallax::CollisionScene>(parallax::CollisionScene::load(this->ScenePath));
      options = scene->Options;
    }
    options.Objects = scene ? static_cast<int>(scene->Bodies.size()) : this->Objects;
    options.Method = parallax::parseBroadPhase(this->Method);
    options.Schedule = parallax::parseScheduling(this->Schedule);
    options.Verify = this->Verify;
    if (this->Restitution >= 0.0)
    {
      options.Restitution = this->Restitution;
    }
    options.BudgetMs = this->Budget;
    options.DetectionSteps = this->SubSteps;
    options.MaxDetectionSteps = std::max(16, this->SubSteps);
    options.Adaptive = !this->Fixed;
    options.Seed = this->Seed;
    options.Stagger = this->Stagger;
    if (this->KeepBudget && !(this->Budget > 0))
    {
      throw parallax::Error("simulate", "--keep-budget needs --budget-ms");
    }
    options.KeepBudget = this->KeepBudget;
    std::unique_ptr<parallax::CollisionSimulation> simulation =
      scene ? std::make_unique<parallax::CollisionSimulation>(scene->Bodies, scene->World, options)
            : std::make_unique<parallax::CollisionSimulation>(options);
    const auto frames = simulation->run(this->Frames);
    const auto s = parallax::CollisionSimulation::summarize(frames, this->Budget);
    if (this->Json)
    {
      nlohmann::json j = { { "objects", options.Objects },
        { "scene", this->ScenePath.empty() ? nlohmann::json() : nlohmann::json(this->ScenePath) },
        { "broadphase", this->Method },
        { "scheduling", this->Schedule },
        { "restitution", options.Restitution },
        { "budget_ms", this->Budget > 0 ? nlohmann::json(this->Budget) : nlohmann::json() },
        { "keep_budget", options.KeepBudget },
        { "simulated_time_ratio", s.SimulatedRatio },
        { "simulated_time_ratio_min", s.MinSimulatedRatio },
        { "frames", s.Frames },
        { "frame_ms_median", s.MedianMs },
        { "frame_ms_mean", s.MeanMs },
        { "frame_ms_p95", s.P95Ms },
        { "frame_ms_max", s.MaxMs },
        { "detection_steps_mean", s.MeanDetectionSteps },
        { "candidate_pairs", s.CandidatePairs },
        { "pairs_tested", s.PairsTested },
        { "collisions", s.Collisions },
        { "maybe", s.Maybe },
        { "retested_after_maybe", s.Unstuck },
        { "sent_back_untested", s.Conservative },
        { "bounds_computed", s.BoundUpdates },
        { "queue_rebuilds", simulation->queueStatistics().Rebuilds },
        { "setup_ms", simulation->setupMilliseconds() },
        { "stagger", options.Stagger },
        { "missed", this->Verify ? nlohmann::json(s.Missed) : nlohmann::json() },
        { "frame_cpu_ms_median", s.MedianCpuMs },
        { "frame_cpu_ms_max", s.MaxCpuMs },
        { "frames_over_budget", s.OverBudget },
        { "frames_over_budget_cpu", s.OverBudgetCpu },
        { "detection_ms_median", s.MedianDetectionMs },
        { "detection_cpu_ms_median", s.MedianDetectionCpuMs },
        { "detection_cpu_ms_max", s.MaxDetectionCpuMs },
        { "motion_cpu_ms_median", s.MedianMotionCpuMs },
        { "detection_over_budget", s.OverBudgetDetection },
        { "detection_over_budget_cpu", s.OverBudgetDetectionCpu },
        { "culled_by_spheres", s.Culled },
        { "swept_interrupted", s.Interrupted },
        { "horizon_renewals", s.Refreshes } };
      out << j.dump(2) << '\n';
      return 0;
    }
    out << std::fixed << std::setprecision(3);
    out << "objects: " << options.Objects;
    if (scene)
    {
      out << " (" << this->ScenePath << ")";
    }
    out << "\nbroad phase: " << this->Method << "\nscheduling: " << this->Schedule << "\nbudget: ";
    if (this->Budget > 0)
    {
      out << this->Budget << " ms" << (options.KeepBudget ? " (kept: the simulation may slow)" : "")
          << '\n';
    }
    else
    {
      out << "none (exact)\n";
    }
    out << "frames: " << s.Frames << " (mean " << s.MeanDetectionSteps << " detection steps each)\n"
        << "frame ms: median " << s.MedianMs << ", mean " << s.MeanMs << ", p95 " << s.P95Ms
        << ", max " << s.MaxMs << " (CPU time: median " << s.MedianCpuMs << ", max " << s.MaxCpuMs
        << ")\n"
        << "candidate pairs: " << s.CandidatePairs << "\npairs tested: " << s.PairsTested
        << "\ncollisions found: " << s.Collisions << " (still maybe at the deadline: " << s.Maybe
        << ")\npairs sent back untested after the deadline: " << s.Conservative
        << "\nspace-time bounds computed: " << s.BoundUpdates
        << " (queue rebuilds: " << simulation->queueStatistics().Rebuilds
        << ", the first one at setup, " << simulation->setupMilliseconds() << " ms)\n";
    if (this->Verify)
    {
      out << "verify: collisions among pairs not examined: " << s.Missed << '\n';
    }
    out << "detection ms (frame minus motion integration): median " << s.MedianDetectionMs
        << " (CPU: median " << s.MedianDetectionCpuMs << ", max " << s.MaxDetectionCpuMs
        << "); motion CPU ms median " << s.MedianMotionCpuMs << "\npairs culled by bounding "
        << "spheres: " << s.Culled << "; swept tests interrupted: " << s.Interrupted
        << "; horizon boxes renewed one by one: " << s.Refreshes << '\n';
    if (this->Budget > 0)
    {
      out << "simulated time: " << 100.0 * s.SimulatedRatio << " % of real time (slowest frame "
          << 100.0 * s.MinSimulatedRatio << " %)\n";
      out << "frames over 1.1 x budget: " << s.OverBudget << " (by CPU time: " << s.OverBudgetCpu
          << "); detection over 1.1 x budget: " << s.OverBudgetDetection
          << " (by CPU time: " << s.OverBudgetDetectionCpu << ")\n";
    }
    return 0;
  }

private:
  int Objects = 0;
  std::string ScenePath;
  std::string Schedule = "queue";
  double Restitution = -1.0;
  bool Verify = false;
  std::string Method = "grid";
  double Budget = 0.0;
  bool KeepBudget = false;
  int Frames = 60;
  int SubSteps = 2;
  bool Fixed = false;
  double Stagger = 0.9;
  unsigned Seed = 1;
  bool Json = false;
};

const bool registered =
  parallax::registerCliCommand([] { return std::make_unique<SimulateCommand>(); });
} // namespace
