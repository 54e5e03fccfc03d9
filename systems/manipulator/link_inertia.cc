#include "rled/systems/manipulator/link_inertia.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace rled::manipulator {

LinkInertia SolidCylinderInertia(double mass, double radius, double length, CylinderAxis axis,
                                 const Eigen::Vector3d& center_of_mass, const std::string& what) {
  auto check = [&](double value, const char* name, const char* unit) {
    if (!std::isfinite(value) || value < 0.0) {
      std::ostringstream message;
      message << "SolidCylinderInertia: " << what << " has " << name << " = " << value << " " << unit
              << "; it must be finite and non-negative";
      throw std::invalid_argument(message.str());
    }
  };
  check(mass, "mass", "kg");
  check(radius, "radius", "m");
  check(length, "length", "m");
  if (!center_of_mass.allFinite()) {
    throw std::invalid_argument("SolidCylinderInertia: " + what + " has a non-finite centre of mass");
  }
  const double about_axis = mass * radius * radius / 2.0;                        // kg·m²
  const double across = mass * (3.0 * radius * radius + length * length) / 12.0;  // kg·m²
  LinkInertia inertia;
  inertia.mass = mass;
  inertia.center_of_mass = center_of_mass;
  inertia.inertia_about_com = Eigen::Vector3d::Constant(across).asDiagonal();
  const int axis_index = axis == CylinderAxis::kX ? 0 : axis == CylinderAxis::kY ? 1 : 2;
  inertia.inertia_about_com(axis_index, axis_index) = about_axis;
  return inertia;
}

}  // namespace rled::manipulator
