// Pinocchio's aba (forward dynamics: kinematics + articulated-body algorithm) timed from C++,
// for benches/compare.py. The model is the one Pinocchio's own URDF parser builds from
// resources/servicer.urdf with a free-flyer root; compare.py writes it as text (one joint per
// line: parent, type, placement rotation (9, row-major) and translation (3), mass, centre of mass
// (3), rotational inertia about it (9)) because the wheels ship no urdfdom headers. compare.py
// checks that this model's aba equals the Python one.
//
//   pinocchio_aba MODEL.txt STATE.txt SECONDS   → JSON on stdout
#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/joint-configuration.hpp>
#include <pinocchio/multibody.hpp>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

using namespace pinocchio;

static Model read_model(const char* path) {
  std::ifstream in(path);
  Model model;
  int parent;
  std::string type, name;
  while (in >> name >> parent >> type) {
    Eigen::Matrix3d r, inertia;
    Eigen::Vector3d p, com;
    double mass;
    for (int i = 0; i < 9; ++i) in >> r(i / 3, i % 3);
    for (int i = 0; i < 3; ++i) in >> p[i];
    in >> mass;
    for (int i = 0; i < 3; ++i) in >> com[i];
    for (int i = 0; i < 9; ++i) in >> inertia(i / 3, i % 3);
    SE3 placement(r, p);
    JointIndex id;
    if (type == "FreeFlyer") id = model.addJoint(parent, JointModelFreeFlyer(), placement, name);
    else if (type == "RX") id = model.addJoint(parent, JointModelRX(), placement, name);
    else if (type == "RY") id = model.addJoint(parent, JointModelRY(), placement, name);
    else if (type == "RZ") id = model.addJoint(parent, JointModelRZ(), placement, name);
    else { std::cerr << "unsupported joint type " << type << "\n"; std::exit(2); }
    model.appendBodyToJoint(id, Inertia(mass, com, inertia), SE3::Identity());
  }
  model.gravity.setZero();
  return model;
}

int main(int argc, char** argv) {
  if (argc != 4) { std::cerr << "usage: pinocchio_aba MODEL STATE SECONDS\n"; return 2; }
  Model model = read_model(argv[1]);
  Data data(model);
  std::ifstream st(argv[2]);
  Eigen::VectorXd q(model.nq), v(model.nv), tau(model.nv);
  for (int i = 0; i < model.nq; ++i) st >> q[i];
  for (int i = 0; i < model.nv; ++i) st >> v[i];
  for (int i = 0; i < model.nv; ++i) st >> tau[i];
  aba(model, data, q, v, tau);
  const Eigen::VectorXd ddq = data.ddq;
  // Batches of n calls, n chosen for ~10 ms; the fastest batch is reported (shared machine).
  auto now = [] { return std::chrono::steady_clock::now(); };
  long n = 0;
  auto t0 = now();
  while (std::chrono::duration<double>(now() - t0).count() < 0.01) { aba(model, data, q, v, tau); ++n; }
  double best = 1e30;
  const double budget = std::atof(argv[3]);
  auto start = now();
  while (std::chrono::duration<double>(now() - start).count() < budget) {
    auto t = now();
    for (long i = 0; i < n; ++i) {
      v[0] += 1e-300;  // keeps the calls from being hoisted
      aba(model, data, q, v, tau);
    }
    best = std::min(best, std::chrono::duration<double>(now() - t).count() / n);
  }
  std::cout << std::setprecision(17) << "{\"aba_us\": " << best * 1e6 << ", \"nq\": " << model.nq
            << ", \"nv\": " << model.nv << ", \"ddq\": [";
  for (int i = 0; i < model.nv; ++i) std::cout << (i ? ", " : "") << ddq[i];
  std::cout << "]}\n";
}
