// Bullet's multibody solver plus the arm joints' speed stops (joint_speed_limit.h), solved at the end of
// every solver iteration, after the contacts and their friction. Bullet solves contacts last, so a finger
// pressed into the table would otherwise have the last word and push a wrist joint past its stop (seen at
// 2.5x its speed). The stops are not added to the world: its constraint list, and so the order in which
// Bullet solves the motors, gear and range stops, stays as it was; where no stop is active its rows apply
// nothing and a step is btMultiBodyConstraintSolver's, bit for bit. Internal to sim/: includes Bullet.
#pragma once

#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>

#include <vector>

#include "sim/joint_speed_limit.h"

namespace vsgrasp::sim {

class SpeedLimitSolver : public btMultiBodyConstraintSolver {
 public:
  /// Solves `stop` from the next step on; it must outlive the solver's steps.
  void add_stop(JointSpeedLimit* stop) { stops_.push_back(stop); }

 protected:
  btScalar solveGroupCacheFriendlySetup(btCollisionObject** bodies, int num_bodies,
                                        btPersistentManifold** manifolds, int num_manifolds,
                                        btTypedConstraint** constraints, int num_constraints,
                                        const btContactSolverInfo& info, btIDebugDraw* draw) override;
  btScalar solveGroupCacheFriendlyIterations(btCollisionObject** bodies, int num_bodies,
                                             btPersistentManifold** manifolds, int num_manifolds,
                                             btTypedConstraint** constraints, int num_constraints,
                                             const btContactSolverInfo& info, btIDebugDraw* draw) override;
  btScalar solveGroupCacheFriendlyFinish(btCollisionObject** bodies, int num_bodies,
                                         const btContactSolverInfo& info) override;

 private:
  std::vector<JointSpeedLimit*> stops_;
  btMultiBodyConstraintArray rows_;  // this group's stop rows
};

}  // namespace vsgrasp::sim
