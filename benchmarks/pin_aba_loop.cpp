// Pinocchio's ABA in a C++ loop, for benchmarks/bench_peers.py (built there against the headers the
// `pin` wheel ships, with Eigen's headers from the system: apt-get install libeigen3-dev).
// Usage: pin_aba_loop MODEL.txt STATES.txt REPEAT, with MODEL.txt one line per joint
//   "parent type R(9, row-major) p(3) mass lever(3) I(xx xy xz yy yz zz)"
// (type: Pinocchio's joint name without "JointModel": RX RY RZ PX PY PZ RUBX RUBY RUBZ FreeFlyer)
// as bench_peers.py writes it from a pinocchio.Model, and STATES.txt lines "q_1 .. q_nq v_1 .. v_nv".
// Prints the best rate (ABA calls per CPU second) and the sum of the first accelerations (a check).
#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/multibody.hpp>

#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

int main(int argc, char **argv)
{
    if (argc != 4) {
        std::cerr << "usage: pin_aba_loop MODEL.txt STATES.txt REPEAT\n";
        return 2;
    }
    pinocchio::Model model;
    std::ifstream min(argv[1]);
    int parent;
    std::string type;
    while (min >> parent >> type) {
        Eigen::Matrix3d R;
        Eigen::Vector3d p, c;
        double m, I[6];
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) min >> R(i, j);
        min >> p[0] >> p[1] >> p[2] >> m >> c[0] >> c[1] >> c[2];
        for (double &x : I) min >> x;
        const pinocchio::SE3 placement(R, p);
        const std::string name = "j" + std::to_string(model.njoints);
        pinocchio::JointIndex id;
        if (type == "FreeFlyer") id = model.addJoint(parent, pinocchio::JointModelFreeFlyer(), placement, name);
        else if (type == "RX") id = model.addJoint(parent, pinocchio::JointModelRX(), placement, name);
        else if (type == "RY") id = model.addJoint(parent, pinocchio::JointModelRY(), placement, name);
        else if (type == "RZ") id = model.addJoint(parent, pinocchio::JointModelRZ(), placement, name);
        else if (type == "PX") id = model.addJoint(parent, pinocchio::JointModelPX(), placement, name);
        else if (type == "PY") id = model.addJoint(parent, pinocchio::JointModelPY(), placement, name);
        else if (type == "PZ") id = model.addJoint(parent, pinocchio::JointModelPZ(), placement, name);
        else if (type == "RUBX") id = model.addJoint(parent, pinocchio::JointModelRUBX(), placement, name);
        else if (type == "RUBY") id = model.addJoint(parent, pinocchio::JointModelRUBY(), placement, name);
        else if (type == "RUBZ") id = model.addJoint(parent, pinocchio::JointModelRUBZ(), placement, name);
        else {
            std::cerr << "pin_aba_loop: joint type " << type << " is not read here\n";
            return 2;
        }
        Eigen::Matrix3d J;
        J << I[0], I[1], I[2], I[1], I[3], I[4], I[2], I[4], I[5];
        model.appendBodyToJoint(id, pinocchio::Inertia(m, c, J), pinocchio::SE3::Identity());
    }
    std::ifstream gin(argv[1] + std::string(".gravity"));
    gin >> model.gravity.linear()[0] >> model.gravity.linear()[1] >> model.gravity.linear()[2];
    pinocchio::Data data(model);
    std::ifstream in(argv[2]);
    std::vector<Eigen::VectorXd> qs, vs;
    for (;;) {
        Eigen::VectorXd q(model.nq), v(model.nv);
        for (int i = 0; i < model.nq; ++i) in >> q[i];
        for (int i = 0; i < model.nv; ++i) in >> v[i];
        if (!in) break;
        qs.push_back(q);
        vs.push_back(v);
    }
    const Eigen::VectorXd tau = Eigen::VectorXd::Zero(model.nv);
    const int repeat = std::atoi(argv[3]);
    double best = 1e300, sink = 0.0;
    for (int r = 0; r < repeat; ++r) {
        const std::clock_t c0 = std::clock();
        for (std::size_t k = 0; k < qs.size(); ++k) sink += pinocchio::aba(model, data, qs[k], vs[k], tau)[0];
        const double s = double(std::clock() - c0) / CLOCKS_PER_SEC;
        if (s < best) best = s;
    }
    std::cout << double(qs.size()) / best << " " << sink << "\n";
    return 0;
}
