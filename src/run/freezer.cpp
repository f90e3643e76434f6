#include "run/freezer.h"

#include <algorithm>
#include <cmath>

namespace packsim {

namespace {

// Grid coordinates are packed into one key; 2^20 cells per axis is far beyond any container.
constexpr std::int64_t kAxisCells = 1 << 20;

std::int64_t pack(std::int64_t i, std::int64_t j, std::int64_t k) {
  return ((i + kAxisCells / 2) * kAxisCells + (j + kAxisCells / 2)) * kAxisCells + (k + kAxisCells / 2);
}

}  // namespace

Freezer::Freezer(const FreezeSettings& settings) : settings_(settings) {}

std::int64_t Freezer::cell_key(const Eigen::Vector3d& p) const {
  const double c = settings_.thaw_distance_m;
  return pack(std::int64_t(std::floor(p.x() / c)), std::int64_t(std::floor(p.y() / c)),
              std::int64_t(std::floor(p.z() / c)));
}

void Freezer::insert_frozen(int id, const Eigen::Vector3d& p) { frozen_cells_[cell_key(p)].push_back(id); }

void Freezer::erase_frozen(int id, const Eigen::Vector3d& p) {
  auto it = frozen_cells_.find(cell_key(p));
  if (it == frozen_cells_.end()) return;
  auto& ids = it->second;
  ids.erase(std::remove(ids.begin(), ids.end(), id), ids.end());
  if (ids.empty()) frozen_cells_.erase(it);
}

void Freezer::thaw_near(World& world, const std::vector<int>& awake) {
  if (frozen_cells_.empty()) return;
  const double c = settings_.thaw_distance_m, r2 = c * c;
  std::vector<int> to_thaw;
  for (int a : awake) {
    const Eigen::Vector3d p = world.position_m(a);
    const std::int64_t i0 = std::int64_t(std::floor(p.x() / c)), j0 = std::int64_t(std::floor(p.y() / c)),
                       k0 = std::int64_t(std::floor(p.z() / c));
    for (std::int64_t i = i0 - 1; i <= i0 + 1; ++i)
      for (std::int64_t j = j0 - 1; j <= j0 + 1; ++j)
        for (std::int64_t k = k0 - 1; k <= k0 + 1; ++k) {
          auto it = frozen_cells_.find(pack(i, j, k));
          if (it == frozen_cells_.end()) continue;
          for (int f : it->second) {
            if ((world.position_m(f) - p).squaredNorm() < r2) to_thaw.push_back(f);
          }
        }
  }
  // Thaw in id order, so the result does not depend on the grid's iteration order.
  std::sort(to_thaw.begin(), to_thaw.end());
  to_thaw.erase(std::unique(to_thaw.begin(), to_thaw.end()), to_thaw.end());
  for (int f : to_thaw) {
    erase_frozen(f, world.position_m(f));
    world.thaw(f);
    ++thaws_;
  }
}

void Freezer::freeze_far(World& world, const std::vector<int>& awake) {
  const double r2 = settings_.freeze_distance_m * settings_.freeze_distance_m;
  std::vector<Eigen::Vector3d> awake_positions;
  awake_positions.reserve(awake.size());
  for (int a : awake) awake_positions.push_back(world.position_m(a));
  for (BodyId id = 0; id < world.body_count(); ++id) {
    if (world.is_frozen(id) || world.is_awake(id)) continue;
    const Eigen::Vector3d p = world.position_m(id);
    const bool far = std::none_of(awake_positions.begin(), awake_positions.end(),
                                  [&](const Eigen::Vector3d& q) { return (q - p).squaredNorm() < r2; });
    if (!far) continue;
    world.freeze(id);
    insert_frozen(id, p);
    ++freezes_;
  }
}

void Freezer::update(World& world, double t_s, bool force) {
  awake_.clear();
  moving_.clear();
  const double v2 = settings_.moving_speed_m_per_s * settings_.moving_speed_m_per_s;
  for (BodyId id = 0; id < world.body_count(); ++id) {
    if (!world.is_awake(id)) continue;
    awake_.push_back(id);
    if (world.speed2_m2_per_s2(id) > v2) moving_.push_back(id);
  }
  thaw_near(world, moving_);
  if (force || t_s >= next_freeze_s_) {
    // Thawed bodies are awake now; they are not candidates until they sleep again.
    freeze_far(world, awake_);
    next_freeze_s_ = t_s + settings_.interval_s;
  }
}

}  // namespace packsim
