"""batlib: the equations of *Impact Stresses in Wooden Baseball Bats*.

Units are the report's: inches, seconds, pounds-force (masses in lbf·s²/in),
psi.  Modules follow the report's chapters:

* :mod:`batlib.geometry`: Bezier curves, the four profiles, segment mass
  properties (Chapter 2);
* :mod:`batlib.dynamics`: the rigid-body collision (Chapter 3);
* :mod:`batlib.loads`: impulsive shear force and bending moment (Chapter 4);
* :mod:`batlib.stresses`: shear, bending and principal stresses (Chapter 5);
* :mod:`batlib.analysis`: :func:`analyze`, all of it in one call.

Every function takes ``model="corrected"`` (the physics, default) or
``model="report"`` (the appendix as coded) where the two differ.
"""

from . import dynamics, geometry, loads, stresses, units
from .analysis import ImpactResult, analyze, collide_cut_bat
from .dynamics import (Collision, center_of_percussion, collide, exit_velocity_as_printed,
                       sweet_spot)
from .geometry import (BAT_LENGTH, PROFILE_LABELS, REPORT_DENSITIES, REPORT_POLYNOMIALS,
                       BatProperties, MassProperties, Profile, bat_properties,
                       bezier_curve, blending_functions, fit_control_points,
                       fit_polynomial, get_profile,
                       mass_properties, stations)
from .loads import impulsive_loads
from .stresses import bending_stress, principal_stresses, shear_stress
from .failure import critical_impact_points, handle_peak
from . import failure, materials

__version__ = "0.1.0"

#: Names of the report's four profiles, in the report's order.
PROFILES = tuple(REPORT_POLYNOMIALS)

__all__ = [
    "BAT_LENGTH", "PROFILES", "PROFILE_LABELS", "REPORT_DENSITIES", "REPORT_POLYNOMIALS",
    "BatProperties", "Collision", "ImpactResult", "MassProperties", "Profile",
    "analyze", "bat_properties", "bending_stress", "bezier_curve", "blending_functions",
    "center_of_percussion", "critical_impact_points", "failure", "handle_peak", "collide", "collide_cut_bat", "dynamics", "exit_velocity_as_printed",
    "fit_control_points", "fit_polynomial", "geometry", "get_profile", "impulsive_loads", "loads",
    "mass_properties", "materials", "principal_stresses", "shear_stress", "stations", "stresses", "sweet_spot",
    "units",
]
