#include "scenario/implicit_rules.h"

#include "scenario/number_format.h"

namespace packsim {

std::vector<std::string> implicit_rules(const ScenarioSpec& s) {
  std::vector<std::string> rules;
  // A frozen body is a static collider: it cannot ride a moving wall (run/run_driver.cpp).
  if (freeze_on(s) && s.vibration.amplitude_m) {
    rules.push_back(s.vibration.stop_s
                        ? "solver.freeze: nothing freezes until the walls stop shaking (at the first whole period at or after "
                              "vibration.stop = " + shortest_number(*s.vibration.stop_s) + " s); freezing resumes then"
                        : "solver.freeze: nothing freezes, since the walls shake until the run ends (vibration.stop unset)");
  }
  // Bullet puts no body to sleep that touches an active kinematic wall (run/run_driver.cpp).
  if (s.solver.sleeping && s.vibration.amplitude_m) {
    rules.push_back(s.vibration.stop_s ? "solver.sleeping: nothing sleeps until the walls stop shaking (at the first whole period "
                                             "at or after vibration.stop = " + shortest_number(*s.vibration.stop_s) + " s)"
                                       : "solver.sleeping: nothing sleeps, since the walls shake until the run ends");
  }
  return rules;
}

}  // namespace packsim
