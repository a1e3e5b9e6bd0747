#pragma once
// Randomised batches of grasp scenarios and their statistics per control law
// (visgrasp-cli simulate --batch).
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sim/sim_run.h"

namespace visgrasp {

// How far each run's true world is from the model (simulate --batch --mismatch), drawn per run
// uniformly within +-the bound (docs/simulator.md):
//   none:      the world is the model, 30 frames/s (or the base scenario's), no latency;
//   realistic: focal +-5 %, principal point +-10 px, links +-2 %, mounting pitch +-2 deg,
//              latency 1-3 ticks at 30 frames/s, 5 % of the frames lost;
//   harsh:     twice each of those (latency 2-6 ticks, 10 % lost) at 7.5 frames/s.
// The controller knows the middle of the latency range (behavior.latency), as a measured one.
// The rendered camera's look (simulate --batch --look; by default none in the model's world,
// realistic in a mismatched one) is drawn per run at the same three levels: none leaves the
// scenario's; realistic and harsh draw photos on the floor and the wall (lookPhotos), the
// light's direction and share (harsh: grazing, strongly uneven), highlights.
enum class Mismatch { None, Realistic, Harsh };
const char* mismatchName(Mismatch m);  // "none", "realistic", "harsh"
// The keys a mismatch draws: world.*, sim.frame_rate, behavior.latency.
const std::vector<std::string>& mismatchKeys();
// The render.* keys a look draws.
const std::vector<std::string>& lookKeys();
// The photographs a look draws from: those of visp-images-data that are installed.
const std::vector<std::string>& lookPhotos();

struct BatchOptions {
  int count = 200;
  unsigned seed = 1;
  Mismatch mismatch = Mismatch::None;
  // The rendered camera's look; unset: none in the model's world, else realistic (a harsh world
  // is a harsher robot and timing, not a harsher light: --look harsh adds the grazing light).
  std::optional<Mismatch> look;
  Mismatch lookLevel() const {
    return look.value_or(mismatch == Mismatch::None ? Mismatch::None : Mismatch::Realistic);
  }
  double moving_share = 0.25;   // share of moving targets
  double min_distance = 0.3, max_distance = 2.5;  // camera to target axis at the start, m
  double max_bearing = 0.35;    // |bearing| of the target from the optical axis at the start, rad
  // The operator's --param KEY=VALUE (gains, laws, the latency the controller knows ...): set on
  // every run after its world is drawn, so they reach each run and leave its world as drawn. A
  // key the mismatch or the look draws for the true world (drawnByBatch) is refused.
  std::vector<std::string> params;
};
// Whether `key` is one the batch draws for the true world (mismatchKeys but behavior.latency,
// which is the controller's, and lookKeys): an operator's --param on it would change the world
// the batch draws.
bool drawnByBatch(const std::string& key, const BatchOptions& options);

// N scenarios built on `base` (its robot, camera, gains, camera mode): target distance, bearing,
// side (yaw), a table height the arm can reach, the arm's start anywhere over its range with the
// target in view, for a share of them a sideways motion, and the mismatch's true world.
// Deterministic for options.seed: run i is the same whatever the count beyond it, and its world
// the same whatever options.params. Throws ConfigError for a bad or refused options.params.
std::vector<Scenario> makeBatch(const Scenario& base, const BatchOptions& options);

struct BatchRun {
  int index = 0;  // in the batch
  bool moving = false;
  RunSummary summary;
};

struct LawStats {
  std::string law;
  int runs = 0, grasped = 0;
  int static_runs = 0, static_grasped = 0, moving_runs = 0, moving_grasped = 0;
  double median_time_to_grasp = NAN, p95_time_to_grasp = NAN;  // s, over grasped runs
  double median_overshoot = NAN, max_overshoot = NAN;          // rad
  std::map<std::string, int> failures;                         // outcome -> count
};

LawStats summarizeBatch(const std::string& law, const std::vector<BatchRun>& runs);

}  // namespace visgrasp
