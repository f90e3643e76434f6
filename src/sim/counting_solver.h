// Bullet's sequential-impulse solver, counting the constraint rows it builds, so tests and
// the run summary can show that an effect the scene does not name creates no work.
#pragma once

#include <btBulletDynamicsCommon.h>

#include "sim/world.h"

namespace packsim {

class CountingSolver : public btSequentialImpulseConstraintSolver {
 public:
  // The counters outlive the solver: World rebuilds its engine and keeps counting.
  explicit CountingSolver(SolverCounters& counters) : counters_(counters) {}

  btScalar solveGroupCacheFriendlySetup(btCollisionObject** bodies, int num_bodies,
                                        btPersistentManifold** manifolds, int num_manifolds,
                                        btTypedConstraint** constraints, int num_constraints,
                                        const btContactSolverInfo& info,
                                        btIDebugDraw* debug_drawer) override {
    const btScalar result = btSequentialImpulseConstraintSolver::solveGroupCacheFriendlySetup(
        bodies, num_bodies, manifolds, num_manifolds, constraints, num_constraints, info,
        debug_drawer);
    counters_.contact_rows += m_tmpSolverContactConstraintPool.size();
    counters_.friction_rows += m_tmpSolverContactFrictionConstraintPool.size();
    counters_.rolling_friction_rows += m_tmpSolverContactRollingFrictionConstraintPool.size();
    counters_.solver_calls += 1;
    return result;
  }

  const SolverCounters& counters() const { return counters_; }

 private:
  SolverCounters& counters_;
};

}  // namespace packsim
