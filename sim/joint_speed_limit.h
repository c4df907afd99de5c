// The speed stop of one arm joint: two unilateral velocity rows that keep |q̇| <= the joint's Table 1
// speed, as btMultiBodyJointLimitConstraint keeps q in its range. The joint's motor is bounded by its
// effort (URDF), so without the stop a saturated joint is driven past its speed by what the motor cannot
// hold: its neighbours' reactions when several joints reverse at once, or a finger pressed onto the table.
// SpeedLimitSolver (speed_limit_solver.h) solves these rows; they are not added to the world. Internal to
// sim/: includes Bullet.
#pragma once

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraint.h>

namespace vsgrasp::sim {

class JointSpeedLimit : public btMultiBodyConstraint {
 public:
  /// `link`: the Bullet link of a revolute or prismatic joint; `max_speed` > 0 [rad/s or m/s]. The rows'
  /// impulse bound is Bullet's default for multibody constraints (100 per step, as the range stops have).
  JointSpeedLimit(btMultiBody* body, int link, double max_speed);

  void finalizeMultiDof() override;
  int getIslandIdA() const override;
  int getIslandIdB() const override;
  /// Row 0 holds q̇ >= -max_speed, row 1 q̇ <= max_speed.
  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override;
  void debugDraw(btIDebugDraw*) override {}

  double max_speed() const { return max_speed_; }

 private:
  double max_speed_;
};

}  // namespace vsgrasp::sim
