// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/core/sphere_sampling.hpp"

#include "reuleaux/core/error.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>

namespace reuleaux {
namespace {

constexpr std::size_t kMaxPoints = 100000;
constexpr std::size_t kMaxRotations = 360;
constexpr std::string_view kFibonacci = "fibonacci:";

bool parse_count(std::string_view s, std::size_t& out) {
  if (s.empty()) {
    return false;
  }
  const auto* end = s.data() + s.size();
  const auto [ptr, ec] = std::from_chars(s.data(), end, out);
  return ec == std::errc() && ptr == end;
}

void check_counts(const SphereSampling& s, std::string_view text) {
  if (s.scheme == SamplingScheme::Fibonacci &&
      (s.points < 1 || s.points > kMaxPoints || s.rotations < 1 || s.rotations > kMaxRotations)) {
    throw Error("sampling '" + std::string(text) + "': points must be 1.." +
                std::to_string(kMaxPoints) + " and rotations 1.." + std::to_string(kMaxRotations) +
                ", got " + std::to_string(s.points) + " and " + std::to_string(s.rotations));
  }
}

Eigen::Quaterniond positive_w(const Eigen::Matrix3d& R) {
  Eigen::Quaterniond q(R);
  q.normalize();
  if (q.w() < 0.0) {
    q.coeffs() = -q.coeffs();
  }
  return q;
}

}  // namespace

std::size_t sample_count(const SphereSampling& sampling) noexcept {
  return sampling.scheme == SamplingScheme::Reuleaux50 ? 50U : sampling.points * sampling.rotations;
}

SphereSampling parse_sampling(std::string_view text) {
  if (text == "reuleaux50") {
    return {};
  }
  const std::string message = "unknown sampling '" + std::string(text) +
                              "' (expected reuleaux50, fibonacci:N or fibonacci:N,rotations=K)";
  if (!text.starts_with(kFibonacci)) {
    throw Error(message);
  }
  std::string_view rest = text.substr(kFibonacci.size());
  SphereSampling s{SamplingScheme::Fibonacci, 0, 1};
  const std::size_t comma = rest.find(',');
  if (!parse_count(rest.substr(0, comma), s.points)) {
    throw Error(message);
  }
  if (comma != std::string_view::npos) {
    constexpr std::string_view kRotations = "rotations=";
    const std::string_view option = rest.substr(comma + 1);
    if (!option.starts_with(kRotations) ||
        !parse_count(option.substr(kRotations.size()), s.rotations)) {
      throw Error(message);
    }
  }
  check_counts(s, text);
  return s;
}

void validate_sampling(const SphereSampling& sampling) {
  check_counts(sampling, to_string(sampling));
}

std::string to_string(const SphereSampling& sampling) {
  if (sampling.scheme == SamplingScheme::Reuleaux50) {
    return "reuleaux50";
  }
  return "fibonacci:" + std::to_string(sampling.points) +
         ",rotations=" + std::to_string(sampling.rotations);
}

SphereOffsets sphere_offsets(const SphereSampling& sampling) {
  check_counts(sampling, to_string(sampling));
  SphereOffsets out;
  const std::size_t n = sample_count(sampling);
  out.direction.reserve(n);
  out.rotation.reserve(n);
  constexpr double kPi = std::numbers::pi;
  if (sampling.scheme == SamplingScheme::Reuleaux50) {
    for (int a = 0; a < 10; ++a) {
      const double phi = a * kPi / 5.0;
      for (int p = 0; p < 5; ++p) {
        const double theta = p * kPi / 5.0;
        out.direction.emplace_back(std::cos(phi) * std::sin(theta), std::sin(phi) * std::sin(theta),
                                   std::cos(theta));
        // tf's setRPY(roll, pitch, yaw) = Rz(yaw) Ry(pitch) Rx(roll).
        out.rotation.push_back((Eigen::AngleAxisd(phi, Vector3::UnitZ()) *
                                Eigen::AngleAxisd(kPi / 2.0 + theta, Vector3::UnitY()))
                                   .toRotationMatrix());
      }
    }
  } else {
    const double golden = kPi * (3.0 - std::sqrt(5.0));
    const auto points = static_cast<double>(sampling.points);
    for (std::size_t i = 0; i < sampling.points; ++i) {
      const double z = 1.0 - (2.0 * static_cast<double>(i) + 1.0) / points;
      const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
      const double phi = static_cast<double>(i) * golden;
      const Vector3 d(r * std::cos(phi), r * std::sin(phi), z);
      const Vector3 ez = -d;
      const Vector3 ex(-std::sin(phi), std::cos(phi), 0.0);
      Eigen::Matrix3d R;
      R.col(0) = ex;
      R.col(1) = ez.cross(ex);
      R.col(2) = ez;
      for (std::size_t j = 0; j < sampling.rotations; ++j) {
        const double angle =
            2.0 * kPi * static_cast<double>(j) / static_cast<double>(sampling.rotations);
        out.direction.push_back(d);
        out.rotation.push_back(R * Eigen::AngleAxisd(angle, Vector3::UnitZ()).toRotationMatrix());
      }
    }
  }
  out.orientation.reserve(n);
  out.approach.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    out.orientation.push_back(positive_w(out.rotation[k]));
    out.approach.push_back(-out.direction[k]);
  }
  return out;
}

Pose sample_pose(const SphereOffsets& offsets, std::size_t k, const Vector3& centre,
                 double radius_m) noexcept {
  Pose T = Pose::Identity();
  T.linear() = offsets.rotation[k];
  T.translation() = centre + radius_m * offsets.direction[k];
  return T;
}

}  // namespace reuleaux
