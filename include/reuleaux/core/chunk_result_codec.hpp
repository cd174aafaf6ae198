// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// The result of one chunk of a map build as the bytes a process sends to the root of a shared
/// build (see chunk_distributor.hpp), and back.

#include "reuleaux/core/chunk_distributor.hpp"
#include "reuleaux/core/map_build.hpp"

namespace reuleaux {

/// The codec of map-build chunk results: four counts, then the values. Decoding throws
/// reuleaux::Error naming the chunk and the sender when the bytes are not a well-formed result.
[[nodiscard]] ChunkCodec<ChunkResult> chunk_result_codec();

}  // namespace reuleaux
