// SPDX-License-Identifier: BSD-3-Clause
// run_chunks shared by "processes" (threads exchanging chunks and encoded results through memory,
// tests/support/shared_work.hpp) against the same job in one process; the byte codecs.
#include "reuleaux/core/byte_codec.hpp"
#include "reuleaux/core/chunk_distributor.hpp"
#include "reuleaux/core/chunk_result_codec.hpp"
#include "reuleaux/core/error.hpp"

#include "support/shared_work.hpp"
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <mutex>
#include <numeric>
#include <tuple>
#include <vector>

namespace reuleaux {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

/// A chunk's result: a few values that depend only on the chunk, in a length that varies.
std::vector<std::uint64_t> values_of(std::size_t chunk) {
  std::vector<std::uint64_t> v(chunk % 5 + 1);
  for (std::size_t k = 0; k < v.size(); ++k) {
    v[k] = chunk * 1000 + k * k;
  }
  return v;
}

ChunkCodec<std::vector<std::uint64_t>> values_codec() {
  return {[](std::size_t, const std::vector<std::uint64_t>& v) {
            ByteWriter w;
            w.put(static_cast<std::uint64_t>(v.size()));
            w.put_all(v);
            return w.take();
          },
          [](std::size_t c, const ChunkBytes& bytes, const std::string& from) {
            const std::string what = "chunk " + std::to_string(c) + " from " + from;
            ByteReader r(bytes, what);
            std::vector<std::uint64_t> v;
            r.get_all(v, r.get<std::uint64_t>());
            r.expect_end();
            return v;
          }};
}

/// Runs the job of `chunks` chunks (pending: those listed) with `distributor` and returns what
/// the store received, by chunk (empty for chunks not stored).
struct Stored {
  std::vector<std::vector<std::uint64_t>> by_chunk;
  std::size_t stores = 0;
};

Stored run_job(const std::vector<std::size_t>& pending, std::size_t chunks,
               ChunkDistributor* distributor, std::size_t threads) {
  Stored out;
  out.by_chunk.resize(chunks);
  std::mutex mutex;
  ParallelOptions loop;
  loop.threads = threads;
  run_chunks(
      pending, chunks, loop, distributor, values_codec(),
      [](std::size_t, std::size_t c, std::vector<std::uint64_t>& result) {
        result = values_of(c);
        return true;
      },
      [&](std::size_t c, std::vector<std::uint64_t>&& result) {
        const std::lock_guard lock(mutex);
        out.by_chunk[c] = std::move(result);
        ++out.stores;
      });
  return out;
}

std::vector<std::size_t> all_chunks(std::size_t n) {
  std::vector<std::size_t> v(n);
  std::iota(v.begin(), v.end(), std::size_t{0});
  return v;
}

TEST(ChunkDistributor, SharedJobGathersEveryChunkOnTheRootAsOneProcessComputesIt) {
  constexpr std::size_t kChunks = 60;
  const Stored alone = run_job(all_chunks(kChunks), kChunks, nullptr, 1);
  ASSERT_EQ(alone.stores, kChunks);
  EXPECT_EQ(alone.by_chunk[7], values_of(7));

  const auto shared = test::run_shared(3, [&](pipeline::WorkDistributor& distributor) {
    return run_job(all_chunks(kChunks), kChunks, &distributor, 2);
  });
  EXPECT_EQ(shared.results[0]->by_chunk, alone.by_chunk);
  EXPECT_EQ(shared.results[0]->stores, kChunks);
  // The other processes computed chunks, sent them, and stored nothing themselves.
  EXPECT_GT(shared.chunks_taken[1], 0U);
  EXPECT_GT(shared.chunks_taken[2], 0U);
  EXPECT_EQ(shared.chunks_taken[0] + shared.chunks_taken[1] + shared.chunks_taken[2], kChunks);
  EXPECT_GT(shared.bytes_sent, 0U);
  EXPECT_EQ(shared.results[1]->stores, 0U);
  EXPECT_EQ(shared.results[2]->stores, 0U);
}

TEST(ChunkDistributor, OnlyTheRootsPendingChunksAreComputed) {
  constexpr std::size_t kChunks = 20;
  const std::vector<std::size_t> pending{3, 4, 11, 19, 0};
  const auto shared = test::run_shared(2, [&](pipeline::WorkDistributor& distributor) {
    // The other process's list is ignored: the root's decides.
    return run_job(distributor.is_root() ? pending : all_chunks(kChunks), kChunks, &distributor, 2);
  });
  const Stored& root = *shared.results[0];
  EXPECT_EQ(root.stores, pending.size());
  for (std::size_t c = 0; c < kChunks; ++c) {
    const bool listed = std::find(pending.begin(), pending.end(), c) != pending.end();
    EXPECT_EQ(root.by_chunk[c], listed ? values_of(c) : std::vector<std::uint64_t>{}) << c;
  }
}

TEST(ChunkDistributor, ChunksStoppedMidwayAreLeftOut) {
  constexpr std::size_t kChunks = 12;
  std::atomic<std::size_t> stored{0};
  ParallelOptions loop;
  loop.threads = 2;
  run_chunks(
      all_chunks(kChunks), kChunks, loop, nullptr, values_codec(),
      [](std::size_t, std::size_t c, std::vector<std::uint64_t>&) { return c % 2 == 0; },
      [&](std::size_t c, std::vector<std::uint64_t>&&) {
        EXPECT_EQ(c % 2, 0U);
        ++stored;
      });
  EXPECT_EQ(stored.load(), kChunks / 2);
}

TEST(ChunkDistributor, AMalformedResultStopsTheJobNamingItsSender) {
  constexpr std::size_t kChunks = 10;
  ChunkCodec<std::vector<std::uint64_t>> codec = values_codec();
  // The sender drops the last byte.
  const auto encode = codec.encode;
  codec.encode = [encode](std::size_t c, const std::vector<std::uint64_t>& v) {
    ChunkBytes bytes = encode(c, v);
    bytes.pop_back();
    return bytes;
  };
  EXPECT_THAT(
      [&] {
        (void)test::run_shared(2, [&](pipeline::WorkDistributor& distributor) {
          ParallelOptions loop;
          loop.threads = 1;
          run_chunks(
              all_chunks(kChunks), kChunks, loop, &distributor, codec,
              [](std::size_t, std::size_t c, std::vector<std::uint64_t>& result) {
                result = values_of(c);
                return true;
              },
              [](std::size_t, std::vector<std::uint64_t>&&) {});
          return 0;
        });
      },
      ThrowsMessage<Error>(HasSubstr("from process 1 is truncated")));
}

TEST(ChunkDistributor, AnErrorInAChunkIsRethrown) {
  ParallelOptions loop;
  loop.threads = 2;
  EXPECT_THAT(
      [&] {
        run_chunks(
            all_chunks(8), 8, loop, nullptr, values_codec(),
            [](std::size_t, std::size_t c, std::vector<std::uint64_t>&) -> bool {
              if (c == 5) {
                throw Error("chunk 5 failed");
              }
              return true;
            },
            [](std::size_t, std::vector<std::uint64_t>&&) {});
      },
      ThrowsMessage<Error>(HasSubstr("chunk 5 failed")));
}

TEST(ByteCodec, ValuesRoundTripAndShortInputIsRefusedByName) {
  ByteWriter w;
  w.put(std::uint16_t{7});
  w.put(2.5);
  w.put_all(std::vector<float>{1.0F, -2.0F});
  const ChunkBytes bytes = w.take();
  EXPECT_EQ(bytes.size(), 2 + 8 + 8U);
  const std::string what = "the test bytes";
  ByteReader r(bytes, what);
  EXPECT_EQ(r.get<std::uint16_t>(), 7U);
  EXPECT_EQ(r.get<double>(), 2.5);
  std::vector<float> f;
  r.get_all(f, 2);
  EXPECT_EQ(f, (std::vector<float>{1.0F, -2.0F}));
  r.expect_end();
  EXPECT_THAT([&] { (void)r.get<std::uint8_t>(); },
              ThrowsMessage<Error>(HasSubstr("the test bytes is truncated: 18 bytes")));
  ByteReader again(bytes, what);
  EXPECT_THAT([&] { again.expect_end(); },
              ThrowsMessage<Error>(HasSubstr("the test bytes has 18 bytes, more than")));
}

TEST(ChunkResultCodec, ResultsRoundTripAndMalformedBytesAreRefused) {
  ChunkResult result;
  result.reachable = {0, 3, 1};
  result.poses = {{1, 4, 2, 0.25F}, {1, 9, 1, 0.5F}, {2, 0, 65535, 0.125F}, {1, 1, 1, 1.0F}};
  result.joints = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8};
  result.all_joints = {1.5, -1.5};
  const ChunkCodec<ChunkResult> codec = chunk_result_codec();
  const ChunkBytes bytes = codec.encode(4, result);
  const ChunkResult back = codec.decode(4, bytes, "rank 2");
  EXPECT_EQ(back.reachable, result.reachable);
  const auto fields = [](const ReachablePose& p) {
    return std::tuple(p.voxel, p.sample, p.solutions, p.manipulability);
  };
  ASSERT_EQ(back.poses.size(), result.poses.size());
  for (std::size_t i = 0; i < back.poses.size(); ++i) {
    EXPECT_EQ(fields(back.poses[i]), fields(result.poses[i])) << i;
  }
  EXPECT_EQ(back.joints, result.joints);
  EXPECT_EQ(back.all_joints, result.all_joints);

  ChunkBytes shorter(bytes.begin(), bytes.end() - 1);
  EXPECT_THAT([&] { (void)codec.decode(4, shorter, "rank 2"); },
              ThrowsMessage<Error>(HasSubstr("chunk 4's result from rank 2 is truncated")));
  ChunkBytes longer = bytes;
  longer.push_back(0);
  EXPECT_THAT([&] { (void)codec.decode(4, longer, "rank 2"); },
              ThrowsMessage<Error>(HasSubstr("more than its counts say")));
}

}  // namespace
}  // namespace reuleaux
