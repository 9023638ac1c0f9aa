#pragma once
// The module of type M that a built scene holds (tests look inside the damage zone, the contact search, ...).
#include "fracas/driver/Scene.hpp"

#include <stdexcept>

namespace fracas::test {

template <class M>
const M& moduleOf(const driver::Scene& scene) {
  for (const auto& m : scene.integrator().modules())
    if (auto* found = dynamic_cast<const M*>(m.get())) return *found;
  throw std::logic_error("the scene has no such module");
}

}  // namespace fracas::test
