#pragma once

// Port-list checks shared by the primitive blocks' constructors (Multiplexer,
// Demultiplexer). Not part of the public API. The general checks, with the same message
// form "<Class> '<block name>': <what is wrong>", are in framework/argument_checks.h.

#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "rled/framework/argument_checks.h"
#include "rled/framework/primitives/port_spec.h"

namespace rled::primitives_internal {

/// Port names given by the user: non-empty, unique, and each size >= 1.
inline void CheckPortSpecs(const char* cls, const std::string& name, const char* what,
                           const std::vector<PortSpec>& ports) {
  if (ports.empty()) ThrowInvalidArgument(cls, name, std::string("needs at least one ") + what + " port");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < ports.size(); ++i) {
    const std::string where = std::string(what) + " " + std::to_string(i);
    if (ports[i].name.empty()) ThrowInvalidArgument(cls, name, where + " has an empty name");
    if (!seen.insert(ports[i].name).second)
      ThrowInvalidArgument(cls, name, where + ": port name '" + ports[i].name + "' is used twice");
    if (ports[i].size < 1)
      ThrowInvalidArgument(cls, name, where + " '" + ports[i].name + "' has size " + std::to_string(ports[i].size) +
                                  "; must be >= 1");
  }
}

/// {size_0, size_1, ...} -> {{prefix0, size_0}, {prefix1, size_1}, ...}.
inline std::vector<PortSpec> NumberedPorts(const char* prefix, const std::vector<int>& sizes) {
  std::vector<PortSpec> ports;
  ports.reserve(sizes.size());
  for (std::size_t i = 0; i < sizes.size(); ++i) ports.push_back({prefix + std::to_string(i), sizes[i]});
  return ports;
}

}  // namespace rled::primitives_internal
