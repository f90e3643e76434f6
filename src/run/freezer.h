// Freezer: keeps the work of a growing pile where things move. A sleeping body with no awake
// body within `freeze_distance` is frozen (World::freeze: a static collider that joins no
// island); a frozen body with a moving body (awake and faster than `moving_speed`) within
// `thaw_distance` is thawed before the next step. A thawed body starts at rest, so it thaws
// its own neighbours only once it is set moving: no cascade through a resting pile. Without it, every new contact on a pile that is one connected island wakes the whole
// island, and the cost per dropped particle grows with the bed (docs/physics.md).
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

#include "sim/world.h"

namespace packsim {

struct FreezeSettings {
  double freeze_distance_m = 0.015;  // no awake centre closer than this -> may freeze
  double thaw_distance_m = 0.01;     // an awake centre closer than this -> thaw
  double interval_s = 0.05;          // how often sleeping bodies are considered for freezing
  double moving_speed_m_per_s = 0.015;  // an awake body slower than this thaws nothing
};

class Freezer {
 public:
  explicit Freezer(const FreezeSettings& settings);
  // After every step: thaw what awake bodies approach. Every interval (and whenever `force`):
  // freeze sleeping bodies far from every awake one.
  void update(World& world, double t_s, bool force = false);
  std::int64_t freezes() const { return freezes_; }
  std::int64_t thaws() const { return thaws_; }

 private:
  // Uniform grid of frozen body ids; cell edge = thaw distance, so a thaw query reads 27 cells.
  std::int64_t cell_key(const Eigen::Vector3d& p) const;
  void insert_frozen(int id, const Eigen::Vector3d& p);
  void erase_frozen(int id, const Eigen::Vector3d& p);
  void thaw_near(World& world, const std::vector<int>& awake);
  void freeze_far(World& world, const std::vector<int>& awake);

  FreezeSettings settings_;
  double next_freeze_s_ = 0.0;
  std::unordered_map<std::int64_t, std::vector<int>> frozen_cells_;
  std::vector<int> awake_, moving_;  // scratch
  std::int64_t freezes_ = 0, thaws_ = 0;
};

}  // namespace packsim
