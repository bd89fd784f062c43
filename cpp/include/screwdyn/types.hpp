// Fixed-size linear-algebra types of the 5-DOF model.
//
// The 5-vector order is always [x, y, z, theta, phi] for displacements and
// [fx, fy, fz, mx, my] for loads (SI units: m, rad, N, N m).
#pragma once

#include <Eigen/Dense>

namespace screwdyn {

using Vec5 = Eigen::Matrix<double, 5, 1>;
using Mat5 = Eigen::Matrix<double, 5, 5>;
using Vec10 = Eigen::Matrix<double, 10, 1>;
using Mat10 = Eigen::Matrix<double, 10, 10>;

// Row-major dynamic matrix: results handed to numpy are C-contiguous.
using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

constexpr double kPi = 3.14159265358979323846;

}  // namespace screwdyn
