// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/robot/ik_ikfast.hpp"

#include "reuleaux/core/error.hpp"
#include "reuleaux/robot/kinematics.hpp"

#include "ikfast_abi.hpp"
#include <dlfcn.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

namespace reuleaux {
namespace {

namespace abi = detail::ikfast;

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

struct DlClose {
  void operator()(void* handle) const noexcept { dlclose(handle); }
};
using LibraryHandle = std::unique_ptr<void, DlClose>;

/// One solution as the library reported it: joint i = fmul_i * free[freeind_i] + foffset_i.
class StoredSolution final : public abi::SolutionBase {
 public:
  template <typename SingleDof>
  void assign(const std::vector<SingleDof>& vinfos, const std::vector<int>& vfree) {
    fmul_.resize(vinfos.size());
    foffset_.resize(vinfos.size());
    freeind_.resize(vinfos.size());
    for (std::size_t i = 0; i < vinfos.size(); ++i) {
      fmul_[i] = vinfos[i].fmul;
      foffset_[i] = vinfos[i].foffset;
      freeind_[i] = vinfos[i].freeind;
    }
    free_ = vfree;
  }

  /// As ikfast.h: joints driven by a free value are wrapped into (-pi, pi].
  void GetSolution(double* solution, const double* freevalues) const override {
    for (std::size_t i = 0; i < foffset_.size(); ++i) {
      if (freeind_[i] < 0 || freevalues == nullptr) {
        solution[i] = foffset_[i];
      } else {
        double v = freevalues[freeind_[i]] * fmul_[i] + foffset_[i];
        v = std::remainder(v, kTwoPi);
        solution[i] = v <= -kPi ? v + kTwoPi : v;
      }
    }
  }
  void GetSolution(std::vector<double>& solution,
                   const std::vector<double>& freevalues) const override {
    solution.resize(foffset_.size());
    GetSolution(solution.data(), freevalues.empty() ? nullptr : freevalues.data());
  }
  [[nodiscard]] const std::vector<int>& GetFree() const override { return free_; }
  [[nodiscard]] int GetDOF() const override { return static_cast<int>(foffset_.size()); }

 private:
  std::vector<double> fmul_;
  std::vector<double> foffset_;
  std::vector<signed char> freeind_;
  std::vector<int> free_;
};

/// Our implementation of ikfast::IkSolutionListBase; its storage is kept between calls.
template <typename SingleDof>
class SolutionList final : public abi::SolutionListBase<SingleDof> {
 public:
  explicit SolutionList(std::size_t dof) : dof_(dof) {}

  std::size_t AddSolution(const std::vector<SingleDof>& vinfos,
                          const std::vector<int>& vfree) override {
    if (vinfos.size() != dof_) {
      // The library's records have another size than SingleDof: the layout guess is wrong.
      layout_mismatch_ = true;
      return count_;
    }
    if (count_ == solutions_.size()) {
      solutions_.push_back(std::make_unique<StoredSolution>());
    }
    solutions_[count_]->assign(vinfos, vfree);
    return count_++;
  }
  [[nodiscard]] const abi::SolutionBase& GetSolution(std::size_t index) const override {
    return *solutions_.at(index);
  }
  [[nodiscard]] std::size_t GetNumSolutions() const override { return count_; }
  void Clear() override { count_ = 0; }

  [[nodiscard]] bool layout_mismatch() const noexcept { return layout_mismatch_; }
  void reset() noexcept {
    count_ = 0;
    layout_mismatch_ = false;
  }

 private:
  std::size_t dof_;
  std::vector<std::unique_ptr<StoredSolution>> solutions_;
  std::size_t count_ = 0;
  bool layout_mismatch_ = false;
};

struct IkfastWorkspace final : IkWorkspace {
  explicit IkfastWorkspace(const KinematicChain& chain)
      : plain(chain.dof()),
        with_vptr(chain.dof()),
        kin(chain),
        q(static_cast<Eigen::Index>(chain.dof())),
        joints(chain.dof()) {}

  SolutionList<abi::SingleDofPlain> plain;
  SolutionList<abi::SingleDofWithVptr> with_vptr;
  KinematicsWorkspace kin;
  JointVector q;
  std::vector<double> joints;
  std::vector<double> pfree;
  std::vector<double> solution_free;
  std::vector<int> digits;
  std::vector<int> solution_digits;
};

/// Row-major rotation and translation, as IKFast takes them.
struct IkfastPose {
  std::array<double, 3> trans{};
  std::array<double, 9> rot{};
};

IkfastPose to_ikfast(const Pose& T) noexcept {
  IkfastPose p;
  for (int r = 0; r < 3; ++r) {
    p.trans[static_cast<std::size_t>(r)] = T.translation()[r];
    for (int c = 0; c < 3; ++c) {
      p.rot[static_cast<std::size_t>(3 * r + c)] = T.linear()(r, c);
    }
  }
  return p;
}

Pose from_ikfast(const std::array<double, 3>& trans, const std::array<double, 9>& rot) noexcept {
  Pose T = Pose::Identity();
  for (int r = 0; r < 3; ++r) {
    T.translation()[r] = trans[static_cast<std::size_t>(r)];
    for (int c = 0; c < 3; ++c) {
      T.linear()(r, c) = rot[static_cast<std::size_t>(3 * r + c)];
    }
  }
  return T;
}

double rotation_angle(const Eigen::Matrix3d& R) noexcept {
  return std::acos(std::clamp((R.trace() - 1.0) / 2.0, -1.0, 1.0));
}

/// `count` values evenly spaced over [lo, hi], both ends included (the middle when count == 1).
double grid_value(double lo, double hi, int k, int count) noexcept {
  return count == 1 ? (lo + hi) / 2.0 : lo + (hi - lo) * k / (count - 1);
}

class IkfastSolver final : public IkSolver {
 public:
  IkfastSolver(const KinematicChain& chain, const std::filesystem::path& library,
               const IkfastOptions& options)
      : chain_(chain), options_(options), file_(library.string()) {
    if (options.free_joint_samples < 1) {
      throw Error(file_ + ": IKFast option free_joint_samples must be >= 1, got " +
                  std::to_string(options.free_joint_samples));
    }
    if (!(options.tolerance > 0.0)) {
      std::ostringstream msg;
      msg << file_ << ": IKFast option tolerance must be > 0, got " << options.tolerance;
      throw Error(msg.str());
    }
    std::error_code ec;
    if (!std::filesystem::is_regular_file(library, ec)) {
      throw Error(file_ + ": IKFast solver library not found");
    }
    dlerror();
    handle_.reset(dlopen(library.c_str(), RTLD_NOW | RTLD_LOCAL));
    if (!handle_) {
      const char* why = dlerror();
      throw Error(file_ + ": cannot load the IKFast solver as a shared library: " +
                  (why ? why : "unknown error"));
    }
    compute_ik_ = symbol("ComputeIk");
    compute_fk_ = reinterpret_cast<abi::ComputeFkFn>(symbol("ComputeFk"));
    const auto num_joints = reinterpret_cast<abi::GetIntFn>(symbol("GetNumJoints"));
    const auto num_free = reinterpret_cast<abi::GetIntFn>(symbol("GetNumFreeParameters"));
    const auto real_size = reinterpret_cast<abi::GetIntFn>(symbol("GetIkRealSize"));
    const auto ik_type = reinterpret_cast<abi::GetIntFn>(symbol("GetIkType"));
    const auto version = reinterpret_cast<abi::GetStringFn>(symbol("GetIkFastVersion"));

    if (real_size() != static_cast<int>(sizeof(double))) {
      throw Error(file_ + ": the IKFast solver computes with " + std::to_string(real_size()) +
                  "-byte reals (GetIkRealSize); only double (8 bytes) is supported");
    }
    if (ik_type() != abi::kIkTypeTransform6D) {
      std::ostringstream msg;
      msg << file_ << ": the IKFast solver is of IK type 0x" << std::hex << ik_type()
          << " (GetIkType); only 6-D transform solvers (Transform6D, 0x67000001) are supported";
      throw Error(msg.str());
    }
    if (num_joints() != static_cast<int>(chain_.dof())) {
      throw Error(file_ + ": the IKFast solver has " + std::to_string(num_joints()) +
                  " joints (GetNumJoints) but the chain '" + chain_.base_link() + "' -> '" +
                  chain_.tip_link() + "' has " + std::to_string(chain_.dof()));
    }
    load_free_indices(num_free());
    version_ = version() ? version() : "";
    // IKFast 0x10000048 and later report versions with the 0x10000000 bit set; IKFast 61 and
    // older report small numbers. The probe below corrects a wrong guess.
    vptr_layout_ = std::strtoll(version_.c_str(), nullptr, 0) >= 0x10000000LL;
    check_frames_and_layout();
  }

  [[nodiscard]] std::string_view name() const noexcept override { return "ikfast"; }
  [[nodiscard]] std::size_t dof() const noexcept override { return chain_.dof(); }
  [[nodiscard]] bool exhaustive() const noexcept override { return free_.empty(); }
  [[nodiscard]] bool closed_form() const noexcept override { return true; }
  [[nodiscard]] std::unique_ptr<IkWorkspace> make_workspace() const override {
    return std::make_unique<IkfastWorkspace>(chain_);
  }

  void solve(const Pose& T_base_tool, IkWorkspace& workspace, IkResult& result) const override {
    auto& ws = dynamic_cast<IkfastWorkspace&>(workspace);
    result.reset(chain_.dof());
    const IkfastPose target = to_ikfast(T_base_tool * chain_.tool_offset().inverse());
    const int m = options_.free_joint_samples;
    ws.pfree.assign(free_.size(), 0.0);
    ws.digits.assign(free_.size(), 0);
    while (true) {
      for (std::size_t k = 0; k < free_.size(); ++k) {
        const auto j = static_cast<Eigen::Index>(free_[k]);
        ws.pfree[k] =
            grid_value(chain_.lower_limits()[j], chain_.upper_limits()[j], ws.digits[k], m);
      }
      if (vptr_layout_) {
        collect(ws.with_vptr, target, T_base_tool, ws, result);
      } else {
        collect(ws.plain, target, T_base_tool, ws, result);
      }
      if (!next_combination(ws.digits, m)) {
        break;
      }
    }
    if (result.count == 0) {
      result.status = free_.empty() ? IkStatus::NoSolution : IkStatus::NotConverged;
    }
  }

 private:
  void* symbol(const char* name) const {
    dlerror();
    void* s = dlsym(handle_.get(), name);
    if (s == nullptr) {
      throw Error(file_ + ": the IKFast solver library has no symbol '" + name +
                  "' (IKFast solvers export it when compiled with IKFAST_CLIBRARY)");
    }
    return s;
  }

  void load_free_indices(int count) {
    if (count < 0 || count > static_cast<int>(chain_.dof())) {
      throw Error(file_ + ": the IKFast solver reports " + std::to_string(count) +
                  " free parameters (GetNumFreeParameters)");
    }
    if (count == 0) {
      return;
    }
    // Older IKFast exports GetFreeParameters, 0x1000004c exports GetFreeIndices.
    void* s = dlsym(handle_.get(), "GetFreeParameters");
    if (s == nullptr) {
      s = dlsym(handle_.get(), "GetFreeIndices");
    }
    if (s == nullptr) {
      throw Error(file_ + ": the IKFast solver has " + std::to_string(count) +
                  " free parameters but no symbol 'GetFreeParameters' or 'GetFreeIndices'");
    }
    const int* indices = reinterpret_cast<abi::GetIndicesFn>(s)();
    for (int k = 0; k < count; ++k) {
      const int j = indices[k];
      if (j < 0 || j >= static_cast<int>(chain_.dof()) ||
          std::find(free_.begin(), free_.end(), j) != free_.end()) {
        throw Error(file_ + ": the IKFast solver names free joint index " + std::to_string(j) +
                    " (GetFreeParameters), outside the chain's " + std::to_string(chain_.dof()) +
                    " joints or repeated");
      }
      free_.push_back(j);
    }
  }

  template <typename SingleDof>
  bool call_ik(SolutionList<SingleDof>& list, const IkfastPose& target, const double* pfree) const {
    list.reset();
    const auto fn = reinterpret_cast<abi::ComputeIkFn<SingleDof>>(compute_ik_);
    return fn(target.trans.data(), target.rot.data(), pfree, list);
  }

  /// Runs ComputeIk for ws.pfree and adds every reported solution (its own free joints sampled)
  /// that reaches the target within the limits.
  template <typename SingleDof>
  void collect(SolutionList<SingleDof>& list, const IkfastPose& target, const Pose& T_base_tool,
               IkfastWorkspace& ws, IkResult& result) const {
    (void)call_ik(list, target, ws.pfree.empty() ? nullptr : ws.pfree.data());
    const int m = options_.free_joint_samples;
    for (std::size_t s = 0; s < list.GetNumSolutions(); ++s) {
      const abi::SolutionBase& solution = list.GetSolution(s);
      const std::size_t own_free = solution.GetFree().size();
      ws.solution_free.assign(own_free, 0.0);
      std::vector<int>& digits = ws.solution_digits;
      digits.assign(own_free, 0);
      while (true) {
        for (std::size_t k = 0; k < own_free; ++k) {
          ws.solution_free[k] = grid_value(-kPi, kPi, digits[k], m);
        }
        solution.GetSolution(ws.joints.data(), own_free == 0 ? nullptr : ws.solution_free.data());
        consider(T_base_tool, ws, result);
        if (!next_combination(digits, m)) {
          break;
        }
      }
    }
  }

  void consider(const Pose& T_base_tool, IkfastWorkspace& ws, IkResult& result) const {
    for (std::size_t i = 0; i < ws.joints.size(); ++i) {
      ws.q[static_cast<Eigen::Index>(i)] = ws.joints[i];
    }
    if (!ws.q.allFinite()) {
      return;
    }
    const Pose T = forward_kinematics(chain_, ws.q, ws.kin);
    if ((T.translation() - T_base_tool.translation()).norm() > options_.tolerance ||
        rotation_angle(T.linear().transpose() * T_base_tool.linear()) > options_.tolerance) {
      return;
    }
    for (std::size_t k = 0; k < result.count; ++k) {
      const auto other = result.solution(k);
      bool same = true;
      for (Eigen::Index i = 0; i < ws.q.size() && same; ++i) {
        double d = ws.q[i] - other[i];
        if (chain_.joints()[static_cast<std::size_t>(i)].type != JointType::Prismatic) {
          d = std::remainder(d, kTwoPi);
        }
        same = std::abs(d) <= 1e-7;
      }
      if (same) {
        return;  // IKFast often reports a root twice; 2 pi equivalents are already in
      }
    }
    append_solution(chain_, ws.q, result);
  }

  /// Odometer over digits in [0, base); false after the last combination.
  static bool next_combination(std::vector<int>& digits, int base) noexcept {
    for (int& d : digits) {
      if (++d < base) {
        return true;
      }
      d = 0;
    }
    return false;
  }

  /// Compares the library's ComputeFk with the chain's FK on a few configurations, and finds the
  /// solution-record layout from ComputeIk's answers on the same poses.
  void check_frames_and_layout() {
    const auto n = static_cast<Eigen::Index>(chain_.dof());
    KinematicsWorkspace kin(chain_);
    IkfastWorkspace ws(chain_);
    const Pose T_tool_tip = chain_.tool_offset().inverse();
    std::uint64_t state = 0x1CFA57ULL;
    bool layout_known = false;
    for (int sample = 0; sample < 5; ++sample) {
      JointVector q(n);
      for (Eigen::Index i = 0; i < n; ++i) {
        // A small LCG: a fixed, platform-independent set of probe configurations.
        state = state * 6364136223846793005ULL + 1442695040888963407ULL;
        const double u = static_cast<double>(state >> 11U) * 0x1.0p-53;
        q[i] = chain_.lower_limits()[i] +
               (0.1 + 0.8 * u) * (chain_.upper_limits()[i] - chain_.lower_limits()[i]);
      }
      const Pose T_ours = forward_kinematics(chain_, q, kin) * T_tool_tip;
      std::vector<double> joints(q.data(), q.data() + n);
      std::array<double, 3> trans{};
      std::array<double, 9> rot{};
      compute_fk_(joints.data(), trans.data(), rot.data());
      const Pose T_lib = from_ikfast(trans, rot);
      const double dp = (T_lib.translation() - T_ours.translation()).norm();
      const double dr = rotation_angle(T_lib.linear().transpose() * T_ours.linear());
      if (!(dp <= options_.tolerance && dr <= options_.tolerance)) {
        std::ostringstream msg;
        msg << file_ << ": the IKFast solver's forward kinematics (ComputeFk) differs from the "
            << "chain '" << chain_.base_link() << "' -> '" << chain_.tip_link() << "' by " << dp
            << " m and " << dr << " rad at q = (" << q.transpose()
            << "); the solver must be generated for the same robot, base link and tip link";
        throw Error(msg.str());
      }
      if (layout_known) {
        continue;
      }
      std::vector<double> pfree;
      for (int j : free_) {
        pfree.push_back(q[j]);
      }
      const IkfastPose target = to_ikfast(T_lib);
      const double* pf = pfree.empty() ? nullptr : pfree.data();
      for (int guess = 0; guess < 2 && !layout_known; ++guess) {
        (void)(vptr_layout_ ? call_ik(ws.with_vptr, target, pf) : call_ik(ws.plain, target, pf));
        const bool mismatch =
            vptr_layout_ ? ws.with_vptr.layout_mismatch() : ws.plain.layout_mismatch();
        const std::size_t found =
            vptr_layout_ ? ws.with_vptr.GetNumSolutions() : ws.plain.GetNumSolutions();
        if (!mismatch && found > 0) {
          layout_known = true;
        } else if (mismatch) {
          vptr_layout_ = !vptr_layout_;
          if (guess == 1) {
            throw Error(file_ + ": the IKFast solver (version '" + version_ +
                        "') reports solutions in a layout that matches neither IKFast 61 nor "
                        "IKFast 0x10000048+");
          }
        } else {
          break;  // no solutions at this probe; try the next one
        }
      }
    }
  }

  KinematicChain chain_;
  IkfastOptions options_;
  std::string file_;
  LibraryHandle handle_;
  void* compute_ik_ = nullptr;
  abi::ComputeFkFn compute_fk_ = nullptr;
  std::vector<int> free_;
  std::string version_;
  bool vptr_layout_ = false;
};

}  // namespace

std::unique_ptr<IkSolver> make_ikfast_solver(const KinematicChain& chain,
                                             const std::filesystem::path& library,
                                             const IkfastOptions& options) {
  return std::make_unique<IkfastSolver>(chain, library, options);
}

}  // namespace reuleaux
