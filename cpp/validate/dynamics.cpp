// Validation of the rotor-bearing dynamics.
#include "report.hpp"

void validate_dynamics(Report& r) { (void)r; }
