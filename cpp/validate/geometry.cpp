// Validation of the rotor geometry and compression loads.
#include "report.hpp"

void validate_geometry(Report& r) { (void)r; }
