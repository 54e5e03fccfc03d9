#pragma once

#include <string>

namespace rled {

/// A port's name and size, for blocks whose ports the user names (Multiplexer,
/// Demultiplexer): `{{"q", 6}, {"qdot", 6}}` reads better in a diagram than u0, u1.
struct PortSpec {
  std::string name;
  int size = 0;
};

}  // namespace rled
