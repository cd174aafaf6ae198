// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/core/error.hpp"

#include "io/hdf5_file.hpp"
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <zlib.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace reuleaux::io::detail {
namespace {

namespace fs = std::filesystem;
using ::testing::ElementsAre;
using ::testing::ElementsAreArray;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

fs::path temp_file(const std::string& name) { return fs::path(::testing::TempDir()) / name; }

TEST(Hdf5Handle, ClosesOnDestructionAndMovesOwnership) {
  hid_t id = -1;
  {
    Handle a(H5Screate(H5S_SCALAR), H5Sclose);
    ASSERT_TRUE(a.valid());
    id = a.get();
    EXPECT_GT(H5Iis_valid(id), 0);
    Handle b(std::move(a));
    EXPECT_FALSE(a.valid());  // NOLINT(bugprone-use-after-move): the moved-from state is tested
    EXPECT_EQ(b.get(), id);
    Handle c;
    c = std::move(b);
    EXPECT_EQ(c.get(), id);
    EXPECT_GT(H5Iis_valid(id), 0);
  }
  EXPECT_LE(H5Iis_valid(id), 0);
}

TEST(Hdf5Handle, MoveAssignmentClosesTheHeldIdentifier) {
  Handle a(H5Screate(H5S_SCALAR), H5Sclose);
  const hid_t first = a.get();
  a = Handle(H5Screate(H5S_SCALAR), H5Sclose);
  EXPECT_LE(H5Iis_valid(first), 0);
  EXPECT_GT(H5Iis_valid(a.get()), 0);
}

TEST(Hdf5Handle, ReleaseGivesUpOwnership) {
  hid_t id = -1;
  {
    Handle a(H5Screate(H5S_SCALAR), H5Sclose);
    id = a.release();
    EXPECT_FALSE(a.valid());
  }
  EXPECT_GT(H5Iis_valid(id), 0);
  EXPECT_GE(H5Sclose(id), 0);
}

TEST(Hdf5ErrorSilencer, SilencesAndRestoresTheAutomaticErrorHandler) {
  H5E_auto2_t before = nullptr;
  void* before_data = nullptr;
  H5Eget_auto2(H5E_DEFAULT, &before, &before_data);
  {
    const ErrorSilencer silencer;
    H5E_auto2_t during = nullptr;
    void* during_data = nullptr;
    H5Eget_auto2(H5E_DEFAULT, &during, &during_data);
    EXPECT_EQ(during, nullptr);
  }
  H5E_auto2_t after = nullptr;
  void* after_data = nullptr;
  H5Eget_auto2(H5E_DEFAULT, &after, &after_data);
  EXPECT_EQ(after, before);
  EXPECT_EQ(after_data, before_data);
}

TEST(Hdf5File, DatasetsAndAttributesRoundTrip) {
  const fs::path path = temp_file("hdf5_round_trip.h5");
  const std::vector<double> table{1.5, -2.25, 3.0, 4.0, 5.125, -6.0};  // 2 x 3
  const std::vector<std::uint32_t> counts{7, 0, 4294967295U};
  const std::vector<std::uint16_t> small{1, 65535};
  const std::vector<std::uint64_t> big{0, 18446744073709551615ULL};
  const std::vector<float> floats{0.5F, 0.25F, 0.125F, 1.0F};  // 2 x 2
  const std::array<double, 3> numbers{0.1, 0.2, 0.3};
  {
    File f(path, Mode::Create, "round_trip.h5");
    f.create_group("/g");
    f.write("/g/table", Element::Float64, 2, 3, table.data(), Storage::Contiguous);
    f.write("/g/counts", Element::UInt32, 3, 1, counts.data(), Storage::ChunkedHalf);
    f.write("/g/small", Element::UInt16, 2, 1, small.data(), Storage::Compressed);
    f.write("/big", Element::UInt64, 2, 1, big.data(), Storage::Contiguous);
    f.write("/g/floats", Element::Float32, 2, 2, floats.data(), Storage::Compressed);
    f.write("/g/empty", Element::Float64, 0, 4, nullptr, Storage::Compressed);
    f.write_attribute("/g", "label", "reachability");
    f.write_attribute("/g", "blank", "");
    f.write_attribute("/g/table", "numbers", Element::Float64, numbers.data(), numbers.size());
    f.close();
    f.close();  // closing twice is a no-op
  }
  const File f(path, Mode::Read, "round_trip.h5");
  EXPECT_EQ(f.name(), "round_trip.h5");
  EXPECT_TRUE(f.exists("/g"));
  EXPECT_TRUE(f.exists("/g/table"));
  EXPECT_FALSE(f.exists("/g/none"));
  EXPECT_FALSE(f.exists("/none/table"));
  EXPECT_EQ(f.shape("/g/table"), std::make_pair(std::size_t{2}, std::size_t{3}));
  EXPECT_EQ(f.shape("/g/counts"), std::make_pair(std::size_t{3}, std::size_t{1}));
  EXPECT_EQ(f.shape("/g/empty"), std::make_pair(std::size_t{0}, std::size_t{4}));

  std::vector<double> table_in;
  f.read("/g/table", Element::Float64, table_in);
  EXPECT_THAT(table_in, ElementsAreArray(table));
  std::vector<std::uint32_t> counts_in;
  f.read("/g/counts", Element::UInt32, counts_in);
  EXPECT_THAT(counts_in, ElementsAreArray(counts));
  std::vector<std::uint16_t> small_in;
  f.read("/g/small", Element::UInt16, small_in);
  EXPECT_THAT(small_in, ElementsAreArray(small));
  std::vector<std::uint64_t> big_in;
  f.read("/big", Element::UInt64, big_in);
  EXPECT_THAT(big_in, ElementsAreArray(big));
  std::vector<float> floats_in;
  f.read("/g/floats", Element::Float32, floats_in);
  EXPECT_THAT(floats_in, ElementsAreArray(floats));
  std::vector<double> empty_in{1.0};
  f.read("/g/empty", Element::Float64, empty_in);
  EXPECT_TRUE(empty_in.empty());
  // Reading converts: the stored 32-bit integers come back as doubles.
  std::vector<double> counts_as_double;
  f.read("/g/counts", Element::Float64, counts_as_double);
  EXPECT_THAT(counts_as_double, ElementsAre(7.0, 0.0, 4294967295.0));

  EXPECT_TRUE(f.has_attribute("/g", "label"));
  EXPECT_FALSE(f.has_attribute("/g", "nothing"));
  EXPECT_FALSE(f.has_attribute("/none", "label"));
  EXPECT_EQ(f.read_string_attribute("/g", "label"), "reachability");
  EXPECT_EQ(f.read_string_attribute("/g", "blank"), "");
  std::array<double, 3> numbers_in{};
  f.read_attribute("/g/table", "numbers", Element::Float64, numbers_in.data(), numbers_in.size());
  EXPECT_EQ(numbers_in, numbers);
}

/// The raw (filtered) bytes of every chunk of a dataset, and its filter list.
struct StoredChunks {
  std::vector<std::vector<unsigned char>> chunks;
  std::vector<H5Z_filter_t> filters;
};

StoredChunks stored_chunks(const fs::path& path, const std::string& dataset) {
  StoredChunks out;
  const Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  const Handle ds(H5Dopen2(file.get(), dataset.c_str(), H5P_DEFAULT), H5Dclose);
  const Handle dcpl(H5Dget_create_plist(ds.get()), H5Pclose);
  for (int i = 0; i < H5Pget_nfilters(dcpl.get()); ++i) {
    unsigned flags = 0;
    std::size_t n = 0;
    out.filters.push_back(H5Pget_filter2(dcpl.get(), static_cast<unsigned>(i), &flags, &n, nullptr,
                                         0, nullptr, nullptr));
  }
  const Handle space(H5Dget_space(ds.get()), H5Sclose);
  hsize_t count = 0;
  H5Dget_num_chunks(ds.get(), space.get(), &count);
  for (hsize_t k = 0; k < count; ++k) {
    std::array<hsize_t, 2> offset{};
    unsigned mask = 0;
    haddr_t address = 0;
    hsize_t size = 0;
    H5Dget_chunk_info(ds.get(), space.get(), k, offset.data(), &mask, &address, &size);
    std::vector<unsigned char> bytes(size);
    std::uint32_t filter_mask = 0;
    H5Dread_chunk(ds.get(), H5P_DEFAULT, offset.data(), &filter_mask, bytes.data());
    out.chunks.push_back(std::move(bytes));
  }
  return out;
}

/// A stored chunk inflated by zlib (the library HDF5's own deflate filter uses), or empty when
/// it is not a whole zlib stream of `expected_size` bytes.
std::vector<unsigned char> inflated(const std::vector<unsigned char>& chunk,
                                    std::size_t expected_size) {
  std::vector<unsigned char> out(expected_size + 1);
  uLongf size = static_cast<uLongf>(out.size());
  if (uncompress(out.data(), &size, chunk.data(), static_cast<uLong>(chunk.size())) != Z_OK ||
      size != expected_size) {
    return {};
  }
  out.resize(size);
  return out;
}

TEST(Hdf5File, CompressedChunksAreWhatHdf5sOwnFiltersWrite) {
  // Several chunks of 1 MiB, the last one partial, on 1 and 3 threads; as reference the same
  // data through HDF5's own shuffle and deflate filters (H5Dwrite). Each stored chunk must be a
  // zlib stream that inflates to the very bytes of the reference's chunk (the shuffled rows,
  // zero past the end), in about its size (another deflate's bytes may differ).
  const std::size_t rows = 250'000;
  std::vector<double> values(rows * 3);
  std::vector<std::uint16_t> small(rows);
  for (std::size_t i = 0; i < values.size(); ++i) {
    values[i] = std::sin(0.001 * static_cast<double>(i)) * static_cast<double>(i % 97);
  }
  for (std::size_t i = 0; i < rows; ++i) {
    small[i] = static_cast<std::uint16_t>((i * 7919) % 65536);
  }
  std::vector<StoredChunks> written;
  for (const std::size_t threads : {1U, 3U}) {
    const fs::path path = temp_file("hdf5_chunks_" + std::to_string(threads) + ".h5");
    {
      File f(path, Mode::Create, "chunks.h5");
      f.set_threads(threads);
      f.write("/values", Element::Float64, rows, 3, values.data(), Storage::Compressed);
      f.write("/small", Element::UInt16, rows, 1, small.data(), Storage::Compressed);
      f.close();
    }
    const File f(path, Mode::Read, "chunks.h5");
    std::vector<double> values_in;
    f.read("/values", Element::Float64, values_in);
    EXPECT_EQ(values_in, values) << threads << " threads";
    std::vector<std::uint16_t> small_in;
    f.read("/small", Element::UInt16, small_in);
    EXPECT_EQ(small_in, small) << threads << " threads";
    written.push_back(stored_chunks(path, "/values"));
    EXPECT_EQ(stored_chunks(path, "/small").chunks.size(), 1U);
  }
  const fs::path reference = temp_file("hdf5_chunks_reference.h5");
  {
    const Handle file(H5Fcreate(reference.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT),
                      H5Fclose);
    const std::array<hsize_t, 2> dims{rows, 3};
    const std::array<hsize_t, 2> max_dims{H5S_UNLIMITED, 3};
    const std::array<hsize_t, 2> chunk{(1U << 20U) / 24, 3};
    const Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
    H5Pset_chunk(dcpl.get(), 2, chunk.data());
    H5Pset_shuffle(dcpl.get());
    H5Pset_deflate(dcpl.get(), static_cast<unsigned>(kDeflateLevel));
    const Handle space(H5Screate_simple(2, dims.data(), max_dims.data()), H5Sclose);
    const Handle ds(H5Dcreate2(file.get(), "/values", H5T_NATIVE_DOUBLE, space.get(), H5P_DEFAULT,
                               dcpl.get(), H5P_DEFAULT),
                    H5Dclose);
    ASSERT_GE(H5Dwrite(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
              0);
  }
  const StoredChunks expected = stored_chunks(reference, "/values");
  ASSERT_EQ(expected.chunks.size(), 6U);  // 250,000 rows of 24 bytes in chunks of 43,690 rows
  EXPECT_THAT(expected.filters, ElementsAre(H5Z_FILTER_SHUFFLE, H5Z_FILTER_DEFLATE));
  for (const StoredChunks& w : written) {
    EXPECT_EQ(w.filters, expected.filters);
    ASSERT_EQ(w.chunks.size(), expected.chunks.size());
    for (std::size_t k = 0; k < w.chunks.size(); ++k) {
      const std::size_t chunk_bytes = ((1U << 20U) / 24) * 24;
      const std::vector<unsigned char> ours = inflated(w.chunks[k], chunk_bytes);
      const std::vector<unsigned char> theirs = inflated(expected.chunks[k], chunk_bytes);
      ASSERT_EQ(theirs.size(), chunk_bytes) << "chunk " << k;
      ASSERT_EQ(ours.size(), chunk_bytes) << "chunk " << k << " is not a whole zlib stream";
      EXPECT_TRUE(ours == theirs) << "chunk " << k;
      EXPECT_LT(static_cast<double>(w.chunks[k].size()),
                1.1 * static_cast<double>(expected.chunks[k].size()))
          << "chunk " << k;
    }
  }
}

TEST(Hdf5File, OpeningBadPathsNamesTheFile) {
  EXPECT_THAT([] { (void)File(temp_file("does_not_exist.h5"), Mode::Read, "missing.h5"); },
              ThrowsMessage<Error>(HasSubstr("missing.h5: file does not exist")));
  EXPECT_THAT([] { (void)File(::testing::TempDir(), Mode::Read, "folder"); },
              ThrowsMessage<Error>(HasSubstr("folder: not a regular file")));
  const fs::path text = temp_file("not_hdf5.h5");
  std::ofstream(text) << "this is not an HDF5 file\n";
  EXPECT_THAT([&] { (void)File(text, Mode::Read, "text.h5"); },
              ThrowsMessage<Error>(HasSubstr("text.h5: not an HDF5 file")));
  EXPECT_THAT(
      [] { (void)File(temp_file("no_such_folder/out.h5"), Mode::Create, "no_such_folder/out.h5"); },
      ThrowsMessage<Error>(HasSubstr("no_such_folder/out.h5: cannot create the file")));
}

TEST(Hdf5File, MissingObjectsAndWrongShapesAreNamed) {
  const fs::path path = temp_file("hdf5_errors.h5");
  {
    File f(path, Mode::Create, "errors.h5");
    f.create_group("/g");
    const std::array<double, 2> two{1.0, 2.0};
    f.write_attribute("/g", "two", Element::Float64, two.data(), two.size());
    f.write("/g/x", Element::Float64, 2, 1, two.data(), Storage::Contiguous);
    EXPECT_THAT([&] { f.create_group("/g"); },
                ThrowsMessage<Error>(HasSubstr("errors.h5: cannot create group /g")));
    EXPECT_THAT(
        [&] { f.write("/none/x", Element::Float64, 2, 1, two.data(), Storage::Contiguous); },
        ThrowsMessage<Error>(HasSubstr("errors.h5: cannot create dataset /none/x")));
    EXPECT_THAT([&] { f.write_attribute("/none", "a", "text"); },
                ThrowsMessage<Error>(HasSubstr("errors.h5: cannot write attribute a of /none")));
    f.close();
  }
  const File f(path, Mode::Read, "errors.h5");
  std::vector<double> out;
  EXPECT_THAT([&] { f.read("/g/none", Element::Float64, out); },
              ThrowsMessage<Error>(HasSubstr("errors.h5: dataset /g/none is missing")));
  EXPECT_THAT([&] { (void)f.read_string_attribute("/g", "label"); },
              ThrowsMessage<Error>(HasSubstr("errors.h5: attribute label of /g is missing")));
  EXPECT_THAT([&] { (void)f.read_string_attribute("/g", "two"); },
              ThrowsMessage<Error>(HasSubstr("errors.h5: attribute two of /g is not a string")));
  std::array<double, 3> three{};
  EXPECT_THAT([&] { f.read_attribute("/g", "two", Element::Float64, three.data(), 3); },
              ThrowsMessage<Error>(
                  HasSubstr("errors.h5: cannot read attribute two of /g (3 values expected)")));
  EXPECT_THAT([&] { f.read_attribute("/g", "none", Element::Float64, three.data(), 3); },
              ThrowsMessage<Error>(HasSubstr("errors.h5: attribute none of /g is missing")));
}

TEST(Hdf5File, ThreeDimensionalDatasetIsRefused) {
  const fs::path path = temp_file("hdf5_cube.h5");
  {
    // Written with the HDF5 C API directly: our writer makes only 1-D and 2-D tables.
    const Handle file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
    const std::array<hsize_t, 3> dims{2, 2, 2};
    const Handle space(H5Screate_simple(3, dims.data(), nullptr), H5Sclose);
    const Handle ds(H5Dcreate2(file.get(), "/cube", H5T_NATIVE_DOUBLE, space.get(), H5P_DEFAULT,
                               H5P_DEFAULT, H5P_DEFAULT),
                    H5Dclose);
    ASSERT_TRUE(ds.valid());
  }
  const File f(path, Mode::Read, "cube.h5");
  EXPECT_THAT([&] { (void)f.shape("/cube"); },
              ThrowsMessage<Error>(HasSubstr("cube.h5: dataset /cube is not a 1-D or 2-D table")));
}

TEST(Hdf5File, TruncatedFileIsAnErrorWithoutHdf5Output) {
  const fs::path path = temp_file("hdf5_truncated.h5");
  {
    File f(path, Mode::Create, "truncated.h5");
    const std::vector<double> values(4096, 1.0);
    f.write("/values", Element::Float64, values.size(), 1, values.data(), Storage::Contiguous);
    f.close();
  }
  fs::resize_file(path, fs::file_size(path) / 2);
  ::testing::internal::CaptureStderr();
  bool failed = false;
  try {
    const File f(path, Mode::Read, "truncated.h5");
    std::vector<double> out;
    f.read("/values", Element::Float64, out);
  } catch (const Error& e) {
    failed = true;
    EXPECT_THAT(e.what(), HasSubstr("truncated.h5: "));
  }
  const std::string printed = ::testing::internal::GetCapturedStderr();
  EXPECT_TRUE(failed);
  EXPECT_EQ(printed, "");
}

}  // namespace
}  // namespace reuleaux::io::detail
