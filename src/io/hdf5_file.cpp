// SPDX-License-Identifier: BSD-3-Clause
#include "hdf5_file.hpp"

#include "reuleaux/core/error.hpp"
#include "reuleaux/core/parallel.hpp"

#include "atomic_file_detail.hpp"
#include <fcntl.h>
#include <libdeflate.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <memory>
#include <string_view>
#include <vector>

namespace reuleaux::io::detail {
namespace {

hid_t native(Element e) {
  switch (e) {
    case Element::Float32:
      return H5T_NATIVE_FLOAT;
    case Element::Float64:
      return H5T_NATIVE_DOUBLE;
    case Element::UInt16:
      return H5T_NATIVE_UINT16;
    case Element::UInt32:
      return H5T_NATIVE_UINT32;
    case Element::UInt64:
      return H5T_NATIVE_UINT64;
  }
  return H5T_NATIVE_DOUBLE;
}

std::size_t element_size(Element e) {
  switch (e) {
    case Element::Float32:
    case Element::UInt32:
      return 4;
    case Element::UInt16:
      return 2;
    case Element::Float64:
    case Element::UInt64:
      return 8;
  }
  return 8;
}

}  // namespace

Handle& Handle::operator=(Handle&& other) noexcept {
  if (this != &other) {
    if (valid() && closer_ != nullptr) {
      closer_(id_);
    }
    id_ = other.id_;
    closer_ = other.closer_;
    other.id_ = -1;
  }
  return *this;
}

Handle::~Handle() {
  if (valid() && closer_ != nullptr) {
    closer_(id_);
  }
}

ErrorSilencer::ErrorSilencer() noexcept {
  H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

ErrorSilencer::~ErrorSilencer() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }

File::File(const std::filesystem::path& path, Mode mode, const std::string& shown) : name_(shown) {
  if (mode == Mode::Create) {
    // The file can only be written where one can be created: checked now, before any work.
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) {
      throw Error(shown + ": cannot create the file (does its folder exist and is it writable?)");
    }
    (void)::close(fd);
    // In memory (the core driver without a backing store), grown 16 MiB at a time.
    const Handle access(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
    if (!access.valid() || H5Pset_fapl_core(access.get(), std::size_t{16} << 20U, 0) < 0) {
      throw Error(shown + ": cannot set up the HDF5 file in memory");
    }
    file_ = Handle(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.get()), H5Fclose);
    if (!file_.valid()) {
      throw Error(shown + ": cannot create the HDF5 file in memory (out of memory?)");
    }
    created_ = path;
    return;
  }
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    throw Error(shown + ": file does not exist");
  }
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw Error(shown + ": not a regular file");
  }
  const htri_t is_hdf5 = H5Fis_hdf5(path.c_str());
  if (is_hdf5 <= 0) {
    throw Error(shown + ": not an HDF5 file (or its header is damaged)");
  }
  file_ = Handle(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file_.valid()) {
    throw Error(shown + ": cannot open the HDF5 file (corrupt or truncated?)");
  }
}

void File::fail(const std::string& what) const {
  throw Error(name_ + ": " + what + " (corrupt or truncated file?)");
}

bool File::exists(const std::string& object) const {
  // H5Lexists fails on a missing intermediate group, so test each level.
  std::size_t pos = 0;
  while (pos != std::string::npos) {
    pos = object.find('/', pos + 1);
    const std::string prefix = object.substr(0, pos);
    if (prefix.empty() || prefix == "/") {
      continue;
    }
    if (H5Lexists(file_.get(), prefix.c_str(), H5P_DEFAULT) <= 0) {
      return false;
    }
  }
  return true;
}

void File::create_group(const std::string& group) {
  const Handle g(H5Gcreate2(file_.get(), group.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                 H5Gclose);
  if (!g.valid()) {
    throw Error(name_ + ": cannot create group " + group);
  }
}

void File::write(const std::string& dataset, Element element, std::size_t rows, std::size_t cols,
                 const void* data, Storage storage) {
  const int rank = cols == 1 ? 1 : 2;
  const std::array<hsize_t, 2> dims{rows, cols};
  std::array<hsize_t, 2> max_dims = dims;
  std::size_t chunk_rows = 1;
  const Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  bool ok = dcpl.valid();
  if (storage != Storage::Contiguous) {
    max_dims[0] = H5S_UNLIMITED;
    std::array<hsize_t, 2> chunk{1, cols};
    if (storage == Storage::ChunkedHalf) {
      chunk[0] = std::max<hsize_t>(1, (rows + 1) / 2);
    } else {
      // A dataset of no columns (e.g. the joint solutions of a map that stores none) has
      // empty rows: chunk it as rows of one byte.
      const std::size_t row_bytes = std::max<std::size_t>(1, cols * element_size(element));
      chunk[0] = std::clamp<hsize_t>(rows, 1, std::max<std::size_t>(1, (1U << 20U) / row_bytes));
    }
    chunk_rows = chunk[0];
    ok = ok && H5Pset_chunk(dcpl.get(), rank, chunk.data()) >= 0;
    if (storage == Storage::Compressed) {
      ok = ok && H5Pset_shuffle(dcpl.get()) >= 0 &&
           H5Pset_deflate(dcpl.get(), static_cast<unsigned>(kDeflateLevel)) >= 0;
    }
  }
  const Handle space(H5Screate_simple(rank, dims.data(), max_dims.data()), H5Sclose);
  ok = ok && space.valid();
  const Handle ds(ok ? H5Dcreate2(file_.get(), dataset.c_str(), native(element), space.get(),
                                  H5P_DEFAULT, dcpl.get(), H5P_DEFAULT)
                     : -1,
                  H5Dclose);
  if (!ds.valid()) {
    throw Error(name_ + ": cannot create dataset " + dataset);
  }
  if (rows * cols == 0) {
    return;
  }
  if (storage == Storage::Compressed) {
    write_filtered_chunks(ds.get(), dataset, element, rows, cols, chunk_rows, data);
    return;
  }
  if (H5Dwrite(ds.get(), native(element), H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0) {
    throw Error(name_ + ": cannot write dataset " + dataset + " (disk full?)");
  }
}

void File::write_filtered_chunks(hid_t ds, const std::string& dataset, Element element,
                                 std::size_t rows, std::size_t cols, std::size_t chunk_rows,
                                 const void* data) const {
  // What HDF5's shuffle and deflate filters make of each chunk, computed here on several
  // threads: a chunk is always whole (rows past the dataset's end are zero); shuffling puts
  // byte b of every element together (byte b of element i at b * elements + i); deflate is
  // libdeflate's, in zlib's format (what HDF5's filter reads), at the level the dataset
  // declares.
  const std::size_t element_bytes = element_size(element);
  const std::size_t chunk_bytes = chunk_rows * cols * element_bytes;
  const std::size_t chunk_elements = chunk_rows * cols;
  const std::size_t chunks = (rows + chunk_rows - 1) / chunk_rows;
  const auto* bytes = static_cast<const unsigned char*>(data);
  std::vector<std::vector<unsigned char>> packed(chunks);
  ParallelOptions options;
  options.threads = threads_;
  // Per worker: a compressor, the shuffled chunk and the compressed one, reused from chunk to
  // chunk (not zeroed: every byte the compressor reads is written first).
  struct FreeCompressor {
    void operator()(libdeflate_compressor* c) const noexcept { libdeflate_free_compressor(c); }
  };
  struct Buffers {
    std::unique_ptr<libdeflate_compressor, FreeCompressor> compressor;
    std::unique_ptr<unsigned char[]> shuffled;
    std::unique_ptr<unsigned char[]> compressed;
    std::size_t bound = 0;
  };
  std::vector<Buffers> buffers(parallel_worker_count(chunks, options));
  parallel_for(chunks, options, [&](std::size_t worker, std::size_t k) {
    Buffers& buf = buffers[worker];
    if (!buf.compressor) {
      buf.compressor.reset(libdeflate_alloc_compressor(kDeflateLevel));
      if (!buf.compressor) {
        throw Error(name_ + ": cannot compress dataset " + dataset + " (out of memory)");
      }
      buf.bound = libdeflate_zlib_compress_bound(buf.compressor.get(), chunk_bytes);
      buf.shuffled = std::make_unique_for_overwrite<unsigned char[]>(chunk_bytes);
      buf.compressed = std::make_unique_for_overwrite<unsigned char[]>(buf.bound);
    }
    const std::size_t first = k * chunk_rows;
    const std::size_t present = std::min(chunk_rows, rows - first) * cols;
    const unsigned char* in = bytes + first * cols * element_bytes;
    unsigned char* shuffled = buf.shuffled.get();
    for (std::size_t b = 0; b < element_bytes; ++b) {
      unsigned char* lane = shuffled + b * chunk_elements;
      for (std::size_t i = 0; i < present; ++i) {
        lane[i] = in[i * element_bytes + b];
      }
      std::fill(lane + present, lane + chunk_elements, static_cast<unsigned char>(0));
    }
    // (Within the bound the compressor always succeeds.)
    const std::size_t size = libdeflate_zlib_compress(buf.compressor.get(), shuffled, chunk_bytes,
                                                      buf.compressed.get(), buf.bound);
    if (size == 0) {
      throw Error(name_ + ": cannot compress dataset " + dataset);
    }
    packed[k].assign(buf.compressed.get(), buf.compressed.get() + size);
  });
  for (std::size_t k = 0; k < chunks; ++k) {
    const std::array<hsize_t, 2> offset{k * chunk_rows, 0};
    if (H5Dwrite_chunk(ds, H5P_DEFAULT, 0, offset.data(), packed[k].size(), packed[k].data()) < 0) {
      throw Error(name_ + ": cannot write dataset " + dataset + " (disk full?)");
    }
  }
}

std::pair<std::size_t, std::size_t> File::shape(const std::string& dataset) const {
  if (!exists(dataset)) {
    throw Error(name_ + ": dataset " + dataset + " is missing");
  }
  const Handle ds(H5Dopen2(file_.get(), dataset.c_str(), H5P_DEFAULT), H5Dclose);
  if (!ds.valid()) {
    fail("cannot open dataset " + dataset);
  }
  const Handle space(H5Dget_space(ds.get()), H5Sclose);
  const int rank = space.valid() ? H5Sget_simple_extent_ndims(space.get()) : -1;
  if (rank < 1 || rank > 2) {
    fail("dataset " + dataset + " is not a 1-D or 2-D table");
  }
  std::array<hsize_t, 2> dims{0, 1};
  if (H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr) < 0) {
    fail("cannot read the dimensions of " + dataset);
  }
  // The declared size must be backed by what the file stores (allowing for compression), so
  // that a small file cannot make a reader allocate and loop over millions of rows.
  const Handle type(H5Dget_type(ds.get()), H5Tclose);
  const double element_bytes = type.valid() ? static_cast<double>(H5Tget_size(type.get())) : 0.0;
  const double declared = static_cast<double>(dims[0]) * static_cast<double>(dims[1]);
  const auto stored = static_cast<double>(H5Dget_storage_size(ds.get()));
  if (declared > 0.0 && !(declared * element_bytes <= stored * kMaxCompressionRatio)) {
    fail("dataset " + dataset + " declares " + std::to_string(dims[0]) + " x " +
         std::to_string(dims[1]) + " values but the file stores only " +
         std::to_string(static_cast<std::uint64_t>(stored)) + " bytes of it");
  }
  return {static_cast<std::size_t>(dims[0]), static_cast<std::size_t>(dims[1])};
}

void File::read_raw(const std::string& dataset, Element element, void* data,
                    std::size_t count) const {
  const Handle ds(H5Dopen2(file_.get(), dataset.c_str(), H5P_DEFAULT), H5Dclose);
  if (!ds.valid()) {
    fail("cannot open dataset " + dataset);
  }
  if (count > 0 && H5Dread(ds.get(), native(element), H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0) {
    fail("cannot read dataset " + dataset);
  }
}

void File::write_attribute(const std::string& object, const std::string& name,
                           const std::string& value) {
  const Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  const Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  bool ok = type.valid() && space.valid() &&
            H5Tset_size(type.get(), std::max<std::size_t>(1, value.size())) >= 0 &&
            H5Tset_strpad(type.get(), H5T_STR_NULLPAD) >= 0;
  const Handle attr(ok ? H5Acreate_by_name(file_.get(), object.c_str(), name.c_str(), type.get(),
                                           space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT)
                       : -1,
                    H5Aclose);
  const char empty = '\0';
  ok = attr.valid() && H5Awrite(attr.get(), type.get(), value.empty() ? &empty : value.data()) >= 0;
  if (!ok) {
    throw Error(name_ + ": cannot write attribute " + name + " of " + object);
  }
}

void File::write_attribute(const std::string& object, const std::string& name, Element element,
                           const void* values, std::size_t count) {
  const hsize_t dims = count;
  const Handle space(H5Screate_simple(1, &dims, nullptr), H5Sclose);
  const Handle attr(
      space.valid() ? H5Acreate_by_name(file_.get(), object.c_str(), name.c_str(), native(element),
                                        space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT)
                    : -1,
      H5Aclose);
  if (!attr.valid() || H5Awrite(attr.get(), native(element), values) < 0) {
    throw Error(name_ + ": cannot write attribute " + name + " of " + object);
  }
}

bool File::has_attribute(const std::string& object, const std::string& name) const {
  return exists(object) &&
         H5Aexists_by_name(file_.get(), object.c_str(), name.c_str(), H5P_DEFAULT) > 0;
}

std::string File::read_string_attribute(const std::string& object, const std::string& name) const {
  if (!has_attribute(object, name)) {
    throw Error(name_ + ": attribute " + name + " of " + object + " is missing");
  }
  const Handle attr(
      H5Aopen_by_name(file_.get(), object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT),
      H5Aclose);
  const Handle type(attr.valid() ? H5Aget_type(attr.get()) : -1, H5Tclose);
  if (!type.valid() || H5Tget_class(type.get()) != H5T_STRING) {
    fail("attribute " + name + " of " + object + " is not a string");
  }
  if (H5Tis_variable_str(type.get()) > 0) {
    char* text = nullptr;
    if (H5Aread(attr.get(), type.get(), static_cast<void*>(&text)) < 0) {
      fail("cannot read attribute " + name + " of " + object);
    }
    std::string out = text != nullptr ? text : "";
    H5free_memory(text);
    return out;
  }
  const std::size_t size = H5Tget_size(type.get());
  std::string out(size, '\0');
  if (size > 0 && H5Aread(attr.get(), type.get(), out.data()) < 0) {
    fail("cannot read attribute " + name + " of " + object);
  }
  out.resize(out.find('\0') == std::string::npos ? out.size() : out.find('\0'));
  return out;
}

void File::read_attribute(const std::string& object, const std::string& name, Element element,
                          void* values, std::size_t count) const {
  if (!has_attribute(object, name)) {
    throw Error(name_ + ": attribute " + name + " of " + object + " is missing");
  }
  const Handle attr(
      H5Aopen_by_name(file_.get(), object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT),
      H5Aclose);
  const Handle space(attr.valid() ? H5Aget_space(attr.get()) : -1, H5Sclose);
  const hssize_t points = space.valid() ? H5Sget_simple_extent_npoints(space.get()) : -1;
  if (points != static_cast<hssize_t>(count) || H5Aread(attr.get(), native(element), values) < 0) {
    fail("cannot read attribute " + name + " of " + object + " (" + std::to_string(count) +
         " values expected)");
  }
}

void File::close() {
  if (!file_.valid()) {
    return;
  }
  std::unique_ptr<char[]> image;
  std::size_t image_size = 0;
  if (!created_.empty()) {
    const ssize_t size = H5Fflush(file_.get(), H5F_SCOPE_LOCAL) < 0
                             ? -1
                             : H5Fget_file_image(file_.get(), nullptr, 0);
    if (size < 0) {
      throw Error(name_ + ": cannot finish the HDF5 file in memory (out of memory?)");
    }
    image_size = static_cast<std::size_t>(size);
    image = std::make_unique_for_overwrite<char[]>(image_size);  // every byte is copied in
    if (H5Fget_file_image(file_.get(), image.get(), image_size) != size) {
      throw Error(name_ + ": cannot copy the HDF5 file out of memory");
    }
  }
  const hid_t id = file_.release();
  if (H5Fclose(id) < 0) {
    throw Error(name_ + ": cannot finish the HDF5 file");
  }
  if (created_.empty()) {
    return;
  }
  const int fd = ::open(created_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    throw Error(name_ + ": cannot create the file: " + errno_reason(errno));
  }
  try {
    write_all(fd, std::string_view(image.get(), image_size), name_);
  } catch (...) {
    (void)::close(fd);
    throw;
  }
  sync_and_close(fd, name_);
}

}  // namespace reuleaux::io::detail
