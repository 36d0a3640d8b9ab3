"""Chapter 5: stresses in a solid round section."""

import dataclasses

import numpy as np
import pytest
from scipy import integrate

import batlib


def test_flexure_formula_against_numerical_section_integration():
    # sigma = M c / I with I = integral z^2 dA over the disc, c = R (eqs 5.6-5.10)
    R = 0.8
    I_num, _ = integrate.quad(lambda z: z**2 * 2 * np.sqrt(R**2 - z**2), -R, R)
    assert I_num == pytest.approx(np.pi * R**4 / 4, rel=1e-10)
    M_i, dt = 3.0, 0.0007
    assert float(batlib.bending_stress(M_i, R, dt)) == pytest.approx(M_i / dt * R / I_num, rel=1e-9)


def test_jourawski_shear_at_neutral_axis_against_section_integration():
    # tau = V Q / (I b), Q = first moment of the half disc about the neutral axis
    R = 0.9
    Q, _ = integrate.quad(lambda z: z * 2 * np.sqrt(R**2 - z**2), 0, R)
    assert Q == pytest.approx(2 * R**3 / 3, rel=1e-10)                 # eq 5.2
    I = np.pi * R**4 / 4
    V_i, dt = 1.7, 0.0007
    tau = V_i / dt * Q / (I * 2 * R)
    assert float(batlib.shear_stress(V_i, R, dt)) == pytest.approx(tau, rel=1e-9)
    # the report's eq 5.5 drops pi
    assert float(batlib.shear_stress(V_i, R, dt, model="report")) == pytest.approx(np.pi * tau)


def test_principal_stresses():
    s1, s3, tmax = batlib.principal_stresses(np.array([100.0, -100.0, 60.0]),
                                             np.array([0.0, 0.0, 40.0]))
    np.testing.assert_allclose(s1, [100, 0, 80])
    np.testing.assert_allclose(s3, [0, -100, -20])
    np.testing.assert_allclose(tmax, [50, 50, 50])
    # invariants: trace and determinant of the 2x2 stress tensor
    np.testing.assert_allclose(s1 + s3, [100, -100, 60])
    np.testing.assert_allclose(s1 * s3, [0, 0, -40.0**2])


@pytest.mark.parametrize("fn, kwargs", [(batlib.bending_stress, {}),
                                        (batlib.shear_stress, {})])
def test_stress_rejects_bad_radius_and_time(fn, kwargs):
    with pytest.raises(ValueError, match="radius"):
        fn(1.0, 0.0, 0.001, **kwargs)
    with pytest.raises(ValueError, match="impact_time"):
        fn(1.0, 1.0, 0.0, **kwargs)


def test_analyze_stresses_follow_the_loads(profile_name):
    r = batlib.analyze(profile_name, 15.0)
    np.testing.assert_allclose(r.bending_stress,
                               4 * r.moment / (np.pi * r.radius**3 * r.impact_time))
    np.testing.assert_allclose(r.shear_stress,
                               4 * r.shear / (3 * np.pi * r.radius**2 * r.impact_time))
    np.testing.assert_allclose(r.tau_max, np.abs(r.bending_stress) / 2)
    np.testing.assert_allclose(r.sigma1, np.maximum(r.bending_stress, 0), atol=1e-9)


def test_wood_handbook_values_and_density():
    # USDA Wood Handbook FPL-GTR-190 (2010), Table 5-3 (../shared/reference/physics-data.md)
    from batlib.materials import SUGAR_MAPLE, WHITE_ASH, YELLOW_BIRCH
    assert (SUGAR_MAPLE.modulus_of_rupture, SUGAR_MAPLE.shear_strength) == (15800.0, 2330.0)
    assert (WHITE_ASH.modulus_of_rupture, WHITE_ASH.shear_strength) == (15000.0, 1910.0)
    assert YELLOW_BIRCH.modulus_of_rupture == 16600.0
    # weight density = G (1 + MC) * water: 0.63 * 1.12 * 62.428/1728
    assert SUGAR_MAPLE.weight_density == pytest.approx(0.63 * 1.12 * 62.428 / 1728)
    with pytest.raises(dataclasses.FrozenInstanceError):
        SUGAR_MAPLE.modulus_of_rupture = 1.0
