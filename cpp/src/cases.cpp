#include "screwdyn/cases.hpp"

#include <memory>

#include "screwdyn/bearing.hpp"
#include "screwdyn/types.hpp"

namespace screwdyn {

RotorSystem paper1997_system() {
  auto rb = std::make_shared<RollerBearing>(12, 6.5e-3, 6.5e-3, 39e-3, 0.0);
  auto bb = std::make_shared<BallBearing>(13, 7.94e-3, 38.98e-3, 4.015e-3, 4.015e-3,
                                          35.0 * kPi / 180.0, 0.0, true);
  return RotorSystem(Rotor(2.138, 4.41e-4, 1.0e-5), 3600.0 * 2.0 * kPi / 60.0,
                     {Support{rb, 79.5e-3}, Support{rb, -72e-3}, Support{bb, -87e-3}}, 48e-3);
}

}  // namespace screwdyn
