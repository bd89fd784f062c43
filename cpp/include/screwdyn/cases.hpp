// The seed paper's working case as engine objects (Tables 1-2, 3600 rpm), for the C++ tests
// and the validation executable.  Python: screwdyn.cases.paper1997_system() (the same values).
#pragma once

#include "screwdyn/rotor_system.hpp"

namespace screwdyn {

// NU205 roller bearings at +79.5 mm and -72 mm from the CG, a four-point QJ205 at -87 mm, the
// Table 2 rotor (2.138 kg, 4.41e-4 kg m^2, polar 1e-5 kg m^2), loads at +48 mm, 3600 rpm.
RotorSystem paper1997_system();

}  // namespace screwdyn
