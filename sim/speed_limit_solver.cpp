#include "sim/speed_limit_solver.h"

#include <algorithm>

namespace vsgrasp::sim {

// after Bullet's set-up: the rows of the stops whose multibody is in this group (Bullet gave it a
// velocity slot, its companion id, for its motors' rows)
btScalar SpeedLimitSolver::solveGroupCacheFriendlySetup(btCollisionObject** bodies, int num_bodies,
                                                        btPersistentManifold** manifolds, int num_manifolds,
                                                        btTypedConstraint** constraints, int num_constraints,
                                                        const btContactSolverInfo& info, btIDebugDraw* draw) {
  const btScalar r = btMultiBodyConstraintSolver::solveGroupCacheFriendlySetup(
      bodies, num_bodies, manifolds, num_manifolds, constraints, num_constraints, info, draw);
  rows_.resize(0);
  for (JointSpeedLimit* stop : stops_) {
    if (stop->getMultiBodyA()->getCompanionId() >= 0) stop->createConstraintRows(rows_, m_data, info);
  }
  return r;
}

// Bullet's iterations, then the stops alone, in passes until none changes its impulse: they have the last
// word over motors, contacts and friction. The rows of different joints are coupled through the arm's
// inertia, hence the passes (at most kMaxPasses; two or three in the measured cases).
btScalar SpeedLimitSolver::solveGroupCacheFriendlyIterations(
    btCollisionObject** bodies, int num_bodies, btPersistentManifold** manifolds, int num_manifolds,
    btTypedConstraint** constraints, int num_constraints, const btContactSolverInfo& info,
    btIDebugDraw* draw) {
  btScalar residual = btMultiBodyConstraintSolver::solveGroupCacheFriendlyIterations(
      bodies, num_bodies, manifolds, num_manifolds, constraints, num_constraints, info, draw);
  constexpr int kMaxPasses = 20;
  for (int pass = 0; pass < kMaxPasses; ++pass) {
    btScalar changed = 0;
    for (int i = 0; i < rows_.size(); ++i) {
      const btScalar r = resolveSingleConstraintRowGeneric(rows_[i]);
      changed = std::max(changed, r * r);
      rows_[i].m_multiBodyA->setPosUpdated(false);
    }
    residual = std::max(residual, changed);
    if (changed == 0) break;
  }
  return residual;
}

// the stops' impulses, for getAppliedImpulse() (Bullet's write-back covers only its own rows)
btScalar SpeedLimitSolver::solveGroupCacheFriendlyFinish(btCollisionObject** bodies, int num_bodies,
                                                         const btContactSolverInfo& info) {
  for (int i = 0; i < rows_.size(); ++i)
    rows_[i].m_orgConstraint->internalSetAppliedImpulse(rows_[i].m_orgDofIndex, rows_[i].m_appliedImpulse);
  rows_.resize(0);
  return btMultiBodyConstraintSolver::solveGroupCacheFriendlyFinish(bodies, num_bodies, info);
}

}  // namespace vsgrasp::sim
