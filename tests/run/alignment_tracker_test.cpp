// Dice over time (run/alignment_tracker.h): a die turned out of the crystal between two
// samples is a "knocked_out" event, turned back a "healed" one; a die that is new at a sample
// makes no event; the files hold one row per sample and per die.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "analysis/packing_analysis.h"
#include "run/alignment_tracker.h"
#include "run/prepare_run.h"
#include "run/run_driver.h"
#include "scenario/scenario_reader.h"
#include "support/test_support.h"

namespace packsim {
namespace {

struct NoOutput : RunObserver {};

size_t line_count(const std::string& text) { return size_t(std::count(text.begin(), text.end(), '\n')); }

class AlignmentTrackerTest : public ::testing::Test {
 protected:
  // Ten lightly rounded dice dropped into the corner end aligned on nodes (tests/run/dice_test.cpp).
  static void SetUpTestSuite() {
    run_ = new PreparedRun(prepare_run(read_scenario(std::string(PACKSIM_SOURCE_DIR) + "/scenarios/corner-dice.toml",
                                                     {{"particles.count", "10"}, {"seed", "1"}, {"particles.rounding", "0.0004"}})));
    NoOutput none;
    settled_ = new Snapshot(run_simulation(*run_, none).final_snapshot);
  }
  static void TearDownTestSuite() {
    delete settled_;
    delete run_;
  }
  static Snapshot at(double t_s, const Snapshot& s) {
    Snapshot copy = s;
    copy.time_s = t_s;
    return copy;
  }
  static PreparedRun* run_;
  static Snapshot* settled_;
};
PreparedRun* AlignmentTrackerTest::run_ = nullptr;
Snapshot* AlignmentTrackerTest::settled_ = nullptr;

TEST_F(AlignmentTrackerTest, ATurnedDieIsKnockedOutAndHealedWhenTurnedBack) {
  test::TempDir dir;
  AlignmentTracker tracker(dir.path(), run_->spec, run_->container, /*resuming=*/false);
  Snapshot nine = *settled_;  // the first nine: the tenth is new at the second sample
  nine.particles.pop_back();
  Snapshot turned = *settled_;
  ParticleRecord& die = turned.particles[4];
  die.orientation = die.orientation * Eigen::Quaterniond(Eigen::AngleAxisd(30.0 * M_PI / 180, Eigen::Vector3d::UnitZ()));

  tracker.on_batch(at(1.0, nine));
  tracker.on_batch(at(2.0, *settled_));
  tracker.on_batch(at(3.0, turned));
  const Snapshot final_packing = at(4.0, *settled_);
  tracker.finish(final_packing, analyze_packing(final_packing, run_->spec, run_->container));

  ASSERT_EQ(tracker.events().size(), 2u);
  const AlignmentEvent& out = tracker.events()[0];
  EXPECT_EQ(out.id, die.id);
  EXPECT_FALSE(out.healed);
  EXPECT_DOUBLE_EQ(out.t_before_s, 2.0);
  EXPECT_DOUBLE_EQ(out.t_after_s, 3.0);
  EXPECT_LT(out.before.misorientation_deg, 5.0);
  EXPECT_NEAR(out.after.misorientation_deg, 30.0, 5.0);  // 30 deg about z, less what it had
  const AlignmentEvent& back = tracker.events()[1];
  EXPECT_EQ(back.id, die.id);
  EXPECT_TRUE(back.healed);
  EXPECT_DOUBLE_EQ(back.t_after_s, 4.0);

  const nlohmann::json j = tracker.summary_json();
  EXPECT_EQ(j["samples"], 4);
  EXPECT_EQ(j["healed_events"], 1);
  EXPECT_EQ(j["knocked_out_events"], 1);
  EXPECT_DOUBLE_EQ(j["in_crystal_fraction"].get<double>(), 1.0);

  // One row per sample; one per die per sample (9 + 10 + 10 + 10); the two events.
  EXPECT_EQ(line_count(test::read_text(dir.file("alignment.csv"))), 1u + 4u);
  EXPECT_EQ(line_count(test::read_text(dir.file("dice_alignment.csv"))), 1u + 39u);
  const std::string healing = test::read_text(dir.file("healing.csv"));
  EXPECT_EQ(line_count(healing), 1u + 2u);
  EXPECT_NE(healing.find(std::to_string(die.id) + ",knocked_out,2,3,"), std::string::npos) << healing;
  EXPECT_NE(healing.find(std::to_string(die.id) + ",healed,3,4,"), std::string::npos) << healing;
}

TEST_F(AlignmentTrackerTest, ADieStillTumblingThatAlignsLaterLandedLateAndHealedNothing) {
  test::TempDir dir;
  AlignmentTracker tracker(dir.path(), run_->spec, run_->container, /*resuming=*/false);
  Snapshot tumbling = *settled_;
  ParticleRecord& die = tumbling.particles.back();
  die.orientation = die.orientation * Eigen::Quaterniond(Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitY()));
  die.speed_m_per_s = 2 * run_->spec.stop.rest_speed_m_per_s.value();
  tracker.on_batch(at(1.0, tumbling));
  tracker.on_batch(at(2.0, *settled_));
  EXPECT_TRUE(tracker.events().empty());
  die.speed_m_per_s = 0;  // the same, at rest: a defect, and its turn back heals it
  tracker.on_batch(at(3.0, tumbling));
  tracker.on_batch(at(4.0, *settled_));
  ASSERT_EQ(tracker.events().size(), 2u);
  EXPECT_TRUE(tracker.events()[1].healed);
}

TEST_F(AlignmentTrackerTest, ResumeCutsTheFilesBackAndReplaysTheEvents) {
  test::TempDir dir;
  Snapshot turned = *settled_;
  turned.particles[2].orientation =
      turned.particles[2].orientation * Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitX()));
  {
    AlignmentTracker whole(dir.path(), run_->spec, run_->container, false);
    whole.on_batch(at(1.0, turned));
    whole.on_batch(at(2.0, *settled_));  // die 3 healed
    whole.on_batch(at(3.0, turned));     // written after the checkpoint at t = 2.5: dropped
  }
  AlignmentTracker resumed(dir.path(), run_->spec, run_->container, /*resuming=*/true);
  resumed.on_resume(0, 2.5);
  ASSERT_EQ(resumed.events().size(), 1u);
  EXPECT_TRUE(resumed.events()[0].healed);
  EXPECT_EQ(line_count(test::read_text(dir.file("alignment.csv"))), 1u + 2u);
  EXPECT_EQ(line_count(test::read_text(dir.file("dice_alignment.csv"))), 1u + 20u);
  resumed.on_batch(at(3.0, *settled_));
  EXPECT_EQ(resumed.events().size(), 1u) << "the state after the replay is that of t = 2";
  EXPECT_EQ(resumed.summary_json()["samples"], 3);
}

}  // namespace
}  // namespace packsim
