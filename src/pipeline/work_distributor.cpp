// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/pipeline/work_distributor.hpp"

#include <algorithm>
#include <sstream>

namespace reuleaux::pipeline {

std::string to_string(const ProcessLayout& layout) {
  std::ostringstream s;
  s << "ranks: " << layout.ranks << ", threads: ";
  if (layout.threads.empty()) {
    s << '?';
  } else if (std::all_of(layout.threads.begin(), layout.threads.end(),
                         [&](std::size_t t) { return t == layout.threads.front(); })) {
    s << layout.threads.front();
  } else {
    for (std::size_t r = 0; r < layout.threads.size(); ++r) {
      s << (r == 0 ? "" : ",") << layout.threads[r];
    }
  }
  return s.str();
}

}  // namespace reuleaux::pipeline
