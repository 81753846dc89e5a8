// Planar N-link chains for the long-chain tests (paper 1 Table I links, alternating; the
// descriptions of bench/scaling.py): fixed in a gravity field, or on a free-floating spacecraft.
#pragma once

#include <string>

namespace recoverdyn::testing {

inline std::string planar_chain_yaml(int links, bool free_floating) {
  std::string y = "robot: planar" + std::to_string(links) + (free_floating ? "_free" : "_fixed") +
                  "\ndescription: planar chain (long-chain tests)\ngeometry: planar\n";
  y += free_floating ? "base:\n  mode: free-floating\n  m: 40\n  I: 6.667\n  r0: 0.5\n"
                     : "gravity: [0, -9.81]\nbase:\n  mode: fixed\n";
  y += "links:\n";
  for (int i = 1; i <= links; ++i)
    y += "  - name: link" + std::to_string(i) + "\n    joint: q" + std::to_string(i) + "\n    l: 0.5\n    r: 0.5\n" +
         (i % 2 ? "    m: 4\n    I: 0.333\n" : "    m: 3\n    I: 0.25\n");
  return y;
}

}  // namespace recoverdyn::testing
