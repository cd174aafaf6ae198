// SPDX-License-Identifier: BSD-3-Clause
// A stand-in for an IKFast-generated solver library, for the tests of the IKFast plugin. It
// exposes the IKFast C API and declares the ikfast.h classes itself, as generated code does,
// so it checks the plugin against that interface rather than against the plugin's own header.
//
// Robot: the bundled arm7 (data/robots/arm7), base arm7_link_0 -> tip arm7_link_ee, a 7-DOF
// S-R-S arm with joint 3 as IKFast's free parameter:
//   T = Tz(0.15) Rz(q1) Tz(0.19) Ry(q2) Tz(0.2) Rz(q3) Tz(0.2) Ry(q4) Tz(0.2) Rz(q5) Tz(0.2)
//       Ry(q6) Tz(0.081) Rz(q7) Tz(0.045)
// Closed form for a given q3: the wrist centre W (joint 6) is the tip minus 0.126 along its z
// axis; |W - S| (S the shoulder, joint 2) fixes the elbow q4 (two signs); the height of W - S
// after Rz(q1) fixes q2 (two roots); its heading fixes q1; the wrist rotation is a ZYZ Euler
// triple (two branches, or one family with q5 free when q6 = 0 or pi). Up to 8 solutions.
//
// Build variants (compile definitions):
//   REULEAUX_TEST_IKFAST_NEW_LAYOUT  the 0x1000004c interface (per-joint records with a virtual
//                                    Print(), GetFreeIndices), else the IKFast 61 interface;
//   REULEAUX_TEST_IKFAST_MISLABELLED  with the new interface, reports version 61 all the same;
//   REULEAUX_TEST_IKFAST_NO_COMPUTE_IK  exports ComputeIk under another name (a broken library).

#include <Eigen/Geometry>

#include <cmath>
#include <cstddef>
#include <vector>

// NOLINTBEGIN(readability-identifier-naming): the names are IKFast's.
namespace ikfast {

template <typename T>
class IkSingleDOFSolutionBase {
 public:
#ifdef REULEAUX_TEST_IKFAST_NEW_LAYOUT
  IkSingleDOFSolutionBase() = default;
  IkSingleDOFSolutionBase(const IkSingleDOFSolutionBase&) = default;
  IkSingleDOFSolutionBase& operator=(const IkSingleDOFSolutionBase&) = default;
  IkSingleDOFSolutionBase(IkSingleDOFSolutionBase&&) = default;
  IkSingleDOFSolutionBase& operator=(IkSingleDOFSolutionBase&&) = default;
  virtual ~IkSingleDOFSolutionBase() = default;
  virtual void Print() const {}
#endif
  T fmul = 0;
  T foffset = 0;
  signed char freeind = -1;
  unsigned char jointtype = 0x01;
  unsigned char maxsolutions = 1;
  unsigned char indices[5] = {0xFF, 0xFF, 0xFF, 0xFF, 0xFF};
};

template <typename T>
class IkSolutionBase {
 public:
  IkSolutionBase() = default;
  IkSolutionBase(const IkSolutionBase&) = delete;
  IkSolutionBase& operator=(const IkSolutionBase&) = delete;
  IkSolutionBase(IkSolutionBase&&) = delete;
  IkSolutionBase& operator=(IkSolutionBase&&) = delete;
  virtual ~IkSolutionBase() = default;
  virtual void GetSolution(T* solution, const T* freevalues) const = 0;
  virtual void GetSolution(std::vector<T>& solution, const std::vector<T>& freevalues) const = 0;
  virtual const std::vector<int>& GetFree() const = 0;
  virtual int GetDOF() const = 0;
};

template <typename T>
class IkSolutionListBase {
 public:
  IkSolutionListBase() = default;
  IkSolutionListBase(const IkSolutionListBase&) = delete;
  IkSolutionListBase& operator=(const IkSolutionListBase&) = delete;
  IkSolutionListBase(IkSolutionListBase&&) = delete;
  IkSolutionListBase& operator=(IkSolutionListBase&&) = delete;
  virtual ~IkSolutionListBase() = default;
  virtual std::size_t AddSolution(const std::vector<IkSingleDOFSolutionBase<T>>& vinfos,
                                  const std::vector<int>& vfree) = 0;
  virtual const IkSolutionBase<T>& GetSolution(std::size_t index) const = 0;
  virtual std::size_t GetNumSolutions() const = 0;
  virtual void Clear() = 0;
#ifdef REULEAUX_TEST_IKFAST_NEW_LAYOUT
  virtual void Print() const = 0;
#endif
};

}  // namespace ikfast

using IkReal = double;

namespace {

constexpr int kJoints = 7;
constexpr int kFreeJoints[1] = {2};
constexpr double kPi = 3.14159265358979323846;
constexpr double kLink = 0.4;       // shoulder-elbow and elbow-wrist
constexpr double kShoulder = 0.34;  // joint 2 above the base
constexpr double kHand = 0.126;     // wrist centre to tip

Eigen::Matrix3d rot_z(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).matrix(); }
Eigen::Matrix3d rot_y(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).matrix(); }

double wrap(double a) {
  a = std::remainder(a, 2 * kPi);
  return a <= -kPi ? a + 2 * kPi : a;
}

void forward(const IkReal* j, Eigen::Matrix3d& R, Eigen::Vector3d& p) {
  const double heights[kJoints] = {0.15, 0.19, 0.2, 0.2, 0.2, 0.2, 0.081};
  R.setIdentity();
  p.setZero();
  for (int i = 0; i < kJoints; ++i) {
    p += R * Eigen::Vector3d(0, 0, heights[i]);
    R = R * (i % 2 == 0 ? rot_z(j[i]) : rot_y(j[i]));
  }
  p += R * Eigen::Vector3d(0, 0, 0.045);
}

}  // namespace

extern "C" {

int GetNumFreeParameters() { return 1; }
#ifdef REULEAUX_TEST_IKFAST_NEW_LAYOUT
const int* GetFreeIndices() { return kFreeJoints; }
#ifdef REULEAUX_TEST_IKFAST_MISLABELLED
const char* GetIkFastVersion() { return "61"; }
#else
const char* GetIkFastVersion() { return "0x1000004c"; }
#endif
#else
// IKFast 61 returns a non-const pointer; callers only read it.
int* GetFreeParameters() { return const_cast<int*>(kFreeJoints); }
const char* GetIkFastVersion() { return "61"; }
#endif
int GetNumJoints() { return kJoints; }
int GetIkRealSize() { return sizeof(IkReal); }
int GetIkType() { return 0x67000001; }
const char* GetKinematicsHash() { return "reuleaux test solver: arm7"; }

void ComputeFk(const IkReal* j, IkReal* eetrans, IkReal* eerot) {
  Eigen::Matrix3d R;
  Eigen::Vector3d p;
  forward(j, R, p);
  for (int r = 0; r < 3; ++r) {
    eetrans[r] = p[r];
    for (int c = 0; c < 3; ++c) {
      eerot[3 * r + c] = R(r, c);
    }
  }
}

#ifdef REULEAUX_TEST_IKFAST_NO_COMPUTE_IK
#define REULEAUX_TEST_COMPUTE_IK ComputeIkUnderAnotherName
#else
#define REULEAUX_TEST_COMPUTE_IK ComputeIk
#endif
bool REULEAUX_TEST_COMPUTE_IK(const IkReal* eetrans, const IkReal* eerot, const IkReal* pfree,
                              ikfast::IkSolutionListBase<IkReal>& solutions) {
  solutions.Clear();
  Eigen::Matrix3d Rt;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      Rt(r, c) = eerot[3 * r + c];
    }
  }
  const Eigen::Vector3d pt(eetrans[0], eetrans[1], eetrans[2]);
  const double q3 = pfree[0];
  const Eigen::Vector3d d = pt - kHand * Rt.col(2) - Eigen::Vector3d(0, 0, kShoulder);
  const double c4 = d.squaredNorm() / (2 * kLink * kLink) - 1.0;
  if (std::abs(c4) > 1.0) {
    return false;
  }
  std::vector<ikfast::IkSingleDOFSolutionBase<IkReal>> vinfos(kJoints);
  for (double elbow : {1.0, -1.0}) {
    const double q4 = elbow * std::acos(c4);
    const Eigen::Vector3d u =
        Eigen::Vector3d(0, 0, kLink) + rot_z(q3) * rot_y(q4) * Eigen::Vector3d(0, 0, kLink);
    // z of Ry(q2) u is u_z cos q2 - u_x sin q2 = r cos(q2 + phi).
    const double r = std::hypot(u.x(), u.z());
    if (r < 1e-12 || std::abs(d.z() / r) > 1.0) {
      continue;
    }
    const double phi = std::atan2(u.x(), u.z());
    for (double branch : {1.0, -1.0}) {
      const double q2 = branch * std::acos(d.z() / r) - phi;
      const Eigen::Vector3d v = rot_y(q2) * u;
      const double q1 = std::atan2(d.y(), d.x()) - std::atan2(v.y(), v.x());
      const Eigen::Matrix3d R4 = rot_z(q1) * rot_y(q2) * rot_z(q3) * rot_y(q4);
      const Eigen::Matrix3d M = R4.transpose() * Rt;  // = Rz(q5) Ry(q6) Rz(q7)
      const double arm[4] = {q1, q2, q3, q4};
      for (int i = 0; i < 4; ++i) {
        vinfos[static_cast<std::size_t>(i)] = {};
        vinfos[static_cast<std::size_t>(i)].foffset = wrap(arm[i]);
      }
      const double s6 = std::hypot(M(0, 2), M(1, 2));
      if (s6 > 1e-9) {
        for (double wrist : {1.0, -1.0}) {
          vinfos[4] = {};
          vinfos[5] = {};
          vinfos[6] = {};
          vinfos[4].foffset = std::atan2(wrist * M(1, 2), wrist * M(0, 2));
          vinfos[5].foffset = std::atan2(wrist * s6, M(2, 2));
          vinfos[6].foffset = std::atan2(wrist * M(2, 1), -wrist * M(2, 0));
          solutions.AddSolution(vinfos, {});
        }
      } else {
        // Joints 5 and 7 aligned: q5 is the solution's free value, q7 follows it.
        const bool up = M(2, 2) > 0.0;
        vinfos[4] = {};
        vinfos[4].freeind = 0;
        vinfos[4].fmul = 1.0;
        vinfos[4].maxsolutions = 0;
        vinfos[5] = {};
        vinfos[5].foffset = up ? 0.0 : kPi;
        vinfos[6] = {};
        vinfos[6].freeind = 0;
        vinfos[6].fmul = up ? -1.0 : 1.0;
        vinfos[6].foffset = up ? std::atan2(M(1, 0), M(0, 0)) : std::atan2(M(1, 0), -M(0, 0));
        vinfos[6].maxsolutions = 0;
        solutions.AddSolution(vinfos, {4});
      }
    }
  }
  return solutions.GetNumSolutions() > 0;
}

}  // extern "C"
// NOLINTEND(readability-identifier-naming)
