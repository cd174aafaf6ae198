// SPDX-License-Identifier: BSD-3-Clause
// A map build shared by two "processes" (two threads, each with its own build_reachability_map
// call and distributor, exchanging chunks through memory as the ranks of an MPI job do through
// messages) against the same build in one call.

#include "reuleaux/core/error.hpp"
#include "reuleaux/io/map_file.hpp"
#include "reuleaux/pipeline/arm.hpp"
#include "reuleaux/pipeline/map_build.hpp"
#include "reuleaux/pipeline/robot.hpp"
#include "reuleaux/pipeline/work_distributor.hpp"

#include "support/test_support.hpp"
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <condition_variable>
#include <exception>
#include <filesystem>
#include <memory>
#include <mutex>
#include <thread>

namespace reuleaux {
namespace {

using ::testing::HasSubstr;

/// What the two processes share: the root's queue of chunks and its store, and the agreement.
struct Exchange {
  std::mutex mutex;
  std::condition_variable changed;
  std::vector<std::size_t> queue;
  std::size_t next = 0;
  bool begun = false;
  bool other_done = false;
  bool other_took_one = false;  // the root computes only once the other process has a chunk
  std::size_t other_chunks = 0;
  ChunkDistributor::Store store;
  std::vector<std::string> builds{2};
  std::vector<std::size_t> threads{0, 0};
  std::size_t arrived = 0;
};

class InMemoryDistributor final : public pipeline::WorkDistributor {
 public:
  InMemoryDistributor(Exchange& exchange, bool root) : x_(exchange), root_(root) {}

  [[nodiscard]] bool is_root() const noexcept override { return root_; }

  pipeline::ProcessLayout agree(const std::string& build, std::size_t threads) override {
    std::unique_lock lock(x_.mutex);
    x_.builds[root_ ? 0 : 1] = build;
    x_.threads[root_ ? 0 : 1] = threads;
    ++x_.arrived;
    x_.changed.notify_all();
    x_.changed.wait(lock, [&] { return x_.arrived == 2; });
    if (root_ && x_.builds[0] != x_.builds[1]) {
      throw Error("the processes would build different maps");
    }
    return {2, x_.threads};
  }

  void begin(std::span<const std::size_t> pending, Store store) override {
    std::unique_lock lock(x_.mutex);
    if (root_) {
      x_.queue.assign(pending.begin(), pending.end());
      x_.store = std::move(store);
      x_.begun = true;
      x_.changed.notify_all();
    } else {
      x_.changed.wait(lock, [&] { return x_.begun; });
    }
  }

  std::optional<std::size_t> next() override {
    std::unique_lock lock(x_.mutex);
    if (root_) {
      x_.changed.wait(lock, [&] { return x_.other_took_one || x_.other_done; });
    }
    if (x_.next == x_.queue.size()) {
      return std::nullopt;
    }
    if (!root_) {
      x_.other_took_one = true;
      ++x_.other_chunks;
      x_.changed.notify_all();
    }
    return x_.queue[x_.next++];
  }

  void deliver(std::size_t chunk, ChunkResult&& result) override {
    x_.store(chunk, std::move(result));
  }

  void finish(const std::function<void()>& poll, double interval_s) override {
    std::unique_lock lock(x_.mutex);
    if (!root_) {
      x_.other_done = true;
      x_.changed.notify_all();
      return;
    }
    while (!x_.changed.wait_for(lock, std::chrono::duration<double>(interval_s),
                                [&] { return x_.other_done; })) {
      lock.unlock();
      poll();
      lock.lock();
    }
  }

 private:
  Exchange& x_;
  bool root_;
};

/// The bundled UR5-like arm with self-collision and its collision model (the body filter).
std::shared_ptr<const pipeline::Arm> ur5_like_arm() {
  pipeline::RobotRequest robot;
  robot.urdf = test::bundled("robots/ur5_like/ur5_like.urdf");
  robot.tip_link = "tool0";
  pipeline::ArmOptions options;
  options.collision_model = true;
  return pipeline::make_arm(robot, options);
}

pipeline::MapBuildRequest build_request() {
  pipeline::MapBuildRequest b;
  b.resolution_m = 0.2;
  b.radius_m = 0.8;
  b.sampling = "fibonacci:8";
  b.threads = 1;
  b.chunk_voxels = 8;
  return b;
}

struct Shared {
  pipeline::MapBuildResult root;
  pipeline::MapBuildResult other;
  std::size_t other_chunks = 0;
};

/// Runs `root_request` and `other_request` as the two processes of one build.
Shared run_shared(const pipeline::Arm& arm, const pipeline::MapBuildRequest& root_request,
                  const pipeline::MapBuildRequest& other_request) {
  Exchange exchange;
  InMemoryDistributor root(exchange, true);
  InMemoryDistributor other(exchange, false);
  Shared out;
  std::exception_ptr other_error;
  std::thread t([&] {
    try {
      pipeline::MapBuildHooks hooks;
      hooks.distributor = &other;
      out.other = pipeline::build_reachability_map(arm, other_request, hooks);
    } catch (...) {
      other_error = std::current_exception();
    }
  });
  pipeline::MapBuildHooks hooks;
  hooks.distributor = &root;
  try {
    out.root = pipeline::build_reachability_map(arm, root_request, hooks);
  } catch (...) {
    // The other process waits for work that will not come: release it, then report.
    {
      const std::lock_guard lock(exchange.mutex);
      exchange.begun = true;
    }
    exchange.changed.notify_all();
    t.join();
    throw;
  }
  t.join();
  if (other_error) {
    std::rethrow_exception(other_error);
  }
  out.other_chunks = exchange.other_chunks;
  return out;
}

TEST(PipelineWorkDistributor, SharedBuildWritesTheSingleProcessMap) {
  const auto arm = ur5_like_arm();
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) / "pipeline_work_distributor";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  pipeline::MapBuildRequest single = build_request();
  single.output = dir / "single.h5";
  const pipeline::MapBuildResult reference = pipeline::build_reachability_map(*arm, single);
  ASSERT_TRUE(reference.map.has_value());
  EXPECT_EQ(reference.map->metadata.process_layout, "ranks: 1, threads: 1");

  pipeline::MapBuildRequest root = build_request();
  root.output = dir / "shared.h5";
  pipeline::MapBuildRequest other = build_request();
  other.output = dir / "ignored.h5";  // only the root writes
  const Shared shared = run_shared(*arm, root, other);
  ASSERT_EQ(shared.root.status, BuildStatus::Complete);
  ASSERT_TRUE(shared.root.map.has_value());
  EXPECT_FALSE(shared.other.map.has_value());
  EXPECT_GT(shared.other_chunks, 0U);
  EXPECT_FALSE(std::filesystem::exists(other.output));
  EXPECT_FALSE(std::filesystem::exists(pipeline::checkpoint_path(root.output)));

  const ReachabilityMap a = io::load_map(single.output);
  const ReachabilityMap b = io::load_map(root.output);
  EXPECT_EQ(b.metadata.process_layout, "ranks: 2, threads: 1");
  ASSERT_GT(a.poses.size(), 0U);
  test::expect_same_map_content(a, b);
}

TEST(PipelineWorkDistributor, ProcessesBuildingDifferentMapsAreRefused) {
  const auto arm = ur5_like_arm();
  pipeline::MapBuildRequest other = build_request();
  other.resolution_m = 0.25;
  EXPECT_THAT([&] { static_cast<void>(run_shared(*arm, build_request(), other)); },
              ::testing::ThrowsMessage<Error>(HasSubstr("would build different maps")));
}

}  // namespace
}  // namespace reuleaux
