// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// The viewer's HTTP server: GET and HEAD of the resources in a table, nothing else.
///
/// Every request is answered from memory by an exact look-up of its decoded path, so no request
/// reaches the file system and none starts work beyond copying a prepared body. Paths holding
/// "..", backslashes or control characters get 403, other unknown paths 404, other methods 405,
/// request bodies (there is no endpoint taking one yet) 413 beyond kMaxBodyBytes, requests whose
/// Host header names another server 403 (against DNS rebinding), requests without a Host header
/// and other malformed requests 400.

#include "viewer/resource_table.hpp"

#include <cstddef>
#include <functional>
#include <string>

namespace reuleaux::viewer {

inline constexpr std::size_t kMaxBodyBytes = 64 * 1024;

struct ServerOptions {
  std::string host = "127.0.0.1";  ///< address to listen on
  int port = 0;                    ///< 0: any free port
};

/// The status a request for `path` (decoded, without the query) gets from `table`: 200 when it is
/// served, 403 for traversal attempts, 404 otherwise.
[[nodiscard]] int status_of_path(const ResourceTable& table, const std::string& path);

/// Listens on `options.host`:`options.port` and serves `table` until the process ends.
/// `on_listening` receives the bound port once the socket accepts connections. Throws
/// reuleaux::Error when the address cannot be bound.
void serve(const ResourceTable& table, const ServerOptions& options,
           const std::function<void(int port)>& on_listening);

}  // namespace reuleaux::viewer
