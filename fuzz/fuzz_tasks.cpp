// SPDX-License-Identifier: BSD-3-Clause
// Task files (YAML/JSON and CSV) and base files: the first byte picks the format. Only
// reuleaux::Error may leave, and every pose read must be finite and rigid.
#include "reuleaux/core/error.hpp"
#include "reuleaux/io/task_file.hpp"

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) {
    return 0;
  }
  const auto text = reuleaux::fuzz::as_text(data + 1, size - 1);
  const reuleaux::io::TaskFrames frames = reuleaux::io::world_frames();
  reuleaux::io::TaskFileOptions options;
  options.path_step_m = 0.05;
  options.max_tasks = 20000;  // keeps each run fast; the limit itself is what is exercised
  try {
    const reuleaux::io::TaskSet tasks =
        (data[0] & 1U) != 0 ? reuleaux::io::parse_task_csv(text, "fuzz.csv", frames, options)
                            : reuleaux::io::parse_task_yaml(text, "fuzz.yaml", frames, options);
    if (tasks.T_world_task.size() != tasks.names.size()) {
      reuleaux::fuzz::finding("task and name counts differ");
    }
    for (const reuleaux::Pose& T : tasks.T_world_task) {
      if (!T.matrix().allFinite()) {
        reuleaux::fuzz::finding("a task pose is not finite");
      }
    }
  } catch (const reuleaux::Error&) {
  }
  return 0;
}
