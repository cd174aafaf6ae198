// SPDX-License-Identifier: BSD-3-Clause
#include "viewer/map_encoding.hpp"

#include <bit>
#include <cstring>
#include <initializer_list>

namespace reuleaux::viewer {

namespace {

static_assert(std::endian::native == std::endian::little,
              "the map encoding writes native float32 as little-endian");

void put(std::string& out, const void* data, std::size_t bytes) {
  out.append(static_cast<const char*>(data), bytes);
}

std::string header(std::size_t count, std::uint32_t floats) {
  std::string out("RXMP");
  const std::uint32_t fields[3] = {kMapFormatVersion, static_cast<std::uint32_t>(count), floats};
  put(out, fields, sizeof fields);
  return out;
}

void put_floats(std::string& out, std::initializer_list<double> values) {
  for (const double v : values) {
    const auto f = static_cast<float>(v);
    put(out, &f, sizeof f);
  }
}

}  // namespace

std::string encode_spheres(const ReachabilityMap& map) {
  std::string out = header(map.spheres.size(), kSphereFloats);
  out.reserve(out.size() + map.spheres.size() * kSphereFloats * sizeof(float));
  for (const MapSphere& s : map.spheres) {
    put_floats(out, {s.centre.x(), s.centre.y(), s.centre.z(), s.reachability_index()});
  }
  return out;
}

std::string encode_union(const UnionMap& map) {
  std::string out = header(map.voxels.size(), kSphereFloats);
  for (const UnionVoxel& v : map.voxels) {
    put_floats(out, {v.centre.x(), v.centre.y(), v.centre.z(), v.place_base_index});
  }
  return out;
}

std::string encode_capability(const CapabilityMap& map) {
  std::string out = header(map.shapes.size(), kCapabilityFloats);
  out.reserve(out.size() + map.shapes.size() * kCapabilityFloats * sizeof(float));
  for (const CapabilityShape& s : map.shapes) {
    put_floats(out, {s.centre.x(), s.centre.y(), s.centre.z(), s.reachability_index, s.axis.x(),
                     s.axis.y(), s.axis.z(), s.half_angle_rad});
  }
  return out;
}

}  // namespace reuleaux::viewer
