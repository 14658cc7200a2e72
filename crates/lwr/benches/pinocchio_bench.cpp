// C++ timing of Pinocchio's algorithms on the LWR4+ (cutter), without the Python binding cost.
// Built and run by `pinocchio_bench.py --cpp`, which writes the model (joint placements and
// inertias read by pin.buildModelFromUrdf from reference/lwr/lwr_mdh.urdf) into lwr_model.hpp.
// Inputs: 64 seeded states in the fixture ranges, cycled; best of R repeats of N calls.
#include <pinocchio/multibody.hpp>
#include <pinocchio/algorithm/joint-configuration.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/algorithm/aba.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <random>
#include <vector>
#include "lwr_model.hpp"

using namespace pinocchio;

template <class T> inline void keep(T const& v) { asm volatile("" : : "g"(&v) : "memory"); }

template <class F> double best_ns(F f, int n = 4000, int r = 300) {
  double best = 1e300;
  for (int k = 0; k < r; ++k) {
    auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < n; ++i) f(i & 63);
    auto t1 = std::chrono::steady_clock::now();
    best = std::min(best, std::chrono::duration<double, std::nano>(t1 - t0).count() / n);
  }
  return best;
}

int main(int argc, char** argv) {
  Model model;
  build_lwr_model(model);
  Data data(model);
  const FrameIndex fid = model.getFrameId("tool");
  std::mt19937_64 gen(20130603);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Eigen::VectorXd> q(64), v(64), a(64), tau(64);
  for (int i = 0; i < 64; ++i) {
    q[i].resize(7); v[i].resize(7); a[i].resize(7); tau[i].resize(7);
    for (int j = 0; j < 7; ++j) {
      q[i][j] = 0.8 * model.upperPositionLimit[j] * u(gen);
      v[i][j] = 0.5 * model.velocityLimit[j] * u(gen);
      a[i][j] = 5.0 * u(gen);
      tau[i][j] = 0.3 * model.effortLimit[j] * u(gen);
    }
  }
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(7);
  {  // Same model as the fixtures? ABA on cutter_random_00.
    Eigen::VectorXd cq(7), cv(7), ct(7);
    for (int j = 0; j < 7; ++j) { cq[j] = CHECK_Q[j]; cv[j] = CHECK_QD[j]; ct[j] = CHECK_TAU[j]; }
    aba(model, data, cq, cv, ct);
    double err = 0, nrm = 0;
    for (int j = 0; j < 7; ++j) { err = std::max(err, std::abs(data.ddq[j] - CHECK_QDD_ABA[j])); nrm = std::max(nrm, std::abs(CHECK_QDD_ABA[j])); }
    if (!(err <= 1e-9 * nrm)) { std::fprintf(stderr, "model check failed: ABA differs from fixtures by %g\n", err); return 2; }
  }
  Data::Matrix6x J(6, 7);
  if (argc == 3) {  // run one algorithm COUNT times (instruction counting under valgrind)
    const std::string algo = argv[1];
    const long n = std::atol(argv[2]);
    for (long k = 0; k < n; ++k) {
      const int i = k & 63;
      if (algo == "fk") { forwardKinematics(model, data, q[i]); keep(data.oMi[7]); }
      else if (algo == "fk_jacobian") { J.setZero(); computeFrameJacobian(model, data, q[i], fid, LOCAL_WORLD_ALIGNED, J); keep(J); }
      else if (algo == "jdot_qd") { forwardKinematics(model, data, q[i], v[i], z); auto acc = getFrameClassicalAcceleration(model, data, fid, LOCAL_WORLD_ALIGNED); keep(acc); }
      else if (algo == "crba") { crba(model, data, q[i], Convention::WORLD); keep(data.M); }
      else if (algo == "rnea") { rnea(model, data, q[i], v[i], a[i]); keep(data.tau); }
      else if (algo == "nle") { nonLinearEffects(model, data, q[i], v[i]); keep(data.nle); }
      else if (algo == "gravity") { computeGeneralizedGravity(model, data, q[i]); keep(data.g); }
      else if (algo == "aba") { aba(model, data, q[i], v[i], tau[i], Convention::WORLD); keep(data.ddq); }
      else { keep(q[i]); }
    }
    return 0;
  }
  std::printf("{\n");
  std::printf(" \"fk\": %.1f,\n", best_ns([&](int i) { forwardKinematics(model, data, q[i]); keep(data.oMi[7]); }));
  std::printf(" \"fk_jacobian\": %.1f,\n", best_ns([&](int i) {
    J.setZero();
    computeFrameJacobian(model, data, q[i], fid, LOCAL_WORLD_ALIGNED, J); keep(J); }));
  std::printf(" \"fk_jacobian_joint_jacobians\": %.1f,\n", best_ns([&](int i) {
    computeJointJacobians(model, data, q[i]); J.setZero();
    getFrameJacobian(model, data, fid, LOCAL_WORLD_ALIGNED, J); keep(J); }));
  std::printf(" \"jdot_qd\": %.1f,\n", best_ns([&](int i) {
    forwardKinematics(model, data, q[i], v[i], z);
    auto acc = getFrameClassicalAcceleration(model, data, fid, LOCAL_WORLD_ALIGNED); keep(acc); }));
  std::printf(" \"crba\": %.1f,\n", best_ns([&](int i) { crba(model, data, q[i], Convention::WORLD); keep(data.M); }));
  std::printf(" \"crba_local\": %.1f,\n", best_ns([&](int i) { crba(model, data, q[i], Convention::LOCAL); keep(data.M); }));
  std::printf(" \"rnea\": %.1f,\n", best_ns([&](int i) { rnea(model, data, q[i], v[i], a[i]); keep(data.tau); }));
  std::printf(" \"nle\": %.1f,\n", best_ns([&](int i) { nonLinearEffects(model, data, q[i], v[i]); keep(data.nle); }));
  std::printf(" \"gravity\": %.1f,\n", best_ns([&](int i) { computeGeneralizedGravity(model, data, q[i]); keep(data.g); }));
  std::printf(" \"aba\": %.1f,\n", best_ns([&](int i) { aba(model, data, q[i], v[i], tau[i], Convention::WORLD); keep(data.ddq); }));
  std::printf(" \"aba_local\": %.1f\n", best_ns([&](int i) { aba(model, data, q[i], v[i], tau[i], Convention::LOCAL); keep(data.ddq); }));
  std::printf("}\n");
  return 0;
}
