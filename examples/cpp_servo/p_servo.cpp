// A plain proportional image-based servo as a vsgrasp servo law: qdot = -lambda J+ (s - s*), with J the
// image Jacobian the grasp stage gives (L cJc at the current features, px/rad), saturated as a whole vector
// at Table 1's joint speeds. The program is the whole vsgrasp command line with one more controller:
//   p_servo run --controller p_servo --scenario .../paper.yaml --episodes 20 --seed 3
#include <vsgrasp/cli_main.h>
#include <vsgrasp/vsgrasp.h>
#include <Eigen/SVD>
#include <algorithm>
#include <memory>

namespace {

class ProportionalServo : public vsgrasp::control::ServoLaw {
 public:
  ProportionalServo(double gain_per_s, const vsgrasp::control::Vector5d& max_speed_radps)
      : gain_(gain_per_s), max_speed_(max_speed_radps) {}

  vsgrasp::control::ServoCommand command(const vsgrasp::control::IbvsOutput& s, double) override {
    vsgrasp::control::ServoCommand c;
    Eigen::Matrix<double, 8, 1> e = Eigen::Matrix<double, 8, 1>::Zero();  // s - s*, px (unused: 0)
    int used = 0;
    for (int i = 0; i < 4; ++i) {
      if (!s.used[i]) continue;
      e.segment<2>(2 * i) = s.features_px[i] - s.reference_px[i];
      ++used;
    }
    if (used < 3) {  // too few corners: give the frame up, the stage re-approaches
      c.kind = vsgrasp::control::ServoCommand::Kind::kFallback;
      return c;
    }
    const Eigen::JacobiSVD<Eigen::Matrix<double, 8, 5>> svd(s.image_jacobian_px,
                                                            Eigen::ComputeThinU | Eigen::ComputeThinV);
    c.qdot_radps = -gain_ * svd.solve(e);
    const double over = (c.qdot_radps.cwiseAbs().array() / max_speed_.array()).maxCoeff();
    if (over > 1.0) c.qdot_radps /= over;  // the direction kept, every joint within Table 1
    return c;
  }
  void pause(double) override {}

 private:
  double gain_;
  vsgrasp::control::Vector5d max_speed_;
};

}  // namespace

int main(int argc, char** argv) {
  vsgrasp::register_servo_law({"p_servo", "1.0", "a plain proportional servo (examples/cpp_servo)"},
                              [](const vsgrasp::ControllerContext& context) {
                                return std::make_unique<ProportionalServo>(5.0,
                                                                           context.arm.max_speed_radps());
                              });
  return vsgrasp::run_cli(argc, argv, "p_servo");
}
