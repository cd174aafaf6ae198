// SPDX-License-Identifier: BSD-3-Clause
// Writes hostile map files in the original Reuleaux layout with the HDF5 C API (independently
// of the library's writer) for the bad-input catalogue:
//   declares_millions.h5  a few KB that declare 10^7 pose rows (none stored)
//   d_over_100.h5         a forward map whose sphere has D = 250 %
//   d_tiny.h5             a sphere with D = 1e-300 %, i.e. an impossible number of samples
//   pose_nan.h5           a pose row whose orientation is NaN
//   pose_zero_quat.h5     a pose row whose orientation is the zero quaternion
// Usage: make_bad_maps FOLDER

#include <hdf5.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

namespace {

bool write_table(hid_t file, const char* group, const char* name, hsize_t rows, hsize_t cols,
                 const std::vector<double>& data, bool chunked_empty) {
  const hid_t g = H5Gcreate2(file, group, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const std::array<hsize_t, 2> dims{rows, cols};
  const hid_t space = H5Screate_simple(2, dims.data(), nullptr);
  const hid_t props = H5Pcreate(H5P_DATASET_CREATE);
  if (chunked_empty) {
    const std::array<hsize_t, 2> chunk{1024, cols};
    H5Pset_chunk(props, 2, chunk.data());
  }
  const std::string path = std::string(group) + "/" + name;
  const hid_t ds =
      H5Dcreate2(file, path.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, props, H5P_DEFAULT);
  bool ok = ds >= 0;
  if (ok && !chunked_empty) {
    ok = H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()) >= 0;
  }
  if (ok && std::string(name) == "sphere_dataset") {
    const hid_t aspace = H5Screate(H5S_SCALAR);
    const hid_t attr =
        H5Acreate2(ds, "Resolution", H5T_IEEE_F32LE, aspace, H5P_DEFAULT, H5P_DEFAULT);
    const float resolution = 0.1F;
    ok = H5Awrite(attr, H5T_NATIVE_FLOAT, &resolution) >= 0;
    H5Aclose(attr);
    H5Sclose(aspace);
  }
  H5Dclose(ds);
  H5Pclose(props);
  H5Sclose(space);
  H5Gclose(g);
  return ok;
}

// One sphere at (0.1, 0, 0) with D = `d` and one pose on it, or `pose_rows` declared rows.
bool write_map(const std::string& path, double d, double qw, hsize_t pose_rows) {
  const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file < 0) {
    return false;
  }
  const std::vector<double> pose{0.1, 0, 0, 0.1, 0, 0.1, 0, 0, 0, qw};
  const std::vector<double> sphere{0.1, 0, 0, d};
  const bool ok =
      write_table(file, "/Poses", "poses_dataset", pose_rows, 10, pose, pose_rows != 1) &&
      write_table(file, "/Spheres", "sphere_dataset", 1, 4, sphere, false);
  return H5Fclose(file) >= 0 && ok;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_bad_maps FOLDER\n");
    return 2;
  }
  const std::string dir = argv[1];
  const bool ok =
      write_map(dir + "/declares_millions.h5", 100.0, 1.0, 10'000'000) &&
      write_map(dir + "/d_over_100.h5", 250.0, 1.0, 1) &&
      write_map(dir + "/d_tiny.h5", 1e-300, 1.0, 1) &&
      write_map(dir + "/pose_nan.h5", 100.0, std::numeric_limits<double>::quiet_NaN(), 1) &&
      write_map(dir + "/pose_zero_quat.h5", 100.0, 0.0, 1);
  if (!ok) {
    std::fprintf(stderr, "make_bad_maps: cannot write the files in %s\n", dir.c_str());
    return 1;
  }
  return 0;
}
