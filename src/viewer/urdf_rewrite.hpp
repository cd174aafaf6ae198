// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// The URDF as the browser receives it: every mesh filename replaced by a URL the viewer chose,
/// so the browser never names a file on the server's disk.

#include <functional>
#include <map>
#include <string>
#include <string_view>

namespace tinyxml2 {
class XMLNode;
}

namespace reuleaux::viewer {

/// Removes every comment under `node` (comments may name files and folders on the server; the
/// browser needs none of them).
void remove_comments(tinyxml2::XMLNode& node);

/// Rewrites the `filename` of every `<mesh>` in `xml` through `url_of_uri` (mesh URI as written
/// in the file -> served URL). A `<visual>` or `<collision>` whose mesh URI has no URL (a mesh
/// the loader dropped) is removed, and so are comments. Throws reuleaux::Error naming `source` when
/// the XML does not parse.
[[nodiscard]] std::string rewrite_urdf_meshes(
    std::string_view xml, const std::string& source,
    const std::map<std::string, std::string, std::less<>>& url_of_uri);

}  // namespace reuleaux::viewer
