// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// Binary interface of IKFast-generated solvers (ikfast.h, namespace ikfast), declared here with
// the same layout so that a library compiled against ikfast.h can fill our solution list. Only
// the layout matters across the library boundary (virtual-table order, member offsets), not
// the names. IkReal is double.
//
// Two layouts of the per-joint solution record exist:
//  - IKFast 61 (OpenRAVE 0.8, the header MoveIt ships): a plain struct, 24 bytes;
//  - IKFast 0x10000048 and later: the same members after a virtual-table pointer (the struct
//    gained a virtual Print()), 32 bytes.
// The list's virtual table is the same in both, apart from a Print() slot appended in
// 0x1000004c, which a trailing slot here covers.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace reuleaux::detail::ikfast {

/// ikfast::IkSingleDOFSolutionBase<double> of IKFast 61. Joint value = fmul * free + foffset
/// when freeind >= 0 (free = the solution's free value number freeind), else foffset.
struct SingleDofPlain {
  double fmul = 0.0;
  double foffset = 0.0;
  signed char freeind = -1;
  unsigned char jointtype = 0x01;
  unsigned char maxsolutions = 1;
  unsigned char indices[5] = {0xFF, 0xFF, 0xFF, 0xFF, 0xFF};
};
static_assert(sizeof(SingleDofPlain) == 24);

/// ikfast::IkSingleDOFSolutionBase<double> of IKFast 0x10000048+: a virtual-table pointer, then
/// the members of SingleDofPlain. Only read here, never constructed by the library's rules.
struct SingleDofWithVptr {
  const void* vptr = nullptr;
  double fmul = 0.0;
  double foffset = 0.0;
  signed char freeind = -1;
  unsigned char jointtype = 0x01;
  unsigned char maxsolutions = 1;
  unsigned char indices[5] = {0xFF, 0xFF, 0xFF, 0xFF, 0xFF};
};
static_assert(sizeof(SingleDofWithVptr) == 32);

/// ikfast::IkSolutionBase<double>: virtual-table order as in ikfast.h.
class SolutionBase {
 public:
  SolutionBase() = default;
  SolutionBase(const SolutionBase&) = delete;
  SolutionBase& operator=(const SolutionBase&) = delete;
  SolutionBase(SolutionBase&&) = delete;
  SolutionBase& operator=(SolutionBase&&) = delete;
  virtual ~SolutionBase() = default;
  virtual void GetSolution(double* solution, const double* freevalues) const = 0;
  virtual void GetSolution(std::vector<double>& solution,
                           const std::vector<double>& freevalues) const = 0;
  virtual const std::vector<int>& GetFree() const = 0;
  /// ikfast.h declares the return type `const int`; the qualifier changes nothing in the ABI.
  [[nodiscard]] virtual int GetDOF() const = 0;
};

/// ikfast::IkSolutionListBase<double> for solution records of type `SingleDof`.
template <typename SingleDof>
class SolutionListBase {
 public:
  SolutionListBase() = default;
  SolutionListBase(const SolutionListBase&) = delete;
  SolutionListBase& operator=(const SolutionListBase&) = delete;
  SolutionListBase(SolutionListBase&&) = delete;
  SolutionListBase& operator=(SolutionListBase&&) = delete;
  virtual ~SolutionListBase() = default;
  virtual std::size_t AddSolution(const std::vector<SingleDof>& vinfos,
                                  const std::vector<int>& vfree) = 0;
  virtual const SolutionBase& GetSolution(std::size_t index) const = 0;
  [[nodiscard]] virtual std::size_t GetNumSolutions() const = 0;
  virtual void Clear() = 0;
  virtual void Print() const {}
};

/// ikfast's IkType value of 6-D transform solvers (IKP_Transform6D).
inline constexpr int kIkTypeTransform6D = 0x67000001;

// The exported C API (extern "C" when built with IKFAST_CLIBRARY). ComputeIk's last parameter
// is a reference to a SolutionListBase of the library's layout.
template <typename SingleDof>
using ComputeIkFn = bool (*)(const double* eetrans, const double* eerot, const double* pfree,
                             SolutionListBase<SingleDof>& solutions);
using ComputeFkFn = void (*)(const double* joints, double* eetrans, double* eerot);
using GetIntFn = int (*)();
using GetIndicesFn = const int* (*)();
using GetStringFn = const char* (*)();

}  // namespace reuleaux::detail::ikfast
